// DEM time step: pair-list upkeep, contact forces (pairs, then walls), leapfrog integration.
#include "dem/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "dem/contact_kernel.hpp"

namespace aspi::dem {

namespace {

// Branch-free (the sign of a velocity component is unpredictable): +1, -1, or 0 at rest.
inline double sign(double v) {
  return static_cast<double>(static_cast<int>(v > 0.0) - static_cast<int>(v < 0.0));
}

/// Rotates q by the world-frame rotation vector phi [rad].
Eigen::Quaterniond rotate(const Eigen::Quaterniond& q, const Vec3& phi) {
  const double a = norm(phi);
  if (a == 0.0) return q;
  const Eigen::Quaterniond dq(Eigen::AngleAxisd(a, Eigen::Vector3d(phi.x, phi.y, phi.z) / a));
  Eigen::Quaterniond out = dq * q;
  out.normalize();
  return out;
}

}  // namespace

Simulation::Simulation(ContactLawSpec law, std::vector<Material> materials_in, Domain domain_in,
                       Settings settings_in)
    : domain(domain_in),
      settings(settings_in),
      materials(std::move(materials_in)),
      law_(std::make_shared<const ContactLaw>(law)) {}

double Simulation::range_of(int a, int b) const {
  const int nm = static_cast<int>(materials.size());
  const double gamma_t = mix_[particles.material[a] * nm + particles.material[b]].gamma_t;
  return law_->interaction_range(particles.r[a], particles.r[b], gamma_t);
}

void Simulation::initialise() {
  if (materials.empty()) throw std::invalid_argument("simulation: no material");
  for (const auto& m : materials) m.validate();
  if (!(settings.dt > 0.0) || !std::isfinite(settings.dt))
    throw std::invalid_argument("simulation: dt must be > 0");
  if (settings.local_damping < 0.0 || settings.local_damping >= 1.0)
    throw std::invalid_argument("simulation: local_damping must be in [0, 1)");
  if (settings.threads < 1) throw std::invalid_argument("simulation: threads must be >= 1");
  const int nm = static_cast<int>(materials.size());
  for (std::size_t a = 0; a < particles.size(); ++a) {
    if (particles.material[a] < 0 || particles.material[a] >= nm)
      throw std::invalid_argument("simulation: sphere " + std::to_string(a) +
                                  " has an unknown material");
    if (!(particles.r[a] > 0.0))
      throw std::invalid_argument("simulation: sphere " + std::to_string(a) + " has a radius <= 0");
  }
  for (int k = 0; k < 3; ++k)
    if (!(domain.hi[k] > domain.lo[k]))
      throw std::invalid_argument("simulation: domain hi must exceed lo on every axis");
  for (auto& w : walls) {
    if (w.axis < 0 || w.axis > 2 || (w.side != 1 && w.side != -1))
      throw std::invalid_argument("wall '" + w.name + "': axis must be 0..2, side +1 or -1");
    if (domain.periodic[w.axis])
      throw std::invalid_argument("wall '" + w.name + "': normal to a periodic axis");
    if (w.material < 0 || w.material >= nm)
      throw std::invalid_argument("wall '" + w.name + "': unknown material");
    if (w.area <= 0.0) {
      const int a1 = (w.axis + 1) % 3;
      const int a2 = (w.axis + 2) % 3;
      w.area = domain.length(a1) * domain.length(a2);
    }
    if (w.control != WallControl::prescribed && !(w.gain > 0.0))
      throw std::invalid_argument("wall '" + w.name + "': servo gain must be > 0");
  }
  mix_.resize(nm * nm);
  mix_wall_.resize(nm * nm);
  for (int a = 0; a < nm; ++a)
    for (int b = 0; b < nm; ++b) {
      mix_[a * nm + b] = mix(materials[a], materials[b], false);
      mix_wall_[a * nm + b] = mix(materials[a], materials[b], true);
    }
  double r_max = 0.0;
  for (double r : particles.r) r_max = std::max(r_max, r);
  // An automatic skin follows the radii (they grow during sample generation).
  skin_ = settings.skin > 0.0 ? settings.skin : settings.skin_ratio * r_max;
  if (!(skin_ > 0.0)) throw std::invalid_argument("simulation: Verlet skin must be > 0");
  max_range_ = 0.0;
  if (law_->has_capillary()) {
    double gamma_max = 0.0;  // [N/m] the range grows with the surface tension
    for (const auto& pc : mix_) gamma_max = std::max(gamma_max, pc.gamma_t);
    max_range_ = law_->interaction_range(r_max, r_max, gamma_max);
  }
  clumps.update_members(particles);
  pairs_ = PairList{};
  pairs_.stride = law_->history_size();
  with_kernel(*law_, [&](auto kernel) {
    if (decltype(kernel)::stride != pairs_.stride)
      throw std::logic_error("simulation: contact kernel and law history layouts differ");
  });
  wall_history_.assign(particles.size() * walls.size() * pairs_.stride, 0.0);
  initialised_ = true;
}

void Simulation::refresh_masses() {
  for (std::size_t a = 0; a < particles.size(); ++a) {
    if (particles.motion[a] == Motion::member) continue;
    const double r = particles.r[a];
    const double m = materials[particles.material[a]].density * 4.0 / 3.0 * M_PI * r * r * r;
    particles.m[a] = m;
    particles.inertia[a] = 0.4 * m * r * r;
  }
}

void Simulation::step() {
  if (!initialised_) throw std::logic_error("simulation: initialise() before step()");
  if (pair_list_stale(pairs_, particles)) {
    for (std::size_t a = 0; a < particles.size(); ++a)
      if (particles.motion[a] != Motion::member)
        particles.x[a] += domain.wrap_shift(particles.x[a]);
    for (std::size_t c = 0; c < clumps.size(); ++c) clumps.x[c] += domain.wrap_shift(clumps.x[c]);
    clumps.update_members(particles);
    const auto& P = particles;
    const auto& C = clumps;
    // Members of one clump never interact; nor do members of two driven clumps.
    auto driven_member = [&](int a) {
      return P.motion[a] == Motion::member && C.motion[P.clump[a]] == Motion::prescribed;
    };
    const PairFilter filter = [&](int a, int b) {
      if (P.clump[a] >= 0 && P.clump[a] == P.clump[b]) return false;
      return !(driven_member(a) && driven_member(b));
    };
    const PairRange range = [&](int a, int b) { return range_of(a, b); };
    build_pair_list(pairs_, particles, domain, skin_, max_range_, filter, range);
  }
  compute_forces();
  integrate();
  time_ += settings.dt;
  ++steps_;
}

void Simulation::compute_forces() {
  with_kernel(*law_, [&](auto kernel) { contact_forces<decltype(kernel)>(); });
}

// On one thread each pair's force is added to both spheres as soon as it is known (in pair
// order); with threads the pair forces are stored and gathered per sphere in the same pair
// order. Either way a sphere sums gravity, then its pairs by increasing pair index, then walls.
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

