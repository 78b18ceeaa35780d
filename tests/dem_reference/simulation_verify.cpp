// Verify engine invariants: periodic images feel the same forces, momentum balance, energy
// bookkeeping, bitwise-identical runs on any thread count, identical results after
// checkpoint/restart.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <new>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "dem/simulation.hpp"

namespace aspi::dem {
namespace {

double uniform(std::mt19937_64& rng) { return (rng() >> 11) * 0x1.0p-53; }

Material frictional() {
  Material m;
  m.friction_angle = 22.0 * M_PI / 180.0;
  m.rolling_stiffness = 0.8;
  m.rolling_strength = 0.8;
  m.restitution = 0.5;
  return m;
}

ContactLawSpec full_law() {
  ContactLawSpec law;
  law.normal = "linear_dashpot";
  law.rolling = "epp";
  return law;
}

/// A granular gas in a fully periodic box: 5x5x5 lattice with random jitter and velocities.
Simulation make_gas(std::uint64_t seed, double damping = 0.0, bool track = false,
                    double dt_factor = 1.0) {
  const double r = 1e-3;
  const double L = 5 * 2.2 * r;
  Domain dom{{0, 0, 0}, {L, L, L}, {true, true, true}};
  Settings set;
  set.local_damping = damping;
  set.track_energy = track;
  Simulation sim(full_law(), {frictional()}, dom, set);
  std::mt19937_64 rng(seed);
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j)
      for (int k = 0; k < 5; ++k) {
        const double rad = r * (0.8 + 0.2 * uniform(rng));
        const int id = sim.particles.add(
            {(i + 0.5) * 2.2 * r, (j + 0.5) * 2.2 * r, (k + 0.5) * 2.2 * r}, rad, 0, 2650.0);
        sim.particles.v[id] = {uniform(rng) - 0.5, uniform(rng) - 0.5, uniform(rng) - 0.5};
        sim.particles.w[id] = {100 * (uniform(rng) - 0.5), 100 * (uniform(rng) - 0.5), 0.0};
      }
  sim.settings.dt = dt_factor * sim.critical_time_step();
  sim.initialise();
  return sim;
}

TEST(PeriodicBoundary, ParticleAndItsImageFeelTheSameForces) {
  const double r = 1e-3;
  const double L = 10e-3;
  auto make = [&](double offset) {
    Domain dom{{0, -L, -L}, {L, L, L}, {true, false, false}};
    Simulation sim(full_law(), {frictional()}, dom, Settings{});
    // A glancing, frictional pass: sphere 1 is stored inside the box and met across x = 0.
    sim.particles.add({2.0e-3 + offset, 0.0, 0.0}, r, 0, 2650.0);
    sim.particles.add({-0.5e-3 + offset, 1.6e-3, 0.0}, r, 0, 2650.0);
    if (offset == 0.0) sim.particles.x[1].x += L;
    sim.particles.v[0] = {-0.5, 0.0, 0.0};
    sim.particles.v[1] = {0.5, 0.0, 0.05};
    sim.settings.dt = sim.critical_time_step();
    sim.initialise();
    return sim;
  };
  Simulation across = make(0.0);
  Simulation inside = make(5e-3);
  double f_max = 0.0;
  double err_max = 0.0;
  for (int s = 0; s < 3000; ++s) {
    across.step();
    inside.step();
    for (int a = 0; a < 2; ++a) {
      f_max = std::max(f_max, norm(inside.particles.f[a]));
      err_max = std::max(err_max, norm(across.particles.f[a] - inside.particles.f[a]));
      err_max = std::max(err_max, r * norm(across.particles.t[a] - inside.particles.t[a]) / r);
    }
  }
  EXPECT_GT(f_max, 0.1);  // [N] they did collide
  // Sphere 1 started one period apart from its interior twin; it crossed x = L and was wrapped.
  EXPECT_NEAR(across.particles.x[1].x, inside.particles.x[1].x - 5e-3, 1e-12);
  EXPECT_LT(err_max, 1e-6 * f_max);
}

TEST(MomentumBalance, PeriodicGasConservesLinearMomentum) {
  Simulation sim = make_gas(7);
  auto momentum = [&]() {
    Vec3 p;
    double scale = 0.0;
    for (std::size_t a = 0; a < sim.particles.size(); ++a) {
      p += sim.particles.m[a] * sim.particles.v[a];
      scale += sim.particles.m[a] * norm(sim.particles.v[a]);
    }
    return std::make_pair(p, scale);
  };
  const auto [p0, scale] = momentum();
  sim.run(4000);
  EXPECT_GT(sim.pairs().builds, 1);
  const auto [p1, scale1] = momentum();
  EXPECT_LT(norm(p1 - p0), 1e-12 * scale);
  EXPECT_LT(scale1, 0.9 * scale);  // collisions happened and dissipated
}

// The dissipation increments use the half-step velocities of leapfrog, so the ledger closes to
// first order in dt: a quarter of the critical step keeps the imbalance below 2 %.
TEST(EnergyBookkeeping, LedgerBalancesDissipativeGas) {
  for (double damping : {0.0, 0.2}) {
    Simulation sim = make_gas(11, damping, true, 0.25);
    const Energy e0 = sim.energy();
    sim.run(24000);
    const Energy e1 = sim.energy();
    const double dissipated = e1.dissipated_contact + e1.dissipated_damping;
    EXPECT_GT(dissipated, 0.3 * e0.kinetic) << "damping " << damping;
    EXPECT_LT(std::fabs(e1.total() - e0.total()), 0.02 * e0.kinetic) << "damping " << damping;
  }
}

TEST(EnergyBookkeeping, ElasticGasConservesEnergy) {
  const double r = 1e-3;
  const double L = 5 * 2.2 * r;
  Domain dom{{0, 0, 0}, {L, L, L}, {true, true, true}};
  Settings set;
  set.track_energy = true;
  ContactLawSpec law;
  law.tangential = "none";
  Simulation sim(law, {Material{}}, dom, set);
  std::mt19937_64 rng(3);
  for (int i = 0; i < 125; ++i) {
    const int id = sim.particles.add(
        {(i % 5 + 0.5) * 2.2 * r, (i / 5 % 5 + 0.5) * 2.2 * r, (i / 25 + 0.5) * 2.2 * r}, r, 0,
        2650.0);
    sim.particles.v[id] = {uniform(rng) - 0.5, uniform(rng) - 0.5, uniform(rng) - 0.5};
  }
  sim.settings.dt = 0.5 * sim.critical_time_step();
  sim.initialise();
  const double e0 = sim.energy().total();
  sim.run(6000);
  EXPECT_LT(std::fabs(sim.energy().total() - e0), 2e-3 * e0);
}

bool same_state(const Simulation& a, const Simulation& b) {
  const auto& pa = a.particles;
  const auto& pb = b.particles;
  if (pa.size() != pb.size()) return false;
  const std::size_t bytes = sizeof(Vec3) * pa.size();
  return std::memcmp(pa.x.data(), pb.x.data(), bytes) == 0 &&
         std::memcmp(pa.v.data(), pb.v.data(), bytes) == 0 &&
         std::memcmp(pa.w.data(), pb.w.data(), bytes) == 0 &&
         std::memcmp(pa.f.data(), pb.f.data(), bytes) == 0;
}

TEST(Determinism, TwoSingleThreadRunsAreBitwiseIdentical) {
  Simulation a = make_gas(5, 0.2);
  Simulation b = make_gas(5, 0.2);
  a.run(3000);
  b.run(3000);
  EXPECT_TRUE(same_state(a, b));
  Simulation c = make_gas(6, 0.2);  // a different seed must differ (the check can fail)
  c.run(3000);
  EXPECT_FALSE(same_state(a, c));
}

/// A walled bin, periodic along x, under a strong gravity (the spheres settle within the run)
/// and a servo top wall, two radius classes (a
/// factor 2 apart), a driven three-sphere clump dragged along x through the packing (the
/// pull-out's ingredients); optionally with Willett bridges (every pair to the law).
Simulation make_bin(int threads, bool bridges) {
  const double r = 1e-3;
  const double a = 3.8 * r;  // [m] lattice spacing: large neighbours may start in contact
  const int nx = 6, ny = 4, nz = 8;
  Domain dom{{0, 0, 0}, {nx * a, ny * a, nz * a + 4 * r}, {true, false, false}};
  Settings set;
  set.local_damping = 0.2;
  set.gravity = {0.0, 0.0, -2000.0};  // [m/s^2] a settled bin within 2,000 steps
  set.threads = threads;
  ContactLawSpec law = full_law();
  Material m = frictional();
  if (bridges) {
    law.capillary = "willett";
    law.options["bridge_volume"] = 1e-11;
    m.surface_tension = 0.073;
  }
  Simulation sim(law, {m}, dom, set);
  std::mt19937_64 rng(11);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const double rad = (uniform(rng) < 0.5 ? 1.0 : 2.0) * r * (0.8 + 0.2 * uniform(rng));
        const int id =
            sim.particles.add({(i + 0.5) * a + 0.3 * r * (uniform(rng) - 0.5),
                               (j + 0.5) * a + 0.3 * r * (uniform(rng) - 0.5), (k + 0.5) * a},
                              rad, 0, 2650.0);
        sim.particles.v[id] = {0.5 * (uniform(rng) - 0.5), 0.5 * (uniform(rng) - 0.5),
                               0.5 * (uniform(rng) - 0.5)};
      }
  const double zc = 0.5 * nz * a;
  sim.clumps.add(sim.particles, {{0.0, 2 * a, zc}, {1.5 * r, 2 * a, zc}, {3 * r, 2 * a, zc}},
                 {1.5 * r, 1.5 * r, 1.5 * r}, 0, 7930.0, Motion::prescribed);
  sim.clumps.v[0] = {0.05, 0.0, 0.0};
  Wall bottom = Wall::axis_plane(2, 1, 0.0);
  Wall top = Wall::axis_plane(2, -1, dom.hi.z);
  top.control = WallControl::servo;
  top.sigma_0 = 2e3;
  top.gain = 1e-4;
  top.max_speed = 1.0;
  sim.walls = {Wall::axis_plane(1, 1, 0.0), Wall::axis_plane(1, -1, dom.hi.y), bottom, top};
  sim.settings.dt = sim.critical_time_step();
  sim.initialise();
  return sim;
}

