// Runs one sample of a study: its case built, solved on one rank or a group, its summary kept.
#pragma once

#include <petscsys.h>  // MPI_Comm (PETSc includes mpi.h without its C++ bindings)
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

/// Runs sample i (its case built by the plan, solved on `comm`: PETSC_COMM_SELF, or a group of
/// ranks for a long line) and returns its record: {"sample", "inputs": {column: value in its
/// unit}, "ok", "results"} or, when its case is rejected or the solve fails, {"ok": false,
/// "reason"}. Collective on `comm`; the record is complete on the group's rank 0 only. Never
/// throws for a sample's failure.
nlohmann::json run_sample(const UqPlan& plan, std::size_t i, const std::filesystem::path& work_dir,
                          MPI_Comm comm = MPI_COMM_SELF);

/// The file of sample i's record under DIR.
std::string sample_record_name(std::size_t i);

}  // namespace aspi::app
