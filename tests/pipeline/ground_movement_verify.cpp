// Verification of ground movement and generated thermal cycles on the pipeline analysis: the
// sinusoidal and ramp longitudinal PGD against an independent finite-difference solution of
// E A u'' = k (u - g(x)), the transverse distributed PGD against one of E I w'''' + k (w - g) = 0,
// the fault crossing against both, and rigid-plastic shakedown over two generated heat-cool
// cycles (docs/theory.md section 7).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Sparse>
#include <Eigen/SparseLU>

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

/// Central differences of E I w'''' + k (w - g) = 0 on a uniform grid of n intervals over [0, L]
/// for the ground's `component` (1 lateral, 2 vertical), free ends (w'' = w''' = 0 through two
/// ghost nodes each side), solved with Eigen's sparse LU.
std::vector<double> fd_beam(double EI, double k, double L, int n, const GroundPattern& pattern,
                            int component) {
  const double h = L / n, c = EI / (h * h * h * h);
  std::vector<Eigen::Triplet<double>> t;
  // Ghosts from w'' = 0 and w''' = 0: w[-1] = 2w[0] - w[1], w[-2] = 4w[0] - 4w[1] + w[2], and
  // the mirror image at the far end.
  auto add = [&](int i, int j, double a) {
    if (j >= 0 && j <= n) {
      t.emplace_back(i, j, a);
    } else if (j == -1) {
      t.emplace_back(i, 0, 2 * a);
      t.emplace_back(i, 1, -a);
    } else if (j == -2) {
      t.emplace_back(i, 0, 4 * a);
      t.emplace_back(i, 1, -4 * a);
      t.emplace_back(i, 2, a);
    } else if (j == n + 1) {
      t.emplace_back(i, n, 2 * a);
      t.emplace_back(i, n - 1, -a);
    } else {  // n + 2
      t.emplace_back(i, n, 4 * a);
      t.emplace_back(i, n - 1, -4 * a);
      t.emplace_back(i, n - 2, a);
    }
  };
  Eigen::VectorXd rhs(n + 1);
  const double stencil[5] = {1, -4, 6, -4, 1};
  for (int i = 0; i <= n; ++i) {
    for (int j = -2; j <= 2; ++j) add(i, i + j, c * stencil[j + 2]);
    t.emplace_back(i, i, k);
    rhs[i] = k * pattern.at(i * h, 1.0)[component];
  }
  Eigen::SparseMatrix<double> A(n + 1, n + 1);
  A.setFromTriplets(t.begin(), t.end());
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(A);
  const Eigen::VectorXd w = lu.solve(rhs);
  return std::vector<double>(w.data(), w.data() + w.size());
}

/// Largest |FE - FD| of the nodal axial displacement and of the midpoint axial force against an
/// FD solution on a grid `m` times finer (FE node i is FD node m i), with the largest FD values.
struct AxialErrors {
  double u_max = 0.0, err_u = 0.0, N_max = 0.0, err_N = 0.0;
};
AxialErrors axial_errors(const Profile& p, const std::vector<double>& u_fd, int m, double h_fd,
                         double EA) {
  AxialErrors r;
  for (std::size_t i = 0; i < p.x.size(); ++i) {
    const double exact = u_fd[i * m];
    r.u_max = std::max(r.u_max, std::abs(exact));
    r.err_u = std::max(r.err_u, std::abs(p.u[i].ux - exact));
  }
  for (std::size_t e = 0; e < p.x_element.size(); ++e) {
    const std::size_t j = e * m + m / 2;  // the midpoint (m even)
    const double N = EA * (u_fd[j + 1] - u_fd[j - 1]) / (2 * h_fd);
    r.N_max = std::max(r.N_max, std::abs(N));
    r.err_N = std::max(r.err_N, std::abs(p.N_element[e] - N));
  }
  return r;
}

