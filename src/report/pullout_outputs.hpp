// summary.json and history.csv of a pull-out run (keys and columns carry their units).
#pragma once

#include <nlohmann/json.hpp>

#include <string>

#include "cases/case_runner.hpp"

namespace aspi::report {

/// summary.json of a pull-out run: case, title, kind, interface_model, the loading
/// (nominal_pressure_kPa, suction_kPa, diameter_mm, k_cns_kPa_per_mm), and the results
/// peak_resistance_kN_per_m, critical_displacement_mm (Audibert-Nyman), peak_displacement_mm,
/// residual_resistance_kN_per_m (after 20 mm of first pull, or its end), final_settlement_mm (down
/// +), initial_mean_contact_pressure_kPa, steps; for cyclic runs `cycles` ([{cycle,
/// loading_peak_kN_per_m, unloading_peak_kN_per_m}]), degradation_factor (T_u/T_1) and, with a
/// post-cyclic pull, post_cyclic_factor (T_p/T_1); `measured` repeats the case's measured values.
nlohmann::json pullout_summary(const cases::CaseResult& result);

/// history.csv of a pull-out run, one row per committed step: step, displacement_mm,
/// force_kN_per_m, mean_contact_pressure_kPa, <point>_pressure_kPa for crown, shoulder,
/// springline, haunch and invert, mean_shear_stress_kPa, settlement_mm (down +).
std::string pullout_history_csv(const cases::CaseResult& result);

}  // namespace aspi::report
