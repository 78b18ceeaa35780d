// aspi-dem checkpoint files: the run's state followed by a checksum trailer, written atomically.
#pragma once

#include <cstdint>
#include <filesystem>
#include <istream>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace aspi::dem {

/// `bytes` followed by the trailer: 8 bytes "ADEMSUM1" and the FNV-1a 64 of `bytes`.
std::string with_checksum(const std::string& bytes);

/// Writes with_checksum(bytes) to `file` through a temporary name (aspi::io's RunDirectory: a
/// reader sees the old checkpoint or the new one).
void write_checked_checkpoint(const std::filesystem::path& file, const std::string& bytes);

/// The content of a checkpoint file with its trailer checked and removed. Throws
/// std::invalid_argument naming the file when it is missing, has no trailer (an older aspi-dem,
/// or cut short) or does not match it (damaged): bad input, to be run again without --resume.
std::string read_checked_checkpoint(const std::filesystem::path& file);

/// Bytes from the read position of `in` to its end (0 when it cannot be positioned): no array
/// a checkpoint announces may be longer.
inline std::uint64_t bytes_left(std::istream& in) {
  const std::streampos here = in.tellg();
  if (here < 0) return 0;
  in.seekg(0, std::ios::end);
  const std::streampos end = in.tellg();
  in.seekg(here);
  return end > here ? static_cast<std::uint64_t>(end - here) : 0;
}

/// The history rows of a run (trivially copyable records) and one trailing value after the
/// engine's state: a count, the rows, the value.
template <class Record, class Extra>
void put_history(std::ostream& out, const std::vector<Record>& rows, const Extra& extra) {
  const std::uint64_t n = rows.size();
  out.write(reinterpret_cast<const char*>(&n), sizeof n);
  out.write(reinterpret_cast<const char*>(rows.data()),
            static_cast<std::streamsize>(n * sizeof(Record)));
  out.write(reinterpret_cast<const char*>(&extra), sizeof extra);
}

/// Reads back what put_history wrote; std::runtime_error when it is inconsistent.
template <class Record, class Extra>
void get_history(std::istream& in, std::vector<Record>& rows, Extra& extra) {
  std::uint64_t n = 0;
  in.read(reinterpret_cast<char*>(&n), sizeof n);
  // No more rows than what is left to read.
  if (!in || n > bytes_left(in) / sizeof(Record))
    throw std::runtime_error("checkpoint: corrupt history");
  rows.resize(n);
  in.read(reinterpret_cast<char*>(rows.data()), static_cast<std::streamsize>(n * sizeof(Record)));
  in.read(reinterpret_cast<char*>(&extra), sizeof extra);
  if (!in) throw std::runtime_error("checkpoint: truncated history");
}

}  // namespace aspi::dem
