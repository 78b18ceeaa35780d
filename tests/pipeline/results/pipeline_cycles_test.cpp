// Unit tests of pipeline/results/pipeline_cycles.hpp: per-cycle envelopes, walking and the
// shakedown or ratcheting verdict, with synthetic heat-cool cycles.
#include "pipeline/results/pipeline_cycles.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "pipeline/results/pipeline_synthetic.hpp"

namespace aspi::pipeline::results {
namespace {

using testing::profile;
using testing::record;

/// Feeds a pressurise stage (cycle 0) and `n` cycles of a heat and a cool stage (two steps
/// each); the end node's axial displacement at the end of cycle k is walk(k) (m).
template <class Walk>
PipelineCycles run_cycles(int n, Walk walk) {
  PipelineCycles c{pipeline::PipeProperties{}};
  int step = 0;
  c.add({++step, 0, 0}, record(0, 1, 1.0), profile(5, 0.0, 0.0, 0.0, 0.5e-3));
  for (int k = 1; k <= n; ++k) {
    const int heat = 2 * k - 1, cool = 2 * k;
    c.add({++step, heat, k}, record(heat, 1, 0.5, k), profile(5, -2e-4, -1e5, 0.0, walk(k) + 1e-3));
    c.add({++step, heat, k}, record(heat, 2, 1.0, k),
          profile(5, -4e-4 * k, -2e5, 0.0, walk(k) + 2e-3));
    c.add({++step, cool, k}, record(cool, 1, 0.5, k), profile(5, 1e-4, 5e4, 0.0, walk(k) + 1e-3));
    c.add({++step, cool, k}, record(cool, 2, 1.0, k), profile(5, 2e-4, 1e5, 0.0, walk(k)));
  }
  c.finish();
  return c;
}

TEST(PipelineCycles, PeaksAndEndsOfEveryCycle) {
  const PipelineCycles c = run_cycles(3, [](int k) { return 1e-3 * k; });
  ASSERT_EQ(c.cycles().size(), 3u);
  const CycleEnvelope& second = c.cycles()[1];
  EXPECT_EQ(second.cycle, 2);
  EXPECT_EQ(second.first_step, 6);
  EXPECT_EQ(second.last_step, 9);
  EXPECT_DOUBLE_EQ(second.eps_min, -8e-4);
  EXPECT_DOUBLE_EQ(second.eps_max, 2e-4);
  EXPECT_DOUBLE_EQ(second.N_min, -4e5);  // the synthetic peak node doubles N
  EXPECT_DOUBLE_EQ(second.N_max, 2e5);
  EXPECT_DOUBLE_EQ(second.ux_end, 2e-3);
  EXPECT_DOUBLE_EQ(second.walk_end, 1e-3);
  EXPECT_DOUBLE_EQ(second.walk_start, 0.0);
  // Cycle 1 walks from the end of the pressurise stage (0.5 mm at the end node).
  EXPECT_DOUBLE_EQ(c.cycles()[0].walk_end, 0.5e-3);
}

TEST(PipelineCycles, SteadyWalkingRatchets) {
  const PipelineCycles c = run_cycles(4, [](int k) { return 1e-3 * k; });
  EXPECT_EQ(cyclic_response(c.cycles(), CyclicCriterion{}), "ratcheting");
  EXPECT_NEAR(c.cycles().back().du_max, 1e-3, 1e-15);
}

TEST(PipelineCycles, DecayingWalkingShakesDown) {
  // Walking 0.5 mm in cycle 1 (from the pressurised state), then 0.1, 0.01 and 0.001 mm: the
  // last is 0.2 % of the first and below the 0.01 mm floor.
  const PipelineCycles c =
      run_cycles(4, [](int k) { return 1e-3 * (1.0 - std::pow(0.1, k)) / 0.9; });
  EXPECT_EQ(cyclic_response(c.cycles(), CyclicCriterion{}), "shakedown");
  // With a zero floor and a 0.01 % ratio the same run counts as ratcheting.
  EXPECT_EQ(cyclic_response(c.cycles(), CyclicCriterion{1e-4, 0.0}), "ratcheting");
}

TEST(PipelineCycles, NoCyclesOrOneCycle) {
  EXPECT_EQ(cyclic_response(run_cycles(0, [](int) { return 0.0; }).cycles(), CyclicCriterion{}),
            "");
  EXPECT_EQ(cyclic_response(run_cycles(1, [](int) { return 1e-3; }).cycles(), CyclicCriterion{}),
            "undetermined");
}

TEST(PipelineCycles, StateRoundTripsMidCycle) {
  PipelineCycles c{pipeline::PipeProperties{}};
  c.add({1, 0, 1}, record(0, 1, 1.0, 1), profile(3, 1e-4, 1e5, 0.0, 1e-3));
  c.add({2, 1, 1}, record(1, 1, 0.5, 1), profile(3, 2e-4, 1e5, 0.0, 2e-3));
  PipelineCycles d{pipeline::PipeProperties{}};
  d.load(c.save());
  for (PipelineCycles* x : {&c, &d}) {
    x->add({3, 1, 1}, record(1, 2, 1.0, 1), profile(3, 0.0, 1e5, 0.0, 3e-3));
    x->finish();
  }
  ASSERT_EQ(d.cycles().size(), 1u);
  EXPECT_EQ(d.save(), c.save());
  EXPECT_DOUBLE_EQ(d.cycles()[0].ux_end, 3e-3);
  EXPECT_DOUBLE_EQ(d.cycles()[0].eps_max, 2e-4);
}

}  // namespace
}  // namespace aspi::pipeline::results
