// Verification of guidelines/thesis_closed_form.hpp, thesis materials (docs/theory.md section 5, 4,
// 5).
#include "guidelines/thesis_closed_form.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "soil/bishop.hpp"
#include "soil/bolton_dilatancy.hpp"
#include "soil/k0.hpp"
#include "soil/roughness.hpp"
#include "soil/shear_modulus.hpp"
#include "soil/soil_constants.hpp"
#include "soil/void_ratio.hpp"

namespace aspi::guidelines {
namespace {

using soil::deg;
using soil::pi;

// Dry Fujian sand around the 102 mm pipe (docs/theory.md section 10) at sigma_c' = 34 kPa.
ThesisDryInput fujian_34(double R_n, double u_c) {
  const double D = 0.102;
  const double phi = 39.6 * deg;
  const double K0 = soil::k0_jaky(phi);
  const double sigma_i = 34e3 * (1.0 + K0) / 2.0;
  const double e = soil::void_ratio_from_relative_density(0.85, 0.797, 0.526);
  // Hot-rolled pipe, wall 4 mm, 7930 kg/m^3: 95.80 N/m over pi*D^2/4 = 11724 N/m^3 apparent,
  // minus 17.0 kN/m^3 of dry sand.
  const double wall = pi / 4.0 * (D * D - (D - 0.008) * (D - 0.008));
  const double dgamma = wall * 7930.0 * soil::g / (pi / 4.0 * D * D) - 17.0e3;
  ThesisDryInput in{};
  in.D = D;
  in.sigma_c = 34e3;
  in.K0 = K0;
  in.G = soil::oztoprak_bolton_G(126.0, 1.0, e, sigma_i);
  in.u_c = u_c;
  in.psi_max = soil::bolton_psi_max(0.85, sigma_i, sigma_i);
  in.dgamma = dgamma;
  in.f_R = soil::roughness_factor(R_n);
  in.phi = phi;
  return in;
}

TEST(ThesisClosedFormVerify, DrySmooth34kPa) {
  // Hand value: sigma_0 = 23163.8 Pa; G = 759.04 kPa, psi_max = 26.767 deg, u_c = 0.77 mm:
  // dsigma_dil = 2*759039*(0.77/102)*0.504415 = 5780.5 Pa; dgamma = 11724.3 - 17000 = -5275.7
  // N/m^3, (D/4)*dgamma = -134.5 Pa; sigma_n = 28809.8 Pa; f_R = 0.486238,
  // tan(0.486238*39.6 deg) = 0.349304; T = 0.320442*28809.8*0.349304 = 3224.7 N/m.
  const ThesisDryTerms t = thesis_dry_terms(fujian_34(0.04, 0.77e-3));
  EXPECT_NEAR(t.sigma_0, 23163.8, 0.1);
  EXPECT_NEAR(t.dsigma_dil, 5780.5, 0.1);
  EXPECT_NEAR(t.dsigma_w, -134.53, 0.01);
  EXPECT_NEAR(t.T, 3224.7, 0.1);
  // Measured smooth-34: 9.49/2.85 to 9.49/2.70 = 3.33-3.51 kN/m; the closed form is 3-8 % low.
  EXPECT_GT(t.T / (9.49e3 / 2.85), 0.92);
  EXPECT_LT(t.T / (9.49e3 / 2.85), 1.0);
}

TEST(ThesisClosedFormVerify, DryRough34kPa) {
  // Rough (R_n 1.01 -> f_R 0.991371, tan(39.258 deg) = 0.817275), u_c = 2.85 mm:
  // dsigma_dil = 21395.4 Pa, sigma_n = 44424.7 Pa, T = 11634.4 N/m. This is 23 % above the
  // measured 9.49 kN/m: with G from A = 126, m = 1 at 10 % strain the dilation term (48 % of
  // sigma_n) is too stiff for the rough pipe (it is 5 % high at 17 kPa and 21 % at 50 kPa).
  const ThesisDryTerms t = thesis_dry_terms(fujian_34(1.01, 2.85e-3));
  EXPECT_NEAR(t.dsigma_dil, 21395.4, 0.1);
  EXPECT_NEAR(t.T, 11634.4, 0.1);
  EXPECT_NEAR(t.T / 9.49e3, 1.226, 0.001);
}

TEST(ThesisClosedFormVerify, UnsaturatedSharesAt70kPaSuction) {
  // P17W14 (docs/theory.md section 10): s = 70.2 kPa, S_r 0.692, u_c 0.74 mm, dgamma 1.10 kN/m^3,
  // psi 5.71 deg, kappa 2, kappa_int 2.5, delta' 24.8, c' 10.8 kPa, phi' 38, e 0.538, and the
  // thesis's A = 6.113, M = 0.448 read with p_ref = 1 kPa, G_ref = 1 MPa (G_u = 9.28 MPa).
  // Against the saturated closed form (psi 0, 5.203 kN/m) the chi_int*s term gives 67.5 % of the
  // increase and constrained dilation 32.5 %: the thesis reports about 68 % and 32 %. With
  // p_ref = G_ref = 100 kPa (G_u = 118 kPa) dilation would give 0.6 %. Not reproduced: the
  // thesis's 10 % dilation share at 17.8 kPa (P17W17, u_c 0.80 mm) comes out at 49 %.
  const double D = 0.102;
  const double K0 = soil::k0_jaky(38.0 * deg);
  const double sigma_0 = 17e3 * (1.0 + K0) / 2.0;
  const double S_r = 0.692;
  const double s = 70.2e3;
  const double G_u = soil::unsaturated_G(6.113, 0.448, 0.538, sigma_0, s,
                                         soil::chi_from_saturation(S_r, 2.0), 1e3, 1e6);
  EXPECT_NEAR(G_u, 9.283e6, 0.001e6);
  ThesisUnsaturatedInput wet{};
  wet.D = D;
  wet.sigma_c_net = 17e3;
  wet.K0 = K0;
  wet.c_int = 10.8e3;
  wet.chi_int = soil::chi_from_saturation(S_r, 2.5);
  wet.s = s;
  wet.G_u = G_u;
  wet.u_c = 0.74e-3;
  wet.psi_max_u = 5.71 * deg;
  wet.dgamma = 1.10e3;
  wet.delta = 24.8 * deg;
  // P17Wsat: s = 0, psi 0 (u_c 0.09 mm and G then play no part), dgamma 0.05 kN/m^3.
  ThesisUnsaturatedInput sat = wet;
  sat.chi_int = 1.0;
  sat.s = 0.0;
  sat.G_u = 0.0;
  sat.u_c = 0.09e-3;
  sat.psi_max_u = 0.0;
  sat.dgamma = 0.05e3;
  const ThesisUnsaturatedTerms tw = thesis_unsaturated_terms(wet);
  const double T_sat = thesis_unsaturated_T(sat);
  EXPECT_NEAR(T_sat, 5203.0, 1.0);  // measured 4.44 kN/m
  EXPECT_NEAR(tw.T, 11342.0, 2.0);  // measured 11.95 kN/m
  const double increase = tw.T - T_sat;
  const double share_suction = pi * D * tw.sigma_suct * std::tan(24.8 * deg) / increase;
  const double share_dilation = pi * D * tw.dsigma_dil * std::tan(24.8 * deg) / increase;
  EXPECT_NEAR(share_suction, 0.68, 0.01);
  EXPECT_NEAR(share_dilation, 0.32, 0.01);
}

}  // namespace
}  // namespace aspi::guidelines
