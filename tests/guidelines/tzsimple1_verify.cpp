// Verification of guidelines/tzsimple1.hpp against the OpenSees constants (ALA 2001 Appendix B;
// docs/theory.md section 5).
#include "guidelines/tzsimple1.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace aspi::guidelines {
namespace {

TEST(TzSimple1Verify, InitialTangentsOfOpenSees) {
  // OpenSees documents the initial tangents 0.5728 (type 1) and 0.8378 (type 2) t_ult/z50:
  // 1/(1/0.70791 + 0.5/1.5) = 0.57276; 1/(1/2.0504 + 0.6/0.85) = 0.83777.
  EXPECT_NEAR(tzsimple1_initial_tangent({TzSimple1Type::reese_oneill_1987, 1.0, 1.0}), 0.5728,
              1e-4);
  EXPECT_NEAR(tzsimple1_initial_tangent({TzSimple1Type::mosher_1984, 1.0, 1.0}), 0.8378, 1e-4);
}

TEST(TzSimple1Verify, HalfResistanceAtZ50) {
  // Closed form at t = t_ult/2: z = 0.5/k_e + c*z50*(2^(1/n) - 1):
  // type 1: 0.706304 + 0.5*(2^(2/3) - 1) = 0.706304 + 0.293701 = 1.000005 z50;
  // type 2: 0.243855 + 0.6*(2^(1/0.85) - 1) = 0.243855 + 0.756139 = 0.999994 z50.
  // So t(z50) is t_ult/2 to within the slope times these offsets.
  const TzSimple1Backbone b1{TzSimple1Type::reese_oneill_1987, 1.0, 1.0};
  const TzSimple1Backbone b2{TzSimple1Type::mosher_1984, 1.0, 1.0};
  EXPECT_NEAR(tzsimple1_t(b1, 1.000005), 0.5, 1e-6);
  EXPECT_NEAR(tzsimple1_t(b2, 0.999994), 0.5, 1e-6);
  EXPECT_NEAR(tzsimple1_t(b1, 1.0), 0.5, 1e-4);
  EXPECT_NEAR(tzsimple1_t(b2, 1.0), 0.5, 1e-4);
}

TEST(TzSimple1Verify, InverseFromPlasticDisplacement) {
  // Independent check: for a chosen plastic displacement z_p the backbone gives
  // t = t_ult*(1 - (c z50/(c z50 + z_p))^n) and z = t/k_e + z_p.
  const double t_ult = 25e3;
  const double z50 = 3e-3;
  for (double zp : {1e-5, 1e-3, 1e-2, 0.2}) {
    const double t1 = t_ult * (1.0 - std::pow(0.5 * z50 / (0.5 * z50 + zp), 1.5));
    const double z1 = t1 / (0.70791 * t_ult / z50) + zp;
    EXPECT_NEAR(tzsimple1_t({TzSimple1Type::reese_oneill_1987, t_ult, z50}, z1), t1, 1e-8 * t_ult);
    const double t2 = t_ult * (1.0 - std::pow(0.6 * z50 / (0.6 * z50 + zp), 0.85));
    const double z2 = t2 / (2.0504 * t_ult / z50) + zp;
    EXPECT_NEAR(tzsimple1_t({TzSimple1Type::mosher_1984, t_ult, z50}, z2), t2, 1e-8 * t_ult);
  }
}

}  // namespace
}  // namespace aspi::guidelines
