// Multi-level cell-list construction of the Verlet pair list with periodic images and history.
#include "dem/neighbour_list.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace aspi::dem {

namespace {

constexpr int kMaxLevels = 12;  // radius classes r_max / 2^l; anything smaller joins the last

/// One level of the grid: the spheres of one radius class binned in cells sized to the class.
struct Level {
  double r_max = 0.0;  // [m] largest radius in the class
  Vec3 lo;             // [m] grid origin
  int nc[3] = {1, 1, 1};
  double inv_cell[3] = {0.0, 0.0, 0.0};  // [1/m]
  std::vector<int> cell_start;           // counting-sort offsets (n_cells + 1)
  std::vector<int> cell_items;           // sphere indices, increasing inside a cell
  std::vector<int> members;              // sphere indices of the class, increasing
};                                       // struct Level

/// Distinct cells along one axis of n cells covering [c0, c1] (c0 <= c1, unclamped indices);
/// returns their count. Periodic: indices wrap, at most n distinct.
int axis_cells(int c0, int c1, int n, bool periodic, int* out) {
  int count = 0;
  if (periodic) {
    if (c1 - c0 + 1 >= n) {
      for (int k = 0; k < n; ++k) out[count++] = k;
      return count;
    }
    for (int q = c0; q <= c1; ++q) out[count++] = ((q % n) + n) % n;
    return count;
  }
  c0 = std::max(c0, 0);
  c1 = std::min(c1, n - 1);
  for (int q = c0; q <= c1; ++q) out[count++] = q;
  return count;
}

/// Cell coordinate u (in cells from the grid origin) as an index, held in [-n, 2n) before the
/// conversion: a flat class (all spheres in one plane) has a huge 1 / cell size along its
/// normal. Wrapping and clamping treat -n and 2n - 1 like any index beyond the grid.
int cell_index(double u, int n) {
  if (!(u >= -n)) return -n;
  if (!(u < 2.0 * n)) return 2 * n - 1;
  return static_cast<int>(std::floor(u));
}

struct Candidate {
  int i, j;
  Vec3 s;
};  // struct Candidate

}  // namespace

