// Unit tests of the SVG plot writer (report/svg_plot.hpp): ticks, scaling, thinning, NaN, escaping.
#include "report/svg_plot.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace aspi::report {
namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

/// The points attribute of the first polyline.
std::vector<std::string> first_polyline_points(const std::string& svg) {
  const std::size_t at = svg.find("points=\"", svg.find("<polyline"));
  const std::size_t end = svg.find('"', at + 8);
  std::vector<std::string> points;
  std::string all = svg.substr(at + 8, end - at - 8), p;
  for (char c : all + " ") {
    if (c == ' ') {
      if (!p.empty()) points.push_back(p);
      p.clear();
    } else {
      p += c;
    }
  }
  return points;
}

TEST(SvgPlot, NiceTicksUseOneTwoFiveStepsInsideTheRange) {
  const Ticks a = nice_ticks(0.0, 10.0, 6);
  EXPECT_DOUBLE_EQ(a.step, 2.0);
  EXPECT_EQ(a.values, (std::vector<double>{0, 2, 4, 6, 8, 10}));
  const Ticks b = nice_ticks(0.13, 0.87, 6);
  EXPECT_DOUBLE_EQ(b.step, 0.1);
  EXPECT_NEAR(b.values.front(), 0.2, 1e-12);
  EXPECT_NEAR(b.values.back(), 0.8, 1e-12);
  const Ticks c = nice_ticks(-3.0, 7.0, 5);
  EXPECT_DOUBLE_EQ(c.step, 2.0);
  EXPECT_EQ(c.values.front(), -2.0);
  EXPECT_EQ(std::count(c.values.begin(), c.values.end(), 0.0), 1);  // exactly 0, not 1e-17
  const Ticks d = nice_ticks(2e-4, 9e-4, 6);
  EXPECT_NEAR(d.step, 1e-4, 1e-18);
}

TEST(SvgPlot, DegenerateOrNonFiniteRangesStillGiveTicks) {
  for (auto [lo, hi] : {std::pair{5.0, 5.0}, std::pair{0.0, 0.0}, std::pair{kNaN, 1.0},
                        std::pair{0.0, kInf}, std::pair{3.0, -1.0}}) {
    const Ticks t = nice_ticks(lo, hi);
    ASSERT_GE(t.values.size(), 2u) << lo << " " << hi;
    EXPECT_TRUE(std::isfinite(t.step) && t.step > 0.0);
    for (double v : t.values) EXPECT_TRUE(std::isfinite(v));
  }
}

TEST(SvgPlot, NiceRangeCoversTheDataOnTheTickGrid) {
  const auto [lo, hi] = nice_range(0.37, 9.77);
  EXPECT_DOUBLE_EQ(lo, 0.0);
  EXPECT_DOUBLE_EQ(hi, 10.0);
  const auto [lo2, hi2] = nice_range(-4.4, 3.1);
  EXPECT_LE(lo2, -4.4);
  EXPECT_GE(hi2, 3.1);
  EXPECT_DOUBLE_EQ(lo2, -5.0);
  EXPECT_DOUBLE_EQ(hi2, 4.0);
}

TEST(SvgPlot, TickLabelsHaveTheDecimalsOfTheStepAndNoNegativeZero) {
  EXPECT_EQ(format_tick(1500.0, 500.0), "1500");
  EXPECT_EQ(format_tick(0.5, 0.1), "0.5");
  EXPECT_EQ(format_tick(0.0025, 0.0005), "0.0025");
  EXPECT_EQ(format_tick(-1e-17, 0.1), "0.0");
  EXPECT_EQ(format_tick(-2.0, 1.0), "-2");
}

TEST(SvgPlot, LinearScaleMapsEndsAndFlipsForY) {
  const LinearScale x(0.0, 10.0, 72.0, 522.0);
  EXPECT_DOUBLE_EQ(x(0.0), 72.0);
  EXPECT_DOUBLE_EQ(x(10.0), 522.0);
  EXPECT_DOUBLE_EQ(x(5.0), 297.0);
  const LinearScale y(0.0, 10.0, 292.0, 34.0);
  EXPECT_DOUBLE_EQ(y(10.0), 34.0);
  EXPECT_DOUBLE_EQ(y(2.5), 227.5);
}

TEST(SvgPlot, DataIsPlacedInsideTheAxesWithTicksTitleAndLabels) {
  SvgPlot plot("plot-a", "Force against displacement", "u (mm)", "T (kN/m)");
  plot.size(540, 340).x_range(0, 10).y_range(0, 10).add({"aspi", {0, 5, 10}, {0, 10, 10}, {}});
  const std::string svg = plot.svg();
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("id=\"plot-a\""), std::string::npos);
  // The title is the first child: browsers and screen readers take it for the plot's name.
  EXPECT_NE(svg.find("role=\"img\" font-family=\"sans-serif\" font-size=\"12\"><title>Force "
                     "against displacement</title>"),
            std::string::npos);
  EXPECT_NE(svg.find(">u (mm)</text>"), std::string::npos);
  EXPECT_NE(svg.find(">T (kN/m)</text>"), std::string::npos);
  EXPECT_NE(svg.find(">10</text>"), std::string::npos);
  EXPECT_NE(svg.find(">aspi</text>"), std::string::npos);  // legend
  // Plot area: left 72, right 18, top 34, bottom 48 px of 540 x 340.
  EXPECT_EQ(first_polyline_points(svg),
            (std::vector<std::string>{"72.00,292.00", "297.00,34.00", "522.00,34.00"}));
  EXPECT_EQ(svg.substr(svg.size() - 6), "</svg>");
}

