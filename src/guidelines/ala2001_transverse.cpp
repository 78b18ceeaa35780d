// ALA (2001) App. B transverse springs: lateral, uplift, bearing (docs/theory.md section 5).
#include "guidelines/ala2001_transverse.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "soil/soil_constants.hpp"

namespace aspi::guidelines {

namespace {

constexpr double kPhiMaxTable = 45.0;  // [deg] last row of the N_qh table

void check_geometry(double H, double D, const char* who) {
  if (!(D > 0.0 && std::isfinite(D) && H > 0.0 && std::isfinite(H))) {
    throw std::invalid_argument(std::string(who) + ": need D > 0 and H > 0");
  }
}

void check_phi(double phi, double phi_max_deg, const char* who) {
  if (!(phi >= 0.0 && phi <= phi_max_deg * soil::deg * (1.0 + 1e-12))) {
    throw std::invalid_argument(std::string(who) + ": friction angle out of range");
  }
}

void check_input(const Ala2001TransverseInput& in, const char* who) {
  check_geometry(in.H, in.D, who);
  check_phi(in.phi, kPhiMaxTable, who);
  if (!(in.gamma >= 0.0 && std::isfinite(in.gamma) && in.c >= 0.0 && std::isfinite(in.c))) {
    throw std::invalid_argument(std::string(who) + ": need gamma >= 0 and c >= 0");
  }
}

// ALA (2001) Appendix B coefficients of N_qh at phi = 20, 25, ..., 45 deg (docs/theory.md section
// 5).
struct NqhRow {
  double phi_deg, a, b, c, d, e;
};
constexpr std::array<NqhRow, 6> kNqh = {{
    {20.0, 2.399, 0.439, -0.030, 1.059e-3, -1.754e-5},
    {25.0, 3.332, 0.839, -0.090, 5.606e-3, -1.319e-4},
    {30.0, 4.565, 1.234, -0.089, 4.275e-3, -9.159e-5},
    {35.0, 6.816, 2.019, -0.146, 7.651e-3, -1.683e-4},
    {40.0, 10.959, 1.783, 0.045, -5.425e-3, -1.153e-4},
    {45.0, 17.658, 3.309, 0.048, -6.443e-3, -1.299e-4},
}};

double nqh_row(const NqhRow& r, double x) {
  return r.a + x * (r.b + x * (r.c + x * (r.d + x * r.e)));
}

}  // namespace

double ala2001_N_ch(double H, double D, double c) {
  check_geometry(H, D, "ala2001_N_ch");
  if (!(c >= 0.0 && std::isfinite(c))) {
    throw std::invalid_argument("ala2001_N_ch: cohesion must be finite and >= 0");
  }
  if (c == 0.0) {
    return 0.0;
  }
  const double x = H / D;
  const double x1 = x + 1.0;
  return std::min(9.0, 6.752 + 0.065 * x - 11.063 / (x1 * x1) + 7.119 / (x1 * x1 * x1));
}

double ala2001_N_qh(double phi, double H, double D) {
  check_geometry(H, D, "ala2001_N_qh");
  check_phi(phi, kPhiMaxTable, "ala2001_N_qh");
  const double x = H / D;
  const double phi_deg = std::min(phi / soil::deg, kPhiMaxTable);
  if (phi_deg <= kNqh.front().phi_deg) {
    return phi_deg / kNqh.front().phi_deg * nqh_row(kNqh.front(), x);
  }
  std::size_t i = 1;
  while (kNqh[i].phi_deg < phi_deg) {
    ++i;
  }
  const NqhRow& lo = kNqh[i - 1];
  const NqhRow& hi = kNqh[i];
  const double w = (phi_deg - lo.phi_deg) / (hi.phi_deg - lo.phi_deg);
  return (1.0 - w) * nqh_row(lo, x) + w * nqh_row(hi, x);
}

double ala2001_N_cv(double H, double D, double c) {
  check_geometry(H, D, "ala2001_N_cv");
  if (!(c >= 0.0 && std::isfinite(c))) {
    throw std::invalid_argument("ala2001_N_cv: cohesion must be finite and >= 0");
  }
  return c == 0.0 ? 0.0 : std::min(10.0, 2.0 * H / D);
}

double ala2001_N_q(double phi) {
  if (!(phi >= 0.0 && phi < 0.5 * soil::pi)) {
    throw std::invalid_argument("ala2001_N_q: friction angle must lie in [0, pi/2) rad");
  }
  const double t = std::tan(0.25 * soil::pi + 0.5 * phi);
  return std::exp(soil::pi * std::tan(phi)) * t * t;
}

double ala2001_N_qv(double phi, double H, double D) {
  check_geometry(H, D, "ala2001_N_qv");
  check_phi(phi, 90.0, "ala2001_N_qv");
  return std::min(phi / soil::deg * H / (44.0 * D), ala2001_N_q(phi));
}

double ala2001_N_c(double phi) {
  const double N_q = ala2001_N_q(phi);
  if (phi < 1e-6) {
    return soil::pi + 2.0;  // limit of (N_q - 1)*cot(phi); ALA rounds it to 5.14
  }
  return (N_q - 1.0) / std::tan(phi);
}

double ala2001_N_gamma(double phi) {
  if (!(phi >= 0.0 && phi < 0.5 * soil::pi)) {
    throw std::invalid_argument("ala2001_N_gamma: friction angle must lie in [0, pi/2) rad");
  }
  return std::exp(0.18 * phi / soil::deg - 2.5);
}

double ala2001_lateral_P_u(const Ala2001TransverseInput& in) {
  check_input(in, "ala2001_lateral_P_u");
  return ala2001_N_ch(in.H, in.D, in.c) * in.c * in.D +
         ala2001_N_qh(in.phi, in.H, in.D) * in.gamma * in.H * in.D;
}

double ala2001_lateral_yield_displacement(double H, double D, double cap_fraction_of_D) {
  check_geometry(H, D, "ala2001_lateral_yield_displacement");
  if (!(cap_fraction_of_D >= 0.10 && cap_fraction_of_D <= 0.15)) {
    throw std::invalid_argument("ala2001_lateral_yield_displacement: cap must lie in [0.10, 0.15]");
  }
  return std::min(0.04 * (H + 0.5 * D), cap_fraction_of_D * D);
}

double ala2001_uplift_Q_u(const Ala2001TransverseInput& in) {
  check_input(in, "ala2001_uplift_Q_u");
  return ala2001_N_cv(in.H, in.D, in.c) * in.c * in.D +
         ala2001_N_qv(in.phi, in.H, in.D) * in.gamma * in.H * in.D;
}

double ala2001_uplift_yield_displacement(double H, double D, SoilBehaviour behaviour,
                                         double fraction_of_H) {
  check_geometry(H, D, "ala2001_uplift_yield_displacement");
  const bool granular = behaviour == SoilBehaviour::granular;
  const double lo = granular ? 0.01 : 0.1;
  const double hi = granular ? 0.02 : 0.2;
  const double cap = granular ? 0.1 : 0.2;
  if (!(fraction_of_H >= lo && fraction_of_H <= hi)) {
    throw std::invalid_argument(
        granular ? "ala2001_uplift_yield_displacement: granular fraction must lie in [0.01, 0.02]"
                 : "ala2001_uplift_yield_displacement: cohesive fraction must lie in [0.1, 0.2]");
  }
  return std::min(fraction_of_H * H, cap * D);
}

double ala2001_bearing_Q_d(const Ala2001TransverseInput& in) {
  check_input(in, "ala2001_bearing_Q_d");
  return ala2001_N_c(in.phi) * in.c * in.D + ala2001_N_q(in.phi) * in.gamma * in.H * in.D +
         ala2001_N_gamma(in.phi) * in.gamma * in.D * in.D / 2.0;
}

double ala2001_bearing_yield_displacement(double D, SoilBehaviour behaviour) {
  if (!(D > 0.0 && std::isfinite(D))) {
    throw std::invalid_argument("ala2001_bearing_yield_displacement: need D > 0");
  }
  return (behaviour == SoilBehaviour::granular ? 0.1 : 0.2) * D;
}

}  // namespace aspi::guidelines
