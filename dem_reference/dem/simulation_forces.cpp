// DEM contact forces of one step: narrow phase, pair contacts, sphere-wall contacts, clump sums.
#include <algorithm>
#include <cmath>

#include "dem/contact_kernel.hpp"
#include "dem/simulation.hpp"

namespace aspi::dem {

void Simulation::compute_forces() {
  with_kernel(*law_, [&](auto kernel) { contact_forces<decltype(kernel)>(); });
}

// On one thread a narrow phase first splits the pairs into those within reach of this step and
// the others (whose history is only reset), so that the contact law runs without an
// unpredictable branch on touching; then each pair's force is added to both spheres as soon as
// it is known, in pair order. With threads every pair is evaluated in parallel (the narrow
// phase would be serial), its forces stored, and gathered per sphere in the same pair order.
// Either way a sphere sums gravity, then its pairs by increasing pair index, then walls in wall
// order; the walls visit their candidate spheres only (serially: a few per cent of the spheres).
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
  const bool scatter = threads == 1;
  const ContactLaw& law = *law_;
  pair_f_.resize(np);
  pair_touch_.resize(np);
  if (cap) {
    pair_cap_.resize(np);
  } else {
    pair_cap_.clear();
  }
  if (!scatter) {
    pair_ti_.resize(np);
    pair_tj_.resize(np);
  }
  if (track) pair_diss_.assign(np, 0.0);
  if (n_contacts_.size() != static_cast<std::size_t>(n)) n_contacts_.assign(n, 0);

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

  // Narrow phase (one thread, no bridges): a branch-free split of the pairs into those within
  // reach and the others, whose history is reset. (With bridges most pairs are within the
  // largest capillary range: every pair goes to the law, which tests its own range.)
  const bool narrow = scatter && !cap;
  std::size_t n_active = 0;
  if (narrow) {
    active_.resize(np);
    dead_.resize(np);
    std::size_t n_dead = 0;
    int* const act = active_.data();
    int* const dead = dead_.data();
    for (std::size_t k = 0; k < np; ++k) {
      const int a = pi[k];
      const int b = pj[k];
      const Vec3 d = x[b] + shift[k] - x[a];
      const double r_sum = r[a] + r[b];  // [m]
      const bool live = norm2(d) < r_sum * r_sum;
      act[n_active] = static_cast<int>(k);
      dead[n_dead] = static_cast<int>(k);
      n_active += live ? 1 : 0;
      n_dead += live ? 0 : 1;
    }
    for (std::size_t m = 0; m < n_dead; ++m) {
      const std::size_t k = static_cast<std::size_t>(dead[m]);
      touch[k] = 0;
      std::fill_n(history + k * st, st, 0.0);
    }
  }

  auto inv_mass = [&](int a) {
    if (P.motion[a] == Motion::prescribed) return 0.0;
    if (P.motion[a] == Motion::member && clumps.motion[P.clump[a]] == Motion::prescribed)
      return 0.0;
    return 1.0 / P.m[a];
  };

  // One pair: false when it exerts nothing (its history is then reset). After the narrow phase
  // the reach tests below are only met within rounding (on one thread).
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

