// A multivariate normal (fitted values, standard deviations, correlations) truncated to bounds.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "uq/gaussian_copula.hpp"

namespace aspi::uq {

/// N(mean, D R D) with D = diag(sd), restricted to lower <= x <= upper componentwise: the
/// parameter uncertainty of a least-squares fit (the fitted values and their asymptotic
/// covariance, Seber & Wild 1989 ch. 5) kept inside the parameter bounds. Drawn by rejection:
/// attempt k of sample i uses the counters (seed, i, first + k n + j), so a sample is still a
/// function of (seed, i) alone.
class TruncatedMultivariateNormal {
 public:
  TruncatedMultivariateNormal(std::vector<std::string> names, std::vector<double> mean,
                              std::vector<double> sd, const Eigen::MatrixXd& correlation,
                              std::vector<double> lower, std::vector<double> upper);

  /// Sample i; throws std::runtime_error when 10,000 attempts all fall outside the bounds.
  /// `first_coordinate` is the first counter this input group owns.
  std::vector<double> sample(std::uint64_t seed, std::uint64_t i,
                             std::uint64_t first_coordinate) const;
  /// Sample from given standard normals y (no truncation check): mean + D L y.
  std::vector<double> from_independent(const Eigen::VectorXd& y) const;
  bool inside(const std::vector<double>& x) const;

  const std::vector<std::string>& names() const { return names_; }
  std::size_t size() const { return mean_.size(); }
  static constexpr std::uint64_t kMaxAttempts = 10000;

 private:
  std::vector<std::string> names_;
  std::vector<double> mean_, sd_, lower_, upper_;
  GaussianCopula copula_;
};

}  // namespace aspi::uq
