// Element-test report sections: the plots an engineer draws for pull-out and direct-shear tests.
#include "report/report_element.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "report/report_common.hpp"
#include "report/svg_plot.hpp"

namespace aspi::report {

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

LineStyle points_style(int k) {
  LineStyle s = line_style(k);
  s.line = false;
  return s;
}

/// {aspi, measured, unit} rows of the main-results table; a row is kept when aspi has the value.
struct MainRow {
  std::string label;
  std::string key;           ///< summary key
  std::string measured_key;  ///< key in summary["measured"] ("" for none)
};

void add_main_table(const RunData& run, const std::vector<MainRow>& spec, ReportHtml& page) {
  const nlohmann::json measured =
      run.summary.contains("measured") ? run.summary["measured"] : nlohmann::json::object();
  std::vector<std::vector<std::string>> rows;
  for (const MainRow& r : spec) {
    const double value = json_number(run.summary, r.key);
    if (!std::isfinite(value)) continue;
    const double m = r.measured_key.empty() ? NAN : json_number(measured, r.measured_key);
    rows.push_back({r.label, format_value(value), format_value(m), name_and_unit(r.key).second});
  }
  page.table("main-results", {"quantity", "aspi", "measured", "unit"}, rows, 1);
}

/// The Mohr-Coulomb line tau = c + sigma tan(delta) over [0, sigma_max], both signs when the
/// path reverses.
void add_envelope(SvgPlot& plot, const std::string& label, double delta_deg, double c_kPa,
                  double sigma_max, bool both_signs, int colour) {
  if (!std::isfinite(delta_deg)) return;
  const double c = std::isfinite(c_kPa) ? c_kPa : 0.0;
  const double t = std::tan(delta_deg * kDeg);
  plot.add({label + " (" + format_value(delta_deg) + " deg)",
            {0.0, sigma_max},
            {c, c + sigma_max * t},
            line_style(colour, true, 1.2)});
  if (both_signs)
    plot.add({"", {0.0, sigma_max}, {-c, -(c + sigma_max * t)}, line_style(colour, true, 1.2)});
}

/// Stress path in the (sigma, tau) plane with the interface envelopes; the axes cover the path
/// and the envelopes at the largest stress.
std::string stress_path_svg(const std::string& id, const std::string& title,
                            const std::string& x_label, const std::string& y_label,
                            const std::vector<double>& sigma, const std::vector<double>& tau,
                            const RunData& run) {
  const nlohmann::json& model =
      run.inputs.contains("interface") ? run.inputs["interface"] : nlohmann::json::object();
  const double delta_peak = json_number(model, "delta_peak_deg");
  const double delta_cs = json_number(model, "delta_cs_deg");
  const double c_int = json_number(model, "c_int_kPa");
  double sigma_max = 0.0, tau_min = 0.0, tau_max = 0.0;
  for (std::size_t i = 0; i < std::min(sigma.size(), tau.size()); ++i) {
    sigma_max = std::max(sigma_max, sigma[i]);
    tau_min = std::min(tau_min, tau[i]);
    tau_max = std::max(tau_max, tau[i]);
  }
  const double x_hi = nice_range(0.0, sigma_max > 0.0 ? sigma_max : 1.0).second;
  const bool reverses = tau_min < -0.05 * std::max(tau_max, 1e-12);
  double envelope_top = 0.0;
  for (double d : {delta_peak, delta_cs})
    if (std::isfinite(d))
      envelope_top =
          std::max(envelope_top, (std::isfinite(c_int) ? c_int : 0.0) + x_hi * std::tan(d * kDeg));
  const double y_hi = std::max(tau_max, envelope_top);
  const double y_lo = reverses ? -std::max(-tau_min, envelope_top) : 0.0;
  SvgPlot plot(id, title, x_label, y_label);
  plot.x_range(0.0, x_hi);
  const auto y = nice_range(y_lo, y_hi > y_lo ? y_hi : y_lo + 1.0);
  plot.y_range(y.first, y.second);
  plot.add({"stress path", sigma, tau, line_style(0)});
  add_envelope(plot, "peak envelope tan(delta_peak)", delta_peak, c_int, x_hi, reverses, 1);
  add_envelope(plot, "critical envelope tan(delta_cs)", delta_cs, c_int, x_hi, reverses, 2);
  return plot.svg();
}

/// Key steps for the pressure distribution: start, peak of the first pull, end of the first pull
/// (or 20 mm into it), and the end of the run.
struct KeyStep {
  std::size_t row;
  std::string label;
};

std::vector<KeyStep> key_steps(const std::vector<double>& u, const std::vector<double>& T) {
  std::vector<KeyStep> steps;
  if (u.empty()) return steps;
  const std::size_t pull_end = first_pull_end(u);
  std::size_t peak = 0;
  for (std::size_t i = 0; i <= pull_end; ++i)
    if (T[i] > T[peak]) peak = i;
  std::size_t residual = pull_end;
  for (std::size_t i = peak; i <= pull_end; ++i)
    if (u[i] >= 20.0) {
      residual = i;
      break;
    }
  auto add = [&](std::size_t row, const std::string& what) {
    for (const KeyStep& k : steps)
      if (k.row == row) return;
    steps.push_back({row, what + ", u = " + format_value(u[row]) + " mm"});
  };
  add(0, "start");
  add(peak, "peak T_1");
  add(residual, pull_end == u.size() - 1 ? "residual" : "end of first pull");
  add(u.size() - 1, "end of run");
  return steps;
}

std::string pressure_polar_svg(const RunData& run) {
  const HistoryTable& h = run.history;
  const std::vector<double>& u = h.column("displacement_mm");
  const std::vector<double>& T = h.column("force_kN_per_m");
  // Five points from the crown (0) to the invert (180 deg), mirrored onto the other side.
  const char* names[] = {"crown", "shoulder", "springline", "haunch", "invert"};
  std::vector<const std::vector<double>*> p;
  for (const char* n : names) p.push_back(&h.column(std::string(n) + "_pressure_kPa"));
  SvgPolarPlot plot("plot-contact-pressure", "Contact pressure around the pipe",
                    "net contact pressure (kPa)");
  plot.size(540);
  const double angles_deg[] = {0, 45, 90, 135, 180};
  for (int k = 0; k < 5; ++k) {
    plot.angle_label(angles_deg[k] * kDeg, names[k]);
    if (k > 0 && k < 4) plot.angle_label(-angles_deg[k] * kDeg, names[k]);
  }
  int colour = 0;
  for (const KeyStep& s : key_steps(u, T)) {
    PolarSeries series;
    series.label = s.label;
    for (int k = 0; k < 8; ++k) {
      const int point = k <= 4 ? k : 8 - k;  // 225 deg is the haunch again, ...
      series.theta_rad.push_back(k * 45.0 * kDeg);
      series.r.push_back((*p[static_cast<std::size_t>(point)])[s.row]);
    }
    series.style = line_style(colour++);
    series.style.markers = true;
    plot.add(series);
  }
  return plot.svg();
}

}  // namespace

