// Void ratio, relative density, porosity and dry unit weight (docs/theory.md section 10).
#pragma once

#include "soil/soil_constants.hpp"

namespace aspi::soil {

/// Void ratio from relative density: e = e_max - I_D*(e_max - e_min) [-].
/// @param I_D relative density [-] (1 = densest state e_min); values outside [0, 1] are
///            allowed (states denser than e_min or looser than e_max, e.g. DEM samples) as long
///            as e stays > 0
/// @param e_max maximum (loosest) void ratio [-], > e_min
/// @param e_min minimum (densest) void ratio [-], >= 0
double void_ratio_from_relative_density(double I_D, double e_max, double e_min);

/// Relative density from void ratio: I_D = (e_max - e)/(e_max - e_min) [-] (not clamped).
/// @param e void ratio [-], > 0
/// @param e_max maximum void ratio [-], > e_min
/// @param e_min minimum void ratio [-], >= 0
double relative_density_from_void_ratio(double e, double e_max, double e_min);

/// Dry unit weight gamma_d = G_s*gamma_w/(1 + e) [N/m^3].
/// @param G_s specific gravity of the solids [-], > 0
/// @param e void ratio [-], >= 0
/// @param gamma_w unit weight of water [N/m^3], > 0 (default rho_w*g = 9810)
double dry_unit_weight(double G_s, double e, double gamma_w = ::aspi::soil::gamma_w);

/// Void ratio from dry unit weight (inverse of dry_unit_weight): e = G_s*gamma_w/gamma_d - 1 [-].
/// @param G_s specific gravity of the solids [-], > 0
/// @param gamma_d dry unit weight [N/m^3], 0 < gamma_d <= G_s*gamma_w
/// @param gamma_w unit weight of water [N/m^3], > 0
double void_ratio_from_dry_unit_weight(double G_s, double gamma_d,
                                       double gamma_w = ::aspi::soil::gamma_w);

/// Porosity n = e/(1 + e) [-] (the DEM reports porosity).
/// @param e void ratio [-], >= 0
double porosity_from_void_ratio(double e);

/// Void ratio e = n/(1 - n) [-].
/// @param n porosity [-], 0 <= n < 1
double void_ratio_from_porosity(double n);

}  // namespace aspi::soil
