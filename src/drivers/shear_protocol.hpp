// Displacement protocols of element tests: monotonic, two-way cyclic, and post-cyclic pull-out.
#pragma once

#include <vector>

namespace aspi::drivers {

/// A displacement-controlled protocol (thesis programme, docs/theory.md section 10): first a pull
/// to +amplitude, then two-way cycles between +amplitude and -amplitude, then optionally a final
/// monotonic pull. A cycle is pull to +A, push to -A, and back to 0... encoded as turning points.
struct ShearProtocol {
  double monotonic_displacement = 0.0;    ///< monotonic pull length (m) when cycles == 0
  double amplitude = 0.0;                 ///< cyclic displacement amplitude A (m)
  int cycles = 0;                         ///< number of two-way cycles
  double post_cyclic_displacement = 0.0;  ///< pull after the cycles (m), 0 for none

  /// Absolute slip positions at which the direction reverses or the test ends, in order.
  /// Each cycle is 0 -> +A -> -A -> 0; the post-cyclic pull starts from 0.
  std::vector<double> turning_points() const;
  /// Index (into turning_points) of the last point of cycle k (0-based), for reporting.
  int cycle_end_index(int k) const { return 3 * k + 2; }
};

}  // namespace aspi::drivers
