// Verification of the von Karman pipe element: a taut fixed-fixed pipe given a transverse shape
// carries the membrane force N = EA (1/L) int w'^2/2 dx of that shape (closed form).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "pipeline/pipe_beam_element.hpp"

namespace {

using namespace aspi::pipeline;

// A 20 m pipe fixed at both ends is pushed sideways into w = delta sin(pi x / L) (all lateral
// displacements and rotations prescribed); the axial displacements of the interior nodes are
// solved for axial equilibrium. Closed form: N = EA pi^2 delta^2 / (4 L^2), the same in every
// element, for both bending planes.
TEST(PipeBeamElementVerify, MembraneForceOfAPrescribedSineDeflection) {
  const PipeProperties pipe;
  const FibreSection section(pipe, SteelLaw{}, 16);
  BeamContext ctx;
  ctx.pipe = &pipe;
  ctx.section = &section;
  ctx.nonlinear = true;
  const double L = 20.0, delta = 0.3;
  const int n_el = 20;
  const double EA = pipe.E * pipe.area();
  const double N_exact = EA * M_PI * M_PI * delta * delta / (4.0 * L * L);
  for (int plane : {1, 2}) {  // lateral (v = uy, theta_z) and vertical (w = uz, -theta_y)
    const int n_nodes = n_el + 1;
    std::vector<PipeBeamElement> els;
    for (int e = 0; e < n_el; ++e)
      els.emplace_back(Eigen::Vector3d(e * L / n_el, 0, 0),
                       Eigen::Vector3d((e + 1) * L / n_el, 0, 0));
    Eigen::VectorXd u = Eigen::VectorXd::Zero(6 * n_nodes);
    for (int i = 0; i < n_nodes; ++i) {
      const double x = i * L / n_el;
      const double w = delta * std::sin(M_PI * x / L),
                   dw = delta * M_PI / L * std::cos(M_PI * x / L);
      u[6 * i + plane] = w;
      if (plane == 1)
        u[6 * i + 5] = dw;
      else
        u[6 * i + 4] = -dw;
    }
    // Newton on the interior axial dofs.
    std::vector<FibreState> none(1);
    for (int it = 0; it < 10; ++it) {
      Eigen::VectorXd r = Eigen::VectorXd::Zero(n_nodes - 2);
      Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n_nodes - 2, n_nodes - 2);
      for (int e = 0; e < n_el; ++e) {
        Vector12 ue = u.segment<12>(6 * e), fe;
        Matrix12 Ke;
        els[e].compute(ctx, ue, none.data(), none.data(), fe, &Ke);
        for (int a = 0; a < 2; ++a) {
          const int ia = e + a - 1;
          if (ia < 0 || ia >= n_nodes - 2) continue;
          r[ia] += fe[6 * a];
          for (int b = 0; b < 2; ++b) {
            const int ib = e + b - 1;
            if (ib >= 0 && ib < n_nodes - 2) K(ia, ib) += Ke(6 * a, 6 * b);
          }
        }
      }
      const Eigen::VectorXd du = K.ldlt().solve(-r);
      for (int i = 1; i < n_nodes - 1; ++i) u[6 * i] += du[i - 1];
      if (du.norm() < 1e-14) break;
    }
    double N_min = 1e300, N_max = -1e300;
    for (int e = 0; e < n_el; ++e) {
      const Vector12 ue = u.segment<12>(6 * e);
      const BeamPointResult r = els[e].result(ctx, ue, none.data(), none.data(), 1);
      N_min = std::min(N_min, r.N);
      N_max = std::max(N_max, r.N);
    }
    RecordProperty("N_over_exact_plane_" + std::to_string(plane), std::to_string(N_max / N_exact));
    EXPECT_NEAR(N_max, N_min, 1e-9 * N_exact);  // axial equilibrium: one force throughout
    // Hermite interpolation of the sine: the slope error is O((h/L)^3).
    EXPECT_NEAR(N_max, N_exact, 1e-4 * N_exact);
  }
}

}  // namespace