void add_pullout_sections(const RunData& run, ReportHtml& page) {
  const HistoryTable& h = run.history;
  const std::vector<double>& u = h.column("displacement_mm");
  const std::vector<double>& T = h.column("force_kN_per_m");
  page.section("results", "Main results");
  add_main_table(
      run,
      {{"peak resistance T_1 (first pull)", "peak_resistance_kN_per_m", "peak_resistance_kN_per_m"},
       {"critical displacement u_c (Audibert-Nyman)", "critical_displacement_mm",
        "critical_displacement_mm"},
       {"residual resistance", "residual_resistance_kN_per_m", "residual_resistance_kN_per_m"},
       {"settlement at the end (down +)", "final_settlement_mm", "settlement_mm"},
       {"degradation factor T_u/T_1", "degradation_factor", "degradation_factor"},
       {"post-cyclic factor T_p/T_1", "post_cyclic_factor", "post_cyclic_factor"},
       {"nominal pressure sigma_c'", "nominal_pressure_kPa", ""},
       {"initial mean contact pressure", "initial_mean_contact_pressure_kPa", ""},
       {"CNS stiffness 4G/D", "k_cns_kPa_per_mm", ""},
       {"K0", "K0", ""}},
      page);

  std::vector<ReportFigure> figures;
  {
    SvgPlot plot("plot-force-displacement", "Axial resistance against displacement",
                 "pipe displacement u (mm)", "axial resistance T (kN/m)");
    plot.y_include_zero().add({"aspi", u, T, line_style(0)});
    const nlohmann::json measured =
        run.summary.contains("measured") ? run.summary["measured"] : nlohmann::json::object();
    const double T_meas = json_number(measured, "peak_resistance_kN_per_m");
    const double u_min = *std::min_element(u.begin(), u.end());
    const double u_max = *std::max_element(u.begin(), u.end());
    if (std::isfinite(T_meas))
      plot.add({"measured peak T_1", {u_min, u_max}, {T_meas, T_meas}, line_style(1, true, 1.2)});
    const double u_c = json_number(run.summary, "critical_displacement_mm");
    const double T_1 = json_number(run.summary, "peak_resistance_kN_per_m");
    if (std::isfinite(u_c) && std::isfinite(T_1))
      plot.add(
          {"aspi u_c (Audibert-Nyman secant)", {0.0, u_c}, {0.0, T_1}, line_style(3, true, 1.2)});
    figures.push_back({plot.svg(),
                       "Axial resistance per metre of pipe against the pipe "
                       "displacement (pull +). The secant through 70 % of the peak "
                       "meets T_1 at u_c (Audibert and Nyman 1977)."});
  }
  figures.push_back(
      {stress_path_svg("plot-stress-path", "Stress path at the interface",
                       "mean net contact pressure (kPa)", "mean shear stress (kPa)",
                       h.column("mean_contact_pressure_kPa"), h.column("mean_shear_stress_kPa"),
                       run),
       "Mean contact pressure against mean shear stress over the run, with the peak and "
       "critical-state envelopes tau = c_int + sigma tan(delta) of the interface model."});
  figures.push_back({pressure_polar_svg(run),
                     "Net contact pressure at the five points of the section (crown to invert), "
                     "mirrored about the vertical axis, at key displacements."});
  {
    SvgPlot plot("plot-settlement", "Pipe settlement against displacement",
                 "pipe displacement u (mm)", "settlement (mm, down +)");
    plot.y_include_zero().add({"aspi", u, h.column("settlement_mm"), line_style(0)});
    figures.push_back({plot.svg(), "Vertical movement of the pipe during the test (down +)."});
  }

  const nlohmann::json cycles =
      run.summary.contains("cycles") ? run.summary["cycles"] : nlohmann::json::array();
  if (cycles.is_array() && !cycles.empty()) {
    std::vector<double> k, loading, unloading, ratio;
    const double T_1 = json_number(run.summary, "peak_resistance_kN_per_m");
    for (const nlohmann::json& c : cycles) {
      k.push_back(json_number(c, "cycle"));
      loading.push_back(json_number(c, "loading_peak_kN_per_m"));
      unloading.push_back(json_number(c, "unloading_peak_kN_per_m"));
      ratio.push_back(loading.back() / T_1);
    }
    LineStyle marked = line_style(0);
    marked.markers = true;
    LineStyle marked_2 = line_style(1);
    marked_2.markers = true;
    SvgPlot peaks("plot-cycle-peaks", "Peak resistance per cycle", "cycle k",
                  "peak resistance (kN/m)");
    peaks.y_include_zero()
        .add({"loading (pull) peak", k, loading, marked})
        .add({"unloading (push) peak, magnitude", k, unloading, marked_2});
    figures.push_back({peaks.svg(), "Largest pull and push force of each two-way cycle."});
    SvgPlot degradation("plot-degradation", "Degradation curve T_k/T_1", "cycle k", "T_k/T_1 (-)");
    degradation.y_include_zero().add({"aspi T_k/T_1", k, ratio, marked});
    const nlohmann::json measured =
        run.summary.contains("measured") ? run.summary["measured"] : nlohmann::json::object();
    const double d_meas = json_number(measured, "degradation_factor");
    if (std::isfinite(d_meas))
      degradation.add({"measured T_u/T_1", {k.back()}, {d_meas}, points_style(1)});
    figures.push_back({degradation.svg(),
                       "Loading peak of cycle k over the first-pull peak T_1; "
                       "the last cycle's value is T_u/T_1."});
  }
  page.section("plots", "Plots");
  page.figures(figures);

  if (cycles.is_array() && !cycles.empty()) {
    page.section("cycles", "Cycles");
    std::vector<std::vector<std::string>> rows;
    for (const nlohmann::json& c : cycles)
      rows.push_back({format_value(json_number(c, "cycle")),
                      format_value(json_number(c, "loading_peak_kN_per_m")),
                      format_value(json_number(c, "unloading_peak_kN_per_m"))});
    page.table("cycles-table", {"cycle", "loading peak (kN/m)", "unloading peak (kN/m)"}, rows, 0);
  }
}

