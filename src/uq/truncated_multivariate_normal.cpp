// A multivariate normal (fitted values, standard deviations, correlations) truncated to bounds.
#include "uq/truncated_multivariate_normal.hpp"

#include <cmath>
#include <stdexcept>

#include "uq/normal_distribution.hpp"
#include "uq/sample_stream.hpp"

namespace aspi::uq {

TruncatedMultivariateNormal::TruncatedMultivariateNormal(
    std::vector<std::string> names, std::vector<double> mean, std::vector<double> sd,
    const Eigen::MatrixXd& correlation, std::vector<double> lower, std::vector<double> upper)
    : names_(std::move(names)),
      mean_(std::move(mean)),
      sd_(std::move(sd)),
      lower_(std::move(lower)),
      upper_(std::move(upper)),
      copula_(correlation) {
  const std::size_t n = mean_.size();
  if (names_.size() != n || sd_.size() != n || lower_.size() != n || upper_.size() != n ||
      copula_.size() != n)
    throw std::invalid_argument("multivariate normal: sizes of the parameter lists differ");
  for (std::size_t j = 0; j < n; ++j) {
    if (!(sd_[j] > 0.0) || !std::isfinite(sd_[j]))
      throw std::invalid_argument("parameter '" + names_[j] +
                                  "': its standard deviation must be finite and > 0");
    if (!(lower_[j] < upper_[j]) || !(mean_[j] >= lower_[j] && mean_[j] <= upper_[j]))
      throw std::invalid_argument("parameter '" + names_[j] +
                                  "': bounds must satisfy lower < upper with the mean inside");
  }
}

std::vector<double> TruncatedMultivariateNormal::from_independent(const Eigen::VectorXd& y) const {
  const Eigen::VectorXd z = copula_.correlate(y);
  std::vector<double> x(mean_.size());
  for (std::size_t j = 0; j < x.size(); ++j) x[j] = mean_[j] + sd_[j] * z(Eigen::Index(j));
  return x;
}

bool TruncatedMultivariateNormal::inside(const std::vector<double>& x) const {
  for (std::size_t j = 0; j < x.size(); ++j)
    if (x[j] < lower_[j] || x[j] > upper_[j]) return false;
  return true;
}

std::vector<double> TruncatedMultivariateNormal::sample(std::uint64_t seed, std::uint64_t i,
                                                        std::uint64_t first) const {
  const std::size_t n = mean_.size();
  Eigen::VectorXd y(static_cast<Eigen::Index>(n));
  for (std::uint64_t k = 0; k < kMaxAttempts; ++k) {
    for (std::size_t j = 0; j < n; ++j)
      y(Eigen::Index(j)) = normal_quantile(uniform01(seed, i, first + k * n + j));
    std::vector<double> x = from_independent(y);
    if (inside(x)) return x;
  }
  throw std::runtime_error(
      "the parameter bounds hold less than about 1e-4 of the fit's normal: "
      "10000 draws all fell outside them");
}

}  // namespace aspi::uq
