// Van Genuchten soil-water retention curve S_r(s) and its inverse (docs/theory.md section 1).
#include "soil/van_genuchten.hpp"

#include <cmath>
#include <stdexcept>

namespace aspi::soil {

void VanGenuchten::validate() const {
  if (!(a > 0.0 && n > 0.0 && m > 0.0 && std::isfinite(a) && std::isfinite(n) &&
        std::isfinite(m))) {
    throw std::invalid_argument("VanGenuchten: a, n and m must be finite and > 0");
  }
}

double VanGenuchten::degree_of_saturation(double s) const {
  validate();
  if (!(s >= 0.0) || std::isnan(s)) {
    throw std::invalid_argument("VanGenuchten::degree_of_saturation: suction must be >= 0");
  }
  if (s == 0.0) {
    return 1.0;
  }
  if (std::isinf(s)) {
    return 0.0;
  }
  return std::pow(1.0 + std::pow(a * s, n), -m);
}

double VanGenuchten::suction(double S_r) const {
  validate();
  if (!(S_r > 0.0 && S_r <= 1.0)) {
    throw std::invalid_argument("VanGenuchten::suction: degree of saturation must lie in (0, 1]");
  }
  if (S_r == 1.0) {
    return 0.0;
  }
  // S_r^(-1/m) - 1 = (a*s)^n; expm1/log keep precision for S_r close to 1.
  const double w = std::expm1(-std::log(S_r) / m);
  return std::pow(w, 1.0 / n) / a;
}

}  // namespace aspi::soil
