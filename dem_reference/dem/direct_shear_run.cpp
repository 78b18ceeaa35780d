// `kind: direct_shear` in the run frame: the shear loop's rows, history.csv and summary.json.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <sstream>
#include <vector>

#include "dem/checkpoint_file.hpp"
#include "dem/direct_shear.hpp"
#include "dem/virtual_tests.hpp"

namespace aspi::dem {

namespace {

constexpr double kDeg = 180.0 / M_PI;

/// [deg] the mobilised friction angle atan(tau / sigma_n) of a row (0 without normal stress).
double friction_angle(const ShearRecord& r) {
  return r.sigma_n > 0.0 ? std::atan(r.tau / r.sigma_n) * kDeg : 0.0;
}

class DirectShearRun final : public VirtualTest {
 public:
  explicit DirectShearRun(const CaseSpec& c) : c_(c), ds_(c.shear) {
    ds_.sim().settings.threads = c.threads;
  }

  /// Specimen, consolidation; the porosity then is that of the free volume.
  void prepare() override {
    ds_.prepare();
    const Simulation& sim = ds_.sim();
    double solid = 0.0;  // [m^3]
    for (std::size_t a = 0; a < sim.particles.size(); ++a)
      if (sim.particles.motion[a] == Motion::free)
        solid += 4.0 / 3.0 * M_PI * std::pow(sim.particles.r[a], 3);
    porosity_0_ = 1.0 - solid / ds_.free_volume();
    rows_.push_back(ds_.record());
  }

  void save(std::ostream& out) const override {
    ds_.save(out);
    put_history(out, rows_, porosity_0_);
  }
  void load(std::istream& in) override {
    ds_.load(in);
    get_history(in, rows_, porosity_0_);
    ds_.sim().settings.threads = c_.threads;
  }

  bool loading() const override { return ds_.phase() == DirectShear::Phase::shear; }

  void advance(const Snapshots&) override {
    const Simulation& sim = ds_.sim();
    const long s0 = sim.steps();
    const auto t0 = std::chrono::steady_clock::now();
    ds_.advance(c_.output.history_every);
    seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    shear_steps_ += sim.steps() - s0;
    const ShearRecord rec = ds_.record();
    if (!std::isfinite(rec.tau) || !std::isfinite(rec.sigma_n) || !std::isfinite(rec.dilation))
      throw NumericalFailure("at step " + std::to_string(sim.steps()) +
                             " (shear or normal stress is not finite)");
    rows_.push_back(rec);
  }

  const Simulation& sim() const override { return ds_.sim(); }

  std::string history_csv() const override {
    std::ostringstream h;
    h.precision(10);
    h << "step,time_s,displacement_mm,shear_stress_kPa,normal_stress_kPa,dilation_mm,"
         "friction_angle_deg,coordination,unbalanced_force_ratio,capillary_stress_zz_kPa,"
         "degree_of_saturation\n";
    for (const auto& r : rows_)
      h << r.step << ',' << r.time << ',' << r.displacement * 1e3 << ',' << r.tau * 1e-3 << ','
        << r.sigma_n * 1e-3 << ',' << r.dilation * 1e3 << ',' << friction_angle(r) << ','
        << r.coordination << ',' << r.unbalanced << ',' << r.capillary_zz * 1e-3 << ','
        << r.saturation << '\n';
    return h.str();
  }

  /// Peak over the whole programme, critical state as the mean of the last fifth of the rows.
  nlohmann::json summary() const override {
    double peak = -90.0;
    double max_dilation = 0.0;
    for (const auto& r : rows_) {
      if (r.sigma_n > 0.0) peak = std::max(peak, friction_angle(r));
      max_dilation = std::max(max_dilation, r.dilation);
    }
    double critical = 0.0;
    const std::size_t from = rows_.size() - std::max<std::size_t>(1, rows_.size() / 5);
    for (std::size_t k = from; k < rows_.size(); ++k) critical += friction_angle(rows_[k]);
    critical /= static_cast<double>(rows_.size() - from);
    const Simulation& sim = ds_.sim();
    const long particles = static_cast<long>(sim.particles.size());
    nlohmann::json j;
    j["kind"] = "direct_shear";
    j["title"] = c_.title;
    j["boundary"] = c_.shear.rigid_walls ? "rigid" : "periodic";
    j["control"] = c_.shear.cns ? "cns" : "cnl";
    j["peak_friction_angle_deg"] = peak;
    j["critical_friction_angle_deg"] = critical;
    j["max_dilation_mm"] = max_dilation * 1e3;
    j["roughness_Rn"] = ds_.roughness();
    j["sphere_spacing_mm"] = ds_.spacing() * 1e3;
    j["sphere_spacing_across_mm"] = ds_.spacing_across() * 1e3;
    j["porosity_after_consolidation"] = porosity_0_;
    j["cycles_done"] = ds_.cycles_done();
    j["capillary"] = c_.shear.capillary;
    j["degree_of_saturation_final"] = rows_.back().saturation;
    j["particles"] = particles;
    j["steps"] = sim.steps();
    j["time_step_s"] = sim.settings.dt;
    j["threads"] = c_.threads;
    // No step timed (a finished run resumed for its missing outputs): no rate to report.
    j["particle_steps_per_second"] =
        shear_steps_ > 0 && seconds_ > 0.0
            ? nlohmann::json(particles * static_cast<double>(shear_steps_) / seconds_)
            : nlohmann::json(nullptr);
    return j;
  }

 private:
  const CaseSpec& c_;
  DirectShear ds_;
  std::vector<ShearRecord> rows_;
  double porosity_0_ = 0.0;  ///< [-] after consolidation
  long shear_steps_ = 0;     ///< steps timed by this process
  double seconds_ = 0.0;     ///< [s] wall time of those steps
};                           // class DirectShearRun

}  // namespace

std::unique_ptr<VirtualTest> make_direct_shear_run(const CaseSpec& c) {
  return std::make_unique<DirectShearRun>(c);
}

}  // namespace aspi::dem
