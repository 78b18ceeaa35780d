// Straight 3D elastic beam element along x (Euler-Bernoulli bending, axial, torsion) for a pipe.
#pragma once

#include <array>

namespace aspi::pipeline {

/// Steel pipe cross-section and elastic constants.
struct PipeProperties {
  double D = 0.3239;       ///< outside diameter (m)
  double t = 0.0095;       ///< wall thickness (m)
  double E = 207e9;        ///< Young's modulus (Pa)
  double nu = 0.3;         ///< Poisson's ratio (-)
  double alpha = 1.17e-5;  ///< linear thermal expansion (1/K)

  double area() const;                                             ///< wall area A (m^2)
  double second_moment() const;                                    ///< I (m^4)
  double polar_moment() const { return 2.0 * second_moment(); }    ///< J (m^4)
  double shear_modulus() const { return E / (2.0 * (1.0 + nu)); }  ///< G (Pa)
  /// Thin-wall hoop stress sigma_h = p D / (2 t) (Pa) for internal pressure p (Pa).
  double hoop_stress(double p) const { return p * D / (2.0 * t); }
  /// Free axial strain of the unrestrained pipe without end cap: alpha dT - nu sigma_h / E
  /// (docs/theory.md section 7: a fully restrained pipe carries N = -EA times this).
  double free_strain(double dT, double p) const { return alpha * dT - nu * hoop_stress(p) / E; }
  void validate() const;  ///< throws std::invalid_argument for a non-physical value
};

using ElementMatrix = std::array<std::array<double, 12>, 12>;
using ElementVector = std::array<double, 12>;

/// Stiffness of a straight element of length h (m) along +x, dofs [node 1: ux uy uz rx ry rz,
/// node 2: ...] with duy/dx = rz and duz/dx = -ry (cubic Hermite bending in both planes).
ElementMatrix beam_stiffness(const PipeProperties& pipe, double h);

/// Internal force vector K u - f0 of the element for nodal dofs u and free axial strain eps0.
ElementVector beam_internal_force(const ElementMatrix& K, const PipeProperties& pipe,
                                  const ElementVector& u, double eps0);

/// Section results at local coordinate xi in [0, 1] of an element with dofs u and length h.
struct BeamSectionResult {
  double eps_axial;  ///< centreline axial strain du/dx (m/m), total (thermal included)
  double N;          ///< axial force EA (du/dx - eps0) (N), tension +
  double kappa_y;    ///< curvature d2uy/dx2 (1/m)
  double kappa_z;    ///< curvature d2uz/dx2 (1/m)
};
BeamSectionResult beam_section(const PipeProperties& pipe, const ElementVector& u, double h,
                               double xi, double eps0);

}  // namespace aspi::pipeline
