// Per-process scratch folders for tests that write files: unique to the process (its pid), so
// that two suites running at once never share one, and removed when the process ends.
#pragma once

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>

namespace aspi::test_support {

namespace scratch_detail {

/// The process's scratch root, TMPDIR/aspi_test_<pid>, created on first use and removed (with
/// all it holds) at exit by the process that created it.
class Root {
 public:
  Root()
      : owner_(::getpid()),
        path_(std::filesystem::temp_directory_path() /
              ("aspi_test_" + std::to_string(static_cast<long>(owner_)))) {
    std::filesystem::remove_all(path_);  // a folder of an earlier process with this pid
    std::filesystem::create_directories(path_);
  }
  Root(const Root&) = delete;
  Root& operator=(const Root&) = delete;
  ~Root() {
    // A forked child leaves the parent's folder alone.
    if (::getpid() != owner_) return;
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  const std::filesystem::path& path() const { return path_; }

 private:
  pid_t owner_;
  std::filesystem::path path_;
};

inline const Root& root() {
  static const Root r;
  return r;
}

}  // namespace scratch_detail

/// The folder `name` of this process's scratch root (created if missing; what earlier calls
/// wrote there stays). Removed with the root when the process ends.
inline std::filesystem::path scratch_dir(const std::string& name) {
  const std::filesystem::path dir = scratch_detail::root().path() / name;
  std::filesystem::create_directories(dir);
  return dir;
}

/// scratch_dir(name), emptied first.
inline std::filesystem::path empty_scratch_dir(const std::string& name) {
  const std::filesystem::path dir = scratch_detail::root().path() / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace aspi::test_support
