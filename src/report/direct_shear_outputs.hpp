// summary.json and history.csv of an interface direct-shear run (units in keys and columns).
#pragma once

#include <nlohmann/json.hpp>

#include <string>

#include "cases/case_runner.hpp"

namespace aspi::report {

/// summary.json of a direct shear: case, title, kind, interface_model, normal_condition (cnl or
/// cns), initial_normal_stress_kPa, k_cns_kPa_per_mm (cns only), suction_kPa; the peak
/// (peak_shear_stress_kPa, peak_stress_ratio = max |tau|/sigma_n, peak_friction_angle_deg =
/// atan of it, displacement_at_peak_mm), the end state (final_shear_stress_kPa,
/// final_normal_stress_kPa, final_stress_ratio, final_friction_angle_deg,
/// final_normal_displacement_mm), max_dilation_mm (largest opening, dilation +), steps and the
/// case's measured values.
nlohmann::json direct_shear_summary(const cases::CaseResult& result);

/// history.csv of a direct shear, one row per committed step: step, displacement_mm,
/// shear_stress_kPa, normal_stress_kPa (compression +), normal_displacement_mm (dilation +),
/// void_ratio (of the shear band).
std::string direct_shear_history_csv(const cases::CaseResult& result);

}  // namespace aspi::report
