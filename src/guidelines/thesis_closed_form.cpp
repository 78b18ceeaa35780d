// Thesis closed-form peak axial resistance: dry Eq. 4-10, unsaturated Eq. 6-4 (docs/theory.md
// section 5).
#include "guidelines/thesis_closed_form.hpp"

#include <cmath>
#include <stdexcept>

#include "soil/soil_constants.hpp"

namespace aspi::guidelines {

namespace {

constexpr double half_pi = 0.5 * soil::pi;

bool finite_nonneg(double x) { return x >= 0.0 && std::isfinite(x); }

// Normal-stress increase from constrained dilation: the soil around the pipe is an elastic
// cylinder, so a radial expansion u_r raises the contact stress by 4*G*u_r/D; with tan(psi)
// growing linearly to tan(psi_max) at u_c the band opens by u_r = u_c*tan(psi_max)/2.
double constrained_dilation(double G, double u_c, double D, double psi) {
  return 2.0 * G * (u_c / D) * std::tan(psi);
}

}  // namespace

ThesisDryTerms thesis_dry_terms(const ThesisDryInput& in) {
  if (!(in.D > 0.0 && std::isfinite(in.D))) {
    throw std::invalid_argument("thesis_dry_terms: diameter must be finite and > 0");
  }
  if (!(finite_nonneg(in.sigma_c) && in.K0 > 0.0 && std::isfinite(in.K0))) {
    throw std::invalid_argument("thesis_dry_terms: need sigma_c' >= 0 and K0 > 0");
  }
  if (!(finite_nonneg(in.G) && finite_nonneg(in.u_c))) {
    throw std::invalid_argument("thesis_dry_terms: need G >= 0 and u_c >= 0");
  }
  if (!(in.psi_max >= 0.0 && in.psi_max < half_pi)) {
    throw std::invalid_argument("thesis_dry_terms: psi_max must lie in [0, pi/2) rad");
  }
  if (!std::isfinite(in.dgamma)) {
    throw std::invalid_argument("thesis_dry_terms: dgamma must be finite");
  }
  if (!(in.f_R > 0.0 && in.phi >= 0.0 && in.f_R * in.phi < half_pi)) {
    throw std::invalid_argument("thesis_dry_terms: need f_R > 0 and 0 <= f_R*phi' < pi/2");
  }
  ThesisDryTerms t{};
  t.sigma_0 = 0.5 * (1.0 + in.K0) * in.sigma_c;
  t.dsigma_dil = constrained_dilation(in.G, in.u_c, in.D, in.psi_max);
  t.dsigma_w = 0.25 * in.D * in.dgamma;
  t.sigma_n = t.sigma_0 + t.dsigma_dil + t.dsigma_w;
  if (t.sigma_n < 0.0) {
    throw std::invalid_argument("thesis_dry_terms: mean normal stress on the pipe is negative");
  }
  t.tan_delta = std::tan(in.f_R * in.phi);
  t.T = soil::pi * in.D * t.sigma_n * t.tan_delta;
  return t;
}

double thesis_dry_T(const ThesisDryInput& in) { return thesis_dry_terms(in).T; }

ThesisUnsaturatedTerms thesis_unsaturated_terms(const ThesisUnsaturatedInput& in) {
  if (!(in.D > 0.0 && std::isfinite(in.D))) {
    throw std::invalid_argument("thesis_unsaturated_terms: diameter must be finite and > 0");
  }
  if (!(finite_nonneg(in.sigma_c_net) && in.K0 > 0.0 && std::isfinite(in.K0))) {
    throw std::invalid_argument("thesis_unsaturated_terms: need sigma_c_net >= 0 and K0 > 0");
  }
  if (!(finite_nonneg(in.c_int) && in.chi_int >= 0.0 && in.chi_int <= 1.0 && finite_nonneg(in.s))) {
    throw std::invalid_argument(
        "thesis_unsaturated_terms: need c_int' >= 0, 0 <= chi_int <= 1 and s >= 0");
  }
  if (!(finite_nonneg(in.G_u) && finite_nonneg(in.u_c))) {
    throw std::invalid_argument("thesis_unsaturated_terms: need G_u >= 0 and u_c >= 0");
  }
  if (!(in.psi_max_u >= 0.0 && in.psi_max_u < half_pi)) {
    throw std::invalid_argument("thesis_unsaturated_terms: psi_max_u must lie in [0, pi/2) rad");
  }
  if (!std::isfinite(in.dgamma)) {
    throw std::invalid_argument("thesis_unsaturated_terms: dgamma must be finite");
  }
  if (!(in.delta >= 0.0 && in.delta < half_pi)) {
    throw std::invalid_argument("thesis_unsaturated_terms: delta' must lie in [0, pi/2) rad");
  }
  ThesisUnsaturatedTerms t{};
  t.sigma_0 = 0.5 * (1.0 + in.K0) * in.sigma_c_net;
  t.sigma_suct = in.chi_int * in.s;
  t.dsigma_dil = constrained_dilation(in.G_u, in.u_c, in.D, in.psi_max_u);
  t.dsigma_w = 0.25 * in.D * in.dgamma;
  t.sigma_n = t.sigma_0 + t.sigma_suct + t.dsigma_dil + t.dsigma_w;
  if (t.sigma_n < 0.0) {
    throw std::invalid_argument(
        "thesis_unsaturated_terms: mean normal stress on the pipe is negative");
  }
  t.tau = in.c_int + t.sigma_n * std::tan(in.delta);
  t.T = soil::pi * in.D * t.tau;
  return t;
}

double thesis_unsaturated_T(const ThesisUnsaturatedInput& in) {
  return thesis_unsaturated_terms(in).T;
}

}  // namespace aspi::guidelines
