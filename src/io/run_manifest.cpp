// Run-directory manifests: one relative file name per line after a comment line.
#include "io/run_manifest.hpp"

#include <fstream>
#include <sstream>
#include <system_error>

#include "io/run_directory.hpp"

namespace aspi::io {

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

std::set<std::string> read_manifest(const std::filesystem::path& directory) {
  std::set<std::string> names;
  std::ifstream in(directory / kManifestName);
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line[0] != '#' && plain_relative(line)) names.insert(line);
  return names;
}

namespace {

void write_manifest(const std::filesystem::path& directory, const std::set<std::string>& owned) {
  std::ostringstream text;
  text << "# files written here by the last aspi run (a new run removes those it does not write "
          "again)\n";
  for (const std::string& name : owned) text << name << "\n";
  RunDirectory(directory).write(kManifestName, text.str());
}

}  // namespace

void add_to_manifest(const std::filesystem::path& directory, const std::string& name) {
  if (!plain_relative(name)) return;
  std::set<std::string> owned = read_manifest(directory);
  if (owned.insert(name).second) write_manifest(directory, owned);
}

void update_manifest(const std::filesystem::path& directory, const std::set<std::string>& written,
                     bool continued) {
  std::set<std::string> owned = read_manifest(directory);
  if (!continued) {
    for (const std::string& name : owned) {
      if (written.count(name)) continue;
      std::error_code ignored;
      const fs::path file = directory / name;
      if (fs::is_regular_file(fs::symlink_status(file, ignored))) fs::remove(file, ignored);
      // A folder the stale file leaves empty (vtu/, plots/) goes too.
      for (fs::path dir = file.parent_path(); dir != directory && fs::is_empty(dir, ignored);
           dir = dir.parent_path())
        fs::remove(dir, ignored);
    }
    owned.clear();
  }
  for (const std::string& name : written)
    if (plain_relative(name)) owned.insert(name);
  write_manifest(directory, owned);
}

}  // namespace aspi::io
