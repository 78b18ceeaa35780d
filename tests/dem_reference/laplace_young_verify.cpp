// Verify the Laplace-Young bridges (docs/theory.md section 8): tables against direct solves off the
// grid, the profile's first integral, the closed forms in their range, rupture, the slot.
#include <gtest/gtest.h>

#include <cmath>

#include "dem/capillary_closed_forms.hpp"
#include "dem/capillary_models.hpp"
#include "dem/contact_law.hpp"
#include "dem/laplace_young.hpp"
#include "dem/simulation.hpp"

namespace aspi::dem {
namespace {

constexpr double kDeg = M_PI / 180.0;

// The force is the same through every section of the bridge: at the neck (y' = 0) it is
// 2 pi y0 + pi y0^2 s* (dimensionless), at the contact line the formula of the thesis.
TEST(LaplaceYoung, NeckForceEqualsContactLineForce) {
  for (double theta : {0.0, 20.0 * kDeg})
    for (double s : {0.05, 1.0, 30.0, 2000.0})
      for (double delta : {0.01, 0.1, 0.4, 0.9}) {
        const LaplaceYoungBridge b = solve_laplace_young(s, delta, theta);
        const double neck = 2.0 * M_PI * b.neck + M_PI * b.neck * b.neck * s;
        EXPECT_NEAR(neck / b.force, 1.0, 1e-8) << "s* " << s << " delta " << delta;
        if (b.gap >= 0.0) EXPECT_GT(b.volume, 0.0);
      }
}

// Touching spheres with a vanishing bridge: F -> 2 pi gamma R cos(theta) (the classic limit).
TEST(LaplaceYoung, SmallBridgeAtContactTendsTo2PiGammaRCosTheta) {
  for (double theta : {0.0, 30.0 * kDeg}) {
    LaplaceYoungBridge b;
    ASSERT_TRUE(solve_laplace_young_at_gap(1e5, 0.0, theta, b));
    EXPECT_NEAR(b.force / (2.0 * M_PI * std::cos(theta)), 1.0, 0.01);
    EXPECT_NEAR(b.gap, 0.0, 1e-9);
  }
}

// Table interpolation against the direct solve at points between the table's nodes.
TEST(LaplaceYoung, TableMatchesDirectSolveOffGrid) {
  for (double theta : {0.0, 15.0 * kDeg}) {
    const auto table = LaplaceYoungTable::shared(theta);
    for (double s : {0.037, 7.7, 123.0, 61234.0}) {
      const double d_max = table->rupture_gap(s);
      EXPECT_NEAR(d_max / laplace_young_rupture_gap(s, theta), 1.0, 2e-3) << "s* " << s;
      for (double u : {0.0, 0.37, 0.83, 0.97}) {
        double f = 0.0;
        double v = 0.0;
        ASSERT_TRUE(table->lookup(s, u * d_max, f, v));
        LaplaceYoungBridge b;
        ASSERT_TRUE(solve_laplace_young_at_gap(s, u * d_max, theta, b));
        EXPECT_NEAR(f / b.force, 1.0, 3e-3) << "s* " << s << " u " << u;
        EXPECT_NEAR(v / b.volume, 1.0, 6e-3) << "s* " << s << " u " << u;
      }
    }
  }
}

// Small bridges (V* < 1e-4): Willett's and Rabinovich's constant-volume closed forms, given the
// Laplace-Young bridge's volume and gap, agree with its force within 5 %; for the large bridges
// of low suction they do not (the closed forms are small-volume approximations).
TEST(LaplaceYoung, AgreesWithClosedFormsForSmallBridges) {
  const auto table = LaplaceYoungTable::shared(0.0);
  int checked = 0;
  for (double s : {400.0, 3000.0, 20000.0})
    for (double u : {0.0, 0.25, 0.5, 0.75, 0.9}) {
      const double gap = u * table->rupture_gap(s);
      double f = 0.0;
      double v = 0.0;
      ASSERT_TRUE(table->lookup(s, gap, f, v));
      ASSERT_LT(v, 1e-4);
      EXPECT_NEAR(willett_force(1.0, gap, v, 1.0, 0.0) / f, 1.0, 0.05) << s << " " << u;
      EXPECT_NEAR(rabinovich_force(1.0, gap, v, 1.0, 0.0) / f, 1.0, 0.05) << s << " " << u;
      ++checked;
    }
  EXPECT_EQ(checked, 15);
  double f = 0.0;
  double v = 0.0;
  ASSERT_TRUE(table->lookup(0.3, 0.0, f, v));
  EXPECT_GT(std::fabs(willett_force(1.0, 0.0, v, 1.0, 0.0) / f - 1.0), 0.2);
}

// Rupture: no solution beyond d*_max (a scan of filling angles never exceeds it), the table
// answers false just beyond and true just below; d*_max falls with suction, roughly as 1/s*
// at high suction; a constant-suction bridge grows as the spheres approach (V at contact >
// V at rupture).
TEST(LaplaceYoung, RuptureWhereNoSolutionExists) {
  const auto table = LaplaceYoungTable::shared(0.0);
  double last = 1e300;
  for (double s : {0.02, 0.8, 9.0, 250.0, 7000.0}) {
    const double d_max = laplace_young_rupture_gap(s, 0.0);
    for (int k = 1; k < 200; ++k) {
      const double delta = 1.5 * k / 200.0;
      EXPECT_LE(solve_laplace_young(s, delta, 0.0).gap, d_max * (1.0 + 1e-9)) << s;
    }
    LaplaceYoungBridge b;
    EXPECT_FALSE(solve_laplace_young_at_gap(s, d_max * 1.001, 0.0, b));
    double f = 0.0;
    double v = 0.0;
    const double dt = table->rupture_gap(s);
    EXPECT_FALSE(table->lookup(s, dt * 1.003, f, v));
    ASSERT_TRUE(table->lookup(s, dt * 0.997, f, v));
    EXPECT_GT(f, 0.0);
    double f0 = 0.0;
    double v0 = 0.0;
    ASSERT_TRUE(table->lookup(s, 0.0, f0, v0));
    EXPECT_GT(v0, v);
    EXPECT_GT(f0, f);
    EXPECT_LT(d_max, last);
    last = d_max;
  }
  const double high = laplace_young_rupture_gap(1e4, 0.0) * 1e4;
  EXPECT_NEAR(laplace_young_rupture_gap(3e4, 0.0) * 3e4 / high, 1.0, 0.05);
}

// The slot: created at contact, F = gamma_t R F*(s R / gamma_t, gap / R); ruptured beyond the
// range and not re-formed until contact; a wall is the mirror pair (gap 2 d, half the volume);
// scaling R and gamma_t by f_s at the same suction scales the force by f_s^2.
TEST(LaplaceYoung, SlotFollowsTableWallMirrorAndScaling) {
  ContactLawSpec spec;
  spec.capillary = "laplace_young";
  spec.options["suction"] = 50e3;
  spec.options["contact_angle"] = 0.0;
  const ContactLaw law(spec);
  ASSERT_EQ(law.capillary().name(), "laplace_young");
  const double r = 0.5e-3;
  const double gamma = 0.073;
  PairParams p;
  p.gamma_t = gamma;
  const double range = law.interaction_range(r, r, gamma);
  const auto table = LaplaceYoungTable::shared(0.0);
  EXPECT_NEAR(range, r * table->rupture_gap(50e3 * r / gamma), 1e-15);
  ContactGeometry g;
  g.r_a = g.r_b = r;
  double h = 0.0;
  g.delta = -0.5 * range;
  EXPECT_EQ(law.capillary().force(g, p, &h), 0.0) << "no bridge before first contact";
  g.delta = 1e-6;
  const double f_contact = law.capillary().force(g, p, &h);
  EXPECT_EQ(h, 1.0);
  double fs = 0.0;
  double vs = 0.0;
  table->lookup(50e3 * r / gamma, 0.0, fs, vs);
  EXPECT_DOUBLE_EQ(f_contact, gamma * r * fs);
  g.delta = -0.5 * range;
  const double f_half = law.capillary().force(g, p, &h);
  EXPECT_GT(f_half, 0.0);
  EXPECT_LT(f_half, f_contact);
  const double v_pair = law.capillary().bridge_volume(g, p);
  EXPECT_GT(v_pair, 0.0);
  // Wall at half the gap: same force, half the volume.
  ContactGeometry gw = g;
  gw.wall = true;
  gw.delta = 0.5 * g.delta;
  double hw = 1.0;
  EXPECT_DOUBLE_EQ(law.capillary().force(gw, p, &hw), f_half);
  EXPECT_DOUBLE_EQ(law.capillary().bridge_volume(gw, p), 0.5 * v_pair);
  // Scaling law: f_s = 10 on radius and surface tension, same suction.
  ContactGeometry g10 = g;
  g10.r_a = g10.r_b = 10 * r;
  g10.delta = 10 * g.delta;
  PairParams p10 = p;
  p10.gamma_t = 10 * gamma;
  double h10 = 1.0;
  EXPECT_NEAR(law.capillary().force(g10, p10, &h10) / f_half, 100.0, 1e-9);
  EXPECT_NEAR(law.capillary().bridge_volume(g10, p10) / v_pair, 1000.0, 1e-6);
  // Beyond the range: ruptured, and it stays so inside the range until contact.
  g.delta = -1.01 * range;
  EXPECT_EQ(law.capillary().force(g, p, &h), 0.0);
  EXPECT_EQ(h, 0.0);
  g.delta = -0.5 * range;
  EXPECT_EQ(law.capillary().force(g, p, &h), 0.0);
}

// In the engine: two spheres pulled apart feel the slot's force until the rupture distance.
TEST(LaplaceYoung, PullApartRupturesAtTheRange) {
  const double r = 1e-3;
  Material mat;
  mat.surface_tension = 0.073;
  ContactLawSpec law;
  law.capillary = "laplace_young";
  law.options["suction"] = 20e3;
  Domain dom{{-1, -1, -1}, {1, 1, 1}, {false, false, false}};
  Simulation sim(law, {mat}, dom, Settings{});
  sim.particles.add({-r + 1e-7, 0, 0}, r, 0, 2650.0);
  sim.particles.add({r - 1e-7, 0, 0}, r, 0, 2650.0);
  const double speed = 0.1;  // [m/s] each, prescribed
  sim.particles.motion = {Motion::prescribed, Motion::prescribed};
  sim.particles.v[0] = {-speed, 0, 0};
  sim.particles.v[1] = {speed, 0, 0};
  sim.settings.dt = 1e-7;
  sim.initialise();
  const double range = sim.law().interaction_range(r, r, 0.073);
  double last_gap_with_force = -1.0;
  for (int s = 0; s < 50000; ++s) {
    sim.step();
    const double gap = sim.particles.x[1].x - sim.particles.x[0].x - 2 * r - 2 * speed * 1e-7;
    if (sim.particles.f[1].x < 0.0) last_gap_with_force = gap;
    if (gap > 1.2 * range) break;
  }
  EXPECT_NEAR(last_gap_with_force / range, 1.0, 0.01);
}

}  // namespace
}  // namespace aspi::dem
