// Interface direct-shear test: clump-row surface, radius-expanded specimen, CNL/CNS top wall.
#include "dem/direct_shear.hpp"

#include <cmath>
#include <istream>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "dem/packing.hpp"

namespace aspi::dem {

namespace {

constexpr int kSoil = 0;
constexpr int kSurface = 1;
constexpr int kTopWall = 2;
constexpr int kBottomWall = 3;
constexpr int kTop = 1;  // index of the top wall in sim.walls

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("direct_shear: " + what);
}

}  // namespace

DirectShear::DirectShear(const DirectShearSpec& s) : spec_(s) {
  require(s.d_min > 0.0 && s.d_max >= s.d_min, "need 0 < d_min <= d_max");
  require(s.porosity > 0.3 && s.porosity < 0.6, "porosity must be in (0.3, 0.6)");
  require(s.sigma_n > 0.0, "normal_stress must be > 0");
  require(s.velocity > 0.0, "velocity must be > 0");
  require(!s.cns || s.k_cns > 0.0, "CNS needs cns_stiffness > 0");
  require(s.cycles >= 0, "cycles must be >= 0");
  require(s.cycles == 0 || s.amplitude > 0.0, "cyclic shear needs amplitude > 0");
  require(s.cycles > 0 || s.displacement > 0.0, "monotonic shear needs displacement > 0");
  require(s.time_step_factor > 0.0 && s.time_step_factor <= kMaxTimeStepFactor,
          "time_step_factor must be in (0, 2.5]");
  const double d50 = 0.5 * (s.d_min + s.d_max);
  const double D = s.sphere_diameter;
  const double rise = 2.0 * s.roughness * d50;  // [m] D - sqrt(D^2 - dl^2)
  require(s.roughness > 0.0 && rise < D, "roughness R_n must be in (0, D / (2 d50))");
  const double dl_wanted = std::sqrt(D * D - (D - rise) * (D - rise));
  const int nx = std::max(1, static_cast<int>(std::lround(s.length / dl_wanted)));
  spacing_ = s.length / nx;  // keep the box length, round the spacing to fit the period
  roughness_ = (D - std::sqrt(std::max(0.0, D * D - spacing_ * spacing_))) / 2.0 / d50;
  require(s.across_spacing >= 0.0 && s.across_spacing < D,
          "across_spacing must be in [0, sphere_diameter)");
  const double dy_wanted = s.across_spacing > 0.0 ? s.across_spacing : spacing_;
  const int ny = std::max(1, static_cast<int>(std::lround(s.width / dy_wanted)));
  spacing_y_ = s.across_spacing > 0.0 ? s.width / ny : spacing_;
  const double width = ny * spacing_y_;
  area_ = s.length * width;
  const double R = 0.5 * D;
  const double z_top = R + s.height;
  // Rigid box: the clump reaches beyond both ends by the largest travel plus a sphere.
  const double travel = s.cycles > 0 ? s.amplitude : s.displacement;
  const int n_ext = s.rigid_walls ? static_cast<int>(std::ceil((travel + D) / spacing_)) : 0;
  const double x_ext = n_ext * spacing_;
  clump_fraction_ = static_cast<double>(nx) / (nx + 2 * n_ext);
  Domain dom{{-x_ext, 0.0, 0.0},
             {s.length + x_ext, width, z_top},
             {!s.rigid_walls, !s.rigid_walls, false}};
  Settings set;
  set.local_damping = s.damping;
  set.gravity = {0.0, 0.0, -s.gravity};
  Material top = s.soil;
  top.name = "top_wall";
  top.friction_angle = M_PI / 2;  // 90 deg: the top wall holds the specimen
  Material bottom = s.soil;
  bottom.name = "bottom_wall";
  bottom.friction_angle = 0.0;  // frictionless plane through the surface spheres' centres
  ContactLawSpec law;
  if (s.soil.rolling_strength > 0.0 || s.surface.rolling_strength > 0.0) law.rolling = "epp";
  set_capillary(law, s.capillary, s.contact_angle, s.suction, s.bridge_volume);
  if (!s.gradation.empty()) s.gradation.validate();
  std::vector<Material> mats{s.soil, s.surface, top, bottom};
  for (std::size_t z = 0; z < s.zones.size(); ++z) {
    const RefinementZone& zone = s.zones[z];
    require(zone.f_s > 0.0 && zone.z_hi > zone.z_lo && zone.z_lo >= 0.0 &&
                zone.z_hi <= s.height * (1.0 + 1e-12),
            "zone " + std::to_string(z) + ": need f_s > 0 and 0 <= z_lo < z_hi <= height");
    Material m = s.soil;  // zone z's particles: material 4 + z
    m.name = "soil_zone_" + std::to_string(z);
    if (zone.scale_surface_tension) m.surface_tension *= zone.f_s;
    mats.push_back(m);
  }
  sim_ = std::make_unique<Simulation>(law, mats, dom, set);
  Simulation& sim = *sim_;
  std::vector<Vec3> centres;
  std::vector<double> radii;
  for (int j = 0; j < ny; ++j)
    for (int i = -n_ext; i < nx + n_ext; ++i) {
      centres.push_back({(i + 0.5) * spacing_, (j + 0.5) * spacing_y_, 0.0});
      radii.push_back(R);
    }
  sim.clumps.add(sim.particles, centres, radii, kSurface, s.surface.density, Motion::prescribed);
  Wall wb = Wall::axis_plane(2, 1, 0.0);
  wb.name = "bottom";
  wb.material = kBottomWall;
  Wall wt = Wall::axis_plane(2, -1, z_top);
  wt.name = "top";
  wt.material = kTopWall;
  wb.area = wt.area = area_;
  sim.walls = {wb, wt};
  if (s.rigid_walls) {
    // Five frictionless rigid walls (the bottom plane and these four); the clump passes beneath.
    const double planes[4][3] = {{0, 1, 0.0}, {0, -1, s.length}, {1, 1, 0.0}, {1, -1, width}};
    const char* names[4] = {"x_low", "x_high", "y_low", "y_high"};
    for (int k = 0; k < 4; ++k) {
      Wall w = Wall::axis_plane(static_cast<int>(planes[k][0]), static_cast<int>(planes[k][1]),
                                planes[k][2]);
      w.name = names[k];
      w.material = kBottomWall;
      w.acts_on_members = false;
      w.area = (k < 2 ? width : s.length) * s.height;
      sim.walls.push_back(w);
    }
  }
}

