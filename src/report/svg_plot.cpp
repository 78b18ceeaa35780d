// SVG plot writer: nice ticks, linear scales, polylines split at non-finite points, legends.
#include "report/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <tuple>

#include "core/constants.hpp"

namespace aspi::report {

namespace {

constexpr int kFontPx = 12;
constexpr int kLegendRowPx = 18;

/// A pixel coordinate with two decimals; a non-finite value (never expected) becomes 0 so the
/// document stays valid.
std::string px(double value) {
  if (!std::isfinite(value)) value = 0.0;
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f", value);
  return buffer;
}

/// Widens a degenerate or non-finite interval into a usable one.
std::pair<double, double> usable(double lo, double hi) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) return {0.0, 1.0};
  if (lo > hi) std::swap(lo, hi);
  if (hi - lo <= 1e-12 * std::max(1.0, std::abs(lo))) {
    const double pad = lo == 0.0 ? 1.0 : 0.1 * std::abs(lo);
    return {lo - pad, hi + pad};
  }
  return {lo, hi};
}

double nice_step(double span, int target) {
  const double raw = span / std::max(1, target);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / magnitude;
  const double nice = f < 1.5 ? 1.0 : f < 3.0 ? 2.0 : f < 7.0 ? 5.0 : 10.0;
  return nice * magnitude;
}

/// Indices of the points of a pixel polyline that Douglas-Peucker keeps within `tolerance_px`:
/// 20 000 steps of a cyclic test draw the same picture from a few thousand points.
std::vector<std::size_t> simplified(const std::vector<std::pair<double, double>>& p,
                                    double tolerance_px) {
  const std::size_t n = p.size();
  if (n <= 2) {
    std::vector<std::size_t> all(n);
    for (std::size_t i = 0; i < n; ++i) all[i] = i;
    return all;
  }
  std::vector<char> keep(n, 0);
  keep[0] = keep[n - 1] = 1;
  std::vector<std::pair<std::size_t, std::size_t>> stack = {{0, n - 1}};
  while (!stack.empty()) {
    const auto [a, b] = stack.back();
    stack.pop_back();
    const double dx = p[b].first - p[a].first, dy = p[b].second - p[a].second;
    const double len = std::hypot(dx, dy);
    double worst = -1.0;
    std::size_t at = a;
    for (std::size_t i = a + 1; i < b; ++i) {
      const double ex = p[i].first - p[a].first, ey = p[i].second - p[a].second;
      // Distance to the chord as a segment, not a line: a path that runs out along the chord's
      // line and back (a cycle) keeps its turning point.
      const double t = len > 1e-12 ? std::clamp((ex * dx + ey * dy) / (len * len), 0.0, 1.0) : 0.0;
      const double d = std::hypot(ex - t * dx, ey - t * dy);
      if (d > worst) {
        worst = d;
        at = i;
      }
    }
    if (worst > tolerance_px) {
      keep[at] = 1;
      if (at - a > 1) stack.emplace_back(a, at);
      if (b - at > 1) stack.emplace_back(at, b);
    }
  }
  std::vector<std::size_t> kept;
  for (std::size_t i = 0; i < n; ++i)
    if (keep[i]) kept.push_back(i);
  return kept;
}

/// Estimated width of a text in the report font (no font metrics at hand: 0.6 em a glyph).
double text_width_px(const std::string& text) { return 0.6 * kFontPx * text.size(); }

struct LegendItem {
  std::string label;
  LineStyle style;
};

/// Legend rows laid out left to right, wrapping at `width_px`; returns the number of rows.
int legend_rows(const std::vector<LegendItem>& items, double width_px) {
  if (items.empty()) return 0;
  int rows = 1;
  double x = 0.0;
  for (const LegendItem& item : items) {
    const double w = 34.0 + text_width_px(item.label) + 14.0;
    if (x > 0.0 && x + w > width_px) {
      ++rows;
      x = 0.0;
    }
    x += w;
  }
  return rows;
}

std::string stroke_attributes(const LineStyle& s) {
  std::string a = " stroke=\"" + xml_escape(s.color) + "\" stroke-width=\"" + px(s.width_px) + "\"";
  if (s.dashed) a += " stroke-dasharray=\"6 4\"";
  return a;
}

