// Pipe pull-out half model (thesis Chapter 7, Table 7.1): geometry, generation, equilibrium, pull.
#include "dem/pullout.hpp"

#include <algorithm>
#include <cmath>
#include <istream>
#include <limits>
#include <ostream>
#include <random>
#include <stdexcept>
#include <string>

namespace aspi::dem {

namespace {

constexpr int kPipe = 0;        // material of the pipe clump's spheres
constexpr int kGripWall = 1;    // top and bottom walls (90 degree friction)
constexpr int kSmoothWall = 2;  // centre symmetry and side walls (frictionless)
constexpr int kZone0 = 3;       // zone k's soil: material kZone0 + k
constexpr int kCentre = 0;      // wall indices
constexpr int kSide = 1;
constexpr int kBottom = 2;
constexpr int kTop = 3;
constexpr double kSectorHalfWidth = 5.0 * M_PI / 180.0;  // [rad]

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("pullout: " + what);
}

/// Uniform-by-number sizes in [d_min, d_max] as a gradation (mass passing ~ d^4).
SizeDistribution uniform_by_number(double d_min, double d_max) {
  SizeDistribution g;
  for (int k = 0; k <= 16; ++k) {
    const double d = d_min + (d_max - d_min) * k / 16.0;
    g.diameters.push_back(d);
    g.passing.push_back((std::pow(d, 4) - std::pow(d_min, 4)) /
                        (std::pow(d_max, 4) - std::pow(d_min, 4)));
  }
  return g;
}

}  // namespace

double axial_spacing(double d, double roughness, double d50) {
  const double rise = 2.0 * roughness * d50;  // [m] d - sqrt(d^2 - dl^2)
  require(roughness > 0.0 && d50 > 0.0 && rise < d,
          "roughness R_n must be in (0, d / (2 d50)) for the sphere diameter and d50 of zone A");
  return std::sqrt(d * d - (d - rise) * (d - rise));
}

AxialLayout axial_layout(double d, double roughness, double d50, double period_target) {
  require(period_target > 0.0, "period must be > 0");
  AxialLayout a;
  a.spacing = axial_spacing(d, roughness, d50);
  a.count = std::max(1, static_cast<int>(std::lround(period_target / a.spacing)));
  a.period = a.count * a.spacing;
  a.roughness = (d - std::sqrt(d * d - a.spacing * a.spacing)) / 2.0 / d50;
  return a;
}

int circumferential_intervals(double spacing) {
  require(spacing > 0.0 && spacing <= M_PI / 4, "circumferential_spacing must be in (0, 45 deg]");
  return std::max(4, static_cast<int>(std::lround(M_PI / spacing)));
}

int sector_of(double theta) {
  for (int s = 0; s < kSectors; ++s) {
    const double centre = s * M_PI / 4;
    if (std::fabs(theta - centre) <= kSectorHalfWidth * (1.0 + 1e-12)) return s;
  }
  return -1;
}

int ZoneLayout::zone_of(double y, double z) const {
  const double m = std::max(std::fabs(y), std::fabs(z - zc));
  for (std::size_t k = 0; k + 1 < outer.size(); ++k)
    if (m < outer[k]) return static_cast<int>(k);
  return static_cast<int>(outer.size()) - 1;
}

double ZoneLayout::area(int k) const {
  // The square of half-width b about the axis, clipped to [0, W] x [0, H].
  auto square = [&](double b) {
    return std::min(b, W) * (std::min(zc + b, H) - std::max(zc - b, 0.0));
  };
  const int last = static_cast<int>(outer.size()) - 1;
  const double out = k == last ? W * H : square(outer[k]);
  const double in = k == 0 ? 0.5 * M_PI * R * R : square(outer[k - 1]);
  return out - in;
}

