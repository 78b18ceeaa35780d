// 3D corotational pipe beam element: the PipeBeamElement carried in a frame that follows the
// element's rigid motion, for large displacements and rotations (Battini & Pacoste 2002).
#pragma once

#include <Eigen/Core>

#include "pipeline/pipe_beam_element.hpp"

namespace aspi::pipeline {

using Matrix7x12 = Eigen::Matrix<double, 7, 12>;
using Vector7 = Eigen::Matrix<double, 7, 1>;

/// Corotational element (Crisfield; Battini and Pacoste 2002). The nodal rotation dofs are
/// total rotation vectors psi (rad, global axes, right-hand rule): a node's triad is
/// exp(psi) times its initial one. The corotated frame follows the chord (axis 1) and the mean
/// of the two nodal axes 2 (Battini's choice, symmetric in the nodes); in it the element has
/// seven deformational dofs, the elongation l - L0 and the two end rotation vectors relative to
/// the frame, which are small however large the rigid motion. The local element is
/// PipeBeamElement in that frame (moderate-rotation membrane strain, fibre section), so
/// plasticity, pressure and temperature act exactly as in the fixed-frame element.
///
/// Forces: f = B^T f_l with B = dp_l/du (7 x 12, written out: chord and frame spins, the
/// inverse tangent of the local rotations, and the tangent T(psi) of the total rotation
/// vectors). Tangent: K = B^T K_l B + d(B^T f_l)/du at fixed f_l; the second, geometric, part is
/// the forward automatic derivative (12 directions) of B^T f_l computed in contracted form, so
/// the tangent is consistent to round-off. Cost per element, elastic section, this machine:
/// force 0.7 us, force and tangent 7.3 us, against 0.18 and 0.8 us for the fixed-frame element
/// (scratch benchmark; the derivative is the price of not writing the geometric tangent out).
///
/// Valid while every nodal rotation stays below 3 rad (the rotation-vector parametrisation)
/// and the local rotations stay moderate (below about 0.3 rad, which mesh refinement ensures);
/// compute() reports a rotation beyond 3 rad as a failure instead of returning a wrong state.
class CorotationalBeamElement {
 public:
  /// Largest total nodal rotation (rad) the parametrisation accepts.
  static constexpr double kMaxNodalRotation = 3.0;
  /// Whether a nodal rotation vector psi (rad) is within kMaxNodalRotation.
  static bool in_range(const Eigen::Vector3d& psi) { return psi.norm() <= kMaxNodalRotation; }

  CorotationalBeamElement() = default;
  /// Element from node positions x1 to x2 (m, global); throws std::invalid_argument if they
  /// coincide.
  CorotationalBeamElement(const Eigen::Vector3d& x1, const Eigen::Vector3d& x2);
  double length() const { return L0_; }
  const Frame& frame() const { return frame0_; }

  /// Internal force f (global) and tangent K (global, if not null) at global dofs u, from the
  /// committed fibre states `c` into the trial ones `t` (as PipeBeamElement::compute). Returns
  /// false, with f and K untouched, when a nodal rotation exceeds kMaxNodalRotation.
  bool compute(const BeamContext& ctx, const Vector12& u, const FibreState* c, FibreState* t,
               Vector12& f, Matrix12* K) const;
  /// Results at integration point `point` (0, 1, 2) in the corotated frame (curvatures about
  /// its axes, the deformed chord's axial strain), as PipeBeamElement::result.
  BeamPointResult result(const BeamContext& ctx, const Vector12& u, const FibreState* c,
                         FibreState* scratch, int point) const;
  /// Largest end rotation relative to the corotated frame (rad): the element's deformation,
  /// which the local moderate-rotation element must keep small.
  double local_rotation(const Vector12& u) const;

  /// Deformational dofs p_l = [l - L0 (m), theta_1 (rad, 3), theta_2 (rad, 3)] at global dofs
  /// u, with B = dp_l/du if not null. Public for the verification tests.
  Vector7 deformation(const Vector12& u, Matrix7x12* B) const;

 private:
  double L0_ = 0.0;
  Frame frame0_ = Frame::Identity();  ///< initial frame, rows: axes 1, 2, 3 (global)
  PipeBeamElement local_;             ///< the same element along +x: the corotated frame's
};

}  // namespace aspi::pipeline