void write_legend(std::ostringstream& out, const std::vector<LegendItem>& items, double x0,
                  double y0, double width_px) {
  double x = 0.0, y = y0;
  out << "<g class=\"legend\" font-size=\"" << kFontPx << "\">";
  for (const LegendItem& item : items) {
    const double w = 34.0 + text_width_px(item.label) + 14.0;
    if (x > 0.0 && x + w > width_px) {
      x = 0.0;
      y += kLegendRowPx;
    }
    const double lx = x0 + x;
    if (item.style.line) {
      out << "<line x1=\"" << px(lx) << "\" y1=\"" << px(y) << "\" x2=\"" << px(lx + 26)
          << "\" y2=\"" << px(y) << "\"" << stroke_attributes(item.style) << "/>";
    }
    if (item.style.markers || !item.style.line) {
      out << "<circle cx=\"" << px(lx + 13) << "\" cy=\"" << px(y) << "\" r=\"3\" fill=\""
          << xml_escape(item.style.color) << "\"/>";
    }
    out << "<text x=\"" << px(lx + 32) << "\" y=\"" << px(y + 4) << "\">" << xml_escape(item.label)
        << "</text>";
    x += w;
  }
  out << "</g>";
}

std::vector<LegendItem> legend_items_of(const std::vector<Series>& series) {
  std::vector<LegendItem> items;
  for (const Series& s : series)
    if (!s.label.empty()) items.push_back({s.label, s.style});
  return items;
}

/// The svg element's opening tag and its <title> (the accessible name and the tooltip).
void open_svg(std::ostringstream& out, const std::string& id, const std::string& title, double w,
              double h) {
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" id=\"" << xml_escape(id) << "\" width=\""
      << px(w) << "\" height=\"" << px(h) << "\" viewBox=\"0 0 " << px(w) << " " << px(h)
      << "\" role=\"img\" font-family=\"sans-serif\" font-size=\"" << kFontPx << "\">"
      << "<title>" << xml_escape(title) << "</title>"
      << "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>"
      << "<text x=\"" << px(w / 2) << "\" y=\"20\" text-anchor=\"middle\" font-size=\"14\" "
      << "font-weight=\"bold\">" << xml_escape(title) << "</text>";
}

}  // namespace

Ticks nice_ticks(double lo, double hi, int target) {
  std::tie(lo, hi) = usable(lo, hi);
  Ticks t;
  t.step = nice_step(hi - lo, target);
  const double first = std::ceil(lo / t.step - 1e-9) * t.step;
  for (int k = 0;; ++k) {
    const double v = first + k * t.step;
    if (v > hi + 1e-9 * t.step) break;
    t.values.push_back(std::abs(v) < 1e-9 * t.step ? 0.0 : v);
  }
  if (t.values.size() < 2) t.values = {first - t.step, first};  // unreachable for a span > 0
  return t;
}

std::pair<double, double> nice_range(double lo, double hi, int target) {
  std::tie(lo, hi) = usable(lo, hi);
  const double step = nice_step(hi - lo, target);
  return {std::floor(lo / step + 1e-9) * step, std::ceil(hi / step - 1e-9) * step};
}

std::string format_tick(double value, double step) {
  const int decimals = step > 0.0 && std::isfinite(step)
                           ? std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)))
                           : 3;
  if (std::abs(value) < 0.5 * std::pow(10.0, -decimals)) value = 0.0;  // no "-0"
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.*f", std::min(decimals, 12), value);
  return buffer;
}

LinearScale::LinearScale(double d0, double d1, double p0, double p1)
    : d0_(d0), p0_(p0), ratio_(d1 != d0 ? (p1 - p0) / (d1 - d0) : 0.0) {}

double LinearScale::operator()(double value) const { return p0_ + (value - d0_) * ratio_; }

const std::string& palette(int k) {
  static const std::vector<std::string> colors = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e",
                                                  "#9467bd", "#8c564b", "#e377c2", "#17becf"};
  return colors[static_cast<std::size_t>(std::abs(k)) % colors.size()];
}

LineStyle line_style(int k, bool dashed, double width_px) {
  LineStyle s;
  s.color = palette(k);
  s.dashed = dashed;
  s.width_px = width_px;
  return s;
}

