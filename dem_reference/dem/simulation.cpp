// DEM engine set-up and time step: checks, pair- and wall-list upkeep, leapfrog integration.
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
    if (!(std::fabs(norm(w.n) - 1.0) <= 1e-12))
      throw std::invalid_argument("wall '" + w.name + "': the normal must be a unit vector");
    for (int k = 0; k < 3; ++k)
      if (domain.periodic[k] && w.n[k] != 0.0)  // the plane must map onto itself across k
        throw std::invalid_argument("wall '" + w.name + "': not parallel to periodic axis " +
                                    std::string(1, "xyz"[k]));
    if (w.material < 0 || w.material >= nm)
      throw std::invalid_argument("wall '" + w.name + "': unknown material");
    const int axis = w.aligned_axis();
    if (w.area <= 0.0 && axis < 0)
      throw std::invalid_argument("wall '" + w.name + "': a tilted wall needs its loaded area");
    if (w.area <= 0.0) w.area = domain.length((axis + 1) % 3) * domain.length((axis + 2) % 3);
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
  slices_.clear();
  wall_list_ = WallList{};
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

void Simulation::rebuild_wall_list() {
  const int nm = static_cast<int>(materials.size());
  const WallRange range = [&](int a, int w) {
    if (!law_->has_capillary()) return 0.0;
    const double gamma_t = mix_wall_[particles.material[a] * nm + walls[w].material].gamma_t;
    return 0.5 * law_->interaction_range(particles.r[a], particles.r[a], gamma_t);
  };
  build_wall_list(wall_list_, particles, walls, skin_, range);
  // The spheres left out are beyond reach until the next build: their contacts are reset now,
  // as the step would do (and stay so).
  const std::size_t nw = walls.size();
  const int st = pairs_.stride;
  std::vector<unsigned char> candidate(particles.size() * nw, 0);
  for (std::size_t w = 0; w < nw; ++w)
    for (const int* a = wall_list_.begin(w); a != wall_list_.end(w); ++a)
      candidate[*a * nw + w] = 1;
  wall_f_.resize(particles.size() * nw);
  for (std::size_t slot = 0; slot < candidate.size(); ++slot) {
    if (candidate[slot]) continue;
    wall_f_[slot] = {};
    std::fill_n(wall_history_.data() + slot * st, st, 0.0);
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
    slices_.clear();
    rebuild_wall_list();
  } else if (wall_list_stale(wall_list_, walls)) {
    rebuild_wall_list();
  }
  compute_forces();
  integrate();
  time_ += settings.dt;
  ++steps_;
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
#pragma omp parallel for schedule(dynamic, 4096) num_threads(threads) if (threads > 1)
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
    w.point += dt * w.velocity;
  }
  if (track) {
    ledger_.dissipated_damping += damping_work;
    ledger_.boundary_work += boundary_work;
  }
}

}  // namespace aspi::dem
