// Verification of soil/bolton_dilatancy.hpp: the thesis's worked check (docs/theory.md section 1).
#include "soil/bolton_dilatancy.hpp"

#include <gtest/gtest.h>

#include "soil/k0.hpp"
#include "soil/soil_constants.hpp"

namespace aspi::soil {
namespace {

TEST(BoltonDilatancyVerify, ThesisWorkedCheck) {
  // Smooth pipe, sigma_c' 34 kPa, phi' 39.6 deg, I_D 0.85: K0 = 0.362576,
  // sigma_i' = 34*(1 + K0)/2 = 23.1638 kPa, ln = 3.14258, Q = 7.1 + 0.75*3.14258 = 9.45694,
  // I_R = 0.85*(9.45694 - 3.14258) - 1 = 4.36720, psi_max = 3.8/0.62*4.36720 = 26.77 deg.
  const double sigma_i = 34e3 * (1.0 + k0_jaky(39.6 * deg)) / 2.0;
  EXPECT_NEAR(sigma_i, 23.1638e3, 0.1);
  EXPECT_NEAR(bolton_relative_dilatancy_index(0.85, sigma_i, sigma_i), 4.36720, 1e-5);
  EXPECT_NEAR(bolton_psi_max(0.85, sigma_i, sigma_i) / deg, 26.767, 1e-3);
  EXPECT_NEAR(bolton_psi_max(0.85, sigma_i, sigma_i) / deg, 26.8, 0.05);
  // Bolton's own bound I_R <= 4 would give 24.5 deg instead, which the thesis does not use.
  BoltonDilatancyParams capped;
  capped.I_R_max = 4.0;
  EXPECT_NEAR(bolton_psi_max(0.85, sigma_i, sigma_i, capped) / deg, 24.516, 1e-3);
}

TEST(BoltonDilatancyVerify, OtherThesisPressures) {
  // 17 kPa: sigma_i 11.582 kPa, psi 27.67 deg; 50 kPa: sigma_i 34.064 kPa, psi 26.26 deg.
  EXPECT_NEAR(bolton_psi_max(0.85, 11.5819e3, 11.5819e3) / deg, 27.669, 1e-3);
  EXPECT_NEAR(bolton_psi_max(0.85, 34.0644e3, 34.0644e3) / deg, 26.264, 1e-3);
}

}  // namespace
}  // namespace aspi::soil
