// Verification of ground movement and generated thermal cycles on the pipeline analysis: a
// sinusoidal longitudinal PGD against an independent finite-difference solution of
// E A u'' = k (u - g(x)), and rigid-plastic shakedown over two generated heat-cool cycles
// (science.md section 9).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "pipeline/load_history.hpp"
#include "pipeline/pipeline_analysis.hpp"

namespace {

using namespace aspi::pipeline;

std::string sci(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3e", v);
  return buf;
}

SpringFactory linear(double k) {
  return [k](double) { return std::make_unique<LinearSpring>(k); };
}
SpringFactory bilinear(double t_u, double dt) {
  return [t_u, dt](double) { return std::make_unique<BilinearSpring>(t_u, dt, t_u); };
}

/// Second-order central differences of E A u'' = k (u - g) on a uniform grid of n intervals over
/// [0, L], free ends (u' = 0 by ghost nodes), solved by the Thomas algorithm.
std::vector<double> fd_axial(double EA, double k, double L, int n, const GroundPattern& pattern) {
  const double h = L / n;
  std::vector<double> a(n + 1), b(n + 1), c(n + 1), d(n + 1), u(n + 1);
  for (int i = 0; i <= n; ++i) {
    const double x = i * h;
    // EA (u[i-1] - 2u[i] + u[i+1])/h^2 - k u[i] = -k g(x); the ghost node mirrors the end.
    a[i] = EA / (h * h);
    c[i] = EA / (h * h);
    b[i] = -2 * EA / (h * h) - k;
    d[i] = -k * pattern.at(x, 1.0)[0];
  }
  c[0] *= 2.0;
  a[n] *= 2.0;
  for (int i = 1; i <= n; ++i) {  // forward elimination
    const double m = a[i] / b[i - 1];
    b[i] -= m * c[i - 1];
    d[i] -= m * d[i - 1];
  }
  u[n] = d[n] / b[n];
  for (int i = n - 1; i >= 0; --i) u[i] = (d[i] - c[i] * u[i + 1]) / b[i];
  return u;
}

// A 0.5 delta (1 - cos(2 pi (x - x0)/L)) ground movement over a 100 m zone on a 400 m pipe:
// the pipe on linear axial springs k is dragged along, with tension behind the bell's crest and
// compression ahead of it; beta = sqrt(k/EA) = 1/20 m, so the zone is 5 decay lengths long.
TEST(GroundMovementVerify, SinusoidalLongitudinalPgdMatchesFiniteDifferences) {
  const double k = 5e6, delta = 0.1, length = 400.0;
  GroundPattern bell;
  bell.kind = GroundPattern::Kind::cosine;
  bell.component = 0;
  bell.x_start = 150.0;
  bell.x_end = 250.0;
  bell.delta = delta;
  PipelineSetup s;
  s.length = length;
  s.elements = 400;  // h = 1 m, beta h = 0.05
  s.axial = linear(k);
  s.lateral = linear(1e6);
  s.vertical = linear(1e6);
  s.ground = GroundMovement({bell});
  s.stages = {LoadStage{"slide", 0.0, 0.0, 1.0, 1}};
  PipelineAnalysis a(s);
  a.run();
  if (a.rank() != 0) return;  // fields are gathered on rank 0
  const PipeProperties pipe;
  const double EA = pipe.E * pipe.area();
  const int n_fd = 8000;  // h = 0.05 m
  const std::vector<double> u_fd = fd_axial(EA, k, length, n_fd, bell);
  const Profile& p = a.profile();
  double u_max = 0.0, err_u = 0.0;
  for (std::size_t i = 0; i < p.x.size(); ++i) {
    const double exact = u_fd[static_cast<std::size_t>(std::lround(p.x[i] / length * n_fd))];
    u_max = std::max(u_max, std::abs(exact));
    err_u = std::max(err_u, std::abs(p.u[i].ux - exact));
  }
  // Axial force at element midpoints against the FD force EA u' there.
  double N_max = 0.0, err_N = 0.0;
  const double h_fd = length / n_fd;
  for (std::size_t e = 0; e < p.x_element.size(); ++e) {
    const auto j = static_cast<std::size_t>(std::lround(p.x_element[e] / h_fd));
    const double N = EA * (u_fd[j + 1] - u_fd[j - 1]) / (2 * h_fd);
    N_max = std::max(N_max, std::abs(N));
    err_N = std::max(err_N, std::abs(p.N_element[e] - N));
  }
  RecordProperty("u_max_m", std::to_string(u_max));
  RecordProperty("N_max_N", std::to_string(N_max));
  RecordProperty("err_u_rel", std::to_string(err_u / u_max));
  RecordProperty("err_N_rel", std::to_string(err_N / N_max));
  // The pipe follows about two thirds of the crest: the bell's mean 0.05 m nearly, its cosine
  // part (wavelength 100 m) only by 1/(1 + (2 pi/(beta L))^2) = 0.39.
  EXPECT_GT(u_max, 0.6 * delta);
  EXPECT_LT(u_max, 0.75 * delta);
  // Both discretisations are second order: (beta h)^2 / 12 = 2e-4 for the FE mesh.
  EXPECT_LT(err_u, 2e-4 * u_max);
  EXPECT_LT(err_N, 2e-4 * N_max);
  // Tension behind the crest (x < 200), compression ahead of it.
  const auto [lo, hi] = std::minmax_element(p.N_element.begin(), p.N_element.end());
  EXPECT_LT(p.x_element[hi - p.N_element.begin()], 200.0);
  EXPECT_GT(p.x_element[lo - p.N_element.begin()], 200.0);
}

// Two generated heat-cool cycles on rigid-plastic friction (a bilinear spring slipping at
// 0.01 mm): the first cycle leaves the residual force of science.md section 9 (peak tension
// F_r/2 at L_a/2, residual end movement F_r^2/(4 t_u E A)), and the second repeats the first:
// the pipe shakes down, no walking.
TEST(GroundMovementVerify, RigidPlasticThermalCyclesShakeDownAfterTheFirst) {
  const double t_u = 20e3, dt = 1e-5, dT = 50.0;
  ThermalCycles cycles;
  cycles.count = 2;
  cycles.dT_high = dT;
  cycles.steps_heat = 10;
  cycles.steps_cool = 10;
  PipelineSetup s;
  s.length = 300.0;
  s.elements = 600;
  s.axial = bilinear(t_u, dt);
  s.lateral = linear(1e6);
  s.vertical = linear(1e6);
  s.stages = cycle_stages(cycles);
  ASSERT_EQ(s.stages.size(), 4u);
  s.keep_stage_profiles = true;
  PipelineAnalysis a(s);
  a.run();
  EXPECT_EQ(a.history().front().cycle, 1);
  EXPECT_EQ(a.history().back().cycle, 2);
  if (a.rank() != 0) return;  // fields are gathered on rank 0
  const PipeProperties pipe;
  const double EA = pipe.E * pipe.area(), F_r = EA * pipe.alpha * dT;
  const std::vector<Profile>& sp = a.stage_profiles();
  ASSERT_EQ(sp.size(), 4u);
  const double w_hot = F_r * F_r / (2 * t_u * EA), w_res = F_r * F_r / (4 * t_u * EA);
  EXPECT_NEAR(-sp[0].u.front().ux, w_hot, 3e-3 * w_hot);
  EXPECT_NEAR(-sp[1].u.front().ux, w_res, 3e-3 * w_res);
  // Cycle 2 repeats cycle 1 at both turning points, all along the pipe, to round-off: after the
  // first heat-up every spring slips back and forth between the same two plastic states.
  for (int stage : {0, 1}) {
    const Profile &c1 = sp[stage], &c2 = sp[stage + 2];
    double err_N = 0.0, err_u = 0.0;
    for (std::size_t e = 0; e < c1.N_element.size(); ++e)
      err_N = std::max(err_N, std::abs(c1.N_element[e] - c2.N_element[e]));
    for (std::size_t i = 0; i < c1.u.size(); ++i)
      err_u = std::max(err_u, std::abs(c1.u[i].ux - c2.u[i].ux));
    RecordProperty("cycle_difference_N_over_F_r_" + std::to_string(stage), sci(err_N / F_r));
    RecordProperty("cycle_difference_u_over_w_" + std::to_string(stage), sci(err_u / w_hot));
    EXPECT_LT(err_N, 1e-9 * F_r) << "stage " << stage;
    EXPECT_LT(err_u, 1e-9 * w_hot) << "stage " << stage;
  }
  // The residual end movement does not grow from cycle to cycle (no ratcheting).
  EXPECT_NEAR(sp[3].u.front().ux, sp[1].u.front().ux, 1e-9 * w_res);
}

}  // namespace
