// Laplace-Young pendular bridges (docs/theory.md section 8): GSL profile integration and tables.
#include "dem/laplace_young.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>

namespace aspi::dem {

namespace {

struct ProfileParams {
  double s_star;
};

// State (x, y, V) against the slope angle psi: dpsi/dx = 1/y + s*/cos(psi) (> 0).
int profile_rhs(double psi, const double u[], double du[], void* params) {
  const double s = static_cast<const ProfileParams*>(params)->s_star;
  const double y = u[1];
  const double c = std::cos(psi);
  const double dx = y * c / (c + s * y);
  du[0] = dx;
  du[1] = std::tan(psi) * dx;
  du[2] = M_PI * y * y * dx;
  return GSL_SUCCESS;
}

/// [-] volume of the unit sphere between the planes x0 < x1 (|x| <= 1): pi (x - x^3/3).
double sphere_slab(double x0, double x1) {
  x0 = std::clamp(x0, -1.0, 1.0);
  x1 = std::clamp(x1, -1.0, 1.0);
  if (x1 <= x0) return 0.0;
  return M_PI * ((x1 - x1 * x1 * x1 / 3.0) - (x0 - x0 * x0 * x0 / 3.0));
}

double branch_top(double theta) { return M_PI / 2 - theta - 1e-3; }

}  // namespace

LaplaceYoungBridge solve_laplace_young(double s_star, double delta, double theta) {
  if (!(s_star > 0.0) || !std::isfinite(s_star))
    throw std::invalid_argument("laplace_young: s* must be > 0");
  if (!(delta > 0.0) || !(delta + theta < M_PI / 2) || theta < 0.0)
    throw std::invalid_argument("laplace_young: need delta > 0, theta >= 0, delta + theta < pi/2");
  ProfileParams par{s_star};
  gsl_odeiv2_system sys{profile_rhs, nullptr, 3, &par};
  const double psi0 = delta + theta - M_PI / 2;  // [rad] < 0: the meniscus falls to the neck
  gsl_odeiv2_driver* drv =
      gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd, 1e-3 * (-psi0), 1e-14, 1e-11);
  const double x_c = std::cos(delta);
  double u[3] = {x_c, std::sin(delta), 0.0};
  double psi = psi0;
  const int status = gsl_odeiv2_driver_apply(drv, &psi, 0.0, u);
  gsl_odeiv2_driver_free(drv);
  if (status != GSL_SUCCESS)
    throw std::runtime_error("laplace_young: profile integration failed (GSL status " +
                             std::to_string(status) + ")");
  const double x_n = u[0];
  // Half the bridge: the revolved profile less sphere 1 inside it (when the spheres overlap,
  // x_n < 1, the mirror sphere's part on this side lies inside sphere 1's cross-sections).
  const double half = u[2] - sphere_slab(x_c, x_n);
  LaplaceYoungBridge b;
  b.delta = delta;
  b.gap = 2.0 * (x_n - 1.0);
  b.volume = 2.0 * half;
  const double sd = std::sin(delta);
  b.force = M_PI * sd * sd * s_star + 2.0 * M_PI * sd * std::sin(delta + theta);
  b.neck = u[1];
  return b;
}

double laplace_young_rupture_gap(double s_star, double theta, double* delta_at) {
  const double top = branch_top(theta);
  const int n = 48;
  const double lo = 1e-6;
  auto at = [&](int k) { return lo * std::pow(top / lo, static_cast<double>(k) / (n - 1)); };
  int best = 0;
  double best_gap = -1e300;
  for (int k = 0; k < n; ++k) {
    const double g = solve_laplace_young(s_star, at(k), theta).gap;
    if (g > best_gap) {
      best_gap = g;
      best = k;
    }
  }
  double a = at(std::max(0, best - 1));
  double b = at(std::min(n - 1, best + 1));
  const double phi = 0.5 * (std::sqrt(5.0) - 1.0);
  double c = b - phi * (b - a);
  double d = a + phi * (b - a);
  double gc = solve_laplace_young(s_star, c, theta).gap;
  double gd = solve_laplace_young(s_star, d, theta).gap;
  while (b - a > 1e-10 * b) {
    if (gc > gd) {
      b = d;
      d = c;
      gd = gc;
      c = b - phi * (b - a);
      gc = solve_laplace_young(s_star, c, theta).gap;
    } else {
      a = c;
      c = d;
      gc = gd;
      d = a + phi * (b - a);
      gd = solve_laplace_young(s_star, d, theta).gap;
    }
  }
  const double delta_t = 0.5 * (a + b);
  if (delta_at) *delta_at = delta_t;
  return std::max({gc, gd, solve_laplace_young(s_star, delta_t, theta).gap});
}

bool solve_laplace_young_at_gap(double s_star, double gap, double theta, LaplaceYoungBridge& out) {
  double delta_t = 0.0;
  const double d_max = laplace_young_rupture_gap(s_star, theta, &delta_t);
  if (gap > d_max) return false;
  double a = delta_t;
  double b = branch_top(theta);
  LaplaceYoungBridge hi = solve_laplace_young(s_star, b, theta);
  if (hi.gap >= gap) {  // the branch ends before this gap: its end state
    out = hi;
    return true;
  }
  for (int it = 0; it < 200 && b - a > 1e-13; ++it) {
    const double m = 0.5 * (a + b);
    if (solve_laplace_young(s_star, m, theta).gap > gap) {
      a = m;
    } else {
      b = m;
    }
  }
  out = solve_laplace_young(s_star, 0.5 * (a + b), theta);
  return true;
}

