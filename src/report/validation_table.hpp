// The `aspi validate` table: measured peaks of the thesis tests against aspi and two baselines.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cases/case_runner.hpp"

namespace aspi::report {

/// One test of the table; resistances per length (N/m).
struct ValidationTest {
  std::string name;  ///< case name (file stem)
  double D = 0.0;    ///< pipe diameter (m), for T/(pi D)
  double measured = 0.0;
  double aspi = 0.0;
  double ala2001 = 0.0;
  double thesis = 0.0;
};

/// The tests of one set and the RMSE of T/(pi D) against the measured value per column (Pa).
struct ValidationSet {
  std::vector<ValidationTest> tests;
  double rmse_aspi = 0.0;
  double rmse_ala2001 = 0.0;
  double rmse_thesis = 0.0;
};

struct ValidationTable {
  ValidationSet dry;          ///< dry sand (soil without a retention curve)
  ValidationSet unsaturated;  ///< clayey sand, saturated and unsaturated
};

/// The case files of `directory` (*.yaml, sorted by name) whose `measured:` gives a
/// peak_resistance; a file that cannot be parsed is kept so that running it reports the error.
std::vector<std::filesystem::path> validation_case_files(const std::filesystem::path& directory);

/// Builds the table from successful pull-out results that have a measured peak (others are
/// skipped). Baselines as in guideline_baselines.hpp; throws std::invalid_argument if a case
/// lacks what a baseline needs.
ValidationTable build_validation_table(const std::vector<const cases::CaseResult*>& results);

/// Root-mean-square of (T_model - T_measured)/(pi D) over the tests (Pa); 0 for no tests.
double rmse_normalised(const std::vector<ValidationTest>& tests, double ValidationTest::*column);

/// The table as JSON: {"sets": {"dry": {"rmse_kPa": {"aspi", "ala2001", "thesis"}, "tests":
/// [{"name", "measured_kN_per_m", "aspi_kN_per_m", "ala2001_kN_per_m", "thesis_kN_per_m"}]},
/// "unsaturated": {...}}}. A set without tests has an empty rmse_kPa object.
nlohmann::json validation_json(const ValidationTable& table);

/// The table as aligned text: test, measured, aspi, ALA 2001, thesis (kN/m) for each set, and
/// the RMSE of T/(pi D) (kPa) per column.
std::string validation_text(const ValidationTable& table);

}  // namespace aspi::report
