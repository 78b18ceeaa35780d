// Monte Carlo and Latin hypercube designs whose every point is a function of (seed, index).
#include "uq/sampling_design.hpp"

#include <stdexcept>
#include <utility>

#include "uq/sample_stream.hpp"

namespace aspi::uq {

namespace {

// Counter streams of the permutations, apart from those of the points (sample index = d).
constexpr std::uint64_t kPermutationStream = 0x4C48535045524DULL;

}  // namespace

SamplingMethod sampling_method_from_name(const std::string& name) {
  if (name == "monte_carlo") return SamplingMethod::monte_carlo;
  if (name == "latin_hypercube") return SamplingMethod::latin_hypercube;
  throw std::invalid_argument("unknown sampling method '" + name +
                              "' (expected monte_carlo or latin_hypercube)");
}

std::string sampling_method_name(SamplingMethod method) {
  return method == SamplingMethod::monte_carlo ? "monte_carlo" : "latin_hypercube";
}

SamplingDesign::SamplingDesign(SamplingMethod method, std::uint64_t seed, std::size_t samples,
                               std::size_t dimensions)
    : method_(method), seed_(seed), samples_(samples), dimensions_(dimensions) {
  if (samples == 0) throw std::invalid_argument("a sampling design needs at least one sample");
  if (method != SamplingMethod::latin_hypercube) return;
  if (samples > 0xFFFFFFFFULL) throw std::invalid_argument("too many Latin hypercube samples");
  permutations_.resize(dimensions);
  for (std::size_t d = 0; d < dimensions; ++d) {
    auto& p = permutations_[d];
    p.resize(samples);
    for (std::size_t i = 0; i < samples; ++i) p[i] = static_cast<std::uint32_t>(i);
    // Fisher-Yates (Knuth, TAOCP vol. 2, algorithm 3.4.2 P), its draws counters of (seed, d, k).
    for (std::size_t k = samples - 1; k > 0; --k) {
      const double u = uniform01(seed ^ kPermutationStream, d, k);
      std::size_t j = static_cast<std::size_t>(u * static_cast<double>(k + 1));
      if (j > k) j = k;  // u < 1, but u (k + 1) may round up to k + 1
      std::swap(p[k], p[j]);
    }
  }
}

double SamplingDesign::uniform(std::size_t i, std::size_t d) const {
  if (i >= samples_ || d >= dimensions_) throw std::out_of_range("sampling design index");
  const double u = uniform01(seed_, i, d);
  if (method_ == SamplingMethod::monte_carlo) return u;
  return (static_cast<double>(permutations_[d][i]) + u) / static_cast<double>(samples_);
}

std::vector<double> SamplingDesign::point(std::size_t i) const {
  std::vector<double> u(dimensions_);
  for (std::size_t d = 0; d < dimensions_; ++d) u[d] = uniform(i, d);
  return u;
}

}  // namespace aspi::uq
