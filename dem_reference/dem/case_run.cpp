// Case files of aspi-dem (YAML, quantities with units) and the run loop with its output files.
#include "dem/case_run.hpp"

#include <yaml-cpp/yaml.h>

#include <unistd.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>
#include <vector>

#include "dem/case_output.hpp"
#include "dem/case_reader.hpp"
#include "dem/checkpoint_file.hpp"
#include "dem/packing.hpp"
#include "dem/pullout_case.hpp"
#include "dem/quantity.hpp"
#include "dem/run_manifest.hpp"
#include "dem/stop_signals.hpp"

namespace aspi::dem {

namespace {

namespace fs = std::filesystem;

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
    g.quantity("side", Dimension::length, s.side, true);
    g.quantity("d_min", Dimension::length, s.d_min);
    g.quantity("d_max", Dimension::length, s.d_max);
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
    g.quantity("confining_stress", Dimension::stress, s.sigma_3, true);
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

/// The triaxial run: history.csv, summary.json, first and last snapshots (no checkpoint).
int run_triaxial(const CaseSpec& c, const std::string& case_path, const fs::path& out) {
  std::set<std::string> written;
  const StopSignals signals;
  try {
    fs::create_directories(out / "snapshots");
    Triaxial tx(c.triaxial);
    tx.sim().settings.threads = c.threads;
    tx.prepare();
    const Simulation& sim = tx.sim();
    std::vector<TriaxialRecord> rows{tx.record()};
    auto snapshot = [&]() {
      char name[64];
      std::snprintf(name, sizeof name, "particles_%09ld.vtu", sim.steps());
      write_atomic(out / "snapshots" / name, vtu(sim));
      written.insert(std::string("snapshots/") + name);
    };
    snapshot();
    const long s0 = sim.steps();
    const auto t0 = std::chrono::steady_clock::now();
    while (tx.phase() == Triaxial::Phase::compression) {
      tx.advance(c.output.history_every);
      const TriaxialRecord rec = tx.record();
      if (!std::isfinite(rec.q)) {
        std::cerr << "aspi-dem run: numerical failure at step " << sim.steps() << "\n";
        return 1;
      }
      rows.push_back(rec);
      if (const int sig = StopSignals::signal_number()) {
        update_manifest(out, written, false);
        std::cerr << "aspi-dem run: interrupted by signal " << sig << " at step " << sim.steps()
                  << " (a triaxial run has no checkpoint: run it again)\n";
        return 128 + sig;
      }
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    snapshot();
    std::ostringstream h;
    h.precision(10);
    h << "step,time_s,axial_strain,volumetric_strain,sigma_1_kPa,sigma_3_kPa,q_kPa,coordination,"
         "capillary_stress_mean_kPa,degree_of_saturation\n";
    for (const auto& r : rows)
      h << r.step << ',' << r.time << ',' << r.axial_strain << ',' << r.volumetric_strain << ','
        << r.sigma_1 * 1e-3 << ',' << r.sigma_3 * 1e-3 << ',' << r.q * 1e-3 << ',' << r.coordination
        << ',' << r.capillary_mean * 1e-3 << ',' << r.saturation << '\n';
    write_atomic(out / "history.csv", h.str());
    std::size_t ip = 0;
    for (std::size_t k = 0; k < rows.size(); ++k)
      if (rows[k].q > rows[ip].q) ip = k;
    const TriaxialRecord& pk = rows[ip];
    const double phi =
        pk.sigma_1 + pk.sigma_3 > 0.0 ? std::asin(pk.q / (pk.sigma_1 + pk.sigma_3)) * kDeg : 0.0;
    const long particles = static_cast<long>(sim.particles.size());
    std::ostringstream j;
    j.precision(8);
    j << "{\n  \"kind\": \"triaxial\",\n  \"title\": \"" << c.title << "\",\n"
      << "  \"mode\": \"" << (c.triaxial.oedometric ? "oedometric" : "triaxial") << "\",\n"
      << "  \"f_s\": " << c.triaxial.f_s << ",\n"
      << "  \"capillary\": \"" << c.triaxial.capillary << "\",\n"
      << "  \"peak_deviatoric_stress_kPa\": " << pk.q * 1e-3 << ",\n"
      << "  \"axial_strain_at_peak\": " << pk.axial_strain << ",\n"
      << "  \"peak_friction_angle_deg\": " << phi << ",\n"
      << "  \"final_volumetric_strain\": " << rows.back().volumetric_strain << ",\n"
      << "  \"degree_of_saturation_at_peak\": " << pk.saturation << ",\n"
      << "  \"capillary_stress_mean_at_peak_kPa\": " << pk.capillary_mean * 1e-3 << ",\n"
      << "  \"particles\": " << particles << ",\n"
      << "  \"steps\": " << sim.steps() << ",\n"
      << "  \"time_step_s\": " << sim.settings.dt << ",\n"
      << "  \"threads\": " << c.threads << ",\n"
      << "  \"particle_steps_per_second\": "
      << (seconds > 0.0 ? particles * static_cast<double>(sim.steps() - s0) / seconds : 0.0)
      << "\n}\n";
    write_atomic(out / "summary.json", j.str());
    written.insert({"history.csv", "summary.json"});
    update_manifest(out, written, false);
  } catch (const std::invalid_argument& e) {
    std::cerr << "aspi-dem run: " << case_path << ": " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "aspi-dem run: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

/// Why `out` cannot be the output directory (empty when it can): empty, an existing file, or
/// not creatable or writable (the nearest existing folder above it is checked).
std::string output_directory_problem(const std::string& out) {
  if (out.empty()) return "--out is empty (an unset shell variable?); give a directory";
  std::error_code ec;
  if (fs::exists(out, ec) && !fs::is_directory(out, ec))
    return "--out '" + out + "' exists and is not a directory";
  fs::path existing = fs::absolute(out, ec);
  while (!existing.empty() && !fs::exists(existing, ec) && existing != existing.parent_path())
    existing = existing.parent_path();
  if (!fs::is_directory(existing, ec))
    return "--out: cannot create '" + out + "': '" + existing.string() + "' is not a directory";
  if (::access(existing.c_str(), W_OK | X_OK) != 0)
    return "--out: cannot write '" + out + "': '" + existing.string() + "' is not writable (" +
           std::strerror(errno) + ")";
  return "";
}

}  // namespace

CaseSpec read_case(const std::string& path, std::uintmax_t input_limit) {
  YAML::Node root;
  try {
    root = parse_checked_yaml(read_input_file(path, input_limit), path);
  } catch (const InputFileError& e) {
    throw CaseError(e.what());
  }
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
  if (c.kind == "triaxial") {
    read_triaxial(r, root, path, c);
    return c;
  }
  if (c.kind == "pullout") {
    read_pullout(r, root, path, c);
    return c;
  }
  DirectShearSpec& s = c.shear;
  r.integer("seed", s.seed);
  {
    Reader g = r.child("specimen", true);
    g.quantity("length", Dimension::length, s.length, true);
    g.quantity("width", Dimension::length, s.width, true);
    g.quantity("height", Dimension::length, s.height, true);
    g.quantity("d_min", Dimension::length, s.d_min, true);
    g.quantity("d_max", Dimension::length, s.d_max, true);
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
      z.quantity("from", Dimension::length, zone.z_lo, true);
      z.quantity("to", Dimension::length, zone.z_hi, true);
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
    g.quantity("sphere_diameter", Dimension::length, s.sphere_diameter, true);
    g.number("roughness", s.roughness, true);
    g.quantity("across_spacing", Dimension::length, s.across_spacing);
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
    g.quantity("normal_stress", Dimension::stress, s.sigma_n, true);
    g.quantity("cns_stiffness", Dimension::stress_gradient, s.k_cns, s.cns);
    g.quantity("velocity", Dimension::velocity, s.velocity);
    g.quantity("displacement", Dimension::length, s.displacement);
    g.integer("cycles", s.cycles);
    g.quantity("amplitude", Dimension::length, s.amplitude);
    g.finish();
  }
  {
    Reader g = r.child("numerics");
    g.number("damping", s.damping);
    g.quantity("gravity", Dimension::acceleration, s.gravity);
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
  return c;
}

int run_case(const std::string& case_path, const std::string& out_dir, bool resume, int threads,
             std::uintmax_t input_limit) {
  CaseSpec c;
  try {
    c = read_case(case_path, input_limit);
  } catch (const CaseError& e) {
    std::cerr << "aspi-dem run: " << e.what() << "\n";
    return 2;
  }
  if (const std::string problem = output_directory_problem(out_dir); !problem.empty()) {
    std::cerr << "aspi-dem run: " << problem << "\n";
    return 2;
  }
  if (threads > 0) c.threads = threads;
  const fs::path out(out_dir);
  if (c.kind == "triaxial") {
    if (resume) {
      std::cerr << "aspi-dem run: --resume is not available for kind: triaxial\n";
      return 2;
    }
    return run_triaxial(c, case_path, out);
  }
  if (c.kind == "pullout") return run_pullout(c, case_path, out_dir, resume);
  const fs::path ckpt = out / "checkpoint.bin";
  std::vector<ShearRecord> rows;
  std::vector<std::pair<double, std::string>> snaps;  // (time, file) for the .pvd
  std::set<std::string> written;                      // for the manifest
  const StopSignals signals;
  try {
    DirectShear ds(c.shear);
    ds.sim().settings.threads = c.threads;
    double porosity_0 = 0.0;
    if (resume) {
      std::istringstream in;
      try {
        in.str(read_checked_checkpoint(ckpt));
      } catch (const std::invalid_argument& e) {
        std::cerr << "aspi-dem run: " << e.what() << "\n";
        return 2;
      }
      ds.load(in);
      get_history(in, rows, porosity_0);
      ds.sim().settings.threads = c.threads;
      if (ds.phase() != DirectShear::Phase::shear && fs::exists(out / "summary.json")) {
        // Finished before: its outputs stand as they are (rewriting them would time no steps).
        std::cerr << "aspi-dem run: the run in " << out.string()
                  << " had finished; its outputs are unchanged\n";
        return 0;
      }
    } else {
      ds.prepare();
      porosity_0 = porosity_0 == 0.0 ? 1.0 : porosity_0;
    }
    const Simulation& sim = ds.sim();
    if (!resume) {
      double vs = 0.0;
      for (std::size_t a = 0; a < sim.particles.size(); ++a)
        if (sim.particles.motion[a] == Motion::free)
          vs += 4.0 / 3.0 * M_PI * std::pow(sim.particles.r[a], 3);
      const double v = ds.free_volume();
      porosity_0 = 1.0 - vs / v;
      rows.push_back(ds.record());
    }
    fs::create_directories(out / "snapshots");
    auto checkpoint = [&]() {
      std::ostringstream body;
      ds.save(body);
      put_history(body, rows, porosity_0);
      write_checked_checkpoint(ckpt, body.str());
      written.insert("checkpoint.bin");
    };
    auto snapshot = [&]() {
      char name[64];
      std::snprintf(name, sizeof name, "particles_%09ld.vtu", sim.steps());
      write_atomic(out / "snapshots" / name, vtu(sim));
      written.insert(std::string("snapshots/") + name);
    };
    snapshot();
    const long particles = static_cast<long>(sim.particles.size());
    long shear_steps = 0;
    long last_ckpt = sim.steps();
    long last_snap = sim.steps();
    const auto t0 = std::chrono::steady_clock::now();
    while (ds.phase() == DirectShear::Phase::shear) {
      const long s0 = sim.steps();
      ds.advance(c.output.history_every);
      shear_steps += sim.steps() - s0;
      const ShearRecord rec = ds.record();
      if (!std::isfinite(rec.tau) || !std::isfinite(rec.sigma_n) || !std::isfinite(rec.dilation)) {
        std::cerr << "aspi-dem run: numerical failure at step " << sim.steps()
                  << " (shear or normal stress is not finite)\n";
        return 1;
      }
      rows.push_back(rec);
      if (c.output.snapshot_every > 0 && sim.steps() - last_snap >= c.output.snapshot_every) {
        snapshot();
        last_snap = sim.steps();
      }
      if (sim.steps() - last_ckpt >= c.output.checkpoint_every) {
        checkpoint();
        last_ckpt = sim.steps();
      }
      if (const int sig = StopSignals::signal_number()) {
        checkpoint();
        update_manifest(out, written, resume);
        std::cerr << "aspi-dem run: interrupted by signal " << sig << " at step " << sim.steps()
                  << ", checkpointed to " << ckpt.string() << "; continue with `aspi-dem run "
                  << case_path << " --out " << out_dir << " --resume`\n";
        return 128 + sig;
      }
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    checkpoint();
    snapshot();

    std::ostringstream h;
    h.precision(10);
    h << "step,time_s,displacement_mm,shear_stress_kPa,normal_stress_kPa,dilation_mm,"
         "friction_angle_deg,coordination,unbalanced_force_ratio,capillary_stress_zz_kPa,"
         "degree_of_saturation\n";
    for (const auto& r : rows)
      h << r.step << ',' << r.time << ',' << r.displacement * 1e3 << ',' << r.tau * 1e-3 << ','
        << r.sigma_n * 1e-3 << ',' << r.dilation * 1e3 << ','
        << (r.sigma_n > 0.0 ? std::atan(r.tau / r.sigma_n) * kDeg : 0.0) << ',' << r.coordination
        << ',' << r.unbalanced << ',' << r.capillary_zz * 1e-3 << ',' << r.saturation << '\n';
    write_atomic(out / "history.csv", h.str());

    // Peak over the whole programme, critical state as the mean of the last fifth of the rows.
    double peak = -90.0;
    double max_dilation = 0.0;
    for (const auto& r : rows) {
      if (r.sigma_n > 0.0) peak = std::max(peak, std::atan(r.tau / r.sigma_n) * kDeg);
      max_dilation = std::max(max_dilation, r.dilation);
    }
    double crit = 0.0;
    const std::size_t from = rows.size() - std::max<std::size_t>(1, rows.size() / 5);
    for (std::size_t k = from; k < rows.size(); ++k)
      crit += rows[k].sigma_n > 0.0 ? std::atan(rows[k].tau / rows[k].sigma_n) * kDeg : 0.0;
    crit /= static_cast<double>(rows.size() - from);
    std::ostringstream j;
    j.precision(8);
    j << "{\n  \"kind\": \"direct_shear\",\n  \"title\": \"" << c.title << "\",\n"
      << "  \"boundary\": \"" << (c.shear.rigid_walls ? "rigid" : "periodic") << "\",\n"
      << "  \"control\": \"" << (c.shear.cns ? "cns" : "cnl") << "\",\n"
      << "  \"peak_friction_angle_deg\": " << peak << ",\n"
      << "  \"critical_friction_angle_deg\": " << crit << ",\n"
      << "  \"max_dilation_mm\": " << max_dilation * 1e3 << ",\n"
      << "  \"roughness_Rn\": " << ds.roughness() << ",\n"
      << "  \"sphere_spacing_mm\": " << ds.spacing() * 1e3 << ",\n"
      << "  \"sphere_spacing_across_mm\": " << ds.spacing_across() * 1e3 << ",\n"
      << "  \"porosity_after_consolidation\": " << porosity_0 << ",\n"
      << "  \"cycles_done\": " << ds.cycles_done() << ",\n"
      << "  \"capillary\": \"" << c.shear.capillary << "\",\n"
      << "  \"degree_of_saturation_final\": " << rows.back().saturation << ",\n"
      << "  \"particles\": " << particles << ",\n"
      << "  \"steps\": " << sim.steps() << ",\n"
      << "  \"time_step_s\": " << sim.settings.dt << ",\n"
      << "  \"threads\": " << c.threads << ",\n"
      << "  \"particle_steps_per_second\": ";
    // No step timed (a finished run resumed for its missing outputs): no rate to report.
    if (shear_steps > 0 && seconds > 0.0)
      j << particles * static_cast<double>(shear_steps) / seconds;
    else
      j << "null";
    j << "\n}\n";
    write_atomic(out / "summary.json", j.str());
    written.insert({"history.csv", "summary.json", "particles.pvd"});
    // Stale snapshots of an earlier run go before the collection lists the folder.
    update_manifest(out, written, resume);

    write_pvd(out);
  } catch (const std::invalid_argument& e) {
    std::cerr << "aspi-dem run: " << case_path << ": " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "aspi-dem run: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace aspi::dem
