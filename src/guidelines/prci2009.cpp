// PRCI (2009) axial spring: alpha bounds, T with K from K0 to 2 (docs/theory.md section 5).
#include "guidelines/prci2009.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "soil/soil_constants.hpp"

namespace aspi::guidelines {

namespace {

double capped_power_law(double c_u, double coefficient, double c_ref_kPa, const char* who) {
  if (!(c_u >= 0.0 && std::isfinite(c_u))) {
    throw std::invalid_argument(std::string(who) + ": c_u must be finite and >= 0");
  }
  if (c_u == 0.0) {
    return 1.0;
  }
  return std::min(1.0, coefficient * std::pow(c_ref_kPa / (c_u / soil::kPa), 0.8));
}

}  // namespace

double prci2009_alpha_lower(double c_u) {
  return capped_power_law(c_u, 0.7, 120.0, "prci2009_alpha_lower");
}

double prci2009_alpha_upper(double c_u) {
  return capped_power_law(c_u, 0.5, 550.0, "prci2009_alpha_upper");
}

double prci2009_axial_T(const Prci2009AxialInput& in) {
  if (!(in.D > 0.0 && std::isfinite(in.D))) {
    throw std::invalid_argument("prci2009_axial_T: diameter must be finite and > 0");
  }
  if (!(in.sigma_c >= 0.0 && std::isfinite(in.sigma_c))) {
    throw std::invalid_argument("prci2009_axial_T: sigma_c' must be finite and >= 0");
  }
  if (!(in.K > 0.0 && in.K <= 2.0)) {
    throw std::invalid_argument("prci2009_axial_T: K must lie in (0, 2]");
  }
  if (!(in.phi_m >= 0.0 && in.phi_m < 0.5 * soil::pi)) {
    throw std::invalid_argument("prci2009_axial_T: phi_m must lie in [0, pi/2) rad");
  }
  if (!(in.f > 0.0 && in.f <= 1.0)) {
    throw std::invalid_argument("prci2009_axial_T: coating factor must lie in (0, 1]");
  }
  if (!(in.alpha >= 0.0 && in.alpha <= 1.0)) {
    throw std::invalid_argument("prci2009_axial_T: alpha must lie in [0, 1]");
  }
  if (!(in.c >= 0.0 && std::isfinite(in.c))) {
    throw std::invalid_argument("prci2009_axial_T: cohesion must be finite and >= 0");
  }
  return soil::pi * in.D * in.alpha * in.c +
         soil::pi * in.D * 0.5 * (1.0 + in.K) * in.sigma_c * std::tan(in.f * in.phi_m);
}

}  // namespace aspi::guidelines
