// Unit tests of the uniaxial steel laws: closed-form backbones, Masing branches, tangents.
#include <gtest/gtest.h>

#include <cmath>

#include "pipeline/steel_law.hpp"

namespace {

using namespace aspi::pipeline;

SteelLaw x65(SteelLaw::Kind kind) {
  SteelLaw s;
  s.kind = kind;
  s.E = 207e9;
  s.sigma_y = 448e6;
  s.sigma_u = 531e6;
  s.eps_u = 0.05;
  s.n = 15.0;
  return s;
}

/// Ramberg-Osgood backbone strain for stress s (the closed form the law inverts).
double ro_strain(const SteelLaw& s, double sigma) {
  return sigma / s.E + s.ro_K() * std::copysign(std::pow(std::abs(sigma) / s.sigma_y, s.n), sigma);
}

/// Drives the law through strains `path` in increments, committing after each; returns the state.
FibreState drive(const SteelLaw& law, FibreState c, double eps_to, int steps, double sigma_h = 0) {
  const double eps_from = c.eps;
  for (int i = 1; i <= steps; ++i) {
    FibreState t;
    double et;
    law.stress(c, eps_from + (eps_to - eps_from) * i / steps, sigma_h, t, et);
    c = t;
  }
  return c;
}

TEST(SteelLaw, RambergOsgoodBackboneInvertsTheClosedForm) {
  const SteelLaw law = x65(SteelLaw::Kind::ramberg_osgood);
  for (double sigma : {-520e6, -448e6, -200e6, 1e6, 300e6, 448e6, 500e6}) {
    FibreState t;
    double et;
    const double s = law.stress(FibreState{}, ro_strain(law, sigma), 0.0, t, et);
    EXPECT_NEAR(s, sigma, 1e-9 * std::abs(sigma));
  }
  // Yield is the stress at 0.5 % total strain.
  FibreState t;
  double et;
  EXPECT_NEAR(law.stress(FibreState{}, 0.005, 0.0, t, et), law.sigma_y, 1e-6 * law.sigma_y);
}

TEST(SteelLaw, TangentsMatchFiniteDifferences) {
  for (auto kind : {SteelLaw::Kind::ramberg_osgood, SteelLaw::Kind::bilinear}) {
    const SteelLaw law = x65(kind);
    // From a committed plastic state, both further loading and a reversal.
    const FibreState c = drive(law, FibreState{}, 0.01, 20);
    for (double eps : {0.0105, 0.012, 0.008, 0.002, -0.004}) {
      FibreState t;
      double et, e1, e2;
      law.stress(c, eps, 0.0, t, et);
      const double h = 1e-8;
      const double s1 = law.stress(c, eps + h, 0.0, t, e1);
      const double s2 = law.stress(c, eps - h, 0.0, t, e2);
      EXPECT_NEAR(et, (s1 - s2) / (2 * h), 1e-5 * law.E) << "eps " << eps;
    }
  }
}

TEST(SteelLaw, MasingBranchIsTheBackboneScaledByTwo) {
  const SteelLaw law = x65(SteelLaw::Kind::ramberg_osgood);
  const double eps_a = 0.008;
  const FibreState c = drive(law, FibreState{}, eps_a, 10);
  double et;
  const double sigma_a = law.ro_backbone(eps_a, et);
  EXPECT_NEAR(c.sigma, sigma_a, 1e-9 * sigma_a);
  for (double d_eps : {0.001, 0.004, 0.01, 0.016}) {
    FibreState t;
    const double s = law.stress(c, eps_a - d_eps, 0.0, t, et);
    const double expected = sigma_a - 2.0 * law.ro_backbone(0.5 * d_eps, et);
    EXPECT_NEAR(s, expected, 1e-6 * law.sigma_y) << d_eps;
  }
}

TEST(SteelLaw, SymmetricStrainCyclesCloseTheLoop) {
  for (auto kind : {SteelLaw::Kind::ramberg_osgood, SteelLaw::Kind::bilinear}) {
    const SteelLaw law = x65(kind);
    const double eps_a = 0.006;
    FibreState c = drive(law, FibreState{}, eps_a, 15);
    const double sigma_first = c.sigma;
    c = drive(law, c, -eps_a, 30);
    const double sigma_min = c.sigma;
    for (int cycle = 0; cycle < 3; ++cycle) {
      c = drive(law, c, eps_a, 30);
      EXPECT_NEAR(c.sigma, kind == SteelLaw::Kind::ramberg_osgood ? sigma_first : -sigma_min,
                  1e-6 * law.sigma_y);
      c = drive(law, c, -eps_a, 30);
      EXPECT_NEAR(c.sigma, sigma_min, 1e-6 * law.sigma_y);
    }
    if (kind == SteelLaw::Kind::ramberg_osgood)
      EXPECT_NEAR(sigma_min, -sigma_first, 1e-6 * law.sigma_y);
  }
}

TEST(SteelLaw, MasingBranchRejoinsTheBackbonePastTheLastExcursion) {
  const SteelLaw law = x65(SteelLaw::Kind::ramberg_osgood);
  FibreState c = drive(law, FibreState{}, 0.006, 10);
  c = drive(law, c, -0.006, 20);
  c = drive(law, c, 0.012, 40);
  double et;
  EXPECT_NEAR(c.sigma, law.ro_backbone(0.012, et), 1e-6 * law.sigma_y);
}

TEST(SteelLaw, BilinearKinematicHardening) {
  const SteelLaw law = x65(SteelLaw::Kind::bilinear);
  const double Et = law.hardening_tangent();
  EXPECT_NEAR(Et, (531e6 - 448e6) / (0.05 - 448e6 / 207e9), 1e-6);
  // Monotonic: the ultimate strength at the uniform strain.
  FibreState c = drive(law, FibreState{}, law.eps_u, 7);
  EXPECT_NEAR(c.sigma, law.sigma_u, 1e-6 * law.sigma_u);
  // Reversal: elastic over 2 sigma_y (Bauschinger), then hardening slope again.
  FibreState t;
  double et;
  const double d_el = 2.0 * law.sigma_y / law.E;
  law.stress(c, law.eps_u - 0.99 * d_el, 0.0, t, et);
  EXPECT_DOUBLE_EQ(et, law.E);
  const double s = law.stress(c, law.eps_u - d_el - 0.01, 0.0, t, et);
  EXPECT_NEAR(s, law.sigma_u - 2.0 * law.sigma_y - Et * 0.01, 1e-6 * law.sigma_y);
  EXPECT_NEAR(et, Et, 1e-9 * Et);
}

TEST(SteelLaw, HoopStressShiftsTheAxialYieldAlongTheVonMisesEllipse) {
  const SteelLaw law = x65(SteelLaw::Kind::bilinear);
  const double sh = 0.6 * law.sigma_y;
  const double root = std::sqrt(law.sigma_y * law.sigma_y - 0.75 * sh * sh);
  const double y_t = 0.5 * sh + root, y_c = 0.5 * sh - root;
  FibreState t;
  double et;
  law.stress(FibreState{}, 0.999 * y_t / law.E, sh, t, et);
  EXPECT_DOUBLE_EQ(et, law.E);
  law.stress(FibreState{}, 1.001 * y_t / law.E, sh, t, et);
  EXPECT_LT(et, law.E);
  law.stress(FibreState{}, 0.999 * y_c / law.E, sh, t, et);
  EXPECT_DOUBLE_EQ(et, law.E);
  law.stress(FibreState{}, 1.001 * y_c / law.E, sh, t, et);
  EXPECT_LT(et, law.E);
}

TEST(SteelLaw, RejectsInconsistentGrades) {
  SteelLaw s = x65(SteelLaw::Kind::bilinear);
  s.sigma_u = 400e6;
  EXPECT_THROW(s.validate(), std::invalid_argument);
  s = x65(SteelLaw::Kind::ramberg_osgood);
  s.n = 1.0;
  EXPECT_THROW(s.validate(), std::invalid_argument);
  s = x65(SteelLaw::Kind::ramberg_osgood);
  s.sigma_y = 1.1e9;  // yield strain above 0.5 %
  EXPECT_THROW(s.validate(), std::invalid_argument);
}

}  // namespace
