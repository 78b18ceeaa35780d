// Correlated standard normals from independent ones: the Cholesky factor of a correlation matrix.
#include "uq/gaussian_copula.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace aspi::uq {

GaussianCopula::GaussianCopula(const Eigen::MatrixXd& R) {
  const Eigen::Index n = R.rows();
  if (n == 0 || R.cols() != n) throw std::invalid_argument("a correlation matrix must be square");
  for (Eigen::Index i = 0; i < n; ++i) {
    if (std::abs(R(i, i) - 1.0) > 1e-12) {
      std::ostringstream o;
      o << "correlation matrix: diagonal entry " << i + 1 << " is " << R(i, i) << ", not 1";
      throw std::invalid_argument(o.str());
    }
    for (Eigen::Index j = 0; j < n; ++j) {
      if (!std::isfinite(R(i, j)) || std::abs(R(i, j)) > 1.0) {
        std::ostringstream o;
        o << "correlation matrix: entry (" << i + 1 << ", " << j + 1 << ") = " << R(i, j)
          << " lies outside [-1, 1]";
        throw std::invalid_argument(o.str());
      }
      if (std::abs(R(i, j) - R(j, i)) > 1e-12) {
        std::ostringstream o;
        o << "correlation matrix is not symmetric: entries (" << i + 1 << ", " << j + 1 << ") and ("
          << j + 1 << ", " << i + 1 << ") differ";
        throw std::invalid_argument(o.str());
      }
    }
  }
  const double smallest = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(R).eigenvalues()(0);
  Eigen::LLT<Eigen::MatrixXd> llt(R);
  if (llt.info() != Eigen::Success || !(smallest > 1e-10)) {
    std::ostringstream o;
    o << "correlation matrix is not positive definite (smallest eigenvalue " << smallest
      << "): the correlations contradict each other";
    throw std::invalid_argument(o.str());
  }
  L_ = llt.matrixL();
}

Eigen::VectorXd GaussianCopula::correlate(const Eigen::VectorXd& y) const {
  if (y.size() != L_.rows()) throw std::invalid_argument("copula: wrong number of normals");
  return L_ * y;
}

}  // namespace aspi::uq