LaplaceYoungTable::LaplaceYoungTable(double theta, double delta_max) : theta_(theta) {
  if (!(theta >= 0.0 && theta < M_PI / 2))
    throw std::invalid_argument("laplace_young: contact_angle must be in [0, 90) deg");
  const double top = std::min(delta_max, branch_top(theta));
  const int decades = static_cast<int>(std::lround(std::log10(s_max_ / s_min_)));
  const int n_rows = decades * per_decade_ + 1;
  const int n_samples = 97;
  rows_.resize(n_rows);
  for (int i = 0; i < n_rows; ++i) {
    const double s = s_min_ * std::pow(10.0, static_cast<double>(i) / per_decade_);
    double delta_t = 0.0;
    Row& row = rows_[i];
    row.d_max = laplace_young_rupture_gap(s, theta, &delta_t);
    if (!(row.d_max > 0.0) || delta_t >= top)
      throw std::runtime_error("laplace_young: no bridge at positive gap for s* = " +
                               std::to_string(s));
    // End of the branch: the contact angle (gap 0) by bisection, or delta_max before it.
    double end = top;
    if (solve_laplace_young(s, top, theta).gap < 0.0) {
      double a = delta_t;
      for (int it = 0; it < 48; ++it) {
        const double m = 0.5 * (a + end);
        if (solve_laplace_young(s, m, theta).gap > 0.0) {
          a = m;
        } else {
          end = m;
        }
      }
    }
    for (int k = 0; k < n_samples; ++k) {
      const double t = static_cast<double>(k) / (n_samples - 1);
      const double delta = delta_t + (end - delta_t) * t * t;  // dense near rupture
      const LaplaceYoungBridge b = solve_laplace_young(s, delta, theta);
      const double g = k == 0 ? row.d_max : std::min(b.gap, row.gap.back());
      row.gap.push_back(g);
      row.force.push_back(b.force);
      row.volume.push_back(b.volume);
      if (g < 0.0 && k > 0) {  // contact passed: end the row exactly at contact (gap 0)
        const std::size_t m = row.gap.size() - 1;
        const double w = row.gap[m - 1] / (row.gap[m - 1] - row.gap[m]);
        row.gap[m] = 0.0;
        row.force[m] = row.force[m - 1] + w * (row.force[m] - row.force[m - 1]);
        row.volume[m] = row.volume[m - 1] + w * (row.volume[m] - row.volume[m - 1]);
        break;
      }
    }
  }
}

std::shared_ptr<const LaplaceYoungTable> LaplaceYoungTable::shared(double theta) {
  static std::mutex mutex;
  static std::map<double, std::shared_ptr<const LaplaceYoungTable>> cache;
  std::lock_guard<std::mutex> lock(mutex);
  auto& slot = cache[theta];
  if (!slot) slot = std::make_shared<const LaplaceYoungTable>(theta);
  return slot;
}

double LaplaceYoungTable::rupture_gap(double s_star) const {
  const double l = std::clamp(std::log10(s_star / s_min_) * per_decade_, 0.0,
                              static_cast<double>(rows_.size() - 1));
  const std::size_t i = std::min(static_cast<std::size_t>(l), rows_.size() - 2);
  const double w = l - static_cast<double>(i);
  return std::exp((1.0 - w) * std::log(rows_[i].d_max) + w * std::log(rows_[i + 1].d_max));
}

bool LaplaceYoungTable::row_lookup(const Row& row, double u, double& force, double& volume) const {
  const double g = u * row.d_max;
  const std::size_t n = row.gap.size();
  if (g <= row.gap[n - 1]) {  // at or past the branch end (contact, or delta_max before it)
    force = row.force[n - 1];
    volume = row.volume[n - 1];
    return true;
  }
  // gap decreases along the row: first k with gap[k] < g, interpolate on [k - 1, k].
  std::size_t lo = 0;
  std::size_t hi = n - 1;
  while (hi - lo > 1) {
    const std::size_t m = (lo + hi) / 2;
    if (row.gap[m] >= g) {
      lo = m;
    } else {
      hi = m;
    }
  }
  const double span = row.gap[lo] - row.gap[hi];
  const double w = span > 0.0 ? (row.gap[lo] - g) / span : 0.0;
  force = row.force[lo] + w * (row.force[hi] - row.force[lo]);
  volume = row.volume[lo] + w * (row.volume[hi] - row.volume[lo]);
  return true;
}

bool LaplaceYoungTable::lookup(double s_star, double gap, double& force, double& volume) const {
  return interpolate(s_star, gap, force, &volume);
}

bool LaplaceYoungTable::lookup_force(double s_star, double gap, double& force) const {
  return interpolate(s_star, gap, force, nullptr);
}

bool LaplaceYoungTable::interpolate(double s_star, double gap, double& force,
                                    double* volume) const {
  const double l = std::clamp(std::log10(s_star / s_min_) * per_decade_, 0.0,
                              static_cast<double>(rows_.size() - 1));
  const std::size_t i = std::min(static_cast<std::size_t>(l), rows_.size() - 2);
  const double w = l - static_cast<double>(i);
  const double d_max =
      std::exp((1.0 - w) * std::log(rows_[i].d_max) + w * std::log(rows_[i + 1].d_max));
  const double g = gap > 0.0 ? gap : 0.0;
  if (g > d_max) return false;
  const double u = g / d_max;
  double f0, v0, f1, v1;
  row_lookup(rows_[i], u, f0, v0);
  row_lookup(rows_[i + 1], u, f1, v1);
  // Across rows in log-log (F* and V* follow power laws of s*).
  force = std::exp((1.0 - w) * std::log(f0) + w * std::log(f1));
  if (volume) *volume = std::exp((1.0 - w) * std::log(v0) + w * std::log(v1));
  return true;
}

}  // namespace aspi::dem
