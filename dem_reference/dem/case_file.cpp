// The case files of aspi-dem: the top-level keys, the direct shear and triaxial sections and the
// size checks made before anything is placed (the pull-out section is pullout_case.cpp).
#include "dem/case_file.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "dem/case_reader.hpp"
#include "dem/packing.hpp"
#include "dem/pullout_case.hpp"

namespace aspi::dem {

namespace {

constexpr double kDeg = 180.0 / M_PI;

/// Particles a case may hold before anything is placed: the specimen's memory and every step's
/// cost grow with them. 2e6 is about a hundred times the largest stored case (23 351).
constexpr double kMaxParticles = 2e6;

/// [m^3] mean cube of the diameter of the size distribution prepare() samples: the gradation,
/// or uniform by number in [d_min, d_max].
double mean_d3(const SizeDistribution& gradation, double d_min, double d_max) {
  if (!gradation.empty()) return gradation.mean_d3();
  if (!(d_max > d_min)) return d_min * d_min * d_min;
  return (std::pow(d_max, 4) - std::pow(d_min, 4)) / (4.0 * (d_max - d_min));
}

/// Refuses a specimen that would hold more than kMaxParticles: its solid volume over the mean
/// particle volume (each refinement zone with f_s^3 fewer), as prepare() counts them, plus the
/// surface spheres of a direct shear box (`surface` of them).
void check_particles(Reader& r, const YAML::Node& at, const std::string& key, double volume,
                     double porosity, double d3, double per_volume, double surface) {
  const double n = volume * (1.0 - porosity) / (M_PI / 6.0 * d3) * per_volume + surface;
  if (!std::isfinite(n) || n > kMaxParticles) {
    char text[200];
    std::snprintf(text, sizeof text,
                  "the specimen would hold about %.3g particles; at most %.3g are allowed "
                  "(larger d_min and d_max, a coarser gradation or a smaller box)",
                  n, kMaxParticles);
    r.fail(at, key, text);
  }
}

/// Time steps a case may take in its shear or compression phase: each costs a pass over every
/// particle. 1e7 is about thirty times the longest stored case (298 444).
constexpr double kMaxSteps = 1e7;

/// [s] the time step prepare() will take: time_step_factor times Simulation::critical_time_step,
/// 0.2 sqrt(m / k) of the smallest particle (diameter `d_smallest`, m = rho 4/3 pi r^3,
/// k = kn_over_r r).
double time_step_estimate(const Material& soil, double d_smallest, double factor) {
  const double r = 0.5 * d_smallest;
  return factor * 0.2 * r * std::sqrt(4.0 / 3.0 * M_PI * soil.density / soil.kn_over_r);
}

/// Refuses a loading programme of more than kMaxSteps time steps (`travel` over `rate` in steps
/// of `dt`), at the smallest particle's key, which sets the time step.
void check_steps(Reader& r, const YAML::Node& at, const std::string& key, double steps, double dt) {
  if (!std::isfinite(steps) || steps > kMaxSteps) {
    char text[240];
    std::snprintf(text, sizeof text,
                  "the loading would take about %.3g time steps of %.3g s (set by the smallest "
                  "particle); at most %.3g are allowed (larger particles, a shorter or faster "
                  "loading)",
                  steps, dt, kMaxSteps);
    r.fail(at, key, text);
  }
}

void read_triaxial(Reader& r, const YAML::Node& root, const std::string& path, CaseSpec& c) {
  TriaxialSpec& s = c.triaxial;
  r.integer("seed", s.seed);
  {
    Reader g = r.child("specimen", true);
    g.quantity("side", dim::length, s.side, true);
    g.quantity("d_min", dim::length, s.d_min);
    g.quantity("d_max", dim::length, s.d_max);
    g.number("f_s", s.f_s);
    g.number("porosity", s.porosity);
    read_gradation(g, s.gradation);
    g.finish();
    if (s.side > 0.0 && (s.gradation.empty() ? s.d_min > 0.0 && s.d_max > s.d_min : true) &&
        s.f_s > 0.0)
      check_particles(r, root["specimen"], "specimen", s.side * s.side * s.side, s.porosity,
                      mean_d3(s.gradation, s.d_min, s.d_max), 1.0 / (s.f_s * s.f_s * s.f_s), 0.0);
  }
  s.soil.name = "soil";
  s.soil.friction_angle = 22.0 / kDeg;
  s.soil.rolling_stiffness = 0.8;
  s.soil.rolling_strength = 0.8;
  read_material(r.child("soil"), s.soil);
  {
    Reader g = r.child("loading", true);
    g.quantity("confining_stress", dim::pressure, s.sigma_3, true);
    std::string mode = "triaxial";
    g.text("mode", mode);
    if (mode != "triaxial" && mode != "oedometric")
      g.fail(root["loading"]["mode"], "loading.mode", "must be triaxial or oedometric");
    s.oedometric = mode == "oedometric";
    double rate = s.strain_rate;
    g.number("strain_rate_per_s", rate);
    s.strain_rate = rate;
    g.number("axial_strain", s.axial_strain);
    g.finish();
  }
  read_capillary(r, root, s.capillary, s.suction, s.bridge_volume, s.contact_angle);
  {
    Reader g = r.child("numerics");
    g.number("damping", s.damping);
    g.number("time_step_factor", s.time_step_factor);
    g.finish();
  }
  {
    Reader g = r.child("output");
    g.integer("history_every", c.output.history_every);
    g.integer("snapshot_every", c.output.snapshot_every);
    g.finish();
    if (c.output.history_every < 1) throw CaseError(path + ": output.history_every must be >= 1");
  }
  r.finish();
  {
    const double d_small = s.gradation.empty() ? s.d_min : s.gradation.diameters.front();
    const double dt = time_step_estimate(s.soil, d_small * s.f_s, s.time_step_factor);
    if (dt > 0.0 && s.strain_rate > 0.0)
      check_steps(r, s.gradation.empty() ? root["specimen"]["d_min"] : root["specimen"],
                  s.gradation.empty() ? "specimen.d_min" : "specimen",
                  s.axial_strain / (s.strain_rate * dt), dt);
  }
  try {
    Triaxial probe(s);
  } catch (const std::invalid_argument& e) {
    throw CaseError(path + ": " + e.what());
  }
}

/// The direct shear keys (after kind, title, threads) into c.shear and c.output.
void read_direct_shear(Reader& r, const YAML::Node& root, const std::string& path, CaseSpec& c) {
  DirectShearSpec& s = c.shear;
  r.integer("seed", s.seed);
  {
    Reader g = r.child("specimen", true);
    g.quantity("length", dim::length, s.length, true);
    g.quantity("width", dim::length, s.width, true);
    g.quantity("height", dim::length, s.height, true);
    g.quantity("d_min", dim::length, s.d_min, true);
    g.quantity("d_max", dim::length, s.d_max, true);
    g.number("porosity", s.porosity);
    std::string boundary = "periodic";
    g.text("boundary", boundary);
    if (boundary != "periodic" && boundary != "rigid")
      g.fail(root["specimen"]["boundary"], "specimen.boundary", "must be periodic or rigid");
    s.rigid_walls = boundary == "rigid";
    read_gradation(g, s.gradation);
    // zones: [{from: 0 mm, to: 10 mm, f_s: 1, scale_surface_tension: true}, ...]
    const YAML::Node zones = g.sequence("zones");
    for (std::size_t k = 0; zones && k < zones.size(); ++k) {
      const std::string key = "specimen.zones[" + std::to_string(k) + "]";
      Reader z = g.child_of(zones[k], key);
      RefinementZone zone;
      z.quantity("from", dim::length, zone.z_lo, true);
      z.quantity("to", dim::length, zone.z_hi, true);
      z.number("f_s", zone.f_s, true);
      std::string scale = "true";
      z.text("scale_surface_tension", scale);
      if (scale != "true" && scale != "false")
        z.fail(zones[k]["scale_surface_tension"], key + ".scale_surface_tension",
               "must be true or false");
      zone.scale_surface_tension = scale == "true";
      z.finish();
      if (!(zone.f_s > 0.0) || !(zone.z_hi > zone.z_lo) || zone.z_lo < 0.0 ||
          zone.z_hi > s.height * (1.0 + 1e-12))
        g.fail(zones[k], key, "need f_s > 0 and 0 <= from < to <= specimen height");
      s.zones.push_back(zone);
    }
    g.finish();
  }
  read_capillary(r, root, s.capillary, s.suction, s.bridge_volume, s.contact_angle);
  s.soil.name = "soil";
  s.soil.friction_angle = 22.0 / kDeg;
  s.soil.rolling_stiffness = 0.8;
  s.soil.rolling_strength = 0.8;
  read_material(r.child("soil"), s.soil);
  {
    Reader g = r.child("interface", true);
    g.quantity("sphere_diameter", dim::length, s.sphere_diameter, true);
    g.number("roughness", s.roughness, true);
    g.quantity("across_spacing", dim::length, s.across_spacing);
    s.surface.name = "surface";
    s.surface.kn_over_r = 300e6;
    s.surface.friction_angle = 20.0 / kDeg;
    s.surface.rolling_stiffness = 0.7;
    s.surface.rolling_strength = 0.8;
    read_material(g.child("material"), s.surface);
    g.finish();
  }
  {
    Reader g = r.child("loading", true);
    std::string control = "cnl";
    g.text("control", control);
    if (control != "cnl" && control != "cns")
      g.fail(root["loading"]["control"], "loading.control", "must be cnl or cns");
    s.cns = control == "cns";
    g.quantity("normal_stress", dim::pressure, s.sigma_n, true);
    g.quantity("cns_stiffness", dim::stiffness_per_area, s.k_cns, s.cns);
    g.quantity("velocity", dim::velocity, s.velocity);
    g.quantity("displacement", dim::length, s.displacement);
    g.integer("cycles", s.cycles);
    g.quantity("amplitude", dim::length, s.amplitude);
    g.finish();
  }
  {
    Reader g = r.child("numerics");
    g.number("damping", s.damping);
    g.quantity("gravity", dim::acceleration, s.gravity);
    g.number("time_step_factor", s.time_step_factor);
    g.finish();
  }
  {
    Reader g = r.child("output");
    g.integer("history_every", c.output.history_every);
    g.integer("snapshot_every", c.output.snapshot_every);
    g.integer("checkpoint_every", c.output.checkpoint_every);
    g.finish();
    if (c.output.history_every < 1) throw CaseError(path + ": output.history_every must be >= 1");
  }
  r.finish();
  if (s.d_min > 0.0 && s.d_max >= s.d_min && s.length > 0.0 && s.width > 0.0 && s.height > 0.0) {
    double per_volume = 0.0;  // the zones' shares of the height over their f_s^3
    for (const RefinementZone& z : s.zones)
      per_volume += (z.z_hi - z.z_lo) / s.height / (z.f_s * z.f_s * z.f_s);
    if (s.zones.empty()) per_volume = 1.0;
    // Surface spheres: spacing dl from the roughness rise 2 R_n d50 (DirectShear's rule).
    const double d50 = 0.5 * (s.d_min + s.d_max);
    const double D = s.sphere_diameter;
    const double rise = 2.0 * s.roughness * d50;
    double surface = 0.0;
    if (D > 0.0 && rise > 0.0 && rise < D) {
      const double dl = std::sqrt(D * D - (D - rise) * (D - rise));
      const double dy = s.across_spacing > 0.0 ? s.across_spacing : dl;
      surface = (s.length / dl) * (s.width / dy);
    }
    check_particles(r, root["specimen"]["d_min"], "specimen.d_min", s.length * s.width * s.height,
                    s.porosity, mean_d3(s.gradation, s.d_min, s.d_max), per_volume, surface);
    double f_min = s.zones.empty() ? 1.0 : s.zones.front().f_s;
    for (const RefinementZone& z : s.zones) f_min = std::min(f_min, z.f_s);
    const double d_small = (s.gradation.empty() ? s.d_min : s.gradation.diameters.front()) * f_min;
    const double dt = time_step_estimate(s.soil, d_small, s.time_step_factor);
    const double travel = s.cycles > 0 ? 4.0 * s.amplitude * s.cycles : s.displacement;
    if (dt > 0.0 && s.velocity > 0.0)
      check_steps(r, root["specimen"]["d_min"], "specimen.d_min", travel / (s.velocity * dt), dt);
  }
  try {
    DirectShear probe(s);  // checks the geometry and loading before any output is written
  } catch (const std::invalid_argument& e) {
    throw CaseError(path + ": " + e.what());
  }
}

}  // namespace

CaseSpec read_case(const std::string& path, std::uintmax_t input_limit) {
  const YAML::Node root = load_case_yaml(path, input_limit);
  if (!root) throw CaseError(path + ": empty case file");
  Reader r(root, path, "");
  CaseSpec c;
  r.text("kind", c.kind, true);
  if (c.kind != "direct_shear" && c.kind != "triaxial" && c.kind != "pullout")
    r.fail(root["kind"], "kind",
           "unknown kind '" + c.kind + "' (known: direct_shear, triaxial, pullout)");
  r.text("title", c.title);
  r.integer("threads", c.threads);
  if (c.threads < 1) r.fail(root["threads"], "threads", "must be >= 1");
  if (c.kind == "triaxial")
    read_triaxial(r, root, path, c);
  else if (c.kind == "pullout")
    read_pullout(r, root, path, c);
  else
    read_direct_shear(r, root, path, c);
  return c;
}

}  // namespace aspi::dem
