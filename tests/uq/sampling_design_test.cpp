// Sampling designs: every point a function of (seed, index); Latin hypercube strata each filled
// once.
#include <gtest/gtest.h>

#include <set>

#include "uq/sample_stream.hpp"
#include "uq/sampling_design.hpp"

namespace aspi::uq {
namespace {

TEST(SampleStream, SameCountersSameNumberInAnyOrder) {
  const double a = uniform01(7, 123, 4);
  for (int k = 0; k < 100; ++k) (void)uniform01(7, std::uint64_t(k), 4);  // other draws between
  EXPECT_EQ(a, uniform01(7, 123, 4));
  EXPECT_NE(a, uniform01(8, 123, 4));
  EXPECT_NE(a, uniform01(7, 124, 4));
  EXPECT_NE(a, uniform01(7, 123, 5));
  for (std::uint64_t i = 0; i < 10000; ++i) {
    const double u = uniform01(1, i, 0);
    ASSERT_GT(u, 0.0);
    ASSERT_LT(u, 1.0);
  }
}

TEST(SamplingDesign, RoundRobinOverRanksGivesTheSamePoints) {
  for (auto method : {SamplingMethod::monte_carlo, SamplingMethod::latin_hypercube}) {
    const SamplingDesign one(method, 42, 50, 3);
    // Two "ranks", each with its own design object, drawing i = rank, rank + 2, ... backwards.
    for (std::size_t rank = 0; rank < 2; ++rank) {
      const SamplingDesign mine(method, 42, 50, 3);
      for (std::size_t i = 50 - 2 + rank; i < 50; i -= 2) {
        EXPECT_EQ(one.point(i), mine.point(i)) << sampling_method_name(method) << " " << i;
        if (i < 2) break;
      }
    }
  }
}

TEST(SamplingDesign, LatinHypercubeFillsEachStratumOnce) {
  const std::size_t n = 97;
  const SamplingDesign d(SamplingMethod::latin_hypercube, 3, n, 4);
  for (std::size_t c = 0; c < 4; ++c) {
    std::set<std::size_t> strata;
    for (std::size_t i = 0; i < n; ++i) strata.insert(std::size_t(d.uniform(i, c) * double(n)));
    EXPECT_EQ(strata.size(), n) << "coordinate " << c;
  }
  // Different coordinates are permuted differently.
  int same = 0;
  for (std::size_t i = 0; i < n; ++i)
    same += std::size_t(d.uniform(i, 0) * n) == std::size_t(d.uniform(i, 1) * n);
  EXPECT_LT(same, 10);
}

TEST(SamplingDesign, RejectsUnknownMethodAndNoSamples) {
  EXPECT_THROW(sampling_method_from_name("sobol_sequence"), std::invalid_argument);
  EXPECT_THROW(SamplingDesign(SamplingMethod::monte_carlo, 1, 0, 2), std::invalid_argument);
}

}  // namespace
}  // namespace aspi::uq
