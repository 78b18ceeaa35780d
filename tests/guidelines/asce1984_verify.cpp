// Verification of guidelines/asce1984.hpp on the thesis's dry pull-outs (docs/theory.md section 5,
// 4, 5).
#include "guidelines/asce1984.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "soil/k0.hpp"
#include "soil/soil_constants.hpp"

namespace aspi::guidelines {
namespace {

using soil::deg;

TEST(Asce1984Verify, Rough34kPaHandValue) {
  // D = 0.102 m, sigma_c' = 34 kPa, K0 = 1 - sin(39.6 deg) = 0.362576:
  // pi*D*(1 + K0)/2*sigma_c' = 0.320442*0.681288*34 = 7.42266 kN/m; with the measured rough
  // interface peak delta = 37.9 deg (tan = 0.778474): T = 5.7784 kN/m.
  const double K0 = soil::k0_jaky(39.6 * deg);
  EXPECT_NEAR(asce1984_sand_T(0.102, 34e3, K0, 37.9 * deg), 5778.4, 0.1);
}

TEST(Asce1984Verify, MeasuredPeaksExceedGuidelineWithPeakDelta) {
  // docs/theory.md section 10: the first-load peak exceeds the guideline value with the peak delta
  // by 64-95 % (rough, delta 37.9 deg) and 35-60 % (smooth, delta 18.4 deg, T_smooth =
  // T_rough/2.85).
  const double K0 = soil::k0_jaky(39.6 * deg);
  const double sigma[3] = {17e3, 34e3, 50e3};
  const double T_rough[3] = {5.63e3, 9.49e3, 14.02e3};
  for (int i = 0; i < 3; ++i) {
    const double excess_rough = T_rough[i] / asce1984_sand_T(0.102, sigma[i], K0, 37.9 * deg) - 1.0;
    EXPECT_GE(excess_rough, 0.635);
    EXPECT_LE(excess_rough, 0.955);
    const double excess_smooth =
        T_rough[i] / 2.85 / asce1984_sand_T(0.102, sigma[i], K0, 18.4 * deg) - 1.0;
    EXPECT_GE(excess_smooth, 0.345);
    EXPECT_LE(excess_smooth, 0.605);
  }
  // Smooth normalised resistance T/(pi*D*(1 + K0)/2*sigma_c') = 0.45-0.54: it is tan(delta_mob).
  EXPECT_NEAR(9.49e3 / 2.85 / asce1984_sand_T(0.102, 34e3, K0, 45.0 * deg), 0.449, 1e-3);
}

}  // namespace
}  // namespace aspi::guidelines
