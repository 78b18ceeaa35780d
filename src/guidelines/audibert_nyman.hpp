// Critical displacement u_c of a curve after Audibert & Nyman (1977) (docs/theory.md section 4).
#pragma once

#include <vector>

namespace aspi::guidelines {

/// Result of the Audibert-Nyman construction.
struct AudibertNymanResult {
  double u_c;     ///< critical displacement [m]: the secant through 70 % of the peak meets the peak
  double F_peak;  ///< peak force (or resistance per length, same unit as the input), > 0
  double u_peak;  ///< displacement at the first sample reaching the peak [m]
  double u_70;    ///< displacement where the curve first reaches 0.7*F_peak [m] (interpolated)
};

/// Audibert-Nyman critical displacement: the secant from the origin through the first point where
/// the force reaches 70 % of the peak (found by linear interpolation between samples) meets the
/// horizontal line through the peak at u_c = u_70/0.7.
/// @param u displacements [m], same length as F, at least 2 samples, ordered along the test
/// @param F forces [any unit], the peak must be > 0
/// @throws std::invalid_argument for mismatched or too short input, non-finite values or a
///         non-positive peak
AudibertNymanResult audibert_nyman(const std::vector<double>& u, const std::vector<double>& F);

}  // namespace aspi::guidelines
