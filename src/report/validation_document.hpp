// docs/validation.md: every comparison with measurements and with the DEM, as Markdown tables.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "calibration/calibration_run.hpp"
#include "calibration/calibration_spec.hpp"
#include "cases/case_runner.hpp"

namespace aspi::report {

/// One calibrated interface model against the DEM tests it was fitted to.
struct DemComparison {
  std::string spec;   ///< spec file name, e.g. "fujian_sand_rough.yaml"
  std::string title;  ///< the spec's title
  std::string model;  ///< the model file, relative to the spec's folder as the spec names it
  std::vector<calibration::TestOutcome> tests;  ///< the written model against the stored curves
  std::string missing;  ///< why the comparison is absent (stored curves missing), "" otherwise
};

/// Evaluates the model file each spec of the repository at `root` writes (*.yaml of
/// cases::calibration_spec_folders, sorted by file name) against its stored DEM curves in
/// `store` (the spec's own store if it names one); never runs the DEM. A spec whose curves are
/// not all stored gets `missing`.
std::vector<DemComparison> dem_comparisons(const std::filesystem::path& root,
                                           const std::filesystem::path& store);

/// The document from the thesis cases' results (successful or not, in any order: rows come by
/// case name) and the DEM comparisons; it also runs the CNL element tests of the cases' interface
/// models (dry sand at four stresses, the clayey sand at the 16 cells of
/// drivers::clayey_sand_shear_table; a few seconds). The same inputs give the same bytes.
std::string validation_markdown(const std::vector<cases::BatchOutcome>& outcomes,
                                const std::vector<DemComparison>& dem);

/// Runs every case of `thesis_dir` (in `threads`), evaluates the calibrations of the repository
/// at `root` on `store`, and returns validation_markdown(). What `aspi validate --doc` writes and
/// the test of docs/validation.md compares with.
std::string validation_document(const std::filesystem::path& thesis_dir,
                                const std::filesystem::path& root,
                                const std::filesystem::path& store, int threads);

}  // namespace aspi::report
