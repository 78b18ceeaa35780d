// The two baselines `aspi validate` compares against: ALA 2001 and the thesis closed form.
#pragma once

#include "cases/case_file.hpp"

namespace aspi::report {

/// ALA 2001 axial resistance T_u (N/m) of a pull-out case (docs/theory.md section 5):
/// sigma_c' = the nominal pressure, K0 and phi' = the soil's (K0 = Jaky 1 - sin(phi_peak) unless
/// the soil file gives it), f from pipe.ala_coating (the thesis cases use rough steel 0.8 for the
/// rough, intermediate and EA pipes and for the clayey sand's turned pipe, smooth steel 0.7,
/// FBE 0.6), and c_u = 0: the sand is drained and the thesis treats the compacted clayey sand
/// with effective-stress parameters, so the adhesion term is absent and suction is ignored, as
/// ALA does. Throws std::invalid_argument when the case has no pipe.ala_coating.
double ala2001_baseline_T(const cases::CaseDefinition& c);

/// The thesis's closed-form peak T (N/m), docs/theory.md section 5.
/// Dry set (Eq. 4-10): G = Oztoprak-Bolton at sigma_i' = (1 + K0)/2 sigma_c'; u_c = the case's
/// measured critical displacement; psi_max = the case's measured psi_max if given, else Bolton's
/// with I_D from the soil's e_max, e_min, e_0 and sigma_f' = sigma_i'; f_R from the surface's
/// effective R_n (hardness rule); dgamma = the case's measured dgamma if given, else the apparent
/// unit weight of the pipe (weight per length over pi D^2/4) minus the soil's unit weight.
/// Unsaturated set (Eq. 6-4): the case's measured u_c, psi_max and dgamma; c_int' and delta' =
/// the interface model's cohesion and peak angle; chi_int = S_r^kappa_int and the Bishop chi of
/// G_u = S_r^kappa_G, with S_r the case's measured degree_of_saturation if given, else the
/// soil's retention curve at the case suction; G_u from the soil's modulus law at sigma_i_net =
/// (1 + K0)/2 sigma_c_net. Throws std::invalid_argument when a needed measured value is missing.
double thesis_baseline_T(const cases::CaseDefinition& c);

/// True when the case belongs to the unsaturated set: its soil has a water-retention curve (it
/// can carry suction), whether or not this test is saturated.
bool in_unsaturated_set(const cases::CaseDefinition& c);

}  // namespace aspi::report
