// Measured values of a case converted to report units.
#include "report/measured_json.hpp"

#include <cmath>
#include <optional>
#include <string>

#include "core/constants.hpp"
#include "io/json_number.hpp"

namespace aspi::report {

nlohmann::json measured_json(const cases::MeasuredResults& m) {
  nlohmann::json out = nlohmann::json::object();
  auto put = [&out](const std::string& key, const std::optional<double>& value, double unit) {
    if (value) io::put_number(out, key, *value / unit);
  };
  const double deg = core::pi / 180.0;
  put("peak_resistance_kN_per_m", m.peak_resistance, 1e3);
  put("critical_displacement_mm", m.critical_displacement, 1e-3);
  put("peak_displacement_mm", m.peak_displacement, 1e-3);
  put("residual_resistance_kN_per_m", m.residual_resistance, 1e3);
  put("degradation_factor", m.degradation_factor, 1.0);
  put("post_cyclic_factor", m.post_cyclic_factor, 1.0);
  put("settlement_mm", m.settlement, 1e-3);
  put("dgamma_kN_per_m3", m.dgamma, 1e3);
  put("psi_max_deg", m.psi_max, deg);
  put("degree_of_saturation", m.degree_of_saturation, 1.0);
  put("peak_shear_stress_kPa", m.peak_shear_stress, 1e3);
  put("peak_friction_angle_deg", m.peak_friction_angle, deg);
  return out;
}

}  // namespace aspi::report
