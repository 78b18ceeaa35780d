// Unit tests of the per-wall candidate spheres: the candidate set against brute force, the
// staleness criterion, wall forces against a brute-force sum while a wall moves, and a
// checkpoint taken between two rebuilds of the list restarting bitwise.
#include "dem/wall_list.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <sstream>

#include "dem/simulation.hpp"

namespace aspi::dem {
namespace {

double uniform(std::mt19937_64& rng) { return (rng() >> 11) * 0x1.0p-53; }

/// Bottom and top walls, a wall across x (to check that the axis is honoured) and a tilted one.
std::vector<Wall> box_walls(double top) {
  const Wall bottom = Wall::axis_plane(2, 1, 0.0);
  const Wall upper = Wall::axis_plane(2, -1, top);
  const Wall left = Wall::axis_plane(0, 1, 0.004);
  const Wall tilted = Wall::plane({-1.0, 0.5, -2.0}, {0.008, 0.0, 0.008});
  return {bottom, upper, left, tilted};
}

/// [m] centre-to-plane distance, written out.
double plane_distance(const Vec3& x, const Wall& w) {
  return (x.x - w.point.x) * w.n.x + (x.y - w.point.y) * w.n.y + (x.z - w.point.z) * w.n.z;
}

TEST(WallList, CandidatesAreTheSpheresWithinReachPlusTwoSkins) {
  std::mt19937_64 rng(2);
  Particles p;
  for (int a = 0; a < 500; ++a)
    p.add({0.01 * uniform(rng), 0.01 * uniform(rng), 0.01 * uniform(rng)},
          2e-4 + 2e-4 * uniform(rng), 0, 1.0);
  const std::vector<Wall> walls = box_walls(0.01);
  const double skin = 1e-4;
  auto range = [](int a, int w) { return 1e-5 * (a % 3) + 2e-5 * w; };
  WallList list;
  build_wall_list(list, p, walls, skin, range);
  ASSERT_EQ(list.first.size(), walls.size() + 1);
  for (int w = 0; w < static_cast<int>(walls.size()); ++w) {
    std::vector<int> expected;
    for (int a = 0; a < static_cast<int>(p.size()); ++a) {
      const double dist = plane_distance(p.x[a], walls[w]);
      if (dist < p.r[a] + range(a, w) + 2.0 * skin) expected.push_back(a);
    }
    EXPECT_EQ(std::vector<int>(list.begin(w), list.end(w)), expected) << "wall " << w;
    EXPECT_GT(expected.size(), 10u);
    EXPECT_LT(expected.size(), p.size());
  }
}

TEST(WallList, StaleWhenAWallMovedMoreThanHalfTheSkin) {
  Particles p;
  p.add({0.001, 0.001, 0.001}, 5e-4, 0, 1.0);
  std::vector<Wall> walls = box_walls(0.01);
  const double skin = 1e-4;
  WallList list;
  EXPECT_TRUE(wall_list_stale(list, walls));  // never built
  build_wall_list(list, p, walls, skin, [](int, int) { return 0.0; });
  EXPECT_FALSE(wall_list_stale(list, walls));
  walls[1].point.z -= 0.4 * skin;
  walls[1].point.x += 10.0 * skin;  // motion along the plane does not count
  EXPECT_FALSE(wall_list_stale(list, walls));
  walls[1].point.z -= 0.2 * skin;
  EXPECT_TRUE(wall_list_stale(list, walls));
  build_wall_list(list, p, walls, skin, [](int, int) { return 0.0; });
  EXPECT_FALSE(wall_list_stale(list, walls));
  Wall& tilted = walls[3];
  const Vec3 along = cross(tilted.n, {0.0, 1.0, 0.0});  // a direction within the plane
  tilted.point += (20.0 * skin) * along + (0.45 * skin) * tilted.n;
  EXPECT_FALSE(wall_list_stale(list, walls));
  tilted.point += (0.1 * skin) * tilted.n;
  EXPECT_TRUE(wall_list_stale(list, walls));
  build_wall_list(list, p, walls, skin, [](int, int) { return 0.0; });
  tilted.n = Wall::plane({-1.0, 0.5, -2.001}, tilted.point).n;  // turned about its point
  EXPECT_TRUE(wall_list_stale(list, walls));
  build_wall_list(list, p, walls, skin, [](int, int) { return 0.0; });
  walls.pop_back();
  EXPECT_TRUE(wall_list_stale(list, walls));
}

/// A gas between a fixed bottom wall and a top wall moving down at 1 m/s, fast enough to stale
/// the wall list many times.
Simulation make_squeezed_gas(const ContactLawSpec& law, const Material& m) {
  const double r = 1e-3;
  const double L = 5 * 2.2 * r;
  Domain dom{{0, 0, 0}, {L, L, L}, {true, true, false}};
  Simulation sim(law, {m}, dom, Settings{});
  std::mt19937_64 rng(4);
  for (int i = 0; i < 125; ++i) {
    const int id = sim.particles.add(
        {(i % 5 + 0.5) * 2.2 * r, (i / 5 % 5 + 0.5) * 2.2 * r, (i / 25 + 0.5) * 2.2 * r},
        r * (0.8 + 0.2 * uniform(rng)), 0, 2650.0);
    sim.particles.v[id] = {uniform(rng) - 0.5, uniform(rng) - 0.5, uniform(rng) - 0.5};
  }
  std::vector<Wall> walls = box_walls(L);
  walls.resize(2);                       // x and y are periodic: only walls parallel to both
  walls[1].velocity = {0.0, 0.0, -1.0};  // [m/s]
  sim.walls = walls;
  sim.settings.dt = sim.critical_time_step();
  sim.initialise();
  return sim;
}

// Each step's wall force equals the sum of k_n delta over all spheres (normal springs only).
TEST(WallList, WallForcesMatchBruteForceWhileAWallMoves) {
  ContactLawSpec law;
  law.tangential = "none";
  Material m;
  Simulation sim = make_squeezed_gas(law, m);
  double checked = 0.0;
  for (int s = 0; s < 800; ++s) {
    const std::vector<Vec3> x = sim.particles.x;  // the step's forces use these positions
    const std::vector<Wall> before = sim.walls;
    sim.step();
    for (std::size_t wi = 0; wi < sim.walls.size(); ++wi) {
      const Wall& w = sim.walls[wi];
      double sum = 0.0;  // [N]
      for (std::size_t a = 0; a < x.size(); ++a) {
        const double delta = sim.particles.r[a] - plane_distance(x[a], before[wi]);
        if (delta > 0.0) sum += m.kn_over_r * sim.particles.r[a] * delta;
      }
      EXPECT_NEAR(w.sigma * w.area, sum, 1e-12 * (sum + 1.0)) << "step " << s << " wall " << wi;
      checked += sum;
    }
  }
  EXPECT_GT(checked, 0.0) << "the walls were touched";
  EXPECT_GT(sim.wall_candidates().builds, 10) << "the moving wall staled the list";
}

// The list is not in the checkpoint: a restart rebuilds it from the restored state, and the run
// goes on bitwise as if uninterrupted (a sphere outside the list exerts nothing either way).
TEST(WallList, CheckpointBetweenRebuildsRestartsBitwise) {
  ContactLawSpec law;
  law.rolling = "epp";
  Material m;
  m.rolling_stiffness = 0.8;
  m.rolling_strength = 0.8;
  Simulation a = make_squeezed_gas(law, m);
  a.run(317);  // mid-way between two rebuilds of the wall list
  std::stringstream buf;
  a.save(buf);
  a.run(400);
  Simulation b(law, {m}, Domain{}, Settings{});
  b.load(buf);
  b.run(400);
  const std::size_t bytes = sizeof(Vec3) * a.particles.size();
  EXPECT_EQ(std::memcmp(a.particles.x.data(), b.particles.x.data(), bytes), 0);
  EXPECT_EQ(std::memcmp(a.particles.v.data(), b.particles.v.data(), bytes), 0);
  EXPECT_EQ(std::memcmp(a.particles.w.data(), b.particles.w.data(), bytes), 0);
  for (std::size_t w = 0; w < a.walls.size(); ++w) {
    EXPECT_EQ(a.walls[w].force.z, b.walls[w].force.z);
    EXPECT_EQ(a.walls[w].point.z, b.walls[w].point.z);
  }
  EXPECT_GT(a.contacts(), 0);
}

}  // namespace
}  // namespace aspi::dem
