// Input files as untrusted bytes: regular files only, under a stated size limit, read bounded.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

namespace aspi::io {

/// Largest input file read by default (bytes): 4 MiB, about a thousand times the largest case
/// or model file of this repository. The command lines raise it with --max-input-mb.
inline constexpr std::uintmax_t kDefaultInputSizeLimit = 4u << 20;

/// The limit every input reader applies from now on (bytes, > 0), process-wide: the command
/// line sets it once before reading anything.
void set_input_size_limit(std::uintmax_t bytes);
std::uintmax_t input_size_limit();

/// What `file` is, when it is not something an input can be read from: "no such file", "a
/// directory", "a FIFO (named pipe)", "a character device (such as /dev/zero or /dev/null)",
/// "a block device", "a socket"; empty for a regular file (a symbolic link counts as what it
/// points to).
std::string not_a_regular_file(const std::filesystem::path& file);

/// The whole content of an input file. core::InputError (file, no line) when it is missing, not
/// a regular file (see not_a_regular_file), larger than input_size_limit() (the message states
/// the limit and the flag that raises it), or unreadable. Never reads more than the limit plus
/// one byte, so a file that grows while read (or claims size 0, like /proc) is refused too.
std::string read_input_file(const std::filesystem::path& file);
/// The same with an explicit limit in bytes (> 0) instead of input_size_limit().
std::string read_input_file(const std::filesystem::path& file, std::uintmax_t limit);

}  // namespace aspi::io