// --- SvgPlot ----------------------------------------------------------------------------------

SvgPlot::SvgPlot(std::string id, std::string title, std::string x_label, std::string y_label)
    : id_(std::move(id)),
      title_(std::move(title)),
      x_label_(std::move(x_label)),
      y_label_(std::move(y_label)) {}

SvgPlot& SvgPlot::size(int width_px, int height_px) {
  width_px_ = std::max(200, width_px);
  height_px_ = std::max(150, height_px);
  return *this;
}

SvgPlot& SvgPlot::x_range(double lo, double hi) {
  std::tie(x_lo_, x_hi_) = usable(lo, hi);
  x_fixed_ = true;
  return *this;
}

SvgPlot& SvgPlot::y_range(double lo, double hi) {
  std::tie(y_lo_, y_hi_) = usable(lo, hi);
  y_fixed_ = true;
  return *this;
}

SvgPlot& SvgPlot::y_categories(std::vector<std::pair<double, std::string>> labels) {
  y_categories_ = std::move(labels);
  return *this;
}

SvgPlot& SvgPlot::y_include_zero(bool on) {
  y_zero_ = on;
  return *this;
}

SvgPlot& SvgPlot::x_include_zero(bool on) {
  x_zero_ = on;
  return *this;
}

SvgPlot& SvgPlot::add(Series series) {
  series_.push_back(std::move(series));
  return *this;
}

std::pair<double, double> SvgPlot::data_range(bool x_axis) const {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Series& s : series_) {
    const std::size_t n = std::min(s.x.size(), s.y.size());
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      const double v = x_axis ? s.x[i] : s.y[i];
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  if (!std::isfinite(lo)) return {0.0, 1.0};
  if (x_axis ? x_zero_ : y_zero_) {
    lo = std::min(lo, 0.0);
    hi = std::max(hi, 0.0);
  }
  return nice_range(lo, hi);
}

