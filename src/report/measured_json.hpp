// The measured results of a case as a JSON object, keys with their units (for summaries).
#pragma once

#include <nlohmann/json.hpp>

#include "cases/case_file.hpp"

namespace aspi::report {

/// Only the fields the case gives: peak_resistance_kN_per_m, critical_displacement_mm,
/// residual_resistance_kN_per_m, degradation_factor, post_cyclic_factor, settlement_mm,
/// dgamma_kN_per_m3, psi_max_deg, degree_of_saturation, peak_shear_stress_kPa,
/// peak_friction_angle_deg. An empty object when there are none.
nlohmann::json measured_json(const cases::MeasuredResults& measured);

}  // namespace aspi::report
