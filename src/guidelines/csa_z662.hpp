// CSA Z662 Annex C compressive strain capacity of a steel pipe (docs/theory.md section 7).
#pragma once

#include <limits>

namespace aspi::guidelines {

/// Compressive (local buckling) strain capacity of CSA Z662 Annex C, clause C.6.3:
///   eps_c = 0.5 t/D - 0.0025 + 3000 (p D / (2 t E))^2   [m/m, compression magnitude].
/// The pressure term is the hoop stress over E; Annex C caps the hoop stress it uses at 0.4 of
/// the specified minimum yield strength, applied here when `sigma_y` is finite and > 0.
/// @param t wall thickness [m], > 0
/// @param D outside diameter [m], > 2 t
/// @param p internal pressure [Pa], >= 0 (a negative value counts as 0: no external pressure
///          term in this formula)
/// @param E Young's modulus [Pa], > 0
/// @param sigma_y specified minimum yield strength [Pa]; NaN (default) for no cap
/// Throws std::invalid_argument for a non-physical geometry or modulus.
double csa_z662_compressive_strain_limit(double t, double D, double p, double E,
                                         double sigma_y = std::numeric_limits<double>::quiet_NaN());

}  // namespace aspi::guidelines
