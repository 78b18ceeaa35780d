// Reads soil and interface model files (models/*.yaml) into calibrated CNS interface parameters.
#pragma once

#include "drivers/interface_definition.hpp"
#include "io/input_node.hpp"

namespace aspi::cases {

drivers::SoilProperties read_soil(const io::InputNode& node);
/// Reads an interface model mapping (its `soil:` a path or inline). Parameters are derived:
/// R_n = R_max/d50 and the hardness rule give r; t_s = d50 (n_min + (n_max - n_min) r);
/// h = h_hat / t_s; n_b = `auto` is solved so that a CNL direct shear at the reference stress
/// peaks at delta_peak. Throws core::InputError for bad input.
drivers::InterfaceDefinition read_interface_model(const io::InputNode& node);

}  // namespace aspi::cases
