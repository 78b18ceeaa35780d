// The criteria of the pipeline post-processing: strain limits of the strain checks and the
// shakedown/ratcheting criterion of cycling pipelines (the values come from a case's keys).
#pragma once

#include <limits>

namespace aspi::pipeline::results {

/// Strain limits of the strain checks (m/m, magnitudes).
struct StrainLimits {
  /// Tensile strain limit (m/m); NaN when the case gives none (no tensile check).
  double tensile = std::numeric_limits<double>::quiet_NaN();
  /// Compressive strain limit (m/m, magnitude); NaN for CSA Z662 Annex C at each step's pressure.
  double compressive = std::numeric_limits<double>::quiet_NaN();
  /// Specified minimum yield strength (Pa) for the CSA cap of the hoop stress; NaN: no cap.
  double yield_strength = std::numeric_limits<double>::quiet_NaN();
  bool csa_compressive() const { return !(compressive > 0.0); }
};

/// Shakedown against ratcheting: with d_k the largest translational displacement change (m) of
/// any node from the end of cycle k-1 to the end of cycle k, the response ratchets when the last
/// cycle's d_N > ratio d_1 and d_N > floor; it shakes down otherwise (undetermined with fewer
/// than two cycles).
struct CyclicCriterion {
  double ratio = 0.05;  ///< last-cycle over first-cycle increment (-)
  double floor = 1e-5;  ///< absolute floor (m) per cycle: 0.01 mm
};

}  // namespace aspi::pipeline::results