std::string SvgPlot::svg() const {
  const auto [x_lo, x_hi] = x_fixed_ ? std::make_pair(x_lo_, x_hi_) : data_range(true);
  const auto [y_lo, y_hi] = y_fixed_ ? std::make_pair(y_lo_, y_hi_) : data_range(false);
  double widest = 0.0;  // of the category names on the y axis
  for (const auto& c : y_categories_) widest = std::max(widest, text_width_px(c.second));
  const double left =
      std::clamp(1.2 * widest + 40.0, 72.0, 0.5 * width_px_);  // room for the y label
  const double right = 18, top = 34, bottom = 48;
  const double plot_w = width_px_ - left - right, plot_h = height_px_ - top - bottom;
  const std::vector<LegendItem> legend = legend_items_of(series_);
  const int rows = legend_rows(legend, plot_w);
  const double total_h = height_px_ + (rows > 0 ? rows * kLegendRowPx + 6 : 0);
  const LinearScale sx(x_lo, x_hi, left, left + plot_w);
  const LinearScale sy(y_lo, y_hi, top + plot_h, top);

  std::ostringstream out;
  open_svg(out, id_, title_, width_px_, total_h);
  const std::string clip = id_ + "-clip";
  out << "<defs><clipPath id=\"" << xml_escape(clip) << "\"><rect x=\"" << px(left) << "\" y=\""
      << px(top) << "\" width=\"" << px(plot_w) << "\" height=\"" << px(plot_h)
      << "\"/></clipPath></defs>";

  // Grid, ticks and tick labels.
  const Ticks xt = nice_ticks(x_lo, x_hi);
  Ticks yt = nice_ticks(y_lo, y_hi);
  if (!y_categories_.empty()) {
    yt.values.clear();
    for (const auto& c : y_categories_) yt.values.push_back(c.first);
  }
  out << "<g class=\"grid\" stroke=\"#e3e3e3\" stroke-width=\"1\">";
  for (double v : xt.values)
    out << "<line x1=\"" << px(sx(v)) << "\" y1=\"" << px(top) << "\" x2=\"" << px(sx(v))
        << "\" y2=\"" << px(top + plot_h) << "\"/>";
  for (double v : yt.values)
    out << "<line x1=\"" << px(left) << "\" y1=\"" << px(sy(v)) << "\" x2=\"" << px(left + plot_w)
        << "\" y2=\"" << px(sy(v)) << "\"/>";
  out << "</g>";
  if (y_lo < 0.0 && y_hi > 0.0)
    out << "<line class=\"zero\" x1=\"" << px(left) << "\" y1=\"" << px(sy(0)) << "\" x2=\""
        << px(left + plot_w) << "\" y2=\"" << px(sy(0)) << "\" stroke=\"#999999\"/>";
  out << "<g class=\"x-ticks\" text-anchor=\"middle\">";
  for (double v : xt.values)
    out << "<line x1=\"" << px(sx(v)) << "\" y1=\"" << px(top + plot_h) << "\" x2=\"" << px(sx(v))
        << "\" y2=\"" << px(top + plot_h + 5) << "\" stroke=\"#333333\"/><text x=\"" << px(sx(v))
        << "\" y=\"" << px(top + plot_h + 18) << "\">" << format_tick(v, xt.step) << "</text>";
  out << "</g><g class=\"y-ticks\" text-anchor=\"end\">";
  for (std::size_t k = 0; k < yt.values.size(); ++k) {
    const double v = yt.values[k];
    out << "<line x1=\"" << px(left - 5) << "\" y1=\"" << px(sy(v)) << "\" x2=\"" << px(left)
        << "\" y2=\"" << px(sy(v)) << "\" stroke=\"#333333\"/><text x=\"" << px(left - 8)
        << "\" y=\"" << px(sy(v) + 4) << "\">"
        << (y_categories_.empty() ? format_tick(v, yt.step) : xml_escape(y_categories_[k].second))
        << "</text>";
  }
  out << "</g>";
  out << "<rect x=\"" << px(left) << "\" y=\"" << px(top) << "\" width=\"" << px(plot_w)
      << "\" height=\"" << px(plot_h) << "\" fill=\"none\" stroke=\"#333333\"/>";
  out << "<text class=\"x-label\" x=\"" << px(left + plot_w / 2) << "\" y=\""
      << px(top + plot_h + 38) << "\" text-anchor=\"middle\">" << xml_escape(x_label_) << "</text>";
  out << "<text class=\"y-label\" transform=\"translate(16 " << px(top + plot_h / 2)
      << ") rotate(-90)\" text-anchor=\"middle\">" << xml_escape(y_label_) << "</text>";

  // Series, clipped to the axes; a non-finite point ends one polyline and the next starts after.
  out << "<g clip-path=\"url(#" << xml_escape(clip) << ")\">";
  for (const Series& s : series_) {
    const std::size_t n = std::min(s.x.size(), s.y.size());
    std::vector<std::pair<double, double>> run;
    auto flush = [&] {
      if (s.style.line && run.size() >= 2) {
        std::string points;
        for (std::size_t i : simplified(run, 0.25)) {
          if (!points.empty()) points += ' ';
          points += px(run[i].first) + "," + px(run[i].second);
        }
        out << "<polyline fill=\"none\"" << stroke_attributes(s.style)
            << " stroke-linejoin=\"round\" points=\"" << points << "\"/>";
      }
      run.clear();
    };
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
        flush();
        continue;
      }
      run.emplace_back(sx(s.x[i]), sy(s.y[i]));
      if (s.style.markers || !s.style.line)
        out << "<circle cx=\"" << px(run.back().first) << "\" cy=\"" << px(run.back().second)
            << "\" r=\"3\" fill=\"" << xml_escape(s.style.color) << "\"/>";
    }
    flush();
  }
  out << "</g>";
  if (rows > 0) write_legend(out, legend, left, height_px_ + 4, plot_w);
  out << "</svg>";
  return out.str();
}

// --- SvgPolarPlot -----------------------------------------------------------------------------

SvgPolarPlot::SvgPolarPlot(std::string id, std::string title, std::string r_label)
    : id_(std::move(id)), title_(std::move(title)), r_label_(std::move(r_label)) {}

SvgPolarPlot& SvgPolarPlot::size(int width_px) {
  width_px_ = std::max(240, width_px);
  return *this;
}

