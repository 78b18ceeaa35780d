// Report sections of a probabilistic study from summary.json and samples.csv (docs/uq.md,
// "Report").
#include "report/report_uq.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <numeric>
#include <sstream>
#include <vector>

#include "core/errors.hpp"
#include "report/report_common.hpp"
#include "report/report_html.hpp"
#include "report/svg_plot.hpp"
#include "uq/sample_statistics.hpp"

namespace aspi::report {

namespace fs = std::filesystem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::size_t kTornadoInputs = 12;  // bars of the tornado
constexpr std::size_t kScatterInputs = 4;   // scatters of the strongest inputs

/// samples.csv as named columns of numbers; an empty cell (a failed sample's result) is NaN.
struct SampleTable {
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;
  bool has(const std::string& n) const {
    return std::find(names.begin(), names.end(), n) != names.end();
  }
  const std::vector<double>& column(const std::string& n) const {
    return columns[std::size_t(std::find(names.begin(), names.end(), n) - names.begin())];
  }
  std::size_t rows() const { return columns.empty() ? 0 : columns.front().size(); }
};

SampleTable read_samples(const fs::path& file) {
  std::istringstream in(read_run_file(file, "the study's file"));
  SampleTable t;
  std::string line;
  if (!std::getline(in, line))
    throw core::InputError({file.string(), 1, 0}, "", "samples.csv has no header line");
  t.names = csv_cells(line);
  t.columns.resize(t.names.size());
  for (const char* required : {"sample", "ok", "max_tensile_strain", "max_compressive_strain"})
    if (!t.has(required))
      throw core::InputError({file.string(), 1, 0}, required, "samples.csv has no such column");
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    const std::vector<std::string> cells = csv_cells(line);
    if (cells.size() != t.names.size())
      throw core::InputError({file.string(), number, 0}, "",
                             "expected " + std::to_string(t.names.size()) + " cells, found " +
                                 std::to_string(cells.size()));
    for (std::size_t k = 0; k < cells.size(); ++k) {
      double v = kNaN;
      if (!cells[k].empty()) {
        std::size_t used = 0;
        try {
          v = std::stod(cells[k], &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used != cells[k].size())
          throw core::InputError({file.string(), number, int(k) + 1}, t.names[k],
                                 "'" + cells[k] + "' is not a number");
      }
      t.columns[k].push_back(v);
    }
  }
  return t;
}

/// Rows of the independent samples (with sensitivity: the A and B runs) that finished.
std::vector<std::size_t> finished_rows(const SampleTable& t) {
  std::vector<std::size_t> rows;
  const std::vector<double>& ok = t.column("ok");
  const bool sobol = t.has("variant");
  for (std::size_t r = 0; r < t.rows(); ++r)
    if (ok[r] == 1.0 && (!sobol || t.column("variant")[r] < 2.0)) rows.push_back(r);
  return rows;
}

std::vector<double> pick(const std::vector<double>& c, const std::vector<std::size_t>& rows,
                         double scale = 1.0) {
  std::vector<double> v;
  for (std::size_t r : rows) v.push_back(c[r] * scale);
  return v;
}

/// The strain limits of one quantity from summary.json's exceedance entries.
std::vector<double> limits_of(const nlohmann::json& summary, const std::string& quantity) {
  std::vector<double> l;
  if (summary.contains("exceedance"))
    for (const nlohmann::json& e : summary["exceedance"])
      if (e.value("quantity", "") == quantity) l.push_back(e["limit"].get<double>());
  return l;
}

/// Vertical dashed lines at each limit, from 0 to `top`, labelled.
void mark_limits(SvgPlot& plot, const std::vector<double>& limits_percent, double top) {
  int k = 3;
  for (double l : limits_percent) {
    LineStyle s = line_style(k++, true, 1.4);
    plot.add({"limit " + format_value(l) + " %", {l, l}, {0.0, top}, s});
  }
}

/// Histogram as a closed step outline: bins of equal width over [min, max].
Series histogram(const std::vector<double>& x, const std::string& label, int colour, double& top) {
  Series s{label, {}, {}, line_style(colour)};
  top = 0.0;
  if (x.empty()) return s;
  const auto [lo_it, hi_it] = std::minmax_element(x.begin(), x.end());
  double lo = *lo_it, hi = *hi_it;
  if (hi <= lo) {
    lo -= 0.5 * std::max(std::abs(lo), 1e-12);
    hi += 0.5 * std::max(std::abs(hi), 1e-12);
  }
  const std::size_t bins = std::clamp<std::size_t>(
      std::size_t(std::lround(std::sqrt(double(x.size())))), std::size_t(5), std::size_t(40));
  std::vector<double> count(bins, 0.0);
  for (double v : x) ++count[std::min(bins - 1, std::size_t((v - lo) / (hi - lo) * double(bins)))];
  const double w = (hi - lo) / double(bins);
  s.x.push_back(lo);
  s.y.push_back(0.0);
  for (std::size_t b = 0; b < bins; ++b) {
    s.x.push_back(lo + w * double(b));
    s.y.push_back(count[b]);
    s.x.push_back(lo + w * double(b + 1));
    s.y.push_back(count[b]);
    top = std::max(top, count[b]);
  }
  s.x.push_back(hi);
  s.y.push_back(0.0);
  return s;
}

/// The empirical CDF as a step line: F jumps by 1/n at each sorted value.
Series empirical_cdf(std::vector<double> x, const std::string& label, int colour) {
  std::sort(x.begin(), x.end());
  Series s{label, {}, {}, line_style(colour)};
  const double n = double(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    s.x.push_back(x[i]);
    s.y.push_back(double(i) / n);
    s.x.push_back(x[i]);
    s.y.push_back(double(i + 1) / n);
  }
  return s;
}

/// Ranks 1..n, ties given their mean rank.
std::vector<double> ranks(const std::vector<double>& x) {
  std::vector<std::size_t> order(x.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&x](std::size_t a, std::size_t b) { return x[a] < x[b]; });
  std::vector<double> r(x.size());
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j + 1 < order.size() && x[order[j + 1]] == x[order[i]]) ++j;
    for (std::size_t k = i; k <= j; ++k) r[order[k]] = 0.5 * double(i + j) + 1.0;
    i = j + 1;
  }
  return r;
}

