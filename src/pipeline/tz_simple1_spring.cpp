// TzSimple1-type axial soil spring with its cyclic rule (docs/theory.md section 5, OpenSees
// TzSimple1).
#include "pipeline/tz_simple1_spring.hpp"

#include <cmath>
#include <stdexcept>

namespace aspi::pipeline {

TzSimple1Spring::TzSimple1Spring(const guidelines::TzSimple1Backbone& b) {
  if (!(b.t_ult > 0.0 && std::isfinite(b.t_ult) && b.z50 > 0.0 && std::isfinite(b.z50)))
    throw std::invalid_argument("TzSimple1 spring needs finite t_ult > 0 and z50 > 0");
  const guidelines::TzSimple1Shape sh = guidelines::tzsimple1_shape(b.type);
  t_ult_ = b.t_ult;
  zr_ = sh.c * b.z50;
  n_ = sh.n;
  k_e_ = sh.elastic * b.t_ult / b.z50;
  c_.k = t_.k = initial_tangent();
}

double TzSimple1Spring::initial_tangent() const {
  const double k_p = n_ * t_ult_ / zr_;
  return 1.0 / (1.0 / k_e_ + 1.0 / k_p);
}

bool TzSimple1Spring::trial(double z, std::string& why) {
  if (!std::isfinite(z)) {
    why = "non-finite displacement in a TzSimple1 spring";
    return false;
  }
  t_ = c_;
  const double dz = z - c_.z;
  if (dz == 0.0) return true;
  const double d = dz > 0.0 ? 1.0 : -1.0;
  if (c_.dir != 0.0 && d != c_.dir) {  // reversal: the plastic branch restarts here
    t_.z0 = c_.z_p;
    t_.t0 = c_.t;
  }
  t_.dir = d;
  // Along the branch z_p = z0 + d xi (xi >= 0); with gap = t_ult - d t0 >= 0,
  //   d (t(xi) - t0) = gap (1 - r^n),  r = zr / (zr + xi),
  // and z = z0 + d xi + t/k_e gives h(xi) = xi + gap (1 - r^n)/k_e = L, h increasing, h(0) = 0.
  const double gap = std::max(0.0, t_ult_ - d * t_.t0);
  const double L = d * (z - t_.z0 - t_.t0 / k_e_);
  // Newton on h from below: h is concave (h' falls with xi), so every iterate stays left of the
  // root and the iteration climbs to it monotonically, bracketed in [0, L]. Two lower bounds
  // start it: the tangent at the origin (L / h'(0)) and, far along the branch where r^n ~ 0,
  // L - gap/k_e (since h(L - a) = L - a r^n <= L with a = gap/k_e). One power per iteration:
  // r^(n+1) = r^n r.
  const double a = gap / k_e_;  // elastic share of the remaining resistance (m)
  double xi = 0.0, rn = 1.0, r = 1.0;
  if (L > 0.0) {
    double lo = 0.0, hi = L;
    xi = std::min(L, std::max(L / (1.0 + a * n_ / zr_), L - a));
    for (int it = 0; it < 100; ++it) {
      r = zr_ / (zr_ + xi);
      rn = std::pow(r, n_);
      const double g = xi + a * (1.0 - rn) - L;
      if (g > 0.0)
        hi = xi;
      else
        lo = xi;
      double next = xi - g / (1.0 + a * n_ / zr_ * rn * r);
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      const bool done = std::abs(next - xi) <= 1e-14 * (L + zr_);
      xi = next;
      if (done) break;
    }
    r = zr_ / (zr_ + xi);
    rn = std::pow(r, n_);
  }
  t_.z = z;
  t_.z_p = t_.z0 + d * xi;
  t_.t = d * t_ult_ - d * gap * rn;
  // Tangent: plastic k_p = gap n r^(n+1)/zr in series with k_e (L <= 0 cannot happen along a
  // branch that starts at the committed state, but keep the tangent finite).
  const double k_p = gap * n_ / zr_ * rn * r;
  t_.k = k_p > 0.0 ? 1.0 / (1.0 / k_e_ + 1.0 / k_p) : 0.0;
  if (!std::isfinite(t_.t) || !std::isfinite(t_.k)) {
    why = "TzSimple1 spring could not be integrated";
    return false;
  }
  return true;
}

void TzSimple1Spring::save_state(std::vector<double>& out) const {
  out.insert(out.end(), {c_.z, c_.z_p, c_.t, c_.z0, c_.t0, c_.dir, c_.k});
}

void TzSimple1Spring::restore_state(const double*& in) {
  c_.z = in[0];
  c_.z_p = in[1];
  c_.t = in[2];
  c_.z0 = in[3];
  c_.t0 = in[4];
  c_.dir = in[5];
  c_.k = in[6];
  in += 7;
  t_ = c_;
}

}  // namespace aspi::pipeline