Pullout::Pullout(const PulloutSpec& s) : spec_(s) {
  require(!s.zones.empty(), "need at least one refinement zone");
  require(s.d_min > 0.0 && s.d_max > s.d_min, "need 0 < d_min < d_max");
  require(s.porosity > 0.3 && s.porosity < 0.6, "porosity must be in (0.3, 0.6)");
  require(s.pipe_diameter > 2.0 * s.sphere_diameter,
          "pipe diameter must exceed 2 sphere diameters");
  const double R = 0.5 * s.pipe_diameter;
  require(s.width > R && s.pipe_centre_height > R && s.height > s.pipe_centre_height + R,
          "the pipe must lie inside the domain (width > D/2, D/2 < centre height < height - D/2)");
  require(s.top_stress() > 0.0,
          "the top wall stress sigma_c' - gamma' H_c0 must be > 0 (nominal_pressure, "
          "unit_weight, crown_depth)");
  require(s.pull_velocity > 0.0 && s.pull_displacement > 0.0,
          "pull velocity and displacement must be > 0");
  require(s.unbalanced_limit > 0.0 && s.wall_speed_limit > 0.0, "equilibrium limits must be > 0");
  require(s.time_step_factor > 0.0 && s.time_step_factor <= kMaxTimeStepFactor,
          "time_step_factor must be in (0, 2.5]");
  require(s.pull_time_step_factor >= 0.0 && s.pull_time_step_factor <= kMaxTimeStepFactor,
          "pull_time_step_factor must be in (0, 2.5] (0 or absent: time_step_factor)");
  for (std::size_t k = 0; k < s.zones.size(); ++k)
    require(s.zones[k].f_s > 0.0 && (k + 1 == s.zones.size() || s.zones[k].thickness > 0.0),
            "zone " + std::to_string(k) + ": need f_s > 0 and thickness > 0");
  axial_ = axial_layout(s.sphere_diameter, s.roughness, s.d50_zone_a(), s.period);
  // Minimum image needs the period above twice the largest interaction distance.
  const double d_big = s.d_max * s.zones.back().f_s;
  require(axial_.period > 2.2 * d_big,
          "the periodic thickness must exceed 2.2 largest particle diameters");
  rows_ = circumferential_intervals(s.circumferential_spacing);
  layout_.R = R;
  layout_.W = s.width;
  layout_.H = s.height;
  layout_.zc = s.pipe_centre_height;
  double b = R;
  for (std::size_t k = 0; k < s.zones.size(); ++k) {
    b += s.zones[k].thickness;
    layout_.outer.push_back(k + 1 == s.zones.size() ? std::numeric_limits<double>::infinity() : b);
  }
  for (std::size_t k = 0; k < s.zones.size(); ++k)
    require(layout_.area(static_cast<int>(k)) > 0.0,
            "zone " + std::to_string(k) + " lies outside the domain");

  const double L = axial_.period;
  const double ds = s.sphere_diameter;
  Domain dom{{0.0, -ds, 0.0}, {L, s.width, s.height}, {true, false, false}};
  Settings set;
  set.local_damping = s.damping;
  set.gravity = {0.0, 0.0, -s.gravity};
  Material grip = s.soil;
  grip.name = "grip_wall";
  grip.friction_angle = s.top_friction;
  Material smooth = s.soil;
  smooth.name = "smooth_wall";
  smooth.friction_angle = 0.0;
  std::vector<Material> mats{s.pipe, grip, smooth};
  for (std::size_t k = 0; k < s.zones.size(); ++k) {
    Material m = s.soil;
    m.name = "soil_zone_" + std::to_string(k);
    if (s.zones[k].scale_surface_tension) m.surface_tension *= s.zones[k].f_s;
    mats.push_back(m);
  }
  ContactLawSpec law;
  if (s.soil.rolling_strength > 0.0 || s.pipe.rolling_strength > 0.0) law.rolling = "epp";
  set_capillary(law, s.capillary, s.contact_angle, s.suction, s.bridge_volume);
  sim_ = std::make_unique<Simulation>(law, mats, dom, set);
  Simulation& sim = *sim_;

  // Pipe clump: rows at k pi / n from the crown (k = 0..n) on the circle of centres
  // R - d/2 (the spheres' outer envelope is the pipe diameter), axial spacing dl.
  const double rc = R - 0.5 * ds;
  std::vector<Vec3> centres;
  std::vector<double> radii;
  for (int i = 0; i < axial_.count; ++i)
    for (int k = 0; k <= rows_; ++k) {
      const double th = k * M_PI / rows_;
      centres.push_back({(i + 0.5) * axial_.spacing, rc * std::sin(th),
                         s.pipe_centre_height + rc * std::cos(th)});
      radii.push_back(0.5 * ds);
      theta_.push_back(th);
    }
  sim.clumps.add(sim.particles, centres, radii, kPipe, s.pipe.density, Motion::prescribed);
  Wall wc = Wall::axis_plane(1, 1, 0.0);
  wc.name = "centre";
  wc.material = kSmoothWall;
  wc.acts_on_members = false;  // the pipe's held horizontal translation: no wall on it
  Wall wsd = Wall::axis_plane(1, -1, s.width);
  wsd.name = "side";
  wsd.material = kSmoothWall;
  Wall wb = Wall::axis_plane(2, 1, 0.0);
  wb.name = "bottom";
  wb.material = kGripWall;
  Wall wt = Wall::axis_plane(2, -1, s.height);
  wt.name = "top";
  wt.material = kGripWall;
  wb.area = wt.area = L * s.width;
  wc.area = wsd.area = L * s.height;
  sim.walls = {wc, wsd, wb, wt};
}

