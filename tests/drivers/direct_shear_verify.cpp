// Verify: the implicit integrator in the direct-shear driver against the CVODE reference path.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "cases/model_file.hpp"
#include "drivers/direct_shear.hpp"
#include "interface/cns_interface_model.hpp"
#include "interface/cvode_reference.hpp"
#include "interface/pendular_bridges.hpp"

namespace {

using namespace aspi;

/// The calibrated dense Fujian sand on the rough pipe (models/interfaces/fujian_sand_rough.yaml).
interface::CnsInterfaceParameters dense_rough_sand() {
  static const interface::CnsInterfaceParameters p =
      cases::read_interface_model(
          io::InputNode::load_file(std::string(ASPI_SOURCE_DIR) +
                                   "/models/interfaces/fujian_sand_rough.yaml"))
          .parameters;
  return p;
}

/// Largest deviation of the implicit path from the reference, relative to the peak magnitude of
/// each stress, sampled at the reference points (the implicit run hits them exactly).
/// Returns the implicit history so callers can check which mechanisms the path exercised.
std::vector<drivers::ShearRecord> compare(const interface::NormalCondition& normal,
                                          const drivers::ShearProtocol& protocol, double sigma_n0,
                                          double tol, double du = 0.5e-6) {
  const interface::CnsInterfaceModel model(dense_rough_sand());
  drivers::DirectShearSetup setup;
  setup.sigma_n0 = sigma_n0;
  setup.normal = normal;
  setup.protocol = protocol;
  setup.du = du;
  const auto implicit = drivers::run_direct_shear(model, setup);
  const double sample = 0.1e-3;
  const auto reference = interface::integrate_reference_path(
      model, sigma_n0, {}, normal, protocol.turning_points(), sample, 1e-10);
  double tau_max = 0.0, sigma_max = 0.0;
  for (const auto& r : reference) {
    tau_max = std::max(tau_max, std::abs(r.tau));
    sigma_max = std::max(sigma_max, std::abs(r.sigma_n));
  }
  // Walk the implicit history in travelled-slip order, matching each reference sample.
  std::size_t j = 0;
  double worst_tau = 0.0, worst_sigma = 0.0;
  double travelled_ref = 0.0;
  double travelled_imp = 0.0;
  for (std::size_t i = 1; i < reference.size(); ++i) {
    travelled_ref += std::abs(reference[i].u - reference[i - 1].u);
    while (j + 1 < implicit.size() && travelled_imp < travelled_ref - 1e-9) {
      travelled_imp += std::abs(implicit[j + 1].u - implicit[j].u);
      ++j;
    }
    EXPECT_NEAR(implicit[j].u, reference[i].u, 1e-9);
    worst_tau = std::max(worst_tau, std::abs(implicit[j].tau - reference[i].tau) / tau_max);
    worst_sigma =
        std::max(worst_sigma, std::abs(implicit[j].sigma_n - reference[i].sigma_n) / sigma_max);
  }
  EXPECT_LT(worst_tau, tol);
  EXPECT_LT(worst_sigma, tol);
  std::printf("worst relative deviation: tau %.2e sigma %.2e\n", worst_tau, worst_sigma);
  return implicit;
}

TEST(DirectShearVersusCvode, MonotonicCnl) {
  drivers::ShearProtocol protocol;
  protocol.monotonic_displacement = 6e-3;
  compare(interface::NormalCondition::cnl(), protocol, 34e3, 1e-3);
}

TEST(DirectShearVersusCvode, MonotonicCns) {
  drivers::ShearProtocol protocol;
  protocol.monotonic_displacement = 6e-3;
  compare(interface::NormalCondition::cns(3e7), protocol, 23e3, 1e-3);
}

TEST(DirectShearVersusCvode, TenCyclesCns) {
  drivers::ShearProtocol protocol;
  protocol.amplitude = 1e-3;
  protocol.cycles = 10;
  compare(interface::NormalCondition::cns(3e7), protocol, 23e3, 1e-3);
}

TEST(DirectShearVersusCvode, TenLargeCyclesCnsBuildBandMemory) {
  drivers::ShearProtocol protocol;
  protocol.amplitude = 5e-3;
  protocol.cycles = 10;
  const auto history = compare(interface::NormalCondition::cns(3e7), protocol, 23e3, 1e-3);
  // The path must have formed a band and built the cyclic memory, or it checks less than it says.
  EXPECT_GT(history.back().internal[interface::kBandMemory], 0.5);
}

// The largest step the element tests allow (0.1 mm, 200 times the steps above) stays close to
// the reference through cycles that build the band memory: the back-stress relaxes exactly and
// the reversal contraction follows its integral over the step, so the fast fabric terms do not
// need short steps (with end-of-step rates this deviation was 5.1 % in tau, 5.3 % in sigma_n).
TEST(DirectShearVersusCvode, LongStepsThroughLargeCycles) {
  drivers::ShearProtocol protocol;
  protocol.amplitude = 5e-3;
  protocol.cycles = 10;
  compare(interface::NormalCondition::cns(3e7), protocol, 23e3, 3.5e-2, 0.1e-3);
}

// The pendular bridges' constants are what CnsInterfaceParameters says they are: a model with
// c_s, h_b and t_b at suction s shears as the plain model whose cohesion, h_hat and band
// thickness are the closed forms at S_r(s), c_int + c_s (1 - S_r), h_hat (1 + h_b (1 - S_r)) and
// t_s S_r^(-t_b); and a dry test (s = 0, S_r = 1) does not see them at all.
TEST(DirectShearPendularBridges, AreTheDocumentedConstantsAtTheSuction) {
  const interface::CnsInterfaceParameters bridged =
      interface::test::with_pendular_bridges(dense_rough_sand());
  const double s = 200e3;
  const double S_r = bridged.swrc.degree_of_saturation(s);
  interface::CnsInterfaceParameters plain = bridged;
  plain.c_s = plain.h_b = plain.t_b = 0.0;
  plain.c_int = bridged.c_int + bridged.c_s * (1.0 - S_r);
  plain.t_s = bridged.t_s * std::pow(S_r, -bridged.t_b);
  plain.h = bridged.h * bridged.t_s * (1.0 + bridged.h_b * (1.0 - S_r)) / plain.t_s;
  drivers::DirectShearSetup setup;
  setup.protocol.monotonic_displacement = 4e-3;
  setup.external.suction = s;
  const auto a = drivers::run_direct_shear(interface::CnsInterfaceModel(bridged), setup);
  const auto b = drivers::run_direct_shear(interface::CnsInterfaceModel(plain), setup);
  ASSERT_EQ(a.size(), b.size());
  double tau_peak = 0.0, worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    tau_peak = std::max(tau_peak, a[i].tau);
    worst = std::max({worst, std::abs(a[i].tau - b[i].tau), std::abs(a[i].v - b[i].v) * 1e7});
  }
  EXPECT_LT(worst, 1e-9 * tau_peak);
  // The bridges changed the curve: more than 10 % stronger than without them.
  interface::CnsInterfaceParameters none = bridged;
  none.c_s = none.h_b = none.t_b = 0.0;
  const auto c = drivers::run_direct_shear(interface::CnsInterfaceModel(none), setup);
  EXPECT_GT(tau_peak, 1.1 * std::max_element(c.begin(), c.end(), [](auto& x, auto& y) {
                              return x.tau < y.tau;
                            })->tau);
  setup.external.suction = 0.0;
  const auto dry_bridged = drivers::run_direct_shear(interface::CnsInterfaceModel(bridged), setup);
  const auto dry_none = drivers::run_direct_shear(interface::CnsInterfaceModel(none), setup);
  ASSERT_EQ(dry_bridged.size(), dry_none.size());
  for (std::size_t i = 0; i < dry_none.size(); ++i) EXPECT_EQ(dry_bridged[i].tau, dry_none[i].tau);
}

}  // namespace
