// Verification of the geometrically nonlinear pipeline: membrane tension under transverse ground
// movement against the Newmark-Hall fault-crossing strain (docs/theory.md section 7) and against
// N = EA (1/L) int v'^2/2 dx of the computed deflected shape.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "pipeline/pipeline_analysis.hpp"
#include "pipeline/spread_fault.hpp"

namespace {

using namespace aspi::pipeline;

SpringFactory linear(double k) {
  return [k](double) { return std::make_unique<LinearSpring>(k); };
}

// A strike-slip fault normal to the pipe (beta = 90 deg) whose offset Delta is spread over the
// whole pipe between two axial anchors 2 L_a apart: the pipe follows the ground as a straight
// chord and Newmark-Hall gives eps = 0.5 (Delta / (2 L_a))^2 with no axial term. The end springs
// carry the chord's transverse pull N Delta / L (120 kN) and lag the ground by 12 um: 2e-5 of N.
TEST(PipelineNonlinearVerify, FaultCrossingMatchesNewmarkHall) {
  const double L = 60.0, Delta = 3.0;
  const PipelineSetup s =
      test::spread_fault(L, Delta, 30, PipelineSetup::Geometry::nonlinear, 1e10, 5);
  PipelineAnalysis a(s);
  a.run();
  if (a.rank() != 0) return;
  const double EA = s.pipe.E * s.pipe.area();
  const double eps_nh = 0.5 * std::pow(Delta / L, 2);
  const Profile& p = a.profile();
  RecordProperty("N_over_NH", std::to_string(p.N_element[15] / (EA * eps_nh)));
  for (double N : p.N_element) EXPECT_NEAR(N, EA * eps_nh, 1e-4 * EA * eps_nh);
  for (double e : p.eps_element) EXPECT_NEAR(e, eps_nh, 1e-4 * eps_nh);
  EXPECT_NEAR(p.u.back().uy, Delta, 1e-5 * Delta);
}

// A 60 m pipe anchored axially at both ends, on lateral springs, pushed by a half-sine lateral
// ground movement of 1.5 m over its middle 30 m. Without axial soil the axial force is one value
// N = EA (1/L) int v'^2/2 dx (the ends do not move axially); the linear analysis has none and
// deflects further.
TEST(PipelineNonlinearVerify, MembraneForceOfTheDeflectedShape) {
  const double L = 60.0, delta = 1.5;
  auto setup = [&](PipelineSetup::Geometry g) {
    PipelineSetup s;
    s.length = L;
    s.elements = 120;
    s.geometry = g;
    s.lateral = linear(2e5);
    s.vertical = linear(1e7);
    GroundPattern bell;
    bell.kind = GroundPattern::Kind::half_sine;
    bell.component = 1;
    bell.x_start = 15.0;
    bell.x_end = 45.0;
    bell.delta = delta;
    s.ground = GroundMovement({bell});
    s.fixed_start = {true, false, false, true, false, false};
    s.fixed_end = {true, false, false, false, false, false};
    s.stages = {LoadStage{"push", 0.0, 0.0, 1.0, 5}};
    return s;
  };
  PipelineAnalysis nl(setup(PipelineSetup::Geometry::nonlinear));
  nl.run();
  PipelineAnalysis li(setup(PipelineSetup::Geometry::linear));
  li.run();
  if (nl.rank() != 0) return;
  const Profile& p = nl.profile();
  const double EA = PipeProperties{}.E * PipeProperties{}.area();
  // Simpson on the nodal slopes v' = rz.
  const double h = L / 120;
  double integral = 0.0;
  for (std::size_t i = 0; i < p.u.size(); ++i) {
    const double w = (i == 0 || i + 1 == p.u.size()) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    integral += w * 0.5 * p.u[i].rz * p.u[i].rz;
  }
  integral *= h / 3.0;
  const double N_shape = EA * integral / L;
  const auto [lo, hi] = std::minmax_element(p.N_element.begin(), p.N_element.end());
  RecordProperty("N_kN", std::to_string(*hi / 1e3));
  RecordProperty("N_shape_kN", std::to_string(N_shape / 1e3));
  EXPECT_GT(*lo, 0.0);
  EXPECT_NEAR(*hi, *lo, 1e-6 * *hi);
  EXPECT_NEAR(*hi, N_shape, 1e-3 * N_shape);
  // Membrane action stiffens the pipe: less deflection than the linear answer, which has N = 0.
  EXPECT_LT(std::abs(p.u[60].uy), 0.98 * std::abs(li.profile().u[60].uy));
  EXPECT_NEAR(li.profile().N_element[60], 0.0, 1e-6 * N_shape);
}

// A fully restrained pressurised pipe (docs/theory.md section 7) heated past yield, elastic-
// perfectly-plastic steel: the axial stress stops on the von Mises ellipse at the compressive
// yield sigma_h/2 - sqrt(sigma_y^2 - 3 sigma_h^2/4), the von Mises stress equals sigma_y; cooling
// back unloads elastically by E alpha dT (kinematic hardening, no reverse yield). The same in
// the fixed-frame and the corotational element, whose local element carries the fibre states.
TEST(PipelineNonlinearVerify, RestrainedPipeYieldsOnTheVonMisesEllipseAndUnloads) {
  for (const auto geometry :
       {PipelineSetup::Geometry::nonlinear, PipelineSetup::Geometry::corotational}) {
    SCOPED_TRACE(geometry == PipelineSetup::Geometry::nonlinear ? "nonlinear" : "corotational");
    PipelineSetup s;
    s.length = 20.0;
    s.elements = 10;
    s.geometry = geometry;
    s.steel.kind = SteelLaw::Kind::bilinear;
    s.steel.sigma_y = 448e6;
    s.steel.sigma_u = 448e6;
    s.lateral = linear(1e6);
    s.vertical = linear(1e6);
    s.fixed_start = {true, false, false, true, false, false};
    s.fixed_end = {true, false, false, false, false, false};
    const double sh = 0.5 * s.steel.sigma_y, dT = 200.0;
    const double p = sh * 2.0 * s.pipe.t / s.pipe.D;
    s.stages = {LoadStage{"pressure", 0.0, p, 0.0, 1}, LoadStage{"heat", dT, p, 0.0, 8},
                LoadStage{"cool", 0.0, p, 0.0, 4}};
    s.keep_stage_profiles = true;
    PipelineAnalysis a(s);
    a.run();
    if (a.rank() != 0) continue;
    const double A = s.pipe.area(), sy = s.steel.sigma_y;
    const double sigma_c = 0.5 * sh - std::sqrt(sy * sy - 0.75 * sh * sh);
    ASSERT_EQ(a.stage_profiles().size(), 3u);
    const Profile& hot = a.stage_profiles()[1];
    const Profile& cold = a.stage_profiles()[2];
    // Elastic under pressure alone: N = A nu sigma_h (no end cap, restrained).
    EXPECT_NEAR(a.stage_profiles()[0].N_element[5], A * s.pipe.nu * sh, 1e-6 * A * sy);
    EXPECT_NEAR(hot.N_element[5], A * sigma_c, 1e-6 * A * sy);
    EXPECT_NEAR(hot.sigma_vm[5], sy, 1e-6 * sy);
    const double sigma_res = sigma_c + s.pipe.E * s.pipe.alpha * dT;
    EXPECT_NEAR(cold.N_element[5], A * sigma_res, 1e-6 * A * sy);
    EXPECT_LT(cold.sigma_vm[5], sy);
  }
}

}  // namespace
