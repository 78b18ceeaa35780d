// Ground displacement patterns applied at the far end of the soil springs (science.md section 9).
#pragma once

#include <array>

namespace aspi::pipeline {

/// Ground displacement pattern, applied at the far end of the springs and scaled by the ground
/// factor of the load stage (science.md section 9).
struct GroundMovement {
  enum class Kind {
    none,
    block,  ///< uniform delta over x_start <= x <= x_end (half of it exactly at either edge)
    step,   ///< -delta/2 before x_start, +delta/2 after it, 0 at it (transverse fault-like step)
  };
  Kind kind = Kind::none;
  int component = 0;     ///< 0 axial, 1 lateral (y), 2 vertical (z)
  double x_start = 0.0;  ///< chainage where the pattern starts (m)
  double x_end = 0.0;    ///< chainage where a block ends (m)
  double delta = 0.0;    ///< amplitude (m)
  /// Ground displacement at chainage x (m) for ground factor 1 (m), in the pipe's local frame
  /// there: [axial (along increasing chainage), lateral, vertical (up)].
  std::array<double, 3> at(double x) const;
};

}  // namespace aspi::pipeline
