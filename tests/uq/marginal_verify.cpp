// Marginals reproduce their closed-form moments and CDF (Kolmogorov-Smirnov) from fixed seeds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "uq/marginal.hpp"
#include "uq/normal_distribution.hpp"
#include "uq/sample_statistics.hpp"
#include "uq/sampling_design.hpp"

namespace aspi::uq {
namespace {

TEST(NormalDistribution, QuantileInvertsTheCdf) {
  for (double p : {1e-12, 1e-6, 0.001, 0.02425, 0.1, 0.5, 0.7, 0.97575, 0.999, 1 - 1e-9})
    EXPECT_NEAR(normal_cdf(normal_quantile(p)), p, 1e-14 + 1e-12 * p) << p;
  EXPECT_NEAR(normal_quantile(0.975), 1.959963984540054, 1e-12);  // tabulated
  EXPECT_THROW(normal_quantile(0.0), std::domain_error);
}

// Kolmogorov-Smirnov distance of a sample from F.
double ks_distance(std::vector<double> x, const Marginal& m) {
  std::sort(x.begin(), x.end());
  const double n = double(x.size());
  double d = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double F = m.cdf(x[i]);
    d = std::max({d, double(i + 1) / n - F, F - double(i) / n});
  }
  return d;
}

std::vector<double> draw(const Marginal& m, SamplingMethod method, std::size_t n) {
  const SamplingDesign design(method, 2024, n, 1);
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i)
    x[i] = m.from_standard_normal(normal_quantile(design.uniform(i, 0)));
  return x;
}

struct Case {
  const char* name;
  Marginal marginal;
};

TEST(Marginal, MomentsAndKolmogorovSmirnovUnderMonteCarlo) {
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<Case> cases = {
      {"normal", Marginal::normal(18e3, 1.2e3)},
      {"lognormal", Marginal::lognormal(0.6, 0.18)},
      {"uniform", Marginal::uniform(0.8, 1.6)},
      {"truncated normal both", Marginal::truncated_normal(1.0, 0.5, 0.6, 2.0)},
      {"truncated normal lower", Marginal::truncated_normal(0.0, 1.0, 0.5, inf)},
  };
  const std::size_t n = 20000;
  for (const Case& c : cases) {
    const std::vector<double> x = draw(c.marginal, SamplingMethod::monte_carlo, n);
    const double sd = c.marginal.sd();
    // Mean: 4 standard errors. SD: 4 standard errors of s, sd sqrt((kurtosis - 1) / 4n), with a
    // kurtosis bound of 5 (that of lognormal COV 0.3 is 4.7).
    EXPECT_NEAR(mean(x), c.marginal.mean(), 4 * sd / std::sqrt(double(n))) << c.name;
    EXPECT_NEAR(standard_deviation(x), sd, 4 * sd * std::sqrt(4.0 / (4.0 * n))) << c.name;
    // KS critical value at a 0.1 % level: 1.95 / sqrt(n).
    EXPECT_LT(ks_distance(x, c.marginal), 1.95 / std::sqrt(double(n))) << c.name;
    for (double v : x) ASSERT_TRUE(std::isfinite(v)) << c.name;
  }
}

TEST(Marginal, LatinHypercubeIsCloserToTheCdfThanTheMonteCarloBound) {
  // Stratification puts exactly one point in each 1/n of probability: KS distance <= 1/n.
  const Marginal m = Marginal::lognormal(0.6, 0.18);
  const std::size_t n = 2000;
  EXPECT_LE(ks_distance(draw(m, SamplingMethod::latin_hypercube, n), m), 1.0 / n + 1e-9);
}

TEST(Marginal, TruncatedNormalStaysInItsBoundsInTheFarTails) {
  const Marginal m = Marginal::truncated_normal(0.0, 1.0, -0.5, 3.0);
  for (double z : {-8.2, -5.0, 0.0, 5.0, 8.2}) {
    const double x = m.from_standard_normal(z);
    EXPECT_GE(x, -0.5);
    EXPECT_LE(x, 3.0);
  }
  EXPECT_NEAR(m.from_standard_normal(-8.2), -0.5, 1e-6);
  EXPECT_NEAR(m.from_standard_normal(8.2), 3.0, 1e-6);
}

TEST(Marginal, RejectsBadParameters) {
  EXPECT_THROW(Marginal::normal(1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(Marginal::lognormal(-1.0, 0.1), std::invalid_argument);
  EXPECT_THROW(Marginal::uniform(2.0, 1.0), std::invalid_argument);
  EXPECT_THROW(Marginal::truncated_normal(0.0, 1.0, 1.0, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace aspi::uq
