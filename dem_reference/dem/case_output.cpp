// Particle snapshots of aspi-dem runs through aspi::io's VTU writer.
#include "dem/case_output.hpp"

#include <array>
#include <cstdio>
#include <vector>

#include "io/vtu_writer.hpp"

namespace aspi::dem {

std::string snapshot_name(long step) {
  char name[64];
  std::snprintf(name, sizeof name, "snapshots/particles_%09ld.vtu", step);
  return name;
}

std::string particles_vtu(const Simulation& sim) {
  const Particles& P = sim.particles;
  std::vector<std::array<double, 3>> points;
  points.reserve(P.size());
  for (const Vec3& x : P.x) points.push_back({x.x, x.y, x.z});
  io::VtuArray radius{"radius", 1, std::vector<double>(P.r.begin(), P.r.end())};
  io::VtuArray velocity{"velocity", 3, {}};
  velocity.values.reserve(3 * P.size());
  for (const Vec3& v : P.v) velocity.values.insert(velocity.values.end(), {v.x, v.y, v.z});
  io::VtuArray clump{"clump", 1, std::vector<double>(P.clump.begin(), P.clump.end())};
  return io::vtu_points(points, {radius, velocity, clump}, "velocity");
}

}  // namespace aspi::dem