std::string saved(Simulation& sim) {
  const int threads = sim.settings.threads;
  sim.settings.threads = 1;  // the checkpoint holds the settings: compare the state alone
  std::ostringstream out;
  sim.save(out);
  sim.settings.threads = threads;
  return out.str();
}

// Each sphere sums its pairs in pair order whatever the thread count, so runs on 1, 2 and 3
// threads (2 with bridges) are bitwise the same: positions, velocities, forces and the whole
// checkpoint (contact history, walls, clump), with and without bridges. A run from another seed
// must differ.
TEST(Determinism, AnyThreadCountGivesBitwiseTheSameRun) {
  for (const bool bridges : {false, true}) {
    Simulation one = make_bin(1, bridges);
    one.run(2000);
    const std::string ref = saved(one);
    EXPECT_GT(one.contacts(), 100) << "the bin must be packed (bridges " << bridges << ")";
    EXPECT_GT(one.pairs().size(), 300u);
    for (const int threads : bridges ? std::vector<int>{2} : std::vector<int>{2, 3}) {
      Simulation many = make_bin(threads, bridges);
      many.run(2000);
      EXPECT_TRUE(same_state(one, many)) << threads << " threads, bridges " << bridges;
      EXPECT_TRUE(saved(many) == ref) << threads << " threads, bridges " << bridges;
      EXPECT_EQ(one.walls[3].force.z, many.walls[3].force.z);
      EXPECT_EQ(one.clumps.f[0].x, many.clumps.f[0].x);
    }
  }
  Simulation a = make_gas(5, 0.2);
  Simulation b = make_gas(5, 0.2);
  b.settings.threads = 2;
  a.run(1000);
  b.run(1000);
  EXPECT_TRUE(same_state(a, b));
  Simulation c = make_gas(6, 0.2);
  c.settings.threads = 2;
  c.run(1000);
  EXPECT_FALSE(same_state(a, c));
}

