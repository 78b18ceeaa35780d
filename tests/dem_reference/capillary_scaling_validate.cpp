// Validate: the capillary scaling law (docs/theory.md section 8) in a reduced triaxial. A sample
// scaled by f_s = 10 (sizes and box), with the suction kept and gamma_t scaled by f_s, carries the
// prototype's deviatoric stress; with gamma_t unscaled it does not. The stored full-size check is
// dem_reference/results/triaxial_scaling_fs10_* (2,448 particles each, to 6 % strain).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "dem/triaxial.hpp"

namespace aspi::dem {
namespace {

/// The stored prototype's sand (0.01-0.02 mm, the thesis's micro-parameters) at 34 kPa and
/// s = 500 kPa, in a cube of 0.1 mm at f_s = 1 (about 300 particles), scaled as a whole by
/// `f_s` with surface tension `gamma` (N/m); compressed to 3 % axial strain at a strain rate
/// divided by f_s (the same number of steps and inertial number).
double q_at_three_percent(double f_s, double gamma) {
  TriaxialSpec s;
  s.side = 0.1e-3 * f_s;
  s.d_min = 0.01e-3;
  s.d_max = 0.02e-3;
  s.f_s = f_s;
  s.porosity = 0.40;
  s.soil.friction_angle = 22.0 * M_PI / 180.0;
  s.soil.rolling_stiffness = 0.8;
  s.soil.rolling_strength = 0.8;
  s.soil.surface_tension = gamma;
  s.sigma_3 = 34e3;
  s.strain_rate = 100.0 / f_s;
  s.axial_strain = 0.03;
  s.capillary = "laplace_young";
  s.suction = 500e3;
  s.seed = 1;
  Triaxial t(s);
  t.prepare();
  while (t.advance(1000) == Triaxial::Phase::compression) {
  }
  const TriaxialRecord r = t.record();
  std::printf(
      "f_s %4.1f gamma_t %.3f N/m: %zu particles, q %.2f kPa at %.4f, S_r %.3g, capillary "
      "stress %.2f kPa\n",
      f_s, gamma, t.sim().particles.size(), r.q * 1e-3, r.axial_strain, r.saturation,
      r.capillary_mean * 1e-3);
  return r.q;
}

// Within 10 % scaled (the tolerance), and the unscaled model off by more than that: the
// unscaled bridges pull 10 times too weakly for the grains.
TEST(CapillaryScalingLaw, ScaledSurfaceTensionKeepsTheDeviatoricStress) {
  const double prototype = q_at_three_percent(1.0, 0.073);
  const double scaled = q_at_three_percent(10.0, 0.73);
  const double unscaled = q_at_three_percent(10.0, 0.073);
  std::printf("scaled %+.1f %%, unscaled %+.1f %%\n", 100 * (scaled / prototype - 1),
              100 * (unscaled / prototype - 1));
  EXPECT_LT(std::abs(scaled - prototype), 0.10 * prototype);
  EXPECT_GT(std::abs(unscaled - prototype), 0.10 * prototype);
}

}  // namespace
}  // namespace aspi::dem
