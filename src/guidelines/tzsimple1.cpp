// Monotonic backbone of the OpenSees TzSimple1 t-z material, types 1 and 2 (docs/theory.md section
// 5).
#include "guidelines/tzsimple1.hpp"

#include <cmath>
#include <stdexcept>

namespace aspi::guidelines {

namespace {

using Shape = TzSimple1Shape;

Shape shape_of(const TzSimple1Backbone& b) {
  if (!(b.t_ult > 0.0 && std::isfinite(b.t_ult) && b.z50 > 0.0 && std::isfinite(b.z50))) {
    throw std::invalid_argument("tzsimple1: t_ult and z50 must be finite and > 0");
  }
  return tzsimple1_shape(b.type);
}

}  // namespace

TzSimple1Shape tzsimple1_shape(TzSimple1Type type) {
  switch (type) {
    case TzSimple1Type::reese_oneill_1987:
      return {0.5, 1.5, 0.70791};
    case TzSimple1Type::mosher_1984:
      return {0.6, 0.85, 2.0504};
  }
  throw std::invalid_argument("tzsimple1: type must be 1 or 2");
}

double tzsimple1_t(const TzSimple1Backbone& b, double z) {
  const Shape sh = shape_of(b);
  if (!std::isfinite(z)) {
    throw std::invalid_argument("tzsimple1_t: displacement must be finite");
  }
  const double z_abs = std::abs(z);
  if (z_abs == 0.0) {
    return 0.0;
  }
  const double zr = sh.c * b.z50;
  const double k_e = sh.elastic * b.t_ult / b.z50;
  // Split z = t/k_e + z_p: solve g(z_p) = t_p(z_p)/k_e + z_p - |z| = 0, which is increasing with
  // g' >= 1 and bracketed by [0, |z|]; safeguarded Newton.
  auto t_p = [&](double zp) { return b.t_ult * (1.0 - std::pow(zr / (zr + zp), sh.n)); };
  auto dt_p = [&](double zp) { return b.t_ult * sh.n / zr * std::pow(zr / (zr + zp), sh.n + 1.0); };
  double lo = 0.0;
  double hi = z_abs;
  double zp = 0.5 * z_abs;
  for (int it = 0; it < 100; ++it) {
    const double g = t_p(zp) / k_e + zp - z_abs;
    if (g > 0.0) {
      hi = zp;
    } else {
      lo = zp;
    }
    const double step = g / (dt_p(zp) / k_e + 1.0);
    double next = zp - step;
    if (!(next > lo && next < hi)) {
      next = 0.5 * (lo + hi);
    }
    if (std::abs(next - zp) <= 1e-15 * (z_abs + b.z50)) {
      zp = next;
      break;
    }
    zp = next;
  }
  return std::copysign(t_p(zp), z);
}

double tzsimple1_initial_tangent(const TzSimple1Backbone& b) {
  const Shape sh = shape_of(b);
  const double k_e = sh.elastic * b.t_ult / b.z50;
  const double k_p = sh.n * b.t_ult / (sh.c * b.z50);
  return 1.0 / (1.0 / k_e + 1.0 / k_p);
}

}  // namespace aspi::guidelines
