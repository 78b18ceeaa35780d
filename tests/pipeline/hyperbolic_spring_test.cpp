// Unit tests of the ALA hyperbolic transverse spring: backbone, tangent, Masing cycles, state.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "pipeline/hyperbolic_spring.hpp"

namespace {

using aspi::pipeline::HyperbolicBranch;
using aspi::pipeline::HyperbolicSpring;

// Lateral: P_u 158.65 kN/m at y_u 60 mm (docs/theory.md section 5 regression); vertical-like:
// uplift 32.22 kN/m at 15 mm, bearing 550.08 kN/m at 50 mm.
const HyperbolicBranch kLateral{158.65e3, 0.06};
const HyperbolicBranch kUplift{32.22e3, 0.015};
const HyperbolicBranch kBearing{550.08e3, 0.05};

TEST(HyperbolicSpring, BackboneIsTheAlaHyperbolaCappedAtTheCapacity) {
  HyperbolicSpring s(kLateral, kLateral);
  std::string why;
  const double A = 0.15 * 0.06 / 158.65e3, B = 0.85 / 158.65e3;
  for (double z : {1e-3, 5e-3, 0.02, 0.059}) {
    HyperbolicSpring fresh(kLateral, kLateral);
    ASSERT_TRUE(fresh.trial(z, why));
    EXPECT_NEAR(fresh.resistance(), z / (A + B * z), 1e-9 * 158.65e3);
    ASSERT_TRUE(fresh.trial(-z, why));
    EXPECT_NEAR(fresh.resistance(), -z / (A + B * z), 1e-9 * 158.65e3);
  }
  ASSERT_TRUE(s.trial(0.06, why));
  EXPECT_NEAR(s.resistance(), 158.65e3, 1e-6);  // r(y_u) = P_u exactly
  ASSERT_TRUE(s.trial(0.2, why));
  EXPECT_DOUBLE_EQ(s.resistance(), 158.65e3);
  EXPECT_DOUBLE_EQ(s.tangent(), 0.0);
}

TEST(HyperbolicSpring, AsymmetricSidesUseTheirOwnBackbone) {
  HyperbolicSpring s(kUplift, kBearing);
  std::string why;
  ASSERT_TRUE(s.trial(0.015, why));
  EXPECT_NEAR(s.resistance(), 32.22e3, 1e-6);
  HyperbolicSpring t(kUplift, kBearing);
  ASSERT_TRUE(t.trial(-0.05, why));
  EXPECT_NEAR(t.resistance(), -550.08e3, 1e-5);
  EXPECT_NEAR(HyperbolicSpring(kUplift, kBearing).tangent(), 32.22e3 / (0.15 * 0.015), 1e-3);
}

TEST(HyperbolicSpring, TangentMatchesCentralDifferencesOnEveryBranch) {
  HyperbolicSpring s(kUplift, kBearing);
  std::string why;
  const std::vector<double> path = {5e-3, 10e-3, 4e-3, -20e-3, -5e-3, 8e-3};
  for (std::size_t i = 0; i < path.size(); ++i) {
    const double z = path[i], dz = i == 0 ? z : z - path[i - 1];
    const double zt = z - 0.3 * dz, h = 1e-9;
    ASSERT_TRUE(s.trial(zt + h, why));
    const double rp = s.resistance();
    ASSERT_TRUE(s.trial(zt - h, why));
    const double rm = s.resistance();
    ASSERT_TRUE(s.trial(zt, why));
    EXPECT_NEAR(s.tangent(), (rp - rm) / (2 * h), 1e-5 * std::abs(s.tangent()) + 1e-3)
        << "step " << i;
    ASSERT_TRUE(s.trial(z, why));
    s.update();
  }
}

TEST(HyperbolicSpring, MasingUnloadingStartsAtTheInitialTangentAndClosesTheLoop) {
  HyperbolicSpring s(kLateral, kLateral);
  std::string why;
  ASSERT_TRUE(s.trial(0.02, why));
  s.update();
  const double r1 = s.resistance();
  // Unload: initial tangent P_u/(0.15 y_u), Masing curve r1 - 2 f((0.02 - z)/2).
  ASSERT_TRUE(s.trial(0.02 - 1e-12, why));
  EXPECT_NEAR(s.tangent(), 158.65e3 / (0.15 * 0.06), 1e-6 * s.tangent());
  ASSERT_TRUE(s.trial(-0.01, why));
  EXPECT_NEAR(s.resistance(), r1 - 2 * kLateral.r(0.015), 1e-6);
  s.update();
  const double r2 = s.resistance();
  // Reload to the first turning point: the symmetric Masing loop closes there.
  ASSERT_TRUE(s.trial(0.02, why));
  EXPECT_NEAR(s.resistance(), r1, 1e-6 * r1);
  EXPECT_LT(r2, 0.0);
  // Unloading from the capacity far enough flows at the other side's capacity.
  ASSERT_TRUE(s.trial(-1.0, why));
  EXPECT_DOUBLE_EQ(s.resistance(), -158.65e3);
}

TEST(HyperbolicSpring, RevertAndCheckpointRoundTrip) {
  HyperbolicSpring a(kUplift, kBearing), b(kUplift, kBearing);
  std::string why;
  for (double z : {8e-3, -3e-3}) {
    ASSERT_TRUE(a.trial(z, why));
    a.update();
  }
  std::vector<double> state;
  a.save_state(state);
  const double* in = state.data();
  b.restore_state(in);
  EXPECT_EQ(in, state.data() + state.size());
  for (double z : {2e-3, -10e-3, 30e-3}) {
    ASSERT_TRUE(a.trial(z, why));
    ASSERT_TRUE(b.trial(z, why));
    EXPECT_DOUBLE_EQ(a.resistance(), b.resistance());
    EXPECT_DOUBLE_EQ(a.tangent(), b.tangent());
    a.update();
    b.update();
  }
  ASSERT_TRUE(a.trial(-0.1, why));
  const double r = a.resistance();
  a.revert();
  ASSERT_TRUE(a.trial(0.1, why));
  a.revert();
  ASSERT_TRUE(a.trial(-0.1, why));
  EXPECT_DOUBLE_EQ(a.resistance(), r);
}

TEST(HyperbolicSpring, RejectsBadInputAndNonFiniteDisplacement) {
  EXPECT_THROW(HyperbolicSpring({0.0, 0.01}, kLateral), std::invalid_argument);
  EXPECT_THROW(HyperbolicSpring(kLateral, {1e3, 0.0}), std::invalid_argument);
  HyperbolicSpring s(kLateral, kLateral);
  std::string why;
  EXPECT_FALSE(s.trial(std::nan(""), why));
  EXPECT_FALSE(why.empty());
}

}  // namespace
