// RunDirectory: create-on-first-write, write to .name.tmp, then rename into place.
#include "io/run_directory.hpp"
#include "io/run_manifest.hpp"

#include <nlohmann/json.hpp>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <system_error>
#include <utility>

#include "io/json_number.hpp"

namespace aspi::io {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const fs::path& path, const std::string& what) {
  throw std::runtime_error("cannot write '" + path.string() + "': " + what);
}

}  // namespace

RunDirectory::RunDirectory(std::filesystem::path directory)
    : directory_(std::move(directory)),
      written_(std::make_shared<std::set<std::string>>()),
      listed_(std::make_shared<std::set<std::string>>()),
      journal_(std::make_shared<bool>(false)) {}

void RunDirectory::list(const fs::path& relative) const {
  if (!*journal_ || relative == kManifestName || !listed_->insert(relative.string()).second) return;
  // The manifest is read again for each new name, not kept here: update_manifest and the report
  // writer change it during the run too (aspi-dem writes particles.pvd after its update).
  add_to_manifest(directory_, relative.string());
}

void RunDirectory::record(const std::string& name) const {
  const fs::path relative = fs::path(name).lexically_normal();
  list(relative);
  written_->insert(relative.string());
}

void RunDirectory::expect(const std::string& name) const {
  std::error_code error;
  fs::create_directories(directory_, error);
  if (error) fail(directory_, "cannot create directory: " + error.message());
  list(fs::path(name).lexically_normal());
}

std::set<std::string> RunDirectory::written() const { return *written_; }

void RunDirectory::write(const std::string& name, const std::string& content) const {
  const fs::path relative = fs::path(name).lexically_normal();
  if (name.empty() || relative.is_absolute() || relative.has_root_path() ||
      !relative.has_filename()) {
    throw std::invalid_argument("RunDirectory: bad output file name '" + name + "'");
  }
  for (const fs::path& part : relative) {
    if (part == "..") {
      throw std::invalid_argument("RunDirectory: '..' in file name '" + name + "'");
    }
  }
  const fs::path target = directory_ / relative;
  const fs::path temporary = target.parent_path() / ("." + target.filename().string() + ".tmp");

  std::error_code error;
  if (!target.parent_path().empty()) {
    fs::create_directories(target.parent_path(), error);
    if (error) {
      fail(target.parent_path(), "cannot create directory: " + error.message());
    }
  }
  list(relative);  // in the manifest before the file exists

  {
    std::ofstream stream(temporary, std::ios::binary | std::ios::trunc);
    if (!stream) {
      fail(temporary, std::strerror(errno));
    }
    stream.write(content.data(), static_cast<std::streamsize>(content.size()));
    stream.close();
    if (!stream) {
      const std::string reason = std::strerror(errno);
      fs::remove(temporary, error);
      fail(temporary, reason);
    }
  }
  fs::rename(temporary, target, error);
  if (error) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    fail(target, "cannot rename from temporary file: " + error.message());
  }
  written_->insert(relative.string());
}

void RunDirectory::write_json(const std::string& name, const nlohmann::json& value) const {
  require_finite(value, name);
  write(name, value.dump(2) + "\n");
}

}  // namespace aspi::io
