// Walled triaxial / oedometric compression (docs/theory.md section 8, capillary scaling-law check).
#include "dem/triaxial.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

namespace aspi::dem {

namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("triaxial: " + what);
}

// Walls: 0 x-, 1 x+, 2 y-, 3 y+, 4 bottom z-, 5 top z+.
constexpr int kTop = 5;
constexpr int kBottom = 4;

}  // namespace

Triaxial::Triaxial(const TriaxialSpec& s) : spec_(s) {
  require(s.side > 0.0, "side must be > 0");
  require(s.f_s > 0.0, "f_s must be > 0");
  require(s.gradation.empty() ? (s.d_min > 0.0 && s.d_max > s.d_min) : true,
          "need 0 < d_min < d_max");
  if (!s.gradation.empty()) s.gradation.validate();
  require(s.porosity > 0.3 && s.porosity < 0.6, "porosity must be in (0.3, 0.6)");
  require(s.sigma_3 > 0.0, "confining_stress must be > 0");
  require(s.strain_rate > 0.0, "strain_rate must be > 0");
  require(s.axial_strain > 0.0 && s.axial_strain < 0.5, "axial_strain must be in (0, 0.5)");
  require(s.time_step_factor > 0.0 && s.time_step_factor <= kMaxTimeStepFactor,
          "time_step_factor must be in (0, 2.5]");
  ContactLawSpec law;
  if (s.soil.rolling_strength > 0.0) law.rolling = "epp";
  set_capillary(law, s.capillary, s.contact_angle, s.suction, s.bridge_volume);
  Material wall = s.soil;
  wall.name = "wall";
  wall.friction_angle = 0.0;  // frictionless platens and sides
  // Wet platens: bridges to the walls carry the soil's gamma_t (mirror-pair rule).
  Domain dom{{0.0, 0.0, 0.0}, {s.side, s.side, s.side}, {false, false, false}};
  Settings set;
  set.local_damping = s.damping;
  sim_ = std::make_unique<Simulation>(law, std::vector<Material>{s.soil, wall}, dom, set);
  for (int axis = 0; axis < 3; ++axis)
    for (int side : {1, -1}) {
      Wall w = Wall::axis_plane(axis, side, side > 0 ? 0.0 : s.side);
      w.name = std::string(1, "xyz"[axis]) + (side > 0 ? "-" : "+");
      w.material = 1;
      sim_->walls.push_back(w);
    }
}

double Triaxial::box_volume() const {
  const auto& w = sim_->walls;
  return (w[1].point.x - w[0].point.x) * (w[3].point.y - w[2].point.y) *
         (w[5].point.z - w[4].point.z);
}

void Triaxial::update_areas() {
  auto& w = sim_->walls;
  const double lx = w[1].point.x - w[0].point.x;
  const double ly = w[3].point.y - w[2].point.y;
  const double lz = w[5].point.z - w[4].point.z;
  w[0].area = w[1].area = ly * lz;
  w[2].area = w[3].area = lx * lz;
  w[4].area = w[5].area = lx * ly;
}

