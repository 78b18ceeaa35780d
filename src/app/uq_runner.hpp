// Runs a study's samples over MPI ranks (one pipeline per sample and rank), stored as they end.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "cases/uq_plan.hpp"

namespace aspi::app {

using cases::SampleValue;  // the study reader lives in src/cases
using cases::UqPlan;

/// The summary quantities of one pipeline run (SI strains; the units in the names).
struct SampleResult {
  double max_tensile_strain = 0.0;       ///< largest tensile mechanical strain (m/m, > 0 tension)
  double max_compressive_strain = 0.0;   ///< largest compressive strain as a magnitude (m/m)
  double max_abs_axial_force_kN = 0.0;   ///< largest |N| (kN)
  double max_end_displacement_mm = 0.0;  ///< largest |u_x| of either end over the run (mm)
  double max_utilisation = 0.0;  ///< largest strain demand / limit of the case's strain checks
};

/// Names of the result columns, in samples.csv order.
const std::vector<std::string>& result_columns();
std::vector<double> result_values(const SampleResult& r);

/// Runs sample i (its case built by the plan, solved on PETSC_COMM_SELF) and returns its
/// record: {"sample", "inputs": {column: value in its unit}, "ok", "results"} or, when its case
/// is rejected or the solve fails, {"ok": false, "reason"}. Never throws for a sample's failure.
nlohmann::json run_sample(const UqPlan& plan, std::size_t i, const std::filesystem::path& work_dir);

/// The file of sample i's record under DIR.
std::string sample_record_name(std::size_t i);

}  // namespace aspi::app