  auto inv_mass = [&](int a) {
    if (P.motion[a] == Motion::prescribed) return 0.0;
    if (P.motion[a] == Motion::member && clumps.motion[P.clump[a]] == Motion::prescribed)
      return 0.0;
    return 1.0 / P.m[a];
  };

  // One pair: false when it exerts nothing (its history is then reset).
  auto pair = [&](std::size_t k, int a, int b, Vec3& fk, Vec3& ti, Vec3& tj) -> bool {
    double* h = pairs_.history.data() + k * st;
    const Vec3 d = P.x[b] + pairs_.shift[k] - P.x[a];
    const double dist2 = norm2(d);
    const double r_sum = P.r[a] + P.r[b];
    pair_touch_[k] = 0;
    if constexpr (cap) {
      pair_cap_[k] = 0.0;
      // The exact (costly) range only for gaps inside the largest one.
      const double outer = r_sum + max_range_;
      bool out = dist2 >= outer * outer;
      if (!out && dist2 >= r_sum * r_sum) {
        const double gamma_t = mix_[P.material[a] * nm + P.material[b]].gamma_t;
        const double reach = r_sum + law.interaction_range(P.r[a], P.r[b], gamma_t);
        out = dist2 >= reach * reach;
      }
      if (out) {
        for (int q = 0; q < st; ++q) h[q] = 0.0;
        return false;
      }
    } else if (dist2 >= r_sum * r_sum) {
      for (int q = 0; q < st; ++q) h[q] = 0.0;
      return false;
    }
    const double dist = std::sqrt(dist2);
    ContactGeometry g;
    g.n = d * (1.0 / dist);
    g.delta = r_sum - dist;
    g.r_a = P.r[a];
    g.r_b = P.r[b];
    g.dt = dt;
    const Vec3 arm_a = (P.r[a] - 0.5 * g.delta) * g.n;
    const Vec3 arm_b = -(P.r[b] - 0.5 * g.delta) * g.n;
    const Vec3 v_rel = (P.v[a] + cross(P.w[a], arm_a)) - (P.v[b] + cross(P.w[b], arm_b));
    g.v_n = dot(v_rel, g.n);
    g.v_t = v_rel - g.v_n * g.n;
    if constexpr (Kernel::rolling) {
      const Vec3 w_rel = P.w[a] - P.w[b];
      g.w_roll = w_rel - dot(w_rel, g.n) * g.n;
    }
    if constexpr (Kernel::dashpot) {
      const double im = inv_mass(a) + inv_mass(b);
      g.m_eff = im > 0.0 ? 1.0 / im : P.m[a];
    }
    const PairParams pp = pair_params(mix_[P.material[a] * nm + P.material[b]], g.r_a, g.r_b);
    ContactResult res;
    if (!Kernel::evaluate(law, g, pp, h, res)) {
      for (int q = 0; q < st; ++q) h[q] = 0.0;
      return false;
    }
    pair_touch_[k] = g.delta > 0.0 ? 1 : 0;
    if constexpr (cap) pair_cap_[k] = res.f_cap;
    fk = (res.f_cap - res.f_n) * g.n + res.f_t;
    ti = cross(arm_a, res.f_t) + res.m_roll;
    tj = cross(arm_b, -res.f_t) - res.m_roll;
    if (track) pair_diss_[k] = res.dissipated;
    return true;
  };

