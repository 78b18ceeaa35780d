// DEM contact forces of one step: narrow phase, pair contacts, sphere-wall contacts, clump sums.
#include <algorithm>
#include <cmath>

#include "dem/contact_kernel.hpp"
#include "dem/simulation.hpp"

namespace aspi::dem {

void Simulation::compute_forces() {
  with_kernel(*law_, [&](auto kernel) { contact_forces<decltype(kernel)>(); });
}

// The spheres are cut into slices (one on one thread, 8 per thread otherwise, dealt to the
// threads as they come free), each with the pairs whose first sphere is in it (the pair list is
// sorted by (i, j), so those are one run of pairs). A pair whose second sphere lies in a later
// slice ("cross") is evaluated first, its force kept; then every slice sums its own spheres:
// gravity, the kept cross forces of earlier slices' pairs (in pair order), then its own pairs
// in pair order, each force added to both spheres as soon as it is known (a cross pair's kept
// force to its first sphere only), then its spheres' walls in wall order. So every sphere sums
// gravity, its pairs by increasing pair index, then walls in wall order, however the spheres
// are sliced and whichever thread takes a slice: results are bitwise the same on any number of
// threads. Within a slice a branch-free narrow phase first splits its pairs into those within
// reach of this step and the others (whose history is only reset), so that the contact law runs
// without an unpredictable branch on touching. The walls visit their candidate spheres only.
void Simulation::partition(int n_slices) {
  const int n = static_cast<int>(particles.size());
  const std::size_t np = pairs_.size();
  slices_.assign(static_cast<std::size_t>(n_slices), Slice{});
  // Sphere boundaries at about equal pair counts (pairs sorted by i); without pairs, by spheres.
  std::vector<int> bound(n_slices + 1, 0);
  bound[n_slices] = n;
  for (int t = 1; t < n_slices; ++t) {
    if (np == 0) {
      bound[t] = static_cast<int>(static_cast<long>(n) * t / n_slices);
    } else {
      bound[t] = pairs_.i[np * static_cast<std::size_t>(t) / n_slices];
    }
    bound[t] = std::max(bound[t], bound[t - 1]);
  }
  cross_k_.clear();
  std::vector<int> slice_of(n);
  std::size_t k = 0;
  for (int t = 0; t < n_slices; ++t) {
    Slice& sl = slices_[t];
    sl.lo = bound[t];
    sl.hi = bound[t + 1];
    for (int a = sl.lo; a < sl.hi; ++a) slice_of[a] = t;
    sl.k0 = k;
    while (k < np && pairs_.i[k] < sl.hi) ++k;
    sl.k1 = k;
    sl.c0 = cross_k_.size();
    for (std::size_t q = sl.k0; q < sl.k1; ++q)
      if (pairs_.j[q] >= sl.hi) cross_k_.push_back(static_cast<int>(q));
    sl.c1 = cross_k_.size();
    sl.active.resize(sl.k1 - sl.k0);
    sl.dead.resize(sl.k1 - sl.k0);
  }
  for (std::size_t c = 0; c < cross_k_.size(); ++c)
    slices_[slice_of[pairs_.j[cross_k_[c]]]].incoming.push_back(static_cast<int>(c));
  cross_live_.resize(cross_k_.size());
  cross_ti_.resize(cross_k_.size());
  cross_tj_.resize(cross_k_.size());
}

template <class Kernel>
void Simulation::contact_forces() {
  Particles& P = particles;
  const int n = static_cast<int>(P.size());
  const std::size_t np = pairs_.size();
  constexpr int st = Kernel::stride;  // == pairs_.stride (checked in initialise)
  const int nm = static_cast<int>(materials.size());
  const double dt = settings.dt;
  constexpr bool cap = Kernel::capillary;
  const bool track = settings.track_energy;
  const int threads = settings.threads;
  const ContactLaw& law = *law_;
  pair_f_.resize(np);
  pair_touch_.resize(np);
  if (cap) {
    pair_cap_.resize(np);
  } else {
    pair_cap_.clear();
  }
  if (track) pair_diss_.assign(np, 0.0);
  if (n_contacts_.size() != static_cast<std::size_t>(n)) n_contacts_.assign(n, 0);
  const int n_slices = threads == 1 ? 1 : 8 * threads;
  if (slices_.size() != static_cast<std::size_t>(n_slices)) partition(n_slices);

  // Raw pointers, held in locals: the byte-wide touch flags may alias anything, so that through
  // the containers every store to them would reload every array's address.
  const Vec3* const x = P.x.data();
  const Vec3* const v = P.v.data();
  const Vec3* const omega = P.w.data();
  const double* const r = P.r.data();
  const int* const mat = P.material.data();
  const int* const pi = pairs_.i.data();
  const int* const pj = pairs_.j.data();
  const Vec3* const shift = pairs_.shift.data();
  double* const history = pairs_.history.data();
  unsigned char* const touch = pair_touch_.data();
  double* const cap_f = cap ? pair_cap_.data() : nullptr;
  const PairConstants* const mix_pp = mix_.data();
  Vec3* const fp = pair_f_.data();

  auto inv_mass = [&](int a) {
    if (P.motion[a] == Motion::prescribed) return 0.0;
    if (P.motion[a] == Motion::member && clumps.motion[P.clump[a]] == Motion::prescribed)
      return 0.0;
    return 1.0 / P.m[a];
  };

  // One pair: false when it exerts nothing (its history is then reset). After the narrow phase
  // the reach tests below are only met within rounding.
  // Forced inline: as a call it costs 8 % more instructions per step (the captures reloaded).
  // clang-format off
  auto pair = [&](std::size_t k, int a, int b, Vec3& fk, Vec3& ti, Vec3& tj)
      __attribute__((always_inline)) -> bool {
    // clang-format on
    double* h = history + k * st;
    const Vec3 d = x[b] + shift[k] - x[a];
    const double dist2 = norm2(d);
    const double r_sum = r[a] + r[b];
    touch[k] = 0;
    if constexpr (cap) {
      cap_f[k] = 0.0;
      // The exact (costly) range only for gaps inside the largest one.
      const double outer = r_sum + max_range_;
      bool out = dist2 >= outer * outer;
      if (!out && dist2 >= r_sum * r_sum) {
        const double gamma_t = mix_pp[mat[a] * nm + mat[b]].gamma_t;
        const double reach = r_sum + law.interaction_range(r[a], r[b], gamma_t);
        out = dist2 >= reach * reach;
      }
      if (out) {
        std::fill_n(h, st, 0.0);
        return false;
      }
    } else if (dist2 >= r_sum * r_sum) {
      std::fill_n(h, st, 0.0);
      return false;
    }
    const double dist = std::sqrt(dist2);
    ContactGeometry g;
    g.n = d * (1.0 / dist);
    g.delta = r_sum - dist;
    g.r_a = r[a];
    g.r_b = r[b];
    g.dt = dt;
    const Vec3 arm_a = (r[a] - 0.5 * g.delta) * g.n;
    const Vec3 arm_b = -(r[b] - 0.5 * g.delta) * g.n;
    const Vec3 v_rel = (v[a] + cross(omega[a], arm_a)) - (v[b] + cross(omega[b], arm_b));
    g.v_n = dot(v_rel, g.n);
    g.v_t = v_rel - g.v_n * g.n;
    if constexpr (Kernel::rolling) {
      const Vec3 w_rel = omega[a] - omega[b];
      g.w_roll = w_rel - dot(w_rel, g.n) * g.n;
    }
    if constexpr (Kernel::dashpot) {
      const double im = inv_mass(a) + inv_mass(b);
      g.m_eff = im > 0.0 ? 1.0 / im : P.m[a];
    }
    const PairParams pp = pair_params(mix_pp[mat[a] * nm + mat[b]], g.r_a, g.r_b);
    ContactResult res;
    if (!Kernel::evaluate(law, g, pp, h, res)) {
      std::fill_n(h, st, 0.0);
      return false;
    }
    touch[k] = g.delta > 0.0 ? 1 : 0;
    if constexpr (cap) cap_f[k] = res.f_cap;
    fk = (res.f_cap - res.f_n) * g.n + res.f_t;
    ti = cross(arm_a, res.f_t) + res.m_roll;
    tj = cross(arm_b, -res.f_t) - res.m_roll;
    if (track) pair_diss_[k] = res.dissipated;
    return true;
  };

  // Narrow phase only without bridges: with them most pairs are within the largest capillary
  // range, and every pair goes to the law, which tests its own range.
  constexpr bool narrow = !cap;
  Vec3* const f = P.f.data();
  Vec3* const t = P.t.data();
  int* const nc = n_contacts_.data();

  const int nw = static_cast<int>(walls.size());
  if (track) wall_diss_.assign(static_cast<std::size_t>(n) * nw, 0.0);
  wall_live_.resize(wall_list_.spheres.size());

  const int n_cross_all = static_cast<int>(cross_k_.size());
#pragma omp parallel num_threads(threads) if (threads > 1)
  {
    // Cross pairs first: their second sphere is summed by a later slice.
#pragma omp for schedule(dynamic, 256)
    for (int c = 0; c < n_cross_all; ++c) {
      const std::size_t k = cross_k_[c];
      Vec3 fk, ti, tj;
      const bool live = pair(k, pi[k], pj[k], fk, ti, tj);
      cross_live_[c] = live ? 1 : 0;
      if (live) {
        fp[k] = fk;
        cross_ti_[c] = ti;
        cross_tj_[c] = tj;
      }
    }
#pragma omp for schedule(dynamic, 1)
    for (int si = 0; si < n_slices; ++si) {
      Slice& sl = slices_[si];
      const int lo = sl.lo;
      const int hi = sl.hi;
      for (int a = lo; a < hi; ++a) {
        f[a] = P.motion[a] == Motion::free ? P.m[a] * settings.gravity : Vec3{};
        t[a] = {};
        nc[a] = 0;
      }
      // Earlier slices' cross pairs onto my spheres, in pair order (they precede all of mine).
      for (const int c : sl.incoming) {
        if (!cross_live_[c]) continue;
        const std::size_t k = cross_k_[c];
        const int b = pj[k];
        f[b] -= fp[k];
        t[b] += cross_tj_[c];
        nc[b] += touch[k];
      }
      // Narrow phase over my own pairs (cross pairs excluded: already evaluated).
      std::size_t n_active = 0;
      int* const act = sl.active.data();
      if (narrow) {
        std::size_t n_dead = 0;
        int* const dead = sl.dead.data();
        for (std::size_t k = sl.k0; k < sl.k1; ++k) {
          const int a = pi[k];
          const int b = pj[k];
          const Vec3 d = x[b] + shift[k] - x[a];
          const double r_sum = r[a] + r[b];  // [m]
          const bool own = b < hi;
          const bool live = own & (norm2(d) < r_sum * r_sum);
          act[n_active] = static_cast<int>(k);
          dead[n_dead] = static_cast<int>(k);
          n_active += live ? 1 : 0;
          n_dead += (own & !live) ? 1 : 0;
        }
        for (std::size_t m = 0; m < n_dead; ++m) {
          const std::size_t k = static_cast<std::size_t>(dead[m]);
          touch[k] = 0;
          std::fill_n(history + k * st, st, 0.0);
        }
      } else {
        for (std::size_t k = sl.k0; k < sl.k1; ++k) {
          act[n_active] = static_cast<int>(k);
          n_active += pj[k] < hi ? 1 : 0;
        }
      }
      // My pairs in pair order, the kept cross forces merged in at their place.
      std::size_t c = sl.c0;
      auto add_cross_before = [&](std::size_t k_end) {
        for (; c < sl.c1 && static_cast<std::size_t>(cross_k_[c]) < k_end; ++c) {
          if (!cross_live_[c]) continue;
          const std::size_t k = cross_k_[c];
          const int a = pi[k];
          f[a] += fp[k];
          t[a] += cross_ti_[c];
          nc[a] += touch[k];
        }
      };
      for (std::size_t m = 0; m < n_active; ++m) {
        const std::size_t k = act[m];
        if (c < sl.c1) add_cross_before(k);
        const int a = pi[k];
        const int b = pj[k];
        Vec3 fk, ti, tj;
        if (!pair(k, a, b, fk, ti, tj)) continue;
        fp[k] = fk;
        f[a] += fk;
        t[a] += ti;
        f[b] -= fk;
        t[b] += tj;
        nc[a] += touch[k];
        nc[b] += touch[k];
      }
      add_cross_before(sl.k1);

      // Sphere-wall contacts of my spheres among each wall's candidates (in wall order, so a
      // sphere adds its walls in wall order), one slice of history per (sphere, wall); the other
      // slices stay reset.
      long touching_walls = 0;
      for (int wi = 0; wi < nw; ++wi) {
        const Wall& w = walls[wi];
        const int* const c0 = std::lower_bound(wall_list_.begin(wi), wall_list_.end(wi), lo);
        const int* const c1 = std::lower_bound(c0, wall_list_.end(wi), hi);
        const PairConstants* mix_w = mix_wall_.data() + w.material;  // [material * nm]
        for (const int* q = c0; q != c1; ++q) {
          const int a = *q;
          const std::size_t slot = static_cast<std::size_t>(a) * nw + wi;
          unsigned char& live = wall_live_[q - wall_list_.spheres.data()];
          live = 0;
          double* h = wall_history_.data() + slot * st;
          wall_f_[slot] = {};
          const double dist = w.distance(x[a]);  // [m] centre to plane
          const double delta = r[a] - dist;
          const PairConstants& pc = mix_w[mat[a] * nm];
          const double range = cap ? 0.5 * law.interaction_range(r[a], r[a], pc.gamma_t) : 0.0;
          if (delta <= -range) {
            std::fill_n(h, st, 0.0);
            continue;
          }
          ContactGeometry g;
          g.n = -1.0 * w.n;
          g.delta = delta;
          g.r_a = g.r_b = r[a];
          g.dt = dt;
          g.wall = true;
          const Vec3 arm = dist * g.n;
          const Vec3 v_rel = v[a] + cross(omega[a], arm) - w.velocity;
          g.v_n = dot(v_rel, g.n);
          g.v_t = v_rel - g.v_n * g.n;
          g.w_roll = omega[a] - dot(omega[a], g.n) * g.n;
          g.m_eff = P.m[a];
          const PairParams pp = pair_params(pc, g.r_a, g.r_b);
          ContactResult res;
          if (!Kernel::evaluate(law, g, pp, h, res)) {
            std::fill_n(h, st, 0.0);
            continue;
          }
          const Vec3 fw = (res.f_cap - res.f_n) * g.n + res.f_t;
          f[a] += fw;
          t[a] += cross(arm, res.f_t) + res.m_roll;
          wall_f_[slot] = fw;
          live = 1;
          if (track) wall_diss_[slot] = res.dissipated;
          nc[a] += g.delta > 0.0 ? 1 : 0;
          touching_walls += (fw.x != 0.0 || fw.y != 0.0 || fw.z != 0.0) ? 1 : 0;
        }
      }
      sl.touching_walls = touching_walls;
      long touching = 0;
      long bridges = 0;
      for (std::size_t k = sl.k0; k < sl.k1; ++k) touching += touch[k];
      if (cap)
        for (std::size_t k = sl.k0; k < sl.k1; ++k) bridges += cap_f[k] > 0.0 ? 1 : 0;
      sl.touching = touching;
      sl.bridges = bridges;
    }
  }

  // Walls: the sums over each wall's candidates, in sphere order (the others exert nothing).
  long touching_walls = 0;
  for (const Slice& sl : slices_) touching_walls += sl.touching_walls;
  for (int wi = 0; wi < nw; ++wi) {
    Wall& w = walls[wi];
    Vec3 fsum;  // [N] on the wall
    for (const int* q = wall_list_.begin(wi); q != wall_list_.end(wi); ++q) {
      if (!wall_live_[q - wall_list_.spheres.data()]) continue;
      fsum -= wall_f_[static_cast<std::size_t>(*q) * nw + wi];
    }
    w.force = fsum;
    w.sigma = -dot(fsum, w.n) / w.area;
  }

  long touching_pairs = 0;
  long live_bridges = 0;
  for (const Slice& sl : slices_) {
    touching_pairs += sl.touching;
    live_bridges += sl.bridges;
  }
  contacts_ = touching_pairs + touching_walls;
  bridges_ = live_bridges;
  if (track) {
    double diss = 0.0;
    for (std::size_t k = 0; k < np; ++k) diss += pair_diss_[k];
    for (double dw : wall_diss_) diss += dw;
    ledger_.dissipated_contact += diss;
  }

  // Clump bodies: sum the members' forces and torques about the centre of mass.
  for (std::size_t c = 0; c < clumps.size(); ++c) {
    Vec3 fc = clumps.motion[c] == Motion::free ? clumps.m[c] * settings.gravity : Vec3{};
    Vec3 tc;
    for (int k = clumps.member_first[c]; k < clumps.member_first[c + 1]; ++k) {
      const int s = clumps.members[k];
      fc += P.f[s];
      tc += cross(P.x[s] - clumps.x[c], P.f[s]) + P.t[s];
    }
    clumps.f[c] = fc;
    clumps.t[c] = tc;
  }
}

}  // namespace aspi::dem
