// `kind: triaxial` in the run frame: the compression loop's rows, history.csv and summary.json.
#include <chrono>
#include <cmath>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "dem/triaxial.hpp"
#include "dem/virtual_tests.hpp"

namespace aspi::dem {

namespace {

constexpr double kDeg = 180.0 / M_PI;

class TriaxialRun final : public VirtualTest {
 public:
  explicit TriaxialRun(const CaseSpec& c) : c_(c), tx_(c.triaxial) {
    tx_.sim().settings.threads = c.threads;
  }

  /// Placement, expansion and isotropic consolidation to sigma_3.
  void prepare() override {
    tx_.prepare();
    rows_.push_back(tx_.record());
    steps_0_ = tx_.sim().steps();
  }

  /// No checkpoint: a stopped triaxial run is run again (case_run refuses --resume).
  bool checkpoints() const override { return false; }
  void save(std::ostream&) const override {
    throw std::logic_error("a triaxial run has no checkpoint");
  }
  void load(std::istream&) override { throw std::logic_error("a triaxial run has no checkpoint"); }

  bool loading() const override { return tx_.phase() == Triaxial::Phase::compression; }

  void advance(const Snapshots&) override {
    const auto t0 = std::chrono::steady_clock::now();
    tx_.advance(c_.output.history_every);
    seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const TriaxialRecord rec = tx_.record();
    if (!std::isfinite(rec.q))
      throw NumericalFailure("at step " + std::to_string(tx_.sim().steps()) +
                             " (deviatoric stress is not finite)");
    rows_.push_back(rec);
  }

  const Simulation& sim() const override { return tx_.sim(); }

  std::string history_csv() const override {
    std::ostringstream h;
    h.precision(10);
    h << "step,time_s,axial_strain,volumetric_strain,sigma_1_kPa,sigma_3_kPa,q_kPa,coordination,"
         "capillary_stress_mean_kPa,degree_of_saturation\n";
    for (const auto& r : rows_)
      h << r.step << ',' << r.time << ',' << r.axial_strain << ',' << r.volumetric_strain << ','
        << r.sigma_1 * 1e-3 << ',' << r.sigma_3 * 1e-3 << ',' << r.q * 1e-3 << ',' << r.coordination
        << ',' << r.capillary_mean * 1e-3 << ',' << r.saturation << '\n';
    return h.str();
  }

  /// The peak is the largest q of the programme; the friction angle there is
  /// asin(q / (sigma_1 + sigma_3)).
  nlohmann::json summary() const override {
    std::size_t ip = 0;
    for (std::size_t k = 0; k < rows_.size(); ++k)
      if (rows_[k].q > rows_[ip].q) ip = k;
    const TriaxialRecord& pk = rows_[ip];
    const double phi =
        pk.sigma_1 + pk.sigma_3 > 0.0 ? std::asin(pk.q / (pk.sigma_1 + pk.sigma_3)) * kDeg : 0.0;
    const Simulation& sim = tx_.sim();
    const long particles = static_cast<long>(sim.particles.size());
    nlohmann::json j;
    j["kind"] = "triaxial";
    j["title"] = c_.title;
    j["mode"] = c_.triaxial.oedometric ? "oedometric" : "triaxial";
    j["f_s"] = c_.triaxial.f_s;
    j["capillary"] = c_.triaxial.capillary;
    j["peak_deviatoric_stress_kPa"] = pk.q * 1e-3;
    j["axial_strain_at_peak"] = pk.axial_strain;
    j["peak_friction_angle_deg"] = phi;
    j["final_volumetric_strain"] = rows_.back().volumetric_strain;
    j["degree_of_saturation_at_peak"] = pk.saturation;
    j["capillary_stress_mean_at_peak_kPa"] = pk.capillary_mean * 1e-3;
    j["particles"] = particles;
    j["steps"] = sim.steps();
    j["time_step_s"] = sim.settings.dt;
    j["threads"] = c_.threads;
    j["particle_steps_per_second"] =
        seconds_ > 0.0 ? particles * static_cast<double>(sim.steps() - steps_0_) / seconds_ : 0.0;
    return j;
  }

 private:
  const CaseSpec& c_;
  Triaxial tx_;
  std::vector<TriaxialRecord> rows_;
  long steps_0_ = 0;      ///< steps when the compression started
  double seconds_ = 0.0;  ///< [s] wall time of the compression
};                        // class TriaxialRun

}  // namespace

std::unique_ptr<VirtualTest> make_triaxial_run(const CaseSpec& c) {
  return std::make_unique<TriaxialRun>(c);
}

}  // namespace aspi::dem
