// Monte Carlo and Latin hypercube designs whose every point is a function of (seed, index).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace aspi::uq {

enum class SamplingMethod { monte_carlo, latin_hypercube };

/// `monte_carlo` or `latin_hypercube`; throws std::invalid_argument for another name.
SamplingMethod sampling_method_from_name(const std::string& name);
std::string sampling_method_name(SamplingMethod method);

/// A design of `samples` points in the unit hypercube of `dimensions` coordinates.
/// Monte Carlo: u_id = uniform01(seed, i, d). Latin hypercube (McKay, Beckman & Conover 1979):
/// u_id = (pi_d(i) + uniform01(seed, i, d)) / N, with pi_d a permutation of 0..N-1 drawn by
/// Fisher-Yates from counters of (seed, d) alone. A point therefore depends on the seed, its
/// index (and, for a Latin hypercube, N) only: never on how many ranks draw it or in what order.
class SamplingDesign {
 public:
  SamplingDesign(SamplingMethod method, std::uint64_t seed, std::size_t samples,
                 std::size_t dimensions);

  /// Coordinate d of point i, in (0, 1).
  double uniform(std::size_t i, std::size_t d) const;
  /// All coordinates of point i.
  std::vector<double> point(std::size_t i) const;

  SamplingMethod method() const { return method_; }
  std::uint64_t seed() const { return seed_; }
  std::size_t samples() const { return samples_; }
  std::size_t dimensions() const { return dimensions_; }

 private:
  SamplingMethod method_;
  std::uint64_t seed_;
  std::size_t samples_, dimensions_;
  std::vector<std::vector<std::uint32_t>> permutations_;  ///< Latin hypercube: one per coordinate
};

}  // namespace aspi::uq