double Pullout::free_volume() const {
  return axial_.period *
         (spec_.width * sim_->walls[kTop].point.z - 0.5 * M_PI * layout_.R * layout_.R);
}

void Pullout::place_zones() {
  // Each zone gets its share of the solid volume; a jittered lattice of cells lying wholly in
  // the zone (and off the pipe) holds one sphere each, the radii scaled by one common factor so
  // that the largest fits its cell (the expansion restores the sizes).
  const PulloutSpec& s = spec_;
  Simulation& sim = *sim_;
  const SizeDistribution dist = uniform_by_number(s.d_min, s.d_max);
  const double L = axial_.period;
  const int nz = static_cast<int>(s.zones.size());
  struct Lattice {
    int n = 0, nx = 1;
    Vec3 a;                                 // [m] cell sizes
    std::vector<std::array<double, 2>> yz;  // [m] accepted cell centres
  };
  std::vector<Lattice> lat(nz);
  double scale = 1.0;
  for (int k = 0; k < nz; ++k) {
    const double f = s.zones[k].f_s;
    const double volume = layout_.area(k) * L;
    lat[k].n = static_cast<int>(
        std::lround(volume * (1.0 - s.porosity) / (M_PI / 6.0 * dist.mean_d3() * f * f * f)));
    require(lat[k].n >= 1, "zone " + std::to_string(k) + " holds no particle");
    const double b_out = std::min(layout_.outer[k], std::max(s.width, s.height));
    const double y1 = std::min(b_out, s.width);
    const double z0 = std::max(0.0, s.pipe_centre_height - b_out);
    const double z1 = std::min(s.height, s.pipe_centre_height + b_out);
    double c = std::cbrt(volume / lat[k].n);
    for (int tries = 0;; ++tries) {
      require(tries < 400, "zone " + std::to_string(k) + ": no lattice fits its particles");
      Lattice& l = lat[k];
      l.nx = std::max(1, static_cast<int>(std::floor(L / c)));
      const int ny = std::max(1, static_cast<int>(std::ceil(y1 / c)));
      const int nzc = std::max(1, static_cast<int>(std::ceil((z1 - z0) / c)));
      l.a = {L / l.nx, y1 / ny, (z1 - z0) / nzc};
      l.yz.clear();
      for (int iz = 0; iz < nzc; ++iz)
        for (int iy = 0; iy < ny; ++iy) {
          const double ya = iy * l.a.y, yb = ya + l.a.y;
          const double za = z0 + iz * l.a.z, zb = za + l.a.z;
          bool inside = true;  // all four corners in zone k
          for (double yy : {ya, yb})
            for (double zz : {za, zb}) {
              const double m = std::max(std::fabs(yy), std::fabs(zz - s.pipe_centre_height));
              const double inner = k == 0 ? 0.0 : layout_.outer[k - 1];
              if (m < inner - 1e-12 || (k + 1 < nz && m > layout_.outer[k] + 1e-12)) inside = false;
            }
          // Off the pipe: the cell's nearest point to the axis lies outside the disc.
          const double ny0 = std::clamp(0.0, ya, yb);
          const double nz0 = std::clamp(s.pipe_centre_height, za, zb);
          const double dy = ny0, dz = nz0 - s.pipe_centre_height;
          if (dy * dy + dz * dz <= layout_.R * layout_.R) inside = false;
          if (inside) l.yz.push_back({ya + 0.5 * l.a.y, za + 0.5 * l.a.z});
        }
      if (static_cast<long>(l.yz.size()) * l.nx >= l.n) break;
      c *= 0.97;
    }
    const double a_min = std::min({lat[k].a.x, lat[k].a.y, lat[k].a.z});
    scale = std::min(scale, 0.45 * a_min / (0.5 * f * dist.d_max()));
  }
  for (int k = 0; k < nz; ++k) {
    const Lattice& l = lat[k];
    const double f = s.zones[k].f_s;
    const long cells = static_cast<long>(l.yz.size()) * l.nx;
    const double a_min = std::min({l.a.x, l.a.y, l.a.z});
    const double density = sim.materials.at(kZone0 + k).density;
    std::mt19937_64 rng(s.seed + static_cast<std::uint64_t>(k));
    auto uniform = [&]() { return (rng() >> 11) * 0x1.0p-53; };
    for (long q = 0; q < cells; ++q) {
      // n of the cells, spread evenly over them
      if ((q + 1) * l.n / cells == q * l.n / cells) continue;
      const int ix = static_cast<int>(q % l.nx);
      const auto& c = l.yz[q / l.nx];
      const double r = 0.5 * f * dist.diameter_at(uniform()) * scale;
      const double jitter = 0.5 * a_min - r;
      const Vec3 x{(ix + 0.5) * l.a.x + jitter * (2 * uniform() - 1),
                   c[0] + jitter * (2 * uniform() - 1), c[1] + jitter * (2 * uniform() - 1)};
      const int id = sim.particles.add(x, r, kZone0 + k, density);
      sim.particles.zone[id] = k;
    }
  }
}

