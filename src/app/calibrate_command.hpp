// `aspi calibrate SPEC.yaml --out DIR`: DEM virtual tests (stored or run), fit, model file, report.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace aspi::app {

struct CalibrateOptions {
  std::string spec;       ///< the calibration spec (YAML)
  std::string out;        ///< output directory (report, curves, calibration.json)
  std::string model_out;  ///< the fitted model file instead of the spec's model_out ("" = it)
  int threads = 1;        ///< DEM tests run at once, each on one thread (--threads, alias --jobs)
  bool no_run = false;    ///< use stored DEM curves only; a missing one is bad input
  bool report = false;    ///< also write DIR/report.html (the report as one HTML page)
  bool quiet = false;
  bool verbose = false;  ///< also print the fit quality of each test
};

/// The default DEM result store: dem_reference/results/calibration of the source tree.
std::string default_calibration_store();

/// Registers the `calibrate` subcommand on `app`, filling `options`; returns it.
CLI::App* add_calibrate_command(CLI::App& app, CalibrateOptions& options);

/// Runs the command: reads the spec (bad input: exit 2, nothing written), gets the DEM curves
/// (running and storing the missing ones), fits, writes the model file (the spec's model_out, or
/// DIR/<name>.yaml) and DIR/calibration.md with plots (and DIR/report.html with --report). Returns
/// 0, 1 (DEM or fit failed) or 2.
int calibrate_command(const CalibrateOptions& options);

}  // namespace aspi::app
