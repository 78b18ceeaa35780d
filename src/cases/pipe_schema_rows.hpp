// The pipe keys that element-test cases and pipeline cases share, written once.
#pragma once

#include "io/input_schema.hpp"

namespace aspi::cases::pipe_rows {

/// `pipe.diameter`: outside diameter D (m), the same range for every case kind.
inline io::InputKey diameter() {
  return {"diameter", "length", "required", "outside diameter D", {}, {}, "in (0, 10 m]"};
}
/// `pipe.wall_thickness`: t (m), bounded by D/2 (checked by the reader).
inline io::InputKey wall_thickness() {
  return {"wall_thickness", "length", "required", "wall thickness t, in (0, D/2)"};
}
/// `pipe.density`: the steel's density (kg/m^3).
inline io::InputKey density() {
  return {"density", "density", "required", "steel density", {}, {}, "in (0, 1e5 kg/m^3]"};
}
/// `pipe.contents_weight`: weight of the contents per length (N/m), downward.
inline io::InputKey contents_weight() {
  return {"contents_weight",
          "force/length",
          "0 kN/m",
          "weight of the contents per length",
          {},
          {},
          ">= 0"};
}

}  // namespace aspi::cases::pipe_rows
