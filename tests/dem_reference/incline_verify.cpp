// Verify: on a slope of angle theta a flat clump block sticks when tan(theta) < tan(phi) and
// slides with a = g (sin(theta) - tan(phi) cos(theta)) otherwise, and a sphere rolls without
// slip with a = 5/7 g sin(theta); each on a level wall under tilted gravity and on a tilted wall
// under vertical gravity (the two must agree with the closed forms and with each other).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "dem/simulation.hpp"

namespace aspi::dem {
namespace {

constexpr double kG = 9.81;  // [m/s^2]

/// How the slope is made: the gravity tilted over a level floor, or the floor tilted.
enum class Slope { tilted_gravity, tilted_wall };

/// The slope's frame: downhill unit vector s, outward normal n, and the wall and gravity.
struct SlopeFrame {
  Vec3 s;  // downhill, along the plane
  Vec3 n;  // out of the plane, into the particles
  Wall floor;
  Vec3 gravity_normal;  // [m/s^2] its normal part only (to settle)
  Vec3 gravity;         // [m/s^2]
};

SlopeFrame frame(Slope slope, double theta_deg) {
  const double th = theta_deg * M_PI / 180.0;
  SlopeFrame f;
  if (slope == Slope::tilted_gravity) {
    f.s = {1.0, 0.0, 0.0};
    f.n = {0.0, 0.0, 1.0};
    f.gravity = {kG * std::sin(th), 0.0, -kG * std::cos(th)};
  } else {
    f.s = {std::cos(th), 0.0, -std::sin(th)};
    f.n = {std::sin(th), 0.0, std::cos(th)};
    f.gravity = {0.0, 0.0, -kG};
  }
  f.floor = Wall::plane(f.n, {0.0, 0.0, 0.0});
  f.floor.area = 1.0;  // [m^2] (its stress is not used)
  f.gravity_normal = dot(f.gravity, f.n) * f.n;
  return f;
}

/// Settles the bodies under the normal part of gravity, then turns the whole of it on.
Simulation settled(const SlopeFrame& f, const Material& mat, const ContactLawSpec& law,
                   const std::function<void(Simulation&)>& place) {
  Domain dom{{-1, -1, -1}, {1, 1, 1}, {false, false, false}};
  Simulation sim(law, {mat}, dom, Settings{});
  place(sim);
  sim.walls.push_back(f.floor);
  sim.settings.dt = sim.critical_time_step() * 0.5;
  sim.settings.gravity = f.gravity_normal;
  sim.initialise();
  sim.run(static_cast<long>(0.01 / sim.settings.dt));
  sim.settings.gravity = f.gravity;
  return sim;
}

/// Returns the block's displacement downhill after `duration` [s] (after settling), and its
/// speed downhill in `speed` [m/s].
double slide(Slope slope, double theta_deg, double phi_deg, double duration, double& speed) {
  Material mat;
  mat.friction_angle = phi_deg * M_PI / 180.0;
  mat.restitution = 0.3;
  ContactLawSpec law;
  law.normal = "linear_dashpot";
  const SlopeFrame f = frame(slope, theta_deg);
  const Vec3 y{0.0, 1.0, 0.0};
  const double r = 1e-3;
  Simulation sim = settled(f, mat, law, [&](Simulation& s) {
    std::vector<Vec3> c;
    std::vector<double> rr;
    for (int iu = -1; iu <= 1; ++iu)
      for (int iv = -1; iv <= 1; ++iv) {
        c.push_back((iu * 1.5 * r) * f.s + (iv * 1.5 * r) * y + r * f.n);
        rr.push_back(r);
      }
    s.clumps.add(s.particles, c, rr, 0, mat.density, Motion::free);
  });
  const Vec3 x0 = sim.clumps.x[0];
  sim.run(static_cast<long>(duration / sim.settings.dt));
  speed = dot(sim.clumps.v[0], f.s);
  return dot(sim.clumps.x[0] - x0, f.s);
}

/// Returns the sphere's displacement downhill after `duration` [s], starting at rest.
double roll(Slope slope, double theta_deg, double duration) {
  Material mat;
  mat.friction_angle = 40.0 * M_PI / 180.0;  // tan 40 deg > 2/7 tan 20 deg: no slip
  mat.restitution = 0.3;
  ContactLawSpec law;
  law.normal = "linear_dashpot";
  const SlopeFrame f = frame(slope, theta_deg);
  const double r = 2e-3;
  Simulation sim =
      settled(f, mat, law, [&](Simulation& s) { s.particles.add(r * f.n, r, 0, mat.density); });
  const Vec3 x0 = sim.particles.x[0];
  sim.run(static_cast<long>(duration / sim.settings.dt));
  return dot(sim.particles.x[0] - x0, f.s);
}

class OnASlope : public ::testing::TestWithParam<Slope> {};

TEST_P(OnASlope, BlockSticksBelowFrictionAngle) {
  double v = 0.0;
  const double s = slide(GetParam(), 15.0, 25.0, 0.05, v);
  EXPECT_LT(std::fabs(s), 1e-6);  // [m] elastic creep only
  EXPECT_LT(std::fabs(v), 1e-4);
}

TEST_P(OnASlope, BlockSlidesAboveFrictionAngleWithCoulombAcceleration) {
  for (double theta : {30.0, 40.0}) {
    const double phi = 20.0;
    const double T = 0.05;
    double v = 0.0;
    const double s = slide(GetParam(), theta, phi, T, v);
    const double th = theta * M_PI / 180.0;
    const double a = kG * (std::sin(th) - std::tan(phi * M_PI / 180.0) * std::cos(th));
    EXPECT_NEAR(s / (0.5 * a * T * T), 1.0, 0.01) << "theta " << theta;
    EXPECT_NEAR(v / (a * T), 1.0, 0.01) << "theta " << theta;
  }
}

TEST_P(OnASlope, SphereRollsWithoutSlipAtFiveSeventhsOfGSinTheta) {
  const double theta = 20.0;
  const double T = 0.05;
  const double a = 5.0 / 7.0 * kG * std::sin(theta * M_PI / 180.0);
  EXPECT_NEAR(roll(GetParam(), theta, T) / (0.5 * a * T * T), 1.0, 0.01);
}

INSTANTIATE_TEST_SUITE_P(Dem, OnASlope,
                         ::testing::Values(Slope::tilted_gravity, Slope::tilted_wall),
                         [](const auto& info) {
                           return info.param == Slope::tilted_gravity ? "TiltedGravity"
                                                                      : "TiltedWall";
                         });

// The two slopes are the same problem rotated. A sphere travels the same distance to rounding;
// the block to 1e-4, as its mass properties come from voxels aligned with the world axes
// (science-grade for the block's 1 %, but not rotation-invariant to rounding).
TEST(OnASlope, TiltedWallAgreesWithTiltedGravity) {
  const double r1 = roll(Slope::tilted_gravity, 20.0, 0.05);
  const double r2 = roll(Slope::tilted_wall, 20.0, 0.05);
  EXPECT_NEAR(r2 / r1, 1.0, 1e-9);
  double v1 = 0.0, v2 = 0.0;
  const double s1 = slide(Slope::tilted_gravity, 35.0, 20.0, 0.05, v1);
  const double s2 = slide(Slope::tilted_wall, 35.0, 20.0, 0.05, v2);
  EXPECT_NEAR(s2 / s1, 1.0, 1e-4);
  EXPECT_NEAR(v2 / v1, 1.0, 1e-4);
}

}  // namespace
}  // namespace aspi::dem