TEST(SvgPlot, AutomaticRangesCoverTheDataAndZeroOnRequest) {
  SvgPlot plot("p", "t", "x", "y");
  plot.y_include_zero().add({"", {1, 2, 3}, {4, 5, 6}, {}});
  const std::string svg = plot.svg();
  EXPECT_NE(svg.find(">0</text>"), std::string::npos);  // y axis starts at 0
  EXPECT_NE(svg.find(">6</text>"), std::string::npos);
  EXPECT_EQ(svg.find("class=\"legend\""), std::string::npos);  // no labelled series
}

TEST(SvgPlot, NonFinitePointsBreakTheLineAndNeverReachTheOutput) {
  SvgPlot plot("p", "t", "x", "y");
  plot.add({"s", {0, 1, kNaN, 3, 4, 5}, {0, 1, 2, kInf, 4, 5}, {}});
  plot.add({"only gaps", {kNaN, kNaN}, {kNaN, 1.0}, {}});
  const std::string svg = lower(plot.svg());
  EXPECT_EQ(svg.find("nan"), std::string::npos);
  EXPECT_EQ(svg.find("inf"), std::string::npos);
  EXPECT_EQ(count(svg, "<polyline"), 2u);  // {0, 1} and {4, 5}
  EXPECT_EQ(lower(SvgPlot("e", "empty", "x", "y").svg()).find("nan"), std::string::npos);
}

TEST(SvgPlot, TextIsEscaped) {
  EXPECT_EQ(xml_escape("a<b & \"c\" 'd'>"), "a&lt;b &amp; &quot;c&quot; &#39;d&#39;&gt;");
  SvgPlot plot("id\"x", "tau < sigma & more", "x <unit>", "y");
  plot.add({"label <&>", {0, 1}, {0, 1}, {}});
  const std::string svg = plot.svg();
  EXPECT_NE(svg.find("<title>tau &lt; sigma &amp; more</title>"), std::string::npos);
  EXPECT_NE(svg.find("id=\"id&quot;x\""), std::string::npos);
  EXPECT_NE(svg.find(">label &lt;&amp;&gt;</text>"), std::string::npos);
  EXPECT_EQ(svg.find("<unit>"), std::string::npos);
  EXPECT_EQ(svg.find("< sigma"), std::string::npos);
}

TEST(SvgPlot, LongLinesAreThinnedButKeepTheirTurningPoints) {
  std::vector<double> x, y;
  // 0 -> 10 -> 0 -> 5 along one straight line, 0.001 a step: a chord from 0 to 5 holds 10.
  auto leg = [&](double a, double b) {
    const int n = static_cast<int>(std::abs(b - a) / 0.001);
    for (int i = 0; i < n; ++i) {
      x.push_back(a + (b - a) * i / n);
      y.push_back(x.back());
    }
  };
  leg(0, 10);
  leg(10, 0);
  leg(0, 5);
  x.push_back(5);
  y.push_back(5);
  SvgPlot plot("p", "t", "x", "y");
  plot.x_range(0, 10).y_range(0, 10).add({"", x, y, {}});
  const std::vector<std::string> points = first_polyline_points(plot.svg());
  EXPECT_LT(points.size(), 10u) << "25 000 collinear points should collapse";
  EXPECT_NE(std::find(points.begin(), points.end(), "522.00,34.00"), points.end())
      << "the turning point at 10 must stay";
  EXPECT_EQ(points.back(), "297.00,163.00");
}

TEST(SvgPlot, PolarPlotDrawsClosedCurvesScaledToTheOuterRing) {
  SvgPolarPlot plot("polar", "Contact pressure <kPa>", "p (kPa)");
  plot.size(420).angle_label(0.0, "crown").angle_label(3.14159265358979, "invert");
  PolarSeries s;
  s.label = "start";
  for (int k = 0; k < 8; ++k) {
    s.theta_rad.push_back(k * 3.14159265358979 / 4);
    s.r.push_back(k == 0 ? 40.0 : 20.0);
  }
  plot.add(s);
  const std::string svg = plot.svg();
  EXPECT_NE(svg.find("<title>Contact pressure &lt;kPa&gt;</title>"), std::string::npos);
  EXPECT_EQ(count(svg, "<polygon"), 1u);
  EXPECT_NE(svg.find(">crown</text>"), std::string::npos);
  EXPECT_NE(svg.find(">40</text>"), std::string::npos);  // outer ring tick
  // Width 420, margins 78: radius 132 px; centre (210, 54 + 132 + 20). r = 40 at the top is the
  // outer ring: (210, 74).
  const std::size_t at = svg.find("points=\"", svg.find("<polygon"));
  EXPECT_EQ(svg.substr(at + 8, 12), "210.00,74.00");
  EXPECT_EQ(lower(svg).find("nan"), std::string::npos);
}

}  // namespace
}  // namespace aspi::report
