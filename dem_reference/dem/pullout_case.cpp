// The pull-out section of `kind: pullout` case files (the thesis' Chapter 7 model).
#include "dem/pullout_case.hpp"

#include <cmath>
#include <string>

namespace aspi::dem {

namespace {
constexpr double kDeg = 180.0 / M_PI;
}  // namespace

void read_pullout(Reader& r, const YAML::Node& root, const std::string& path, CaseSpec& c) {
  PulloutSpec& s = c.pullout;
  r.integer("seed", s.seed);
  {
    Reader g = r.child("pipe", true);
    g.quantity("diameter", dim::length, s.pipe_diameter, true);
    g.quantity("sphere_diameter", dim::length, s.sphere_diameter);
    g.number("roughness", s.roughness, true);
    g.quantity("circumferential_spacing", dim::angle, s.circumferential_spacing);
    s.pipe.name = "pipe";
    s.pipe.density = 7930.0;  // steel (the thesis' pipe)
    s.pipe.kn_over_r = 300e6;
    s.pipe.friction_angle = 20.0 / kDeg;
    s.pipe.rolling_stiffness = 0.7;
    s.pipe.rolling_strength = 0.8;
    read_material(g.child("material"), s.pipe);
    g.finish();
  }
  {
    Reader g = r.child("specimen", true);
    g.quantity("width", dim::length, s.width);
    g.quantity("height", dim::length, s.height);
    g.quantity("pipe_centre_height", dim::length, s.pipe_centre_height);
    g.quantity("period", dim::length, s.period);
    g.quantity("d_min", dim::length, s.d_min);
    g.quantity("d_max", dim::length, s.d_max);
    g.number("porosity", s.porosity);
    g.quantity("top_bottom_friction", dim::angle, s.top_friction);
    // zones: [{f_s: 4, thickness: 24 mm}, ...] innermost first; the last fills the rest.
    const YAML::Node zones = g.sequence("zones");
    if (!zones || zones.size() == 0)
      g.fail(root["specimen"], "specimen.zones", "missing (at least one refinement zone)");
    for (std::size_t k = 0; k < zones.size(); ++k) {
      const std::string key = "specimen.zones[" + std::to_string(k) + "]";
      Reader z = g.child_of(zones[k], key);
      PulloutZone zone;
      z.number("f_s", zone.f_s, true);
      z.quantity("thickness", dim::length, zone.thickness, k + 1 < zones.size());
      std::string scale = "true";
      z.text("scale_surface_tension", scale);
      if (scale != "true" && scale != "false")
        z.fail(zones[k]["scale_surface_tension"], key + ".scale_surface_tension",
               "must be true or false");
      zone.scale_surface_tension = scale == "true";
      z.finish();
      if (!(zone.f_s > 0.0) || (k + 1 < zones.size() && !(zone.thickness > 0.0)))
        g.fail(zones[k], key, "need f_s > 0 and thickness > 0");
      s.zones.push_back(zone);
    }
    g.finish();
  }
  s.soil.name = "soil";
  s.soil.friction_angle = 22.0 / kDeg;
  s.soil.rolling_stiffness = 0.8;
  s.soil.rolling_strength = 0.8;
  read_material(r.child("soil"), s.soil);
  {
    Reader g = r.child("loading", true);
    g.quantity("nominal_pressure", dim::pressure, s.nominal_pressure, true);
    g.quantity("unit_weight", dim::unit_weight, s.unit_weight, true);
    g.quantity("crown_depth", dim::length, s.crown_depth, true);
    g.quantity("pull_velocity", dim::velocity, s.pull_velocity);
    g.quantity("pull_displacement", dim::length, s.pull_displacement);
    g.finish();
  }
  {
    Reader g = r.child("equilibrium");
    g.number("unbalanced_force", s.unbalanced_limit);
    g.quantity("top_wall_speed", dim::velocity, s.wall_speed_limit);
    g.integer("min_steps", s.min_equilibrium_steps);
    g.integer("max_steps", s.max_equilibrium_steps);
    g.finish();
  }
  read_capillary(r, root, s.capillary, s.suction, s.bridge_volume, s.contact_angle);
  {
    Reader g = r.child("numerics");
    g.number("damping", s.damping);
    g.quantity("gravity", dim::acceleration, s.gravity);
    g.number("time_step_factor", s.time_step_factor);
    g.number("pull_time_step_factor", s.pull_time_step_factor);
    g.finish();
  }
  {
    Reader g = r.child("output");
    g.integer("history_every", c.output.history_every);
    g.integer("snapshot_every", c.output.snapshot_every);
    g.integer("checkpoint_every", c.output.checkpoint_every);
    g.quantity("progress_every", dim::time, c.output.progress_every);
    g.finish();
    if (c.output.history_every < 1) throw CaseError(path + ": output.history_every must be >= 1");
  }
  r.finish();
  try {
    Pullout probe(s);  // geometry and loading checks before any output is written
  } catch (const std::invalid_argument& e) {
    throw CaseError(path + ": " + e.what());
  }
}

}  // namespace aspi::dem
