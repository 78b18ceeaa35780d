// A stationary 1D Gaussian random field along the line by a discrete Karhunen-Loeve expansion.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

namespace aspi::uq {

enum class FieldCovariance {
  exponential,         ///< rho(dx) = exp(-|dx| / theta)
  squared_exponential  ///< rho(dx) = exp(-(dx / theta)^2)
};

/// `exponential` or `squared_exponential`; throws std::invalid_argument otherwise.
FieldCovariance field_covariance_from_name(const std::string& name);

/// The correlation of two points a distance dx (m) apart, correlation length theta (m) > 0.
double field_correlation(FieldCovariance kind, double dx, double theta);

/// A unit-variance Gaussian field g(x) on given points x_j (m, along the line): the discrete
/// Karhunen-Loeve expansion (Ghanem & Spanos 1991, ch. 2), g = sum_k sqrt(lambda_k) phi_k xi_k
/// over the eigenpairs of the points' correlation matrix, the largest first, as many as carry
/// `energy` of its trace. Truncation lowers the variance at each point; each point is scaled by
/// 1/sqrt(sum_k lambda_k phi_k(x_j)^2) so that its marginal stays standard normal (the
/// correlation between points then matches the target to within the truncated energy).
class RandomField1d {
 public:
  RandomField1d(std::vector<double> positions, FieldCovariance kind, double correlation_length,
                double energy = 0.99);

  std::size_t terms() const { return static_cast<std::size_t>(basis_.cols()); }
  std::size_t points() const { return positions_.size(); }
  /// The field for `terms()` independent standard normals xi.
  std::vector<double> realise(const Eigen::VectorXd& xi) const;
  /// The correlation the truncated, rescaled expansion gives between points a and b.
  double model_correlation(std::size_t a, std::size_t b) const;
  const std::vector<double>& positions() const { return positions_; }

 private:
  std::vector<double> positions_;
  Eigen::MatrixXd basis_;  ///< points x terms: sqrt(lambda_k) phi_k(x_j) / s_j
};

}  // namespace aspi::uq