void DirectShear::prepare() {
  const DirectShearSpec& s = spec_;
  Simulation& sim = *sim_;
  const double R = 0.5 * s.sphere_diameter;
  const double width = sim.domain.length(1);
  const double volume = free_volume();  // [m^3]
  const double r0 = 0.5 * s.d_min;
  const double r1 = 0.5 * s.d_max;
  const double r3 =
      r1 > r0 ? (std::pow(r1, 4) - std::pow(r0, 4)) / (4.0 * (r1 - r0)) : r0 * r0 * r0;
  if (s.gradation.empty() && s.zones.empty()) {
    const int n =
        static_cast<int>(std::lround(volume * (1.0 - s.porosity) / (4.0 / 3.0 * M_PI * r3)));
    require(n >= 10, "the box holds fewer than 10 particles");
    place_on_lattice(sim, n, r0, r1, {0.0, 0.0, R}, {s.length, width, R + s.height}, kSoil, s.seed);
  } else {
    // Gradation and/or zones: each zone's slice gets its share of the solid volume.
    SizeDistribution dist = s.gradation;
    if (dist.empty()) {  // uniform by number in [d_min, d_max]: mass passing ~ d^4
      for (int k = 0; k <= 16; ++k) {
        const double d = s.d_min + (s.d_max - s.d_min) * k / 16.0;
        dist.diameters.push_back(d);
        dist.passing.push_back((std::pow(d, 4) - std::pow(s.d_min, 4)) /
                               (std::pow(s.d_max, 4) - std::pow(s.d_min, 4)));
      }
      if (!(s.d_max > s.d_min)) throw std::invalid_argument("direct_shear: need d_max > d_min");
    }
    std::vector<RefinementZone> zones = s.zones;
    if (zones.empty()) zones.push_back({0.0, s.height, 1.0, false});
    for (std::size_t z = 0; z < zones.size(); ++z) {
      const RefinementZone& zone = zones[z];
      const double share = (zone.z_hi - zone.z_lo) / s.height;
      const double f3 = zone.f_s * zone.f_s * zone.f_s;
      const int n = static_cast<int>(
          std::lround(volume * share * (1.0 - s.porosity) / (M_PI / 6.0 * dist.mean_d3() * f3)));
      require(n >= 1, "zone " + std::to_string(z) + " holds no particle");
      const int material = s.zones.empty() ? kSoil : 4 + static_cast<int>(z);
      place_graded(sim, n, dist, zone.f_s, {0.0, 0.0, R + zone.z_lo},
                   {s.length, width, R + zone.z_hi}, material, s.seed + z, static_cast<int>(z));
    }
    require(sim.particles.size() - sim.clumps.members.size() >= 10,
            "the box holds fewer than 10 particles");
  }
  sim.settings.dt = s.time_step_factor * sim.critical_time_step();
  ExpansionOptions ex;
  ex.target_porosity = s.porosity;
  ex.growth_per_step = 5e-4;
  ex.max_steps = 40000;
  if (!expand_radii(sim, volume, ex))
    throw std::runtime_error("direct_shear: radius expansion did not reach the porosity");
  sim.settings.dt = s.time_step_factor * sim.critical_time_step();

  // Consolidation: servo the top wall to sigma_n.
  Wall& tw = sim.walls[kTop];
  const double r_mean = 0.5 * (r0 + r1);
  tw.control = WallControl::servo;
  tw.sigma_0 = s.sigma_n;
  tw.gain = 0.1 * 4.0 * r_mean * r_mean / (s.soil.kn_over_r * r_mean * sim.settings.dt);
  tw.max_speed = 0.5;  // [m/s]
  sim.initialise();
  long steps = 0;
  for (;;) {
    sim.run(200);
    steps += 200;
    const bool stress_ok = std::fabs(tw.sigma - s.sigma_n) < s.consolidation_tolerance * s.sigma_n;
    if (steps >= 2000 && stress_ok && sim.unbalanced_force_ratio() < 0.01) break;
    if (steps >= s.max_consolidation_steps)
      throw std::runtime_error("direct_shear: consolidation to sigma_n did not converge");
  }
  start_shear();
}

