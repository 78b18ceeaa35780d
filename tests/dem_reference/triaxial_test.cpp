// Unit tests of the walled triaxial / oedometric compression driver (small, fast samples).
#include "dem/triaxial.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace aspi::dem {
namespace {

TriaxialSpec small(bool oedometric) {
  TriaxialSpec s;
  s.side = 0.2e-3;
  s.d_min = 0.01e-3;
  s.d_max = 0.02e-3;
  s.f_s = 3.0;  // about 90 particles
  s.sigma_3 = 34e3;
  s.strain_rate = 50.0;
  s.axial_strain = 0.01;
  s.oedometric = oedometric;
  return s;
}

TEST(Triaxial, LateralServoHoldsConfiningStressWhileQRises) {
  Triaxial t(small(false));
  t.prepare();
  const TriaxialRecord r0 = t.record();
  EXPECT_NEAR(r0.sigma_3, 34e3, 0.02 * 34e3);
  EXPECT_NEAR(r0.q, 0.0, 0.05 * 34e3);
  while (t.advance(500) == Triaxial::Phase::compression) {
  }
  const TriaxialRecord r1 = t.record();
  EXPECT_GE(r1.axial_strain, 0.01);
  EXPECT_GT(r1.q, 0.2 * 34e3) << "the axial stress rises above the confinement";
  EXPECT_NEAR(r1.sigma_3, 34e3, 0.1 * 34e3);
  EXPECT_LT(r1.volumetric_strain, r1.axial_strain) << "lateral walls give way";
}

TEST(Triaxial, OedometricKeepsLateralWallsFixed) {
  Triaxial t(small(true));
  t.prepare();
  while (t.advance(500) == Triaxial::Phase::compression) {
  }
  const TriaxialRecord r = t.record();
  EXPECT_NEAR(r.volumetric_strain, r.axial_strain, 1e-12);
  EXPECT_GT(r.sigma_3, 34e3) << "K0 loading: the lateral stress rises";
}

TEST(Triaxial, RejectsBadSpecs) {
  TriaxialSpec s = small(false);
  s.sigma_3 = -1.0;
  EXPECT_THROW(Triaxial{s}, std::invalid_argument);
  s = small(false);
  s.axial_strain = 0.7;
  EXPECT_THROW(Triaxial{s}, std::invalid_argument);
}

}  // namespace
}  // namespace aspi::dem
