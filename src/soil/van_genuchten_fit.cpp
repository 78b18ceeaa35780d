// Least-squares fit of the van Genuchten curve to measured (s, S_r) pairs (docs/theory.md section
// 1).
#include "soil/van_genuchten_fit.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace aspi::soil {

namespace {

// Search box in log space. Index 0: ln a [1/Pa]; 1: ln n (free) or ln(n - 1) (Mualem);
// 2: ln m (free only).
struct Box {
  Eigen::VectorXd lo;
  Eigen::VectorXd hi;
};

Box make_box(bool mualem) {
  Box b;
  if (mualem) {
    b.lo = Eigen::Vector2d(std::log(1e-9), std::log(1e-3));
    b.hi = Eigen::Vector2d(std::log(1e-1), std::log(20.0));
  } else {
    b.lo = Eigen::Vector3d(std::log(1e-9), std::log(0.02), std::log(1e-3));
    b.hi = Eigen::Vector3d(std::log(1e-1), std::log(20.0), std::log(10.0));
  }
  return b;
}

VanGenuchten curve_of(const Eigen::VectorXd& q, bool mualem) {
  VanGenuchten c{};
  c.a = std::exp(q[0]);
  if (mualem) {
    c.n = 1.0 + std::exp(q[1]);
    c.m = 1.0 - 1.0 / c.n;
  } else {
    c.n = std::exp(q[1]);
    c.m = std::exp(q[2]);
  }
  return c;
}

Eigen::VectorXd residuals(const Eigen::VectorXd& q, bool mualem,
                          const std::vector<std::pair<double, double>>& data) {
  const VanGenuchten c = curve_of(q, mualem);
  Eigen::VectorXd r(static_cast<Eigen::Index>(data.size()));
  for (std::size_t i = 0; i < data.size(); ++i) {
    r[static_cast<Eigen::Index>(i)] = c.degree_of_saturation(data[i].first) - data[i].second;
  }
  return r;
}

Eigen::VectorXd clamp_to(const Eigen::VectorXd& q, const Box& b) {
  return q.cwiseMax(b.lo).cwiseMin(b.hi);
}

// Levenberg-Marquardt (Marquardt scaling, Nielsen's damping update) with a central-difference
// Jacobian; steps are projected onto the box. Returns the sum of squared residuals at q.
double levenberg_marquardt(Eigen::VectorXd& q, bool mualem, const Box& box,
                           const std::vector<std::pair<double, double>>& data) {
  const Eigen::Index np = q.size();
  Eigen::VectorXd r = residuals(q, mualem, data);
  double sse = r.squaredNorm();
  double lambda = 1e-3;
  double nu = 2.0;
  for (int it = 0; it < 300; ++it) {
    Eigen::MatrixXd J(r.size(), np);
    for (Eigen::Index k = 0; k < np; ++k) {
      const double h = 1e-6;
      Eigen::VectorXd qp = q;
      Eigen::VectorXd qm = q;
      qp[k] += h;
      qm[k] -= h;
      J.col(k) = (residuals(qp, mualem, data) - residuals(qm, mualem, data)) / (2.0 * h);
    }
    const Eigen::MatrixXd JtJ = J.transpose() * J;
    const Eigen::VectorXd g = J.transpose() * r;
    if (g.lpNorm<Eigen::Infinity>() < 1e-15) {
      break;
    }
    Eigen::MatrixXd A = JtJ;
    for (Eigen::Index k = 0; k < np; ++k) {
      A(k, k) += lambda * (JtJ(k, k) + 1e-12);
    }
    const Eigen::VectorXd step = A.ldlt().solve(-g);
    const Eigen::VectorXd q_new = clamp_to(q + step, box);
    const Eigen::VectorXd r_new = residuals(q_new, mualem, data);
    const double sse_new = r_new.squaredNorm();
    const Eigen::VectorXd dq = q_new - q;
    const double predicted = -(2.0 * g.dot(dq) + dq.dot(JtJ * dq));
    if (std::isfinite(sse_new) && sse_new < sse) {
      const double rho = predicted > 0.0 ? (sse - sse_new) / predicted : 1.0;
      const bool converged = (sse - sse_new) <= 1e-14 * (sse + 1e-30) || dq.norm() < 1e-12;
      q = q_new;
      r = r_new;
      sse = sse_new;
      lambda *= std::max(1.0 / 3.0, 1.0 - std::pow(2.0 * rho - 1.0, 3));
      nu = 2.0;
      if (converged) {
        break;
      }
    } else {
      lambda *= nu;
      nu *= 2.0;
      if (lambda > 1e12) {
        break;
      }
    }
  }
  return sse;
}

}  // namespace

VanGenuchten fit_van_genuchten(const std::vector<std::pair<double, double>>& s_Sr, bool mualem) {
  std::size_t informative = 0;
  for (const auto& [s, S_r] : s_Sr) {
    if (!(s >= 0.0 && std::isfinite(s))) {
      throw std::invalid_argument("fit_van_genuchten: suctions must be finite and >= 0");
    }
    if (!(S_r > 0.0 && S_r <= 1.0)) {
      throw std::invalid_argument("fit_van_genuchten: degrees of saturation must lie in (0, 1]");
    }
    if (s > 0.0) {
      ++informative;
    }
  }
  const std::size_t n_free = mualem ? 2 : 3;
  if (informative < n_free) {
    throw std::invalid_argument(
        "fit_van_genuchten: need at least as many points with s > 0 as free parameters");
  }

  const Box box = make_box(mualem);
  const double a_starts[] = {1e-7, 1e-6, 1e-5, 1e-4, 1e-3, 1e-2};  // [1/Pa]
  const double n_starts[] = {0.3, 1.2, 1.6, 2.5, 5.0};
  const double m_starts[] = {0.05, 0.3, 1.0, 3.0};

  Eigen::VectorXd best;
  double best_sse = std::numeric_limits<double>::infinity();
  auto try_start = [&](Eigen::VectorXd q) {
    q = clamp_to(q, box);
    const double sse = levenberg_marquardt(q, mualem, box, s_Sr);
    if (sse < best_sse) {
      best_sse = sse;
      best = q;
    }
  };
  for (const double a0 : a_starts) {
    for (const double n0 : n_starts) {
      if (mualem) {
        if (n0 <= 1.0) {
          continue;
        }
        try_start(Eigen::Vector2d(std::log(a0), std::log(n0 - 1.0)));
      } else {
        for (const double m0 : m_starts) {
          try_start(Eigen::Vector3d(std::log(a0), std::log(n0), std::log(m0)));
        }
      }
    }
  }
  return curve_of(best, mualem);
}

}  // namespace aspi::soil