/// Spearman's rank correlation (Pearson's of the ranks); NaN when either is constant.
double spearman(const std::vector<double>& a, const std::vector<double>& b) {
  const std::vector<double> ra = ranks(a), rb = ranks(b);
  const double n = double(a.size());
  const double ma = std::accumulate(ra.begin(), ra.end(), 0.0) / n;
  const double mb = std::accumulate(rb.begin(), rb.end(), 0.0) / n;
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < ra.size(); ++i) {
    sab += (ra[i] - ma) * (rb[i] - mb);
    saa += (ra[i] - ma) * (ra[i] - ma);
    sbb += (rb[i] - mb) * (rb[i] - mb);
  }
  return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : kNaN;
}

const char* kQuantityLabels[][2] = {
    {"max_tensile_strain", "largest tensile strain"},
    {"max_compressive_strain", "largest compressive strain (magnitude)"},
    {"max_abs_axial_force_kN", "largest |axial force| (kN)"},
    {"max_end_displacement_mm", "largest end displacement (mm)"},
    {"max_utilisation", "largest utilisation (-)"},
};

void add_tables(const nlohmann::json& s, ReportHtml& page) {
  page.section("uq-results", "Distributions of the results");
  page.paragraph(
      std::to_string(s.value("finished", 0)) + " of " + std::to_string(s.value("samples", 0)) +
      " samples finished, " + std::to_string(s.value("failed", 0)) + " failed (" +
      s.value("method", std::string()) + ", seed " + std::to_string(s.value("seed", 0)) +
      (s.contains("base_samples")
           ? ", " + std::to_string(s.value("runs", 0)) + " runs with the pick-freeze design"
           : std::string()) +
      "). Strains are the mechanical strains at the extreme fibre, the largest over the run "
      "and the line.");
  std::vector<std::vector<std::string>> rows;
  if (s.contains("quantities"))
    for (const auto& [key, label] : kQuantityLabels) {
      if (!s["quantities"].contains(key)) continue;
      const nlohmann::json& q = s["quantities"][key];
      std::vector<std::string> row = {label};
      for (const char* k : {"mean", "sd", "p05", "p50", "p95", "p99", "max"})
        row.push_back(format_value(json_number(q, k)));
      rows.push_back(row);
    }
  page.table("uq-quantities-table",
             {"quantity", "mean", "sd", "5 %", "50 %", "95 %", "99 %", "max"}, rows, 1);
  std::vector<std::vector<std::string>> ex;
  if (s.contains("exceedance"))
    for (const nlohmann::json& e : s["exceedance"])
      ex.push_back({e.value("quantity", std::string()), format_value(json_number(e, "limit")),
                    std::to_string(e.value("count", 0)) + " / " + std::to_string(e.value("of", 0)),
                    format_value(json_number(e, "probability")),
                    format_value(json_number(e, "wilson_low")) + " - " +
                        format_value(json_number(e, "wilson_high")),
                    format_value(json_number(e, "clopper_pearson_low")) + " - " +
                        format_value(json_number(e, "clopper_pearson_high"))});
  page.paragraph("Probability of exceeding each limit, with its " +
                 format_value(100 * json_number(s, "confidence")) +
                 " % confidence interval (Wilson score; Clopper-Pearson exact).");
  page.table("uq-exceedance-table",
             {"quantity", "limit", "exceeded", "probability", "Wilson interval",
              "Clopper-Pearson interval"},
             ex, 1);
}

