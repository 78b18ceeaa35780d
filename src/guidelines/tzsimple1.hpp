// Monotonic backbone of the OpenSees TzSimple1 t-z material, types 1 and 2 (docs/theory.md section
// 5).
#pragma once

namespace aspi::guidelines {

/// Backbone shapes of OpenSees' TzSimple1 (Boulanger et al.).
enum class TzSimple1Type {
  reese_oneill_1987 = 1,  ///< type 1: c = 0.5, n = 1.5, elastic stiffness 0.70791*t_ult/z50
  mosher_1984 = 2,        ///< type 2: c = 0.6, n = 0.85, elastic stiffness 2.0504*t_ult/z50
};

/// A TzSimple1 backbone: an elastic spring k_e and a plastic spring in series; under monotonic
/// loading from rest the plastic part follows t = t_ult - t_ult*[c*z50/(c*z50 + |z_p|)]^n
/// (OpenSees' t0 = z0 = 0). The constants make z50 the total displacement at t = t_ult/2 and
/// give the initial tangent 0.5728 (type 1) or 0.8378 (type 2) t_ult/z50. Only the monotonic
/// backbone is provided (no unloading memory, no dashpot); it is odd in z.
struct TzSimple1Backbone {
  TzSimple1Type type;  ///< backbone shape
  double t_ult;        ///< ultimate resistance [N/m], > 0
  double z50;          ///< displacement at half the ultimate resistance [m], > 0
};

/// Shape constants of a TzSimple1 type: t_p = t_ult - (t_ult - t0)*[c*z50/(c*z50 + |z_p - z0|)]^n,
/// elastic spring k_e = elastic*t_ult/z50.
struct TzSimple1Shape {
  double c;        ///< plastic reference displacement as a fraction of z50 [-]
  double n;        ///< plastic exponent [-]
  double elastic;  ///< elastic stiffness in units of t_ult/z50 [-]
};

/// The constants of `type` (type 1: 0.5, 1.5, 0.70791; type 2: 0.6, 0.85, 2.0504).
/// @throws std::invalid_argument for any other type
TzSimple1Shape tzsimple1_shape(TzSimple1Type type);

/// Resistance t(z) [N/m] on the monotonic backbone (|t| < t_ult), odd in z.
/// @param z relative displacement [m]
double tzsimple1_t(const TzSimple1Backbone& b, double z);

/// Initial tangent dt/dz at z = 0 [N/m^2], the series stiffness of the two springs.
double tzsimple1_initial_tangent(const TzSimple1Backbone& b);

}  // namespace aspi::guidelines
