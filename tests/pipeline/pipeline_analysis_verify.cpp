// Verification of the pipeline analysis against the closed forms of docs/theory.md section 7.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "pipeline/pipeline_analysis.hpp"

namespace {

using namespace aspi::pipeline;

// 12.75 in x 9.5 mm steel line pipe (PipeProperties defaults): EA = 1.94e9 N, EI = 2.40e7 N m^2.
constexpr double kDT = 50.0;     // heating (K)
constexpr double kTu = 20e3;     // axial friction t_u (N/m)
constexpr double kStiff = 1e-5;  // slip displacement that makes the bilinear spring rigid-plastic

SpringFactory linear(double k) {
  return [k](double) { return std::make_unique<LinearSpring>(k); };
}
SpringFactory bilinear(double t_u, double dt) {
  return [t_u, dt](double) { return std::make_unique<BilinearSpring>(t_u, dt, t_u); };
}

PipelineSetup thermal_case(double length, int elements, SpringFactory axial) {
  PipelineSetup s;
  s.length = length;
  s.elements = elements;
  s.axial = std::move(axial);
  s.lateral = linear(1e6);
  s.vertical = linear(1e6);
  s.stages = {LoadStage{"heat", kDT, 0.0, 0.0, 10}};
  return s;
}

/// Exact axial force of a semi-infinite pipe on an elastic-perfectly-plastic spring (stiffness
/// k = t_u/dt, slip at dt) under driving force F_r: friction -t_u x over the slip length L_s, then
/// the elastic decay of the linear-spring solution; dt -> 0 gives the rigid-plastic profile.
double bilinear_N(double x, double F_r, double t_u, double dt, double EA) {
  const double L_s = std::max(0.0, (F_r - std::sqrt(t_u * EA * dt)) / t_u);
  if (x <= L_s) return -t_u * x;
  const double beta = std::sqrt(t_u / dt / EA);
  return -F_r + (F_r - t_u * L_s) * std::exp(-beta * (x - L_s));
}

std::string g(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

double max_abs_error_N(const Profile& p, double (*exact)(double, const void*), const void* ctx,
                       double x_max) {
  double err = 0.0;
  for (size_t e = 0; e < p.x_element.size(); ++e)
    if (p.x_element[e] <= x_max)
      err = std::max(err, std::abs(p.N_element[e] - exact(p.x_element[e], ctx)));
  return err;
}

struct BilinearCtx {
  double F_r, t_u, dt, EA;
};
double bilinear_N_ctx(double x, const void* c) {
  const auto* b = static_cast<const BilinearCtx*>(c);
  return bilinear_N(x, b->F_r, b->t_u, b->dt, b->EA);
}

/// Slipping length from the free end: the nodes whose spring sits at its capacity.
double slip_length(const Profile& p, double capacity, double h) {
  int n = 0;
  while (n < static_cast<int>(p.r_x.size()) && std::abs(p.r_x[n]) >= capacity * (1 - 1e-9)) ++n;
  return n * h;
}

// Rigid-plastic friction (docs/theory.md section 7): L_a = F_r/t_u, N = -t_u x up to L_a, w(0) =
// F_r^2/(2 t_u E A). The spring is elastic-plastic with slip at 0.01 mm (rigid-plastic for a
// 17 mm end movement); the comparison with the exact bilinear solution isolates the mesh error.
TEST(PipelineThermalVerify, RigidPlasticFrictionAnchorLengthForceAndEndMovement) {
  PipelineAnalysis a(thermal_case(300.0, 600, bilinear(kTu, kStiff)));
  a.run();
  if (a.rank() != 0) return;  // fields are gathered on rank 0
  const PipeProperties pipe;
  const double EA = pipe.E * pipe.area(), F_r = EA * pipe.alpha * kDT;
  const double L_a = F_r / kTu, w_rigid = F_r * F_r / (2 * kTu * EA);
  const double L_s = (F_r - std::sqrt(kTu * EA * kStiff)) / kTu;
  const double w_bilinear = kStiff + (F_r * L_s - kTu * L_s * L_s / 2) / EA;
  const Profile& p = a.profile();
  const double w0 = -p.u.front().ux;  // the free end moves outwards (-x)
  RecordProperty("w0_computed_m", g(w0));
  RecordProperty("w0_rigid_plastic_m", g(w_rigid));
  // Against the exact bilinear solution: lumped friction t_u h per node integrates the linear N
  // exactly; what is left is the O(h^2) error of the elastic tail at L_s (beta h = 0.5 here).
  EXPECT_NEAR(w0, w_bilinear, 2e-4 * w_bilinear);
  // Against rigid-plastic: their difference is the elastic slip dt and the elastic tail.
  EXPECT_NEAR(w0, w_rigid, std::abs(w_bilinear - w_rigid) + 2e-4 * w_rigid);
  // Virtual anchor length: the slipping length ends within one element of L_s, and L_s lies
  // sqrt(t_u E A dt)/t_u (about 1 m) short of L_a.
  const double L_slip = slip_length(p, kTu, a.element_length());
  EXPECT_NEAR(L_slip, L_s, a.element_length() + 1e-9);
  EXPECT_NEAR(L_slip, L_a, L_a - L_s + a.element_length());
  // N(x) at element midpoints, over the half pipe (the other half mirrors it).
  const BilinearCtx ctx{F_r, kTu, kStiff, EA};
  EXPECT_LT(max_abs_error_N(p, bilinear_N_ctx, &ctx, 150.0), 2e-3 * F_r);
  // Far beyond L_a the pipe is fully restrained: N = -F_r (middle of the 300 m pipe).
  EXPECT_NEAR(p.N[300], -F_r, 1e-6 * F_r);
}

// Internal pressure enters the driving force through the Poisson effect: F_r = A (E alpha dT -
// nu sigma_h); the restrained middle must carry exactly that.
TEST(PipelineThermalVerify, PressureReducesTheDrivingForceByPoisson) {
  PipelineSetup s = thermal_case(300.0, 300, bilinear(kTu, kStiff));
  const double p_int = 10e6;
  s.stages = {LoadStage{"heat and pressure", kDT, p_int, 0.0, 10}};
  PipelineAnalysis a(s);
  a.run();
  if (a.rank() != 0) return;  // fields are gathered on rank 0
  const PipeProperties pipe;
  const double F_r = pipe.area() * (pipe.E * pipe.alpha * kDT - pipe.nu * pipe.hoop_stress(p_int));
  EXPECT_NEAR(a.profile().N[150], -F_r, 1e-6 * F_r);
  EXPECT_NEAR(-a.profile().u.front().ux, F_r * F_r / (2 * kTu * pipe.E * pipe.area()),
              5e-3 * F_r * F_r / (2 * kTu * pipe.E * pipe.area()));
}

// Linear spring k: beta = sqrt(k/(EA)), N = -F_r (1 - exp(-beta x)), w(0) = F_r/sqrt(k E A).
// beta h = 0.025: the lumped springs err by O((beta h)^2) ~ 1e-4.
TEST(PipelineThermalVerify, LinearAxialSpringExponentialProfile) {
  const double k = 5e6;
  PipelineAnalysis a(thermal_case(300.0, 600, linear(k)));
  a.run();
  if (a.rank() != 0) return;  // fields are gathered on rank 0
  const PipeProperties pipe;
  const double EA = pipe.E * pipe.area(), F_r = EA * pipe.alpha * kDT;
  const double beta = std::sqrt(k / EA), w_exact = F_r / std::sqrt(k * EA);
  const Profile& p = a.profile();
  RecordProperty("w0_computed_m", g(-p.u.front().ux));
  RecordProperty("w0_exact_m", g(w_exact));
  EXPECT_NEAR(-p.u.front().ux, w_exact, 5e-4 * w_exact);
  double err = 0.0;
  for (size_t e = 0; e < p.x_element.size() / 2; ++e)
    err = std::max(err, std::abs(p.N_element[e] + F_r * (1 - std::exp(-beta * p.x_element[e]))));
  EXPECT_LT(err, 1e-3 * F_r);
  // Linear: one Newton iteration per increment.
  for (const StepRecord& r : a.history()) EXPECT_LE(r.newton_iterations, 2);
}

// Bilinear spring with slip at dt = 3 mm: L_s = (F_r - sqrt(t_u E A dt))/t_u,
// w(0) = dt + (F_r L_s - t_u L_s^2/2)/(E A).
TEST(PipelineThermalVerify, BilinearAxialSpringSlipLengthAndEndMovement) {
  const double dt = 3e-3;
  PipelineAnalysis a(thermal_case(300.0, 600, bilinear(kTu, dt)));
  a.run();
  if (a.rank() != 0) return;  // fields are gathered on rank 0
  const PipeProperties pipe;
  const double EA = pipe.E * pipe.area(), F_r = EA * pipe.alpha * kDT;
  const double L_s = (F_r - std::sqrt(kTu * EA * dt)) / kTu;
  const double w_exact = dt + (F_r * L_s - kTu * L_s * L_s / 2) / EA;
  const Profile& p = a.profile();
  RecordProperty("w0_computed_m", g(-p.u.front().ux));
  RecordProperty("w0_exact_m", g(w_exact));
  EXPECT_NEAR(-p.u.front().ux, w_exact, 2e-4 * w_exact);
  EXPECT_NEAR(slip_length(p, kTu, a.element_length()), L_s, a.element_length() + 1e-9);
  const BilinearCtx ctx{F_r, kTu, dt, EA};
  EXPECT_LT(max_abs_error_N(p, bilinear_N_ctx, &ctx, 150.0), 1e-3 * F_r);
}

// One heat-cool cycle, rigid-plastic: residual N = +t_u x to L_a/2, F_r - t_u x to L_a, 0
// beyond; peak tension F_r/2 at L_a/2; residual end movement F_r^2/(4 t_u E A). Exercises the
// committed plastic slip of every spring through unloading.
TEST(PipelineThermalVerify, HeatCoolCycleLeavesTheResidualForceOfRigidPlasticFriction) {
  PipelineSetup s = thermal_case(300.0, 600, bilinear(kTu, kStiff));
  s.stages = {LoadStage{"heat", kDT, 0.0, 0.0, 10}, LoadStage{"cool", 0.0, 0.0, 0.0, 10}};
  PipelineAnalysis a(s);
  a.run();
  if (a.rank() != 0) return;  // fields are gathered on rank 0
  const PipeProperties pipe;
  const double EA = pipe.E * pipe.area(), F_r = EA * pipe.alpha * kDT, L_a = F_r / kTu;
  const Profile& p = a.profile();
  const double w_res = F_r * F_r / (4 * kTu * EA);
  RecordProperty("residual_w0_computed_m", g(-p.u.front().ux));
  RecordProperty("residual_w0_exact_m", g(w_res));
  // The elastic slip dt (twice, out and back) shifts the end movement by O(dt) = 1e-5 m.
  EXPECT_NEAR(-p.u.front().ux, w_res, 3e-3 * w_res);
  double err = 0.0, peak = 0.0, x_peak = 0.0;
  for (size_t e = 0; e < p.x_element.size() / 2; ++e) {
    const double x = p.x_element[e];
    const double exact = x <= L_a / 2 ? kTu * x : (x <= L_a ? F_r - kTu * x : 0.0);
    err = std::max(err, std::abs(p.N_element[e] - exact));
    if (p.N_element[e] > peak) peak = p.N_element[e], x_peak = x;
  }
  RecordProperty("peak_residual_N", g(peak));
  // Near the kinks at L_a/2 and L_a the elastic springs (dt = 0.01 mm) round the profile over
  // about 1/beta = 1 m: an error of order sqrt(t_u E A dt) = 0.02 F_r.
  EXPECT_LT(err, 0.03 * F_r);
  EXPECT_NEAR(peak, F_r / 2, 0.02 * F_r);
  EXPECT_NEAR(x_peak, L_a / 2, 2.0);
}

// Longitudinal PGD, block pattern (O'Rourke and Nordberg): block of length L moves delta along
// the pipe; delta_cr = t_u L^2/(4 E A); below it eps_max = sqrt(delta t_u/(E A)) over L_e =
// sqrt(delta E A/t_u) each side of the scarp, above it eps_max = t_u L/(2 E A). Tension at the
// head scarp, equal compression at the toe.
class PipelinePgdBlockVerify : public ::testing::TestWithParam<double> {};

TEST_P(PipelinePgdBlockVerify, PeakStrainInBothRegimes) {
  const double L = 100.0, delta = GetParam(), h = 0.5;
  PipelineSetup s;
  s.length = 500.0;
  s.elements = static_cast<int>(s.length / h);
  s.axial = bilinear(kTu, kStiff);
  s.lateral = linear(1e6);
  s.vertical = linear(1e6);
  s.ground = {GroundMovement::Kind::block, 0, 200.0, 200.0 + L, delta};
  s.stages = {LoadStage{"landslide", 0.0, 0.0, 1.0, 20}};
  PipelineAnalysis a(s);
  a.run();
  if (a.rank() != 0) return;  // fields are gathered on rank 0
  const PipeProperties pipe;
  const double EA = pipe.E * pipe.area();
  const double delta_cr = kTu * L * L / (4 * EA);
  const double eps_exact = delta < delta_cr ? std::sqrt(delta * kTu / EA) : kTu * L / (2 * EA);
  const Profile& p = a.profile();
  const auto [lo, hi] = std::minmax_element(p.eps_element.begin(), p.eps_element.end());
  RecordProperty("delta_over_delta_cr", g(delta / delta_cr));
  RecordProperty("eps_max_computed", g(*hi));
  RecordProperty("eps_max_exact", g(eps_exact));
  // Element strains sit at midpoints, h/2 from the peak at the scarp node: they miss the peak by
  // t_u h/(2 E A); the elastic slip dt adds about dt/delta relatively (<= 0.1 %).
  const double tol = kTu * h / (2 * EA) + 2e-3 * eps_exact;
  EXPECT_NEAR(*hi, eps_exact, tol);
  EXPECT_NEAR(*lo, -eps_exact, tol);
  // The block moves +x: tension at its trailing edge (x = 200, head scarp), compression at the
  // leading edge (x = 300, toe).
  const size_t i_hi = hi - p.eps_element.begin(), i_lo = lo - p.eps_element.begin();
  EXPECT_NEAR(p.x_element[i_hi], 200.0, h);
  EXPECT_NEAR(p.x_element[i_lo], 300.0, h);
  if (delta < delta_cr) {
    // Friction length on the stable side of the head scarp: the slipping nodes before x = 200.
    // Where the friction length ends the slip grows as t_u s^2/(2 E A) and stays below dt (the
    // spring is still elastic) over s = sqrt(2 dt E A/t_u) = 1.4 m: the slipping length is that
    // much shorter than the rigid-plastic L_e, give or take a node at either end.
    const double L_e = std::sqrt(delta * EA / kTu), s_el = std::sqrt(2 * kStiff * EA / kTu);
    int n = 0;
    for (size_t i = 0; i < p.x.size(); ++i)
      if (p.x[i] < 200.0 && std::abs(p.r_x[i]) >= kTu * (1 - 1e-9)) ++n;
    RecordProperty("slip_length_computed_m", g(n * h));
    RecordProperty("L_e_exact_m", g(L_e));
    EXPECT_NEAR(n * h, L_e - s_el, 2 * h);
  }
}

// delta = 0.39 delta_cr (strain-limited by the ground movement) and 3.9 delta_cr (by the block).
INSTANTIATE_TEST_SUITE_P(BothRegimes, PipelinePgdBlockVerify, ::testing::Values(0.01, 0.1));

// Transverse step +-delta/2 on a linear Winkler beam: beta = (k/(4 E I))^(1/4),
// w = delta/2 (1 - exp(-beta x) cos(beta x)), kappa_max = 0.3224 delta beta^2 at x = pi/(4 beta),
// shear at the step E I delta beta^3; lateral (y) and vertical (z) plane.
class PipelineTransverseStepVerify : public ::testing::TestWithParam<int> {};

TEST_P(PipelineTransverseStepVerify, WinklerBeamDeflectionCurvatureAndShear) {
  const int component = GetParam();
  const double k = 1e6, delta = 0.2, x_step = 60.0;
  PipelineSetup s;
  s.length = 120.0;
  s.elements = 480;  // h = 0.25 m, beta h = 0.08
  s.axial = linear(k);
  s.lateral = linear(k);
  s.vertical = linear(k);
  s.ground = {GroundMovement::Kind::step, component, x_step, 0.0, delta};
  s.stages = {LoadStage{"step", 0.0, 0.0, 1.0, 1}};
  PipelineAnalysis a(s);
  a.run();
  if (a.rank() != 0) return;  // fields are gathered on rank 0
  const PipeProperties pipe;
  const double EI = pipe.E * pipe.second_moment(), beta = std::pow(k / (4 * EI), 0.25);
  const Profile& p = a.profile();
  double err_w = 0.0, kappa_max = 0.0, x_kappa = 0.0, shear = 0.0;
  for (size_t i = 0; i < p.x.size(); ++i) {
    const double xi = p.x[i] - x_step;
    const double w = component == 1 ? p.u[i].uy : p.u[i].uz;
    const double kappa = component == 1 ? p.kappa_y[i] : p.kappa_z[i];
    const double r = component == 1 ? p.r_y[i] : p.r_z[i];
    if (xi < 0) continue;
    err_w =
        std::max(err_w, std::abs(w - delta / 2 * (1 - std::exp(-beta * xi) * std::cos(beta * xi))));
    if (std::abs(kappa) > kappa_max) kappa_max = std::abs(kappa), x_kappa = xi;
    if (xi > 0) shear += r * a.element_length();  // the soil beyond the step carries the shear
  }
  // The lumped springs beyond the step node carry the (constant) shear of the first element,
  // which belongs to its midpoint h/2: V(x) = E I delta beta^3 exp(-beta x)(cos - sin)(beta x)
  // falls by 2 beta h/2 = 8 % there, so it is compared at x = h/2.
  const double bx = beta * a.element_length() / 2;
  const double V_exact =
      EI * delta * beta * beta * beta * std::exp(-bx) * (std::cos(bx) - std::sin(bx));
  const double kappa_exact = 0.3224 * delta * beta * beta;
  RecordProperty("kappa_max_computed", g(kappa_max));
  RecordProperty("kappa_max_exact", g(kappa_exact));
  RecordProperty("x_kappa_max_computed", g(x_kappa));
  RecordProperty("w_max_error_m", g(err_w));
  RecordProperty("shear_computed_N", g(std::abs(shear)));
  RecordProperty("shear_exact_N", g(V_exact));
  // O((beta h)^2) = 0.6 % discretisation of the lumped springs; the 4-digit constant 0.3224 adds
  // 1e-4. The position is a node, so it is found to within h.
  EXPECT_LT(err_w, 2e-3 * delta / 2);
  EXPECT_NEAR(kappa_max, kappa_exact, 5e-3 * kappa_exact);
  EXPECT_NEAR(x_kappa, M_PI / (4 * beta), a.element_length());
  EXPECT_NEAR(std::abs(shear), V_exact, 3e-3 * V_exact);
}

INSTANTIATE_TEST_SUITE_P(LateralAndVertical, PipelineTransverseStepVerify, ::testing::Values(1, 2));

// Mesh convergence of the linear-spring end movement: the error falls as h^2 (lumped springs and
// exact beam elements), observed order within [1.8, 2.2] over h = 4, 2, 1 m.
TEST(PipelineMeshConvergenceVerify, LinearSpringEndMovementConvergesAtSecondOrder) {
  const double k = 5e6;
  const PipeProperties pipe;
  const double EA = pipe.E * pipe.area(), F_r = EA * pipe.alpha * kDT;
  const double w_exact = F_r / std::sqrt(k * EA);
  double errors[3];
  const int elements[3] = {75, 150, 300};
  for (int m = 0; m < 3; ++m) {
    PipelineAnalysis a(thermal_case(300.0, elements[m], linear(k)));
    a.run();
    // Fields are gathered on rank 0; the end node's displacement is in every rank's history.
    errors[m] = std::abs(-a.history().back().ux_start - w_exact);
  }
  const double order_1 = std::log2(errors[0] / errors[1]),
               order_2 = std::log2(errors[1] / errors[2]);
  RecordProperty("errors_m", g(errors[0]) + " " + g(errors[1]) + " " + g(errors[2]));
  EXPECT_NEAR(order_1, 2.0, 0.2);
  EXPECT_NEAR(order_2, 2.0, 0.2);
  EXPECT_LT(errors[2], 1e-3 * w_exact);
}

// Prescribed end movement: the first node of a straight elastic pipe on linear axial springs k is
// pushed u0 along the pipe (ends.start.ux), the far end free 15 decay lengths away. Closed form
// of the semi-infinite pipe: u(x) = u0 exp(-beta x), beta = sqrt(k/(E A)), N(x) = -E A beta u0
// exp(-beta x), and the support pushes with E A beta u0. The mesh (exact bars, springs lumped at
// nodes) solves EA (u[n+1] - 2u[n] + u[n-1])/h^2 = k u[n] exactly: u[n] = u0 exp(-b_h x) with
// cosh(b_h h) = 1 + (beta h)^2/2, b_h = beta (1 - (beta h)^2/24), so u errs by at most
// u0 (beta h)^2/(24 e) (at beta x = 1) = 9.6e-6 u0, N at midpoints by the same fraction of
// E A beta u0, and the reaction E A u0 sinh(b_h h)/h by (beta h)^2/8 = 7.8e-5 relatively (beta h
// = 0.025). The far free end adds exp(-beta L) = 3e-7. The value follows the ground factor:
// every increment of the 5-step stage holds u(0) = lambda u0.
TEST(PipelineEndMovementVerify, PrescribedAxialEndDisplacementDecaysExponentially) {
  const double k = 5e6, u0 = 0.05;
  PipelineSetup s = thermal_case(300.0, 600, linear(k));
  s.fixed_start = {true, false, false, true, false, false};
  s.prescribed_start = {u0, 0, 0, 0, 0, 0};
  s.stages = {LoadStage{"push", 0.0, 0.0, 1.0, 5}};
  PipelineAnalysis a(s);
  a.run();
  ASSERT_EQ(a.history().size(), 5u);
  for (std::size_t i = 0; i < 5; ++i)
    EXPECT_NEAR(a.history()[i].ux_start, u0 * (i + 1) / 5.0, 1e-12) << "increment " << i + 1;
  if (a.rank() != 0) return;  // fields are gathered on rank 0
  const PipeProperties pipe;
  const double EA = pipe.E * pipe.area(), beta = std::sqrt(k / EA), F0 = EA * beta * u0;
  const Profile& p = a.profile();
  double err_u = 0.0, err_N = 0.0;
  for (std::size_t i = 0; i < p.x.size(); ++i)
    err_u = std::max(err_u, std::abs(p.u[i].ux - u0 * std::exp(-beta * p.x[i])));
  for (std::size_t e = 0; e < p.x_element.size(); ++e)
    err_N = std::max(err_N, std::abs(p.N_element[e] + F0 * std::exp(-beta * p.x_element[e])));
  RecordProperty("err_u_over_u0", g(err_u / u0));
  RecordProperty("err_N_over_F0", g(err_N / F0));
  RecordProperty("reaction_computed_N", g(p.reaction_start[0]));
  RecordProperty("reaction_exact_N", g(F0));
  EXPECT_LT(err_u, 2e-5 * u0);
  EXPECT_LT(err_N, 2e-5 * F0);
  EXPECT_NEAR(p.reaction_start[0], F0, 2e-4 * F0);
  // Torsion held, nothing else: no other reaction; the free end takes none.
  EXPECT_NEAR(p.reaction_start[3], 0.0, 1e-9 * F0);
  for (int c = 0; c < 6; ++c) EXPECT_EQ(p.reaction_end[c], 0.0);
}

// The same pull on a held end with the far end anchored and no soil: a bar of length L pulled
// u0 carries N = E A u0 / L, both supports react with it (tension: the start support pulls
// -x, the anchor +x); exact for the bar element whatever the mesh.
TEST(PipelineEndMovementVerify, BarBetweenAMovedEndAndAnAnchorCarriesEAu0OverL) {
  const double L = 50.0, u0 = -0.02;
  PipelineSetup s;
  s.length = L;
  s.elements = 10;
  s.lateral = linear(1e6);
  s.vertical = linear(1e6);
  s.fixed_start = {true, false, false, true, false, false};
  s.prescribed_start = {u0, 0, 0, 0, 0, 0};
  s.fixed_end.fill(true);
  s.stages = {LoadStage{"pull", 0.0, 0.0, 0.5, 1}, LoadStage{"pull", 0.0, 0.0, 1.0, 1}};
  PipelineAnalysis a(s);
  a.run();
  if (a.rank() != 0) return;  // fields are gathered on rank 0
  const PipeProperties pipe;
  const double N = -pipe.E * pipe.area() * u0 / L;  // tension (u0 < 0 pulls the start back)
  const Profile& p = a.profile();
  for (double n : p.N_element) EXPECT_NEAR(n, N, 1e-9 * N);
  EXPECT_NEAR(p.reaction_start[0], -N, 1e-9 * N);
  EXPECT_NEAR(p.reaction_end[0], N, 1e-9 * N);
  EXPECT_NEAR(p.u[5].ux, 0.5 * u0, 1e-12);
}

}  // namespace
