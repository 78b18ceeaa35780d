// Peak dilation angle from Bolton's (1986) dilatancy index, thesis form (docs/theory.md section 1).
#include "soil/bolton_dilatancy.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "soil/soil_constants.hpp"

namespace aspi::soil {

double bolton_relative_dilatancy_index(double I_D, double sigma_i, double sigma_f,
                                       const BoltonDilatancyParams& p) {
  if (!(I_D >= 0.0 && I_D <= 1.0)) {
    throw std::invalid_argument("bolton_relative_dilatancy_index: I_D must lie in [0, 1]");
  }
  if (!(sigma_i > 0.0 && sigma_f > 0.0 && std::isfinite(sigma_i) && std::isfinite(sigma_f))) {
    throw std::invalid_argument("bolton_relative_dilatancy_index: stresses must be finite and > 0");
  }
  // The fit is in kPa: convert once here.
  const double Q = p.Q_0 + p.Q_1 * std::log(sigma_i / kPa);
  return I_D * (Q - std::log(sigma_f / kPa)) - p.R;
}

double bolton_psi_max(double I_D, double sigma_i, double sigma_f, const BoltonDilatancyParams& p) {
  if (!(p.a_psi > 0.0 && p.A_psi >= 0.0 && p.I_R_max >= 0.0)) {
    throw std::invalid_argument("bolton_psi_max: need a_psi > 0, A_psi >= 0, I_R_max >= 0");
  }
  const double I_R = std::min(bolton_relative_dilatancy_index(I_D, sigma_i, sigma_f, p), p.I_R_max);
  const double psi_deg = std::max(0.0, p.A_psi / p.a_psi * I_R);
  return psi_deg * deg;
}

}  // namespace aspi::soil
