// Thesis closed-form peak axial resistance: dry Eq. 4-10, unsaturated Eq. 6-4 (docs/theory.md
// section 5).
#pragma once

namespace aspi::guidelines {

/// Inputs of the dry/saturated closed form (thesis Eq. 4-10).
struct ThesisDryInput {
  double D;  ///< pipe outside diameter [m], > 0
  double
      sigma_c;  ///< effective vertical stress at the pipe centre gamma'*H [Pa], compression +, >= 0
  double K0;    ///< at-rest earth pressure coefficient [-], > 0
  double G;     ///< soil shear modulus at the interface strain (Oztoprak-Bolton) [Pa], >= 0
  double u_c;   ///< critical (Audibert-Nyman) displacement [m], >= 0
  double psi_max;  ///< peak dilation angle of the interface [rad], 0 <= psi_max < pi/2
  double dgamma;   ///< apparent pipe unit weight minus soil bulk unit weight [N/m^3]; < 0 for a
                   ///< pipe lighter than the soil it displaces
  double f_R;      ///< roughness factor [-], > 0 (delta = f_R*phi')
  double phi;      ///< soil peak friction angle phi' [rad], 0 <= f_R*phi' < pi/2
};

/// Mean normal stresses on the pipe in Eq. 4-10 and the resulting resistance.
struct ThesisDryTerms {
  double sigma_0;     ///< initial mean contact stress gamma'*H*(1 + K0)/2 [Pa], compression +
  double dsigma_dil;  ///< constrained dilation 2*G*(u_c/D)*tan(psi_max) = k_n*u_r with
                      ///< k_n = 4G/D and u_r = u_c*tan(psi_max)/2 [Pa], compression +
  double dsigma_w;    ///< pipe weight in excess of the displaced soil, (D/4)*dgamma [Pa]
  double sigma_n;     ///< sum of the three [Pa], compression +
  double tan_delta;   ///< interface friction coefficient tan(f_R*phi') [-]
  double T;           ///< peak axial resistance per unit length pi*D*sigma_n*tan_delta [N/m]
};

/// Dry Eq. 4-10: T = pi*D*(gamma'*H*(1 + K0)/2 + 2*G*(u_c/D)*tan(psi_max) + (D/4)*dgamma)
/// * tan(f_R*phi'). Returns every term.
/// @throws std::invalid_argument for out-of-domain inputs or a mean normal stress < 0
ThesisDryTerms thesis_dry_terms(const ThesisDryInput& in);

/// Peak axial resistance of Eq. 4-10 [N/m].
double thesis_dry_T(const ThesisDryInput& in);

/// Inputs of the unsaturated closed form (thesis Eq. 6-4).
struct ThesisUnsaturatedInput {
  double D;            ///< pipe outside diameter [m], > 0
  double sigma_c_net;  ///< net vertical stress at the pipe centre [Pa], compression +, >= 0
  double K0;           ///< at-rest earth pressure coefficient [-], > 0
  double c_int;        ///< effective interface cohesion c_int' [Pa], >= 0
  double chi_int;      ///< interface Bishop parameter S_r^kappa_int [-], 0 <= chi_int <= 1
  double s;            ///< matric suction, constant during shearing [Pa], >= 0
  double G_u;          ///< unsaturated shear modulus (Bishop-stress Oztoprak-Bolton) [Pa], >= 0
  double u_c;          ///< critical displacement [m], >= 0
  double psi_max_u;    ///< peak dilation angle in the unsaturated soil [rad], 0 <= psi < pi/2
  double dgamma;       ///< apparent pipe unit weight minus soil bulk unit weight [N/m^3]
  double delta;        ///< effective interface friction angle delta' [rad], 0 <= delta' < pi/2
};

/// Stresses on the pipe in Eq. 6-4 and the resulting resistance.
struct ThesisUnsaturatedTerms {
  double sigma_0;     ///< initial mean net contact stress (1 + K0)/2*sigma_c_net [Pa]
  double sigma_suct;  ///< Bishop suction stress chi_int*s [Pa]
  double dsigma_dil;  ///< constrained dilation 2*G_u*(u_c/D)*tan(psi_max_u) [Pa]
  double dsigma_w;    ///< excess pipe weight (D/4)*dgamma [Pa]
  double sigma_n;     ///< sum of the four [Pa], compression +
  double tau;         ///< mean interface shear stress c_int' + sigma_n*tan(delta') [Pa]
  double T;           ///< peak axial resistance per unit length pi*D*tau [N/m]
};

/// Unsaturated Eq. 6-4: T = pi*D*[c_int' + ((1 + K0)/2*sigma_c_net + chi_int*s
/// + 2*G_u*(u_c/D)*tan(psi_max_u) + (D/4)*dgamma)*tan(delta')]. Returns every term.
/// @throws std::invalid_argument for out-of-domain inputs or a mean normal stress < 0
ThesisUnsaturatedTerms thesis_unsaturated_terms(const ThesisUnsaturatedInput& in);

/// Peak axial resistance of Eq. 6-4 [N/m].
double thesis_unsaturated_T(const ThesisUnsaturatedInput& in);

}  // namespace aspi::guidelines
