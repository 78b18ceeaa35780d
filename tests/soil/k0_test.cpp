// Unit tests of soil/k0.hpp: Jaky's K0 (docs/theory.md section 5).
#include "soil/k0.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "soil/soil_constants.hpp"

namespace aspi::soil {
namespace {

TEST(K0Jaky, LimitsAndMonotonic) {
  EXPECT_DOUBLE_EQ(k0_jaky(0.0), 1.0);
  EXPECT_NEAR(k0_jaky(30.0 * deg), 0.5, 1e-14);
  EXPECT_GT(k0_jaky(30.0 * deg), k0_jaky(40.0 * deg));
}

TEST(K0Jaky, RejectsOutOfDomain) {
  EXPECT_THROW(k0_jaky(-0.1), std::invalid_argument);
  EXPECT_THROW(k0_jaky(0.5 * pi), std::invalid_argument);
}

}  // namespace
}  // namespace aspi::soil
