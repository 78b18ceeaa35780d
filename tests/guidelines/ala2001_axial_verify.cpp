// Verification of guidelines/ala2001_axial.hpp on the thesis's dry tests (docs/theory.md, 2, 4).
#include "guidelines/ala2001_axial.hpp"

#include <gtest/gtest.h>

#include "soil/k0.hpp"
#include "soil/soil_constants.hpp"

namespace aspi::guidelines {
namespace {

using soil::deg;

TEST(Ala2001AxialVerify, ThesisRoughPipe34kPa) {
  // D = 0.102 m, sigma_c' = 34 kPa, phi' = 39.6 deg, f = 0.8 (rough steel):
  // K0 = 0.362576, pi*D = 0.320442 m, (1 + K0)/2 = 0.681288,
  // pi*D*(1 + K0)/2*sigma_c' = 7422.66 N/m, tan(0.8*39.6 = 31.68 deg) = 0.617129,
  // T_u = 4580.75 N/m = 4.58 kN/m (measured 9.49 kN/m).
  const double K0 = soil::k0_jaky(39.6 * deg);
  const double T = ala2001_axial_T({0.102, 34e3, K0, 39.6 * deg, 0.8, 0.0});
  EXPECT_NEAR(T, 4580.75, 0.05);
}

TEST(Ala2001AxialVerify, GuidelineRoughToSmoothRatio) {
  // docs/theory.md: rough pipes carry 2.70-2.85 times the smooth resistance; the
  // guidelines predict 1.17: tan(0.8*39.6 deg)/tan(0.7*39.6 deg) = 0.617129/0.525452 = 1.1745.
  const double K0 = soil::k0_jaky(39.6 * deg);
  for (double sigma_c : {17e3, 34e3, 50e3}) {
    const double rough =
        ala2001_axial_T({0.102, sigma_c, K0, 39.6 * deg, coating_factor(Coating::rough_steel), 0});
    const double smooth =
        ala2001_axial_T({0.102, sigma_c, K0, 39.6 * deg, coating_factor(Coating::smooth_steel), 0});
    EXPECT_NEAR(rough / smooth, 1.1745, 1e-4);
  }
  EXPECT_NEAR(ala2001_axial_T({0.102, 17e3, K0, 39.6 * deg, 0.8, 0.0}), 2290.38, 0.05);
  EXPECT_NEAR(ala2001_axial_T({0.102, 50e3, K0, 39.6 * deg, 0.8, 0.0}), 6736.40, 0.05);
}

}  // namespace
}  // namespace aspi::guidelines