void DirectShear::start_shear() {
  Simulation& sim = *sim_;
  Wall& tw = sim.walls[kTop];
  tw.point_0 = tw.point;
  if (spec_.cns) {
    tw.control = WallControl::spring;
    tw.k_cns = spec_.k_cns;
  }
  sim.clumps.v[0] = {spec_.velocity, 0.0, 0.0};
  displacement_ = 0.0;
  direction_ = 1.0;
  phase_ = Phase::shear;
}

DirectShear::Phase DirectShear::advance(long n) {
  if (phase_ != Phase::shear) return phase_;
  Simulation& sim = *sim_;
  const double dt = sim.settings.dt;
  const double A = spec_.amplitude;
  for (long k = 0; k < n; ++k) {
    sim.step();
    displacement_ += direction_ * spec_.velocity * dt;
    if (spec_.cycles == 0) {
      if (displacement_ >= spec_.displacement) phase_ = Phase::done;
    } else if (direction_ > 0.0 && displacement_ >= A) {
      direction_ = -1.0;
    } else if (direction_ < 0.0 && displacement_ <= -A) {
      direction_ = 1.0;
      reached_negative_ = true;
    } else if (direction_ > 0.0 && reached_negative_ && displacement_ >= 0.0) {
      reached_negative_ = false;
      if (++cycles_done_ >= spec_.cycles) phase_ = Phase::done;
    }
    sim.clumps.v[0] = {direction_ * spec_.velocity, 0.0, 0.0};
    if (phase_ == Phase::done) break;
  }
  return phase_;
}

