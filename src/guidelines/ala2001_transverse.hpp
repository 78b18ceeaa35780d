// ALA (2001) App. B transverse springs: lateral, uplift, bearing (docs/theory.md section 5).
#pragma once

namespace aspi::guidelines {

/// Soil and geometry for the ALA (2001) transverse springs.
struct Ala2001TransverseInput {
  double D;      ///< pipe outside diameter including coating [m], > 0
  double H;      ///< depth from the ground surface to the pipe centreline [m], > 0
  double gamma;  ///< effective unit weight of the soil [N/m^3], >= 0
  double phi;    ///< soil internal friction angle [rad], 0 <= phi <= 45 deg
  double c;      ///< soil cohesion (c_u for clay) [Pa], >= 0
};

/// Behaviour class that sets the mobilisation displacements.
enum class SoilBehaviour {
  granular,  ///< sands and gravels
  cohesive,  ///< clays
};

/// Horizontal bearing factor for clay N_ch = 6.752 + 0.065x - 11.063/(x+1)^2 + 7.119/(x+1)^3,
/// x = H/D, capped at 9; 0 when c = 0 [-].
/// @param H centreline depth [m], > 0; @param D diameter [m], > 0; @param c cohesion [Pa], >= 0
double ala2001_N_ch(double H, double D, double c);

/// Horizontal bearing factor for sand N_qh = a + b*x + c*x^2 + d*x^3 + e*x^4, x = H/D, with the
/// ALA coefficients at 20, 25, ..., 45 deg interpolated linearly in phi (the factor itself is
/// interpolated). Between 0 and 20 deg it is interpolated from N_qh = 0 at phi = 0 (the ALA
/// value for phi = 0) to the 20 deg curve [-]. The quartics are fits over the H/D range of the
/// ALA charts; very deep pipes (H/D of 20 and more) leave that range.
/// @param phi friction angle [rad], 0 <= phi <= 45 deg; @param H, D as above
double ala2001_N_qh(double phi, double H, double D);

/// Vertical uplift factor for clay N_cv = 2H/D <= 10; 0 when c = 0 [-].
double ala2001_N_cv(double H, double D, double c);

/// Vertical uplift factor for sand N_qv = phi_deg*H/(44*D) <= N_q [-]; 0 when phi = 0.
double ala2001_N_qv(double phi, double H, double D);

/// Bearing factor N_q = exp(pi*tan(phi))*tan^2(45 deg + phi/2) [-].
/// @param phi friction angle [rad], 0 <= phi < 90 deg
double ala2001_N_q(double phi);

/// Bearing factor N_c = (N_q - 1)*cot(phi), its limit pi + 2 = 5.14 at phi = 0 [-].
double ala2001_N_c(double phi);

/// Bearing factor N_gamma = exp(0.18*phi_deg - 2.5) [-] (ALA's fit; it gives 0.082, not 0, at
/// phi = 0, a negligible term that is kept as written).
double ala2001_N_gamma(double phi);

/// Maximum lateral resistance P_u = N_ch*c*D + N_qh*gamma*H*D [N/m].
double ala2001_lateral_P_u(const Ala2001TransverseInput& in);

/// Lateral mobilisation displacement 0.04*(H + D/2), at most cap_fraction_of_D*D [m]. ALA gives
/// the cap as 0.10 D to 0.15 D; the default takes the upper value 0.15 D.
/// @param cap_fraction_of_D cap as a fraction of D [-], 0.10 <= value <= 0.15
double ala2001_lateral_yield_displacement(double H, double D, double cap_fraction_of_D = 0.15);

/// Maximum uplift resistance Q_u = N_cv*c*D + N_qv*gamma*H*D [N/m].
double ala2001_uplift_Q_u(const Ala2001TransverseInput& in);

/// Uplift mobilisation displacement [m]: granular min(fraction*H, 0.1 D) with fraction 0.01
/// (dense) to 0.02 (loose); cohesive min(fraction*H, 0.2 D) with fraction 0.1 (stiff) to
/// 0.2 (soft).
/// @param fraction_of_H mobilisation as a fraction of H [-], in the range of its behaviour class
double ala2001_uplift_yield_displacement(double H, double D, SoilBehaviour behaviour,
                                         double fraction_of_H);

/// Maximum bearing resistance Q_d = N_c*c*D + N_q*gamma*H*D + N_gamma*gamma*D^2/2 [N/m].
double ala2001_bearing_Q_d(const Ala2001TransverseInput& in);

/// Bearing mobilisation displacement: 0.1 D granular, 0.2 D cohesive [m].
double ala2001_bearing_yield_displacement(double D, SoilBehaviour behaviour);

}  // namespace aspi::guidelines
