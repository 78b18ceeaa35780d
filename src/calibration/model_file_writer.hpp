// Writes a calibrated interface model file (models/<name>.yaml) with its calibration provenance.
#pragma once

#include <filesystem>
#include <string>

#include "calibration/calibration_run.hpp"
#include "calibration/calibration_spec.hpp"

namespace aspi::calibration {

/// The YAML text of the fitted model, readable by cases::read_interface_model: the start
/// model's soil (path made relative to `out_file`'s folder; written inline, with the retention
/// curve and critical_state.rise_with_desaturation replaced, when the calibration set them),
/// surface and unsaturated constants (kappa_int the fitted one when fitted),
/// the fitted constants, n_b as a number, band_thickness_d50 {smooth = rough = t_s/d50} so that
/// t_s is the fitted model's exactly, and a provenance text: engine commit, seeds, the tests and
/// their DEM hashes, the per-curve RMSE, the lab targets and the date.
std::string model_file_text(const CalibrationSpec& spec, const CalibrationResult& result,
                            const std::filesystem::path& out_file);

}  // namespace aspi::calibration
