// The schema of calibration specs (`kind: calibration`): every key, its unit and meaning.
#pragma once

#include "io/input_schema.hpp"

namespace aspi::cases {

/// Sections "", "dem" and its parts, "tests[]", "fit" and its parts of a calibration spec;
/// read_calibration_spec takes its allowed keys and choices from here.
const io::InputSchema& calibration_spec_schema();

}  // namespace aspi::cases
