// Backward-Euler residual of the CNS interface model and its Jacobian (docs/theory.md section 2).
#pragma once

#include <Eigen/Core>

#include "interface/cns_interface_parameters.hpp"
#include "interface/cns_rate_equations.hpp"
#include "interface/small_lu.hpp"

namespace aspi::interface {

/// Unknowns of one step, in this order: tau1 (Pa), sigma_n1 (Pa), dlambda (m), e1 (-),
/// alpha1 (-), zeta1 (-).
constexpr int kCnsUnknowns = 6;
using CnsVector = Eigen::Matrix<double, kCnsUnknowns, 1>;

/// What one step starts from and goes to (the committed state and the trial gradients).
struct CnsStepInput {
  double tau0, sigma0, e0, alpha0, zeta0;  ///< start: Pa, Pa (compression +), -, -, -
  double u0, v0, u1, v1;                   ///< slip and opening at start and end (m)
  double s;                                ///< slip direction (+1, -1)
  bool plastic;                            ///< false: dlambda is held at zero
};

/// The residual R(x) (its stress rows divided by the start's effective stress, at least 1 Pa),
/// its Jacobian dR/dx and dR/d[u1, v1] (the end-of-step gradients enter R linearly, through
/// K_t du and K_n dv).
struct CnsResidual {
  CnsVector R;
  Eigen::Matrix<double, kCnsUnknowns, kCnsUnknowns> J;
  Eigen::Matrix<double, kCnsUnknowns, 2> Jq;
};

/// Plastic opening (m) over a plastic step of length dl: its stress-dilatancy part from the
/// end-of-step state and the reversal contraction over the slip `against` the back-stress
/// (slip_against_back_stress), both limited by the room left to compact.
template <class T>
T plastic_opening(const CnsInterfaceParameters& p, const CnsRates<T>& r, const T& dl,
                  const T& against) {
  return r.d_stress * dl - p.A_z * r.room * against;
}

/// The residual at x with the Jacobian written out by hand (the chain rule through cns_rates,
/// term by term). sigma* = sigma_n1 + chi s + attraction must be > 0 (callers check).
void cns_residual(const CnsInterfaceParameters& p, const CnsStepConstants& c,
                  const CnsStepInput& in, const CnsVector& x, CnsResidual& out);

/// The same residual with the Jacobian by forward-mode automatic differentiation of the rate
/// equations: the reference the hand-written Jacobian is tested against.
void cns_residual_autodiff(const CnsInterfaceParameters& p, const CnsStepConstants& c,
                           const CnsStepInput& in, const CnsVector& x, CnsResidual& out);

/// Solves J X = B for the residual's Jacobian by its structure: row 0 holds only tau, sigma_n and
/// dlambda (R0 = tau - tau0 - K_t (du - s dlambda), dR0/dtau = 1/scale > 0), and alpha enters
/// only row 4 (R4 = alpha - alpha(dlambda), dR4/dalpha = 1; the back-stress drives the fabric
/// terms through its start value alone). Eliminating tau by row 0 and alpha by row 4 leaves a
/// 4 x 4 system in (sigma_n, dlambda, e, zeta), factorised with partial pivoting. A singular
/// system gives non-finite X (callers check).
template <int M>
Eigen::Matrix<double, kCnsUnknowns, M> cns_solve(
    const Eigen::Matrix<double, kCnsUnknowns, kCnsUnknowns>& J,
    const Eigen::Matrix<double, kCnsUnknowns, M>& B) {
  constexpr int kept[4] = {1, 2, 3, 5};  // sigma_n, dlambda, e, zeta: rows and columns
  const double inv00 = 1.0 / J(0, 0);
  Eigen::Matrix<double, 4, 4> A;
  Eigen::Matrix<double, 4, M> b;
  for (int r = 0; r < 4; ++r) {
    const int i = kept[r];
    const double m = J(i, 0) * inv00;  // row i minus m times row 0 removes tau
    for (int c = 0; c < 4; ++c) A(r, c) = J(i, kept[c]);
    A(r, 0) -= m * J(0, 1);
    A(r, 1) -= m * J(0, 2);
    b.row(r) = B.row(i) - m * B.row(0);
  }
  const Eigen::Matrix<double, 4, M> Y = SmallLu<4>(A).solve(b);
  Eigen::Matrix<double, kCnsUnknowns, M> X;
  for (int r = 0; r < 4; ++r) X.row(kept[r]) = Y.row(r);
  X.row(0) = (B.row(0) - J(0, 1) * X.row(1) - J(0, 2) * X.row(2)) * inv00;
  X.row(4) = (B.row(4) - J(4, 2) * X.row(2)) / J(4, 4);
  return X;
}

}  // namespace aspi::interface
