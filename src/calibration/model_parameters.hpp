// Named access to the fittable constants of a calibrated interface (get, set, dimension, unit).
#pragma once

#include <string>
#include <vector>

#include "core/dimension.hpp"
#include "drivers/interface_definition.hpp"

namespace aspi::calibration {

/// Dimension of a fittable parameter (angle for delta_cs, length for band_thickness,
/// stiffness_per_area for k_t and k_n,
/// inverse_length for c_alpha and c_zeta, dimensionless otherwise). Throws std::invalid_argument
/// for a name not in fittable_parameters().
core::Dimension parameter_dimension(const std::string& name);
/// The unit parameters are written in (model files, reports): "deg", "mm", "kPa/mm", "1/m", "".
std::string parameter_unit(const std::string& name);
/// SI value -> value in parameter_unit(name).
double to_display_unit(const std::string& name, double si);

/// Value of a parameter in SI (delta_cs in rad; h_hat = h t_s).
double get_parameter(const drivers::InterfaceDefinition& d, const std::string& name);
/// Sets a parameter (SI) and what follows from it (M_c = tan delta_cs; h = h_hat / t_s, also
/// when t_s = band_thickness changes).
void set_parameter(drivers::InterfaceDefinition& d, const std::string& name, double value);

}  // namespace aspi::calibration
