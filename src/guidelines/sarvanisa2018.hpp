// Sarvanis et al. (2018) softening axial soil spring t(u) (docs/theory.md section 5).
#pragma once

namespace aspi::guidelines {

/// Parameters of the Sarvanis et al. (2018) axial spring. Before u_c the resistance rises linearly
/// to its peak; beyond, the extra (dilation) normal stress and the friction coefficient decay
/// exponentially with u' = u - u_c towards their residual values.
struct Sarvanisa2018Spring {
  double D;            ///< pipe outside diameter [m], > 0
  double sigma_c;      ///< effective vertical stress at the pipe centre [Pa], compression +, >= 0
  double K0;           ///< at-rest earth pressure coefficient [-], > 0
  double dsigma_peak;  ///< dilation-induced normal stress increase at the peak dsigma_D' [Pa], >= 0
  double dsigma_res;   ///< residual normal stress increase [Pa], >= 0
  double phi_m;        ///< peak friction angle [rad], 0 <= phi_m < pi/2
  double phi_res;      ///< residual (critical-state) friction angle [rad], 0 <= phi_res < pi/2
  double f;            ///< coating factor [-], 0 < f <= 1
  double u_c;          ///< displacement to the peak [m], > 0
  double a_s = 9000.0;  ///< decay rate of the post-peak softening [1/m] (9 per mm), > 0
};

/// Axial resistance per unit length t(u) [N/m], odd in u (t(-u) = -t(u)):
/// |u| <= u_c: t = pi*D*(u/u_c)*[(1 + K0)/2*sigma_c' + dsigma_peak]*tan(f*phi_m);
/// beyond: t = pi*D*[(1 + K0)/2*sigma_c' + dsigma(u')]*mu(u'), u' = |u| - u_c,
/// dsigma = dsigma_res + (dsigma_peak - dsigma_res)*exp(-a_s*u'),
/// mu = tan(f*phi_res) + (tan(f*phi_m) - tan(f*phi_res))*exp(-a_s*u').
/// @param u relative axial displacement [m], sign gives the direction
double sarvanisa2018_t(const Sarvanisa2018Spring& p, double u);

}  // namespace aspi::guidelines
