// Verify: the consistent tangent of the CNS interface model against central finite differences.
#include <gtest/gtest.h>

#include <cmath>

#include "interface/cns_interface_model.hpp"
#include "interface/material_point_state.hpp"
#include "interface/pendular_bridges.hpp"

namespace {

using namespace aspi::interface;

CnsInterfaceParameters rough_sand() {
  CnsInterfaceParameters p;
  p.M_c = std::tan(33.5 * M_PI / 180.0);
  p.n_b = 2.0;
  p.n_e = 1.0;
  p.h = 400.0;
  p.t_s = 6e-3;
  p.c_zeta = 20000.0;
  p.de_zeta = 0.17;
  p.psi_formed = 0.1;
  return p;
}

/// Drives a point along (u, v) steps and returns its committed state.
PointState drive(const CnsInterfaceModel& model, double sigma0, const ExternalState& ext,
                 const std::vector<std::pair<double, double>>& path) {
  MaterialPointState point(model, sigma0, ext);
  for (const auto& [u, v] : path) {
    EXPECT_EQ(point.trial(u, v), IntegrationStatus::reliable) << point.message();
    point.update();
  }
  return point.committed();
}

/// Compares the model's tangent for the step s0 -> (u1, v1) with central differences.
void check_tangent(const CnsInterfaceModel& model, const PointState& s0, const ExternalState& ext,
                   double du, double dv) {
  StepData data;
  data.s0 = s0;
  data.s1 = s0;
  data.external = ext;
  data.s1.gradients = {s0.gradients[0] + du, s0.gradients[1] + dv};
  ASSERT_EQ(model.integrate(data), IntegrationStatus::reliable) << data.message;
  const auto tangent = data.tangent;
  const double h = 1e-9;  // m: small against the step, large against round-off
  for (int j = 0; j < 2; ++j) {
    StepData plus = data, minus = data;
    plus.s1 = s0;
    minus.s1 = s0;
    plus.s1.gradients = data.s1.gradients;
    minus.s1.gradients = data.s1.gradients;
    plus.s1.gradients[j] += h;
    minus.s1.gradients[j] -= h;
    ASSERT_EQ(model.integrate(plus), IntegrationStatus::reliable);
    ASSERT_EQ(model.integrate(minus), IntegrationStatus::reliable);
    for (int i = 0; i < 2; ++i) {
      const double fd = (plus.s1.forces[i] - minus.s1.forces[i]) / (2.0 * h);
      const double an = tangent[2 * i + j];
      const double scale = std::max({std::abs(fd), std::abs(tangent[0]), std::abs(tangent[3])});
      EXPECT_NEAR(an, fd, 1e-5 * scale) << "d force " << i << " / d gradient " << j;
    }
  }
}

TEST(CnsTangentVersusFiniteDifferences, ElasticStart) {
  const CnsInterfaceModel model(rough_sand());
  const PointState s0 = model.initial_state(30e3, {});
  check_tangent(model, s0, {}, 2e-6, 0.0);
}

TEST(CnsTangentVersusFiniteDifferences, HardeningWithDilation) {
  const CnsInterfaceModel model(rough_sand());
  std::vector<std::pair<double, double>> path;
  for (int k = 1; k <= 200; ++k) path.push_back({k * 10e-6, k * 1e-6});
  const PointState s0 = drive(model, 30e3, {}, path);
  check_tangent(model, s0, {}, 10e-6, 2e-6);
}

TEST(CnsTangentVersusFiniteDifferences, SofteningPastPeak) {
  const CnsInterfaceModel model(rough_sand());
  std::vector<std::pair<double, double>> path;
  for (int k = 1; k <= 800; ++k) path.push_back({k * 10e-6, std::min(k, 400) * 1.2e-6});
  const PointState s0 = drive(model, 30e3, {}, path);
  check_tangent(model, s0, {}, 10e-6, 0.0);
}

TEST(CnsTangentVersusFiniteDifferences, AfterReversal) {
  const CnsInterfaceModel model(rough_sand());
  std::vector<std::pair<double, double>> path;
  for (int k = 1; k <= 400; ++k) path.push_back({k * 10e-6, k * 1e-6});
  for (int k = 1; k <= 50; ++k) path.push_back({4e-3 - k * 10e-6, 400e-6 - k * 0.5e-6});
  const PointState s0 = drive(model, 30e3, {}, path);
  check_tangent(model, s0, {}, -10e-6, -1e-6);
}

/// Shears a point at suction `ext` from sigma_n0 (Pa) through 1 mm of slip with 0.05 mm of opening
/// and checks the consistent tangent there.
void check_tangent_at_suction(const CnsInterfaceParameters& p, double sigma_n0,
                              const ExternalState& ext) {
  const CnsInterfaceModel model(p);
  std::vector<std::pair<double, double>> path;
  for (int k = 1; k <= 100; ++k) path.push_back({k * 10e-6, k * 0.5e-6});
  const PointState s0 = drive(model, sigma_n0, ext, path);
  check_tangent(model, s0, ext, 10e-6, 0.5e-6);
}

TEST(CnsTangentVersusFiniteDifferences, UnsaturatedWithCohesion) {
  CnsInterfaceParameters p = rough_sand();
  p.c_int = 7.7e3;
  p.kappa_int = 2.5;
  p.swrc = {0.1554e-3, 1.1415, 0.124};
  p.de_Gamma_s = 0.5;
  check_tangent_at_suction(p, 12e3, {50e3});
}

// The pendular bridges' suction-dependent constants (c_s, h_b, t_b) enter the rate equations, so
// the consistent tangent must follow them too: the DEM-calibrated pendular set at 500 kPa.
TEST(CnsTangentVersusFiniteDifferences, PendularBridges) {
  check_tangent_at_suction(test::with_pendular_bridges(rough_sand()), 34e3, {500e3});
}

}  // namespace
