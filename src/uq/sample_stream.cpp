// Counter-based uniform numbers: SplitMix64 finaliser over (seed, sample, coordinate).
#include "uq/sample_stream.hpp"

namespace aspi::uq {

namespace {

std::uint64_t mix(std::uint64_t z) {
  // SplitMix64 finaliser (Steele, Lea & Flood 2014, "Fast splittable pseudorandom number
  // generators"): a bijection of 64-bit words with full avalanche.
  z += 0x9E3779B97F4A7C15ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

}  // namespace

std::uint64_t counter_hash(std::uint64_t seed, std::uint64_t sample, std::uint64_t coordinate) {
  // Chained so that each counter passes through a full mix before the next is added.
  return mix(mix(mix(seed) ^ sample) ^ coordinate);
}

double uniform01(std::uint64_t seed, std::uint64_t sample, std::uint64_t coordinate) {
  // The top 53 bits, centred in their cell: never exactly 0 or 1.
  const std::uint64_t bits = counter_hash(seed, sample, coordinate) >> 11;
  return (static_cast<double>(bits) + 0.5) * (1.0 / 9007199254740992.0);
}

}  // namespace aspi::uq