  if (scatter) {
    for (int a = 0; a < n; ++a) {
      P.f[a] = P.motion[a] == Motion::free ? P.m[a] * settings.gravity : Vec3{};
      P.t[a] = {};
      n_contacts_[a] = 0;
    }
    for (std::size_t k = 0; k < np; ++k) {
      const int a = pairs_.i[k];
      const int b = pairs_.j[k];
      Vec3 fk, ti, tj;
      if (!pair(k, a, b, fk, ti, tj)) {
        pair_f_[k] = {};
        continue;
      }
      pair_f_[k] = fk;
      P.f[a] += fk;
      P.t[a] += ti;
      P.f[b] -= fk;
      P.t[b] += tj;
      n_contacts_[a] += pair_touch_[k];
      n_contacts_[b] += pair_touch_[k];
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
  }

  // Sphere-wall contacts, one slice of history per (sphere, wall).
  const int nw = static_cast<int>(walls.size());
  wall_f_.resize(static_cast<std::size_t>(n) * nw);
  if (track) wall_diss_.assign(static_cast<std::size_t>(n) * nw, 0.0);

#pragma omp parallel for schedule(static) num_threads(threads) if (threads > 1)
  for (int a = 0; a < n; ++a) {
    Vec3 f;
    Vec3 t;
    int touching = 0;
    if (scatter) {
      f = P.f[a];
      t = P.t[a];
      touching = n_contacts_[a];
    } else {
      if (P.motion[a] == Motion::free) f = P.m[a] * settings.gravity;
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
    }
    for (int wi = 0; wi < nw; ++wi) {
      const Wall& w = walls[wi];
      const std::size_t slot = static_cast<std::size_t>(a) * nw + wi;
      double* h = wall_history_.data() + slot * st;
      wall_f_[slot] = {};
      const double dist = (P.x[a][w.axis] - w.position) * w.side;  // [m] centre to plane
      const double delta = P.r[a] - dist;
      const double range =
          cap ? 0.5 * law.interaction_range(P.r[a], P.r[a],
                                            mix_wall_[P.material[a] * nm + w.material].gamma_t)
              : 0.0;
      if (delta <= -range) {
        for (int q = 0; q < st; ++q) h[q] = 0.0;
        continue;
      }
      ContactGeometry g;
      g.n = -1.0 * w.normal();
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
      const PairParams pp = pair_params(mix_wall_[P.material[a] * nm + w.material], g.r_a, g.r_b);
      ContactResult res;
      if (!Kernel::evaluate(law, g, pp, h, res)) {
        for (int q = 0; q < st; ++q) h[q] = 0.0;
        continue;
      }
      const Vec3 fw = (res.f_cap - res.f_n) * g.n + res.f_t;
      f += fw;
      t += cross(arm, res.f_t) + res.m_roll;
      wall_f_[slot] = fw;
      if (track) wall_diss_[slot] = res.dissipated;
      touching += g.delta > 0.0 ? 1 : 0;
    }
    P.f[a] = f;
    P.t[a] = t;
    n_contacts_[a] = touching;
  }

  // Fixed-order reductions (deterministic whatever the thread count).
  long touching_pairs = 0;
  long live_bridges = 0;
  for (std::size_t k = 0; k < np; ++k) touching_pairs += pair_touch_[k];
  for (double fc : pair_cap_) live_bridges += fc > 0.0 ? 1 : 0;
  long touching_walls = 0;
  for (int wi = 0; wi < nw; ++wi) {
    Vec3 fsum;
    for (int a = 0; a < n; ++a) {
      const Vec3& fw = wall_f_[static_cast<std::size_t>(a) * nw + wi];
      fsum -= fw;
      touching_walls += (fw.x != 0.0 || fw.y != 0.0 || fw.z != 0.0) ? 1 : 0;
    }
    walls[wi].force = fsum;
    walls[wi].sigma = -dot(fsum, walls[wi].normal()) / walls[wi].area;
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

void Simulation::integrate() {
  Particles& P = particles;
  const int n = static_cast<int>(P.size());
  const double dt = settings.dt;
  const double alpha = settings.local_damping;
  const bool track = settings.track_energy;
  const int threads = settings.threads;
  double damping_work = 0.0;   // [J]
  double boundary_work = 0.0;  // [J]

  if (track) {
    wall_diss_.assign(n, 0.0);  // reused: per-sphere damping work of this step
    v_prev_ = P.v;
    w_prev_ = P.w;
  }
#pragma omp parallel for schedule(static) num_threads(threads) if (threads > 1)
  for (int a = 0; a < n; ++a) {
    if (P.motion[a] == Motion::member) continue;
    if (P.motion[a] == Motion::prescribed) {
      P.x[a] += dt * P.v[a];
      continue;
    }
    Vec3 f = P.f[a];
    Vec3 t = P.t[a];
    Vec3 fd;  // [N] damping force
    Vec3 td;  // [N m] damping torque
    if (alpha > 0.0) {
      const Vec3& va = P.v[a];
      const Vec3& wa = P.w[a];
      fd = {-alpha * std::fabs(f.x) * sign(va.x), -alpha * std::fabs(f.y) * sign(va.y),
            -alpha * std::fabs(f.z) * sign(va.z)};
      td = {-alpha * std::fabs(t.x) * sign(wa.x), -alpha * std::fabs(t.y) * sign(wa.y),
            -alpha * std::fabs(t.z) * sign(wa.z)};
      f += fd;
      t += td;
    }
    const Vec3 v0 = P.v[a];
    const Vec3 w0 = P.w[a];
    P.v[a] += (dt / P.m[a]) * f;
    P.w[a] += (dt / P.inertia[a]) * t;
    P.x[a] += dt * P.v[a];
    if (track && alpha > 0.0)
      wall_diss_[a] = -(dot(fd, 0.5 * (v0 + P.v[a])) + dot(td, 0.5 * (w0 + P.w[a]))) * dt;
  }
  if (track) {
    for (int a = 0; a < n; ++a) {
      damping_work += wall_diss_[a];
      if (P.motion[a] == Motion::prescribed)
        boundary_work -= (dot(P.f[a], P.v[a]) + dot(P.t[a], P.w[a])) * dt;
    }
  }

  for (std::size_t c = 0; c < clumps.size(); ++c) {
    if (clumps.motion[c] == Motion::free) {
      Vec3 f = clumps.f[c];
      Vec3 t = clumps.t[c];
      if (alpha > 0.0) {
        for (int k = 0; k < 3; ++k) {
          f[k] -= alpha * std::fabs(f[k]) * sign(clumps.v[c][k]);
          t[k] -= alpha * std::fabs(t[k]) * sign(clumps.w[c][k]);
        }
      }
      const Vec3 v0 = clumps.v[c];
      clumps.v[c] += (dt / clumps.m[c]) * f;
      clumps.L[c] += dt * t;
      const Eigen::Matrix3d R = clumps.q[c].toRotationMatrix();
      const Eigen::Vector3d Lb =
          R.transpose() * Eigen::Vector3d(clumps.L[c].x, clumps.L[c].y, clumps.L[c].z);
      const Eigen::Vector3d wb(Lb.x() / clumps.inertia[c].x, Lb.y() / clumps.inertia[c].y,
                               Lb.z() / clumps.inertia[c].z);
      const Eigen::Vector3d ww = R * wb;
      clumps.w[c] = {ww.x(), ww.y(), ww.z()};
      if (track && alpha > 0.0)
        damping_work -= dot(f - clumps.f[c], 0.5 * (v0 + clumps.v[c])) * dt +
                        dot(t - clumps.t[c], clumps.w[c]) * dt;
    } else if (track) {
      boundary_work -= (dot(clumps.f[c], clumps.v[c]) + dot(clumps.t[c], clumps.w[c])) * dt;
    }
    clumps.x[c] += dt * clumps.v[c];
    clumps.q[c] = rotate(clumps.q[c], dt * clumps.w[c]);
  }
  clumps.update_members(P);

  for (auto& w : walls) {
    w.update_control();
    if (track) boundary_work -= dot(w.force, w.velocity) * dt;
    w.position += w.velocity[w.axis] * dt;
  }
  if (track) {
    ledger_.dissipated_damping += damping_work;
    ledger_.boundary_work += boundary_work;
  }
}

}  // namespace aspi::dem
