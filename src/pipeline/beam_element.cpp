// Straight 3D elastic beam element: stiffness, internal force and section results (Hermite).
#include "pipeline/beam_element.hpp"

#include <cmath>
#include <stdexcept>

#include "core/constants.hpp"

namespace aspi::pipeline {

namespace {}  // namespace

double PipeProperties::area() const {
  const double Di = D - 2.0 * t;
  return core::pi / 4.0 * (D * D - Di * Di);
}

double PipeProperties::second_moment() const {
  const double Di = D - 2.0 * t;
  return core::pi / 64.0 * (D * D * D * D - Di * Di * Di * Di);
}

void PipeProperties::validate() const {
  if (!(D > 0.0)) throw std::invalid_argument("pipe diameter must be > 0");
  if (!(t > 0.0) || !(2.0 * t < D))
    throw std::invalid_argument("wall thickness must be in (0, D/2)");
  if (!(E > 0.0)) throw std::invalid_argument("Young's modulus must be > 0");
  if (!(nu > -1.0 && nu < 0.5)) throw std::invalid_argument("Poisson's ratio must be in (-1, 0.5)");
  if (!std::isfinite(alpha)) throw std::invalid_argument("thermal expansion must be finite");
}

ElementMatrix beam_stiffness(const PipeProperties& pipe, double h) {
  ElementMatrix K{};
  const double EA = pipe.E * pipe.area(), EI = pipe.E * pipe.second_moment();
  const double GJ = pipe.shear_modulus() * pipe.polar_moment();
  // Axial (dofs 0, 6) and torsion (3, 9).
  const double a = EA / h, g = GJ / h;
  K[0][0] = K[6][6] = a;
  K[0][6] = K[6][0] = -a;
  K[3][3] = K[9][9] = g;
  K[3][9] = K[9][3] = -g;
  // Planar Hermite bending with dofs (w1, theta1, w2, theta2), theta = dw/dx.
  const double b = EI / (h * h * h);
  const double kb[4][4] = {{12 * b, 6 * h * b, -12 * b, 6 * h * b},
                           {6 * h * b, 4 * h * h * b, -6 * h * b, 2 * h * h * b},
                           {-12 * b, -6 * h * b, 12 * b, -6 * h * b},
                           {6 * h * b, 2 * h * h * b, -6 * h * b, 4 * h * h * b}};
  // x-y plane: w = uy, theta = rz. x-z plane: w = uz, theta = -ry (sign s).
  const int map_y[4] = {1, 5, 7, 11};
  const double sign_y[4] = {1, 1, 1, 1};
  const int map_z[4] = {2, 4, 8, 10};
  const double sign_z[4] = {1, -1, 1, -1};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      K[map_y[i]][map_y[j]] += sign_y[i] * sign_y[j] * kb[i][j];
      K[map_z[i]][map_z[j]] += sign_z[i] * sign_z[j] * kb[i][j];
    }
  return K;
}

ElementVector beam_internal_force(const ElementMatrix& K, const PipeProperties& pipe,
                                  const ElementVector& u, double eps0) {
  ElementVector f{};
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 12; ++j) f[i] += K[i][j] * u[j];
  // The free strain eps0 shifts the axial force: N = EA (du/dx - eps0).
  const double N0 = pipe.E * pipe.area() * eps0;
  f[0] += N0;
  f[6] -= N0;
  return f;
}

BeamSectionResult beam_section(const PipeProperties& pipe, const ElementVector& u, double h,
                               double xi, double eps0) {
  BeamSectionResult s{};
  s.eps_axial = (u[6] - u[0]) / h;
  s.N = pipe.E * pipe.area() * (s.eps_axial - eps0);
  // Second derivatives of the Hermite shape functions with respect to x.
  const double d1 = (-6.0 + 12.0 * xi) / (h * h), d2 = (-4.0 + 6.0 * xi) / h;
  const double d3 = (6.0 - 12.0 * xi) / (h * h), d4 = (-2.0 + 6.0 * xi) / h;
  s.kappa_y = d1 * u[1] + d2 * u[5] + d3 * u[7] + d4 * u[11];
  s.kappa_z = d1 * u[2] - d2 * u[4] + d3 * u[8] - d4 * u[10];
  return s;
}

}  // namespace aspi::pipeline
