// Bishop effective stress with chi = S_r^kappa (docs/theory.md section 1).
#pragma once

namespace aspi::soil {

/// Bishop's effective-stress parameter chi = S_r^kappa [-] (kappa 1 clean sand, 2 clayey and
/// silty soils; kappa_int 2.5 at the clayey-sand/steel interface).
/// @param S_r degree of saturation [-], 0 <= S_r <= 1
/// @param kappa fitting exponent [-], >= 0
double chi_from_saturation(double S_r, double kappa);

/// Bishop effective stress sigma' = sigma_net + chi*s [Pa], compression +.
/// @param sigma_net net normal stress (total minus pore-air pressure) [Pa], compression +
/// @param s matric suction (pore-air minus pore-water pressure) [Pa], >= 0
/// @param chi Bishop parameter [-], 0 <= chi <= 1
double bishop_stress(double sigma_net, double s, double chi);

}  // namespace aspi::soil