  if (scatter) {
    Vec3* const f = P.f.data();
    Vec3* const t = P.t.data();
    int* const nc = n_contacts_.data();
    Vec3* const fp = pair_f_.data();
    const int* const act = active_.data();
    for (int a = 0; a < n; ++a) {
      f[a] = P.motion[a] == Motion::free ? P.m[a] * settings.gravity : Vec3{};
      t[a] = {};
      nc[a] = 0;
    }
    const std::size_t n_eval = narrow ? n_active : np;
    for (std::size_t m = 0; m < n_eval; ++m) {
      const std::size_t k = narrow ? act[m] : m;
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
  } else {
#pragma omp parallel for schedule(static) num_threads(threads)
    for (std::size_t k = 0; k < np; ++k) {
      if (!pair(k, pairs_.i[k], pairs_.j[k], pair_f_[k], pair_ti_[k], pair_tj_[k])) {
        pair_f_[k] = {};
        pair_ti_[k] = {};
        pair_tj_[k] = {};
      }
    }
#pragma omp parallel for schedule(static) num_threads(threads)
    for (int a = 0; a < n; ++a) {
      Vec3 f = P.motion[a] == Motion::free ? P.m[a] * settings.gravity : Vec3{};
      Vec3 t;
      int touching = 0;
      for (int q = pairs_.first[a]; q < pairs_.first[a + 1]; ++q) {
        const int e = pairs_.gather[q];
        const int k = e >> 1;
        if (e & 1) {
          f -= pair_f_[k];
          t += pair_tj_[k];
        } else {
          f += pair_f_[k];
          t += pair_ti_[k];
        }
        touching += pair_touch_[k];
      }
      P.f[a] = f;
      P.t[a] = t;
      n_contacts_[a] = touching;
    }
  }

  // Sphere-wall contacts of each wall's candidates (in wall order, so a sphere adds its walls
  // in wall order), one slice of history per (sphere, wall); the other slices stay reset.
  const int nw = static_cast<int>(walls.size());
  if (track) wall_diss_.assign(static_cast<std::size_t>(n) * nw, 0.0);
  long touching_walls = 0;
  for (int wi = 0; wi < nw; ++wi) {
    Wall& w = walls[wi];
    const int* cand = wall_list_.begin(wi);
    const int n_cand = static_cast<int>(wall_list_.end(wi) - cand);
    const PairConstants* mix_w = mix_wall_.data() + w.material;  // [material * nm]
    Vec3 fsum;  // [N] on the wall, summed in sphere order (the others exert nothing)
    for (int q = 0; q < n_cand; ++q) {
      const int a = cand[q];
      const std::size_t slot = static_cast<std::size_t>(a) * nw + wi;
      double* h = wall_history_.data() + slot * st;
      wall_f_[slot] = {};
      const double dist = w.distance(P.x[a]);  // [m] centre to plane
      const double delta = P.r[a] - dist;
      const PairConstants& pc = mix_w[P.material[a] * nm];
      const double range = cap ? 0.5 * law.interaction_range(P.r[a], P.r[a], pc.gamma_t) : 0.0;
      if (delta <= -range) {
        std::fill_n(h, st, 0.0);
        continue;
      }
      ContactGeometry g;
      g.n = -1.0 * w.n;
      g.delta = delta;
      g.r_a = g.r_b = P.r[a];
      g.dt = dt;
      g.wall = true;
      const Vec3 arm = dist * g.n;
      const Vec3 v_rel = P.v[a] + cross(P.w[a], arm) - w.velocity;
      g.v_n = dot(v_rel, g.n);
      g.v_t = v_rel - g.v_n * g.n;
      g.w_roll = P.w[a] - dot(P.w[a], g.n) * g.n;
      g.m_eff = P.m[a];
      const PairParams pp = pair_params(pc, g.r_a, g.r_b);
      ContactResult res;
      if (!Kernel::evaluate(law, g, pp, h, res)) {
        std::fill_n(h, st, 0.0);
        continue;
      }
      const Vec3 fw = (res.f_cap - res.f_n) * g.n + res.f_t;
      P.f[a] += fw;
      P.t[a] += cross(arm, res.f_t) + res.m_roll;
      wall_f_[slot] = fw;
      if (track) wall_diss_[slot] = res.dissipated;
      n_contacts_[a] += g.delta > 0.0 ? 1 : 0;
      fsum -= fw;
      touching_walls += (fw.x != 0.0 || fw.y != 0.0 || fw.z != 0.0) ? 1 : 0;
    }
    w.force = fsum;
    w.sigma = -dot(fsum, w.n) / w.area;
  }

  long touching_pairs = 0;
  long live_bridges = 0;
  for (std::size_t k = 0; k < np; ++k) touching_pairs += pair_touch_[k];
  for (double fc : pair_cap_) live_bridges += fc > 0.0 ? 1 : 0;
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
    Vec3 f = clumps.motion[c] == Motion::free ? clumps.m[c] * settings.gravity : Vec3{};
    Vec3 t;
    for (int k = clumps.member_first[c]; k < clumps.member_first[c + 1]; ++k) {
      const int s = clumps.members[k];
      f += P.f[s];
      t += cross(P.x[s] - clumps.x[c], P.f[s]) + P.t[s];
    }
    clumps.f[c] = f;
    clumps.t[c] = t;
  }
}

}  // namespace aspi::dem
