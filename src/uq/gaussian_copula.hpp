// Correlated standard normals from independent ones: the Cholesky factor of a correlation matrix.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

namespace aspi::uq {

/// A Gaussian copula (Nataf 1962; Liu & Der Kiureghian 1986): z = L y with R = L L^T, y
/// independent standard normals. The correlation is that of the normals z; for non-normal
/// marginals the correlation of the inputs themselves is slightly smaller in magnitude (Liu & Der
/// Kiureghian 1986), which docs/uq.md states.
class GaussianCopula {
 public:
  /// Checks that R is square, symmetric (to 1e-12), has a unit diagonal, entries in [-1, 1],
  /// and is positive definite (its Cholesky factor exists and its smallest eigenvalue exceeds
  /// 1e-10). Throws std::invalid_argument naming what fails, e.g. the smallest eigenvalue.
  explicit GaussianCopula(const Eigen::MatrixXd& correlation);

  /// Correlated standard normals z = L y.
  Eigen::VectorXd correlate(const Eigen::VectorXd& independent) const;
  std::size_t size() const { return static_cast<std::size_t>(L_.rows()); }
  const Eigen::MatrixXd& factor() const { return L_; }

 private:
  Eigen::MatrixXd L_;
};

}  // namespace aspi::uq
