// Verification of guidelines/csa_z662.hpp against hand values of CSA Z662 Annex C.
#include "guidelines/csa_z662.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace aspi::guidelines {
namespace {

// NPS 12 line pipe: D = 323.9 mm, t = 9.5 mm, E = 207 GPa.
constexpr double D = 0.3239, t = 0.0095, E = 207e9;

TEST(CsaZ662Verify, UnpressurisedHandValue) {
  // 0.5 t/D - 0.0025 = 0.5 * 0.0095 / 0.3239 - 0.0025 = 0.0146650 - 0.0025 = 0.0121650.
  EXPECT_NEAR(csa_z662_compressive_strain_limit(t, D, 0.0, E), 0.0121650, 1e-7);
}

TEST(CsaZ662Verify, PressureRaisesTheCapacity) {
  // p = 10 MPa: sigma_h = 10e6 * 0.3239 / 0.019 = 170.474 MPa, sigma_h/E = 8.23546e-4,
  // 3000 (sigma_h/E)^2 = 2.03468e-3, eps_c = 0.0121650 + 0.0020347 = 0.0141997.
  EXPECT_NEAR(csa_z662_compressive_strain_limit(t, D, 10e6, E), 0.0141997, 1e-7);
}

TEST(CsaZ662Verify, HoopStressIsCappedAtFourTenthsOfYield) {
  // X60, SMYS 415 MPa: 0.4 * 415 = 166 MPa < 170.474 MPa, so sigma_h/E = 8.01932e-4 and
  // 3000 (sigma_h/E)^2 = 1.92929e-3: eps_c = 0.0140943.
  EXPECT_NEAR(csa_z662_compressive_strain_limit(t, D, 10e6, E, 415e6), 0.0140943, 1e-7);
  // Below the cap the yield strength changes nothing.
  EXPECT_DOUBLE_EQ(csa_z662_compressive_strain_limit(t, D, 5e6, E, 415e6),
                   csa_z662_compressive_strain_limit(t, D, 5e6, E));
}

TEST(CsaZ662Verify, ThinWallHandValueAndBadInput) {
  // NPS 24, t = 6.35 mm: 0.5 * 6.35 / 609.6 - 0.0025 = 0.00270833.
  EXPECT_NEAR(csa_z662_compressive_strain_limit(0.00635, 0.6096, 0.0, E), 0.00270833, 1e-8);
  EXPECT_THROW(csa_z662_compressive_strain_limit(0.0, D, 0.0, E), std::invalid_argument);
  EXPECT_THROW(csa_z662_compressive_strain_limit(0.2, D, 0.0, E), std::invalid_argument);
  EXPECT_THROW(csa_z662_compressive_strain_limit(t, D, 0.0, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace aspi::guidelines
