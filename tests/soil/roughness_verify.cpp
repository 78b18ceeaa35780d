// Verification of soil/roughness.hpp on the thesis's pipe surfaces (docs/theory.md section 1, 4,
// 6).
#include "soil/roughness.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace aspi::soil {
namespace {

TEST(RoughnessVerify, SurfaceTableOfFujianSand) {
  const double d50 = 0.375e-3;
  // R_n = R_max/d50: smooth 0.015/0.375 = 0.04, intermediate 0.08/0.375 = 0.213,
  // rough 0.38/0.375 = 1.013, FBE 0.004/0.375 = 0.0107, EA 0.003/0.375 = 0.008.
  EXPECT_NEAR(normalised_roughness(0.015e-3, d50), 0.04, 1e-12);
  EXPECT_NEAR(normalised_roughness(0.08e-3, d50), 0.21, 0.005);
  EXPECT_NEAR(normalised_roughness(0.38e-3, d50), 1.01, 0.005);
  EXPECT_NEAR(normalised_roughness(0.004e-3, d50), 0.01, 0.001);
  EXPECT_NEAR(normalised_roughness(0.003e-3, d50), 0.01, 0.002);
  // f_R(0.04) = 1.13 + 0.2*ln 0.04 = 0.48624; f_R(1.01) = f_R(0.5) = 1.13 - 0.2*ln 2 = 0.99137;
  // f_R(0.21) = 1.13 + 0.2*ln 0.21 = 0.81787.
  EXPECT_NEAR(roughness_factor(0.04), 0.486, 5e-4);
  EXPECT_NEAR(roughness_factor(1.01), 0.991, 5e-4);
  EXPECT_NEAR(roughness_factor(0.21), 0.818, 5e-4);
}

TEST(RoughnessVerify, HardnessRuleOnCoatings) {
  // EA (HRA 32.6 < 35) behaves as rough, FBE (HRA 44.3) keeps its smooth R_n = 0.01.
  EXPECT_NEAR(roughness_factor(effective_roughness(0.01, 32.6)), 0.991, 5e-4);
  EXPECT_NEAR(roughness_factor(effective_roughness(0.01, 44.3)), 1.13 + 0.2 * std::log(0.02),
              1e-12);
  // With f_R*phi' = delta: EA 0.991*39.6 = 39.3 deg is near the measured rough-steel interface
  // peak 37.9 and the EA peak 36.8 deg; FBE 0.348*39.6 = 13.8 deg is the smooth bound.
  EXPECT_NEAR(roughness_factor(effective_roughness(0.01, 32.6)) * 39.6, 39.26, 0.01);
}

TEST(RoughnessVerify, DemClumpGivesRoughPipe) {
  // Pipe clump of 4.5 mm spheres (3 x d50 of zone A, d50 = 1.5 mm); a centre spacing of
  // dl = 4.25 mm gives a valley of (4.5 - sqrt(20.25 - 18.0625))/2 = 1.5105 mm, R_n = 1.007.
  EXPECT_NEAR(clump_roughness(4.5e-3, 4.25e-3, 1.5e-3), 1.007, 1e-3);
}

}  // namespace
}  // namespace aspi::soil
