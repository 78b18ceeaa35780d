// A small SVG plot writer for reports: Cartesian line plots and polar plots, with ticks in units.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "io/xml_escape.hpp"

namespace aspi::report {

using io::xml_escape;  // SVG and HTML text of the reports

/// Tick values at 1, 2 or 5 x 10^k spacing inside [lo, hi] (about `target` of them).
struct Ticks {
  std::vector<double> values;
  double step = 1.0;  ///< spacing of the values
};
/// "Nice" ticks of [lo, hi]. A degenerate or non-finite interval is widened first, so the
/// result always has at least two values and a finite positive step.
Ticks nice_ticks(double lo, double hi, int target = 6);

/// The smallest interval with ends on the nice tick grid that covers [lo, hi].
std::pair<double, double> nice_range(double lo, double hi, int target = 6);

/// A tick label: as many decimals as `step` needs, never "-0".
std::string format_tick(double value, double step);

/// Maps data values [d0, d1] linearly onto pixels [p0, p1] (p1 < p0 for an upward y axis).
class LinearScale {
 public:
  LinearScale(double d0, double d1, double p0, double p1);
  double operator()(double value) const;

 private:
  double d0_, p0_, ratio_;
};

/// How a series is drawn.
struct LineStyle {
  std::string color = "#1f77b4";
  double width_px = 1.6;
  bool dashed = false;
  bool line = true;      ///< draw the polyline
  bool markers = false;  ///< draw a dot at every point
};

/// Colour `k` of the report palette (cycles).
const std::string& palette(int k);
/// A line in colour palette(k), solid or dashed, of the given width (px).
LineStyle line_style(int k, bool dashed = false, double width_px = 1.6);

/// One named curve in data units. Non-finite points are skipped and break the line.
struct Series {
  std::string label;  ///< legend text ("" keeps it out of the legend)
  std::vector<double> x, y;
  LineStyle style;
};

/// A Cartesian line plot: a title, axes with ticks and labels (name and unit), a grid, series and
/// a legend below the axes. Lines are thinned (Douglas-Peucker, 0.25 px) so long histories stay
/// small. svg() returns one `<svg id=...>` element whose first child is a
/// `<title>`, fit for inlining in HTML.
class SvgPlot {
 public:
  SvgPlot(std::string id, std::string title, std::string x_label, std::string y_label);

  SvgPlot& size(int width_px, int height_px);
  /// Fixes an axis range; otherwise it covers the data, widened to nice ticks.
  SvgPlot& x_range(double lo, double hi);
  SvgPlot& y_range(double lo, double hi);
  /// Keeps 0 inside the automatic y range (forces and stresses).
  SvgPlot& y_include_zero(bool on = true);
  SvgPlot& x_include_zero(bool on = true);
  SvgPlot& add(Series series);
  /// Names instead of numbers on the y axis (a tornado's inputs): a tick and its text at each
  /// y value given; the left margin widens to fit the longest name.
  SvgPlot& y_categories(std::vector<std::pair<double, std::string>> labels);

  const std::string& id() const { return id_; }
  std::string svg() const;

 private:
  std::pair<double, double> data_range(bool x_axis) const;

  std::string id_, title_, x_label_, y_label_;
  int width_px_ = 540, height_px_ = 340;
  bool x_fixed_ = false, y_fixed_ = false, x_zero_ = false, y_zero_ = false;
  double x_lo_ = 0.0, x_hi_ = 1.0, y_lo_ = 0.0, y_hi_ = 1.0;
  std::vector<Series> series_;
  std::vector<std::pair<double, std::string>> y_categories_;
};

/// One closed (or open) curve of a polar plot: radius r at angle theta.
struct PolarSeries {
  std::string label;
  std::vector<double> theta_rad;  ///< 0 at the top, clockwise positive
  std::vector<double> r;          ///< radius in data units, >= 0
  LineStyle style;
  bool closed = true;
};

/// A polar plot with rings (radius ticks, labelled in `r_label`'s unit), spokes every 45 deg,
/// named angles (crown, springline, ...) and a legend below.
class SvgPolarPlot {
 public:
  SvgPolarPlot(std::string id, std::string title, std::string r_label);

  SvgPolarPlot& size(int width_px);
  /// A label drawn outside the outer ring at theta (0 at the top, clockwise).
  SvgPolarPlot& angle_label(double theta_rad, std::string text);
  SvgPolarPlot& add(PolarSeries series);

  const std::string& id() const { return id_; }
  std::string svg() const;

 private:
  std::string id_, title_, r_label_;
  int width_px_ = 420;
  std::vector<std::pair<double, std::string>> angle_labels_;
  std::vector<PolarSeries> series_;
};

}  // namespace aspi::report