void add_direct_shear_sections(const RunData& run, ReportHtml& page) {
  const HistoryTable& h = run.history;
  const std::vector<double>& u = h.column("displacement_mm");
  const std::vector<double>& tau = h.column("shear_stress_kPa");
  page.section("results", "Main results");
  add_main_table(run,
                 {{"peak shear stress", "peak_shear_stress_kPa", "peak_shear_stress_kPa"},
                  {"peak friction angle", "peak_friction_angle_deg", "peak_friction_angle_deg"},
                  {"peak stress ratio tau/sigma_n", "peak_stress_ratio", ""},
                  {"slip at the peak", "displacement_at_peak_mm", ""},
                  {"final shear stress", "final_shear_stress_kPa", ""},
                  {"final normal stress", "final_normal_stress_kPa", ""},
                  {"final friction angle", "final_friction_angle_deg", ""},
                  {"final normal displacement (dilation +)", "final_normal_displacement_mm", ""},
                  {"largest dilation", "max_dilation_mm", ""},
                  {"initial normal stress", "initial_normal_stress_kPa", ""},
                  {"CNS stiffness", "k_cns_kPa_per_mm", ""}},
                 page);
  std::vector<ReportFigure> figures;
  {
    SvgPlot plot("plot-shear-stress", "Shear stress against slip", "slip u (mm)",
                 "shear stress tau (kPa)");
    plot.y_include_zero().add({"aspi", u, tau, line_style(0)});
    figures.push_back({plot.svg(), "Interface shear stress against the tangential slip."});
  }
  {
    SvgPlot plot("plot-normal-displacement", "Normal displacement against slip", "slip u (mm)",
                 "normal displacement v (mm, dilation +)");
    plot.y_include_zero().add({"aspi", u, h.column("normal_displacement_mm"), line_style(0)});
    figures.push_back({plot.svg(), "Opening of the interface: dilation +, contraction -."});
  }
  figures.push_back({stress_path_svg("plot-stress-path", "Stress path at the interface",
                                     "normal stress sigma_n (kPa)", "shear stress tau (kPa)",
                                     h.column("normal_stress_kPa"), tau, run),
                     "Normal stress against shear stress with the peak and critical-state "
                     "envelopes of the interface model (CNL: a vertical path)."});
  if (h.has("void_ratio")) {
    SvgPlot plot("plot-void-ratio", "Void ratio of the shear band", "slip u (mm)",
                 "void ratio e (-)");
    plot.add({"aspi", u, h.column("void_ratio"), line_style(0)});
    figures.push_back({plot.svg(), "Void ratio of the interface shear band."});
  }
  page.section("plots", "Plots");
  page.figures(figures);
}

}  // namespace aspi::report
