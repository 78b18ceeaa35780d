// Writes the calibration report: DIR/calibration.md with SVG plots, curves as CSV, results JSON.
#pragma once

#include <string>

#include "calibration/calibration_run.hpp"
#include "calibration/calibration_spec.hpp"
#include "io/run_directory.hpp"

namespace aspi::report {

/// Writes into `dir`: calibration.md (tests, DEM runs, parameter table with standard deviations,
/// correlations, parameters the data do not constrain, per-curve RMSE, peak/critical/dilation
/// errors, lab targets), plots/<test>_{tau,dilation[,sigma]}.svg (DEM seeds, DEM mean, start and
/// fitted model against travel), curves/<test>.csv and calibration.json. `model_file` is where
/// the fitted model was written (named in the report).
void write_calibration_report(const io::RunDirectory& dir, const calibration::CalibrationSpec& spec,
                              const calibration::CalibrationResult& result,
                              const std::string& model_file);

}  // namespace aspi::report
