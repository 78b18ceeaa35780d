// At-rest earth pressure coefficient K0 after Jaky (docs/theory.md section 5).
#pragma once

namespace aspi::soil {

/// Jaky's at-rest coefficient K0 = 1 - sin(phi) [-].
/// @param phi effective friction angle [rad], 0 <= phi < pi/2
/// @throws std::invalid_argument outside that range
double k0_jaky(double phi);

}  // namespace aspi::soil
