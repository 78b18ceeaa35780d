// Per-wall candidate spheres for the sphere-wall contact loop, and their staleness criterion.
#include "dem/wall_list.hpp"

#include <cmath>

namespace aspi::dem {

void build_wall_list(WallList& list, const Particles& p, const std::vector<Wall>& walls,
                     double skin, const WallRange& range) {
  const int n = static_cast<int>(p.size());
  const int nw = static_cast<int>(walls.size());
  list.first.assign(nw + 1, 0);
  list.spheres.clear();
  list.offset_build.resize(nw);
  list.normal_build.resize(nw);
  list.skin = skin;
  ++list.builds;
  for (int w = 0; w < nw; ++w) {
    const Wall& wall = walls[w];
    for (int a = 0; a < n; ++a) {
      if (!wall.acts_on_members && p.motion[a] == Motion::member) continue;
      const double dist = wall.distance(p.x[a]);  // [m]
      if (dist < p.r[a] + range(a, w) + 2.0 * skin) list.spheres.push_back(a);
    }
    list.first[w + 1] = static_cast<int>(list.spheres.size());
    list.offset_build[w] = wall.offset();
    list.normal_build[w] = wall.n;
  }
}

bool wall_list_stale(const WallList& list, const std::vector<Wall>& walls) {
  if (list.offset_build.size() != walls.size() || list.first.size() != walls.size() + 1)
    return true;
  for (std::size_t w = 0; w < walls.size(); ++w) {
    const Vec3& n0 = list.normal_build[w];
    const Vec3& n = walls[w].n;
    if (n.x != n0.x || n.y != n0.y || n.z != n0.z) return true;  // turned: rebuild
    if (std::fabs(walls[w].offset() - list.offset_build[w]) > 0.5 * list.skin) return true;
  }
  return false;
}

}  // namespace aspi::dem
