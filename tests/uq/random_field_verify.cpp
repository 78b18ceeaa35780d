// The Karhunen-Loeve field reproduces its target covariance along the line from a fixed seed.
#include <gtest/gtest.h>

#include <cmath>

#include "uq/normal_distribution.hpp"
#include "uq/random_field.hpp"
#include "uq/sample_stream.hpp"

namespace aspi::uq {
namespace {

struct Moments {
  std::vector<double> var;      ///< per point
  std::vector<double> cov_lag;  ///< averaged over pairs at lag k points
};

Moments sample_moments(const RandomField1d& f, std::size_t n, std::vector<std::size_t> lags) {
  const std::size_t m = f.points();
  Moments out{std::vector<double>(m, 0.0), std::vector<double>(lags.size(), 0.0)};
  Eigen::VectorXd xi(static_cast<Eigen::Index>(f.terms()));
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < f.terms(); ++k)
      xi(Eigen::Index(k)) = normal_quantile(uniform01(99, i, k));
    const auto g = f.realise(xi);
    for (std::size_t j = 0; j < m; ++j) out.var[j] += g[j] * g[j] / double(n);
    for (std::size_t l = 0; l < lags.size(); ++l) {
      double s = 0.0;
      for (std::size_t j = 0; j + lags[l] < m; ++j) s += g[j] * g[j + lags[l]];
      out.cov_lag[l] += s / double(m - lags[l]) / double(n);
    }
  }
  return out;
}

std::vector<double> grid(double length, double step) {
  std::vector<double> x;
  for (double s = 0.0; s <= length + 1e-9; s += step) x.push_back(s);
  return x;
}

TEST(RandomField1d, ExponentialFieldMatchesItsCovariance) {
  const double theta = 20.0;  // m
  const RandomField1d f(grid(200.0, 2.0), FieldCovariance::exponential, theta, 0.99);
  const std::vector<std::size_t> lags = {1, 5, 10, 20};  // 2, 10, 20, 40 m
  const std::size_t n = 4000;
  const Moments m = sample_moments(f, n, lags);
  // Point variance: 1 by construction, sample error 4 sqrt(2/n) at 4 standard errors.
  for (double v : m.var) ASSERT_NEAR(v, 1.0, 4 * std::sqrt(2.0 / n));
  for (std::size_t l = 0; l < lags.size(); ++l) {
    const double target = field_correlation(FieldCovariance::exponential, 2.0 * lags[l], theta);
    // Truncation to 99 % of the energy changes the correlation by less than 0.03 at these lags,
    // the lag average of 4000 realisations adds under 0.03 (4 standard errors, 1/sqrt(n) each).
    EXPECT_NEAR(m.cov_lag[l], target, 0.06) << "lag " << 2.0 * lags[l] << " m";
    EXPECT_NEAR(f.model_correlation(50, 50 + lags[l]), target, 0.03) << "lag " << 2.0 * lags[l];
  }
}

TEST(RandomField1d, SquaredExponentialNeedsFewTermsAndMatches) {
  const double theta = 30.0;
  const RandomField1d f(grid(300.0, 5.0), FieldCovariance::squared_exponential, theta, 0.999);
  EXPECT_LT(f.terms(), 25u);  // a smooth field: few modes carry 99.9 % of the energy
  const std::vector<std::size_t> lags = {2, 4, 8};  // 10, 20, 40 m
  const Moments m = sample_moments(f, 4000, lags);
  for (std::size_t l = 0; l < lags.size(); ++l) {
    const double target =
        field_correlation(FieldCovariance::squared_exponential, 5.0 * lags[l], theta);
    EXPECT_NEAR(m.cov_lag[l], target, 0.06) << "lag " << 5.0 * lags[l] << " m";
    EXPECT_NEAR(f.model_correlation(20, 20 + lags[l]), target, 0.01);
  }
}

TEST(RandomField1d, RejectsBadCorrelationLength) {
  EXPECT_THROW(RandomField1d({0.0, 1.0}, FieldCovariance::exponential, 0.0), std::invalid_argument);
  EXPECT_THROW(field_covariance_from_name("matern"), std::invalid_argument);
}

}  // namespace
}  // namespace aspi::uq
