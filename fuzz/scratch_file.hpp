// The fuzz harnesses' scratch file: readers that take a path get the input bytes through it.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace aspi::fuzz {

/// Writes `size` bytes to a file of this process under the temporary folder and returns its path
/// (the same path on every call, `name` giving its extension).
inline std::filesystem::path scratch_file(const std::uint8_t* data, std::size_t size,
                                          const std::string& name) {
  const std::filesystem::path file = std::filesystem::temp_directory_path() /
                                     ("aspi_fuzz_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return file;
}

}  // namespace aspi::fuzz
