// Verification of soil/k0.hpp against hand values for the thesis soils (the thesis sections 2, 4).
#include "soil/k0.hpp"

#include <gtest/gtest.h>

#include "soil/soil_constants.hpp"

namespace aspi::soil {
namespace {

TEST(K0JakyVerify, ThesisSoils) {
  // Fujian sand, phi' = 39.6 deg: sin(39.6 deg) = 0.637424, K0 = 0.362576.
  EXPECT_NEAR(k0_jaky(39.6 * deg), 0.362576, 1e-6);
  // Completely decomposed granite, phi' = 38 deg: sin(38 deg) = 0.615661, K0 = 0.384339.
  EXPECT_NEAR(k0_jaky(38.0 * deg), 0.384339, 1e-6);
  // ALA regression soil, phi = 35 deg: K0 = 1 - 0.573576 = 0.426424.
  EXPECT_NEAR(k0_jaky(35.0 * deg), 0.426424, 1e-6);
}

}  // namespace
}  // namespace aspi::soil
