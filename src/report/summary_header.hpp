// What every summary.json starts with (the case's identity) and the report units it uses.
#pragma once

#include <nlohmann/json.hpp>

#include "cases/case_file.hpp"

namespace aspi::report {

/// SI value of one report unit: divide an SI quantity by these to report it.
namespace report_unit {
inline constexpr double kN_per_m = 1e3;    ///< N/m in one kN/m
inline constexpr double kPa = 1e3;         ///< Pa in one kPa
inline constexpr double mm = 1e-3;         ///< m in one mm
inline constexpr double kPa_per_mm = 1e6;  ///< Pa/m in one kPa/mm
}  // namespace report_unit

/// {case, case_file, title, kind, interface_model} of a case.
nlohmann::json case_summary_header(const cases::CaseDefinition& c);

}  // namespace aspi::report
