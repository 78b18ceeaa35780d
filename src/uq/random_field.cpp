// A stationary 1D Gaussian random field along the line by a discrete Karhunen-Loeve expansion.
#include "uq/random_field.hpp"

#include <cmath>
#include <stdexcept>

namespace aspi::uq {

FieldCovariance field_covariance_from_name(const std::string& name) {
  if (name == "exponential") return FieldCovariance::exponential;
  if (name == "squared_exponential") return FieldCovariance::squared_exponential;
  throw std::invalid_argument("unknown field covariance '" + name +
                              "' (expected exponential or squared_exponential)");
}

double field_correlation(FieldCovariance kind, double dx, double theta) {
  const double r = std::abs(dx) / theta;
  return kind == FieldCovariance::exponential ? std::exp(-r) : std::exp(-r * r);
}

RandomField1d::RandomField1d(std::vector<double> positions, FieldCovariance kind, double theta,
                             double energy)
    : positions_(std::move(positions)) {
  const Eigen::Index n = Eigen::Index(positions_.size());
  if (n == 0) throw std::invalid_argument("a random field needs at least one point");
  if (!(theta > 0.0) || !std::isfinite(theta))
    throw std::invalid_argument("a random field's correlation length must be finite and > 0");
  if (!(energy > 0.0 && energy <= 1.0))
    throw std::invalid_argument("a random field's energy fraction must lie in (0, 1]");
  Eigen::MatrixXd C(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j)
      C(i, j) = field_correlation(kind, positions_[i] - positions_[j], theta);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(C);
  if (eig.info() != Eigen::Success)
    throw std::runtime_error("random field: the eigen-decomposition of its correlation failed");
  // Eigenvalues ascend; keep the largest (positive) ones until `energy` of the trace.
  const double trace = double(n);
  double kept = 0.0;
  Eigen::Index m = 0;
  while (m < n && kept < energy * trace) {
    const double lambda = eig.eigenvalues()(n - 1 - m);
    if (!(lambda > 1e-12 * trace)) break;
    kept += lambda;
    ++m;
  }
  if (m == 0) m = 1;
  basis_.resize(n, m);
  for (Eigen::Index k = 0; k < m; ++k) {
    const double lambda = std::max(0.0, eig.eigenvalues()(n - 1 - k));
    basis_.col(k) = std::sqrt(lambda) * eig.eigenvectors().col(n - 1 - k);
  }
  for (Eigen::Index j = 0; j < n; ++j) {
    const double s = basis_.row(j).norm();
    if (!(s > 0.0)) throw std::runtime_error("random field: a point carries no variance");
    basis_.row(j) /= s;
  }
}

std::vector<double> RandomField1d::realise(const Eigen::VectorXd& xi) const {
  if (xi.size() != basis_.cols())
    throw std::invalid_argument("random field: wrong number of standard normals");
  const Eigen::VectorXd g = basis_ * xi;
  return std::vector<double>(g.data(), g.data() + g.size());
}

double RandomField1d::model_correlation(std::size_t a, std::size_t b) const {
  return basis_.row(Eigen::Index(a)).dot(basis_.row(Eigen::Index(b)));
}

}  // namespace aspi::uq
