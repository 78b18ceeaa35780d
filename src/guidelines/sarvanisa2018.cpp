// Sarvanis et al. (2018) softening axial soil spring t(u) (docs/theory.md section 5).
#include "guidelines/sarvanisa2018.hpp"

#include <cmath>
#include <stdexcept>

#include "soil/soil_constants.hpp"

namespace aspi::guidelines {

namespace {

void validate(const Sarvanisa2018Spring& p) {
  const double half_pi = 0.5 * soil::pi;
  if (!(p.D > 0.0 && std::isfinite(p.D))) {
    throw std::invalid_argument("sarvanisa2018_t: diameter must be finite and > 0");
  }
  if (!(p.sigma_c >= 0.0 && std::isfinite(p.sigma_c) && p.K0 > 0.0 && std::isfinite(p.K0))) {
    throw std::invalid_argument("sarvanisa2018_t: need sigma_c' >= 0 and K0 > 0");
  }
  if (!(p.dsigma_peak >= 0.0 && p.dsigma_res >= 0.0 && std::isfinite(p.dsigma_peak) &&
        std::isfinite(p.dsigma_res))) {
    throw std::invalid_argument("sarvanisa2018_t: dilation stress increases must be >= 0");
  }
  if (!(p.phi_m >= 0.0 && p.phi_m < half_pi && p.phi_res >= 0.0 && p.phi_res < half_pi)) {
    throw std::invalid_argument("sarvanisa2018_t: friction angles must lie in [0, pi/2) rad");
  }
  if (!(p.f > 0.0 && p.f <= 1.0)) {
    throw std::invalid_argument("sarvanisa2018_t: coating factor must lie in (0, 1]");
  }
  if (!(p.u_c > 0.0 && std::isfinite(p.u_c) && p.a_s > 0.0 && std::isfinite(p.a_s))) {
    throw std::invalid_argument("sarvanisa2018_t: need u_c > 0 and a_s > 0");
  }
}

}  // namespace

double sarvanisa2018_t(const Sarvanisa2018Spring& p, double u) {
  validate(p);
  if (!std::isfinite(u)) {
    throw std::invalid_argument("sarvanisa2018_t: displacement must be finite");
  }
  const double sigma_0 = 0.5 * (1.0 + p.K0) * p.sigma_c;
  const double mu_m = std::tan(p.f * p.phi_m);
  const double a = std::abs(u);
  double t = 0.0;
  if (a <= p.u_c) {
    t = soil::pi * p.D * (a / p.u_c) * (sigma_0 + p.dsigma_peak) * mu_m;
  } else {
    const double decay = std::exp(-p.a_s * (a - p.u_c));
    const double mu_res = std::tan(p.f * p.phi_res);
    const double dsigma = p.dsigma_res + (p.dsigma_peak - p.dsigma_res) * decay;
    const double mu = mu_res + (mu_m - mu_res) * decay;
    t = soil::pi * p.D * (sigma_0 + dsigma) * mu;
  }
  return std::copysign(t, u);
}

}  // namespace aspi::guidelines
