// ASCE (1984) axial spring: sand, clay (alpha) and the bilinear t-u curve (docs/theory.md section
// 5).
#include "guidelines/asce1984.hpp"

#include <cmath>
#include <stdexcept>

#include "soil/soil_constants.hpp"

namespace aspi::guidelines {

double asce1984_sand_T(double D, double sigma_c, double K0, double delta) {
  if (!(D > 0.0 && std::isfinite(D))) {
    throw std::invalid_argument("asce1984_sand_T: diameter must be finite and > 0");
  }
  if (!(sigma_c >= 0.0 && std::isfinite(sigma_c))) {
    throw std::invalid_argument("asce1984_sand_T: sigma_c' must be finite and >= 0");
  }
  if (!(K0 > 0.0 && std::isfinite(K0))) {
    throw std::invalid_argument("asce1984_sand_T: K0 must be finite and > 0");
  }
  if (!(delta >= 0.0 && delta < 0.5 * soil::pi)) {
    throw std::invalid_argument("asce1984_sand_T: delta must lie in [0, pi/2) rad");
  }
  return soil::pi * D * 0.5 * (1.0 + K0) * sigma_c * std::tan(delta);
}

double asce1984_clay_T(double D, double alpha, double c_u) {
  if (!(D > 0.0 && std::isfinite(D))) {
    throw std::invalid_argument("asce1984_clay_T: diameter must be finite and > 0");
  }
  if (!(alpha >= 0.0 && alpha <= 1.0)) {
    throw std::invalid_argument("asce1984_clay_T: alpha must lie in [0, 1]");
  }
  if (!(c_u >= 0.0 && std::isfinite(c_u))) {
    throw std::invalid_argument("asce1984_clay_T: c_u must be finite and >= 0");
  }
  return soil::pi * D * alpha * c_u;
}

double asce1984_bilinear_t(double u, double T, double u_c) {
  if (!std::isfinite(u)) {
    throw std::invalid_argument("asce1984_bilinear_t: displacement must be finite");
  }
  if (!(T >= 0.0 && std::isfinite(T))) {
    throw std::invalid_argument("asce1984_bilinear_t: T must be finite and >= 0");
  }
  if (!(u_c > 0.0 && std::isfinite(u_c))) {
    throw std::invalid_argument("asce1984_bilinear_t: u_c must be finite and > 0");
  }
  const double u_y = 0.5 * u_c;
  if (std::abs(u) >= u_y) {
    return std::copysign(T, u);
  }
  return T * u / u_y;
}

}  // namespace aspi::guidelines
