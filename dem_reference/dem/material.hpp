// Micro-parameters of one DEM material (the thesis, Chapter 7, Table 7.2) and their pair mixing
// rules.
#pragma once

#include <string>

namespace aspi::dem {

/// Parameters of a particle or wall material. Validated once by validate().
struct Material {
  std::string name = "default";
  double density = 2650.0;         ///< [kg/m^3] solid density
  double kn_over_r = 60e6;         ///< [Pa] normal stiffness per radius: k_n,i = kn_over_r * r_i
  double ks_over_kn = 0.3;         ///< [-] tangential to normal stiffness ratio
  double friction_angle = 0.384;   ///< [rad] inter-particle (or wall) friction angle
  double rolling_stiffness = 0.0;  ///< [-] dimensionless rolling stiffness alpha_r (YADE alphaKr)
  double rolling_strength = 0.0;   ///< [-] dimensionless rolling strength eta_r (YADE etaRoll)
  double restitution = 1.0;        ///< [-] normal restitution for the viscous dashpot (1: none)
  double surface_tension = 0.073;  ///< [N/m] liquid surface tension gamma_t at this particle

  /// Throws std::invalid_argument naming the first bad parameter.
  void validate() const;
};  // struct Material

/// Radius-independent part of the mixing of two materials, tabulated once per material pair.
/// Rules (after YADE's Ip2_CohFrictMat_CohFrictMat_CohFrictPhys):
///   k_n = 2 k_a k_b / (k_a + k_b) with k_i = kn_over_r_i * r_i (so k_n = kn_over_r * r for equal
///   spheres), k_s = mean(ks_over_kn) * k_n, tan(phi) = tan(min(phi_a, phi_b)) (a wall imposes
///   its own angle), k_r = mean(alpha_r) * k_s * r_a * r_b, M_max / F_n = min(eta_a r_a, eta_b
///   r_b), gamma_t = mean(gamma_a, gamma_b) (the scaling law's mean for mixed pairs). Against a
///   wall the wall's radius is taken equal to the sphere's.
struct PairConstants {
  double kn_over_r_a = 0.0;  ///< [Pa]
  double kn_over_r_b = 0.0;  ///< [Pa]
  double ks_over_kn = 0.0;   ///< [-] mean ratio
  double tan_phi = 0.0;      ///< [-] Coulomb coefficient (+inf: no slip)
  double alpha_r = 0.0;      ///< [-] mean dimensionless rolling stiffness
  double eta_a = 0.0;        ///< [-] rolling strength of a
  double eta_b = 0.0;        ///< [-] rolling strength of b
  double beta = 0.0;         ///< [-] viscous damping ratio of the normal dashpot
  double gamma_t = 0.0;      ///< [N/m] surface tension of the bridge liquid
};                           // struct PairConstants

/// Parameters of one contact at given radii.
struct PairParams {
  double k_n = 0.0;          ///< [N/m] normal stiffness
  double k_s = 0.0;          ///< [N/m] tangential stiffness
  double tan_phi = 0.0;      ///< [-] Coulomb coefficient (may be +inf: no slip)
  double k_r = 0.0;          ///< [N m/rad] rolling stiffness
  double rolling_arm = 0.0;  ///< [m] plastic rolling moment per unit normal force
  double beta = 0.0;         ///< [-] viscous damping ratio of the normal dashpot
  double gamma_t = 0.0;      ///< [N/m] surface tension of the bridge liquid
};                           // struct PairParams

/// Damping ratio beta of a linear spring-dashpot giving restitution e (e in (0, 1]).
double damping_ratio_from_restitution(double e);

/// Mixes two materials; b_is_wall: b's friction angle replaces the pair's.
PairConstants mix(const Material& a, const Material& b, bool b_is_wall);

/// Pair parameters at radii r_a, r_b [m] (a wall passes r_b = r_a).
inline PairParams pair_params(const PairConstants& c, double r_a, double r_b) {
  PairParams p;
  const double ka = c.kn_over_r_a * r_a;
  const double kb = c.kn_over_r_b * r_b;
  p.k_n = 2.0 * ka * kb / (ka + kb);
  p.k_s = c.ks_over_kn * p.k_n;
  p.tan_phi = c.tan_phi;
  p.k_r = c.alpha_r * p.k_s * r_a * r_b;
  const double ma = c.eta_a * r_a;
  const double mb = c.eta_b * r_b;
  p.rolling_arm = ma < mb ? ma : mb;
  p.beta = c.beta;
  p.gamma_t = c.gamma_t;
  return p;
}

}  // namespace aspi::dem
