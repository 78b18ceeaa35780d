// Candidate spheres of each plane wall (within reach plus a margin), kept until a wall moves.
#pragma once

#include <functional>
#include <vector>

#include "dem/particles.hpp"
#include "dem/wall.hpp"

namespace aspi::dem {

/// Spheres that may touch each wall. A sphere is a candidate of wall w when its centre-to-plane
/// distance is below r + range + 2 skin: until the next pair-list rebuild a sphere moves at most
/// skin from where it was at this build (it stays within skin/2 of the pair list's build
/// positions, and was within skin/2 of them at this build), the wall at most skin/2 along its
/// normal before this list is stale, and half a skin is spare for rounding; so a non-candidate
/// cannot come within reach of its wall while the list lives.
struct WallList {
  std::vector<int> first;    ///< CSR: candidates of wall w are spheres[first[w] .. first[w+1])
  std::vector<int> spheres;  ///< sphere indices, increasing within a wall
  std::vector<double> offset_build;  ///< [m] wall offsets (Wall::offset) at the build
  std::vector<Vec3> normal_build;    ///< wall normals at the build
  double skin = 0.0;                 ///< [m] Verlet skin of the build
  long builds = 0;

  /// Candidates of wall w.
  const int* begin(int w) const { return spheres.data() + first[w]; }
  const int* end(int w) const { return spheres.data() + first[w + 1]; }
};  // struct WallList

/// [m] extra interaction range of sphere a and wall w beyond touching (capillary rupture).
using WallRange = std::function<double(int, int)>;

/// Rebuilds `list` for the current positions of spheres and walls.
void build_wall_list(WallList& list, const Particles& p, const std::vector<Wall>& walls,
                     double skin, const WallRange& range);

/// True when a wall moved more than skin/2 along its normal since the build (or turned, or the
/// walls changed, or none was made). Motion within its plane does not matter.
bool wall_list_stale(const WallList& list, const std::vector<Wall>& walls);

}  // namespace aspi::dem
