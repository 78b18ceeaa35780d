// 3D corotational pipe beam element: corotated frame, deformational dofs and their variation,
// forces and consistent tangent around the local PipeBeamElement.
#include "pipeline/corotational_beam_element.hpp"

#include <algorithm>
#include <stdexcept>

#include <Eigen/Geometry>
#include <unsupported/Eigen/AutoDiff>

#include "pipeline/rotation_vector.hpp"

namespace aspi::pipeline {

namespace {

namespace rot = rotation;

// Local dofs of PipeBeamElement that carry the deformational dofs [l - L0, theta_1, theta_2]:
// node 2's axial displacement and both nodes' rotations; the others are zero in the frame.
constexpr int kLocalDof[7] = {6, 3, 4, 5, 9, 10, 11};

/// The corotated frame at global dofs u, for scalar S (double, or a 12-direction derivative for
/// the geometric tangent). Battini and Pacoste (2002): r1 along the deformed chord; r3 = r1 x q
/// / |r1 x q| with q the mean of the nodal axes 2; r2 = r3 x r1.
template <class S>
struct Corotated {
  using V3 = rot::Vec3<S>;
  using M3 = rot::Mat3<S>;
  S l;                // chord length (m)
  M3 Rr;              // frame, columns r1 r2 r3
  V3 q1, q2;          // nodal axes 2
  S q_r1, q_r2;       // q . r1 and q . r2
  V3 theta1, theta2;  // end rotations against the frame (rad, frame components)
  V3 psi1, psi2;      // total nodal rotation vectors (rad, global)

