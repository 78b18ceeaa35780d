// Unit tests of the CNS interface model's contract: state layout, status codes, behaviour signs.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "interface/cns_interface_model.hpp"
#include "interface/material_point_state.hpp"
#include "interface/pendular_bridges.hpp"

namespace {

using namespace aspi::interface;

TEST(CnsInterfaceModel, NamesEveryInternalVariable) {
  const CnsInterfaceModel model(CnsInterfaceParameters{});
  const ModelInfo& info = model.info();
  EXPECT_EQ(info.internal_names.size(), static_cast<std::size_t>(kCount));
  EXPECT_EQ(info.index_of("void_ratio"), kVoidRatio);
  EXPECT_EQ(info.index_of("back_stress"), kBackStress);
  EXPECT_EQ(info.index_of("band_memory"), kBandMemory);
  EXPECT_EQ(info.index_of("no_such_variable"), -1);
  EXPECT_EQ(info.internal_units.size(), info.internal_names.size());
}

TEST(CnsInterfaceModel, InitialStateCarriesPlacementVoidRatio) {
  CnsInterfaceParameters p;
  p.e_0 = 0.6;
  const CnsInterfaceModel model(p);
  const PointState s = model.initial_state(20e3, {});
  EXPECT_DOUBLE_EQ(s.forces[1], 20e3);
  EXPECT_DOUBLE_EQ(s.forces[0], 0.0);
  EXPECT_DOUBLE_EQ(s.internal[kVoidRatio], 0.6);
}

TEST(CnsInterfaceModel, RejectsParametersOutOfRange) {
  CnsInterfaceParameters p;
  p.M_c = -0.1;
  EXPECT_THROW(CnsInterfaceModel{p}, std::invalid_argument);
  p = CnsInterfaceParameters{};
  p.e_min = p.e_0 + 0.1;
  EXPECT_THROW(CnsInterfaceModel{p}, std::invalid_argument);
}

TEST(CnsInterfaceModel, LargeOpeningNeverThrowsNorReachesTension) {
  const CnsInterfaceModel model(CnsInterfaceParameters{});
  for (double dv : {1e-4, 1e-3, 1e-2}) {
    StepData data;
    data.s0 = model.initial_state(10e3, {});
    data.s1 = data.s0;
    data.s1.gradients = {1e-4, dv};  // opens far beyond the elastic range
    const IntegrationStatus status = model.integrate(data);
    if (status == IntegrationStatus::failed) {
      EXPECT_FALSE(data.message.empty());
    } else {
      EXPECT_GT(data.s1.forces[1], 0.0);  // stiffness vanishes with stress: no tension
      EXPECT_TRUE(std::isfinite(data.s1.forces[0]));
    }
  }
}

TEST(MaterialPointState, RevertRestoresCommittedState) {
  const CnsInterfaceModel model(CnsInterfaceParameters{});
  MaterialPointState point(model, 30e3, {});
  ASSERT_EQ(point.trial(1e-5, 0.0), IntegrationStatus::reliable);
  point.update();
  const PointState committed = point.committed();
  ASSERT_EQ(point.trial(5e-5, 0.0), IntegrationStatus::reliable);
  EXPECT_NE(point.trial_state().forces[0], committed.forces[0]);
  point.revert();
  EXPECT_EQ(point.trial_state().forces[0], committed.forces[0]);
  EXPECT_EQ(point.committed().gradients[0], 1e-5);
}

TEST(CnsInterfaceModel, ShearStressFollowsSlipDirection) {
  const CnsInterfaceModel model(CnsInterfaceParameters{});
  MaterialPointState point(model, 30e3, {});
  ASSERT_EQ(point.trial(-2e-5, 0.0), IntegrationStatus::reliable);
  EXPECT_LT(point.trial_state().forces[0], 0.0);
  ASSERT_EQ(point.trial(2e-5, 0.0), IntegrationStatus::reliable);
  EXPECT_GT(point.trial_state().forces[0], 0.0);
}

TEST(CnsInterfaceModel, PureNormalCompressionIsElastic) {
  const CnsInterfaceModel model(CnsInterfaceParameters{});
  StepData data;
  data.s0 = model.initial_state(30e3, {});
  data.s1 = data.s0;
  data.s1.gradients = {0.0, -1e-6};
  ASSERT_EQ(model.integrate(data), IntegrationStatus::reliable);
  EXPECT_GT(data.s1.forces[1], 30e3);
  EXPECT_DOUBLE_EQ(data.s1.internal[kPlasticSlip], 0.0);
  EXPECT_DOUBLE_EQ(data.s1.internal[kVoidRatio], data.s0.internal[kVoidRatio]);
}

TEST(CnsInterfaceModel, SuctionAddsBishopStress) {
  CnsInterfaceParameters p;
  p.kappa_int = 2.5;
  p.swrc = {0.1554e-3, 1.1415, 0.124};
  const CnsInterfaceModel model(p);
  const CnsStepConstants dry = model.constants_at({0.0});
  const CnsStepConstants wet = model.constants_at({70.2e3});
  EXPECT_DOUBLE_EQ(dry.bishop_shift, 0.0);
  const double S_r = p.swrc.degree_of_saturation(70.2e3);
  EXPECT_NEAR(wet.bishop_shift, std::pow(S_r, 2.5) * 70.2e3, 1e-9);
  EXPECT_GT(wet.bishop_shift, 0.0);
}

// The pendular bridges' constants are the closed forms CnsInterfaceParameters documents, and
// vanish where S_r = 1 (dry, s = 0): there the step constants are bitwise the plain model's.
TEST(CnsInterfaceModel, PendularBridgeConstants) {
  CnsInterfaceParameters p = test::with_pendular_bridges({});
  p.c_int = 1e3;
  const CnsInterfaceModel model(p);
  const CnsStepConstants dry = model.constants_at({0.0});
  EXPECT_EQ(dry.h, p.h);
  EXPECT_EQ(dry.t_s, p.t_s);
  EXPECT_EQ(dry.attraction, p.c_int / p.M_c);
  const double s = 500e3;
  const double S_r = p.swrc.degree_of_saturation(s);
  ASSERT_LT(S_r, 1e-2);  // pendular
  const CnsStepConstants wet = model.constants_at({s});
  EXPECT_NEAR(wet.attraction * p.M_c, p.c_int + p.c_s * (1.0 - S_r), 1e-9);
  const double t_s = p.t_s / std::pow(S_r, p.t_b);
  EXPECT_NEAR(wet.t_s, t_s, 1e-12 * t_s);
  EXPECT_GT(wet.t_s, 1.4 * p.t_s);  // S_r^-0.08 at S_r ~ 1e-3
  EXPECT_NEAR(wet.h * wet.t_s, p.h * p.t_s * (1.0 + p.h_b * (1.0 - S_r)), 1e-9 * p.h * p.t_s);
  // A model without them keeps h and t_s at any suction.
  CnsInterfaceParameters plain = p;
  plain.c_s = plain.h_b = plain.t_b = 0.0;
  const CnsStepConstants q = CnsInterfaceModel(plain).constants_at({s});
  EXPECT_EQ(q.h, p.h);
  EXPECT_EQ(q.t_s, p.t_s);
  EXPECT_EQ(q.attraction, p.c_int / p.M_c);
}

}  // namespace
