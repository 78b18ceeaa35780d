// The `report` subcommand: its options, the report of a run directory, the exit code.
#include "app/report_command.hpp"

#include <cstdio>
#include <exception>
#include <filesystem>

#include "core/error_report.hpp"
#include "core/errors.hpp"
#include "core/logger.hpp"
#include "report/report_page.hpp"

namespace aspi::app {

CLI::App* add_report_command(CLI::App& app, ReportOptions& options) {
  CLI::App* report = app.add_subcommand(
      "report", "Write RUN_DIR/report.html: inputs, main numbers and plots of a finished run");
  report
      ->add_option("run_dir", options.run_dir,
                   "Run directory written by `aspi run --out`, `aspi calibrate --out` or "
                   "`aspi uq --out`")
      ->required();
  report->add_option("--out,-o", options.out, "Report file (default RUN_DIR/report.html)");
  auto* quiet = report->add_flag("--quiet,-q", options.quiet, "Print errors only");
  report->add_flag("--verbose,-v", options.verbose, "Print what the report was made from")
      ->excludes(quiet);
  report->footer(
      "Examples:\n  aspi report runs/R-34-A5\n"
      "  (runs/R-34-A5 written by `aspi run cases/thesis/cyclic_R-34-A5.yaml --out "
      "runs/R-34-A5`)\n"
      "  aspi report runs/cal_rough\n"
      "  (written by `aspi calibrate cases/calibration/fujian_sand_rough.yaml --out "
      "runs/cal_rough`)\n\n"
      "The page is self-contained (inline SVG plots and CSS, no network resources) and opens\n"
      "offline in any browser. It reads summary.json, history.csv and, where the run wrote\n"
      "them, inputs.json and case.yaml; for a calibration, calibration.md and its plots.\n"
      "`aspi run ... --report` and `aspi calibrate ... --report` write it at the end.\n"
      "Exit codes: 0 ok, 2 not a finished run directory or the report cannot be written.");
  return report;
}

int report_command(const ReportOptions& options) {
  core::set_log_level(options.quiet     ? core::LogLevel::quiet
                      : options.verbose ? core::LogLevel::verbose
                                        : core::LogLevel::normal);
  std::filesystem::path written;
  try {
    written = report::write_report(options.run_dir, options.out);
  } catch (...) {
    return core::report_failure(std::current_exception(), core::Phase::output);
  }
  core::log_verbose("  read " + options.run_dir + "/summary.json and history.csv");
  if (!options.quiet) std::printf("report: %s\n", written.string().c_str());
  return core::kExitOk;
}

}  // namespace aspi::app
