// Suction-controlled pendular bridges from the Laplace-Young equation (docs/theory.md section 8):
// profile integration (GSL) and the dimensionless tables the capillary slot interpolates.
#pragma once

#include <memory>
#include <vector>

namespace aspi::dem {

/// One bridge between two equal spheres (radius ratio 1), dimensionless: lengths / R, suction
/// s* = s R / gamma_t, force F* = F / (gamma_t R), volume V* = V / R^3.
struct LaplaceYoungBridge {
  double delta = 0.0;   ///< [rad] filling angle
  double gap = 0.0;     ///< [-] d* = gap / R between the spheres (< 0: overlap)
  double volume = 0.0;  ///< [-] V* of the whole bridge
  double force = 0.0;   ///< [-] F* = pi sin^2(delta) s* + 2 pi sin(delta) sin(delta + theta)
  double neck = 0.0;    ///< [-] neck radius y_0 / R
};                      // struct LaplaceYoungBridge

/// Integrates the meridian profile y(x) of the bridge, -s/gamma = 1/(y sqrt(1+y'^2)) -
/// y''/(1+y'^2)^(3/2) (s = u_a - u_w > 0: concave meniscus), from the contact line on sphere 1
/// (filling angle delta, contact angle theta [rad], slope y' = -cot(delta + theta)) to the neck
/// (y' = 0, the symmetry plane), with the slope angle psi as the variable (x, y, V are smooth in
/// psi and psi rises monotonically for s > 0), GSL rk8pd at 1e-11 relative tolerance. The gap is
/// twice the neck's distance beyond the sphere's pole. Needs s* > 0, 0 < delta + theta < pi/2.
LaplaceYoungBridge solve_laplace_young(double s_star, double delta, double theta);

/// Direct solve at a given gap d* >= 0: the stable branch (filling angles above the one of the
/// largest gap; the smaller-angle solution of the same gap is the unstable one) by bisection on
/// delta. Returns false when the gap exceeds the largest gap with a solution (rupture).
bool solve_laplace_young_at_gap(double s_star, double gap, double theta, LaplaceYoungBridge& out);

/// [-] largest gap d*_max(s*) with a solution, and the filling angle there (by golden section).
double laplace_young_rupture_gap(double s_star, double theta, double* delta_at = nullptr);

/// Dimensionless tables of the stable branch for one contact angle, computed once: rows at
/// log-spaced s* (1e-2 .. 1e6, 10 per decade), each the branch sampled in delta from the
/// rupture angle to delta_max (densest near rupture). lookup() interpolates linearly in log s*
/// at the same relative gap u = d* / d*_max(s*), and in each row linearly in delta at that gap.
class LaplaceYoungTable {
 public:
  /// theta [rad] contact angle in [0, pi/2); delta_max [rad] largest filling angle kept.
  explicit LaplaceYoungTable(double theta, double delta_max = 1.3);

  /// The table for theta, built once per process and shared (thread-safe).
  static std::shared_ptr<const LaplaceYoungTable> shared(double theta);

  /// [-] d*_max(s*): no bridge beyond it (s* clamped to the table's range).
  double rupture_gap(double s_star) const;
  /// F* and V* at s* and gap d* (clamped at 0: an overlapping pair feels the force at contact);
  /// false beyond rupture. Where the branch ends (delta_max) before contact, the values at
  /// delta_max are returned for the smaller gaps.
  bool lookup(double s_star, double gap, double& force, double& volume) const;
  /// F* only (the engine's per-step call); false beyond rupture.
  bool lookup_force(double s_star, double gap, double& force) const;

  double theta() const { return theta_; }
  double s_star_min() const { return s_min_; }
  double s_star_max() const { return s_max_; }

 private:
  struct Row {
    double d_max = 0.0;          // [-] rupture gap
    std::vector<double> gap;     // [-] decreasing from d_max
    std::vector<double> force;   // [-] F*
    std::vector<double> volume;  // [-] V*
  };
  bool row_lookup(const Row& row, double u, double& force, double& volume) const;
  bool interpolate(double s_star, double gap, double& force, double* volume) const;
  double theta_;
  double s_min_ = 1e-2;
  double s_max_ = 1e6;
  int per_decade_ = 10;
  std::vector<Row> rows_;
};  // class LaplaceYoungTable

}  // namespace aspi::dem
