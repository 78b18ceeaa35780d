// Bounded reading of input files: stat first (no open of a FIFO or a device), then at most the
// size limit plus one byte.
#include "io/input_file.hpp"

#include <sys/stat.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>

#include "core/errors.hpp"

namespace aspi::io {

namespace {

std::atomic<std::uintmax_t> g_limit{kDefaultInputSizeLimit};

[[noreturn]] void refuse(const std::filesystem::path& file, const std::string& why) {
  throw core::InputError(core::SourceLocation{file.string(), 0, 0}, "",
                         "cannot read input file: " + why);
}

std::string megabytes(std::uintmax_t bytes) {
  const double mb = static_cast<double>(bytes) / (1u << 20);
  char text[32];
  std::snprintf(text, sizeof text, "%.4g MB", mb);
  return text;
}

}  // namespace

void set_input_size_limit(std::uintmax_t bytes) { g_limit = bytes > 0 ? bytes : 1; }

std::uintmax_t input_size_limit() { return g_limit; }

std::string not_a_regular_file(const std::filesystem::path& file) {
  struct stat st {};
  if (::stat(file.c_str(), &st) != 0)
    return errno == ENOENT || errno == ENOTDIR ? "no such file" : std::strerror(errno);
  if (S_ISREG(st.st_mode)) return "";
  if (S_ISDIR(st.st_mode)) return "a directory";
  if (S_ISFIFO(st.st_mode)) return "a FIFO (named pipe)";
  if (S_ISCHR(st.st_mode)) return "a character device (such as /dev/zero or /dev/null)";
  if (S_ISBLK(st.st_mode)) return "a block device";
  if (S_ISSOCK(st.st_mode)) return "a socket";
  return "not a regular file";
}

std::string read_input_file(const std::filesystem::path& file) {
  return read_input_file(file, input_size_limit());
}

std::string read_input_file(const std::filesystem::path& file, std::uintmax_t limit) {
  const std::string what = not_a_regular_file(file);
  if (what == "no such file") refuse(file, "no such file");
  if (!what.empty()) refuse(file, "it is " + what + ", not a regular file");
  const std::string too_big =
      "larger than the input size limit of " + megabytes(limit) + " (raise it with --max-input-mb)";
  std::error_code error;
  const std::uintmax_t size = std::filesystem::file_size(file, error);
  if (!error && size > limit) refuse(file, megabytes(size) + ", " + too_big);
  std::ifstream stream(file, std::ios::binary);
  if (!stream) refuse(file, std::string("cannot open it for reading: ") + std::strerror(errno));
  std::string text;
  char buffer[1 << 16];
  while (stream) {
    stream.read(buffer, sizeof buffer);
    text.append(buffer, static_cast<std::size_t>(stream.gcount()));
    if (text.size() > limit) refuse(file, too_big);
  }
  if (stream.bad()) refuse(file, "read error");
  return text;
}

}  // namespace aspi::io