void Triaxial::prepare() {
  const TriaxialSpec& s = spec_;
  Simulation& sim = *sim_;
  const double L = s.side;
  const double volume = L * L * L;
  SizeDistribution dist = s.gradation;
  if (dist.empty()) {  // uniform by number in [d_min, d_max]: mass passing ~ d^4
    for (int k = 0; k <= 16; ++k) {
      const double d = s.d_min + (s.d_max - s.d_min) * k / 16.0;
      dist.diameters.push_back(d);
      dist.passing.push_back((std::pow(d, 4) - std::pow(s.d_min, 4)) /
                             (std::pow(s.d_max, 4) - std::pow(s.d_min, 4)));
    }
  }
  const double f3 = s.f_s * s.f_s * s.f_s;
  const int n = static_cast<int>(
      std::lround(volume * (1.0 - s.porosity) / (M_PI / 6.0 * dist.mean_d3() * f3)));
  require(n >= 20, "the box holds fewer than 20 particles");
  place_graded(sim, n, dist, s.f_s, {0.0, 0.0, 0.0}, {L, L, L}, 0, s.seed, 0);
  sim.settings.dt = s.time_step_factor * sim.critical_time_step();
  ExpansionOptions ex;
  ex.target_porosity = s.porosity;
  ex.growth_per_step = 5e-4;
  ex.max_steps = 60000;
  update_areas();
  if (!expand_radii(sim, volume, ex))
    throw std::runtime_error("triaxial: radius expansion did not reach the porosity");
  sim.settings.dt = s.time_step_factor * sim.critical_time_step();
  const double r_mean = 0.25 * s.f_s * (dist.diameters.front() + dist.d_max());
  for (auto& w : sim.walls) {
    w.control = WallControl::servo;
    w.sigma_0 = s.sigma_3;
    w.gain = 0.1 * 4.0 * r_mean * r_mean / (s.soil.kn_over_r * r_mean * sim.settings.dt);
    w.max_speed = 0.05 * L / (1000.0 * sim.settings.dt);  // [m/s] 5 % of L per 1000 steps
  }
  sim.initialise();
  long steps = 0;
  for (;;) {
    for (int k = 0; k < 200; ++k) {
      update_areas();
      sim.step();
    }
    steps += 200;
    bool ok = true;
    for (const auto& w : sim.walls)
      ok = ok && std::fabs(w.sigma - s.sigma_3) < s.consolidation_tolerance * s.sigma_3;
    if (steps >= 2000 && ok && sim.unbalanced_force_ratio() < 0.01) break;
    if (steps >= s.max_consolidation_steps)
      throw std::runtime_error("triaxial: consolidation to sigma_3 did not converge");
  }
  auto& w = sim.walls;
  h0_ = w[kTop].point.z - w[kBottom].point.z;
  v0_ = box_volume();
  w[kBottom].control = WallControl::prescribed;
  w[kBottom].velocity = {};
  w[kTop].control = WallControl::prescribed;
  w[kTop].velocity = {0.0, 0.0, -s.strain_rate * h0_};
  if (s.oedometric)
    for (int k = 0; k < 4; ++k) {
      w[k].control = WallControl::prescribed;
      w[k].velocity = {};
    }
  phase_ = Phase::compression;
}

Triaxial::Phase Triaxial::advance(long n) {
  if (phase_ != Phase::compression) return phase_;
  Simulation& sim = *sim_;
  for (long k = 0; k < n; ++k) {
    update_areas();
    sim.step();
    const double h = sim.walls[kTop].point.z - sim.walls[kBottom].point.z;
    if ((h0_ - h) / h0_ >= spec_.axial_strain) {
      phase_ = Phase::done;
      break;
    }
  }
  return phase_;
}

TriaxialRecord Triaxial::record() const {
  const Simulation& sim = *sim_;
  const auto& w = sim.walls;
  TriaxialRecord r;
  r.step = sim.steps();
  r.time = sim.time();
  const double h = w[kTop].point.z - w[kBottom].point.z;
  const double v = box_volume();
  r.axial_strain = h0_ > 0.0 ? (h0_ - h) / h0_ : 0.0;
  r.volumetric_strain = v0_ > 0.0 ? 1.0 - v / v0_ : 0.0;
  r.sigma_1 = 0.5 * (w[kTop].sigma + w[kBottom].sigma);
  r.sigma_3 = 0.25 * (w[0].sigma + w[1].sigma + w[2].sigma + w[3].sigma);
  r.q = r.sigma_1 - r.sigma_3;
  r.coordination = sim.coordination();
  r.capillary_mean = sim.capillary_stress(v).trace() / 3.0;
  double solid = 0.0;
  for (std::size_t a = 0; a < sim.particles.size(); ++a)
    solid += 4.0 / 3.0 * M_PI * std::pow(sim.particles.r[a], 3);
  r.saturation = v > solid ? sim.liquid_volume() / (v - solid) : 0.0;
  return r;
}

}  // namespace aspi::dem
