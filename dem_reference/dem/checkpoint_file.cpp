// aspi-dem checkpoint files: an FNV-1a 64 trailer (aspi::core), atomic writes (aspi::io) and the
// trailer's check on reading.
#include "dem/checkpoint_file.hpp"

#include <cstring>
#include <fstream>
#include <iterator>

#include "core/content_hash.hpp"
#include "io/run_directory.hpp"

namespace aspi::dem {

namespace {
constexpr char kTrailerTag[8] = {'A', 'D', 'E', 'M', 'S', 'U', 'M', '1'};
}  // namespace

std::string with_checksum(const std::string& bytes) {
  const std::uint64_t sum = core::fnv1a64_bytes(bytes.data(), bytes.size());
  std::string out = bytes;
  out.append(kTrailerTag, sizeof kTrailerTag);
  out.append(reinterpret_cast<const char*>(&sum), sizeof sum);
  return out;
}

void write_checked_checkpoint(const std::filesystem::path& file, const std::string& bytes) {
  io::RunDirectory(file.parent_path()).write(file.filename().string(), with_checksum(bytes));
}

std::string read_checked_checkpoint(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::invalid_argument("--resume: no checkpoint " + file.string());
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t trailer = sizeof kTrailerTag + sizeof(std::uint64_t);
  if (bytes.size() < trailer ||
      std::memcmp(bytes.data() + bytes.size() - trailer, kTrailerTag, sizeof kTrailerTag) != 0)
    throw std::invalid_argument("checkpoint " + file.string() +
                                ": no checksum at its end (cut short, or written by an older "
                                "aspi-dem); run again without --resume");
  std::uint64_t stored = 0;
  std::memcpy(&stored, bytes.data() + bytes.size() - sizeof stored, sizeof stored);
  bytes.resize(bytes.size() - trailer);
  if (core::fnv1a64_bytes(bytes.data(), bytes.size()) != stored)
    throw std::invalid_argument("checkpoint " + file.string() +
                                ": damaged (its checksum does not match its content); run again "
                                "without --resume");
  return bytes;
}

}  // namespace aspi::dem
