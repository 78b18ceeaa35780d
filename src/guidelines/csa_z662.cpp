// CSA Z662 Annex C compressive strain capacity: eps_c = 0.5 t/D - 0.0025 + 3000 (pD/(2tE))^2.
#include "guidelines/csa_z662.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace aspi::guidelines {

double csa_z662_compressive_strain_limit(double t, double D, double p, double E, double sigma_y) {
  if (!(t > 0.0) || !(D > 2.0 * t) || !(E > 0.0) || !std::isfinite(p))
    throw std::invalid_argument(
        "csa_z662_compressive_strain_limit: needs t > 0, D > 2 t, E > 0 and a finite p");
  double sigma_h = std::max(p, 0.0) * D / (2.0 * t);
  if (std::isfinite(sigma_y) && sigma_y > 0.0) sigma_h = std::min(sigma_h, 0.4 * sigma_y);
  const double r = sigma_h / E;
  return 0.5 * t / D - 0.0025 + 3000.0 * r * r;
}

}  // namespace aspi::guidelines