void add_distribution_figures(const nlohmann::json& s, const SampleTable& t,
                              const std::vector<std::size_t>& rows, ReportHtml& page) {
  std::vector<ReportFigure> figures;
  const struct {
    const char* column;
    const char* tag;
    const char* label;
  } strains[] = {{"max_tensile_strain", "tensile", "largest tensile strain (%)"},
                 {"max_compressive_strain", "compressive", "largest compressive strain (%)"}};
  for (const auto& q : strains) {
    const std::vector<double> x = pick(t.column(q.column), rows, 100.0);
    std::vector<double> limits = limits_of(s, q.column);
    for (double& l : limits) l *= 100.0;
    double top = 0.0;
    Series h = histogram(x, "samples per bin", 0, top);
    SvgPlot hist(std::string("plot-uq-histogram-") + q.tag,
                 std::string("Histogram of the ") + q.label, q.label, "samples per bin");
    hist.y_include_zero();
    hist.add(h);
    mark_limits(hist, limits, std::max(top, 1.0));
    figures.push_back({hist.svg(), std::string("Histogram of the ") + q.label + " over " +
                                       std::to_string(x.size()) +
                                       " finished samples; dashed: the study's limits."});
    SvgPlot cdf(std::string("plot-uq-cdf-") + q.tag, std::string("Empirical CDF of the ") + q.label,
                q.label, "P(strain <= x) (-)");
    cdf.y_range(0.0, 1.0);
    cdf.add(empirical_cdf(x, "empirical CDF", 1));
    mark_limits(cdf, limits, 1.0);
    figures.push_back(
        {cdf.svg(), std::string("Empirical CDF of the ") + q.label +
                        "; where it crosses a dashed limit, one minus its height is the "
                        "probability of exceeding the limit."});
  }
  page.section("uq-distributions", "Histograms and empirical CDFs of the strains");
  page.figures(figures);
}

