// Exceedance intervals against tabulated values and coverage; quantiles against order statistics.
#include <gtest/gtest.h>

#include <cmath>

#include "uq/sample_statistics.hpp"
#include "uq/sample_stream.hpp"

namespace aspi::uq {
namespace {

TEST(SampleStatistics, WilsonAndClopperPearsonAgainstHandValues) {
  // 5 of 100 at 95 %: Wilson (0.02154, 0.11175) from its formula by hand; Clopper-Pearson
  // (0.01643, 0.11284) from the beta quantiles (Brown, Cai & DasGupta 2001 tabulate the same form).
  const Proportion w = wilson_interval(5, 100, 0.95);
  EXPECT_NEAR(w.low, 0.02154, 5e-5);
  EXPECT_NEAR(w.high, 0.11175, 5e-5);
  const Proportion c = clopper_pearson_interval(5, 100, 0.95);
  EXPECT_NEAR(c.low, 0.01643, 5e-5);
  EXPECT_NEAR(c.high, 0.11284, 5e-5);
  // 0 of n: Clopper-Pearson's upper bound is 1 - (alpha/2)^(1/n).
  const Proportion z = clopper_pearson_interval(0, 200, 0.95);
  EXPECT_EQ(z.low, 0.0);
  EXPECT_NEAR(z.high, 1 - std::pow(0.025, 1.0 / 200), 1e-9);
}

TEST(SampleStatistics, WilsonIntervalCoversNearItsLevel) {
  // 2000 simulated studies of n = 400 Bernoulli(0.03) trials: coverage of the 95 % interval
  // lies within 0.93-0.97 (Brown, Cai & DasGupta 2001, fig. 4, for n p = 12).
  const double p = 0.03;
  const std::size_t n = 400, studies = 2000;
  std::size_t covered = 0;
  for (std::size_t s = 0; s < studies; ++s) {
    std::size_t k = 0;
    for (std::size_t t = 0; t < n; ++t) k += uniform01(8, s, t) < p;
    const Proportion w = wilson_interval(k, n, 0.95);
    covered += w.low <= p && p <= w.high;
  }
  EXPECT_GT(double(covered) / studies, 0.93);
  EXPECT_LT(double(covered) / studies, 0.97);
}

TEST(SampleStatistics, MeanStdQuantile) {
  const std::vector<double> x = {4, 1, 3, 2, 5};
  EXPECT_DOUBLE_EQ(mean(x), 3.0);
  EXPECT_DOUBLE_EQ(standard_deviation(x), std::sqrt(2.5));
  EXPECT_DOUBLE_EQ(quantile(x, 0.5), 3.0);
  EXPECT_DOUBLE_EQ(quantile(x, 0.25), 2.0);
  EXPECT_DOUBLE_EQ(quantile(x, 0.9), 4.6);
  EXPECT_THROW(quantile({}, 0.5), std::invalid_argument);
}

}  // namespace
}  // namespace aspi::uq
