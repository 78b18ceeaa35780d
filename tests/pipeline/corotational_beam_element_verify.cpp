// Verification of the corotational pipe element and its rotation maps: the maps against their
// definitions, the variation and tangent against central differences, rigid motions free of
// strain.
#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Dense>

#include "pipeline/corotational_beam_element.hpp"
#include "pipeline/rotation_vector.hpp"

namespace {

using namespace aspi::pipeline;
using Eigen::Matrix3d;
using Eigen::Vector3d;

const Vector3d kAxis = Vector3d(0.3, -0.5, 0.81).normalized();

TEST(RotationVectorVerify, ExponentialAndLogarithmAreInverse) {
  for (double angle : {0.0, 1e-9, 1e-4, 0.02, 0.7, 1.6, 2.5, 3.0}) {
    const Vector3d psi = angle * kAxis;
    const Matrix3d R = rotation::exp_map<double>(psi);
    EXPECT_NEAR((R.transpose() * R - Matrix3d::Identity()).norm(), 0.0, 1e-15) << angle;
    EXPECT_NEAR(R.determinant(), 1.0, 1e-15);
    EXPECT_NEAR((R * kAxis - kAxis).norm(), 0.0, 1e-15);  // the axis stays
    EXPECT_NEAR((rotation::log_map<double>(R) - psi).norm(), 0.0, 1e-14 * (1.0 + angle));
  }
  // A quarter turn about z takes x to y (right-hand rule).
  const Matrix3d Rz = rotation::exp_map<double>(Vector3d(0, 0, M_PI / 2));
  EXPECT_NEAR((Rz * Vector3d::UnitX() - Vector3d::UnitY()).norm(), 0.0, 1e-15);
}

// d(R) R^T = skew(T(psi) dpsi), by central differences of exp_map, and T^-1 T = I.
TEST(RotationVectorVerify, SpinTangentIsTheVariationOfTheExponential) {
  const Vector3d dpsi = Vector3d(-0.2, 0.9, 0.4).normalized();
  for (double angle : {0.0, 5e-4, 0.3, 1.2, 2.8}) {
    const Vector3d psi = angle * kAxis + 0.1 * angle * Vector3d(1, 0, 0);
    const double h = 1e-6;
    const Matrix3d dR = (rotation::exp_map<double>(Vector3d(psi + h * dpsi)) -
                         rotation::exp_map<double>(Vector3d(psi - h * dpsi))) /
                        (2.0 * h);
    const Vector3d spin =
        rotation::skew_axial<double>(dR * rotation::exp_map<double>(psi).transpose());
    const Matrix3d T = rotation::spin_tangent<double>(psi);
    EXPECT_NEAR((spin - T * dpsi).norm(), 0.0, 1e-9) << angle;
    const Matrix3d Ti = rotation::spin_tangent_inverse<double>(psi);
    EXPECT_NEAR((Ti * T - Matrix3d::Identity()).norm(), 0.0, 1e-13) << angle;
    // The matrix-free forms give the matrices' products.
    const Vector3d v(0.4, -1.3, 2.2);
    EXPECT_NEAR((rotation::spin_tangent_transpose_times<double>(psi, v) - T.transpose() * v).norm(),
                0.0, 1e-14);
    EXPECT_NEAR(
        (rotation::spin_tangent_inverse_transpose_times<double>(psi, v) - Ti.transpose() * v)
            .norm(),
        0.0, 1e-14);
    const Vector3d Rv = rotation::rotate<double>(psi, rotation::exp_coefficients<double>(psi), v);
    EXPECT_NEAR((Rv - rotation::exp_map<double>(psi) * v).norm(), 0.0, 1e-14);
  }
}

struct Fixture {
  PipeProperties pipe;
  FibreSection section{pipe, SteelLaw{}, 16};
  BeamContext ctx;
  Fixture(double eps0) {
    ctx.pipe = &pipe;
    ctx.section = &section;
    ctx.eps0 = eps0;
  }
};

// An element along an oblique direction and a state far from its initial one: a large rigid
// rotation, stretch, bending and twist.
const Vector3d kX1(1.0, 2.0, -0.5), kX2(3.0, 3.0, 0.5);

Vector12 deformed_state() {
  const Vector3d psi = 1.1 * kAxis;
  const Matrix3d Q = rotation::exp_map<double>(psi);
  Vector12 u;
  u.segment<3>(0) = Vector3d(0.2, -0.1, 0.3);
  u.segment<3>(6) =
      u.segment<3>(0) + (Q - Matrix3d::Identity()) * (kX2 - kX1) + Vector3d(0.01, -0.02, 0.015);
  u.segment<3>(3) = psi + Vector3d(0.03, -0.05, 0.02);
  u.segment<3>(9) = psi + Vector3d(-0.04, 0.01, 0.06);
  return u;
}

TEST(CorotationalBeamElementVerify, DeformationVariationMatchesCentralDifferences) {
  const CorotationalBeamElement el(kX1, kX2);
  const Vector12 u = deformed_state();
  Matrix7x12 B;
  el.deformation(u, &B);
  const double h = 1e-6;
  for (int j = 0; j < 12; ++j) {
    Vector12 up = u, um = u;
    up[j] += h;
    um[j] -= h;
    const Vector7 fd = (el.deformation(up, nullptr) - el.deformation(um, nullptr)) / (2.0 * h);
    EXPECT_NEAR((B.col(j) - fd).norm(), 0.0, 1e-8 * (1.0 + fd.norm())) << "dof " << j;
  }
}

// The consistent tangent, with an axial force (free strain eps0) so that the geometric part
// counts, against central differences of the internal force.
TEST(CorotationalBeamElementVerify, TangentMatchesCentralDifferencesOfTheForce) {
  const Fixture fx(-1.5e-3);
  const CorotationalBeamElement el(kX1, kX2);
  const Vector12 u = deformed_state();
  FibreState none;
  Vector12 f;
  Matrix12 K;
  ASSERT_TRUE(el.compute(fx.ctx, u, &none, &none, f, &K));
  const double scale = K.cwiseAbs().maxCoeff();
  double worst = 0.0;
  for (int j = 0; j < 12; ++j) {
    const double h = 1e-7;  // m or rad
    Vector12 up = u, um = u, fp, fm;
    up[j] += h;
    um[j] -= h;
    el.compute(fx.ctx, up, &none, &none, fp, nullptr);
    el.compute(fx.ctx, um, &none, &none, fm, nullptr);
    worst = std::max(worst, (K.col(j) - (fp - fm) / (2.0 * h)).cwiseAbs().maxCoeff());
  }
  RecordProperty("worst_relative", std::to_string(worst / scale));
  EXPECT_LT(worst, 1e-6 * scale);
}

// A rigid motion of any size leaves the element unstrained and free of force; so does the
// zero state with eps0 = 0.
TEST(CorotationalBeamElementVerify, RigidMotionsAreFreeOfStrainAndForce) {
  const Fixture fx(0.0);
  const CorotationalBeamElement el(kX1, kX2);
  FibreState none;
  for (double angle : {0.0, 0.4, 1.5, 2.9}) {
    const Vector3d psi = angle * kAxis;
    const Matrix3d Q = rotation::exp_map<double>(psi);
    const Vector3d c(5.0, -3.0, 1.0);  // translation
    Vector12 u;
    u.segment<3>(0) = (Q - Matrix3d::Identity()) * kX1 + c;
    u.segment<3>(6) = (Q - Matrix3d::Identity()) * kX2 + c;
    u.segment<3>(3) = psi;
    u.segment<3>(9) = psi;
    EXPECT_NEAR(el.deformation(u, nullptr).norm(), 0.0, 1e-13) << angle;
    EXPECT_NEAR(el.local_rotation(u), 0.0, 1e-13);
    Vector12 f;
    ASSERT_TRUE(el.compute(fx.ctx, u, &none, &none, f, nullptr));
    EXPECT_NEAR(f.norm(), 0.0, 1e-6) << angle;  // N against EA of 2e9 N
  }
}

// At small displacements the corotational element is the fixed-frame one: the same force to
// second order in the displacements.
TEST(CorotationalBeamElementVerify, SmallDisplacementsGiveTheFixedFrameElement) {
  const Fixture fx(2e-4);
  const CorotationalBeamElement co(kX1, kX2);
  const PipeBeamElement fixed(kX1, kX2);
  Vector12 u;
  u << 1, -2, 0.5, 3, 1, -2, -1, 2, 1, -1, 2, 0.5;
  u *= 1e-6;
  FibreState none;
  Vector12 f_co, f_fixed;
  ASSERT_TRUE(co.compute(fx.ctx, u, &none, &none, f_co, nullptr));
  BeamContext nl = fx.ctx;
  nl.nonlinear = true;
  fixed.compute(nl, u, &none, &none, f_fixed, nullptr);
  EXPECT_NEAR((f_co - f_fixed).norm(), 0.0, 1e-4 * f_fixed.norm());
}

TEST(CorotationalBeamElementVerify, RotationsBeyondTheRangeAreRefused) {
  const Fixture fx(0.0);
  const CorotationalBeamElement el(kX1, kX2);
  Vector12 u = Vector12::Zero();
  u.segment<3>(9) = 3.05 * kAxis;
  FibreState none;
  Vector12 f = Vector12::Constant(7.0);
  EXPECT_FALSE(el.compute(fx.ctx, u, &none, &none, f, nullptr));
  EXPECT_EQ(f, Vector12::Constant(7.0));
}

}  // namespace
