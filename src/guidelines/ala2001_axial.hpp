// ALA (2001) axial spring: alpha(c_u), coating factor f and T_u (docs/theory.md section 5).
#pragma once

#include <string_view>

namespace aspi::guidelines {

/// Pipe coatings of the ALA (2001) coating-dependent factor f (delta = f*phi').
enum class Coating {
  concrete,             ///< f = 1.0
  coal_tar,             ///< f = 0.9
  rough_steel,          ///< f = 0.8
  smooth_steel,         ///< f = 0.7
  fusion_bonded_epoxy,  ///< f = 0.6
  polyethylene,         ///< f = 0.6
};

/// Coating factor f [-] of ALA (2001).
double coating_factor(Coating coating);

/// Coating from its name: "concrete", "coal_tar", "rough_steel", "smooth_steel",
/// "fusion_bonded_epoxy" (or "fbe"), "polyethylene" (or "pe"); case-sensitive.
/// @throws std::invalid_argument for any other name
Coating coating_from_name(std::string_view name);

/// Coating factor f [-] from the coating's name (see coating_from_name).
double coating_factor(std::string_view name);

/// ALA (2001) adhesion factor alpha = 0.608 - 0.123*c - 0.274/(c^2 + 1) + 0.695/(c^3 + 1) with c
/// the undrained strength in kips/ft^2 (1 ksf = 47.880 kPa), capped at 1 [-]. The correlation
/// reaches 0 near c_u = 234 kPa (4.9 ksf); beyond that it has no meaning and the call throws.
/// @param c_u undrained shear strength [Pa], >= 0
double ala2001_alpha(double c_u);

/// Inputs of the ALA (2001) axial resistance.
struct Ala2001AxialInput {
  double D;        ///< pipe outside diameter including coating [m], > 0
  double sigma_c;  ///< effective vertical stress at the pipe centreline gamma'*H [Pa], compression
                   ///< +, >= 0
  double K0;       ///< at-rest earth pressure coefficient [-], > 0
  double phi;      ///< soil internal friction angle [rad], 0 <= phi < pi/2
  double f;        ///< coating factor [-], 0 < f <= 1
  double c_u;      ///< undrained shear strength (0 for sand) [Pa], >= 0
};

/// ALA (2001) axial resistance per unit length
/// T_u = pi*D*alpha*c_u + pi*D*(1 + K0)/2*sigma_c'*tan(f*phi') [N/m].
double ala2001_axial_T(const Ala2001AxialInput& in);

}  // namespace aspi::guidelines
