// Counter-based uniform numbers: the value of (seed, sample, coordinate) alone, in any order.
#pragma once

#include <cstdint>

namespace aspi::uq {

/// A uniform number in the open interval (0, 1) that depends only on the seed, the sample index
/// and the coordinate (a stateless counter-based generator: the SplitMix64 finaliser, Steele,
/// Lea & Flood 2014, applied to a hash of the three counters). Sample i is therefore the same
/// whatever the number of MPI ranks or the order in which samples are drawn.
double uniform01(std::uint64_t seed, std::uint64_t sample, std::uint64_t coordinate);

/// A 64-bit hash of the three counters (the raw value behind uniform01).
std::uint64_t counter_hash(std::uint64_t seed, std::uint64_t sample, std::uint64_t coordinate);

}  // namespace aspi::uq