void add_input_figures(const SampleTable& t, const std::vector<std::size_t>& rows,
                       ReportHtml& page) {
  // The inputs are the columns between the bookkeeping columns and the results.
  std::vector<std::string> inputs;
  for (const std::string& n : t.names) {
    if (n == "sample" || n == "ok" || n == "base_row" || n == "variant") continue;
    if (std::any_of(std::begin(kQuantityLabels), std::end(kQuantityLabels),
                    [&n](const auto& q) { return n == q[0]; }))
      continue;
    inputs.push_back(n);
  }
  std::vector<double> governing;
  for (std::size_t r : rows)
    governing.push_back(
        100.0 * std::max(t.column("max_tensile_strain")[r], t.column("max_compressive_strain")[r]));
  std::vector<std::pair<double, std::string>> rho;
  for (const std::string& n : inputs)
    rho.push_back({spearman(pick(t.column(n), rows), governing), n});
  std::stable_sort(rho.begin(), rho.end(), [](const auto& a, const auto& b) {
    const double x = std::isfinite(a.first) ? std::abs(a.first) : -1.0;
    const double y = std::isfinite(b.first) ? std::abs(b.first) : -1.0;
    return x > y;
  });
  page.section("uq-inputs", "Inputs against the governing strain");
  page.paragraph(
      "The governing strain is the larger of the largest tensile and compressive strains of a "
      "sample. The tornado ranks the inputs by Spearman's rank correlation with it (a monotonic "
      "measure; its sign says whether a larger input raises the strain); the scatters show the " +
      std::to_string(std::min(kScatterInputs, rho.size())) + " strongest inputs.");
  std::vector<std::vector<std::string>> table;
  for (const auto& [r, n] : rho) table.push_back({n, format_value(r)});
  page.table("uq-correlation-table", {"input", "rank correlation with the governing strain (-)"},
             table, 1);
  if (rho.empty() || governing.size() < 3) return;
  std::vector<ReportFigure> figures;
  SvgPlot tornado("plot-uq-tornado", "Tornado: rank correlation with the governing strain",
                  "Spearman rank correlation (-)", "input (strongest at the top)");
  tornado.x_range(-1.0, 1.0);
  const std::size_t bars = std::min(kTornadoInputs, rho.size());
  tornado.y_range(0.0, double(bars) + 1.0);
  std::vector<std::pair<double, std::string>> names;  // the inputs on the y axis
  for (std::size_t k = 0; k < bars; ++k) {
    if (!std::isfinite(rho[k].first)) continue;
    const double y = double(bars - k);
    names.push_back({y, rho[k].second});
    tornado.add({rho[k].second + " (" + format_value(rho[k].first) + ")",
                 {0.0, rho[k].first},
                 {y, y},
                 line_style(int(k), false, 10.0)});
  }
  tornado.y_categories(std::move(names));
  figures.push_back({tornado.svg(),
                     "Bars: each input's rank correlation with the governing "
                     "strain, strongest at the top (at most " +
                         std::to_string(kTornadoInputs) + " inputs)."});
  for (std::size_t k = 0; k < std::min(kScatterInputs, rho.size()); ++k) {
    const auto [name, unit] = name_and_unit(rho[k].second);
    LineStyle dots = line_style(int(k));
    dots.line = false;
    dots.markers = true;
    SvgPlot scatter("plot-uq-scatter-" + std::to_string(k), "Governing strain against " + name,
                    name + (unit.empty() ? std::string(" (-)") : " (" + unit + ")"),
                    "governing strain (%)");
    scatter.add({"", pick(t.column(rho[k].second), rows), governing, dots});
    figures.push_back({scatter.svg(), "Each dot one sample; rank correlation " +
                                          format_value(rho[k].first) + "."});
  }
  page.figures(figures);
}

void add_convergence_figures(const nlohmann::json& s, const SampleTable& t,
                             const std::vector<std::size_t>& rows, ReportHtml& page) {
  if (!s.contains("exceedance") || rows.empty()) return;
  const double confidence = json_number(s, "confidence");
  std::vector<ReportFigure> figures;
  int k = 0;
  for (const nlohmann::json& e : s["exceedance"]) {
    const std::string quantity = e.value("quantity", "");
    if (!t.has(quantity)) continue;
    const double limit = e["limit"].get<double>();
    Series p{"estimate", {}, {}, line_style(0)}, lo{"Wilson interval", {}, {}, line_style(0, true)},
        hi{"", {}, {}, line_style(0, true)};
    std::size_t count = 0, n = 0;
    for (std::size_t r : rows) {
      ++n;
      count += t.column(quantity)[r] > limit;
      const uq::Proportion w = uq::wilson_interval(count, n, confidence);
      p.x.push_back(double(n));
      p.y.push_back(w.estimate);
      lo.x.push_back(double(n));
      lo.y.push_back(w.low);
      hi.x.push_back(double(n));
      hi.y.push_back(w.high);
    }
    const std::string what = "P(" + quantity + " > " + format_value(limit) + ")";
    SvgPlot plot("plot-uq-convergence-" + std::to_string(k++), "Convergence of " + what,
                 "number of samples", "exceedance probability (-)");
    plot.y_range(0.0,
                 std::min(1.0, std::max(0.05, 1.1 * *std::max_element(hi.y.begin(), hi.y.end()))));
    plot.add(p).add(lo).add(hi);
    figures.push_back({plot.svg(), "The estimate of " + what +
                                       " after the first n finished samples (in sample order) "
                                       "and its " +
                                       format_value(100 * confidence) +
                                       " % Wilson interval; it ends at the table's value."});
  }
  page.section("uq-convergence", "Convergence of the exceedance probabilities");
  page.figures(figures);
}

