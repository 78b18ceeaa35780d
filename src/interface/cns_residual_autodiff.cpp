// The CNS interface model's residual differentiated by forward-mode automatic differentiation:
// the reference of the hand-written Jacobian (docs/theory.md section 2).
#include "interface/cns_residual.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <unsupported/Eigen/AutoDiff>

namespace aspi::interface {

void cns_residual_autodiff(const CnsInterfaceParameters& p, const CnsStepConstants& c,
                           const CnsStepInput& in, const CnsVector& xv, CnsResidual& out) {
  using Ad = Eigen::AutoDiffScalar<CnsVector>;
  Eigen::Matrix<Ad, kCnsUnknowns, 1> x, R;
  for (int i = 0; i < kCnsUnknowns; ++i) x(i) = Ad(xv(i), kCnsUnknowns, i);
  const Ad& tau = x(0);
  const Ad& sigma = x(1);
  const Ad& dl = x(2);
  const Ad& e = x(3);
  const Ad& alpha = x(4);
  const Ad& zeta = x(5);
  const CnsRates<Ad> r = cns_rates<Ad>(p, c, in.s, tau, sigma, e, alpha, zeta);
  const double du = in.u1 - in.u0;
  const double dv = in.v1 - in.v0;
  const double scale = std::max(in.sigma0 + c.bishop_shift + c.attraction, 1.0);
  out.Jq.setZero();
  out.Jq(0, 0) = -r.K_t.value() / scale;
  out.Jq(1, 1) = r.K_n.value() / scale;
  // Fabric terms over the step: the back-stress relaxes exactly, and the reversal contraction
  // and band memory follow the slip against it integrated along the step (docs/theory.md
  // section 2); the stress-dilatancy and hardening use the end-of-step state (backward Euler).
  const Ad against = slip_against_back_stress<Ad>(p, in.s, in.alpha0, dl);
  const Ad opening = plastic_opening(p, r, dl, against);
  R(0) = (tau - in.tau0 - r.K_t * (du - in.s * dl)) / scale;
  R(1) = (sigma - in.sigma0 + r.K_n * (dv - opening)) / scale;
  if (in.plastic) {
    R(2) = (r.K_p * dl - in.s * ((tau - in.tau0) - r.eta * (sigma - in.sigma0))) / scale;
  } else {
    R(2) = dl * c.h;
  }
  R(3) = e - in.e0 - (1.0 + e) * opening / c.t_s;
  R(4) = alpha - back_stress_after<Ad>(p, in.s, in.alpha0, dl);
  using std::exp;
  R(5) = (1.0 - zeta) - (1.0 - in.zeta0) * exp(-p.c_zeta * p.A_z * r.room * r.formed * against);
  for (int i = 0; i < kCnsUnknowns; ++i) {
    out.R(i) = R(i).value();
    out.J.row(i) = R(i).derivatives().transpose();
  }
}

}  // namespace aspi::interface
