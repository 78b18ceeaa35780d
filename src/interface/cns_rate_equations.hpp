// Rate equations of the CNS interface model, shared by the implicit and the CVODE integrators
// (docs/theory.md section 2). Templated on the scalar so the implicit integrator differentiates
// them exactly (forward-mode automatic differentiation) for its consistent tangent.
#pragma once

#include <algorithm>
#include <cmath>

#include "interface/cns_interface_parameters.hpp"

namespace aspi::interface {

/// Conditions that stay fixed through a step (suction is constant while shearing, the thesis's
/// tensiometers): the Bishop shift chi_int*s, the apparent cohesion, the suction-dependent CSL
/// intercept, and the band's hardening factor and thickness at this suction.
struct CnsStepConstants {
  double bishop_shift = 0.0;  ///< chi_int * s (Pa), added to sigma_n for the effective stress
  double attraction = 0.0;    ///< (c_int + c_s (1 - S_r)) / M_c (Pa), cohesion's shift of the axis
  double e_Gamma = 0.0;       ///< CSL intercept at this suction (-)
  double h = 0.0;             ///< plastic modulus factor at this suction (1/m)
  double t_s = 0.0;           ///< shear-band thickness at this suction (m)
};

/// Internal state of one point, in the order ModelInfo lists it.
enum CnsInternal : int {
  kVoidRatio = 0,
  kBackStress,
  kBandMemory,
  kPlasticSlip,
  kPlasticOpening,
  kCount
};

/// Moduli and flow directions at one state, for slip in the direction s (+1 or -1).
template <class T>
struct CnsRates {
  T sigma_star;  ///< effective normal stress plus attraction (Pa)
  T eta;         ///< stress ratio tau / sigma* (-)
  T K_t;         ///< elastic shear stiffness (Pa/m)
  T K_n;         ///< elastic normal stiffness (Pa/m)
  T K_p;         ///< plastic modulus (Pa/m); negative past the peak (softening)
  T d;           ///< dilatancy dv_p/dlambda (-), dilation +
  T d_stress;    ///< its stress-dilatancy part (-), contraction already scaled by room
  T room;        ///< room left to compact, (e - e_min)/(e_c - e_min) in [0, 1] (-)
  T formed;      ///< how formed the shear band is, 1 + psi/psi_formed in [0, 1] (-)
  T de;          ///< de/dlambda (1/m)
  T dalpha;      ///< dalpha/dlambda (1/m)
  T dzeta;       ///< dzeta/dlambda (1/m)
  T psi;         ///< state parameter e - e_c (-)
  T M_b;         ///< bounding (peak) ratio (-)
};

template <class T>
inline T positive_part(const T& x) {
  return x > T(0.0) ? x : T(0.0);
}

/// Evaluates the model at (tau, sigma_n, e, alpha, zeta). sigma* must be > 0 (checked by callers).
template <class T>
CnsRates<T> cns_rates(const CnsInterfaceParameters& p, const CnsStepConstants& c, double s,
                      const T& tau, const T& sigma_n, const T& e, const T& alpha, const T& zeta) {
  using std::exp;
  using std::log;
  constexpr double p_a = 100e3;  // reference pressure (Pa)
  CnsRates<T> r;
  r.sigma_star = sigma_n + c.bishop_shift + c.attraction;
  const T ratio = r.sigma_star / p_a;
  r.eta = tau / r.sigma_star;
  const T log_ratio = log(ratio);
  const T stiffness_factor = exp(p.n_e * log_ratio);  // (sigma*/p_a)^n_e
  r.K_t = p.k_t * stiffness_factor;
  r.K_n = p.k_n * stiffness_factor;
  const T e_c = c.e_Gamma - p.lambda_c * exp(p.xi * log_ratio) - p.de_zeta * zeta;
  r.psi = e - e_c;
  r.M_b = p.M_c * exp(-p.n_b * r.psi);
  const T M_d = p.M_c * exp(p.n_d * r.psi);
  r.K_p = c.h * r.sigma_star * (r.M_b - s * r.eta);
  const T against = positive_part(T(-s * alpha)) / p.M_c;  // slip opposing the back-stress
  // Contraction needs room to compact: it fades as the band approaches its densest packing
  // e_min, which bounds cyclic densification (dilation is not limited this way).
  T room = (e - p.e_min) / (e_c - p.e_min);
  room = room > T(1.0) ? T(1.0) : (room < T(0.0) ? T(0.0) : room);
  r.room = room;
  const T d_stress = p.A_d * (s * r.eta - M_d) / p.M_c;  // stress-dilatancy
  const T d_fabric = -p.A_z * against;                   // reversal contraction
  r.d_stress = d_stress > T(0.0) ? d_stress : T(d_stress * room);
  r.d = r.d_stress + d_fabric * room;
  r.de = (1.0 + e) * r.d / c.t_s;
  r.dalpha = p.c_alpha * (s * p.M_c - alpha);
  // A formed shear band (one sheared close to critical state, psi > -psi_formed) whose slip
  // reverses collapses its force chains and rebuilds them in a denser cyclic structure: the
  // reversal contraction builds zeta (monotonic shearing never does).
  T formed = 1.0 + r.psi / p.psi_formed;
  formed = formed > T(1.0) ? T(1.0) : (formed < T(0.0) ? T(0.0) : formed);
  r.formed = formed;
  r.dzeta = p.c_zeta * (1.0 - zeta) * (-d_fabric * room) * formed;
  return r;
}

/// The back-stress at the end of a plastic step of length dl (m) in direction s: its rate
/// c_alpha (s M_c - alpha) is linear in alpha alone, so the relaxation is integrated exactly,
/// alpha(dl) = s M_c + (alpha0 - s M_c) exp(-c_alpha dl), at any step length.
template <class T>
T back_stress_after(const CnsInterfaceParameters& p, double s, double alpha0, const T& dl) {
  using std::exp;
  return s * p.M_c + (alpha0 - s * p.M_c) * exp(-p.c_alpha * dl);
}

/// Slip against the back-stress over a plastic step of length dl (m), int_0^dl <-s alpha>/M_c
/// dl' (m), with alpha relaxing exactly as in back_stress_after(). The reversal contraction and
/// the band memory are driven by it; their rates change over the back-stress length 1/c_alpha
/// (a few tenths of a millimetre to millimetres), so integrating them with this integral rather
/// than with the end-of-step value keeps long steps (a pipeline's Newton iterates) accurate.
template <class T>
T slip_against_back_stress(const CnsInterfaceParameters& p, double s, double alpha0, const T& dl) {
  using std::exp;
  using std::log;
  const double a0 = -s * alpha0;  // (-s alpha) at the start: > 0 when slip opposes alpha
  if (!(a0 > 0.0) || !(p.c_alpha > 0.0)) return T(a0 > 0.0 ? a0 / p.M_c : 0.0) * dl;
  // -s alpha(l) = -M_c + (a0 + M_c) exp(-c_alpha l) stays positive up to l_zero.
  const double l_zero = log((a0 + p.M_c) / p.M_c) / p.c_alpha;
  const T m = dl < T(l_zero) ? dl : T(l_zero);
  return (-p.M_c * m + (a0 + p.M_c) * (1.0 - exp(-p.c_alpha * m)) / p.c_alpha) / p.M_c;
}

}  // namespace aspi::interface