void build_pair_list(PairList& list, const Particles& p, const Domain& domain, double skin,
                     double max_range, const PairFilter& filter, const PairRange& range) {
  const int n = static_cast<int>(p.size());
  double r_max = 0.0;
  for (int a = 0; a < n; ++a) r_max = std::max(r_max, p.r[a]);
  const double cutoff = 2.0 * r_max + max_range + skin;  // [m] largest pair reach
  for (int k = 0; k < 3; ++k)
    if (domain.periodic[k] && domain.length(k) < 2.0 * cutoff)
      throw std::runtime_error("periodic length along axis " + std::to_string(k) +
                               " is below twice the neighbour cut-off");

  // Radius classes (r_max / 2^(l+1), r_max / 2^l]: a polydisperse sample (the pull-out's zones)
  // gets cells sized to each class instead of all to the largest sphere.
  std::vector<int> level_of(n);
  std::vector<Level> levels(kMaxLevels);
  int n_levels = 0;
  for (int a = 0; a < n; ++a) {
    int l = 0;
    double top = 0.5 * r_max;
    while (l + 1 < kMaxLevels && p.r[a] <= top) {
      ++l;
      top *= 0.5;
    }
    level_of[a] = l;
    levels[l].members.push_back(a);
    levels[l].r_max = std::max(levels[l].r_max, p.r[a]);
    n_levels = std::max(n_levels, l + 1);
  }
  levels.resize(n_levels);

  std::vector<Vec3> xw(n);  // [m] positions brought into the box on periodic axes (binning)
  for (int a = 0; a < n; ++a) xw[a] = p.x[a] + domain.wrap_shift(p.x[a]);

  std::vector<int> cell_of(n);
  for (Level& L : levels) {
    if (L.members.empty()) continue;
    const double cell = 2.0 * L.r_max + max_range + skin;  // [m] same-class reach
    Vec3 lo = domain.lo;
    Vec3 hi = domain.hi;
    for (int k = 0; k < 3; ++k) {
      if (domain.periodic[k]) continue;
      lo[k] = 1e300;
      hi[k] = -1e300;
      for (int a : L.members) {
        lo[k] = std::min(lo[k], xw[a][k]);
        hi[k] = std::max(hi[k], xw[a][k]);
      }
    }
    // Cells at least the class's reach (so one ring of cells holds every same-class partner);
    // a sparse class gets larger cells so that the grid holds about 8 cells per sphere at most.
    double c = cell;
    const double cap = 8.0 * static_cast<double>(L.members.size()) + 64.0;
    for (;;) {
      double cells = 1.0;
      for (int k = 0; k < 3; ++k) {
        const double len = std::max(hi[k] - lo[k], 1e-300);
        L.nc[k] = std::max(1, std::min(1 << 10, static_cast<int>(std::floor(len / c))));
        cells *= L.nc[k];
      }
      if (cells <= cap) break;
      c *= 1.25;
    }
    for (int k = 0; k < 3; ++k) L.inv_cell[k] = L.nc[k] / std::max(hi[k] - lo[k], 1e-300);
    L.lo = lo;
    const int n_cells = L.nc[0] * L.nc[1] * L.nc[2];
    for (int a : L.members) {
      int ci[3];
      for (int k = 0; k < 3; ++k)
        ci[k] = std::clamp(static_cast<int>((xw[a][k] - lo[k]) * L.inv_cell[k]), 0, L.nc[k] - 1);
      cell_of[a] = (ci[2] * L.nc[1] + ci[1]) * L.nc[0] + ci[0];
    }
    L.cell_start.assign(n_cells + 1, 0);
    for (int a : L.members) ++L.cell_start[cell_of[a] + 1];
    for (int q = 0; q < n_cells; ++q) L.cell_start[q + 1] += L.cell_start[q];
    L.cell_items.resize(L.members.size());
    std::vector<int> fill(L.cell_start.begin(), L.cell_start.end() - 1);
    for (int a : L.members) L.cell_items[fill[cell_of[a]]++] = a;  // increasing inside a cell
  }

  // Each pair is looked for once: from the sphere of the coarser class, or within one class
  // from the lower index. The pair is (i, j) = (min, max) with the separation, image shift,
  // filter and range evaluated in that order, exactly as a single-grid search would.
  std::vector<Candidate> cand;
  cand.reserve(static_cast<std::size_t>(n) * 8);
  std::vector<int> cx(1 << 10), cy(1 << 10), cz(1 << 10);
  for (int la = 0; la < n_levels; ++la) {
    for (int a : levels[la].members) {
      const Vec3& xa = xw[a];
      for (int lb = la; lb < n_levels; ++lb) {
        const Level& L = levels[lb];
        if (L.members.empty()) continue;
        // [m] reach into class lb, a hair wider against rounding at the cell boundaries
        const double h = (p.r[a] + L.r_max + max_range + skin) * (1.0 + 1e-9);
        int c0[3], c1[3];
        bool outside = false;
        for (int k = 0; k < 3; ++k) {
          c0[k] = cell_index((xa[k] - h - L.lo[k]) * L.inv_cell[k], L.nc[k]);
          c1[k] = cell_index((xa[k] + h - L.lo[k]) * L.inv_cell[k], L.nc[k]);
          if (!domain.periodic[k] && (c1[k] < 0 || c0[k] >= L.nc[k])) outside = true;
        }
        if (outside) continue;
        const int kx = axis_cells(c0[0], c1[0], L.nc[0], domain.periodic[0], cx.data());
        const int ky = axis_cells(c0[1], c1[1], L.nc[1], domain.periodic[1], cy.data());
        const int kz = axis_cells(c0[2], c1[2], L.nc[2], domain.periodic[2], cz.data());
        for (int iz = 0; iz < kz; ++iz)
          for (int iy = 0; iy < ky; ++iy) {
            const int row = (cz[iz] * L.nc[1] + cy[iy]) * L.nc[0];
            for (int ix = 0; ix < kx; ++ix) {
              const int c = row + cx[ix];
              for (int q = L.cell_start[c]; q < L.cell_start[c + 1]; ++q) {
                const int b = L.cell_items[q];
                if (lb == la && b <= a) continue;
                const int i = std::min(a, b);
                const int j = std::max(a, b);
                const Vec3 d = p.x[j] - p.x[i];
                const Vec3 s = domain.image_shift(d);
                const double d2 = norm2(d + s);
                const double bound = p.r[i] + p.r[j] + max_range + skin;
                if (!(d2 < bound * bound) || !filter(i, j)) continue;
                const double reach = p.r[i] + p.r[j] + range(i, j) + skin;
                if (d2 < reach * reach) cand.push_back({i, j, s});
              }
            }
          }
      }
    }
  }

  // Canonical order (i, j): counting sort by i, then each i's run by j.
  PairList next;
  next.stride = list.stride;
  next.skin = skin;
  next.builds = list.builds + 1;
  const std::size_t np = cand.size();
  {
    std::vector<std::size_t> start(n + 1, 0);
    for (const Candidate& c : cand) ++start[c.i + 1];
    for (int a = 0; a < n; ++a) start[a + 1] += start[a];
    std::vector<Candidate> sorted(np);
    std::vector<std::size_t> fill(start.begin(), start.end() - 1);
    for (const Candidate& c : cand) sorted[fill[c.i]++] = c;
    for (int a = 0; a < n; ++a)
      std::sort(sorted.begin() + start[a], sorted.begin() + start[a + 1],
                [](const Candidate& u, const Candidate& v) { return u.j < v.j; });
    next.i.resize(np);
    next.j.resize(np);
    next.shift.resize(np);
    for (std::size_t k = 0; k < np; ++k) {
      next.i[k] = sorted[k].i;
      next.j[k] = sorted[k].j;
      next.shift[k] = sorted[k].s;
    }
  }

  // Carry the history of surviving pairs (both lists sorted by (i, j)).
  const int st = next.stride;
  next.history.assign(np * st, 0.0);
  std::size_t o = 0;
  for (std::size_t k = 0; k < np && o < list.size(); ++k) {
    while (o < list.size() &&
           (list.i[o] < next.i[k] || (list.i[o] == next.i[k] && list.j[o] < next.j[k])))
      ++o;
    if (o < list.size() && list.i[o] == next.i[k] && list.j[o] == next.j[k])
      std::copy_n(list.history.begin() + o * st, st, next.history.begin() + k * st);
  }

  next.first.assign(n + 1, 0);
  for (std::size_t k = 0; k < np; ++k) {
    ++next.first[next.i[k] + 1];
    ++next.first[next.j[k] + 1];
  }
  for (int a = 0; a < n; ++a) next.first[a + 1] += next.first[a];
  next.gather.assign(2 * np, 0);
  {
    std::vector<int> fill(next.first.begin(), next.first.end() - 1);
    for (std::size_t k = 0; k < np; ++k) {
      next.gather[fill[next.i[k]]++] = static_cast<int>(2 * k);
      next.gather[fill[next.j[k]]++] = static_cast<int>(2 * k + 1);
    }
  }
  next.x_build = p.x;
  list = std::move(next);
}

bool pair_list_stale(const PairList& list, const Particles& p) {
  if (list.x_build.size() != p.size()) return true;
  const double limit2 = 0.25 * list.skin * list.skin;
  for (std::size_t a = 0; a < p.size(); ++a)
    if (norm2(p.x[a] - list.x_build[a]) > limit2) return true;
  return false;
}

}  // namespace aspi::dem
