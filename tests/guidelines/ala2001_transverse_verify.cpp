// Regression of guidelines/ala2001_transverse.hpp and ALA T_u (ALA 2001 Appendix B; docs/theory.md
// section 5).
#include "guidelines/ala2001_transverse.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "guidelines/ala2001_axial.hpp"
#include "soil/k0.hpp"
#include "soil/soil_constants.hpp"

namespace aspi::guidelines {
namespace {

using soil::deg;

// D = 0.5 m, H = 1.5 m (centreline depth, x = H/D = 3), phi = 35 deg, gamma = 18 kN/m^3,
// f = 0.8, c = 0. Hand values:
// N_qh = 6.816 + 2.019*3 - 0.146*9 + 7.651e-3*27 - 1.683e-4*81 = 11.752;
// N_q = exp(pi*tan 35)*tan^2(62.5) = 9.0227*3.6902 = 33.296; N_qv = 35*3/44 = 2.386;
// N_gamma = exp(6.3 - 2.5) = 44.70; gamma*H*D = 13.5 kN/m:
// P_u = 11.752*13.5 = 158.65; Q_u = 2.386*13.5 = 32.22;
// Q_d = 33.296*13.5 + 44.70*18*0.25/2 = 449.50 + 100.58 = 550.08 kN/m;
// T_u = pi*0.5*(1 + 0.426424)/2*27 kPa*tan(28 deg) = 1.120296*27*0.531709 = 16.08 kN/m.
const Ala2001TransverseInput kCase{0.5, 1.5, 18e3, 35.0 * deg, 0.0};

double rel(double a, double b) { return std::abs(a / b - 1.0); }

TEST(Ala2001TransverseVerify, BearingFactors) {
  EXPECT_LT(rel(ala2001_N_qh(kCase.phi, kCase.H, kCase.D), 11.752), 5e-5);
  EXPECT_LT(rel(ala2001_N_q(kCase.phi), 33.296), 5e-5);
  EXPECT_LT(rel(ala2001_N_qv(kCase.phi, kCase.H, kCase.D), 2.386), 5e-4);
  EXPECT_LT(rel(ala2001_N_gamma(kCase.phi), 44.70), 5e-4);
  EXPECT_DOUBLE_EQ(ala2001_N_ch(kCase.H, kCase.D, kCase.c), 0.0);
  EXPECT_DOUBLE_EQ(ala2001_N_cv(kCase.H, kCase.D, kCase.c), 0.0);
}

TEST(Ala2001TransverseVerify, Resistances) {
  // To 4 significant figures.
  EXPECT_LT(rel(ala2001_lateral_P_u(kCase), 158.65e3), 5e-4);
  EXPECT_LT(rel(ala2001_uplift_Q_u(kCase), 32.22e3), 5e-4);
  EXPECT_LT(rel(ala2001_bearing_Q_d(kCase), 550.08e3), 5e-4);
  const double T_u = ala2001_axial_T(
      {kCase.D, kCase.gamma * kCase.H, soil::k0_jaky(kCase.phi), kCase.phi, 0.8, kCase.c});
  EXPECT_LT(rel(T_u, 16.08e3), 5e-4);
}

TEST(Ala2001TransverseVerify, MobilisationDisplacements) {
  // Lateral 0.04*(1.5 + 0.25) = 0.070 m < 0.15 D = 0.075 m; uplift dense sand 0.01 H = 0.015 m
  // < 0.1 D; bearing 0.1 D = 0.05 m.
  EXPECT_NEAR(ala2001_lateral_yield_displacement(kCase.H, kCase.D), 0.070, 1e-12);
  EXPECT_NEAR(ala2001_uplift_yield_displacement(kCase.H, kCase.D, SoilBehaviour::granular, 0.01),
              0.015, 1e-12);
  EXPECT_NEAR(ala2001_bearing_yield_displacement(kCase.D, SoilBehaviour::granular), 0.05, 1e-12);
}

}  // namespace
}  // namespace aspi::guidelines
