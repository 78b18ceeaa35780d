// Verification of the corotational pipeline against closed forms with large rotations: a
// cantilever bent into a circular arc by an end rotation (pure bending, with mesh convergence)
// and a pipe dragged into a steep straight chord by a wide fault (exact chord stretch).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include <Eigen/Geometry>

#include "pipeline/pipeline_analysis.hpp"
#include "pipeline/spread_fault.hpp"

namespace {

using namespace aspi::pipeline;

struct ArcResult {
  Eigen::Vector3d tip;     // tip displacement (m)
  Eigen::Vector3d moment;  // end moment reaction (N m)
  double N_max = 0.0;      // largest |axial force| (N)
  bool root = false;       // rank 0, which holds the profile
};

// A 10 m cantilever along +x, clamped at x = 0, whose tip rotation is held at phi n (n normal
// to the pipe, a fixed axis) with the tip free to move: pure bending into a circular arc of
// curvature phi / L in the plane normal to n. Closed form: tip at L sin(phi)/phi along x and
// L (1 - cos phi)/phi along n x e_x, end moment EI phi / L about n, no axial force.
ArcResult bend_into_arc(int elements, double phi, const Eigen::Vector3d& n) {
  PipelineSetup s;
  s.length = 10.0;
  s.elements = elements;
  s.geometry = PipelineSetup::Geometry::corotational;
  s.fixed_start = {true, true, true, true, true, true};
  s.fixed_end = {false, false, false, true, true, true};
  for (int c = 0; c < 3; ++c) s.prescribed_end[3 + c] = phi * n[c];
  s.stages = {LoadStage{"bend", 0.0, 0.0, 1.0, 8}};
  PipelineAnalysis a(s);
  a.run();
  ArcResult r;
  r.root = a.rank() == 0;
  if (!r.root) return r;
  const Profile& p = a.profile();
  r.tip = Eigen::Vector3d(p.u.back().ux, p.u.back().uy, p.u.back().uz);
  r.moment = Eigen::Vector3d(p.reaction_end[3], p.reaction_end[4], p.reaction_end[5]);
  for (double N : p.N_element) r.N_max = std::max(r.N_max, std::abs(N));
  return r;
}

TEST(PipelineCorotationalVerify, EndRotationBendsACantileverIntoACircularArc) {
  const double L = 10.0, phi = 2.5;  // rad: far beyond the fixed-frame element's 0.3
  const Eigen::Vector3d n = Eigen::Vector3d(0.0, 0.6, 0.8);
  const Eigen::Vector3d across = n.cross(Eigen::Vector3d::UnitX());
  const Eigen::Vector3d exact = (L * std::sin(phi) / phi - L) * Eigen::Vector3d::UnitX() +
                                L * (1 - std::cos(phi)) / phi * across;
  const PipeProperties pipe;
  const double EI = pipe.E * pipe.second_moment();
  const ArcResult coarse = bend_into_arc(10, phi, n), fine = bend_into_arc(20, phi, n);
  if (!fine.root) return;
  const double e_coarse = (coarse.tip - exact).norm(), e_fine = (fine.tip - exact).norm();
  RecordProperty("tip_error_10_elements_mm", std::to_string(1e3 * e_coarse));
  RecordProperty("tip_error_20_elements_mm", std::to_string(1e3 * e_fine));
  EXPECT_LT(e_fine, 1e-6 * L);
  // Fourth-order convergence: the local element's membrane strain has each element's chord
  // shortening to second order in its end rotations phi / (2 n), leaving (L/n) (phi/n)^4 per
  // element, L phi^4 / n^4 in all; halving the elements divides the error by about 16.
  EXPECT_GT(e_coarse / e_fine, 12.0);
  EXPECT_LT(e_coarse / e_fine, 20.0);
  EXPECT_NEAR((fine.moment - EI * phi / L * n).norm(), 0.0, 1e-3 * EI * phi / L);
  EXPECT_LT(fine.N_max, 1e-3 * EI * phi / L / L);
}

// A 60 m pipe anchored axially at both ends on stiff lateral springs, dragged by a fault whose
// 20 m offset is spread over the whole pipe: the pipe becomes the straight chord of the ground,
// at 0.32 rad, and stretches by sqrt(1 + (Delta/L)^2) - 1 exactly (5.41 %, elastic). The
// moderate-rotation element's 0.5 (Delta/L)^2 (5.56 %) is 2.7 % off. The end springs carry the
// chord's transverse pull and lag the ground by 0.03 mm.
TEST(PipelineCorotationalVerify, WideFaultStretchesThePipeIntoTheExactChord) {
  const double L = 60.0, Delta = 20.0;
  auto run = [&](PipelineSetup::Geometry g) {
    auto a = std::make_unique<PipelineAnalysis>(test::spread_fault(L, Delta, 30, g, 1e12, 10));
    a->run();
    return a;
  };
  const auto co = run(PipelineSetup::Geometry::corotational);
  const auto vk = run(PipelineSetup::Geometry::nonlinear);
  if (co->rank() != 0) return;
  const double EA = PipeProperties{}.E * PipeProperties{}.area();
  const double eps = std::sqrt(1.0 + std::pow(Delta / L, 2)) - 1.0;
  const Profile& p = co->profile();
  RecordProperty("N_over_exact", std::to_string(p.N_element[15] / (EA * eps)));
  for (double N : p.N_element) EXPECT_NEAR(N, EA * eps, 1e-3 * EA * eps);
  for (double e : p.eps_element) EXPECT_NEAR(e, eps, 1e-3 * eps);
  for (double r : p.local_rotation) EXPECT_LT(r, 1e-3);  // a straight chord: no deformation
  EXPECT_NEAR(p.u[15].rz, std::atan(Delta / L), 1e-3);
  // The fixed-frame element's membrane strain is the second-order one, off here.
  EXPECT_GT(vk->profile().N_element[15], 1.02 * EA * eps);
}

}  // namespace
