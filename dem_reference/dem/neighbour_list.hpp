// Verlet pair list from a multi-level cell list (one grid per radius class) with contact history.
#pragma once

#include <functional>
#include <vector>

#include "dem/domain.hpp"
#include "dem/particles.hpp"

namespace aspi::dem {

/// Candidate pairs (i < j) within r_i + r_j + range + skin, sorted by (i, j). Positions are
/// wrapped only at a rebuild, so each pair's periodic image shift stays valid until the next.
struct PairList {
  std::vector<int> i;           ///< first sphere
  std::vector<int> j;           ///< second sphere (j > i)
  std::vector<Vec3> shift;      ///< [m] add to x_j to get the image nearest to x_i
  std::vector<double> history;  ///< flat per-pair contact history, `stride` values per pair
  int stride = 0;

  // per-particle gather table (fixed order), rebuilt with the list: entries of particle p are
  // gather[first[p] .. first[p+1]), each 2k (p is i of pair k) or 2k+1 (p is j)
  std::vector<int> first;
  std::vector<int> gather;

  std::vector<Vec3> x_build;  ///< [m] positions at the last build (skin criterion)
  double skin = 0.0;          ///< [m]
  long builds = 0;

  std::size_t size() const { return i.size(); }
};  // struct PairList

/// Which pairs may interact at all (e.g. not two members of one clump).
using PairFilter = std::function<bool(int, int)>;
/// [m] extra interaction range of a pair beyond touching (capillary rupture distance).
using PairRange = std::function<double(int, int)>;

/// Rebuilds `list` for the current positions, carrying the history of pairs present before and
/// after (a sorted merge, so the result does not depend on threads). `max_range` [m] bounds
/// range(i, j). Throws std::runtime_error when a periodic length is below twice the cut-off.
void build_pair_list(PairList& list, const Particles& p, const Domain& domain, double skin,
                     double max_range, const PairFilter& filter, const PairRange& range);

/// True when a sphere moved more than skin/2 since the last build (or none was made).
bool pair_list_stale(const PairList& list, const Particles& p);

}  // namespace aspi::dem
