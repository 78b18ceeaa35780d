// docs/validation.md: the thesis programme and the calibrated models against the stored DEM.
#include "report/validation_document.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <map>
#include <optional>
#include <sstream>

#include "calibration/dem_test_store.hpp"
#include "cases/calibration_spec_reader.hpp"
#include "cases/model_file.hpp"
#include "core/constants.hpp"
#include "drivers/clayey_sand_shear_table.hpp"
#include "drivers/direct_shear.hpp"
#include "interface/cns_interface_model.hpp"
#include "io/input_node.hpp"
#include "report/validation_table.hpp"

namespace aspi::report {

namespace fs = std::filesystem;

namespace {

std::string fixed(double x, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, x);
  return buf;
}

std::string percent(double model, double measured) {
  if (!(measured != 0.0)) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%+.1f %%", 100.0 * (model / measured - 1.0));
  return buf;
}

std::string optional_fixed(const std::optional<double>& x, double scale, int digits) {
  return x ? fixed(*x * scale, digits) : "";
}

/// One measured quantity of a pull-out: its label, unit, scale from SI and digits.
struct Quantity {
  const char* label;
  const char* unit;
  double scale;
  int digits;
  std::optional<double> cases::MeasuredResults::*measured;
  std::optional<double> (*aspi)(const drivers::PulloutMetrics&);
};

const std::vector<Quantity>& quantities() {
  static const std::vector<Quantity> q = {
      {"peak resistance T_1", "kN/m", 1e-3, 2, &cases::MeasuredResults::peak_resistance,
       [](const drivers::PulloutMetrics& m) { return std::optional<double>(m.peak_resistance); }},
      {"critical displacement u_c", "mm", 1e3, 2, &cases::MeasuredResults::critical_displacement,
       [](const drivers::PulloutMetrics& m) {
         return std::optional<double>(m.critical_displacement);
       }},
      {"displacement at the peak", "mm", 1e3, 2, &cases::MeasuredResults::peak_displacement,
       [](const drivers::PulloutMetrics& m) { return std::optional<double>(m.peak_displacement); }},
      {"residual resistance", "kN/m", 1e-3, 2, &cases::MeasuredResults::residual_resistance,
       [](const drivers::PulloutMetrics& m) {
         return std::optional<double>(m.residual_resistance);
       }},
      {"degradation factor T_u/T_1", "-", 1.0, 3, &cases::MeasuredResults::degradation_factor,
       [](const drivers::PulloutMetrics& m) { return m.degradation_factor; }},
      {"post-cyclic factor T_p/T_1", "-", 1.0, 3, &cases::MeasuredResults::post_cyclic_factor,
       [](const drivers::PulloutMetrics& m) { return m.post_cyclic_factor; }},
      {"settlement (down +)", "mm", 1e3, 2, &cases::MeasuredResults::settlement,
       [](const drivers::PulloutMetrics& m) { return std::optional<double>(m.final_settlement); }},
  };
  return q;
}

void peak_table(std::ostringstream& out, const char* heading, const ValidationSet& set) {
  out << "### " << heading << "\n\n";
  if (set.tests.empty()) {
    out << "No case of this set has a measured peak.\n\n";
    return;
  }
  out << "| test | measured (kN/m) | aspi (kN/m) | ALA 2001 (kN/m) | thesis closed form (kN/m) |\n"
         "|---|---|---|---|---|\n";
  for (const ValidationTest& t : set.tests)
    out << "| " << t.name << " | " << fixed(t.measured / 1e3, 2) << " | " << fixed(t.aspi / 1e3, 2)
        << " (" << percent(t.aspi, t.measured) << ") | " << fixed(t.ala2001 / 1e3, 2) << " ("
        << percent(t.ala2001, t.measured) << ") | " << fixed(t.thesis / 1e3, 2) << " ("
        << percent(t.thesis, t.measured) << ") |\n";
  out << "| RMSE of T/(pi D) (kPa) | | " << fixed(set.rmse_aspi / 1e3, 2) << " | "
      << fixed(set.rmse_ala2001 / 1e3, 2) << " | " << fixed(set.rmse_thesis / 1e3, 2) << " |\n\n";
}

std::string case_label(const cases::BatchOutcome& o) { return o.file.stem().string(); }

constexpr double kDeg = core::pi / 180.0;

/// Section 5: each dry-sand interface model of the thesis cases sheared under CNL, its peak and
/// 12 mm angles against the lab's (the model file's friction angles).
void lab_shear_table(std::ostringstream& out, const std::vector<cases::BatchOutcome>& outcomes) {
  std::map<std::string, drivers::InterfaceDefinition> models;  // by name: sorted, distinct
  for (const cases::BatchOutcome& o : outcomes)
    if (o.result && o.result->prepared.definition.interface.soil.retention.a == 0.0)
      models.emplace(o.result->prepared.definition.interface.name,
                     o.result->prepared.definition.interface);
  out << "| model | sigma_n (kPa) | peak angle: lab / aspi (deg) | critical angle: lab / aspi at "
         "12 "
         "mm (deg) |\n|---|---|---|---|\n";
  for (const auto& [name, d] : models) {
    const interface::CnsInterfaceModel model(d.parameters);
    for (const double sigma : {17e3, 34e3, 50e3, 100e3}) {
      drivers::DirectShearSetup setup;
      setup.sigma_n0 = sigma;
      setup.protocol.monotonic_displacement = 12e-3;
      setup.du = 10e-6;
      out << "| " << name << " | " << fixed(sigma / 1e3, 0) << " | ";
      try {
        const std::vector<drivers::ShearRecord> h = drivers::run_direct_shear(model, setup);
        double peak = 0.0;
        for (const drivers::ShearRecord& r : h) peak = std::max(peak, r.tau);
        out << fixed(d.delta_peak / kDeg, 1) << " / " << fixed(std::atan(peak / sigma) / kDeg, 1)
            << " | " << fixed(d.delta_cs / kDeg, 1) << " / "
            << fixed(std::atan(h.back().tau / sigma) / kDeg, 1) << " |\n";
      } catch (const std::exception& e) {
        out << "failed: " << e.what() << " | |\n";
      }
    }
  }
  out << "\n";
}

/// Section 4, clayey sand: each unsaturated interface model of the thesis cases sheared under
/// CNL at the cells of the thesis's table (suction and net normal stress), its peak shear stress
/// against the measured one.
void clayey_sand_table(std::ostringstream& out, const std::vector<cases::BatchOutcome>& outcomes) {
  std::map<std::string, drivers::InterfaceDefinition> models;  // by name: sorted, distinct
  for (const cases::BatchOutcome& o : outcomes)
    if (o.result && o.result->prepared.definition.interface.soil.retention.a > 0.0)
      models.emplace(o.result->prepared.definition.interface.name,
                     o.result->prepared.definition.interface);
  for (const auto& [name, d] : models) {
    out << "| model | suction (kPa) | S_r | sigma_n (kPa) | peak tau: lab / aspi (kPa) | "
           "difference |\n|---|---|---|---|---|---|\n";
    const interface::CnsInterfaceModel model(d.parameters);
    double sum2 = 0.0;
    int cells = 0;
    for (const drivers::ClayeySandShearCell& c : drivers::clayey_sand_shear_table()) {
      drivers::DirectShearSetup setup;
      setup.sigma_n0 = c.sigma_n;
      setup.external.suction = c.suction;
      setup.protocol.monotonic_displacement = 12e-3;
      setup.du = 10e-6;
      out << "| " << name << " | " << fixed(c.suction / 1e3, 1) << " | "
          << fixed(c.degree_of_saturation, 3) << " | " << fixed(c.sigma_n / 1e3, 0) << " | ";
      try {
        double peak = 0.0;
        for (const drivers::ShearRecord& r : drivers::run_direct_shear(model, setup))
          peak = std::max(peak, r.tau);
        out << fixed(c.peak_tau / 1e3, 2) << " / " << fixed(peak / 1e3, 2) << " | "
            << percent(peak, c.peak_tau) << " |\n";
        sum2 += (peak - c.peak_tau) * (peak - c.peak_tau);
        ++cells;
      } catch (const std::exception& e) {
        out << "failed: " << e.what() << " | |\n";
      }
    }
    if (cells > 0)
      out << "\nRMSE of the peak over the " << cells
          << " cells: " << fixed(std::sqrt(sum2 / cells) / 1e3, 2) << " kPa.\n";
    out << "\n";
  }
}

}  // namespace

