// The copula reproduces its correlations; the truncated fit normal matches closed-form moments.
#include <gtest/gtest.h>

#include <cmath>

#include "uq/gaussian_copula.hpp"
#include "uq/normal_distribution.hpp"
#include "uq/sample_stream.hpp"
#include "uq/truncated_multivariate_normal.hpp"

namespace aspi::uq {
namespace {

double correlation(const std::vector<double>& a, const std::vector<double>& b) {
  const double n = double(a.size());
  double ma = 0, mb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) ma += a[i] / n, mb += b[i] / n;
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return sab / std::sqrt(saa * sbb);
}

TEST(GaussianCopula, ReproducesTheRequestedCorrelations) {
  Eigen::MatrixXd R(3, 3);
  R << 1.0, 0.6, -0.3, 0.6, 1.0, 0.2, -0.3, 0.2, 1.0;
  const GaussianCopula copula(R);
  const std::size_t n = 20000;
  std::vector<std::vector<double>> z(3, std::vector<double>(n));
  for (std::size_t i = 0; i < n; ++i) {
    Eigen::VectorXd y(3);
    for (int j = 0; j < 3; ++j) y(j) = normal_quantile(uniform01(11, i, std::uint64_t(j)));
    const Eigen::VectorXd c = copula.correlate(y);
    for (int j = 0; j < 3; ++j) z[std::size_t(j)][i] = c(j);
  }
  for (int a = 0; a < 3; ++a)
    for (int b = a + 1; b < 3; ++b) {
      // 4 standard errors of a sample correlation, (1 - r^2) / sqrt(n).
      const double r = R(a, b);
      EXPECT_NEAR(correlation(z[std::size_t(a)], z[std::size_t(b)]), r,
                  4 * (1 - r * r) / std::sqrt(double(n)))
          << a << "," << b;
    }
}

TEST(GaussianCopula, RejectsAMatrixThatIsNotPositiveDefinite) {
  Eigen::MatrixXd R(3, 3);
  R << 1.0, 0.9, -0.9, 0.9, 1.0, 0.9, -0.9, 0.9, 1.0;  // a=b, b=c but a=-c: impossible
  try {
    GaussianCopula c(R);
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("not positive definite"), std::string::npos) << e.what();
  }
  Eigen::MatrixXd S = Eigen::MatrixXd::Identity(2, 2);
  S(0, 1) = 0.5;
  EXPECT_THROW(GaussianCopula{S}, std::invalid_argument);  // not symmetric
  S(1, 0) = 0.5;
  S(1, 1) = 2.0;
  EXPECT_THROW(GaussianCopula{S}, std::invalid_argument);  // not a unit diagonal
}

TEST(TruncatedMultivariateNormal, HalfTruncationGivesTheClosedFormMeans) {
  // x1 ~ N(10, 2) cut at its mean, x2 ~ N(5, 1) with correlation 0.5 and no active bound:
  // E[x1 | x1 > 10] = 10 + 2 sqrt(2/pi), E[x2 | x1 > 10] = 5 + 0.5 * 1 * sqrt(2/pi).
  Eigen::MatrixXd R(2, 2);
  R << 1.0, 0.5, 0.5, 1.0;
  const TruncatedMultivariateNormal d({"a", "b"}, {10.0, 5.0}, {2.0, 1.0}, R, {10.0, -1e9},
                                      {1e9, 1e9});
  const std::size_t n = 20000;
  double m1 = 0, m2 = 0, lowest = 1e9;
  for (std::size_t i = 0; i < n; ++i) {
    const auto x = d.sample(5, i, 0);
    m1 += x[0] / n;
    m2 += x[1] / n;
    lowest = std::min(lowest, x[0]);
  }
  const double k = std::sqrt(2.0 / M_PI);
  // Standard deviations of the two conditional distributions: 2 sqrt(1 - 2/pi) and
  // sqrt(1 - 0.25 * 2/pi); 4 standard errors.
  EXPECT_NEAR(m1, 10.0 + 2.0 * k, 4 * 2.0 * std::sqrt(1 - 2 / M_PI) / std::sqrt(double(n)));
  EXPECT_NEAR(m2, 5.0 + 0.5 * k, 4 * std::sqrt(1 - 0.5 / M_PI) / std::sqrt(double(n)));
  EXPECT_GE(lowest, 10.0);
  // Reproducible from (seed, index).
  EXPECT_EQ(d.sample(5, 17, 0), d.sample(5, 17, 0));
}

TEST(TruncatedMultivariateNormal, ReportsBoundsThatHoldNoProbability) {
  const Eigen::MatrixXd R = Eigen::MatrixXd::Identity(1, 1);
  // Bounds [mean, mean + 1 sd] hold 34 % of the normal: drawn.
  const TruncatedMultivariateNormal ok({"k_t"}, {1.0}, {1e-3}, R, {1.0}, {1.001});
  EXPECT_NO_THROW(ok.sample(1, 0, 0));
  // Bounds [mean, mean + 1e-6 sd] hold 4e-7 of it: 10,000 draws miss, and the error says so.
  const TruncatedMultivariateNormal far({"k_t"}, {1.0}, {1e-3}, R, {1.0}, {1.0 + 1e-9});
  EXPECT_THROW(far.sample(1, 0, 0), std::runtime_error);
}

}  // namespace
}  // namespace aspi::uq
