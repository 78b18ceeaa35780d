// aspi-dem run manifests: a comment line, then one relative file name per line.
#include "dem/run_manifest.hpp"

#include <fstream>
#include <stdexcept>
#include <system_error>

namespace aspi::dem {

namespace {

namespace fs = std::filesystem;

bool plain_relative(const std::string& name) {
  if (name.empty() || name == kManifestName) return false;
  const fs::path p = fs::path(name).lexically_normal();
  if (p.is_absolute() || p.has_root_path()) return false;
  for (const fs::path& part : p)
    if (part == ".." || part == ".") return false;
  return true;
}

}  // namespace

void update_manifest(const fs::path& dir, const std::set<std::string>& written, bool continued) {
  std::set<std::string> owned;
  {
    std::ifstream in(dir / kManifestName);
    for (std::string line; std::getline(in, line);)
      if (!line.empty() && line[0] != '#' && plain_relative(line)) owned.insert(line);
  }
  if (!continued) {
    for (const std::string& name : owned) {
      if (written.count(name)) continue;
      std::error_code ignored;
      const fs::path file = dir / name;
      if (fs::is_regular_file(fs::symlink_status(file, ignored))) fs::remove(file, ignored);
    }
    owned.clear();
  }
  for (const std::string& name : written)
    if (plain_relative(name)) owned.insert(name);
  const fs::path tmp = dir / (std::string(kManifestName) + ".tmp");
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << "# files written here by the last aspi-dem run (a new run removes those it does not "
           "write again)\n";
    for (const std::string& name : owned) out << name << "\n";
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
  }
  fs::rename(tmp, dir / kManifestName);
}

}  // namespace aspi::dem