/// The same for the transverse deflection and the curvature at interior nodes of `component`.
struct BendingErrors {
  double w_max = 0.0, err_w = 0.0, kappa_max = 0.0, err_kappa = 0.0;
};
BendingErrors bending_errors(const Profile& p, const std::vector<double>& w_fd, int m, double h_fd,
                             int component) {
  BendingErrors r;
  for (std::size_t i = 1; i + 1 < p.x.size(); ++i) {
    const std::size_t j = i * m;
    const double w = component == 1 ? p.u[i].uy : p.u[i].uz;
    const double kappa = component == 1 ? p.kappa_y[i] : p.kappa_z[i];
    const double kappa_fd = (w_fd[j - 1] - 2 * w_fd[j] + w_fd[j + 1]) / (h_fd * h_fd);
    r.w_max = std::max(r.w_max, std::abs(w_fd[j]));
    r.err_w = std::max(r.err_w, std::abs(w - w_fd[j]));
    r.kappa_max = std::max(r.kappa_max, std::abs(kappa_fd));
    r.err_kappa = std::max(r.err_kappa, std::abs(kappa - kappa_fd));
  }
  return r;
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
// 0.01 mm): the first cycle leaves the residual force of docs/theory.md section 7 (peak tension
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

// O'Rourke's ramp: the ground rises linearly to delta over 100 m and drops back to 0 at the toe,
// on a 400 m pipe on linear axial springs (beta = sqrt(k/EA) = 1/20 m). Against central
// differences 20 times finer: both schemes are second order, also across the toe's jump, where
// both take half the jump at the node (the trapezoidal rule on a piecewise smooth load). The FE
// (lumped springs, exact bars) errs by about (beta h)^2/12 = 2e-4 of the peak (beta h = 0.05):
// tolerance 5e-4, and 4 times less at half the element size (second order).
TEST(GroundMovementVerify, RampLongitudinalPgdMatchesFiniteDifferences) {
  const double k = 5e6, delta = 0.1, length = 400.0;
  GroundPattern ramp;
  ramp.kind = GroundPattern::Kind::ramp;
  ramp.component = 0;
  ramp.x_start = 150.0;
  ramp.x_end = 250.0;
  ramp.delta = delta;
  const PipeProperties pipe;
  const double EA = pipe.E * pipe.area();
  const int n_fd = 8000;  // h = 0.05 m
  const std::vector<double> u_fd = fd_axial(EA, k, length, n_fd, ramp);
  AxialErrors err[2];
  for (int m = 0; m < 2; ++m) {
    PipelineSetup s;
    s.length = length;
    s.elements = 400 << m;  // h = 1 m and 0.5 m
    s.axial = linear(k);
    s.lateral = linear(1e6);
    s.vertical = linear(1e6);
    s.ground = GroundMovement({ramp});
    s.stages = {LoadStage{"slide", 0.0, 0.0, 1.0, 1}};
    PipelineAnalysis a(s);
    a.run();
    if (a.rank() != 0) return;  // fields are gathered on rank 0
    err[m] = axial_errors(a.profile(), u_fd, n_fd / s.elements, length / n_fd, EA);
    if (m == 0) {
      // The pipe runs ahead of the dropped ground at the toe (compression there) and lags the
      // rising ground behind it (tension at the head of the ramp).
      const Profile& p = a.profile();
      const auto [lo, hi] = std::minmax_element(p.N_element.begin(), p.N_element.end());
      EXPECT_NEAR(p.x_element[lo - p.N_element.begin()], 250.0, 1.0);
      EXPECT_LT(p.x_element[hi - p.N_element.begin()], 250.0);
    }
  }
  RecordProperty("u_max_m", sci(err[0].u_max));
  RecordProperty("N_max_N", sci(err[0].N_max));
  RecordProperty("err_u_rel_h1", sci(err[0].err_u / err[0].u_max));
  RecordProperty("err_N_rel_h1", sci(err[0].err_N / err[0].N_max));
  RecordProperty("err_u_rel_h05", sci(err[1].err_u / err[1].u_max));
  RecordProperty("err_N_rel_h05", sci(err[1].err_N / err[1].N_max));
  EXPECT_LT(err[0].err_u, 5e-4 * err[0].u_max);
  EXPECT_LT(err[0].err_N, 5e-4 * err[0].N_max);
  // Second order: halving h divides the error by about 4 (the FD reference's own error,
  // (beta h_fd)^2/12 = 5e-7, is far below).
  EXPECT_NEAR(err[0].err_u / err[1].err_u, 4.0, 0.6);
}

// Transverse distributed PGD: a one-minus-cosine bell of 0.2 m over 20 m (lateral, then
// vertical) on a 200 m linear Winkler beam (linear geometry, elastic steel, linear springs
// k = 1 MN/m^2, beta = (k/(4 E I))^(1/4) = 0.32 1/m). The beam follows the bell's mean part and
// 1/(1 + E I (2 pi/20 m)^4/k) = 81 % of its cosine part: a peak near 0.1 + 0.081 m. Against
// central differences of E I w'''' + k (w - g) = 0 ten times finer. The FE (exact cubic beams,
// springs lumped at nodes) errs by about (beta h)^2/12 = 5.3e-4 (beta h = 0.08) for a smooth
// load: tolerance 5e-4 of the peak for w and 2e-3 for the curvature, whose error falls 4 times
// at half the element size (the nodal w is far more accurate, at the FD reference's own 1e-6).
class GroundMovementTransverseVerify : public ::testing::TestWithParam<int> {};

TEST_P(GroundMovementTransverseVerify, DistributedTransversePgdMatchesFiniteDifferences) {
  const int component = GetParam();
  const double k = 1e6, delta = 0.2, length = 200.0;
  GroundPattern bell;
  bell.kind = GroundPattern::Kind::cosine;
  bell.component = component;
  bell.x_start = 90.0;
  bell.x_end = 110.0;
  bell.delta = delta;
  const PipeProperties pipe;
  const double EI = pipe.E * pipe.second_moment();
  const int n_fd = 8000;  // h = 0.025 m
  const std::vector<double> w_fd = fd_beam(EI, k, length, n_fd, bell, component);
  BendingErrors err[2];
  for (int m = 0; m < 2; ++m) {
    PipelineSetup s;
    s.length = length;
    s.elements = 800 << m;  // h = 0.25 m and 0.125 m
    s.axial = linear(k);
    s.lateral = linear(k);
    s.vertical = linear(k);
    s.ground = GroundMovement({bell});
    s.stages = {LoadStage{"bell", 0.0, 0.0, 1.0, 1}};
    PipelineAnalysis a(s);
    a.run();
    if (a.rank() != 0) return;  // fields are gathered on rank 0
    err[m] = bending_errors(a.profile(), w_fd, n_fd / s.elements, length / n_fd, component);
  }
  RecordProperty("w_max_m", sci(err[0].w_max));
  RecordProperty("kappa_max_1_per_m", sci(err[0].kappa_max));
  RecordProperty("err_w_rel_h025", sci(err[0].err_w / err[0].w_max));
  RecordProperty("err_kappa_rel_h025", sci(err[0].err_kappa / err[0].kappa_max));
  RecordProperty("err_w_rel_h0125", sci(err[1].err_w / err[1].w_max));
  RecordProperty("err_kappa_rel_h0125", sci(err[1].err_kappa / err[1].kappa_max));
  EXPECT_NEAR(err[0].w_max, 0.181, 0.005);
  EXPECT_LT(err[0].err_w, 5e-4 * err[0].w_max);
  EXPECT_LT(err[0].err_kappa, 2e-3 * err[0].kappa_max);
  EXPECT_NEAR(err[0].err_kappa / err[1].err_kappa, 4.0, 0.6);
}

INSTANTIATE_TEST_SUITE_P(LateralAndVertical, GroundMovementTransverseVerify,
                         ::testing::Values(1, 2));

// Fault crossing on an elastic pipe on linear springs (linear geometry: the axial and lateral
// problems decouple): offset 0.5 m along a trace at 60 deg to the pipe, spread over a 2 m fault
// zone at 200 m of a 400 m pipe. Axial part 0.5 cos 60 = 0.25 m against central differences of
// E A u'' = k_a (u - g_a), lateral part 0.5 sin 60 = 0.433 m against those of E I w'''' + k_l
// (w - g_l) = 0, both ten times finer. Far from the fault the pipe moves with the ground on each
// side. The fault zone concentrates the soil load: where the ground's slope jumps (at 199 and
// 201 m) the lumped springs err by about k_a (g_a/width) h^2/8 = 1e-4 of the peak axial force and
// (beta h)^2 beta^2 max|w - g|/3 = 8e-4 of the peak curvature (h = 0.125 m, beta h = 0.04,
// max|w - g| = g_l/2): tolerances 5e-4 (u, N) and 5e-3 (curvature); w as for the bell, 5e-4.
TEST(GroundMovementVerify, FaultCrossingMatchesFiniteDifferencesAxiallyAndLaterally) {
  const double k_a = 5e6, k_l = 1e6, offset = 0.5, angle = 60.0 * M_PI / 180.0, length = 400.0;
  GroundPattern fault;
  fault.kind = GroundPattern::Kind::fault;
  fault.x_start = 200.0;
  fault.width = 2.0;
  fault.angle = angle;
  fault.delta = offset;
  PipelineSetup s;
  s.length = length;
  s.elements = 3200;  // h = 0.125 m
  s.axial = linear(k_a);
  s.lateral = linear(k_l);
  s.vertical = linear(k_l);
  s.ground = GroundMovement({fault});
  s.stages = {LoadStage{"fault", 0.0, 0.0, 1.0, 1}};
  PipelineAnalysis a(s);
  a.run();
  if (a.rank() != 0) return;  // fields are gathered on rank 0
  const PipeProperties pipe;
  const double EA = pipe.E * pipe.area(), EI = pipe.E * pipe.second_moment();
  const int n_fd = 32000, m = n_fd / s.elements;  // h = 0.0125 m
  const double h_fd = length / n_fd;
  const AxialErrors ax =
      axial_errors(a.profile(), fd_axial(EA, k_a, length, n_fd, fault), m, h_fd, EA);
  const BendingErrors lat =
      bending_errors(a.profile(), fd_beam(EI, k_l, length, n_fd, fault, 1), m, h_fd, 1);
  const Profile& p = a.profile();  // node 3000: 175 m beyond the fault
  RecordProperty("N_max_N", sci(ax.N_max));
  RecordProperty("err_u_rel", sci(ax.err_u / ax.u_max));
  RecordProperty("err_N_rel", sci(ax.err_N / ax.N_max));
  RecordProperty("kappa_max_1_per_m", sci(lat.kappa_max));
  RecordProperty("err_w_rel", sci(lat.err_w / lat.w_max));
  RecordProperty("err_kappa_rel", sci(lat.err_kappa / lat.kappa_max));
  // The axial movement reaches the offset's axial part beyond the fault, short by the decay
  // exp(-beta_a 200 m) = 5e-5 at the free far end. Laterally the beam overshoots as Hetenyi's
  // step solution w = g_l/2 (1 - exp(-beta x) cos(beta x)) about the mean does, by
  // exp(-3 pi/4) sin(pi/4) g_l/2 = 3.35 % of g_l at beta x = 3 pi/4; the 2 m fault zone rounds
  // the step and lowers it a little.
  const double g_l = offset * std::sin(angle);
  EXPECT_NEAR(ax.u_max, offset * std::cos(angle), 1e-4 * offset);
  EXPECT_NEAR(lat.w_max, g_l * (1 + 0.5 * std::exp(-0.75 * M_PI) * std::sin(0.25 * M_PI)),
              3e-3 * g_l);
  EXPECT_LT(ax.err_u, 5e-4 * ax.u_max);
  EXPECT_LT(ax.err_N, 5e-4 * ax.N_max);
  EXPECT_LT(lat.err_w, 5e-4 * lat.w_max);
  EXPECT_LT(lat.err_kappa, 5e-3 * lat.kappa_max);
  EXPECT_NEAR(p.u[3000].uy, g_l, 1e-6 * g_l);
}

}  // namespace
