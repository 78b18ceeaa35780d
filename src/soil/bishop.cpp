// Bishop effective stress with chi = S_r^kappa (docs/theory.md section 1).
#include "soil/bishop.hpp"

#include <cmath>
#include <stdexcept>

namespace aspi::soil {

double chi_from_saturation(double S_r, double kappa) {
  if (!(S_r >= 0.0 && S_r <= 1.0)) {
    throw std::invalid_argument("chi_from_saturation: degree of saturation must lie in [0, 1]");
  }
  if (!(kappa >= 0.0 && std::isfinite(kappa))) {
    throw std::invalid_argument("chi_from_saturation: kappa must be finite and >= 0");
  }
  return std::pow(S_r, kappa);
}

double bishop_stress(double sigma_net, double s, double chi) {
  if (!std::isfinite(sigma_net)) {
    throw std::invalid_argument("bishop_stress: net stress must be finite");
  }
  if (!(s >= 0.0 && std::isfinite(s))) {
    throw std::invalid_argument("bishop_stress: matric suction must be finite and >= 0");
  }
  if (!(chi >= 0.0 && chi <= 1.0)) {
    throw std::invalid_argument("bishop_stress: chi must lie in [0, 1]");
  }
  return sigma_net + chi * s;
}

}  // namespace aspi::soil