double DirectShear::free_volume() const {
  // Box between the walls less the surface spheres' union above the bottom plane (the voxel
  // union volume of the clump, symmetric about the plane through the centres).
  const Simulation& sim = *sim_;
  const double solid = 0.5 * clump_fraction_ * sim.clumps.m[0] / spec_.surface.density;
  return area_ * sim.walls[kTop].point.z - solid;
}

ShearRecord DirectShear::record() const {
  const Simulation& sim = *sim_;
  const Wall& tw = sim.walls[kTop];
  ShearRecord r;
  r.step = sim.steps();
  r.time = sim.time();
  r.displacement = displacement_;
  // The particles drag the surface against its motion: the resisting stress is -F_x / A.
  r.tau = -sim.clumps.f[0].x / area_;
  r.sigma_n = tw.sigma;
  r.dilation = phase_ == Phase::setup ? 0.0 : tw.dilation();
  r.coordination = sim.coordination();
  r.unbalanced = sim.unbalanced_force_ratio();
  const double volume = area_ * (tw.point.z - 0.0);
  r.capillary_zz = sim.capillary_stress(volume)(2, 2);
  double solid = 0.0;  // [m^3] free particles (overlaps neglected)
  for (std::size_t a = 0; a < sim.particles.size(); ++a)
    if (sim.particles.motion[a] == Motion::free)
      solid += 4.0 / 3.0 * M_PI * std::pow(sim.particles.r[a], 3);
  const double voids = free_volume() - solid;
  r.saturation = voids > 0.0 ? sim.liquid_volume() / voids : 0.0;
  return r;
}

void DirectShear::save(std::ostream& out) const {
  sim_->save(out);
  const int phase = static_cast<int>(phase_);
  out.write(reinterpret_cast<const char*>(&phase), sizeof phase);
  out.write(reinterpret_cast<const char*>(&displacement_), sizeof displacement_);
  out.write(reinterpret_cast<const char*>(&direction_), sizeof direction_);
  out.write(reinterpret_cast<const char*>(&cycles_done_), sizeof cycles_done_);
  out.write(reinterpret_cast<const char*>(&reached_negative_), sizeof reached_negative_);
  if (!out) throw std::runtime_error("direct_shear: checkpoint write failed");
}

void DirectShear::load(std::istream& in) {
  sim_->load(in);
  int phase = 0;
  in.read(reinterpret_cast<char*>(&phase), sizeof phase);
  in.read(reinterpret_cast<char*>(&displacement_), sizeof displacement_);
  in.read(reinterpret_cast<char*>(&direction_), sizeof direction_);
  in.read(reinterpret_cast<char*>(&cycles_done_), sizeof cycles_done_);
  in.read(reinterpret_cast<char*>(&reached_negative_), sizeof reached_negative_);
  if (!in || phase < 0 || phase > 2)
    throw std::runtime_error("direct_shear: truncated or corrupt checkpoint");
  for (std::size_t w = 2; w < sim_->walls.size(); ++w)
    sim_->walls[w].acts_on_members = false;  // the rigid box's side walls (not in the checkpoint)
  phase_ = static_cast<Phase>(phase);
  // A longer monotonic programme than the one checkpointed continues the shear.
  if (phase_ == Phase::done && spec_.cycles == 0 && displacement_ < spec_.displacement)
    phase_ = Phase::shear;
}

}  // namespace aspi::dem
