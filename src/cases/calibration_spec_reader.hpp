// Reads a calibration spec (SPEC.yaml) into calibration::CalibrationSpec, and finds the specs.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "calibration/calibration_spec.hpp"
#include "cases/case_file.hpp"

namespace aspi::cases {

/// Reads a spec; every error is a core::InputError with file, line and column. Relative paths
/// are resolved against the spec's folder; `default_store` is used when the spec names none.
calibration::CalibrationSpec read_calibration_spec(const std::filesystem::path& file,
                                                   const std::filesystem::path& default_store);

/// The measured value of pull-out target `quantity` (calibration::pullout_target_quantities) in
/// the case, or nullopt when the case does not give it. Throws std::invalid_argument for a name
/// that is not a target quantity.
std::optional<double> measured_value(const CaseDefinition& c, const std::string& quantity);

/// The folders of the repository (at `root`) that hold its calibration specs: cases/calibration
/// (the sets meant for use and the DEM-only sets the calibration checks use) and
/// dem_reference/results/calibration_studies/specs (the study candidates, models/README.md).
std::vector<std::filesystem::path> calibration_spec_folders(const std::filesystem::path& root);

}  // namespace aspi::cases
