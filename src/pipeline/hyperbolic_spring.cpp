// Hyperbolic transverse soil spring (ALA 2001 App. B form) with Masing unloading (docs/theory.md
// section 5).
#include "pipeline/hyperbolic_spring.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace aspi::pipeline {

double HyperbolicBranch::r(double x) const {
  if (x >= z_u) return r_u;
  return x / (A() + B() * x);
}

double HyperbolicBranch::dr(double x) const {
  if (x >= z_u) return 0.0;
  const double den = A() + B() * x;
  return A() / (den * den);
}

HyperbolicSpring::HyperbolicSpring(const HyperbolicBranch& positive,
                                   const HyperbolicBranch& negative)
    : pos_(positive), neg_(negative) {
  for (const HyperbolicBranch* b : {&pos_, &neg_})
    if (!(b->r_u > 0.0 && std::isfinite(b->r_u) && b->z_u > 0.0 && std::isfinite(b->z_u)))
      throw std::invalid_argument("hyperbolic spring needs capacities > 0 and displacements > 0");
  c_.k = t_.k = pos_.dr(0.0);
}

bool HyperbolicSpring::trial(double z, std::string& why) {
  if (!std::isfinite(z)) {
    why = "non-finite displacement in a hyperbolic spring";
    return false;
  }
  t_ = c_;
  const double dz = z - c_.z;
  if (dz == 0.0) return true;
  const double d = dz > 0.0 ? 1.0 : -1.0;
  if (c_.dir != 0.0 && d != c_.dir) {  // reversal: a Masing branch starts here
    t_.z_r = c_.z;
    t_.r_r = c_.r;
    t_.scale = 2.0;
  }
  t_.dir = d;
  const HyperbolicBranch& b = d > 0.0 ? pos_ : neg_;
  const double x = d * (z - t_.z_r) / t_.scale;  // >= 0 along the branch
  double r = t_.r_r + d * t_.scale * b.r(x);
  double k = b.dr(x);
  // Capped at the capacity of the side it moves towards (it flows there).
  if (d > 0.0 && r >= pos_.r_u) {
    r = pos_.r_u;
    k = 0.0;
  } else if (d < 0.0 && r <= -neg_.r_u) {
    r = -neg_.r_u;
    k = 0.0;
  }
  t_.z = z;
  t_.r = r;
  t_.k = k;
  return true;
}

void HyperbolicSpring::save_state(std::vector<double>& out) const {
  out.insert(out.end(), {c_.z, c_.r, c_.z_r, c_.r_r, c_.dir, c_.scale, c_.k});
}

void HyperbolicSpring::restore_state(const double*& in) {
  c_.z = in[0];
  c_.r = in[1];
  c_.z_r = in[2];
  c_.r_r = in[3];
  c_.dir = in[4];
  c_.scale = in[5];
  c_.k = in[6];
  in += 7;
  t_ = c_;
}

}  // namespace aspi::pipeline
