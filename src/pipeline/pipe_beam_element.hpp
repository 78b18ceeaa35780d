// 3D pipe beam element in its own local frame: total-Lagrangian moderate-rotation (von Karman)
// strains, Hermite bending, fibre section at three Gauss-Lobatto points (docs/theory.md section 6).
#pragma once

#include <array>

#include <Eigen/Core>

#include "pipeline/fibre_section.hpp"

namespace aspi::pipeline {

using Vector12 = Eigen::Matrix<double, 12, 1>;
using Matrix12 = Eigen::Matrix<double, 12, 12>;
using Frame = Eigen::Matrix3d;  ///< rows: local axes 1 (axial), 2 (lateral), 3 (vertical), global

/// Local frame of a pipe axis with unit tangent `t` (global): axis 2 is the horizontal normal
/// z x t (lateral, to the left looking along t), axis 3 = t x axis 2 (in the vertical plane
/// through t, up). A vertical tangent takes the global y axis as lateral.
Frame local_frame(const Eigen::Vector3d& t);

/// Loads and options shared by every element of a step.
struct BeamContext {
  const PipeProperties* pipe = nullptr;
  const FibreSection* section = nullptr;  ///< steel law and fibres
  bool nonlinear = false;  ///< von Karman membrane strain on (else linear small strain)
  double eps0 = 0.0;       ///< free axial strain alpha dT - nu sigma_h / E (m/m)
  double sigma_h = 0.0;    ///< hoop stress p D / (2 t) (Pa)
};

/// Section results at one integration point (xi = 0, 1/2, 1 of the element).
struct BeamPointResult {
  double eps_axial;  ///< centreline axial strain (m/m), total (free strain included)
  double N;          ///< axial force (N), tension +
  double kappa_v;    ///< lateral curvature v'' (1/m), local frame
  double kappa_w;    ///< vertical curvature w'' (1/m), local frame
  double sigma_vm;   ///< largest von Mises stress of the section (Pa)
};

/// A straight element between two nodes. Formulation: total Lagrangian in the element's initial
/// local frame with moderate rotations (von Karman): axial strain u' + (v'^2 + w'^2)/2, taken as
/// its element average (the membrane strain is constant along the element, which removes the
/// membrane locking of linear u with cubic v, w), curvatures v'' and w''. It gives the membrane
/// tension of a taut pipe under transverse ground movement (N = EA (1/L) int w'^2/2 dx), has a
/// simple consistent tangent and costs little per element; it assumes rotations of each
/// element's chord stay moderate (below about 0.3 rad), as for most buried pipes under ground
/// movement. Beyond, CorotationalBeamElement carries this element in a frame that follows each
/// element's rigid motion (geometry: corotational), as its local element. Displacements are cubic
/// Hermite (v' = theta_3, w' = -theta_2 in the local frame), axial and torsion linear; torsion is
/// elastic GJ. The section is integrated at Gauss-Lobatto xi = 0, 1/2, 1 (weights 1/6, 2/3,
/// 1/6), exact for the elastic element, and gives the state at the nodes for output. Dofs are
/// global: [node 1: ux uy uz rx ry rz, node 2: ...].
class PipeBeamElement {
 public:
  static constexpr int kPoints = 3;
  PipeBeamElement() = default;
  /// Element from node positions x1 to x2 (m, global); throws std::invalid_argument if they
  /// coincide.
  PipeBeamElement(const Eigen::Vector3d& x1, const Eigen::Vector3d& x2);
  double length() const { return L_; }
  const Frame& frame() const { return R_; }

  /// Internal force f (global) and tangent K (global, if not null) at global dofs u. `c` holds
  /// the committed fibre states (kPoints * section fibres), `t` receives the trial ones.
  void compute(const BeamContext& ctx, const Vector12& u, const FibreState* c, FibreState* t,
               Vector12& f, Matrix12* K) const;
  /// Results at integration point `point` (0, 1, 2) from the trial state of the last compute at
  /// u (the fibre states are re-evaluated from `c`; `scratch` receives them).
  BeamPointResult result(const BeamContext& ctx, const Vector12& u, const FibreState* c,
                         FibreState* scratch, int point) const;

 private:
  double L_ = 0.0;
  Frame R_ = Frame::Identity();
};

}  // namespace aspi::pipeline
