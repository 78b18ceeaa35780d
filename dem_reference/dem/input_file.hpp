// Case files of aspi-dem as untrusted bytes: regular files only, under a stated size limit, and
// YAML trees bounded with their aliases expanded and free of duplicate keys.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <stdexcept>
#include <string>

namespace aspi::dem {

/// Largest case file read by default (bytes): 4 MiB; `aspi-dem run --max-input-mb` raises it.
inline constexpr std::uintmax_t kDefaultInputSizeLimit = 4u << 20;
/// Values (scalars, lists, mappings) a case may stand for once its aliases are expanded.
inline constexpr std::size_t kMaxExpandedNodes = 2000000;

/// A refused input file; what() is "<file>[:line:col]: <why>".
class InputFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};  // class InputFileError

/// The whole text of `path`: InputFileError when it is missing, not a regular file (the message
/// says what it is: a directory, a FIFO, a device such as /dev/zero), larger than `limit` bytes
/// (stated, with the flag that raises it) or unreadable. Reads at most limit + 1 bytes.
std::string read_input_file(const std::string& path, std::uintmax_t limit);

/// Parses YAML text and checks the tree: no mapping with a key twice (yaml-cpp would keep the
/// first silently), at most kMaxExpandedNodes values with aliases expanded, at most 200 levels.
/// InputFileError with the file, line and column otherwise (also for malformed YAML).
YAML::Node parse_checked_yaml(const std::string& text, const std::string& path);

}  // namespace aspi::dem