void Pullout::prepare() {
  const PulloutSpec& s = spec_;
  Simulation& sim = *sim_;
  place_zones();
  const Vec3 g = sim.settings.gravity;
  sim.settings.gravity = {};
  sim.settings.dt = s.time_step_factor * sim.critical_time_step();
  ExpansionOptions ex;
  ex.target_porosity = s.porosity;
  ex.growth_per_step = 5e-4;
  // Frictionless spheres without gravity at the target porosity are looser than a jammed
  // frictionless packing, so the unbalanced force need not fall: a short relaxation only (the
  // equilibrium phase with friction and gravity follows). The growth takes
  // ln(((1 - n_target) / (1 - n_placed))^(1/3)) / ln(1 + growth) steps.
  ex.unbalanced_limit = 0.05;
  const double solid_ratio = (1.0 - s.porosity) / (1.0 - porosity(sim, free_volume()));
  ex.max_steps =
      static_cast<long>(std::ceil(std::log(solid_ratio) / 3.0 / std::log1p(ex.growth_per_step))) +
      1000;
  if (!expand_radii(sim, free_volume(), ex))
    throw std::runtime_error("pullout: radius expansion did not reach the porosity");
  sim.settings.gravity = g;
  sim.settings.dt = s.time_step_factor * sim.critical_time_step();
  release();
}

