// Secant shear modulus after Oztoprak & Bolton (2013), dry and unsaturated (docs/theory.md section
// 1).
#pragma once

#include "soil/soil_constants.hpp"

namespace aspi::soil {

/// Oztoprak & Bolton (2013) modulus G = A*G_ref/(1 + e)^3 * (sigma/p_ref)^m [Pa].
/// A and m are the strain-dependent coefficients A(gamma), m(gamma) (clean sand at gamma = 10 %:
/// A = 126, m = 1 with p_ref = G_ref = p_a = 100 kPa). p_ref and G_ref are explicit because
/// published coefficients come in different units (the thesis's clayey-sand A = 6.113,
/// M = 0.448 only make sense for other reference values; the model file chooses them).
/// @param A stiffness coefficient [-], > 0
/// @param m stress exponent [-], >= 0
/// @param e void ratio [-], >= 0
/// @param sigma mean effective confining stress [Pa], compression +, >= 0
/// @param p_ref reference stress that normalises sigma [Pa], > 0
/// @param G_ref reference modulus that scales the result [Pa], > 0
double oztoprak_bolton_G(double A, double m, double e, double sigma, double p_ref = p_atm,
                         double G_ref = p_atm);

/// Unsaturated modulus G_u = A*G_ref/(1 + e)^3 * ((sigma_net + chi*s)/p_ref)^M [Pa]: the
/// Oztoprak-Bolton form driven by the Bishop stress.
/// @param A stiffness coefficient [-], > 0
/// @param M stress exponent [-], >= 0
/// @param e void ratio [-], >= 0
/// @param sigma_net mean net confining stress [Pa], compression +, >= 0
/// @param s matric suction [Pa], >= 0
/// @param chi Bishop parameter [-], 0 <= chi <= 1 (chi = S_r^kappa)
/// @param p_ref reference stress [Pa], > 0
/// @param G_ref reference modulus [Pa], > 0
double unsaturated_G(double A, double M, double e, double sigma_net, double s, double chi,
                     double p_ref = p_atm, double G_ref = p_atm);

}  // namespace aspi::soil