std::vector<DemComparison> dem_comparisons(const fs::path& root_dir, const fs::path& store) {
  std::vector<fs::path> specs;
  for (const fs::path& dir : cases::calibration_spec_folders(root_dir))
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().extension() == ".yaml") specs.push_back(e.path());
  std::sort(specs.begin(), specs.end(),
            [](const fs::path& a, const fs::path& b) { return a.filename() < b.filename(); });
  const fs::path root = fs::weakly_canonical(root_dir);
  std::vector<DemComparison> out;
  for (const fs::path& file : specs) {
    DemComparison c;
    c.spec = file.filename().string();
    const calibration::CalibrationSpec spec = cases::read_calibration_spec(file, store);
    c.title = spec.title;
    if (spec.model_out.empty()) {
      c.missing = "the spec writes no model file";
      out.push_back(std::move(c));
      continue;
    }
    c.model = fs::weakly_canonical(spec.model_out).lexically_relative(root).generic_string();
    const calibration::DemTestStore dem_store(spec.store, "validation");
    std::vector<std::vector<calibration::DemCurve>> curves;
    try {
      curves = calibration::dem_curves(spec, dem_store, /*run_missing=*/false, 1, nullptr);
    } catch (const std::exception& e) {
      c.missing = "stored DEM curves missing";
      out.push_back(std::move(c));
      continue;
    }
    const drivers::InterfaceDefinition model =
        cases::read_interface_model(io::InputNode::load_file(spec.model_out));
    c.tests = calibration::evaluate_tests(spec, curves, spec.start, model);
    out.push_back(std::move(c));
  }
  return out;
}

