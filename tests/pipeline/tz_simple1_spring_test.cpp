// Unit tests of the TzSimple1 axial spring: backbone against guidelines::tzsimple1_t, tangent
// against differences, the cyclic rule of OpenSees TzSimple1, and checkpoint round trips.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "guidelines/tzsimple1.hpp"
#include "pipeline/tz_simple1_spring.hpp"

namespace {

using aspi::guidelines::TzSimple1Backbone;
using aspi::guidelines::TzSimple1Type;
using aspi::pipeline::TzSimple1Spring;

const TzSimple1Backbone kType1{TzSimple1Type::reese_oneill_1987, 20e3, 2e-3};
const TzSimple1Backbone kType2{TzSimple1Type::mosher_1984, 20e3, 2e-3};

class TzSimple1SpringTypes : public ::testing::TestWithParam<TzSimple1Backbone> {};

TEST_P(TzSimple1SpringTypes, MonotonicLoadingFollowsTheBackboneBothWays) {
  const TzSimple1Backbone b = GetParam();
  for (double sign : {1.0, -1.0}) {
    TzSimple1Spring s(b);
    std::string why;
    for (int k = 1; k <= 60; ++k) {
      const double z = sign * 1e-4 * k * k / 10.0;  // to 36 mm (18 z50)
      ASSERT_TRUE(s.trial(z, why)) << why;
      EXPECT_NEAR(s.resistance(), aspi::guidelines::tzsimple1_t(b, z), 1e-9 * b.t_ult) << z;
      s.update();
    }
    EXPECT_LT(std::abs(s.resistance()), b.t_ult);
    EXPECT_GT(std::abs(s.resistance()), 0.9 * b.t_ult);
  }
  // z50 is where half the ultimate resistance is mobilised.
  TzSimple1Spring s(b);
  std::string why;
  ASSERT_TRUE(s.trial(b.z50, why));
  EXPECT_NEAR(s.resistance(), 0.5 * b.t_ult, 5e-3 * b.t_ult);
}

TEST_P(TzSimple1SpringTypes, InitialTangentIsTheSectionEightValue) {
  const TzSimple1Backbone b = GetParam();
  const double expected = (b.type == TzSimple1Type::reese_oneill_1987 ? 0.5728 : 0.8378);
  TzSimple1Spring s(b);
  EXPECT_NEAR(s.initial_tangent() * b.z50 / b.t_ult, expected, 5e-4);
  EXPECT_NEAR(s.initial_tangent(), aspi::guidelines::tzsimple1_initial_tangent(b), 1e-9);
  EXPECT_DOUBLE_EQ(s.tangent(), s.initial_tangent());
}

TEST_P(TzSimple1SpringTypes, TangentMatchesCentralDifferencesOnEveryBranch) {
  const TzSimple1Backbone b = GetParam();
  TzSimple1Spring s(b);
  std::string why;
  // Load, unload through zero, reload: check the tangent along each branch from the committed
  // state (the trial always integrates from there).
  const std::vector<double> path = {1e-3, 3e-3, 6e-3, 4e-3, 0.0, -5e-3, -2e-3, 2e-3, 8e-3};
  for (std::size_t i = 0; i < path.size(); ++i) {
    const double z = path[i];
    const double dz = (i == 0 ? z : z - path[i - 1]);
    const double zt = z - 0.3 * dz;  // a trial point inside the increment, same direction
    const double h = 1e-8;
    ASSERT_TRUE(s.trial(zt + h, why));
    const double rp = s.resistance();
    ASSERT_TRUE(s.trial(zt - h, why));
    const double rm = s.resistance();
    ASSERT_TRUE(s.trial(zt, why));
    EXPECT_NEAR(s.tangent(), (rp - rm) / (2 * h), 1e-5 * s.initial_tangent()) << "step " << i;
    EXPECT_GT(s.tangent(), 0.0);
    ASSERT_TRUE(s.trial(z, why));
    s.update();
  }
}

INSTANTIATE_TEST_SUITE_P(Types, TzSimple1SpringTypes, ::testing::Values(kType1, kType2));

TEST(TzSimple1Spring, UnloadingIsStifferThanVirginLoadingAndHeadsForTheOtherUltimate) {
  TzSimple1Spring s(kType1);
  std::string why;
  ASSERT_TRUE(s.trial(10e-3, why));
  s.update();
  const double t_peak = s.resistance();
  const double z_p = s.plastic_displacement();
  EXPECT_GT(z_p, 0.0);
  // Reversal: the plastic branch restarts at (z_p, t_peak); its tangent there is the series of
  // k_e and n (t_ult + t_peak)/(c z50), above the virgin initial tangent.
  ASSERT_TRUE(s.trial(10e-3 - 1e-9, why));
  const double k_e = 0.70791 * kType1.t_ult / kType1.z50;
  const double k_p = 1.5 * (kType1.t_ult + t_peak) / (0.5 * kType1.z50);
  EXPECT_NEAR(s.tangent(), 1.0 / (1.0 / k_e + 1.0 / k_p), 1e-4 * s.tangent());
  EXPECT_GT(s.tangent(), s.initial_tangent());
  // Far on the other side it approaches -t_ult, never beyond.
  ASSERT_TRUE(s.trial(-0.2, why));
  EXPECT_LT(s.resistance(), -0.97 * kType1.t_ult);
  EXPECT_GT(s.resistance(), -kType1.t_ult);
}

TEST(TzSimple1Spring, ClosedCyclesAreRepeatableAndShowHysteresis) {
  // Cycles between +-5 mm: the resistance at the turning points settles to a stable loop, and
  // the loop encloses energy (the unloading curve lies below the loading one at z = 0).
  TzSimple1Spring s(kType2);
  std::string why;
  double t_top[4], t0_down = 0, t0_up = 0;
  for (int c = 0; c < 4; ++c) {
    for (double z = -5e-3; z <= 5e-3 + 1e-12; z += 0.5e-3) {
      ASSERT_TRUE(s.trial(z, why));
      s.update();
      if (std::abs(z) < 1e-12) t0_up = s.resistance();
    }
    t_top[c] = s.resistance();
    for (double z = 5e-3; z >= -5e-3 - 1e-12; z -= 0.5e-3) {
      ASSERT_TRUE(s.trial(z, why));
      s.update();
      if (std::abs(z) < 1e-12) t0_down = s.resistance();
    }
  }
  // The turning points settle: each cycle changes them less than the one before, and by the
  // fourth by less than 1e-5 t_ult (the origin reset at every reversal is a fading memory).
  EXPECT_LT(std::abs(t_top[3] - t_top[2]), std::abs(t_top[2] - t_top[1]));
  EXPECT_LT(std::abs(t_top[2] - t_top[1]), std::abs(t_top[1] - t_top[0]));
  EXPECT_LT(std::abs(t_top[3] - t_top[2]), 1e-5 * kType2.t_ult);
  EXPECT_GT(t0_up, 0.05 * kType2.t_ult);  // reloading through z = 0 still carries +t
  EXPECT_LT(t0_down, -0.05 * kType2.t_ult);
}

TEST(TzSimple1Spring, RevertAndCheckpointRoundTrip) {
  TzSimple1Spring a(kType1), b(kType1);
  std::string why;
  for (double z : {2e-3, 5e-3, 1e-3}) {
    ASSERT_TRUE(a.trial(z, why));
    a.update();
  }
  std::vector<double> state;
  a.save_state(state);
  const double* in = state.data();
  b.restore_state(in);
  EXPECT_EQ(in, state.data() + state.size());
  for (double z : {-3e-3, 4e-3, 7e-3}) {
    ASSERT_TRUE(a.trial(z, why));
    ASSERT_TRUE(b.trial(z, why));
    EXPECT_DOUBLE_EQ(a.resistance(), b.resistance());
    EXPECT_DOUBLE_EQ(a.tangent(), b.tangent());
    a.update();
    b.update();
  }
  // revert() forgets a trial: the same trial from the same committed state gives the same t.
  ASSERT_TRUE(a.trial(-10e-3, why));
  const double t = a.resistance();
  a.revert();
  ASSERT_TRUE(a.trial(20e-3, why));
  a.revert();
  ASSERT_TRUE(a.trial(-10e-3, why));
  EXPECT_DOUBLE_EQ(a.resistance(), t);
}

TEST(TzSimple1Spring, RejectsBadInputAndNonFiniteDisplacement) {
  EXPECT_THROW(TzSimple1Spring({TzSimple1Type::mosher_1984, 0.0, 1e-3}), std::invalid_argument);
  EXPECT_THROW(TzSimple1Spring({TzSimple1Type::mosher_1984, 1e3, -1e-3}), std::invalid_argument);
  TzSimple1Spring s(kType1);
  std::string why;
  EXPECT_FALSE(s.trial(std::nan(""), why));
  EXPECT_FALSE(why.empty());
}

}  // namespace
