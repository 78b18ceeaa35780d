// Benchmark workload for aspi-dem: radius-expanded periodic packing, compression, shear.
#include "dem/bench.hpp"

#include <chrono>
#include <cmath>
#include <ctime>
#include <stdexcept>

#include "dem/packing.hpp"

namespace aspi::dem {

BenchResult run_bench(const BenchOptions& opt) {
  if (opt.particles < 100) throw std::invalid_argument("bench: --particles must be >= 100");
  if (opt.physics != "linear" && opt.physics != "full")
    throw std::invalid_argument("bench: --physics must be linear or full");
  Material soil;
  soil.name = "soil";
  soil.friction_angle = 22.0 * M_PI / 180.0;
  soil.rolling_stiffness = 0.8;
  soil.rolling_strength = 0.8;
  soil.surface_tension = 0.073 * 4.0;  // scaled by f_s = 4
  Material wall = soil;
  wall.name = "wall";
  wall.friction_angle = M_PI / 2;  // 90 deg: the walls hold the sample
  ContactLawSpec law;
  if (opt.physics == "full") {
    law.rolling = "epp";
    law.capillary = "willett";
    law.options["bridge_volume"] = 1e-13;  // [m^3] about 0.1 % of a 1.5 mm grain
  }
  const double r_min = 0.5e-3;  // [m] 0.25-0.5 mm diameters scaled by f_s = 4
  const double r_max = 1.0e-3;
  const double r_mean = 0.5 * (r_min + r_max);
  const double v_grain = 4.0 / 3.0 * M_PI * r_mean * r_mean * r_mean * 1.17;  // <r^3> factor
  const double volume = opt.particles * v_grain / (1.0 - 0.40);  // [m^3] at porosity 0.40
  const double height_ratio = 1.0;                               // cube
  const double side = std::cbrt(volume / height_ratio);
  Domain dom{{0, 0, 0}, {side, side, side * height_ratio}, {true, true, false}};
  Settings set;
  set.local_damping = 0.2;
  set.threads = opt.threads;
  set.skin_ratio = opt.skin_ratio;
  Simulation sim(law, {soil, wall}, dom, set);
  place_on_lattice(sim, opt.particles, r_min, r_max, dom.lo, dom.hi, 0, 12345);
  Wall bottom = Wall::axis_plane(2, 1, 0.0);
  bottom.name = "bottom";
  bottom.material = 1;
  Wall top = Wall::axis_plane(2, -1, dom.hi.z);
  top.name = "top";
  top.material = 1;
  sim.walls = {bottom, top};
  sim.settings.dt = 1.0 * sim.critical_time_step();
  ExpansionOptions ex;
  ex.target_porosity = 0.37;
  ex.growth_per_step = 5e-4;
  ex.max_steps = 20000;
  expand_radii(sim, volume, ex);
  sim.settings.dt = sim.critical_time_step();

  // Compression under 100 kPa (servo), then constant-volume shear: the top wall moves in x.
  Wall& tw = sim.walls[1];
  tw.control = WallControl::servo;
  tw.sigma_0 = 100e3;
  // Stable servo: a step moves the wall by at most a tenth of the overlap that one wall contact
  // per (2 r)^2 of area would need to change the stress by the error.
  tw.gain = 0.1 * 4.0 * r_mean * r_mean / (soil.kn_over_r * r_mean * sim.settings.dt);
  tw.max_speed = 0.5;  // [m/s]
  sim.initialise();
  sim.run(2000);
  tw.control = WallControl::prescribed;
  tw.velocity = {0.05, 0.0, 0.0};  // [m/s] shear, height fixed
  sim.run(50);

  BenchResult res;
  res.particles = opt.particles;
  res.threads = opt.threads;
  res.steps = opt.steps;
  res.porosity = porosity(sim, volume);
  double contacts = 0.0;
  double pairs = 0.0;
  const long builds_0 = sim.pairs().builds;
  // CPU time too: on a shared machine it shows what the wall time hides (waiting for a core).
  const std::clock_t c0 = std::clock();
  const auto t0 = std::chrono::steady_clock::now();
  for (long s = 0; s < opt.steps; ++s) {
    sim.step();
    contacts += static_cast<double>(sim.contacts());
    pairs += static_cast<double>(sim.pairs().size());
  }
  const auto t1 = std::chrono::steady_clock::now();
  res.cpu_seconds = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  res.pairs_mean = pairs / std::max(1L, opt.steps);
  res.rebuilds = sim.pairs().builds - builds_0;
  res.seconds = std::chrono::duration<double>(t1 - t0).count();
  res.contacts_mean = contacts / std::max(1L, opt.steps);
  res.particle_steps_per_second = opt.particles * static_cast<double>(opt.steps) / res.seconds;
  return res;
}

}  // namespace aspi::dem
