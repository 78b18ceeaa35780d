// `aspi validate`: runs the thesis cases with a measured peak and compares aspi with baselines.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace aspi::app {

struct ValidateOptions {
  std::string cases;  ///< folder of case files (default: the source tree's cases/thesis)
  std::string json;   ///< optional JSON output file
  std::string doc;    ///< optional: write the validation document (docs/validation.md) here
  int threads = 2;    ///< worker threads
  bool quiet = false;
};

/// The default case folder: cases/thesis of the data folder (app/data_root.hpp).
std::string default_validation_cases();

/// Registers the `validate` subcommand on `app`, filling `options`; returns it.
CLI::App* add_validate_command(CLI::App& app, ValidateOptions& options);

/// Runs every case of the folder that has a measured peak (in parallel), prints the table and
/// writes the JSON if asked. Returns 0, or 2 if a case file is bad input, else 1 if a case failed
/// (each failure is reported on its own line). With `doc`, writes the validation document instead
/// (every case of the folder and the calibrations of the data folder's cases/calibration).
int validate_command(const ValidateOptions& options);

}  // namespace aspi::app
