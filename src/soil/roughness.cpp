// Normalised roughness R_n, roughness factor f_R and hardness rule (docs/theory.md sections 1 and
// 8).
#include "soil/roughness.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace aspi::soil {

double roughness_factor(double R_n, const RoughnessFactorParams& p) {
  if (!(R_n >= 0.0) || std::isnan(R_n)) {
    throw std::invalid_argument("roughness_factor: normalised roughness must be >= 0");
  }
  if (!(p.R_n_min > 0.0 && p.R_n_max > p.R_n_min && std::isfinite(p.R_n_max))) {
    throw std::invalid_argument("roughness_factor: need 0 < R_n_min < R_n_max");
  }
  return p.alpha_R + p.beta_R * std::log(std::clamp(R_n, p.R_n_min, p.R_n_max));
}

double normalised_roughness(double R_max, double d50) {
  if (!(R_max >= 0.0 && std::isfinite(R_max))) {
    throw std::invalid_argument("normalised_roughness: R_max must be finite and >= 0");
  }
  if (!(d50 > 0.0 && std::isfinite(d50))) {
    throw std::invalid_argument("normalised_roughness: d50 must be finite and > 0");
  }
  return R_max / d50;
}

double clump_roughness(double d_sphere, double dl, double d50) {
  if (!(d_sphere > 0.0 && std::isfinite(d_sphere))) {
    throw std::invalid_argument("clump_roughness: sphere diameter must be finite and > 0");
  }
  if (!(dl >= 0.0 && dl <= d_sphere)) {
    throw std::invalid_argument("clump_roughness: spacing must lie in [0, sphere diameter]");
  }
  const double valley = 0.5 * (d_sphere - std::sqrt(d_sphere * d_sphere - dl * dl));
  return normalised_roughness(valley, d50);
}

double effective_roughness(double R_n, double hardness_HRA, double critical_HRA, double R_n_rough) {
  if (!(R_n >= 0.0 && std::isfinite(R_n))) {
    throw std::invalid_argument(
        "effective_roughness: normalised roughness must be finite and >= 0");
  }
  if (!(hardness_HRA >= 0.0 && critical_HRA > 0.0 && R_n_rough > 0.0)) {
    throw std::invalid_argument(
        "effective_roughness: need hardness >= 0, critical hardness > 0, R_n_rough > 0");
  }
  return hardness_HRA < critical_HRA ? std::max(R_n, R_n_rough) : R_n;
}

}  // namespace aspi::soil
