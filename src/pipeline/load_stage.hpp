// Load stages of a pipeline analysis: temperature, pressure and ground-movement targets.
#pragma once

#include <string>

namespace aspi::pipeline {

/// Target loads at the end of a stage; they ramp linearly from the previous stage's targets (or
/// zero) in `steps` equal increments of the load factor, cut back on non-convergence.
struct LoadStage {
  std::string name;
  double dT = 0.0;             ///< temperature change from installation (K)
  double pressure = 0.0;       ///< internal pressure (Pa)
  double ground_factor = 0.0;  ///< multiplier of the ground movement pattern (-)
  int steps = 10;              ///< nominal load increments (-), >= 1
  int cycle = 0;  ///< the load cycle this stage belongs to (1, 2, ...), 0 outside any cycle
};

}  // namespace aspi::pipeline
