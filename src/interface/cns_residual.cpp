// The CNS interface model's backward-Euler residual with its Jacobian written out by hand
// (docs/theory.md section 2): the same expressions as cns_rates and the automatic-differentiation
// reference, with each derivative taken term by term.
#include "interface/cns_residual.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace aspi::interface {

namespace {

// Positions of the unknowns in x and in the Jacobian's columns.
constexpr int kTau = 0, kSigma = 1, kDl = 2, kE = 3, kAlpha = 4, kZeta = 5;

}  // namespace

void cns_residual(const CnsInterfaceParameters& p, const CnsStepConstants& c,
                  const CnsStepInput& in, const CnsVector& x, CnsResidual& out) {
  constexpr double p_a = 100e3;  // reference pressure (Pa), as in cns_rates
  const double tau = x(kTau), sigma = x(kSigma), dl = x(kDl), e = x(kE), alpha = x(kAlpha),
               zeta = x(kZeta);
  const double s = in.s;
  // --- cns_rates and its partial derivatives (only the unknowns each term depends on) ---------
  const double ss = sigma + c.bishop_shift + c.attraction;  // sigma* (Pa); d/dsigma = 1
  const double ratio = ss / p_a;
  const double eta = tau / ss;
  const double eta_tau = 1.0 / ss, eta_sigma = -eta / ss;
  const double log_ratio = std::log(ratio);  // d/dsigma = 1 / sigma*
  const double sf = std::exp(p.n_e * log_ratio);
  const double sf_sigma = sf * p.n_e / ss;
  const double K_t = p.k_t * sf, K_t_sigma = p.k_t * sf_sigma;
  const double K_n = p.k_n * sf, K_n_sigma = p.k_n * sf_sigma;
  const double csl = std::exp(p.xi * log_ratio);  // (sigma*/p_a)^xi
  const double e_c = c.e_Gamma - p.lambda_c * csl - p.de_zeta * zeta;
  const double e_c_sigma = -p.lambda_c * csl * p.xi / ss, e_c_zeta = -p.de_zeta;
  const double psi = e - e_c;  // d/de = 1
  const double psi_sigma = -e_c_sigma, psi_zeta = -e_c_zeta;
  const double M_b = p.M_c * std::exp(-p.n_b * psi);
  const double M_b_psi = -p.n_b * M_b;
  const double M_d = p.M_c * std::exp(p.n_d * psi);
  const double M_d_psi = p.n_d * M_d;
  // K_p = h sigma* (M_b - s eta)
  const double K_p = c.h * ss * (M_b - s * eta);
  const double K_p_tau = c.h * ss * (-s * eta_tau);
  const double K_p_sigma = c.h * ((M_b - s * eta) + ss * (M_b_psi * psi_sigma - s * eta_sigma));
  const double K_p_e = c.h * ss * M_b_psi;
  const double K_p_zeta = c.h * ss * M_b_psi * psi_zeta;
  // room = clamp((e - e_min) / (e_c - e_min), 0, 1), constant where clamped
  const double room_den = e_c - p.e_min;
  const double room_raw = (e - p.e_min) / room_den;
  double room = room_raw, room_sigma = 0.0, room_e = 0.0, room_zeta = 0.0;
  if (room_raw > 1.0) {
    room = 1.0;
  } else if (room_raw < 0.0) {
    room = 0.0;
  } else {
    room_e = 1.0 / room_den;
    room_sigma = -room_raw * e_c_sigma / room_den;
    room_zeta = -room_raw * e_c_zeta / room_den;
  }
  // stress-dilatancy A_d (s eta - M_d) / M_c, scaled by room where it contracts
  const double d_raw = p.A_d * (s * eta - M_d) / p.M_c;
  const double d_raw_tau = p.A_d * s * eta_tau / p.M_c;
  const double d_raw_sigma = p.A_d * (s * eta_sigma - M_d_psi * psi_sigma) / p.M_c;
  const double d_raw_e = -p.A_d * M_d_psi / p.M_c;
  const double d_raw_zeta = -p.A_d * M_d_psi * psi_zeta / p.M_c;
  double ds = d_raw, ds_tau = d_raw_tau, ds_sigma = d_raw_sigma, ds_e = d_raw_e,
         ds_zeta = d_raw_zeta;
  if (!(d_raw > 0.0)) {
    ds = d_raw * room;
    ds_tau = d_raw_tau * room;
    ds_sigma = d_raw_sigma * room + d_raw * room_sigma;
    ds_e = d_raw_e * room + d_raw * room_e;
    ds_zeta = d_raw_zeta * room + d_raw * room_zeta;
  }
  // formed = clamp(1 + psi / psi_formed, 0, 1)
  const double formed_raw = 1.0 + psi / p.psi_formed;
  double formed = formed_raw, formed_psi = 0.0;
  if (formed_raw > 1.0)
    formed = 1.0;
  else if (formed_raw < 0.0)
    formed = 0.0;
  else
    formed_psi = 1.0 / p.psi_formed;
  // --- slip against the back-stress and the back-stress after the step (functions of dl) -----
  double against = 0.0, against_dl = 0.0;
  {
    const double a0 = -s * in.alpha0;
    if (!(a0 > 0.0) || !(p.c_alpha > 0.0)) {
      against_dl = a0 > 0.0 ? a0 / p.M_c : 0.0;
      against = against_dl * dl;
    } else {
      const double l_zero = std::log((a0 + p.M_c) / p.M_c) / p.c_alpha;
      const bool short_step = dl < l_zero;
      const double m = short_step ? dl : l_zero;
      const double decay = std::exp(-p.c_alpha * m);
      against = (-p.M_c * m + (a0 + p.M_c) * (1.0 - decay) / p.c_alpha) / p.M_c;
      against_dl = short_step ? (-p.M_c + (a0 + p.M_c) * decay) / p.M_c : 0.0;
    }
  }
  const double alpha_decay = std::exp(-p.c_alpha * dl);
  const double alpha_after = s * p.M_c + (in.alpha0 - s * p.M_c) * alpha_decay;
  const double alpha_after_dl = -p.c_alpha * (in.alpha0 - s * p.M_c) * alpha_decay;
  // --- plastic opening = d_stress dl - A_z room against ---------------------------------------
  const double opening = ds * dl - p.A_z * room * against;
  std::array<double, kCnsUnknowns> op{};
  op[kTau] = ds_tau * dl;
  op[kSigma] = ds_sigma * dl - p.A_z * room_sigma * against;
  op[kDl] = ds - p.A_z * room * against_dl;
  op[kE] = ds_e * dl - p.A_z * room_e * against;
  op[kAlpha] = 0.0;
  op[kZeta] = ds_zeta * dl - p.A_z * room_zeta * against;

  const double du = in.u1 - in.u0;
  const double dv = in.v1 - in.v0;
  const double scale = std::max(in.sigma0 + c.bishop_shift + c.attraction, 1.0);
  auto& R = out.R;
  auto& J = out.J;
  J.setZero();
  out.Jq.setZero();
  out.Jq(0, 0) = -K_t / scale;
  out.Jq(1, 1) = K_n / scale;
  // R0 = (tau - tau0 - K_t (du - s dl)) / scale
  R(0) = (tau - in.tau0 - K_t * (du - s * dl)) / scale;
  J(0, kTau) = 1.0 / scale;
  J(0, kSigma) = -K_t_sigma * (du - s * dl) / scale;
  J(0, kDl) = K_t * s / scale;
  // R1 = (sigma - sigma0 + K_n (dv - opening)) / scale
  R(1) = (sigma - in.sigma0 + K_n * (dv - opening)) / scale;
  for (int k = 0; k < kCnsUnknowns; ++k) J(1, k) = -K_n * op[k] / scale;
  J(1, kSigma) += (1.0 + K_n_sigma * (dv - opening)) / scale;
  // R2: the consistency condition, or dlambda = 0 in an elastic step
  if (in.plastic) {
    const double dsig = sigma - in.sigma0;
    R(2) = (K_p * dl - s * ((tau - in.tau0) - eta * dsig)) / scale;
    J(2, kTau) = (K_p_tau * dl - s * (1.0 - eta_tau * dsig)) / scale;
    J(2, kSigma) = (K_p_sigma * dl - s * (-eta_sigma * dsig - eta)) / scale;
    J(2, kDl) = K_p / scale;
    J(2, kE) = K_p_e * dl / scale;
    J(2, kZeta) = K_p_zeta * dl / scale;
  } else {
    R(2) = dl * c.h;
    J(2, kDl) = c.h;
  }
  // R3 = e - e0 - (1 + e) opening / t_s
  R(3) = e - in.e0 - (1.0 + e) * opening / c.t_s;
  for (int k = 0; k < kCnsUnknowns; ++k) J(3, k) = -(1.0 + e) * op[k] / c.t_s;
  J(3, kE) += 1.0 - opening / c.t_s;
  // R4 = alpha - alpha_after(dl)
  R(4) = alpha - alpha_after;
  J(4, kAlpha) = 1.0;
  J(4, kDl) = -alpha_after_dl;
  // R5 = (1 - zeta) - (1 - zeta0) exp(-g), g = c_zeta A_z room formed against
  const double gk = p.c_zeta * p.A_z;
  const double memory = std::exp(-gk * room * formed * against);
  R(5) = (1.0 - zeta) - (1.0 - in.zeta0) * memory;
  const double w = (1.0 - in.zeta0) * memory * gk;  // dR5 = -dzeta + w dg/(c_zeta A_z)
  const double rf_psi = room * formed_psi;
  J(5, kSigma) = w * (room_sigma * formed + rf_psi * psi_sigma) * against;
  J(5, kDl) = w * room * formed * against_dl;
  J(5, kE) = w * (room_e * formed + rf_psi) * against;
  J(5, kZeta) = -1.0 + w * (room_zeta * formed + rf_psi * psi_zeta) * against;
}

}  // namespace aspi::interface
