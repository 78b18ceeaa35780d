// Unit tests of the ground movement patterns: each shape, sums of patterns, tables, validation.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "pipeline/ground_movement.hpp"

namespace {

using aspi::pipeline::GroundMovement;
using aspi::pipeline::GroundPattern;
using Kind = GroundPattern::Kind;

GroundPattern zone(Kind kind, int component, double x0, double x1, double delta) {
  GroundPattern p;
  p.kind = kind;
  p.component = component;
  p.x_start = x0;
  p.x_end = x1;
  p.delta = delta;
  return p;
}

TEST(GroundPattern, LongitudinalRampRisesLinearlyAndDropsAtTheToe) {
  const GroundPattern r = zone(Kind::ramp, 0, 100.0, 300.0, 0.4);
  EXPECT_DOUBLE_EQ(r.at(50.0, 1.0)[0], 0.0);
  EXPECT_DOUBLE_EQ(r.at(100.0, 1.0)[0], 0.0);
  EXPECT_DOUBLE_EQ(r.at(150.0, 1.0)[0], 0.1);
  EXPECT_DOUBLE_EQ(r.at(250.0, 0.5)[0], 0.15);  // linear in the ground factor
  EXPECT_DOUBLE_EQ(r.at(300.0, 1.0)[0], 0.2);   // half the jump at the toe node
  EXPECT_DOUBLE_EQ(r.at(301.0, 1.0)[0], 0.0);
  EXPECT_DOUBLE_EQ(r.at(150.0, 1.0)[1], 0.0);
}

TEST(GroundPattern, OneMinusCosineAndHalfSineOverTheZone) {
  const GroundPattern c = zone(Kind::cosine, 0, 100.0, 300.0, 0.4);
  EXPECT_DOUBLE_EQ(c.at(100.0, 1.0)[0], 0.0);
  EXPECT_NEAR(c.at(150.0, 1.0)[0], 0.2 * (1.0 - std::cos(M_PI / 2)), 1e-15);
  EXPECT_NEAR(c.at(200.0, 1.0)[0], 0.4, 1e-15);
  EXPECT_NEAR(c.at(300.0 - 1e-6, 1.0)[0], 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(c.at(350.0, 1.0)[0], 0.0);
  const GroundPattern h = zone(Kind::half_sine, 1, 100.0, 300.0, 0.4);
  EXPECT_NEAR(h.at(150.0, 1.0)[1], 0.4 * std::sin(M_PI / 4), 1e-15);
  EXPECT_NEAR(h.at(200.0, 2.0)[1], 0.8, 1e-15);
  EXPECT_DOUBLE_EQ(h.at(200.0, 1.0)[0], 0.0);
}

TEST(GroundPattern, TransverseBlockAndStep) {
  const GroundPattern b = zone(Kind::block, 2, 40.0, 60.0, -0.3);  // a subsidence trough
  EXPECT_DOUBLE_EQ(b.at(50.0, 1.0)[2], -0.3);
  EXPECT_DOUBLE_EQ(b.at(40.0, 1.0)[2], -0.15);
  EXPECT_DOUBLE_EQ(b.at(70.0, 1.0)[2], 0.0);
  const GroundPattern s = zone(Kind::step, 1, 50.0, 0.0, 0.4);
  EXPECT_DOUBLE_EQ(s.at(10.0, 1.0)[1], -0.2);
  EXPECT_DOUBLE_EQ(s.at(50.0, 1.0)[1], 0.0);
  EXPECT_DOUBLE_EQ(s.at(90.0, 1.0)[1], 0.2);
}

TEST(GroundPattern, FaultOffsetSplitsIntoAxialLateralAndVertical) {
  GroundPattern f;
  f.kind = Kind::fault;
  f.x_start = 500.0;
  f.width = 10.0;
  f.delta = 2.0;
  f.angle = 60.0 * M_PI / 180.0;
  f.vertical = -0.5;
  const auto far = f.at(700.0, 1.0);
  EXPECT_NEAR(far[0], 2.0 * std::cos(f.angle), 1e-15);  // 1.0: tension across the fault
  EXPECT_NEAR(far[1], 2.0 * std::sin(f.angle), 1e-15);
  EXPECT_NEAR(far[2], -0.5, 1e-15);
  const auto near = f.at(300.0, 1.0);
  EXPECT_DOUBLE_EQ(near[0], 0.0);
  EXPECT_DOUBLE_EQ(near[1], 0.0);
  const auto mid = f.at(500.0, 0.5);  // half way across the fault zone, half the ground factor
  EXPECT_NEAR(mid[0], 0.25 * 2.0 * std::cos(f.angle), 1e-15);
  EXPECT_NEAR(f.at(497.5, 1.0)[1], 0.25 * 2.0 * std::sin(f.angle), 1e-15);
}

TEST(GroundPattern, TableInterpolatesBilinearlyInChainageAndLoadFactor) {
  GroundPattern t;
  t.kind = Kind::table;
  t.component = 1;
  t.table_x = {0.0, 100.0, 200.0};
  t.table_factor = {0.0, 1.0, 2.0};
  t.values = {0.0, 0.0, 0.0,   // factor 0
              0.0, 0.1, 0.0,   // factor 1
              0.0, 0.5, 0.1};  // factor 2: not proportional
  EXPECT_NEAR(t.at(50.0, 1.0)[1], 0.05, 1e-15);
  EXPECT_NEAR(t.at(100.0, 1.5)[1], 0.3, 1e-15);
  EXPECT_NEAR(t.at(150.0, 1.5)[1], 0.5 * (0.3 + 0.05), 1e-15);
  EXPECT_NEAR(t.at(150.0, 3.0)[1], 0.3, 1e-15);  // beyond the factor axis: the last row holds
  EXPECT_DOUBLE_EQ(t.at(150.0, 1.5)[0], 0.0);
  EXPECT_NO_THROW(t.validate(200.0));
  EXPECT_THROW(t.validate(150.0), std::invalid_argument);  // chainages beyond the pipe
  t.values.pop_back();
  EXPECT_THROW(t.validate(200.0), std::invalid_argument);
}

TEST(GroundMovement, PatternsAreSummed) {
  GroundMovement g;
  EXPECT_TRUE(g.empty());
  g.add(zone(Kind::block, 0, 100.0, 200.0, 0.3));
  g.add(zone(Kind::cosine, 1, 150.0, 250.0, 0.2));
  const auto d = g.at(175.0, 2.0);
  EXPECT_DOUBLE_EQ(d[0], 0.6);
  EXPECT_NEAR(d[1], 2.0 * 0.1 * (1.0 - std::cos(M_PI / 2)), 1e-15);
  EXPECT_DOUBLE_EQ(g.at(175.0)[0], 0.3);  // at(x) is ground factor 1
  EXPECT_EQ(g.patterns().size(), 2u);
}

TEST(GroundMovement, ValidationNamesThePattern) {
  GroundMovement g;
  g.add(zone(Kind::block, 0, 100.0, 200.0, 0.3));
  EXPECT_NO_THROW(g.validate(500.0));
  g.add(zone(Kind::ramp, 0, 300.0, 300.0, 0.3));  // zero width
  try {
    g.validate(500.0);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("pattern 2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(GroundMovement(Kind::block, 0, 400.0, 600.0, 0.1).validate(500.0),
               std::invalid_argument);  // beyond the pipe
  EXPECT_THROW(GroundMovement(Kind::step, 3, 100.0, 0.0, 0.1).validate(500.0),
               std::invalid_argument);  // no such component
  EXPECT_THROW(GroundMovement(Kind::step, 1, 500.0, 0.0, 0.1).validate(500.0),
               std::invalid_argument);  // step at the end
  GroundPattern f;
  f.kind = Kind::fault;
  f.x_start = 5.0;
  f.width = 20.0;
  f.delta = 1.0;
  EXPECT_THROW(f.validate(500.0), std::invalid_argument);  // fault zone past the start
  f.width = 0.0;
  EXPECT_THROW(f.validate(500.0), std::invalid_argument);
}

}  // namespace
