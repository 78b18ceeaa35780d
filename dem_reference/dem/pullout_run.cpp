// `kind: pullout` in the run frame: equilibrium and pull, the progress line, history.csv and
// summary.json of the thesis' Chapter 7 model.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <vector>

#include "dem/checkpoint_file.hpp"
#include "dem/pullout.hpp"
#include "dem/virtual_tests.hpp"

namespace aspi::dem {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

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
  double geostatic_0 = 0.0;    // [Pa] sigma_v at the centre level when the pull starts
  double setup_seconds = 0.0;  // [s] wall time of generation and equilibrium
  double pull_seconds = 0.0;   // [s] wall time of the pull
  long pull_steps = 0;
};

class PulloutRun final : public VirtualTest {
 public:
  explicit PulloutRun(const CaseSpec& c) : c_(c), po_(c.pullout) {
    po_.sim().settings.threads = c.threads;
  }

  /// Generation (placement and radius expansion), then friction and gravity on.
  void prepare() override {
    const auto t_start = Clock::now();
    po_.prepare();
    std::cerr << "aspi-dem run: pullout: " << po_.sim().particles.size() << " spheres ("
              << po_.sim().clumps.members.size() << " in the pipe), period "
              << po_.axial().period * 1e3 << " mm = " << po_.axial().count << " x "
              << po_.axial().spacing * 1e3 << " mm, R_n " << po_.axial().roughness
              << ", generated in " << duration(seconds_since(t_start)) << "\n";
    start_clocks(seconds_since(t_start));
  }

  void save(std::ostream& out) const override {
    po_.save(out);
    PulloutRunState st = st_;
    st.setup_seconds = setup_seconds_;
    put_history(out, rows_, st);
  }
  void load(std::istream& in) override {
    po_.load(in);
    get_history(in, rows_, st_);
    po_.sim().settings.threads = c_.threads;
    start_clocks(st_.setup_seconds);
  }

  bool loading() const override {
    return po_.phase() == Pullout::Phase::equilibrium || po_.phase() == Pullout::Phase::pull;
  }

  void advance(const Snapshots& snapshots) override {
    const Simulation& sim = po_.sim();
    const Pullout::Phase before = po_.phase();
    const auto t0 = Clock::now();
    const long s0 = sim.steps();
    // Equilibration records no rows: short chunks keep the progress line regular (the criteria
    // are checked inside advance every 100 steps whatever the chunk).
    po_.advance(before == Pullout::Phase::equilibrium ? std::min<long>(c_.output.history_every, 100)
                                                      : c_.output.history_every);
    const double wall = seconds_since(t0);
    if (before == Pullout::Phase::pull) {
      st_.pull_seconds += wall;
      st_.pull_steps += sim.steps() - s0;
    } else {
      setup_seconds_ += wall;
    }
    if (before == Pullout::Phase::equilibrium && po_.phase() == Pullout::Phase::pull) {
      st_.geostatic_0 = po_.geostatic_stress_at_centre();
      rows_.push_back(po_.record());
      snapshots.write(sim);
      std::cerr << "aspi-dem run: pullout: equilibrium after " << po_.equilibrium_steps()
                << " steps (unbalanced " << rows_.back().unbalanced << ", top wall "
                << rows_.back().top_stress * 1e-3 << " kPa)\n";
    } else if (before == Pullout::Phase::pull) {
      const PulloutRecord rec = po_.record();
      if (!std::isfinite(rec.force) || !std::isfinite(rec.settlement) ||
          !std::isfinite(rec.top_stress))
        throw NumericalFailure("at step " + std::to_string(sim.steps()) +
                               " (pull force, settlement or top wall stress is not finite)");
      rows_.push_back(rec);
    }
    if (po_.phase() != before) {
      t_phase_ = Clock::now();
      steps_phase_ = sim.steps();
    }
    if (seconds_since(t_progress_) >= c_.output.progress_every) {
      std::cerr << "aspi-dem run: pullout: " << progress_line() << "\n";
      t_progress_ = Clock::now();
      line_time_ = sim.time();
      line_top_z_ = sim.walls[3].point.z;
    }
  }

  const Simulation& sim() const override { return po_.sim(); }

  std::string history_csv() const override {
    std::ostringstream h;
    h.precision(10);
    h << "step,time_s,displacement_mm,force_kN_per_m,settlement_mm,top_stress_kPa,top_position_mm,"
         "mean_pressure_kPa";
    for (const char* n : kSectorNames) h << ",pressure_" << n << "_kPa";
    for (const char* n : kSectorNames) h << ",shear_" << n << "_kPa";
    h << ",unbalanced_force_ratio,coordination\n";
    for (const auto& r : rows_) {
      h << r.step << ',' << r.time << ',' << r.displacement * 1e3 << ',' << r.force * 1e-3 << ','
        << r.settlement * 1e3 << ',' << r.top_stress * 1e-3 << ',' << r.top_position * 1e3 << ','
        << r.mean_pressure * 1e-3;
      for (double p : r.pressure) h << ',' << p * 1e-3;
      for (double t : r.shear) h << ',' << t * 1e-3;
      h << ',' << r.unbalanced << ',' << r.coordination << '\n';
    }
    return h.str();
  }

