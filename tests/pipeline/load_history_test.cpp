// Unit tests of the temperature and pressure histories: tables, generated cycles, cycle numbers.
#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "pipeline/load_history.hpp"

namespace {

using namespace aspi::pipeline;

TEST(LoadHistory, GeneratedCyclesRampBetweenTheTwoStates) {
  ThermalCycles c;
  c.count = 3;
  c.dT_low = 0.0;
  c.dT_high = 70.0;
  c.pressure_low = 0.0;
  c.pressure_high = 10e6;
  c.steps_heat = 8;
  c.steps_cool = 4;
  const std::vector<LoadStage> s = cycle_stages(c);
  ASSERT_EQ(s.size(), 6u);  // start is the shut-down state: no initial stage
  for (int k = 0; k < 3; ++k) {
    const LoadStage& heat = s[2 * k];
    const LoadStage& cool = s[2 * k + 1];
    EXPECT_EQ(heat.name, "heat " + std::to_string(k + 1));
    EXPECT_EQ(heat.cycle, k + 1);
    EXPECT_EQ(cool.cycle, k + 1);
    EXPECT_DOUBLE_EQ(heat.dT, 70.0);
    EXPECT_DOUBLE_EQ(heat.pressure, 10e6);
    EXPECT_EQ(heat.steps, 8);
    EXPECT_DOUBLE_EQ(cool.dT, 0.0);
    EXPECT_DOUBLE_EQ(cool.pressure, 0.0);
    EXPECT_EQ(cool.steps, 4);
  }
}

TEST(LoadHistory, CyclesFromAnotherStateStartWithAStageToShutDownAndCanHold) {
  ThermalCycles c;
  c.count = 2;
  c.dT_low = -10.0;
  c.dT_high = 50.0;
  c.pressure_low = c.pressure_high = 8e6;
  c.steps_hold = 1;
  LoadStage start;
  start.pressure = 8e6;
  start.ground_factor = 0.5;
  const std::vector<LoadStage> s = cycle_stages(c, start);
  ASSERT_EQ(s.size(), 7u);
  EXPECT_EQ(s[0].cycle, 0);
  EXPECT_DOUBLE_EQ(s[0].dT, -10.0);
  EXPECT_EQ(s[2].name, "hold 1");
  EXPECT_DOUBLE_EQ(s[2].dT, 50.0);
  for (const LoadStage& st : s) {
    EXPECT_DOUBLE_EQ(st.ground_factor, 0.5);  // carried over
    EXPECT_DOUBLE_EQ(st.pressure, 8e6);
  }
  EXPECT_EQ(s.back().cycle, 2);
}

TEST(LoadHistory, ThousandsOfCyclesAreSmallAndQuick) {
  ThermalCycles c;
  c.count = 10000;
  c.dT_high = 60.0;
  const std::vector<LoadStage> s = cycle_stages(c);
  ASSERT_EQ(s.size(), 20000u);
  EXPECT_EQ(s.back().cycle, 10000);
  EXPECT_EQ(s.back().name, "cool 10000");
  EXPECT_LE(sizeof(LoadStage), 64u);  // names of under 16 characters need no heap
}

TEST(LoadHistory, BadCyclesAreRejected) {
  ThermalCycles c;
  c.dT_high = 0.0;  // not above dT_low
  EXPECT_THROW(cycle_stages(c), std::invalid_argument);
  c.dT_high = 50.0;
  c.count = 0;
  EXPECT_THROW(cycle_stages(c), std::invalid_argument);
  c.count = 1;
  c.steps_heat = 0;
  EXPECT_THROW(cycle_stages(c), std::invalid_argument);
}

TEST(LoadHistory, TableRowsBecomeStagesAndCyclesAreNumbered) {
  const std::vector<LoadHistoryRow> rows = {
      {"0 h", 0.0, 0.0},    // the start: skipped
      {"1 h", 0.0, 10e6},   // pressurise: before any heating, cycle 0
      {"2 h", 40.0, 10e6},  // heat: cycle 1
      {"3 h", 60.0, 10e6},  // still heating: cycle 1
      {"4 h", 60.0, 10e6},  // hold: skipped
      {"5 h", 0.0, 10e6},   // cool: cycle 1
      {"6 h", 55.0, 10e6},  // heat again: cycle 2
      {"7 h", 0.0, 0.0},    // shut down: cycle 2
  };
  const std::vector<LoadStage> s = table_stages(rows, 3);
  ASSERT_EQ(s.size(), 6u);
  const int cycles[] = {0, 1, 1, 1, 2, 2};
  for (std::size_t i = 0; i < s.size(); ++i) {
    EXPECT_EQ(s[i].cycle, cycles[i]) << s[i].name;
    EXPECT_EQ(s[i].steps, 3);
  }
  EXPECT_EQ(s[0].name, "1 h");
  EXPECT_DOUBLE_EQ(s[3].dT, 0.0);
  EXPECT_DOUBLE_EQ(s[5].pressure, 0.0);
  EXPECT_THROW(table_stages({{"bad", 10.0, -1.0}}, 3), std::invalid_argument);
  EXPECT_THROW(table_stages(rows, 0), std::invalid_argument);
}

}  // namespace
