// Uniaxial steel laws: bilinear kinematic return mapping and Ramberg-Osgood with Masing branches.
#include "pipeline/steel_law.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace aspi::pipeline {

namespace {

/// Axial elastic range under hoop stress sigma_h: centre c0 = sigma_h/2 and radius r of the
/// plane-stress von Mises ellipse. A hoop stress beyond yield (burst) keeps a tiny radius so the
/// law stays defined; the pipe has failed long before.
void axial_range(double sigma_y, double sigma_h, double& c0, double& r) {
  c0 = 0.5 * sigma_h;
  const double r2 = sigma_y * sigma_y - 0.75 * sigma_h * sigma_h;
  r = std::sqrt(std::max(r2, 1e-6 * sigma_y * sigma_y));
}

}  // namespace

void SteelLaw::validate() const {
  if (!(E > 0.0)) throw std::invalid_argument("steel Young's modulus must be > 0");
  if (kind == Kind::elastic) return;
  if (!(sigma_y > 0.0)) throw std::invalid_argument("steel yield_strength must be > 0");
  if (!(sigma_u >= sigma_y))
    throw std::invalid_argument("steel ultimate_strength must be >= yield_strength");
  if (kind == Kind::bilinear && !(eps_u > sigma_y / E))
    throw std::invalid_argument("steel uniform_strain must exceed the yield strain sigma_y/E");
  if (kind == Kind::ramberg_osgood) {
    if (!(n > 1.0)) throw std::invalid_argument("steel Ramberg-Osgood exponent must be > 1");
    if (!(ro_K() > 0.0))
      throw std::invalid_argument(
          "steel yield_strength must be below E * 0.5 % (yield is defined at 0.5 % total strain)");
  }
}

double SteelLaw::hardening_tangent() const { return (sigma_u - sigma_y) / (eps_u - sigma_y / E); }

double SteelLaw::ro_curve(double eps, double c0, double r, double& tangent) const {
  const double x = eps - c0 / E, ax = std::abs(x), K = ro_K();
  if (ax == 0.0) {
    tangent = E;
    return c0;
  }
  // f(s) = s/E + K (s/r)^n - |x| is convex and increasing for s >= 0; Newton from the smaller of
  // the two one-term solutions (where f >= 0) decreases monotonically to the root.
  double s = std::min(E * ax, r * std::pow(ax / K, 1.0 / n));
  double dfds = 1.0 / E;
  for (int it = 0; it < 100; ++it) {
    const double q = std::pow(s / r, n - 1.0);
    const double f = s / E + K * q * (s / r) - ax;
    dfds = 1.0 / E + K * n * q / r;
    const double ds = f / dfds;
    s -= ds;
    if (std::abs(ds) <= 1e-15 * s) break;
  }
  tangent = 1.0 / (1.0 / E + K * n * std::pow(s / r, n - 1.0) / r);
  return c0 + (x > 0.0 ? s : -s);
}

double SteelLaw::stress(const FibreState& c, double eps, double sigma_h, FibreState& t,
                        double& tangent) const {
  t = c;
  t.eps = eps;
  if (kind == Kind::elastic) {
    tangent = E;
    return t.sigma = E * eps;
  }
  double c0, r;
  axial_range(sigma_y, sigma_h, c0, r);
  if (kind == Kind::bilinear) {
    const double Et = hardening_tangent();
    const double H = E * Et / (E - Et);  // plastic modulus
    const double sigma_tr = E * (eps - c.eps_r);
    const double xi = sigma_tr - H * c.eps_r - c0;
    const double f = std::abs(xi) - r;
    if (f <= 0.0) {
      tangent = E;
      return t.sigma = sigma_tr;
    }
    const double dg = f / (E + H), sg = xi > 0.0 ? 1.0 : -1.0;
    t.eps_r = c.eps_r + sg * dg;
    tangent = Et;
    return t.sigma = sigma_tr - E * sg * dg;
  }
  // Ramberg-Osgood with Masing branches. The loading direction is taken against the committed
  // strain, so every trial of a step is path-independent.
  const double de = eps - c.eps;
  const double d = de > 0.0 ? 1.0 : (de < 0.0 ? -1.0 : (c.mode < 0.0 ? -1.0 : 1.0));
  const double c_dir = c.mode > 0.0 ? 1.0 : (c.mode < 0.0 ? -1.0 : 0.0);
  bool backbone = c.mode == 0.0 || (std::abs(c.mode) == 2.0 && c_dir == d);
  if (!backbone && c_dir != d) {  // reversal at the committed point
    if (std::abs(c.mode) == 2.0) t.sigma_env = std::max(c.sigma_env, std::abs(c.sigma - c0));
    t.eps_r = c.eps;
    t.sigma_r = c.sigma;
  }
  if (!backbone) {
    double tan_half;
    const double y = 2.0 * ro_curve(0.5 * (eps - t.eps_r), 0.0, r, tan_half);
    const double sigma = t.sigma_r + y;
    if (d * (sigma - c0) < t.sigma_env) {
      t.mode = d;
      tangent = tan_half;
      return t.sigma = sigma;
    }
    backbone = true;  // the branch has reached the envelope: back onto the backbone
  }
  t.mode = 2.0 * d;
  t.sigma = ro_curve(eps, c0, r, tangent);
  t.sigma_env = std::max(t.sigma_env, std::abs(t.sigma - c0));
  return t.sigma;
}

}  // namespace aspi::pipeline
