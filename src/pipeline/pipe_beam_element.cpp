// 3D pipe beam element: von Karman membrane strain, Hermite bending, fibre section, consistent
// tangent, transformation between the element frame and the global dofs.
#include "pipeline/pipe_beam_element.hpp"

#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>

namespace aspi::pipeline {

namespace {

constexpr double kXi[PipeBeamElement::kPoints] = {0.0, 0.5, 1.0};
constexpr double kWeight[PipeBeamElement::kPoints] = {1.0 / 6.0, 4.0 / 6.0, 1.0 / 6.0};
// Local dofs of the two bending planes: v with (v1, theta3_1, v2, theta3_2), w with
// (w1, -theta2_1, w2, -theta2_2).
constexpr int kMapV[4] = {1, 5, 7, 11};
constexpr int kMapW[4] = {2, 4, 8, 10};
constexpr double kSignW[4] = {1.0, -1.0, 1.0, -1.0};

using Matrix4 = Eigen::Matrix4d;
using Vector4 = Eigen::Vector4d;

/// int_0^L N'^T N' dx of the Hermite shape functions (the geometric matrix).
Matrix4 hermite_g(double L) {
  Matrix4 G;
  G << 36, 3 * L, -36, 3 * L, 3 * L, 4 * L * L, -3 * L, -L * L, -36, -3 * L, 36, -3 * L, 3 * L,
      -L * L, -3 * L, 4 * L * L;
  return G / (30.0 * L);
}

/// Second derivatives of the Hermite shape functions at xi (1/m^2, 1/m).
Vector4 hermite_b2(double L, double xi) {
  return Vector4((-6.0 + 12.0 * xi) / (L * L), (-4.0 + 6.0 * xi) / L, (6.0 - 12.0 * xi) / (L * L),
                 (-2.0 + 6.0 * xi) / L);
}

struct Kinematics {
  Vector12 ul;
  Vector4 qv, qw;
  Matrix4 G;
  double ebar;     // element membrane strain (total)
  Vector12 b_eps;  // d ebar / d ul
};

Kinematics kinematics(const Frame& R, double L, bool nonlinear, const Vector12& u) {
  Kinematics k;
  for (int b = 0; b < 4; ++b) k.ul.segment<3>(3 * b) = R * u.segment<3>(3 * b);
  for (int i = 0; i < 4; ++i) {
    k.qv[i] = k.ul[kMapV[i]];
    k.qw[i] = kSignW[i] * k.ul[kMapW[i]];
  }
  k.b_eps.setZero();
  k.b_eps[0] = -1.0 / L;
  k.b_eps[6] = 1.0 / L;
  k.ebar = (k.ul[6] - k.ul[0]) / L;
  if (nonlinear) {
    k.G = hermite_g(L);
    const Vector4 gv = k.G * k.qv / L, gw = k.G * k.qw / L;
    k.ebar += 0.5 * (k.qv.dot(gv) + k.qw.dot(gw));
    for (int i = 0; i < 4; ++i) {
      k.b_eps[kMapV[i]] += gv[i];
      k.b_eps[kMapW[i]] += kSignW[i] * gw[i];
    }
  }
  return k;
}

}  // namespace

Frame local_frame(const Eigen::Vector3d& t_in) {
  const Eigen::Vector3d t = t_in.normalized();
  Eigen::Vector3d lat = Eigen::Vector3d::UnitZ().cross(t);
  if (lat.norm() < 1e-9) lat = Eigen::Vector3d::UnitY();
  lat.normalize();
  const Eigen::Vector3d up = t.cross(lat);
  Frame R;
  R.row(0) = t.transpose();
  R.row(1) = lat.transpose();
  R.row(2) = up.transpose();
  return R;
}

PipeBeamElement::PipeBeamElement(const Eigen::Vector3d& x1, const Eigen::Vector3d& x2) {
  const Eigen::Vector3d d = x2 - x1;
  L_ = d.norm();
  if (!(L_ > 0.0)) throw std::invalid_argument("a beam element needs two distinct nodes");
  R_ = local_frame(d);
}

void PipeBeamElement::compute(const BeamContext& ctx, const Vector12& u, const FibreState* c,
                              FibreState* t, Vector12& f, Matrix12* K) const {
  const double L = L_;
  const Kinematics k = kinematics(R_, L, ctx.nonlinear, u);
  const int nf = ctx.section->fibres();
  Vector12 fl = Vector12::Zero();
  Matrix12 Kl;
  if (K) Kl.setZero();
  Eigen::Matrix<double, 12, 3> B;
  B.setZero();
  B.col(0) = k.b_eps;
  double N_sum = 0.0;  // int N dx, for the geometric stiffness
  for (int g = 0; g < kPoints; ++g) {
    const Vector4 b2 = hermite_b2(L, kXi[g]);
    for (int i = 0; i < 4; ++i) {
      B(kMapV[i], 1) = b2[i];
      B(kMapW[i], 2) = kSignW[i] * b2[i];
    }
    const double e[3] = {k.ebar - ctx.eps0, b2.dot(k.qv), b2.dot(k.qw)};
    SectionResponse sr;
    ctx.section->response(c + g * nf, e, ctx.sigma_h, t + g * nf, sr);
    const double wl = kWeight[g] * L;
    const Eigen::Vector3d s(sr.s[0], sr.s[1], sr.s[2]);
    fl.noalias() += wl * (B * s);
    if (K) {
      Eigen::Matrix3d D;
      D << sr.D[0][0], sr.D[0][1], sr.D[0][2], sr.D[1][0], sr.D[1][1], sr.D[1][2], sr.D[2][0],
          sr.D[2][1], sr.D[2][2];
      Kl.noalias() += wl * (B * D * B.transpose());
    }
    N_sum += wl * sr.s[0];
  }
  // Torsion, elastic.
  const PipeProperties& p = *ctx.pipe;
  const double GJ_L = p.shear_modulus() * p.polar_moment() / L;
  const double T = GJ_L * (k.ul[9] - k.ul[3]);
  fl[3] -= T;
  fl[9] += T;
  if (K) {
    Kl(3, 3) += GJ_L;
    Kl(9, 9) += GJ_L;
    Kl(3, 9) -= GJ_L;
    Kl(9, 3) -= GJ_L;
    if (ctx.nonlinear) {
      // Geometric stiffness: d b_eps / d ul = G / L in both planes, times int N dx.
      const Matrix4 kg = k.G * (N_sum / L);
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
          Kl(kMapV[i], kMapV[j]) += kg(i, j);
          Kl(kMapW[i], kMapW[j]) += kSignW[i] * kSignW[j] * kg(i, j);
        }
    }
  }
  // Back to global dofs: f = T^T fl, K = T^T Kl T with T = blockdiag(R, R, R, R).
  for (int b = 0; b < 4; ++b) f.segment<3>(3 * b) = R_.transpose() * fl.segment<3>(3 * b);
  if (K)
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b)
        K->block<3, 3>(3 * a, 3 * b) = R_.transpose() * Kl.block<3, 3>(3 * a, 3 * b) * R_;
}

BeamPointResult PipeBeamElement::result(const BeamContext& ctx, const Vector12& u,
                                        const FibreState* c, FibreState* scratch, int point) const {
  const Kinematics k = kinematics(R_, L_, ctx.nonlinear, u);
  const int nf = ctx.section->fibres();
  const Vector4 b2 = hermite_b2(L_, kXi[point]);
  const double e[3] = {k.ebar - ctx.eps0, b2.dot(k.qv), b2.dot(k.qw)};
  SectionResponse sr;
  ctx.section->response(c + point * nf, e, ctx.sigma_h, scratch, sr);
  return BeamPointResult{k.ebar, sr.s[0], e[1], e[2], sr.sigma_vm_max};
}

}  // namespace aspi::pipeline
