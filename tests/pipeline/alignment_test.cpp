// Unit tests of the pipeline alignment: lengths, positions and tangents of legs, vertices, arcs.
#include <gtest/gtest.h>

#include <cmath>

#include "pipeline/alignment.hpp"

namespace {

using namespace aspi::pipeline;

double dist(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

TEST(Alignment, EmptyIsStraightAlongX) {
  const Alignment a;
  EXPECT_TRUE(a.empty());
  EXPECT_EQ(a.position(12.5), (std::array<double, 3>{12.5, 0, 0}));
  EXPECT_EQ(a.tangent(3.0), (std::array<double, 3>{1, 0, 0}));
}

TEST(Alignment, StraightLegAndSharpVertex) {
  const Alignment a({{0, 0, -1.2}, {30, 40, -1.2}, {30, 40, -21.2}});
  EXPECT_NEAR(a.length(), 50.0 + 20.0, 1e-12);
  const auto p = a.position(25.0);
  EXPECT_NEAR(p[0], 15.0, 1e-12);
  EXPECT_NEAR(p[1], 20.0, 1e-12);
  EXPECT_NEAR(p[2], -1.2, 1e-12);
  EXPECT_NEAR(dist(a.position(50.0), {30, 40, -1.2}), 0.0, 1e-12);
  EXPECT_NEAR(dist(a.position(60.0), {30, 40, -11.2}), 0.0, 1e-12);
  EXPECT_NEAR(a.tangent(10.0)[1], 0.8, 1e-12);
  EXPECT_NEAR(a.tangent(55.0)[2], -1.0, 1e-12);
}

TEST(Alignment, HorizontalArcIsTangentToBothLegs) {
  const double R = 10.0;
  const Alignment a({{0, 0, 0}, {100, 0, 0, R}, {100, 50, 0}});
  const double T = R;  // tan(45 deg)
  const double arc = R * M_PI / 2;
  EXPECT_NEAR(a.length(), (100 - T) + arc + (50 - T), 1e-12);
  // Arc start, middle and end, all at R from the centre (90, 10).
  const std::array<double, 3> centre{90, 10, 0};
  for (double f : {0.0, 0.3, 0.5, 1.0})
    EXPECT_NEAR(dist(a.position(90.0 + f * arc), centre), R, 1e-12) << f;
  EXPECT_NEAR(dist(a.position(90.0 + arc), {100, 10, 0}), 0.0, 1e-12);
  EXPECT_NEAR(dist(a.position(a.length()), {100, 50, 0}), 0.0, 1e-12);
  // Tangent continuous at both tangent points, 45 deg at the middle.
  EXPECT_NEAR(dist(a.tangent(90.0 - 1e-9), a.tangent(90.0 + 1e-9)), 0.0, 1e-9);
  EXPECT_NEAR(dist(a.tangent(90.0 + arc - 1e-9), {0, 1, 0}), 0.0, 1e-9);
  EXPECT_NEAR(a.tangent(90.0 + 0.5 * arc)[0], std::sqrt(0.5), 1e-12);
}

TEST(Alignment, VerticalBendInProfile) {
  // Sag bend: down a 1:4 slope, then level again.
  const double R = 200.0;
  const Alignment a({{0, 0, -2}, {40, 0, -12, R}, {100, 0, -12}});
  const double phi = std::atan(0.25);
  const double T = R * std::tan(0.5 * phi);
  EXPECT_NEAR(a.length(), std::hypot(40, 10) - T + R * phi + 60 - T, 1e-10);
  const auto mid = a.position(std::hypot(40, 10) - T + 0.5 * R * phi);
  EXPECT_EQ(mid[1], 0.0);
  EXPECT_GT(mid[2], -12.0);  // the arc cuts inside the sharp vertex
  EXPECT_NEAR(a.tangent(a.length())[2], 0.0, 1e-12);
}

TEST(Alignment, RejectsBadInput) {
  EXPECT_THROW(Alignment({{0, 0, 0}}), std::invalid_argument);
  EXPECT_THROW(Alignment({{0, 0, 0}, {0, 0, 0}}), std::invalid_argument);
  // Tangent length 50 m does not fit on a 20 m leg.
  EXPECT_THROW(Alignment({{0, 0, 0}, {20, 0, 0, 50}, {20, 30, 0}}), std::invalid_argument);
  EXPECT_THROW(Alignment({{0, 0, 0}, {10, 0, 0, -1}, {20, 5, 0}}), std::invalid_argument);
}

}  // namespace
