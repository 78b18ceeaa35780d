// Physical and mathematical constants shared by all modules (SI units).
#pragma once

namespace aspi::core {

/// Gravitational acceleration [m/s^2]. The thesis uses 9.8 in the DEM; 9.81 here.
inline constexpr double g = 9.81;

/// Atmospheric reference pressure p_a of the thesis [Pa] (Oztoprak-Bolton G, Bolton).
inline constexpr double p_atm = 100e3;

/// Ratio of a circle's circumference to its diameter [-].
inline constexpr double pi = 3.14159265358979323846;

}  // namespace aspi::core
