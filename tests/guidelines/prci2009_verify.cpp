// Verification of guidelines/prci2009.hpp against hand values (docs/theory.md section 5).
#include "guidelines/prci2009.hpp"

#include <gtest/gtest.h>

#include "soil/k0.hpp"
#include "soil/soil_constants.hpp"

namespace aspi::guidelines {
namespace {

using soil::deg;

TEST(Prci2009Verify, AlphaBoundsHandValues) {
  // 0.7*(120/200)^0.8 = 0.7*0.664540 = 0.465178; 0.7*(120/1000)^0.8 = 0.128364;
  // 0.5*(550/1000)^0.8 = 0.309928; 0.5*(550/600)^0.8 = 0.466379.
  EXPECT_NEAR(prci2009_alpha_lower(200e3), 0.465178, 1e-6);
  EXPECT_NEAR(prci2009_alpha_lower(1000e3), 0.128364, 1e-6);
  EXPECT_NEAR(prci2009_alpha_upper(1000e3), 0.309928, 1e-6);
  EXPECT_NEAR(prci2009_alpha_upper(600e3), 0.466379, 1e-6);
}

TEST(Prci2009Verify, ThesisRoughPipeDilativeBound) {
  // Rough-34 with f = 0.8, phi_m = 39.6 deg: K = K0 reproduces ALA (4580.75 N/m); the dilative
  // bound K = 2 gives pi*0.102*1.5*34e3*0.617129 = 10085.5 N/m, which brackets the measured
  // 9.49 kN/m.
  const double K0 = soil::k0_jaky(39.6 * deg);
  EXPECT_NEAR(prci2009_axial_T({0.102, 34e3, K0, 39.6 * deg, 0.8, 1.0, 0.0}), 4580.75, 0.05);
  const double T2 = prci2009_axial_T({0.102, 34e3, 2.0, 39.6 * deg, 0.8, 1.0, 0.0});
  EXPECT_NEAR(T2, 10085.5, 0.1);
  EXPECT_GT(T2, 9.49e3);
}

}  // namespace
}  // namespace aspi::guidelines
