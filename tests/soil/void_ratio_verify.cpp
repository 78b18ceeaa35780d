// Verification of soil/void_ratio.hpp against the thesis's soil data (the thesis sections 4, 6).
#include "soil/void_ratio.hpp"

#include <gtest/gtest.h>

namespace aspi::soil {
namespace {

TEST(VoidRatioVerify, FujianSandAtTargetDensity) {
  // e = 0.797 - 0.85*(0.797 - 0.526) = 0.56665.
  const double e = void_ratio_from_relative_density(0.85, 0.797, 0.526);
  EXPECT_NEAR(e, 0.56665, 1e-12);
  // gamma_d = 2.68*9.81/1.56665 = 16.78 kN/m^3; the thesis quotes 17.0 kN/m^3 (1.3 % higher,
  // i.e. about gamma_w = 10 kN/m^3 or a slightly denser sample).
  EXPECT_NEAR(dry_unit_weight(2.68, e), 16782.0, 1.0);
  EXPECT_NEAR(dry_unit_weight(2.68, e) / 17.0e3, 1.0, 0.015);
}

TEST(VoidRatioVerify, DecomposedGraniteFromDryDensity) {
  // 95 % of 1780 kg/m^3 = 1691 kg/m^3, G_s 2.60: e = 2600/1691 - 1 = 0.53755; the thesis uses
  // e = 0.538.
  EXPECT_NEAR(void_ratio_from_dry_unit_weight(2.60, 1691.0 * 9.81), 0.538, 5e-4);
}

TEST(VoidRatioVerify, DemPorosityRange) {
  // Simulated porosity 0.373-0.499 is e = 0.595-0.996.
  EXPECT_NEAR(void_ratio_from_porosity(0.373), 0.594896, 1e-6);
  EXPECT_NEAR(void_ratio_from_porosity(0.499), 0.996008, 1e-6);
}

}  // namespace
}  // namespace aspi::soil
