// `aspi report RUN_DIR`: a self-contained HTML report (inline SVG plots) of a finished run.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace aspi::app {

struct ReportOptions {
  std::string run_dir;  ///< the --out folder of a finished `aspi run`
  std::string out;      ///< report file; "" for RUN_DIR/report.html
  bool quiet = false;
  bool verbose = false;
};

/// Registers the `report` subcommand on `app`, filling `options`; returns it.
CLI::App* add_report_command(CLI::App& app, ReportOptions& options);

/// Runs the command (report::write_report); returns the exit code (0 ok, 2 bad run directory or
/// unwritable output).
int report_command(const ReportOptions& options);

}  // namespace aspi::app