  nlohmann::json summary() const override {
    std::size_t ip = 0;
    double max_unbalanced = 0.0;
    for (std::size_t k = 0; k < rows_.size(); ++k) {
      if (rows_[k].force > rows_[ip].force) ip = k;
      if (k > 0) max_unbalanced = std::max(max_unbalanced, rows_[k].unbalanced);
    }
    const PulloutRecord& pk = rows_.at(ip);
    const PulloutRecord& r0 = rows_.front();
    const PulloutRecord& end = rows_.back();
    const PulloutSpec& s = c_.pullout;
    const Simulation& sim = po_.sim();
    const long particles = static_cast<long>(sim.particles.size());
    nlohmann::json j;
    j["kind"] = "pullout";
    j["title"] = c_.title;
    j["pipe_diameter_mm"] = s.pipe_diameter * 1e3;
    j["roughness_Rn"] = po_.axial().roughness;
    j["axial_spacing_mm"] = po_.axial().spacing * 1e3;
    j["period_mm"] = po_.axial().period * 1e3;
    j["axial_spacings_in_period"] = po_.axial().count;
    j["circumferential_spacing_deg"] = 180.0 / po_.rows();
    j["top_wall_target_kPa"] = s.top_stress() * 1e-3;
    j["capillary"] = s.capillary;
    j["peak_force_kN_per_m"] = pk.force * 1e-3;
    j["displacement_at_peak_mm"] = pk.displacement * 1e3;
    j["final_displacement_mm"] = end.displacement * 1e3;
    j["force_at_final_displacement_kN_per_m"] = end.force * 1e-3;
    j["settlement_at_final_displacement_mm"] = end.settlement * 1e3;
    j["settlement_before_pull_mm"] = po_.settlement_before_pull() * 1e3;
    j["initial_vertical_stress_at_centre_kPa"] = st_.geostatic_0 * 1e-3;
    j["initial_mean_contact_pressure_kPa"] = r0.mean_pressure * 1e-3;
    for (int k = 0; k < kSectors; ++k)
      j[std::string("initial_pressure_") + kSectorNames[k] + "_kPa"] = r0.pressure[k] * 1e-3;
    j["max_unbalanced_force_ratio_during_pull"] = max_unbalanced;
    j["equilibrium_steps"] = po_.equilibrium_steps();
    j["particles"] = particles;
    j["pipe_spheres"] = sim.clumps.members.size();
    j["particles_per_zone"] = po_.zone_counts();
    j["steps"] = sim.steps();
    j["time_step_s"] = sim.settings.dt;
    j["threads"] = c_.threads;
    j["wall_time_setup_s"] = setup_seconds_;
    j["wall_time_pull_s"] = st_.pull_seconds;
    // No pull step timed (the totals travel in the checkpoint): no rate, null as for direct shear.
    j["particle_steps_per_second"] =
        st_.pull_steps > 0 && st_.pull_seconds > 0.0
            ? nlohmann::json(particles * static_cast<double>(st_.pull_steps) / st_.pull_seconds)
            : nlohmann::json(nullptr);
    return j;
  }

 private:
  /// The wall clocks of a (resumed) run: `setup_seconds` spent on the setup so far.
  void start_clocks(double setup_seconds) {
    setup_seconds_ = setup_seconds;
    t_progress_ = t_phase_ = Clock::now();
    steps_phase_ = po_.sim().steps();
    line_time_ = po_.sim().time();
    line_top_z_ = po_.sim().walls[3].point.z;
  }

  /// Where the run stands: the pull's displacement, force and time left, or the equilibration.
  std::string progress_line() const {
    const Simulation& sim = po_.sim();
    const double elapsed = seconds_since(t_phase_);
    const double sps = elapsed > 0.0 ? (sim.steps() - steps_phase_) / elapsed : 0.0;  // steps/s
    const double particles = static_cast<double>(sim.particles.size());
    const PulloutSpec& s = c_.pullout;
    std::ostringstream line;
    line.precision(4);
    if (po_.phase() == Pullout::Phase::pull && !rows_.empty()) {
      const double left_steps =
          (s.pull_displacement - rows_.back().displacement) / (s.pull_velocity * sim.settings.dt);
      line << "pull " << rows_.back().displacement * 1e3 << " / " << s.pull_displacement * 1e3
           << " mm, T " << rows_.back().force * 1e-3 << " kN/m, unbalanced "
           << rows_.back().unbalanced << ", " << sps * particles << " particle-steps/s, about "
           << duration(sps > 0.0 ? left_steps / sps : -1.0) << " left";
    } else {
      line << "equilibrium step " << po_.equilibrium_steps() << ", unbalanced "
           << sim.unbalanced_force_ratio() << ", top wall " << sim.walls[3].sigma * 1e-3
           << " kPa at " << sim.walls[3].velocity.z * 1e3 << " mm/s";
      // The servo's speed follows the force noise; the mean since the last line says whether
      // the packing still compacts.
      const double dt_line = sim.time() - line_time_;
      if (dt_line > 0.0)
        line << " (mean " << (sim.walls[3].point.z - line_top_z_) / dt_line * 1e3 << " mm/s over "
             << dt_line * 1e3 << " ms)";
      line << ", " << sps * particles << " particle-steps/s";
    }
    return line.str();
  }

  const CaseSpec& c_;
  Pullout po_;
  std::vector<PulloutRecord> rows_;
  PulloutRunState st_;
  double setup_seconds_ = 0.0;  ///< [s] generation and equilibrium so far, all legs
  Clock::time_point t_progress_;
  Clock::time_point t_phase_;  ///< start of the current phase (for the rate in the line)
  long steps_phase_ = 0;
  double line_time_ = 0.0;   ///< [s] simulated time at the last progress line
  double line_top_z_ = 0.0;  ///< [m] top wall height at the last progress line
};                           // class PulloutRun

}  // namespace

std::unique_ptr<VirtualTest> make_pullout_run(const CaseSpec& c) {
  return std::make_unique<PulloutRun>(c);
}

}  // namespace aspi::dem
