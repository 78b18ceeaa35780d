// Least-squares fit of the van Genuchten curve to measured (s, S_r) pairs (docs/theory.md section
// 1).
#pragma once

#include <utility>
#include <vector>

#include "soil/van_genuchten.hpp"

namespace aspi::soil {

/// Fits S_r = [1 + (a*s)^n]^(-m) to measured points by Levenberg-Marquardt on the residuals in
/// S_r, from a fixed grid of starting points (deterministic), keeping the best. The parameters
/// are searched in log space inside a box, a in [1e-9, 1e-1] 1/Pa, n in [0.02, 20] and m in
/// [1e-3, 10] (n in [1.001, 21] with the Mualem restriction), so the result is always a valid
/// curve. With few points the three-parameter problem is often not identifiable: a -> 0 with
/// m -> infinity tends to the stretched exponential exp(-m*(a*s)^n), and the optimum then lies
/// on the edge of the box (it does for the thesis's clayey sand); prefer mualem = true there.
/// @param s_Sr pairs (matric suction s [Pa], >= 0; degree of saturation S_r [-], in (0, 1]);
///             a point at s = 0 is matched by every curve and only counts in the residual
/// @param mualem true imposes m = 1 - 1/n (two free parameters), false fits a, n, m
/// @throws std::invalid_argument for bad points or fewer points with s > 0 than free parameters
VanGenuchten fit_van_genuchten(const std::vector<std::pair<double, double>>& s_Sr, bool mualem);

}  // namespace aspi::soil