std::string validation_markdown(const std::vector<cases::BatchOutcome>& given,
                                const std::vector<DemComparison>& dem) {
  std::vector<cases::BatchOutcome> outcomes = given;  // by case name, whatever order they came in
  std::sort(outcomes.begin(), outcomes.end(),
            [](const cases::BatchOutcome& a, const cases::BatchOutcome& b) {
              return case_label(a) < case_label(b);
            });
  std::ostringstream out;
  out << "# Validation: aspi against the measurements and the DEM\n\n"
         "<!-- Generated by `aspi validate --doc docs/validation.md`; do not edit by hand. -->\n\n"
         "Generated by `aspi validate --doc docs/validation.md` from what the code computes: it "
         "runs every case of\n`cases/thesis/`, shears their interface models as element "
         "tests, and evaluates every\ncalibrated interface model of "
         "`cases/calibration/` (and of the study candidates,\n"
         "`dem_reference/results/calibration_studies/specs/`) against its\nstored DEM curves "
         "(`dem_reference/results/calibration/`"
         ", never running the DEM). A test\n(`ThesisProgramme.ValidationDocumentIsCurrent` in "
         "`tests/report/thesis_programme_validate.cpp`)\nregenerates it and fails when this file "
         "differs, so it cannot drift from the code. "
         "The tolerances the suite asserts are in the validate tests\n(`ctest --preset release -L "
         "validate`); the equations are in [theory.md](theory.md).\n\n";

  // --- 1. peaks against the baselines ---------------------------------------------------------
  std::vector<const cases::CaseResult*> results;
  for (const cases::BatchOutcome& o : outcomes)
    if (o.result) results.push_back(&*o.result);
  const ValidationTable table = build_validation_table(results);
  out << "## 1. Peak axial resistance: aspi, ALA 2001 and the thesis closed form\n\n"
         "The table `aspi validate` prints: the cases with a measured peak; in brackets the "
         "difference from the\nmeasured value. ALA 2001 with the nominal pressure, K0 and phi' "
         "of the soil file and the coating\nfactor of `pipe.ala_coating`; the thesis closed form "
         "(Eq. 4-10 dry, Eq. 6-4 unsaturated) with the\ncase's measured u_c (theory.md section "
         "5). RMSE of T/(pi D) over the set.\n\n";
  peak_table(out, "Dry Fujian sand", table.dry);
  peak_table(out, "Clayey sand, saturated and unsaturated", table.unsaturated);

  // --- 2. every measured quantity ---------------------------------------------------------------
  out << "## 2. Every measured result of the thesis programme\n\n"
         "Each value of a case file's `measured:` block (the thesis's test programme) next to "
         "aspi's result for\nthe same case.\n\n"
         "| case | quantity | unit | measured | aspi | difference |\n|---|---|---|---|---|---|\n";
  for (const cases::BatchOutcome& o : outcomes) {
    if (!o.result) {
      out << "| " << case_label(o) << " | failed: " << o.message << " | | | | |\n";
      continue;
    }
    if (!o.result->metrics) continue;
    const cases::MeasuredResults& m = o.result->prepared.definition.measured;
    for (const Quantity& q : quantities()) {
      const std::optional<double>& measured = m.*(q.measured);
      if (!measured) continue;
      const std::optional<double> aspi = q.aspi(*o.result->metrics);
      out << "| " << case_label(o) << " | " << q.label << " | " << q.unit << " | "
          << fixed(*measured * q.scale, q.digits) << " | "
          << optional_fixed(aspi, q.scale, q.digits) << " | "
          << (aspi ? percent(*aspi, *measured) : std::string("no value")) << " |\n";
    }
  }
  out << "\n";

  // --- 3. the whole programme ------------------------------------------------------------------
  out << "## 3. aspi's results for the whole programme\n\n"
         "| case | sigma_c' (kPa) | T_1 (kN/m) | u_c (mm) | residual (kN/m) | T_u/T_1 | T_p/T_1 | "
         "settlement (mm) |\n|---|---|---|---|---|---|---|---|\n";
  std::map<std::string, double> peaks;
  for (const cases::BatchOutcome& o : outcomes) {
    if (!o.result || !o.result->metrics) continue;
    const drivers::PulloutMetrics& m = *o.result->metrics;
    peaks[case_label(o)] = m.peak_resistance;
    out << "| " << case_label(o) << " | "
        << fixed(o.result->prepared.definition.nominal_pressure / 1e3, 0) << " | "
        << fixed(m.peak_resistance / 1e3, 2) << " | " << fixed(m.critical_displacement * 1e3, 2)
        << " | " << fixed(m.residual_resistance / 1e3, 2) << " | "
        << optional_fixed(m.degradation_factor, 1.0, 3) << " | "
        << optional_fixed(m.post_cyclic_factor, 1.0, 3) << " | "
        << fixed(m.final_settlement * 1e3, 3) << " |\n";
  }
  out << "\nRough against smooth pipe (the thesis measured a peak ratio of 2.70-2.85 in dry "
         "sand):\n\n"
         "| sigma_c' (kPa) | rough T_1 (kN/m) | smooth T_1 (kN/m) | ratio |\n|---|---|---|---|\n";
  for (const char* kPa : {"17", "34", "50"}) {
    const auto r = peaks.find(std::string("pullout_rough_") + kPa);
    const auto s = peaks.find(std::string("pullout_smooth_") + kPa);
    if (r == peaks.end() || s == peaks.end()) continue;
    out << "| " << kPa << " | " << fixed(r->second / 1e3, 2) << " | " << fixed(s->second / 1e3, 2)
        << " | " << fixed(r->second / s->second, 3) << " |\n";
  }
  out << "\n";

  // --- 4. the laboratory direct shear ------------------------------------------------------------
  out << "## 4. Interface direct shear against the laboratory friction angles\n\n"
         "Each dry-sand interface model the thesis cases use, sheared 12 mm under constant normal "
         "load in 10 um\nsteps: the peak angle atan(tau_max / sigma_n) and the angle after 12 mm, "
         "against the peak and critical\nangles of the thesis's interface direct shear (the model "
         "file's `friction:`). The model's n_b is\nsolved so that the peak at 34 kPa is the lab's; "
         "the other stresses and the critical angle are\npredictions (`tests/drivers/"
         "direct_shear_validate.cpp` asserts them within 1 degree).\n\n";
  lab_shear_table(out, outcomes);
  out << "### Clayey sand under suction: peak interface shear strength\n\n"
         "The unsaturated interface model the clayey-sand cases use, sheared 12 mm under constant "
         "normal load in\n10 um steps at constant matric suction: its peak shear stress against "
         "the thesis's interface direct\nshear of the clayey sand on the turned pipe (theory.md "
         "section 10; S_r as measured at each suction).\n`tests/drivers/direct_shear_validate.cpp` "
         "asserts each cell within 8 kPa and the RMSE below 5 kPa.\n\n";
  clayey_sand_table(out, outcomes);

  // --- 5. the DEM -------------------------------------------------------------------------------
  out << "## 5. Calibrated interface models against their DEM virtual tests\n\n"
         "Each calibration spec of `cases/calibration/` and of the studies\n"
         "(`dem_reference/results/calibration_studies/specs/`): the model file it wrote, run as "
         "an element test\nof each of its DEM virtual direct-shear tests (at the model's scale, "
         "theory.md section 9) against\nthe mean of the DEM seeds' stored curves. Peak and "
         "critical (last fifth) shear stress, largest\ndilation, and the RMSE over the whole "
         "curve of the shear stress, the dilation and (CNS) the\nnormal stress.\n\n";
  for (const DemComparison& c : dem) {
    out << "### " << c.spec << "\n\n" << c.title << ".";
    if (!c.model.empty()) out << " Model: `" << c.model << "`.";
    out << "\n\n";
    if (!c.missing.empty()) {
      out << "Not compared: " << c.missing << ".\n\n";
      continue;
    }
    out << "| test | sigma_n (kPa) | peak tau DEM / model (kPa) | critical tau DEM / model (kPa) "
           "| max dilation DEM / model (mm) | RMSE tau (kPa) | RMSE v (mm) | RMSE sigma_n (kPa) "
           "|\n|---|---|---|---|---|---|---|---|\n";
    for (const calibration::TestOutcome& t : c.tests) {
      out << "| " << t.test.name << " | " << fixed(t.test.sigma_n / 1e3, 0) << " | "
          << fixed(t.dem_metrics.peak_tau / 1e3, 2) << " / "
          << fixed(t.fitted_metrics.peak_tau / 1e3, 2) << " | "
          << fixed(t.dem_metrics.critical_tau / 1e3, 2) << " / "
          << fixed(t.fitted_metrics.critical_tau / 1e3, 2) << " | "
          << fixed(t.dem_metrics.max_dilation * 1e3, 3) << " / "
          << fixed(t.fitted_metrics.max_dilation * 1e3, 3) << " | " << fixed(t.rmse_tau / 1e3, 2)
          << " | " << fixed(t.rmse_dilation * 1e3, 3) << " | "
          << (t.test.cns ? fixed(t.rmse_sigma / 1e3, 2) : std::string("")) << " |\n";
    }
    out << "\n";
  }
  return out.str();
}

std::string validation_document(const fs::path& thesis_dir, const fs::path& root,
                                const fs::path& store, int threads) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(thesis_dir))
    if (e.path().extension() == ".yaml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  const std::vector<cases::BatchOutcome> outcomes = cases::run_cases(files, threads);
  return validation_markdown(outcomes, dem_comparisons(root, store));
}

}  // namespace aspi::report
