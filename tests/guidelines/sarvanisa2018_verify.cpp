// Verification of guidelines/sarvanisa2018.hpp against hand values (docs/theory.md section 5).
#include "guidelines/sarvanisa2018.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "soil/k0.hpp"
#include "soil/soil_constants.hpp"

namespace aspi::guidelines {
namespace {

using soil::deg;

TEST(Sarvanisa2018Verify, HandValues) {
  // D 0.102 m, sigma_c' 34 kPa, K0 0.362576 -> (1 + K0)/2*sigma_c' = 23163.8 Pa; dsigma 20 kPa at
  // peak, 5 kPa residual; phi_m 39.6 deg (tan 0.827272), phi_res 32.8 deg (tan 0.644456); f = 1;
  // u_c 2.85 mm.
  // Peak: pi*D*(23163.8 + 20000)*0.827272 = 11442.42 N/m.
  // u' = 1/9 mm (a_s*u' = 1, e^-1 = 0.367879): dsigma = 5000 + 15000*0.367879 = 10518.2 Pa,
  // mu = 0.644456 + 0.182816*0.367879 = 0.711711, t = pi*D*33682.0*0.711711 = 7681.59 N/m.
  // Far: pi*D*(23163.8 + 5000)*0.644456 = 5816.13 N/m.
  const Sarvanisa2018Spring p{
      0.102, 34e3, soil::k0_jaky(39.6 * deg), 20e3, 5e3, 39.6 * deg, 32.8 * deg, 1.0, 2.85e-3};
  EXPECT_NEAR(sarvanisa2018_t(p, 2.85e-3), 11442.42, 0.01);
  EXPECT_NEAR(sarvanisa2018_t(p, 2.85e-3 + 1e-3 / 9.0), 7681.59, 0.01);
  EXPECT_NEAR(sarvanisa2018_t(p, 1.0), 5816.13, 0.01);
}

}  // namespace
}  // namespace aspi::guidelines
