// ALA (2001) axial spring: alpha(c_u), coating factor f and T_u (docs/theory.md section 5).
#include "guidelines/ala2001_axial.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "soil/soil_constants.hpp"

namespace aspi::guidelines {

namespace {

constexpr double kPa_per_ksf = 47.880;  // 1 kip/ft^2 = 4448.22 N / 0.0929030 m^2

}  // namespace

double coating_factor(Coating coating) {
  switch (coating) {
    case Coating::concrete:
      return 1.0;
    case Coating::coal_tar:
      return 0.9;
    case Coating::rough_steel:
      return 0.8;
    case Coating::smooth_steel:
      return 0.7;
    case Coating::fusion_bonded_epoxy:
    case Coating::polyethylene:
      return 0.6;
  }
  throw std::invalid_argument("coating_factor: unknown coating");
}

Coating coating_from_name(std::string_view name) {
  if (name == "concrete") {
    return Coating::concrete;
  }
  if (name == "coal_tar") {
    return Coating::coal_tar;
  }
  if (name == "rough_steel") {
    return Coating::rough_steel;
  }
  if (name == "smooth_steel") {
    return Coating::smooth_steel;
  }
  if (name == "fusion_bonded_epoxy" || name == "fbe") {
    return Coating::fusion_bonded_epoxy;
  }
  if (name == "polyethylene" || name == "pe") {
    return Coating::polyethylene;
  }
  throw std::invalid_argument(
      "unknown coating '" + std::string(name) +
      "' (expected concrete, coal_tar, rough_steel, smooth_steel, fusion_bonded_epoxy, "
      "polyethylene)");
}

double coating_factor(std::string_view name) { return coating_factor(coating_from_name(name)); }

double ala2001_alpha(double c_u) {
  if (!(c_u >= 0.0 && std::isfinite(c_u))) {
    throw std::invalid_argument("ala2001_alpha: c_u must be finite and >= 0");
  }
  const double c = c_u / soil::kPa / kPa_per_ksf;  // the correlation is in kips/ft^2
  const double alpha = 0.608 - 0.123 * c - 0.274 / (c * c + 1.0) + 0.695 / (c * c * c + 1.0);
  if (!(alpha > 0.0)) {
    throw std::invalid_argument(
        "ala2001_alpha: c_u beyond the range of the ALA correlation (alpha <= 0 above ~234 kPa)");
  }
  return std::min(alpha, 1.0);
}

double ala2001_axial_T(const Ala2001AxialInput& in) {
  if (!(in.D > 0.0 && std::isfinite(in.D))) {
    throw std::invalid_argument("ala2001_axial_T: diameter must be finite and > 0");
  }
  if (!(in.sigma_c >= 0.0 && std::isfinite(in.sigma_c))) {
    throw std::invalid_argument("ala2001_axial_T: sigma_c' must be finite and >= 0");
  }
  if (!(in.K0 > 0.0 && std::isfinite(in.K0))) {
    throw std::invalid_argument("ala2001_axial_T: K0 must be finite and > 0");
  }
  if (!(in.phi >= 0.0 && in.phi < 0.5 * soil::pi)) {
    throw std::invalid_argument("ala2001_axial_T: phi must lie in [0, pi/2) rad");
  }
  if (!(in.f > 0.0 && in.f <= 1.0)) {
    throw std::invalid_argument("ala2001_axial_T: coating factor must lie in (0, 1]");
  }
  if (!(in.c_u >= 0.0 && std::isfinite(in.c_u))) {
    throw std::invalid_argument("ala2001_axial_T: c_u must be finite and >= 0");
  }
  const double clay = in.c_u > 0.0 ? soil::pi * in.D * ala2001_alpha(in.c_u) * in.c_u : 0.0;
  const double sand = soil::pi * in.D * 0.5 * (1.0 + in.K0) * in.sigma_c * std::tan(in.f * in.phi);
  return clay + sand;
}

}  // namespace aspi::guidelines