  Corotated(double L0, const Frame& frame0, const Eigen::Matrix<S, 12, 1>& u) {
    psi1 = u.template segment<3>(3);
    psi2 = u.template segment<3>(9);
    const V3 x21 = S(L0) * frame0.row(0).transpose().template cast<S>() + u.template segment<3>(6) -
                   u.template segment<3>(0);
    l = x21.norm();
    const V3 r1 = x21 / l;
    // The nodal triads Q_i R0, column by column (Rodrigues on vectors: cheaper than matrices
    // when S carries derivatives).
    const auto c1 = rot::exp_coefficients(psi1), c2 = rot::exp_coefficients(psi2);
    M3 T1, T2;
    for (int k = 0; k < 3; ++k) {
      const V3 e = frame0.row(k).transpose().template cast<S>();
      T1.col(k) = rot::rotate(psi1, c1, e);
      T2.col(k) = rot::rotate(psi2, c2, e);
    }
    q1 = T1.col(1);
    q2 = T2.col(1);
    const V3 q = S(0.5) * (q1 + q2);
    V3 r3 = r1.cross(q);
    r3 /= r3.norm();
    const V3 r2 = r3.cross(r1);
    Rr.col(0) = r1;
    Rr.col(1) = r2;
    Rr.col(2) = r3;
    q_r1 = q.dot(r1);
    q_r2 = q.dot(r2);
    theta1 = rot::log_map<S>(Rr.transpose() * T1);
    theta2 = rot::log_map<S>(Rr.transpose() * T2);
  }
};

// Variations, with the frame's spin in its own components w = Rr^T dw_r:
//   w2 = -r3 . d(x21) / l,   w3 = r2 . d(x21) / l         (the chord's rotation),
//   w1 = (q.r1 / q.r2) w2 + sum_i (q_i x r3) . dw_i / (2 q.r2)   (from r3 . q = 0),
// a local rotation's d(theta_i) = T^-1(theta_i) (Rr^T dw_i - w), a node's spin dw_i =
// T(psi_i) dpsi_i of its total rotation vector, and d(l - L0) = r1 . d(x21).

/// B = dp_l/du (7 x 12) at the frame c.
Matrix7x12 variation(const Corotated<double>& c) {
  const Eigen::Vector3d r1 = c.Rr.col(0), r2 = c.Rr.col(1), r3 = c.Rr.col(2);
  Eigen::Matrix<double, 3, 12> W = Eigen::Matrix<double, 3, 12>::Zero();  // w = W d(spin dofs)
  W.block<1, 3>(1, 0) = r3.transpose() / c.l;
  W.block<1, 3>(1, 6) = -r3.transpose() / c.l;
  W.block<1, 3>(2, 0) = -r2.transpose() / c.l;
  W.block<1, 3>(2, 6) = r2.transpose() / c.l;
  W.row(0) = (c.q_r1 / c.q_r2) * W.row(1);
  W.block<1, 3>(0, 3) = c.q1.cross(r3).transpose() / (2.0 * c.q_r2);
  W.block<1, 3>(0, 9) = c.q2.cross(r3).transpose() / (2.0 * c.q_r2);
  Matrix7x12 B = Matrix7x12::Zero();
  B.block<1, 3>(0, 0) = -r1.transpose();
  B.block<1, 3>(0, 6) = r1.transpose();
  Eigen::Matrix<double, 3, 12> E1 = -W, E2 = -W;  // Rr^T dw_i - w
  E1.block<3, 3>(0, 3) += c.Rr.transpose();
  E2.block<3, 3>(0, 9) += c.Rr.transpose();
  B.block<3, 12>(1, 0) = rot::spin_tangent_inverse(c.theta1) * E1;
  B.block<3, 12>(4, 0) = rot::spin_tangent_inverse(c.theta2) * E2;
  B.block<7, 3>(0, 3) = B.block<7, 3>(0, 3) * rot::spin_tangent(c.psi1);
  B.block<7, 3>(0, 9) = B.block<7, 3>(0, 9) * rot::spin_tangent(c.psi2);
  return B;
}

/// B^T fl at global dofs u for fixed deformational forces fl, contracted as it is built (the
/// same products as variation(), in the order that keeps them 3-vectors), for scalar S: its
/// derivative is the geometric tangent.
template <class S>
Eigen::Matrix<S, 12, 1> projected_force(double L0, const Frame& frame0,
                                        const Eigen::Matrix<S, 12, 1>& u, const Vector7& fl) {
  using V3 = rot::Vec3<S>;
  const Corotated<S> c(L0, frame0, u);
  const V3 r1 = c.Rr.col(0), r2 = c.Rr.col(1), r3 = c.Rr.col(2);
  // m_i = T^-T(theta_i) f_theta_i: the end moments as spins in the frame.
  const V3 m1 =
      rot::spin_tangent_inverse_transpose_times(c.theta1, V3(fl.segment<3>(1).template cast<S>()));
  const V3 m2 =
      rot::spin_tangent_inverse_transpose_times(c.theta2, V3(fl.segment<3>(4).template cast<S>()));
  const V3 m = m1 + m2;  // minus what the frame's spin w takes
  const S a = m[0] * (c.q_r1 / c.q_r2) + m[1];
  const V3 chord = S(fl[0]) * r1 + (a * r3 - m[2] * r2) / c.l;  // on x2, minus on x1
  const S twist = m[0] / (S(2) * c.q_r2);
  const V3 w1 = c.Rr * m1 - twist * c.q1.cross(r3), w2 = c.Rr * m2 - twist * c.q2.cross(r3);
  Eigen::Matrix<S, 12, 1> g;
  g.template segment<3>(0) = -chord;
  g.template segment<3>(3) = rot::spin_tangent_transpose_times(c.psi1, w1);
  g.template segment<3>(6) = chord;
  g.template segment<3>(9) = rot::spin_tangent_transpose_times(c.psi2, w2);
  return g;
}

/// The local element's dofs (frame along +x) for deformational dofs p.
Vector12 local_dofs(const Vector7& p) {
  Vector12 ul = Vector12::Zero();
  for (int k = 0; k < 7; ++k) ul[kLocalDof[k]] = p[k];
  return ul;
}

BeamContext moderate_rotation(const BeamContext& ctx) {
  BeamContext local = ctx;
  local.nonlinear = true;
  return local;
}

}  // namespace

CorotationalBeamElement::CorotationalBeamElement(const Eigen::Vector3d& x1,
                                                 const Eigen::Vector3d& x2) {
  const PipeBeamElement global(x1, x2);  // validates the nodes, gives the frame
  L0_ = global.length();
  frame0_ = global.frame();
  local_ = PipeBeamElement(Eigen::Vector3d::Zero(), Eigen::Vector3d(L0_, 0.0, 0.0));
}

Vector7 CorotationalBeamElement::deformation(const Vector12& u, Matrix7x12* B) const {
  const Corotated<double> c(L0_, frame0_, u);
  if (B) *B = variation(c);
  Vector7 p;
  p << c.l - L0_, c.theta1, c.theta2;
  return p;
}

bool CorotationalBeamElement::compute(const BeamContext& ctx, const Vector12& u,
                                      const FibreState* c, FibreState* t, Vector12& f,
                                      Matrix12* K) const {
  if (!in_range(u.segment<3>(3)) || !in_range(u.segment<3>(9))) return false;
  Matrix7x12 B;
  const Vector7 p = deformation(u, &B);
  Vector12 f_local;
  Matrix12 K_local;
  local_.compute(moderate_rotation(ctx), local_dofs(p), c, t, f_local, K ? &K_local : nullptr);
  Vector7 fl;
  for (int k = 0; k < 7; ++k) fl[k] = f_local[kLocalDof[k]];
  f.noalias() = B.transpose() * fl;
  if (!K) return true;
  Eigen::Matrix<double, 7, 7> Kl;
  for (int a = 0; a < 7; ++a)
    for (int b = 0; b < 7; ++b) Kl(a, b) = K_local(kLocalDof[a], kLocalDof[b]);
  K->noalias() = B.transpose() * Kl * B;
  // Geometric part d(B^T fl)/du at fixed fl, by forward differentiation of projected_force.
  using Ad = Eigen::AutoDiffScalar<Eigen::Matrix<double, 12, 1>>;
  Eigen::Matrix<Ad, 12, 1> ua;
  for (int i = 0; i < 12; ++i) ua[i] = Ad(u[i], 12, i);
  const Eigen::Matrix<Ad, 12, 1> g = projected_force<Ad>(L0_, frame0_, ua, fl);
  for (int j = 0; j < 12; ++j) K->row(j) += g[j].derivatives().transpose();
  return true;
}

BeamPointResult CorotationalBeamElement::result(const BeamContext& ctx, const Vector12& u,
                                                const FibreState* c, FibreState* scratch,
                                                int point) const {
  const Vector7 p = deformation(u, nullptr);
  return local_.result(moderate_rotation(ctx), local_dofs(p), c, scratch, point);
}

double CorotationalBeamElement::local_rotation(const Vector12& u) const {
  const Vector7 p = deformation(u, nullptr);
  return std::max(p.segment<3>(1).norm(), p.segment<3>(4).norm());
}

}  // namespace aspi::pipeline
