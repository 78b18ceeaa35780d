// The data folder of aspi: ASPI_DATA, the install prefix's share/aspi, or the source tree.
#include "app/data_root.hpp"

#include <cstdlib>
#include <system_error>

#ifndef ASPI_SOURCE_DIR
#error "ASPI_SOURCE_DIR must name the source tree (src/app/CMakeLists.txt defines it)"
#endif
#ifndef ASPI_DATA_FROM_BIN
#error "ASPI_DATA_FROM_BIN must name share/aspi relative to bin/ (src/app/CMakeLists.txt)"
#endif

namespace aspi::app {

std::filesystem::path data_root() {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("ASPI_DATA"); env && *env) return fs::path(env);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = (exe.parent_path() / ASPI_DATA_FROM_BIN).lexically_normal();
    if (fs::is_directory(installed / "cases", ec)) return installed;
  }
  return fs::path(ASPI_SOURCE_DIR);
}

}  // namespace aspi::app
