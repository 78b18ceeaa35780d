// Constants of the soil relations: core's pi, g, p_atm plus water and unit helpers (docs/theory.md
// section 1).
#pragma once

#include "core/constants.hpp"

namespace aspi::soil {

using core::g;      ///< standard gravity [m/s^2]
using core::p_atm;  ///< atmospheric reference pressure p_a [Pa] (Oztoprak-Bolton, Bolton)
using core::pi;     ///< circle constant [-]

/// One kilopascal [Pa]; the empirical fits of the thesis take stresses in kPa.
inline constexpr double kPa = 1e3;
/// Density of water [kg/m^3].
inline constexpr double rho_w = 1000.0;
/// Unit weight of water gamma_w = rho_w * g [N/m^3].
inline constexpr double gamma_w = rho_w * g;
/// Degrees to radians [rad/deg].
inline constexpr double deg = pi / 180.0;

}  // namespace aspi::soil
