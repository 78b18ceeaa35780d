// Verify: a sphere rolling on a plane against elastic-perfectly-plastic rolling resistance stops
// after 7 v0^2 / (10 eta_r g). The closed form holds for M_max = eta_r r F_n with r the sphere
// radius (YADE's maxRollPl = etaRoll * r, our rolling_strength), once the elastic stage
// (k_r = alpha_r k_s r^2) is short compared with the plastic roll.
#include <gtest/gtest.h>

#include <cmath>

#include "dem/simulation.hpp"

namespace aspi::dem {
namespace {

TEST(RollingResistance, StoppingDistanceMatchesClosedForm) {
  for (double eta : {0.05, 0.1}) {
    Material mat;
    mat.friction_angle = 40.0 * M_PI / 180.0;
    mat.rolling_strength = eta;
    mat.rolling_stiffness = 0.8;
    mat.restitution = 0.2;
    ContactLawSpec law;
    law.normal = "linear_dashpot";
    law.rolling = "epp";
    Domain dom{{-1, -1, -1}, {1, 1, 1}, {false, false, false}};
    Settings set;
    const double g = 9.81;
    set.gravity = {0, 0, -g};
    Simulation sim(law, {mat}, dom, set);
    const double r = 2e-3;
    const double m = mat.density * 4.0 / 3.0 * M_PI * r * r * r;
    const double k = mat.kn_over_r * r;
    sim.particles.add({0, 0, r - m * g / k}, r, 0, mat.density);  // resting overlap
    const Wall floor = Wall::axis_plane(2, 1, 0.0);
    sim.walls.push_back(floor);
    sim.settings.dt = sim.critical_time_step();
    sim.initialise();
    sim.run(2000);  // settle the normal spring
    const double v0 = 0.05;
    sim.particles.v[0] = {v0, 0, 0};
    sim.particles.w[0] = {0, v0 / r, 0};
    const double x0 = sim.particles.x[0].x;
    long n = 0;
    while (sim.particles.v[0].x > 0.0 && n < 5000000) {
      sim.step();
      ++n;
    }
    const double d = sim.particles.x[0].x - x0;
    const double expected = 7.0 * v0 * v0 / (10.0 * eta * g);
    EXPECT_NEAR(d / expected, 1.0, 0.01) << "eta " << eta;
  }
}

}  // namespace
}  // namespace aspi::dem