void Pullout::release() {
  const PulloutSpec& s = spec_;
  Simulation& sim = *sim_;
  Wall& tw = sim.walls[kTop];
  const double r_top = 0.25 * (s.d_min + s.d_max) * s.zones.back().f_s;  // [m] mean radius
  tw.control = WallControl::servo;
  tw.sigma_0 = s.top_stress();
  tw.gain = 0.1 * 4.0 * r_top * r_top / (s.soil.kn_over_r * r_top * sim.settings.dt);
  tw.max_speed = 0.5;  // [m/s]
  sim.initialise();
  pipe_z_release_ = sim.clumps.x[0].z;
  pipe_z_pull_ = pipe_z_release_;
  phase_ = Phase::equilibrium;
  equilibrium_steps_ = 0;
}

void Pullout::move_pipe() {
  // The pipe's vertical translation is free (its weight, the soil, local damping); the axial
  // velocity is the pull's and the horizontal translation and rotations are held.
  Simulation& sim = *sim_;
  Clumps& C = sim.clumps;
  const double dt = sim.settings.dt;
  double f = C.f[0].z + C.m[0] * sim.settings.gravity.z;  // [N]
  const double vz = C.v[0].z;
  f -= sim.settings.local_damping * std::fabs(f) * (vz > 0.0 ? 1.0 : (vz < 0.0 ? -1.0 : 0.0));
  const double vx = phase_ == Phase::pull ? spec_.pull_velocity : 0.0;
  C.v[0] = {vx, 0.0, vz + dt * f / C.m[0]};
  C.w[0] = {};
}

Pullout::Phase Pullout::advance(long n) {
  Simulation& sim = *sim_;
  const PulloutSpec& s = spec_;
  for (long k = 0; k < n && phase_ != Phase::done && phase_ != Phase::setup; ++k) {
    sim.step();
    move_pipe();
    if (phase_ == Phase::equilibrium) {
      ++equilibrium_steps_;
      if (equilibrium_steps_ >= s.min_equilibrium_steps && equilibrium_steps_ % 100 == 0) {
        const double v_top = std::fabs(sim.walls[kTop].velocity.z);
        if (sim.unbalanced_force_ratio() < s.unbalanced_limit && v_top < s.wall_speed_limit) {
          phase_ = Phase::pull;
          displacement_ = 0.0;
          pipe_z_pull_ = sim.clumps.x[0].z;
          sim.clumps.v[0].x = s.pull_velocity;
          if (s.pull_time_step_factor > 0.0)
            sim.settings.dt = s.pull_time_step_factor * sim.critical_time_step();
          break;
        }
      }
      if (equilibrium_steps_ >= s.max_equilibrium_steps)
        throw std::runtime_error(
            "pullout: no equilibrium (unbalanced force and top wall speed) within " +
            std::to_string(s.max_equilibrium_steps) + " steps");
    } else {
      displacement_ += s.pull_velocity * sim.settings.dt;
      if (displacement_ >= s.pull_displacement * (1.0 - 1e-12)) phase_ = Phase::done;
    }
  }
  return phase_;
}

