// Secant shear modulus after Oztoprak & Bolton (2013), dry and unsaturated (docs/theory.md section
// 1).
#include "soil/shear_modulus.hpp"

#include <cmath>
#include <stdexcept>

#include "soil/bishop.hpp"

namespace aspi::soil {

double oztoprak_bolton_G(double A, double m, double e, double sigma, double p_ref, double G_ref) {
  if (!(A > 0.0 && std::isfinite(A))) {
    throw std::invalid_argument("oztoprak_bolton_G: A must be finite and > 0");
  }
  if (!(m >= 0.0 && std::isfinite(m))) {
    throw std::invalid_argument("oztoprak_bolton_G: exponent m must be finite and >= 0");
  }
  if (!(e >= 0.0 && std::isfinite(e))) {
    throw std::invalid_argument("oztoprak_bolton_G: void ratio must be finite and >= 0");
  }
  if (!(sigma >= 0.0 && std::isfinite(sigma))) {
    throw std::invalid_argument("oztoprak_bolton_G: confining stress must be finite and >= 0");
  }
  if (!(p_ref > 0.0 && G_ref > 0.0 && std::isfinite(p_ref) && std::isfinite(G_ref))) {
    throw std::invalid_argument("oztoprak_bolton_G: p_ref and G_ref must be finite and > 0");
  }
  const double one_plus_e = 1.0 + e;
  return A * G_ref / (one_plus_e * one_plus_e * one_plus_e) * std::pow(sigma / p_ref, m);
}

double unsaturated_G(double A, double M, double e, double sigma_net, double s, double chi,
                     double p_ref, double G_ref) {
  return oztoprak_bolton_G(A, M, e, bishop_stress(sigma_net, s, chi), p_ref, G_ref);
}

}  // namespace aspi::soil
