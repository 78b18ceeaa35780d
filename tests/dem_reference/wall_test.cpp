// Unit tests of wall planes: construction, distance and dilation of tilted planes, the servo
// setting only the normal velocity, and the checks Simulation::initialise makes on walls.
#include "dem/wall.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "dem/simulation.hpp"

namespace aspi::dem {
namespace {

TEST(Wall, AxisPlaneIsTheCoordinatePlaneWithItsSide) {
  const Wall w = Wall::axis_plane(1, -1, 0.3);
  EXPECT_EQ(w.n.y, -1.0);
  EXPECT_EQ(w.aligned_axis(), 1);
  EXPECT_DOUBLE_EQ(w.distance({5.0, 0.1, -2.0}), 0.2);  // below y = 0.3 is the particle side
  EXPECT_DOUBLE_EQ(w.offset(), -0.3);
  EXPECT_THROW(Wall::axis_plane(3, 1, 0.0), std::invalid_argument);
  EXPECT_THROW(Wall::axis_plane(0, 0, 0.0), std::invalid_argument);
}

TEST(Wall, TiltedPlaneDistanceAndDilationFollowItsNormal) {
  Wall w = Wall::plane({0.0, 3.0, 4.0}, {1.0, 0.0, 0.0});
  EXPECT_DOUBLE_EQ(w.n.y, 0.6);
  EXPECT_DOUBLE_EQ(w.n.z, 0.8);
  EXPECT_EQ(w.aligned_axis(), -1);
  EXPECT_NEAR(w.distance({7.0, 3.0, 4.0}), 5.0, 1e-15);
  EXPECT_NEAR(w.distance({0.0, 0.8, -0.6}), 0.0, 1e-15);  // in the plane
  w.point += Vec3{2.0, -0.8, 0.6};                        // along the plane: no dilation
  EXPECT_NEAR(w.dilation(), 0.0, 1e-15);
  w.point += -0.5 * w.n;  // away from the particles
  EXPECT_NEAR(w.dilation(), 0.5, 1e-15);
  EXPECT_THROW(Wall::plane({0.0, 0.0, 0.0}, {}), std::invalid_argument);
}

TEST(Wall, ServoSetsTheNormalVelocityAndKeepsTheTangentialOne) {
  Wall w = Wall::plane({1.0, 0.0, 1.0}, {});
  w.control = WallControl::servo;
  w.gain = 1e-3;      // [m/(s Pa)]
  w.sigma_0 = 100.0;  // [Pa]
  w.sigma = 150.0;    // too much stress: move away from the particles at 0.05 m/s
  const Vec3 tangential{0.3, 2.0, -0.3};
  w.velocity = tangential + 7.0 * w.n;
  w.update_control();
  EXPECT_NEAR(dot(w.velocity, w.n), -0.05, 1e-14);  // 7 m/s removed
  const Vec3 t = w.velocity - dot(w.velocity, w.n) * w.n;
  EXPECT_NEAR(norm(t - tangential), 0.0, 1e-14);
}

TEST(Wall, InitialiseRejectsWallsItCannotUse) {
  auto check = [](const Wall& w, const Domain& dom, const std::string& expected) {
    Simulation sim(ContactLawSpec{}, {Material{}}, dom, Settings{});
    sim.particles.add({0.5, 0.5, 0.5}, 0.1, 0, 2650.0);
    sim.walls = {w};
    sim.settings.dt = 1e-6;
    try {
      sim.initialise();
      ADD_FAILURE() << "accepted: " << expected;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  };
  const Domain closed{{0, 0, 0}, {1, 1, 1}, {false, false, false}};
  const Domain periodic_x{{0, 0, 0}, {1, 1, 1}, {true, false, false}};
  Wall w = Wall::plane({1.0, 0.0, 1.0}, {});
  check(w, closed, "needs its loaded area");
  w.area = 1.0;
  check(w, periodic_x, "not parallel to periodic axis x");
  w.n = {0.0, 0.0, 2.0};
  check(w, closed, "unit vector");
  // A tilted wall parallel to the periodic axis, with its area, is accepted.
  Simulation ok(ContactLawSpec{}, {Material{}}, periodic_x, Settings{});
  ok.particles.add({0.5, 0.5, 0.5}, 0.1, 0, 2650.0);
  Wall t = Wall::plane({0.0, 1.0, 1.0}, {});
  t.area = 1.4;
  ok.walls = {t};
  ok.settings.dt = 1e-6;
  EXPECT_NO_THROW(ok.initialise());
  EXPECT_EQ(ok.walls[0].area, 1.4);
}

}  // namespace
}  // namespace aspi::dem
