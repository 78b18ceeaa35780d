// Normalised roughness R_n, roughness factor f_R and hardness rule (docs/theory.md sections 1 and
// 8).
#pragma once

namespace aspi::soil {

/// Coefficients of f_R = alpha_R + beta_R*ln(clamp(R_n, R_n_min, R_n_max)); the bounds are
/// Paikowsky's (1995) smooth and rough limits, alpha_R and beta_R the thesis's values for
/// Fujian sand.
struct RoughnessFactorParams {
  double alpha_R = 1.13;  ///< f_R at R_n = 1 [-]
  double beta_R = 0.20;   ///< slope of f_R against ln R_n [-]
  double R_n_min = 0.02;  ///< smooth bound of R_n [-], > 0
  double R_n_max = 0.5;   ///< rough bound of R_n [-], > R_n_min
};

/// Roughness factor f_R [-], the ratio of interface to soil friction angle used in the thesis's
/// closed form (delta = f_R*phi'). Below R_n_min and above R_n_max the surface counts as fully
/// smooth or fully rough, so R_n is bounded there.
/// @param R_n normalised roughness R_max/d50 [-], >= 0
double roughness_factor(double R_n, const RoughnessFactorParams& p = {});

/// Normalised roughness R_n = R_max/d50 [-].
/// @param R_max maximum peak-to-valley roughness over a gauge length of d50 [m], >= 0
/// @param d50 mean particle size [m], > 0
double normalised_roughness(double R_max, double d50);

/// Normalised roughness of a DEM pipe made of a row of overlapping spheres:
/// R_n = (d_sphere - sqrt(d_sphere^2 - dl^2))/2/d50, the depth of the valley between two
/// spheres of diameter d_sphere whose centres are dl apart, over d50.
/// @param d_sphere diameter of the clump spheres [m], > 0 (the thesis calls it d_pipe)
/// @param dl centre spacing of neighbouring spheres along the axis [m], 0 <= dl <= d_sphere
/// @param d50 mean particle size of the soil next to the pipe [m], > 0
double clump_roughness(double d_sphere, double dl, double d50);

/// Equivalent roughness after the hardness rule: a coating softer than the critical hardness lets
/// the particles embed, so it behaves as a rough surface: the result is then
/// max(R_n, R_n_rough). Harder surfaces keep their own R_n.
/// @param R_n measured normalised roughness [-], >= 0
/// @param hardness_HRA surface hardness [Rockwell A], >= 0
/// @param critical_HRA critical hardness for this soil [Rockwell A], > 0 (about 35 for Fujian sand)
/// @param R_n_rough normalised roughness of the rough bound [-], > 0
double effective_roughness(double R_n, double hardness_HRA, double critical_HRA = 35.0,
                           double R_n_rough = 0.5);

}  // namespace aspi::soil
