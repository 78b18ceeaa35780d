// Void ratio, relative density, porosity and dry unit weight (docs/theory.md section 10).
#include "soil/void_ratio.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace aspi::soil {

namespace {

void check_limits(double e_max, double e_min, const char* who) {
  if (!(e_min >= 0.0 && e_max > e_min && std::isfinite(e_max))) {
    throw std::invalid_argument(std::string(who) + ": need 0 <= e_min < e_max");
  }
}

}  // namespace

double void_ratio_from_relative_density(double I_D, double e_max, double e_min) {
  check_limits(e_max, e_min, "void_ratio_from_relative_density");
  const double e = e_max - I_D * (e_max - e_min);
  if (!std::isfinite(I_D) || !(e > 0.0)) {
    throw std::invalid_argument("void_ratio_from_relative_density: I_D gives a void ratio <= 0");
  }
  return e;
}

double relative_density_from_void_ratio(double e, double e_max, double e_min) {
  check_limits(e_max, e_min, "relative_density_from_void_ratio");
  if (!(e > 0.0 && std::isfinite(e))) {
    throw std::invalid_argument("relative_density_from_void_ratio: void ratio must be > 0");
  }
  return (e_max - e) / (e_max - e_min);
}

double dry_unit_weight(double G_s, double e, double gamma_w) {
  if (!(G_s > 0.0 && e >= 0.0 && gamma_w > 0.0 && std::isfinite(e) && std::isfinite(G_s))) {
    throw std::invalid_argument("dry_unit_weight: need G_s > 0, e >= 0, gamma_w > 0");
  }
  return G_s * gamma_w / (1.0 + e);
}

double void_ratio_from_dry_unit_weight(double G_s, double gamma_d, double gamma_w) {
  if (!(G_s > 0.0 && gamma_w > 0.0 && gamma_d > 0.0 && gamma_d <= G_s * gamma_w &&
        std::isfinite(G_s))) {
    throw std::invalid_argument(
        "void_ratio_from_dry_unit_weight: need G_s > 0, gamma_w > 0, 0 < gamma_d <= G_s*gamma_w");
  }
  return G_s * gamma_w / gamma_d - 1.0;
}

double porosity_from_void_ratio(double e) {
  if (!(e >= 0.0 && std::isfinite(e))) {
    throw std::invalid_argument("porosity_from_void_ratio: void ratio must be >= 0");
  }
  return e / (1.0 + e);
}

double void_ratio_from_porosity(double n) {
  if (!(n >= 0.0 && n < 1.0)) {
    throw std::invalid_argument("void_ratio_from_porosity: porosity must lie in [0, 1)");
  }
  return n / (1.0 - n);
}

}  // namespace aspi::soil
