// `kind: pullout` case files (thesis Chapter 7 model) and their run loop, outputs and progress
// line.
#include "dem/pullout_case.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>
#include <vector>

#include "dem/case_output.hpp"
#include "dem/checkpoint_file.hpp"
#include "dem/stop_signals.hpp"

namespace aspi::dem {

namespace {

namespace fs = std::filesystem;
constexpr double kDeg = 180.0 / M_PI;

/// "1h02m" / "3m20s" / "12s".
std::string duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0.0) return "?";
  const long s = std::lround(seconds);
  char b[32];
  if (s >= 3600)
    std::snprintf(b, sizeof b, "%ldh%02ldm", s / 3600, (s % 3600) / 60);
  else if (s >= 60)
    std::snprintf(b, sizeof b, "%ldm%02lds", s / 60, s % 60);
  else
    std::snprintf(b, sizeof b, "%lds", s);
  return b;
}

/// The state written after the driver's own in the checkpoint.
struct PulloutRunState {
  double geostatic_0 = 0.0;  // [Pa] sigma_v at the centre level when the pull starts
  double setup_seconds = 0.0;
  double pull_seconds = 0.0;
  long pull_steps = 0;
};

}  // namespace

void read_pullout(Reader& r, const YAML::Node& root, const std::string& path, CaseSpec& c) {
  PulloutSpec& s = c.pullout;
  r.integer("seed", s.seed);
  {
    Reader g = r.child("pipe", true);
    g.quantity("diameter", Dimension::length, s.pipe_diameter, true);
    g.quantity("sphere_diameter", Dimension::length, s.sphere_diameter);
    g.number("roughness", s.roughness, true);
    g.quantity("circumferential_spacing", Dimension::angle, s.circumferential_spacing);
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
    g.quantity("width", Dimension::length, s.width);
    g.quantity("height", Dimension::length, s.height);
    g.quantity("pipe_centre_height", Dimension::length, s.pipe_centre_height);
    g.quantity("period", Dimension::length, s.period);
    g.quantity("d_min", Dimension::length, s.d_min);
    g.quantity("d_max", Dimension::length, s.d_max);
    g.number("porosity", s.porosity);
    g.quantity("top_bottom_friction", Dimension::angle, s.top_friction);
    // zones: [{f_s: 4, thickness: 24 mm}, ...] innermost first; the last fills the rest.
    const YAML::Node zones = g.sequence("zones");
    if (!zones || zones.size() == 0)
      g.fail(root["specimen"], "specimen.zones", "missing (at least one refinement zone)");
    for (std::size_t k = 0; k < zones.size(); ++k) {
      const std::string key = "specimen.zones[" + std::to_string(k) + "]";
      Reader z = g.child_of(zones[k], key);
      PulloutZone zone;
      z.number("f_s", zone.f_s, true);
      z.quantity("thickness", Dimension::length, zone.thickness, k + 1 < zones.size());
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
    g.quantity("nominal_pressure", Dimension::stress, s.nominal_pressure, true);
    g.quantity("unit_weight", Dimension::stress_gradient, s.unit_weight, true);
    g.quantity("crown_depth", Dimension::length, s.crown_depth, true);
    g.quantity("pull_velocity", Dimension::velocity, s.pull_velocity);
    g.quantity("pull_displacement", Dimension::length, s.pull_displacement);
    g.finish();
  }
  {
    Reader g = r.child("equilibrium");
    g.number("unbalanced_force", s.unbalanced_limit);
    g.quantity("top_wall_speed", Dimension::velocity, s.wall_speed_limit);
    g.integer("min_steps", s.min_equilibrium_steps);
    g.integer("max_steps", s.max_equilibrium_steps);
    g.finish();
  }
  read_capillary(r, root, s.capillary, s.suction, s.bridge_volume, s.contact_angle);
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
    g.quantity("progress_every", Dimension::time, c.output.progress_every);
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

int run_pullout(const CaseSpec& c, const std::string& case_path, const std::string& out_dir,
                bool resume) {
  const fs::path out(out_dir);
  const fs::path ckpt = out / "checkpoint.bin";
  const PulloutSpec& s = c.pullout;
  std::vector<PulloutRecord> rows;
  PulloutRunState st;
  const StopSignals signals;  // SIGINT, SIGTERM: checkpoint at the next chunk, then exit
  try {
    fs::create_directories(out / "snapshots");
    Pullout po(s);
    po.sim().settings.threads = c.threads;
    const auto t_start = std::chrono::steady_clock::now();
    if (resume) {
      std::istringstream in;
      try {
        in.str(read_checked_checkpoint(ckpt));
      } catch (const std::invalid_argument& e) {
        std::cerr << "aspi-dem run: " << e.what() << "\n";
        return 2;
      }
      po.load(in);
      get_history(in, rows, st);
      po.sim().settings.threads = c.threads;
    } else {
      po.prepare();
      std::cerr
          << "aspi-dem run: pullout: " << po.sim().particles.size() << " spheres ("
          << po.sim().clumps.members.size() << " in the pipe), period " << po.axial().period * 1e3
          << " mm = " << po.axial().count << " x " << po.axial().spacing * 1e3 << " mm, R_n "
          << po.axial().roughness << ", generated in "
          << duration(
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count())
          << "\n";
    }
    const Simulation& sim = po.sim();
    auto checkpoint = [&]() {
      std::ostringstream body;
      po.save(body);
      put_history(body, rows, st);
      write_checked_checkpoint(ckpt, body.str());
    };
    if (!resume) write_snapshot(out, sim);
    const long particles = static_cast<long>(sim.particles.size());
    long last_ckpt = sim.steps();
    long last_snap = sim.steps();
    auto t_progress = std::chrono::steady_clock::now();
    auto t_phase = t_progress;
    long steps_phase = sim.steps();
    double setup_0 =
        resume ? st.setup_seconds : std::chrono::duration<double>(t_progress - t_start).count();
    while (po.phase() == Pullout::Phase::equilibrium || po.phase() == Pullout::Phase::pull) {
      const Pullout::Phase before = po.phase();
      const auto t0 = std::chrono::steady_clock::now();
      const long s0 = sim.steps();
      // Equilibration records no rows: short chunks keep the progress line regular (the
      // criteria are checked inside advance every 100 steps whatever the chunk).
      po.advance(before == Pullout::Phase::equilibrium ? std::min<long>(c.output.history_every, 100)
                                                       : c.output.history_every);
      const double dt_wall =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (before == Pullout::Phase::pull) {
        st.pull_seconds += dt_wall;
        st.pull_steps += sim.steps() - s0;
      } else {
        setup_0 += dt_wall;
      }
      if (before == Pullout::Phase::equilibrium && po.phase() == Pullout::Phase::pull) {
        st.geostatic_0 = po.geostatic_stress_at_centre();
        rows.push_back(po.record());
        write_snapshot(out, sim);
        std::cerr << "aspi-dem run: pullout: equilibrium after " << po.equilibrium_steps()
                  << " steps (unbalanced " << rows.back().unbalanced << ", top wall "
                  << rows.back().top_stress * 1e-3 << " kPa)\n";
      } else if (before == Pullout::Phase::pull) {
        const PulloutRecord rec = po.record();
        if (!std::isfinite(rec.force) || !std::isfinite(rec.settlement) ||
            !std::isfinite(rec.top_stress)) {
          std::cerr << "aspi-dem run: numerical failure at step " << sim.steps()
                    << " (pull force, settlement or top wall stress is not finite)\n";
          return 1;
        }
        rows.push_back(rec);
      }
      if (c.output.snapshot_every > 0 && sim.steps() - last_snap >= c.output.snapshot_every) {
        write_snapshot(out, sim);
        last_snap = sim.steps();
      }
      if (sim.steps() - last_ckpt >= c.output.checkpoint_every) {
        st.setup_seconds = setup_0;
        checkpoint();
        last_ckpt = sim.steps();
      }
      if (const int sig = StopSignals::signal_number()) {
        st.setup_seconds = setup_0;
        checkpoint();
        std::cerr << "aspi-dem run: pullout: interrupted by signal " << sig << " at step "
                  << sim.steps() << ", checkpointed to " << ckpt.string()
                  << "; continue with `aspi-dem run " << case_path << " --out " << out_dir
                  << " --resume`\n";
        return 128 + sig;
      }
      const auto now = std::chrono::steady_clock::now();
      if (po.phase() != before) {
        t_phase = now;
        steps_phase = sim.steps();
      }
      if (std::chrono::duration<double>(now - t_progress).count() >= c.output.progress_every) {
        const double el = std::chrono::duration<double>(now - t_phase).count();
        const double sps = el > 0.0 ? (sim.steps() - steps_phase) / el : 0.0;  // steps/s
        std::ostringstream line;
        line.precision(4);
        if (po.phase() == Pullout::Phase::pull && !rows.empty()) {
          const double left_steps = (s.pull_displacement - rows.back().displacement) /
                                    (s.pull_velocity * sim.settings.dt);
          line << "pull " << rows.back().displacement * 1e3 << " / " << s.pull_displacement * 1e3
               << " mm, T " << rows.back().force * 1e-3 << " kN/m, unbalanced "
               << rows.back().unbalanced << ", " << sps * particles << " particle-steps/s, about "
               << duration(sps > 0.0 ? left_steps / sps : -1.0) << " left";
        } else {
          line << "equilibrium step " << po.equilibrium_steps() << ", unbalanced "
               << sim.unbalanced_force_ratio() << ", top wall " << sim.walls[3].sigma * 1e-3
               << " kPa at " << sim.walls[3].velocity.z * 1e3 << " mm/s, " << sps * particles
               << " particle-steps/s";
        }
        std::cerr << "aspi-dem run: pullout: " << line.str() << "\n";
        t_progress = now;
      }
    }
    st.setup_seconds = setup_0;
    checkpoint();
    write_snapshot(out, sim);

    std::ostringstream h;
    h.precision(10);
    h << "step,time_s,displacement_mm,force_kN_per_m,settlement_mm,top_stress_kPa,top_position_mm,"
         "mean_pressure_kPa";
    for (const char* n : kSectorNames) h << ",pressure_" << n << "_kPa";
    for (const char* n : kSectorNames) h << ",shear_" << n << "_kPa";
    h << ",unbalanced_force_ratio,coordination\n";
    for (const auto& r : rows) {
      h << r.step << ',' << r.time << ',' << r.displacement * 1e3 << ',' << r.force * 1e-3 << ','
        << r.settlement * 1e3 << ',' << r.top_stress * 1e-3 << ',' << r.top_position * 1e3 << ','
        << r.mean_pressure * 1e-3;
      for (double p : r.pressure) h << ',' << p * 1e-3;
      for (double t : r.shear) h << ',' << t * 1e-3;
      h << ',' << r.unbalanced << ',' << r.coordination << '\n';
    }
    write_atomic(out / "history.csv", h.str());

    std::size_t ip = 0;
    double max_unbalanced = 0.0;
    for (std::size_t k = 0; k < rows.size(); ++k) {
      if (rows[k].force > rows[ip].force) ip = k;
      if (k > 0) max_unbalanced = std::max(max_unbalanced, rows[k].unbalanced);
    }
    const PulloutRecord& pk = rows.at(ip);
    const PulloutRecord& r0 = rows.front();
    const PulloutRecord& end = rows.back();
    std::ostringstream j;
    j.precision(8);
    j << "{\n  \"kind\": \"pullout\",\n  \"title\": \"" << c.title << "\",\n"
      << "  \"pipe_diameter_mm\": " << s.pipe_diameter * 1e3 << ",\n"
      << "  \"roughness_Rn\": " << po.axial().roughness << ",\n"
      << "  \"axial_spacing_mm\": " << po.axial().spacing * 1e3 << ",\n"
      << "  \"period_mm\": " << po.axial().period * 1e3 << ",\n"
      << "  \"axial_spacings_in_period\": " << po.axial().count << ",\n"
      << "  \"circumferential_spacing_deg\": " << 180.0 / po.rows() << ",\n"
      << "  \"top_wall_target_kPa\": " << s.top_stress() * 1e-3 << ",\n"
      << "  \"capillary\": \"" << c.pullout.capillary << "\",\n"
      << "  \"peak_force_kN_per_m\": " << pk.force * 1e-3 << ",\n"
      << "  \"displacement_at_peak_mm\": " << pk.displacement * 1e3 << ",\n"
      << "  \"final_displacement_mm\": " << end.displacement * 1e3 << ",\n"
      << "  \"force_at_final_displacement_kN_per_m\": " << end.force * 1e-3 << ",\n"
      << "  \"settlement_at_final_displacement_mm\": " << end.settlement * 1e3 << ",\n"
      << "  \"settlement_before_pull_mm\": " << po.settlement_before_pull() * 1e3 << ",\n"
      << "  \"initial_vertical_stress_at_centre_kPa\": " << st.geostatic_0 * 1e-3 << ",\n"
      << "  \"initial_mean_contact_pressure_kPa\": " << r0.mean_pressure * 1e-3 << ",\n";
    for (int k = 0; k < kSectors; ++k)
      j << "  \"initial_pressure_" << kSectorNames[k] << "_kPa\": " << r0.pressure[k] * 1e-3
        << ",\n";
    j << "  \"max_unbalanced_force_ratio_during_pull\": " << max_unbalanced << ",\n"
      << "  \"equilibrium_steps\": " << po.equilibrium_steps() << ",\n"
      << "  \"particles\": " << particles << ",\n"
      << "  \"pipe_spheres\": " << sim.clumps.members.size() << ",\n"
      << "  \"particles_per_zone\": [";
    const std::vector<long> nz = po.zone_counts();
    for (std::size_t k = 0; k < nz.size(); ++k) j << (k ? ", " : "") << nz[k];
    j << "],\n"
      << "  \"steps\": " << sim.steps() << ",\n"
      << "  \"time_step_s\": " << sim.settings.dt << ",\n"
      << "  \"threads\": " << c.threads << ",\n"
      << "  \"wall_time_setup_s\": " << st.setup_seconds << ",\n"
      << "  \"wall_time_pull_s\": " << st.pull_seconds << ",\n"
      << "  \"particle_steps_per_second\": ";
    // No pull step timed (the totals travel in the checkpoint): no rate, null as for direct shear.
    if (st.pull_steps > 0 && st.pull_seconds > 0.0)
      j << particles * static_cast<double>(st.pull_steps) / st.pull_seconds;
    else
      j << "null";
    j << "\n}\n";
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
