// Unit tests of pipeline/results/pipeline_envelopes.hpp with synthetic records and profiles.
#include "pipeline/results/pipeline_envelopes.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "guidelines/csa_z662.hpp"
#include "pipeline/results/pipeline_synthetic.hpp"

namespace aspi::pipeline::results {
namespace {

using testing::profile;
using testing::record;

pipeline::PipeProperties pipe() { return pipeline::PipeProperties{}; }

TEST(PipelineEnvelopes, ExtremesKeepWhereAndWhen) {
  StrainLimits limits;
  limits.tensile = 0.02;
  PipelineEnvelopes e(pipe(), limits);
  e.add({1, 0, 0}, record(0, 1, 0.5), profile(5, 1e-4, 1e5, 0.0, 1e-3, 2, 2e-4));
  e.add({2, 0, 0}, record(0, 2, 1.0), profile(5, -3e-4, -2e5, 0.0, 2e-3, 3, 1e-4));
  e.add({3, 1, 0}, record(1, 1, 1.0), profile(5, 0.0, 1e3, -1e-3, 0.0));
  EXPECT_DOUBLE_EQ(e.tensile_strain.value, 3e-4);  // 1e-4 + 2e-4 at node 2, step 1
  EXPECT_DOUBLE_EQ(e.tensile_strain.x, 20.0);
  EXPECT_EQ(e.tensile_strain.at.step, 1);
  EXPECT_DOUBLE_EQ(e.compressive_strain.value, -4e-4);  // -3e-4 - 1e-4 at node 3, step 2
  EXPECT_DOUBLE_EQ(e.compressive_strain.x, 30.0);
  EXPECT_EQ(e.compressive_strain.at.step, 2);
  EXPECT_DOUBLE_EQ(e.N_max.value, 2e5);
  EXPECT_DOUBLE_EQ(e.N_min.value, -4e5);
  EXPECT_DOUBLE_EQ(e.sigma_vm.value, 150e6);
  EXPECT_DOUBLE_EQ(e.eps_bending.value, 2e-4);
  EXPECT_DOUBLE_EQ(e.end_ux.value, 2e-3);
  EXPECT_EQ(e.end_ux.at.step, 2);
  EXPECT_DOUBLE_EQ(e.start_ux.value, -1e-3);
  EXPECT_EQ(e.start_ux.at.stage, 1);
  EXPECT_DOUBLE_EQ(e.tensile_utilisation.value, 3e-4 / 0.02);
  // Per node: node 3 saw -4e-4 and 1e-4 (step 1 has no bending there).
  EXPECT_DOUBLE_EQ(e.eps_min_node[3], -4e-4);
  EXPECT_DOUBLE_EQ(e.eps_max_node[3], 1e-4);
  EXPECT_DOUBLE_EQ(e.N_min_node[0], -2e5);
}

TEST(PipelineEnvelopes, StrainsAreMechanicalAndCompressionUsesCsaAtTheStepPressure) {
  const pipeline::PipeProperties pp = pipe();
  PipelineEnvelopes e(pp, StrainLimits{});
  // A fully restrained pipe heated by 50 K at 10 MPa: total strain 0, free strain eps0.
  const pipeline::StepRecord r = record(0, 1, 1.0, 0, 50.0, 10e6);
  const double eps0 = pp.free_strain(50.0, 10e6);
  e.add({1, 0, 0}, r, profile(3, 0.0, -1e6, 0.0, 0.0));
  EXPECT_DOUBLE_EQ(e.compressive_strain.value, -eps0);
  const double limit = guidelines::csa_z662_compressive_strain_limit(pp.t, pp.D, 10e6, pp.E);
  EXPECT_DOUBLE_EQ(e.compressive_limit_used, limit);
  EXPECT_DOUBLE_EQ(e.compressive_utilisation.value, eps0 / limit);
  EXPECT_FALSE(e.tensile_utilisation.set);  // no tensile limit given
  // A fixed compressive limit replaces CSA.
  StrainLimits fixed;
  fixed.compressive = 0.001;
  PipelineEnvelopes f(pp, fixed);
  f.add({1, 0, 0}, r, profile(3, 0.0, -1e6, 0.0, 0.0));
  EXPECT_DOUBLE_EQ(f.compressive_utilisation.value, eps0 / 0.001);
}

TEST(PipelineEnvelopes, EmptyProfileOfOtherRanksIsIgnoredAndStateRoundTrips) {
  PipelineEnvelopes e(pipe(), StrainLimits{});
  e.add({1, 0, 0}, record(0, 1, 1.0), pipeline::Profile{});
  EXPECT_FALSE(e.N_max.set);
  e.add({2, 0, 0}, record(0, 2, 1.0), profile(4, 1e-4, 1e5, 0.0, 1e-3, 1, 1e-4));
  PipelineEnvelopes g(pipe(), StrainLimits{});
  g.load(e.save());
  EXPECT_EQ(g.save(), e.save());
  EXPECT_DOUBLE_EQ(g.tensile_strain.value, 2e-4);
  EXPECT_EQ(g.tensile_strain.at.step, 2);
}

}  // namespace
}  // namespace aspi::pipeline::results
