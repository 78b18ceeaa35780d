// The schemas of soil and interface model files: every key, its unit and meaning.
#pragma once

#include "io/input_schema.hpp"

namespace aspi::cases {

/// Sections "", "shear_modulus", "retention", "critical_state" of a soil model (read_soil).
const io::InputSchema& soil_model_schema();

/// Sections "", "surface", "friction", "cns_model", "cns_model.band_thickness_d50",
/// "unsaturated" of an interface model (read_interface_model).
const io::InputSchema& interface_model_schema();

}  // namespace aspi::cases
