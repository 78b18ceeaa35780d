// The schema of element-test case files (pull-out, direct shear): every key, its unit and meaning.
#pragma once

#include "io/input_schema.hpp"

namespace aspi::cases {

/// Sections "", "pipe", "box", "normal", "protocol", "measured" of a `kind: pullout` or
/// `kind: direct_shear` case file; read_case takes its allowed keys and choices from here.
const io::InputSchema& element_case_schema();

}  // namespace aspi::cases
