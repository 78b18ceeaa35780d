// Unit tests of io/value_range.hpp: the reference's range text read into SI bounds.
#include "io/value_range.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace aspi::io {
namespace {

namespace dim = core::dim;
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(ParseRange, IntervalWithTheUnitOfOneBoundOrAfterTheBracket) {
  const ValueRange d = parse_range("in (0, 10 m]", dim::length);
  EXPECT_EQ(d.lo, 0.0);
  EXPECT_EQ(d.hi, 10.0);
  EXPECT_FALSE(d.lo_inclusive);
  EXPECT_TRUE(d.hi_inclusive);
  const ValueRange phi = parse_range("in [0, 45] deg", dim::angle);
  EXPECT_EQ(phi.lo, 0.0);
  EXPECT_NEAR(phi.hi, M_PI / 4, 1e-15);
  EXPECT_TRUE(phi.lo_inclusive && phi.hi_inclusive);
  const ValueRange step = parse_range("in [0.0001 mm, 10 mm]", dim::length);
  EXPECT_NEAR(step.lo, 1e-7, 1e-22);
  EXPECT_NEAR(step.hi, 1e-2, 1e-17);
  const ValueRange t = parse_range("in [-500, 500] K", dim::temperature_difference);
  EXPECT_EQ(t.lo, -500.0);  // a difference: no 273.15 offset
  EXPECT_EQ(t.hi, 500.0);
  const ValueRange nu = parse_range("in [0, 0.5)", dim::dimensionless);
  EXPECT_EQ(nu.hi, 0.5);
  EXPECT_FALSE(nu.hi_inclusive);
  EXPECT_EQ(parse_range("in (0, 1 1/Pa]", dim::inverse_pressure).hi, 1.0);
  EXPECT_EQ(parse_range("in (0, 1e9 kPa/m]", dim::stiffness_per_area).hi, 1e12);
}

TEST(ParseRange, OneEnd) {
  const ValueRange positive = parse_range("> 0", dim::length);
  EXPECT_EQ(positive.lo, 0.0);
  EXPECT_FALSE(positive.lo_inclusive);
  EXPECT_EQ(positive.hi, kInf);
  const ValueRange at_least = parse_range(">= 1", dim::dimensionless);
  EXPECT_EQ(at_least.lo, 1.0);
  EXPECT_TRUE(at_least.lo_inclusive);
  const ValueRange below = parse_range("< 20 mm", dim::length);
  EXPECT_EQ(below.lo, -kInf);
  EXPECT_NEAR(below.hi, 0.02, 1e-17);
  EXPECT_FALSE(below.hi_inclusive);
  EXPECT_TRUE(parse_range("<= 3", dim::dimensionless).hi_inclusive);
}

TEST(ParseRange, ContainsHonoursOpenAndClosedEnds) {
  const ValueRange r = parse_range("in (0, 10 m]", dim::length);
  EXPECT_FALSE(r.contains(0.0));
  EXPECT_TRUE(r.contains(1e-9));
  EXPECT_TRUE(r.contains(10.0));
  EXPECT_FALSE(r.contains(10.000001));
  EXPECT_FALSE(r.contains(std::nan("")));
}

TEST(ParseRange, MalformedTextIsAnError) {
  // A bound of a dimensional value other than 0 needs a unit.
  EXPECT_THROW(parse_range("in (0, 10]", dim::length), std::invalid_argument);
  EXPECT_THROW(parse_range("in (0, 10 kPa]", dim::length), std::invalid_argument);
  EXPECT_THROW(parse_range("in (5, 1]", dim::dimensionless), std::invalid_argument);
  EXPECT_THROW(parse_range("0 to 1", dim::dimensionless), std::invalid_argument);
  EXPECT_THROW(parse_range("in 0, 1", dim::dimensionless), std::invalid_argument);
  EXPECT_THROW(parse_range("> x", dim::dimensionless), std::invalid_argument);
}

TEST(DescribeBounds, WritesTheBoundsAsTheMessagesDo) {
  EXPECT_EQ(describe_bounds(0.0, 90.0, true, false, "deg"), "in [0, 90) deg");
  EXPECT_EQ(describe_bounds(0.0, kInf, false, true, ""), "> 0");
  EXPECT_EQ(describe_bounds(-kInf, 1.0, true, true, "m"), "<= 1 m");
  EXPECT_EQ(describe_bounds(-kInf, kInf, true, true, ""), "finite");
}

}  // namespace
}  // namespace aspi::io