PulloutRecord Pullout::record() const {
  const Simulation& sim = *sim_;
  const Particles& P = sim.particles;
  const Clumps& C = sim.clumps;
  const double L = axial_.period;
  const double R = layout_.R;
  PulloutRecord r;
  r.step = sim.steps();
  r.time = sim.time();
  r.displacement = displacement_;
  // Half model: the full pipe per metre carries twice the half's force over its length.
  r.force = -2.0 * C.f[0].x / L;
  r.settlement = pipe_z_pull_ - C.x[0].z;
  r.top_stress = sim.walls[kTop].sigma;
  r.top_position = sim.walls[kTop].point.z;
  // Sectors from the members' contact forces (each member's soil contacts sit within about
  // d / (2 R) of its row angle): pressure = -f . e_r, shear = -f_x, over the rows' arc area
  // (rows on the symmetry plane, at the crown and invert, count half).
  std::array<double, kSectors> fn{}, ft{}, w{};
  double fn_all = 0.0;
  const double row_area = R * (M_PI / rows_) * L;  // [m^2] one row's share of the surface
  for (int m = C.member_first[0]; m < C.member_first[1]; ++m) {
    const int a = C.members[m];
    const double th = theta_[m - C.member_first[0]];
    const double er_y = std::sin(th), er_z = std::cos(th);
    const double p = -(P.f[a].y * er_y + P.f[a].z * er_z);  // [N]
    fn_all += p;
    const int sec = sector_of(th);
    if (sec < 0) continue;
    fn[sec] += p;
    ft[sec] += -P.f[a].x;
  }
  for (int k = 0; k <= rows_; ++k) {
    const int sec = sector_of(k * M_PI / rows_);
    if (sec >= 0) w[sec] += (k == 0 || k == rows_) ? 0.5 : 1.0;
  }
  for (int sec = 0; sec < kSectors; ++sec) {
    // w counts rows per axial position; the member loop summed all axial positions.
    const double area = w[sec] * row_area;
    r.pressure[sec] = area > 0.0 ? fn[sec] / area : 0.0;
    r.shear[sec] = area > 0.0 ? ft[sec] / area : 0.0;
  }
  r.mean_pressure = fn_all / (M_PI * R * L);
  r.unbalanced = sim.unbalanced_force_ratio();
  r.coordination = sim.coordination();
  return r;
}

double Pullout::geostatic_stress_at_centre() const {
  const Simulation& sim = *sim_;
  const Particles& P = sim.particles;
  double weight = 0.0;  // [N] free spheres above the centre level
  for (std::size_t a = 0; a < P.size(); ++a)
    if (P.motion[a] == Motion::free && P.x[a].z > spec_.pipe_centre_height)
      weight += P.m[a] * spec_.gravity;
  // The pipe's upper half takes part of the plan area; sigma_v averaged over the plan.
  return sim.walls[kTop].sigma + weight / (axial_.period * spec_.width);
}

std::vector<long> Pullout::zone_counts() const {
  std::vector<long> n(spec_.zones.size(), 0);
  const Particles& P = sim_->particles;
  for (std::size_t a = 0; a < P.size(); ++a)
    if (P.motion[a] == Motion::free) ++n.at(P.zone[a]);
  return n;
}

void Pullout::save(std::ostream& out) const {
  sim_->save(out);
  const int phase = static_cast<int>(phase_);
  out.write(reinterpret_cast<const char*>(&phase), sizeof phase);
  out.write(reinterpret_cast<const char*>(&displacement_), sizeof displacement_);
  out.write(reinterpret_cast<const char*>(&pipe_z_release_), sizeof pipe_z_release_);
  out.write(reinterpret_cast<const char*>(&pipe_z_pull_), sizeof pipe_z_pull_);
  out.write(reinterpret_cast<const char*>(&equilibrium_steps_), sizeof equilibrium_steps_);
  if (!out) throw std::runtime_error("pullout: checkpoint write failed");
}

void Pullout::load(std::istream& in) {
  sim_->load(in);
  int phase = 0;
  in.read(reinterpret_cast<char*>(&phase), sizeof phase);
  in.read(reinterpret_cast<char*>(&displacement_), sizeof displacement_);
  in.read(reinterpret_cast<char*>(&pipe_z_release_), sizeof pipe_z_release_);
  in.read(reinterpret_cast<char*>(&pipe_z_pull_), sizeof pipe_z_pull_);
  in.read(reinterpret_cast<char*>(&equilibrium_steps_), sizeof equilibrium_steps_);
  if (!in || phase < 1 || phase > 3)
    throw std::runtime_error("pullout: truncated or corrupt checkpoint");
  if (sim_->walls.size() != 4 || sim_->clumps.size() != 1)
    throw std::runtime_error("pullout: the checkpoint is not a pull-out model");
  sim_->walls[kCentre].acts_on_members = false;  // not in the checkpoint
  phase_ = static_cast<Phase>(phase);
  // A longer pull than the one checkpointed continues.
  if (phase_ == Phase::done && displacement_ < spec_.pull_displacement * (1.0 - 1e-12))
    phase_ = Phase::pull;
}

}  // namespace aspi::dem