SvgPolarPlot& SvgPolarPlot::angle_label(double theta_rad, std::string text) {
  angle_labels_.emplace_back(theta_rad, std::move(text));
  return *this;
}

SvgPolarPlot& SvgPolarPlot::add(PolarSeries series) {
  series_.push_back(std::move(series));
  return *this;
}

std::string SvgPolarPlot::svg() const {
  double r_max = 0.0;
  for (const PolarSeries& s : series_)
    for (double r : s.r)
      if (std::isfinite(r)) r_max = std::max(r_max, r);
  const double r_hi = nice_range(0.0, r_max > 0.0 ? r_max : 1.0, 4).second;
  const Ticks rt = nice_ticks(0.0, r_hi, 4);
  const double margin = 78, top = 54;
  const double radius = (width_px_ - 2 * margin) / 2;
  const double cx = width_px_ / 2.0, cy = top + radius + 20;
  const std::vector<LegendItem> legend = [&] {
    std::vector<LegendItem> items;
    for (const PolarSeries& s : series_)
      if (!s.label.empty()) items.push_back({s.label, s.style});
    return items;
  }();
  const double legend_w = width_px_ - 40;
  const int rows = legend_rows(legend, legend_w);
  const double body_h = cy + radius + 50;
  const double total_h = body_h + (rows > 0 ? rows * kLegendRowPx + 6 : 0);
  const double scale = radius / r_hi;
  auto at = [&](double theta, double r) {
    return std::make_pair(cx + r * scale * std::sin(theta), cy - r * scale * std::cos(theta));
  };

  std::ostringstream out;
  open_svg(out, id_, title_, width_px_, total_h);
  out << "<text class=\"r-label\" x=\"" << px(cx) << "\" y=\"38\" text-anchor=\"middle\">"
      << "radius: " << xml_escape(r_label_) << "</text>";
  out << "<g class=\"rings\" fill=\"none\" stroke=\"#d0d0d0\">";
  for (double v : rt.values)
    if (v > 0.0)
      out << "<circle cx=\"" << px(cx) << "\" cy=\"" << px(cy) << "\" r=\"" << px(v * scale)
          << "\"/>";
  for (int k = 0; k < 8; ++k) {
    const auto [x, y] = at(k * core::pi / 4, r_hi);
    out << "<line x1=\"" << px(cx) << "\" y1=\"" << px(cy) << "\" x2=\"" << px(x) << "\" y2=\""
        << px(y) << "\"/>";
  }
  out << "</g><g class=\"r-ticks\" fill=\"#555555\">";
  for (double v : rt.values)
    if (v > 0.0) {
      const auto [x, y] = at(core::pi / 8, v);
      out << "<text x=\"" << px(x + 2) << "\" y=\"" << px(y) << "\">" << format_tick(v, rt.step)
          << "</text>";
    }
  out << "</g><g class=\"angles\" text-anchor=\"middle\">";
  for (const auto& [theta, text] : angle_labels_) {
    const auto [x, y] = at(theta, r_hi * 1.0 + 26.0 / scale);
    out << "<text x=\"" << px(x) << "\" y=\"" << px(y + 4) << "\">" << xml_escape(text)
        << "</text>";
  }
  out << "</g>";
  for (const PolarSeries& s : series_) {
    const std::size_t n = std::min(s.theta_rad.size(), s.r.size());
    std::string points;
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(s.theta_rad[i]) || !std::isfinite(s.r[i])) continue;
      const auto [x, y] = at(s.theta_rad[i], std::max(0.0, s.r[i]));
      if (!points.empty()) points += ' ';
      points += px(x) + "," + px(y);
      if (s.style.markers)
        out << "<circle cx=\"" << px(x) << "\" cy=\"" << px(y) << "\" r=\"3\" fill=\""
            << xml_escape(s.style.color) << "\"/>";
    }
    if (points.empty()) continue;
    out << "<" << (s.closed ? "polygon" : "polyline") << " fill=\"none\""
        << stroke_attributes(s.style) << " stroke-linejoin=\"round\" points=\"" << points << "\"/>";
  }
  if (rows > 0) write_legend(out, legend, 20, body_h + 4, legend_w);
  out << "</svg>";
  return out.str();
}

}  // namespace aspi::report
