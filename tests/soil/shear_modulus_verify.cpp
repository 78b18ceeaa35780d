// Verification of soil/shear_modulus.hpp with the thesis soils (docs/theory.md section 1, 4).
#include "soil/shear_modulus.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace aspi::soil {
namespace {

TEST(ShearModulusVerify, FujianSandAtTenPercentStrain) {
  // A = 126, m = 1, p_a = 100 kPa; e = 0.797 - 0.85*0.271 = 0.56665, (1 + e)^3 = 3.84527;
  // sigma_i = 34*(1 + 0.362576)/2 = 23.1638 kPa; G = 126*100/3.84527*0.231638 = 759.04 kPa.
  EXPECT_NEAR(oztoprak_bolton_G(126.0, 1.0, 0.56665, 23.1638e3), 759.04e3, 0.05e3);
}

TEST(ShearModulusVerify, ClayeySandWithKiloPascalReference) {
  // The thesis's A = 6.113, M = 0.448 give G_u = 118 kPa with p_ref = G_ref = 100 kPa, too soft
  // for its own dilation share. Read as G_u [MPa] = A/(1+e)^3 * (sigma' [kPa])^M, i.e.
  // p_ref = 1 kPa and G_ref = 1 MPa: at s = 70.2 kPa, S_r 0.692, chi = S_r^2 = 0.4789,
  // sigma_net = 17*(1 + 0.384339)/2 = 11.767 kPa: sigma' = 11.767 + 33.617 = 45.384 kPa,
  // (1.538)^3 = 3.63805, 45.384^0.448 = 5.5245, G_u = 6.113/3.63805*5.5245 = 9.283 MPa.
  const double chi = std::pow(0.692, 2.0);
  EXPECT_NEAR(unsaturated_G(6.113, 0.448, 0.538, 11.767e3, 70.2e3, chi, 1e3, 1e6), 9.283e6,
              0.005e6);
  EXPECT_NEAR(unsaturated_G(6.113, 0.448, 0.538, 11.767e3, 70.2e3, chi), 0.1179e6, 0.0005e6);
}

}  // namespace
}  // namespace aspi::soil
