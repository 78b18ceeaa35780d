// Unit tests of the 3D pipe beam element: linear limit, rigid motions, consistent tangent.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include "pipeline/pipe_beam_element.hpp"

namespace {

using namespace aspi::pipeline;

struct Fixture {
  PipeProperties pipe;
  FibreSection section;
  BeamContext ctx;
  std::vector<FibreState> c, t;
  Fixture(SteelLaw law, bool nonlinear, double eps0 = 0.0, double sigma_h = 0.0)
      : section(pipe, law, 16) {
    ctx.pipe = &pipe;
    ctx.section = &section;
    ctx.nonlinear = nonlinear;
    ctx.eps0 = eps0;
    ctx.sigma_h = sigma_h;
    c.assign(PipeBeamElement::kPoints * section.fibres() + 1, FibreState{});
    t = c;
  }
  Vector12 force(const PipeBeamElement& el, const Vector12& u, Matrix12* K = nullptr) {
    Vector12 f;
    el.compute(ctx, u, c.data(), t.data(), f, K);
    return f;
  }
};

SteelLaw ramberg_osgood() {
  SteelLaw s;
  s.kind = SteelLaw::Kind::ramberg_osgood;
  s.n = 12.0;
  return s;
}

TEST(PipeBeamElement, ElasticLinearLimitIsTheStraightBeamElement) {
  Fixture fx(SteelLaw{}, false, 2e-4);
  const double h = 1.7;
  const PipeBeamElement el(Eigen::Vector3d(3, 0, 0), Eigen::Vector3d(3 + h, 0, 0));
  const ElementMatrix K0 = beam_stiffness(fx.pipe, h);
  ElementVector u0;
  Vector12 u;
  for (int i = 0; i < 12; ++i) u[i] = u0[i] = 1e-3 * std::sin(1.0 + 2.3 * i);
  Matrix12 K;
  const Vector12 f = fx.force(el, u, &K);
  const ElementVector f0 = beam_internal_force(K0, fx.pipe, u0, 2e-4);
  const double k_scale = fx.pipe.E * fx.pipe.area() / h;
  for (int i = 0; i < 12; ++i) {
    EXPECT_NEAR(f[i], f0[i], 1e-10 * k_scale * 1e-3) << i;
    for (int j = 0; j < 12; ++j) EXPECT_NEAR(K(i, j), K0[i][j], 1e-10 * k_scale) << i << "," << j;
  }
}

TEST(PipeBeamElement, LocalFrameIsOrthonormalWithAHorizontalLateralAxis) {
  const Frame R = local_frame(Eigen::Vector3d(1.0, 2.0, -0.5));
  EXPECT_NEAR((R * R.transpose() - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-14);
  EXPECT_NEAR(R(1, 2), 0.0, 1e-15);  // lateral axis horizontal
  EXPECT_GT(R(2, 2), 0.0);           // vertical axis points up
  EXPECT_NEAR(R.determinant(), 1.0, 1e-14);
  const Frame I = local_frame(Eigen::Vector3d(1, 0, 0));
  EXPECT_NEAR((I - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-15);
}

TEST(PipeBeamElement, InclinedElementCarriesNoForceUnderARigidMotion) {
  Fixture fx(SteelLaw{}, false);
  const Eigen::Vector3d x1(0, 0, 0), x2(2.0, 1.0, 0.5);
  const PipeBeamElement el(x1, x2);
  // Small rigid rotation theta about an axis, plus a translation: u = c + theta x r.
  const Eigen::Vector3d th(1e-4, -2e-4, 3e-4), c(0.1, -0.2, 0.3);
  Vector12 u;
  u.segment<3>(0) = c + th.cross(x1);
  u.segment<3>(3) = th;
  u.segment<3>(6) = c + th.cross(x2);
  u.segment<3>(9) = th;
  const Vector12 f = fx.force(el, u);
  EXPECT_LT(f.norm(), 1e-9 * fx.pipe.E * fx.pipe.area() * 1e-4);
}

/// Central differences of the internal force against the element tangent.
void expect_consistent_tangent(Fixture& fx, const PipeBeamElement& el, const Vector12& u) {
  Matrix12 K;
  fx.force(el, u, &K);
  const double h = 1e-7;
  const double scale = K.cwiseAbs().maxCoeff();
  for (int j = 0; j < 12; ++j) {
    Vector12 up = u, um = u;
    up[j] += h;
    um[j] -= h;
    const Vector12 col = (fx.force(el, up) - fx.force(el, um)) / (2 * h);
    for (int i = 0; i < 12; ++i) EXPECT_NEAR(K(i, j), col[i], 2e-6 * scale) << i << "," << j;
  }
}

TEST(PipeBeamElement, TangentMatchesFiniteDifferencesNonlinearPlastic) {
  const PipeBeamElement el(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1.2, 0.6, -0.3));
  Vector12 u;
  // Large transverse motion (membrane strain well past yield) with some bending.
  for (int i = 0; i < 12; ++i) u[i] = 0.02 * std::cos(0.7 + 1.9 * i);
  u.segment<3>(6) += Eigen::Vector3d(0.0, 0.05, 0.12);
  Fixture ro(ramberg_osgood(), true, 1e-4, 100e6);
  expect_consistent_tangent(ro, el, u);
  SteelLaw bl;
  bl.kind = SteelLaw::Kind::bilinear;
  Fixture bil(bl, true, -3e-4, 50e6);
  // From a committed plastic state: first drive the element there, commit, then check.
  bil.force(el, 1.5 * u);
  bil.c = bil.t;
  expect_consistent_tangent(bil, el, u);
  Fixture lin(SteelLaw{}, true, -2e-4);  // elastic, with the compressive geometric stiffness
  expect_consistent_tangent(lin, el, u);
}

TEST(PipeBeamElement, FibreStatesRoundTripThroughSaveAndRestore) {
  Fixture fx(ramberg_osgood(), true);
  const PipeBeamElement el(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0));
  Vector12 u = Vector12::Zero();
  u[8] = 0.05;
  u[6] = 0.01;
  fx.force(el, u);
  const int n = PipeBeamElement::kPoints * fx.section.fibres();
  std::vector<double> saved;
  save_fibres(fx.t.data(), n, saved);
  ASSERT_EQ(saved.size(), static_cast<std::size_t>(6 * n));
  std::vector<FibreState> back(n);
  const double* p = saved.data();
  restore_fibres(back.data(), n, p);
  EXPECT_EQ(p, saved.data() + saved.size());
  for (int k = 0; k < n; ++k) {
    EXPECT_EQ(back[k].sigma, fx.t[k].sigma);
    EXPECT_EQ(back[k].eps_r, fx.t[k].eps_r);
    EXPECT_EQ(back[k].mode, fx.t[k].mode);
  }
  EXPECT_GT(std::abs(fx.t[0].sigma), 0.0);
}

}  // namespace
