// Peak dilation angle from Bolton's (1986) dilatancy index, thesis form (docs/theory.md section 1).
#pragma once

#include <limits>

namespace aspi::soil {

/// Coefficients of the simplified Bolton relation used by the thesis:
/// psi_max = (A_psi/a_psi) * I_R [deg], I_R = I_D*(Q - ln sigma_f') - R,
/// Q = Q_0 + Q_1*ln(sigma_i'), stresses in kPa inside the logarithms.
struct BoltonDilatancyParams {
  double a_psi = 0.62;  ///< ratio (phi_max - phi_cv)/psi_max [-], > 0
  double A_psi = 3.8;   ///< (phi_max - phi_cv)/I_R [deg], >= 0
  double Q_0 = 7.1;     ///< constant part of Q [-]
  double Q_1 = 0.75;    ///< slope of Q against ln(sigma_i' in kPa) [-]
  double R = 1.0;       ///< Bolton's R [-]
  /// Upper bound of I_R [-]. Bolton (1986) limits I_R to 4; the thesis applies no upper bound
  /// (its worked check, I_R = 4.37, needs none), so the default is +infinity.
  double I_R_max = std::numeric_limits<double>::infinity();
};

/// Relative dilatancy index I_R = I_D*(Q - ln sigma_f') - R [-], before any bound.
/// @param I_D relative density [-], 0 <= I_D <= 1
/// @param sigma_i initial mean effective normal stress [Pa], compression +, > 0
/// @param sigma_f mean effective normal stress at failure [Pa], compression +, > 0
double bolton_relative_dilatancy_index(double I_D, double sigma_i, double sigma_f,
                                       const BoltonDilatancyParams& p = {});

/// Peak dilation angle psi_max [rad], >= 0. A negative I_R means the soil is too loose or too
/// highly stressed to dilate at peak (it contracts to critical state), so psi_max is 0 there:
/// that is the physical meaning of the bound, not the hiding of an error.
/// @param I_D relative density [-], 0 <= I_D <= 1
/// @param sigma_i initial mean effective normal stress [Pa], compression +, > 0
/// @param sigma_f mean effective normal stress at failure [Pa], compression +, > 0 (the thesis
///                takes sigma_f' ~ sigma_i' = gamma'*H*(1 + K0)/2)
double bolton_psi_max(double I_D, double sigma_i, double sigma_f,
                      const BoltonDilatancyParams& p = {});

}  // namespace aspi::soil
