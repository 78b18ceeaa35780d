// aspi-dem checkpoint files: atomic write with an FNV-1a 64 trailer, and its check on reading.
#include "dem/checkpoint_file.hpp"

#include <cstring>
#include <fstream>
#include <iterator>

#include "dem/checksum.hpp"

namespace aspi::dem {

namespace {
constexpr char kTrailerTag[8] = {'A', 'D', 'E', 'M', 'S', 'U', 'M', '1'};
}  // namespace

void write_checked_checkpoint(const std::filesystem::path& file, const std::string& bytes) {
  const std::uint64_t sum = fnv1a64(bytes.data(), bytes.size());
  const std::filesystem::path tmp = file.string() + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary);
    f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    f.write(kTrailerTag, sizeof kTrailerTag);
    f.write(reinterpret_cast<const char*>(&sum), sizeof sum);
    if (!f) throw std::runtime_error("cannot write " + tmp.string());
  }
  std::filesystem::rename(tmp, file);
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
  if (fnv1a64(bytes.data(), bytes.size()) != stored)
    throw std::invalid_argument("checkpoint " + file.string() +
                                ": damaged (its checksum does not match its content); run again "
                                "without --resume");
  return bytes;
}

}  // namespace aspi::dem
