// `aspi calibrate SPEC.yaml --out DIR`: DEM virtual tests (stored or run), fit, model file, report.
#include "app/calibrate_command.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "app/data_root.hpp"
#include "app/run_command.hpp"
#include "calibration/calibration_run.hpp"
#include "calibration/dem_test_store.hpp"
#include "calibration/model_file_writer.hpp"
#include "calibration/model_parameters.hpp"
#include "cases/calibration_spec_reader.hpp"
#include "core/error_report.hpp"
#include "core/errors.hpp"
#include "core/logger.hpp"
#include "io/run_directory.hpp"
#include "io/run_manifest.hpp"
#include "report/report_calibration.hpp"
#include "report/report_page.hpp"

namespace aspi::app {

namespace fs = std::filesystem;

std::string default_calibration_store() {
  return (data_root() / "dem_reference" / "results" / "calibration").string();
}

CLI::App* add_calibrate_command(CLI::App& app, CalibrateOptions& options) {
  CLI::App* c = app.add_subcommand(
      "calibrate",
      "Calibrate an interface model on DEM virtual direct-shear tests (and lab targets)");
  c->add_option("spec", options.spec,
                "Calibration spec (YAML), e.g. cases/calibration/fujian_sand_rough.yaml")
      ->required();
  c->add_option("--out,-o", options.out, "Output directory for calibration.md and its plots")
      ->required();
  c->add_option("--model-out", options.model_out,
                "Write the fitted model file here instead of the spec's model_out (e.g. to "
                "compare a refit without touching models/)");
  c->add_option("--threads,-j,--jobs", options.threads,
                "DEM tests run at once, one thread each (default 1; --jobs is an old name)")
      ->check(CLI::Range(1, 64));
  c->add_flag("--no-run", options.no_run,
              "Use stored DEM curves only (a missing one is an error, exit 2)");
  c->add_flag("--report", options.report,
              "Also write DIR/report.html, the report as one page (see `aspi report`)");
  auto* quiet = c->add_flag("--quiet,-q", options.quiet, "Print errors only");
  c->add_flag("--verbose,-v", options.verbose, "Also print the fit quality of each test")
      ->excludes(quiet);
  c->footer(
      "Examples:\n  aspi calibrate cases/calibration/fujian_sand_rough.yaml --out "
      "runs/cal_rough --no-run --report\n"
      "  aspi calibrate cases/calibration/fujian_sand_rough.yaml --out runs/cal_rough -j 2\n\n"
      "Runs the DEM tests of the spec that are not in the store (dem_reference/results/"
      "calibration/<hash>/,\nkeyed by a hash of their inputs), fits the listed model parameters "
      "by GSL multifit_nlinear on\nwhole curves, writes the model file (the spec's model_out, or "
      "DIR/<name>.yaml) and DIR/calibration.md\n(plots in DIR/plots, curves in DIR/curves, "
      "numbers in DIR/calibration.json). Exit codes: 0 ok,\n1 the DEM or the fit failed, 2 bad "
      "input.\nThere is no --resume: every DEM test is stored as soon as it finishes, so a "
      "calibration\nthat was stopped reuses the finished ones when run again.");
  return c;
}

int calibrate_command(const CalibrateOptions& options) {
  core::set_log_level(options.quiet     ? core::LogLevel::quiet
                      : options.verbose ? core::LogLevel::verbose
                                        : core::LogLevel::normal);
  std::optional<calibration::CalibrationSpec> spec;
  try {
    spec = cases::read_calibration_spec(options.spec, default_calibration_store());
    check_out_folder(options.out);
  } catch (...) {
    return core::report_failure(std::current_exception(), core::Phase::input);
  }
  const auto t0 = std::chrono::steady_clock::now();
  const calibration::DemTestStore store(spec->store, calibration::engine_commit(ASPI_SOURCE_DIR));
  std::optional<calibration::CalibrationResult> result;
  try {
    result = calibration::run_calibration(*spec, store, !options.no_run, options.threads,
                                          [](const std::string& m) { core::log_info(m); });
  } catch (...) {
    return core::report_failure(std::current_exception(),
                                options.no_run ? core::Phase::input : core::Phase::computation);
  }
  std::string report_file;
  const fs::path model_file = !options.model_out.empty() ? fs::path(options.model_out)
                              : spec->model_out.empty()
                                  ? fs::path(options.out) / (spec->name + ".yaml")
                                  : spec->model_out;
  try {
    const io::RunDirectory dir(options.out);
    dir.journal();  // a killed run's files stay listed (io::RunDirectory::journal)
    const std::string text = calibration::model_file_text(*spec, *result, model_file);
    const io::RunDirectory model_dir(fs::absolute(model_file).parent_path());
    model_dir.write(model_file.filename().string(), text);
    report::write_calibration_report(dir, *spec, *result, model_file.string());
    if (options.report) report_file = report::write_report(options.out).string();
    if (fs::absolute(model_file).parent_path() == fs::absolute(options.out))
      dir.record(model_file.filename().string());
    if (options.report) dir.record("report.html");
    io::update_manifest(options.out, dir.written(), false);
  } catch (...) {
    return core::report_failure(std::current_exception(), core::Phase::output);
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (const auto& q : result->parameters) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "  %-10s %10.4g +- %-9.2g %s", q.spec.name.c_str(),
                  calibration::to_display_unit(q.spec.name, q.value),
                  calibration::to_display_unit(q.spec.name, q.std_dev),
                  calibration::parameter_unit(q.spec.name).c_str());
    core::log_info(buf);
  }
  for (const auto& u : result->fit.unconstrained) core::log_info("  not constrained: " + u);
  for (const auto& t : result->tests) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "  %-10s RMSE tau %.2f kPa, dilation %.3f mm",
                  t.test.name.c_str(), t.rmse_tau * 1e-3, t.rmse_dilation * 1e3);
    core::log_verbose(buf);
  }
  if (!options.quiet) {
    std::printf("model: %s\nreport: %s (%.1f s: DEM %d run, %d reused; fit %.1f s)\n",
                model_file.string().c_str(),
                (fs::path(options.out) / "calibration.md").string().c_str(), seconds,
                result->dem_runs, result->dem_reused, result->fit_seconds);
    if (!report_file.empty()) std::printf("report: %s\n", report_file.c_str());
  }
  return core::kExitOk;
}

}  // namespace aspi::app
