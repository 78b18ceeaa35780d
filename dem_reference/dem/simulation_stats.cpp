// Derived quantities of a DEM state: energy ledger, coordination, unbalanced force, stresses.
#include <algorithm>
#include <cmath>

#include "dem/simulation.hpp"

namespace aspi::dem {

double Simulation::coordination() const {
  long sum = 0;
  long count = 0;
  for (std::size_t a = 0; a < particles.size() && a < n_contacts_.size(); ++a) {
    if (particles.motion[a] != Motion::free) continue;
    sum += n_contacts_[a];
    ++count;
  }
  return count > 0 ? static_cast<double>(sum) / count : 0.0;
}

double Simulation::unbalanced_force_ratio() const {
  double unbalanced = 0.0;
  long n_free = 0;
  for (std::size_t a = 0; a < particles.size(); ++a) {
    if (particles.motion[a] != Motion::free) continue;
    unbalanced += norm(particles.f[a]);
    ++n_free;
  }
  double contact = 0.0;
  long n_touch = 0;
  for (std::size_t k = 0; k < pair_f_.size(); ++k) {
    if (!pair_touch_[k]) continue;
    contact += norm(pair_f_[k]);
    ++n_touch;
  }
  for (const Vec3& fw : wall_f_) {
    const double f = norm(fw);
    if (f == 0.0) continue;
    contact += f;
    ++n_touch;
  }
  if (n_free == 0 || n_touch == 0) return 0.0;
  return (unbalanced / n_free) / (contact / n_touch);
}

Energy Simulation::energy() const {
  Energy e = ledger_;
  e.kinetic = 0.0;
  e.potential = 0.0;
  e.elastic = 0.0;
  const Particles& P = particles;
  const double dt = settings.dt;
  const bool sync = v_prev_.size() == P.size() && steps_ > 0;
  // State at time t: positions one step back, velocities averaged over the two half steps.
  auto x_t = [&](std::size_t a) { return sync ? P.x[a] - dt * P.v[a] : P.x[a]; };
  for (std::size_t a = 0; a < P.size(); ++a) {
    if (P.motion[a] != Motion::free) continue;
    const Vec3 v = sync ? 0.5 * (P.v[a] + v_prev_[a]) : P.v[a];
    const Vec3 w = sync ? 0.5 * (P.w[a] + w_prev_[a]) : P.w[a];
    e.kinetic += 0.5 * P.m[a] * norm2(v) + 0.5 * P.inertia[a] * norm2(w);
    e.potential -= P.m[a] * dot(settings.gravity, x_t(a));
  }
  for (std::size_t c = 0; c < clumps.size(); ++c) {
    if (clumps.motion[c] != Motion::free) continue;
    e.kinetic += 0.5 * clumps.m[c] * norm2(clumps.v[c]) + 0.5 * dot(clumps.L[c], clumps.w[c]);
    e.potential -= clumps.m[c] * dot(settings.gravity, clumps.x[c]);
  }
  const int nm = static_cast<int>(materials.size());
  const int st = pairs_.stride;
  for (std::size_t k = 0; k < pairs_.size(); ++k) {
    const int a = pairs_.i[k];
    const int b = pairs_.j[k];
    const Vec3 d = x_t(b) + pairs_.shift[k] - x_t(a);
    ContactGeometry g;
    g.delta = P.r[a] + P.r[b] - norm(d);
    if (g.delta <= 0.0) continue;
    g.r_a = P.r[a];
    g.r_b = P.r[b];
    const PairParams pp = pair_params(mix_[P.material[a] * nm + P.material[b]], g.r_a, g.r_b);
    e.elastic += law_->stored_energy(g, pp, pairs_.history.data() + k * st);
  }
  const int nw = static_cast<int>(walls.size());
  for (std::size_t a = 0; a < P.size(); ++a)
    for (int wi = 0; wi < nw; ++wi) {
      const Wall& w = walls[wi];
      const Vec3 point = sync ? w.point - dt * w.velocity : w.point;  // at the spheres' time
      ContactGeometry g;
      g.delta = P.r[a] - dot(x_t(a) - point, w.n);
      if (g.delta <= 0.0) continue;
      g.r_a = g.r_b = P.r[a];
      const PairParams pp = pair_params(mix_wall_[P.material[a] * nm + w.material], g.r_a, g.r_a);
      e.elastic += law_->stored_energy(g, pp, wall_history_.data() + (a * nw + wi) * st);
    }
  return e;
}

Eigen::Matrix3d Simulation::capillary_stress(double volume) const {
  Eigen::Matrix3d s = Eigen::Matrix3d::Zero();
  const Particles& P = particles;
  for (std::size_t k = 0; k < pair_cap_.size(); ++k) {
    if (pair_cap_[k] <= 0.0) continue;
    const Vec3 d = P.x[pairs_.j[k]] + pairs_.shift[k] - P.x[pairs_.i[k]];
    const Eigen::Vector3d l(d.x, d.y, d.z);
    s += (pair_cap_[k] / l.norm()) * (l * l.transpose());
  }
  return s / volume;
}

double Simulation::liquid_volume() const {
  if (!law_->has_capillary()) return 0.0;
  const Particles& P = particles;
  const int nm = static_cast<int>(materials.size());
  const CapillaryModel& cap = law_->capillary();
  double v = 0.0;
  for (std::size_t k = 0; k < pair_cap_.size(); ++k) {
    if (pair_cap_[k] <= 0.0) continue;
    const int a = pairs_.i[k];
    const int b = pairs_.j[k];
    ContactGeometry g;
    g.r_a = P.r[a];
    g.r_b = P.r[b];
    g.delta = g.r_a + g.r_b - norm(P.x[b] + pairs_.shift[k] - P.x[a]);
    v += cap.bridge_volume(g, pair_params(mix_[P.material[a] * nm + P.material[b]], g.r_a, g.r_b));
  }
  const std::size_t nw = walls.size();
  const int st = pairs_.stride;
  const int off_c = law_->layout().off_c;
  for (std::size_t a = 0; a < P.size(); ++a)
    for (std::size_t wi = 0; wi < nw; ++wi) {
      if (wall_history_.size() < (a * nw + wi + 1) * st) continue;
      if (wall_history_[(a * nw + wi) * st + off_c] == 0.0) continue;
      const Wall& w = walls[wi];
      ContactGeometry g;
      g.wall = true;
      g.r_a = g.r_b = P.r[a];
      g.delta = P.r[a] - w.distance(P.x[a]);
      v += cap.bridge_volume(g,
                             pair_params(mix_wall_[P.material[a] * nm + w.material], g.r_a, g.r_a));
    }
  return v;
}

double Simulation::critical_time_step() const {
  double dt = 1e300;
  for (std::size_t a = 0; a < particles.size(); ++a) {
    const double k = materials[particles.material[a]].kn_over_r * particles.r[a];
    dt = std::min(dt, std::sqrt(particles.m[a] / k));  // members carry their body's mass
  }
  return 0.2 * dt;
}

}  // namespace aspi::dem