void add_sensitivity(const nlohmann::json& s, ReportHtml& page) {
  if (!s.contains("sensitivity")) return;
  const nlohmann::json& g = s["sensitivity"];
  page.section("uq-sensitivity", "Sobol indices of the governing strain");
  page.paragraph(
      "First-order and total Sobol indices of the governing strain for each input "
      "group (" +
      g.value("estimators", std::string()) + "), over " + std::to_string(g.value("base_rows", 0)) +
      " base rows, with " + format_value(100 * json_number(g, "confidence")) +
      " % bootstrap intervals." +
      (g.contains("note") ? " " + g["note"].get<std::string>() : std::string()));
  std::vector<std::vector<std::string>> rows;
  Series first{"first order", {}, {}, line_style(0)}, total{"total", {}, {}, line_style(1)};
  first.style.line = total.style.line = false;
  first.style.markers = total.style.markers = true;
  Series first_bar{"", {}, {}, line_style(0, false, 1.4)},
      total_bar{"", {}, {}, line_style(1, false, 1.4)};
  std::size_t k = 0;
  for (const nlohmann::json& e : g["indices"]) {
    rows.push_back({e.value("group", std::string()), format_value(json_number(e, "first")),
                    format_value(json_number(e, "first_low")) + " - " +
                        format_value(json_number(e, "first_high")),
                    format_value(json_number(e, "total")),
                    format_value(json_number(e, "total_low")) + " - " +
                        format_value(json_number(e, "total_high"))});
    const double x = double(++k);
    first.x.push_back(x - 0.1);
    first.y.push_back(json_number(e, "first"));
    total.x.push_back(x + 0.1);
    total.y.push_back(json_number(e, "total"));
    for (auto [bar, dx, lo, hi] : {std::tuple{&first_bar, -0.1, "first_low", "first_high"},
                                   std::tuple{&total_bar, 0.1, "total_low", "total_high"}}) {
      bar->x.insert(bar->x.end(), {x + dx, x + dx, kNaN});
      bar->y.insert(bar->y.end(), {json_number(e, lo), json_number(e, hi), kNaN});
    }
  }
  page.table("uq-sobol-table", {"input group", "first order", "interval", "total", "interval"},
             rows, 1);
  if (k == 0) return;
  SvgPlot plot("plot-uq-sobol", "Sobol indices with bootstrap intervals",
               "input group (numbered as in the table, 1 first)", "Sobol index (-)");
  plot.x_range(0.5, double(k) + 0.5);
  plot.y_include_zero();
  plot.add(first).add(total).add(first_bar).add(total_bar);
  page.figures({{plot.svg(),
                 "Dots: the estimates; vertical lines: their bootstrap intervals "
                 "(first order left, total right of each group's number)."}});
}

}  // namespace

bool is_uq_directory(const fs::path& dir) {
  std::ifstream in(dir / "summary.json", std::ios::binary);
  if (!in) return false;
  const nlohmann::json s = nlohmann::json::parse(in, nullptr, false);
  return !s.is_discarded() && s.is_object() && s.value("kind", "") == "uq_study";
}

std::string uq_report_html(const fs::path& dir) {
  const fs::path summary_file = dir / "summary.json";
  const nlohmann::json s =
      nlohmann::json::parse(read_run_file(summary_file, "the study's file"), nullptr, false);
  if (s.is_discarded() || !s.is_object())
    throw core::InputError({summary_file.string(), 0, 0}, "", "summary.json is not a JSON object");
  const SampleTable t = read_samples(dir / "samples.csv");
  const std::vector<std::size_t> rows = finished_rows(t);
  const std::string title = s.value("title", std::string());
  ReportHtml page("aspi report: " + dir.filename().string(),
                  title + (title.empty() ? "" : " \u2014 ") + "probabilistic pipeline study");
  add_tables(s, page);
  if (!rows.empty()) {
    add_distribution_figures(s, t, rows, page);
    add_input_figures(t, rows, page);
    add_convergence_figures(s, t, rows, page);
  }
  add_sensitivity(s, page);
  if (s.contains("failed_samples") && !s["failed_samples"].empty()) {
    std::vector<std::vector<std::string>> failed;
    for (const nlohmann::json& f : s["failed_samples"])
      failed.push_back({std::to_string(f.value("sample", 0)), f.value("reason", std::string())});
    page.section("uq-failed", "Failed samples");
    page.table("uq-failed-table", {"sample", "why"}, failed, 1);
  }
  std::error_code ec;
  const fs::path study = s.value("study", std::string());
  if (!study.empty() && fs::exists(study, ec)) {
    page.section("uq-study", "The study file");
    page.preformatted("uq-study-text", read_run_file(study, "the study's file"));
  }
  RunData run;
  run.dir = dir;
  run.summary = s;
  add_summary_section(run, page);
  page.footer("Written by aspi " ASPI_VERSION " from " + dir.string() +
              " (summary.json and samples.csv). The plots are inline SVG drawn by aspi's own "
              "small SVG writer (src/app/svg_plot.cpp).");
  return page.str();
}

}  // namespace aspi::report
