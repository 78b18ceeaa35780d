// Verification of a pipeline with a horizontal mitre bend: an L-shaped pipe anchored at both
// ends under heating against the force method of an elastic frame (independent closed form).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "pipeline/pipeline_analysis.hpp"

namespace {

using namespace aspi::pipeline;

// Legs A(0,0) -> C(a,0) -> B(a,b) in plan, anchored (all dofs) at A and B, no soil, heated by
// dT. Force method: the reactions F = (Fx, Fy, Mz) on the pipe at A make the displacement of A
// vanish: f F = -d_th with f_ij = int (m_i m_j / EI + n_i n_j / EA) ds and the free thermal
// displacement d_th = alpha dT (A - B) of the frame cut free at A. Along leg 1 (s from A):
// M = Mz - s Fy, N = -Fx; along leg 2 (q from C): M = Mz - a Fy + q Fx, N = -Fy.
TEST(AlignmentVerify, LShapedPipeUnderHeatingMatchesTheForceMethod) {
  const double a = 6.0, b = 4.0, dT = 60.0;
  PipelineSetup s;
  s.alignment = Alignment({{0, 0, -1}, {a, 0, -1}, {a, b, -1}});
  s.length = a + b;
  s.elements = 40;  // the vertex at node 24
  s.fixed_start = {true, true, true, true, true, true};
  s.fixed_end = {true, true, true, true, true, true};
  s.stages = {LoadStage{"heat", dT, 0.0, 0.0, 1}};
  PipelineAnalysis an(s);
  an.run();
  if (an.rank() != 0) return;
  const PipeProperties& p = s.pipe;
  const double EA = p.E * p.area(), EI = p.E * p.second_moment(), eps = p.alpha * dT;
  // Flexibility by exact polynomial integrals.
  Eigen::Matrix3d f;
  f << a / EA + b * b * b / (3 * EI), -a * b * b / (2 * EI), b * b / (2 * EI),  //
      -a * b * b / (2 * EI), a * a * a / (3 * EI) + a * a * b / EI + b / EA,
      -(a * a / 2 + a * b) / EI,  //
      b * b / (2 * EI), -(a * a / 2 + a * b) / EI, (a + b) / EI;
  const Eigen::Vector3d F = f.ldlt().solve(-Eigen::Vector3d(-eps * a, -eps * b, 0.0));
  const Profile& pr = an.profile();
  const double N1 = -F[0], N2 = -F[1];
  const double M_A = F[2], M_C = F[2] - a * F[1], M_B = F[2] - a * F[1] + b * F[0];
  RecordProperty("N_leg1_N", std::to_string(N1));
  RecordProperty("M_C_Nm", std::to_string(M_C));
  for (std::size_t e = 0; e < pr.x_element.size(); ++e)
    EXPECT_NEAR(pr.N_element[e], pr.x_element[e] < a ? N1 : N2, 1e-6 * std::abs(N1)) << e;
  const double M_scale = std::max({std::abs(M_A), std::abs(M_B), std::abs(M_C)});
  EXPECT_NEAR(std::abs(pr.kappa_y[0]) * EI, std::abs(M_A), 1e-6 * M_scale);
  EXPECT_NEAR(std::abs(pr.kappa_y[24]) * EI, std::abs(M_C), 1e-6 * M_scale);
  EXPECT_NEAR(std::abs(pr.kappa_y[40]) * EI, std::abs(M_B), 1e-6 * M_scale);
  // Plan positions from the alignment; no out-of-plane response.
  EXPECT_NEAR(pr.position[24][0], a, 1e-12);
  EXPECT_NEAR(pr.position[40][1], b, 1e-12);
  EXPECT_NEAR(pr.position[40][2], -1.0, 1e-12);
  for (const NodeDofs& u : pr.u) EXPECT_NEAR(u.uz, 0.0, 1e-12);
  // The corner moves outwards, away from both anchors.
  EXPECT_GT(pr.u[24].ux, 0.0);
  EXPECT_LT(pr.u[24].uy, 0.0);
}

}  // namespace
