// PRCI (2009) axial spring: alpha bounds, T with K from K0 to 2 (docs/theory.md section 5).
#pragma once

namespace aspi::guidelines {

/// PRCI (2009) lower-bound adhesion factor alpha = 0.7*(120/c_u)^0.8 <= 1 with c_u in kPa [-]
/// (1 for c_u -> 0).
/// @param c_u undrained shear strength [Pa], >= 0
double prci2009_alpha_lower(double c_u);

/// PRCI (2009) upper-bound adhesion factor alpha = 0.5*(550/c_u)^0.8 <= 1 with c_u in kPa [-].
/// @param c_u undrained shear strength [Pa], >= 0
double prci2009_alpha_upper(double c_u);

/// Inputs of the PRCI (2009) axial resistance.
struct Prci2009AxialInput {
  double D;        ///< pipe outside diameter [m], > 0
  double sigma_c;  ///< effective vertical stress at the pipe centreline gamma'*H [Pa], compression
                   ///< +, >= 0
  double K;        ///< lateral earth pressure coefficient [-], 0 < K <= 2: K0 for loose soil up to
                   ///< 2 for dense dilative soil
  double phi_m;    ///< peak soil friction angle [rad], 0 <= phi_m < pi/2
  double f;        ///< coating factor [-], 0 < f <= 1
  double alpha;    ///< adhesion factor [-], 0 <= alpha <= 1 (e.g. prci2009_alpha_lower)
  double c;        ///< cohesion / undrained strength [Pa], >= 0
};

/// PRCI (2009) axial resistance per unit length
/// T = pi*D*alpha*c + pi*D*(1 + K)/2*sigma_c'*tan(f*phi_m) [N/m].
double prci2009_axial_T(const Prci2009AxialInput& in);

}  // namespace aspi::guidelines
