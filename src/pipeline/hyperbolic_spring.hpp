// Hyperbolic transverse soil spring (ALA 2001 App. B form) with Masing unloading (docs/theory.md
// section 5).
#pragma once

#include <vector>

#include "pipeline/soil_spring.hpp"

namespace aspi::pipeline {

/// One side of a hyperbolic backbone: r = z / (A + B z) for z >= 0 with A = 0.15 z_u/r_u and
/// B = 0.85/r_u (ALA 2001 Appendix B), so r(z_u) = r_u, the initial tangent is 1/A =
/// r_u/(0.15 z_u), and the resistance is capped at the capacity r_u beyond z_u.
struct HyperbolicBranch {
  double r_u = 0.0;  ///< capacity (N/m), > 0
  double z_u = 0.0;  ///< displacement where the capacity is reached (m), > 0
  double A() const { return 0.15 * z_u / r_u; }  ///< (m^2/N)
  double B() const { return 0.85 / r_u; }        ///< (m/N)
  /// Backbone r(x) for x >= 0 (N/m) and its slope (N/m^2), capped at r_u.
  double r(double x) const;
  double dr(double x) const;
};

/// A transverse spring on the ALA hyperbolic backbone, possibly different on the two sides (the
/// vertical spring: uplift Q_u for z > 0, bearing Q_d for z < 0). Unloading and reloading follow
/// Masing's rule: after a reversal at (z_r, r_r) the curve in direction d is
///   r = r_r + d 2 f_d(|z - z_r| / 2),
/// f_d the backbone of the side the spring now moves towards, so it starts at the initial
/// tangent and closes a symmetric loop; it is capped at that side's capacity (where it flows).
/// Only the last reversal is remembered (no return to earlier branches). The direction of a
/// trial is that of z - z_committed, so a Newton iteration integrates from the committed state.
class HyperbolicSpring final : public SoilSpring {
 public:
  /// @param positive branch for z > 0; @param negative branch for z < 0 (its capacity > 0)
  HyperbolicSpring(const HyperbolicBranch& positive, const HyperbolicBranch& negative);
  bool trial(double z, std::string& why) override;
  void update() override { c_ = t_; }
  void revert() override { t_ = c_; }
  double resistance() const override { return t_.r; }  ///< r (N/m), same sign as z
  double tangent() const override { return t_.k; }     ///< dr/dz (N/m^2)
  void save_state(std::vector<double>& out) const override;
  void restore_state(const double*& in) override;

 private:
  struct State {
    double z = 0.0;      ///< displacement (m)
    double r = 0.0;      ///< resistance (N/m)
    double z_r = 0.0;    ///< displacement at the origin of the branch (m)
    double r_r = 0.0;    ///< resistance there (N/m)
    double dir = 0.0;    ///< direction of the branch, +1 / -1, 0 at rest
    double scale = 1.0;  ///< 1 on the virgin backbone, 2 after a reversal (Masing)
    double k = 0.0;      ///< tangent (N/m^2)
  };
  HyperbolicBranch pos_, neg_;
  State c_, t_;
};

}  // namespace aspi::pipeline
