// Case files of aspi-dem (YAML, quantities with units) and the run loop with its output files.
#include "dem/case_run.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>
#include <vector>

#include "dem/case_output.hpp"
#include "dem/case_reader.hpp"
#include "dem/packing.hpp"
#include "dem/pullout_case.hpp"
#include "dem/quantity.hpp"

namespace aspi::dem {

namespace {

namespace fs = std::filesystem;

constexpr double kDeg = 180.0 / M_PI;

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
  try {
    Triaxial probe(s);
  } catch (const std::invalid_argument& e) {
    throw CaseError(path + ": " + e.what());
  }
}

/// The triaxial run: history.csv, summary.json, first and last snapshots (no checkpoint).
int run_triaxial(const CaseSpec& c, const std::string& case_path, const fs::path& out) {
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
  } catch (const std::invalid_argument& e) {
    std::cerr << "aspi-dem run: " << case_path << ": " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "aspi-dem run: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace

CaseSpec read_case(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw CaseError(path + ": cannot open the case file");
  } catch (const YAML::ParserException& e) {
    throw CaseError(path + ":" + std::to_string(e.mark.line + 1) + ":" +
                    std::to_string(e.mark.column + 1) + ": YAML syntax: " + e.msg);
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
  try {
    DirectShear probe(s);  // checks the geometry and loading before any output is written
  } catch (const std::invalid_argument& e) {
    throw CaseError(path + ": " + e.what());
  }
  return c;
}

int run_case(const std::string& case_path, const std::string& out_dir, bool resume, int threads) {
  CaseSpec c;
  try {
    c = read_case(case_path);
  } catch (const CaseError& e) {
    std::cerr << "aspi-dem run: " << e.what() << "\n";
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
  try {
    fs::create_directories(out / "snapshots");
    DirectShear ds(c.shear);
    ds.sim().settings.threads = c.threads;
    double porosity_0 = 0.0;
    if (resume) {
      std::ifstream in(ckpt, std::ios::binary);
      if (!in) {
        std::cerr << "aspi-dem run: --resume: no checkpoint " << ckpt << "\n";
        return 2;
      }
      ds.load(in);
      std::uint64_t n = 0;
      in.read(reinterpret_cast<char*>(&n), sizeof n);
      if (!in || n > (1ULL << 30)) throw std::runtime_error("checkpoint: corrupt history");
      rows.resize(n);
      in.read(reinterpret_cast<char*>(rows.data()),
              static_cast<std::streamsize>(n * sizeof(ShearRecord)));
      in.read(reinterpret_cast<char*>(&porosity_0), sizeof porosity_0);
      if (!in) throw std::runtime_error("checkpoint: truncated history");
      ds.sim().settings.threads = c.threads;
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
    auto checkpoint = [&]() {
      const fs::path tmp = ckpt.string() + ".tmp";
      {
        std::ofstream f(tmp, std::ios::binary);
        ds.save(f);
        const std::uint64_t n = rows.size();
        f.write(reinterpret_cast<const char*>(&n), sizeof n);
        f.write(reinterpret_cast<const char*>(rows.data()),
                static_cast<std::streamsize>(n * sizeof(ShearRecord)));
        f.write(reinterpret_cast<const char*>(&porosity_0), sizeof porosity_0);
        if (!f) throw std::runtime_error("cannot write " + tmp.string());
      }
      fs::rename(tmp, ckpt);
    };
    auto snapshot = [&]() {
      char name[64];
      std::snprintf(name, sizeof name, "particles_%09ld.vtu", sim.steps());
      write_atomic(out / "snapshots" / name, vtu(sim));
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
      << "  \"particle_steps_per_second\": "
      << (seconds > 0.0 ? particles * static_cast<double>(shear_steps) / seconds : 0.0) << "\n}\n";
    write_atomic(out / "summary.json", j.str());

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