TEST(Determinism, CheckpointAndRestartContinueIdentically) {
  Simulation a = make_gas(9, 0.2);
  a.run(1500);
  std::stringstream buf;
  a.save(buf);
  a.run(1500);
  Simulation b(full_law(), {frictional()}, Domain{}, Settings{});
  b.load(buf);
  EXPECT_EQ(b.steps(), 1500);
  b.run(1500);
  EXPECT_TRUE(same_state(a, b));
  EXPECT_EQ(a.time(), b.time());
}

// A checkpoint is a function of the state alone: settings and domain whose padding bytes differ
// (made in buffers filled with 0x00 and 0xff) give the same file, byte for byte.
TEST(Determinism, CheckpointBytesDoNotDependOnPadding) {
  auto saved = [](unsigned char fill) {
    alignas(Settings) unsigned char sb[sizeof(Settings)];
    alignas(Domain) unsigned char db[sizeof(Domain)];
    std::memset(sb, fill, sizeof sb);
    std::memset(db, fill, sizeof db);
    Settings* set = new (sb) Settings;
    Domain* dom = new (db) Domain;
    set->dt = 1e-7;
    set->local_damping = 0.2;
    dom->hi = {1e-2, 1e-2, 1e-2};
    dom->periodic = {true, false, true};
    Simulation sim(full_law(), {frictional()}, *dom, *set);
    sim.particles.add({5e-3, 5e-3, 5e-3}, 1e-3, 0, 2650.0);
    sim.initialise();
    std::ostringstream out;
    sim.save(out);
    return out.str();
  };
  EXPECT_EQ(saved(0x00), saved(0xff));
}

// What the checksum cannot catch: content aspi-dem never writes (arrays of different lengths,
// an index outside its table, a state that is not finite) is refused before anything indexes
// it. Each is made by saving a simulation whose arrays were changed by hand.
TEST(Determinism, CheckpointOfAnInconsistentSpecimenIsRefused) {
  const std::vector<std::function<void(Simulation&)>> damage = {
      [](Simulation& s) { s.particles.material.pop_back(); },
      [](Simulation& s) { s.particles.material[3] = 7; },
      [](Simulation& s) { s.particles.x[2].y = std::nan(""); },
      [](Simulation& s) { s.particles.clump[4] = 2; }};
  for (std::size_t k = 0; k < damage.size(); ++k) {
    Simulation a = make_gas(9, 0.2);
    a.run(10);
    damage[k](a);
    std::stringstream buf;
    a.save(buf);
    Simulation b(full_law(), {frictional()}, Domain{}, Settings{});
    try {
      b.load(buf);
      ADD_FAILURE() << "damage " << k << " was loaded";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("inconsistent content"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace aspi::dem
