// Pipeline report sections: what a pipeline engineer draws from summary.json, history.csv,
// profiles.csv and envelopes.csv.
#include "report/report_pipeline.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "report/report_common.hpp"
#include "report/svg_plot.hpp"

namespace aspi::report {

namespace {

constexpr std::size_t kMaxProfileSteps = 6;  // curves per along-the-pipe plot

LineStyle marked(int k) {
  LineStyle s = line_style(k);
  s.markers = true;
  return s;
}

/// A CSV table of the run directory, or nothing when the file is absent.
std::optional<HistoryTable> read_table(const RunData& run, const std::string& name) {
  std::ifstream in(run.dir / name, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  return HistoryTable::parse(text.str(), (run.dir / name).string());
}

/// The rows of profiles.csv of one step.
struct ProfileStep {
  int step = 0;
  std::string label;
  std::vector<std::size_t> rows;
};

/// The steps of profiles.csv, at most kMaxProfileSteps of them spread evenly, first and last
/// always kept.
std::vector<ProfileStep> profile_steps(const HistoryTable& p, const RunData& run) {
  std::vector<ProfileStep> all;
  const std::vector<double>& step = p.column("step");
  const std::vector<double>& stage = p.column("stage");
  const std::vector<double>& cycle = p.column("cycle");
  const std::vector<double>& lambda = p.column("load_factor");
  for (std::size_t i = 0; i < step.size(); ++i) {
    if (all.empty() || all.back().step != static_cast<int>(step[i])) {
      ProfileStep s;
      s.step = static_cast<int>(step[i]);
      s.label = "step " + std::to_string(s.step) + " (stage " + format_value(stage[i]);
      if (cycle[i] > 0) s.label += ", cycle " + format_value(cycle[i]);
      if (lambda[i] < 1.0) s.label += ", load factor " + format_value(lambda[i]);
      s.label += ")";
      all.push_back(s);
    }
    all.back().rows.push_back(i);
  }
  (void)run;
  if (all.size() <= kMaxProfileSteps) return all;
  std::vector<ProfileStep> chosen;
  for (std::size_t k = 0; k < kMaxProfileSteps; ++k)
    chosen.push_back(all[k * (all.size() - 1) / (kMaxProfileSteps - 1)]);
  return chosen;
}

std::vector<double> pick(const std::vector<double>& column, const std::vector<std::size_t>& rows) {
  std::vector<double> v;
  v.reserve(rows.size());
  for (std::size_t i : rows) v.push_back(column[i]);
  return v;
}

bool any_nonzero(const std::vector<double>& v) {
  return std::any_of(v.begin(), v.end(), [](double x) { return std::abs(x) > 0.0; });
}

/// A plot of `column` along the chainage at the chosen steps.
SvgPlot along_plot(const std::string& id, const std::string& title, const std::string& y_label,
                   const HistoryTable& p, const std::vector<ProfileStep>& steps,
                   const std::string& column) {
  SvgPlot plot(id, title, "chainage x (m)", y_label);
  plot.y_include_zero();
  int k = 0;
  for (const ProfileStep& s : steps)
    plot.add({s.label, pick(p.column("chainage_m"), s.rows), pick(p.column(column), s.rows),
              line_style(k++)});
  return plot;
}

std::string number_or_dash(const nlohmann::json& s, const std::string& key) {
  return format_value(json_number(s, key));
}

void add_main_table(const RunData& run, ReportHtml& page) {
  const nlohmann::json& s = run.summary;
  struct Row {
    const char* label;
    const char* key;
    const char* unit;
  };
  const Row rows[] = {
      {"largest tensile axial strain (mechanical, extreme fibre)", "max_tensile_axial_strain",
       "m/m"},
      {"largest compressive axial strain (mechanical, extreme fibre)",
       "max_compressive_axial_strain", "m/m"},
      {"largest axial force (tension +)", "max_axial_force_kN", "kN"},
      {"smallest axial force (compression -)", "min_axial_force_kN", "kN"},
      {"largest von Mises stress", "max_von_mises_stress_MPa", "MPa"},
      {"largest bending strain", "max_bending_strain", "m/m"},
      {"largest start-end axial displacement", "max_abs_start_axial_displacement_mm", "mm"},
      {"largest end-end axial displacement", "max_abs_end_axial_displacement_mm", "mm"},
  };
  std::vector<std::vector<std::string>> table;
  for (const Row& r : rows) {
    if (!s.contains(r.key)) continue;
    const std::string k = r.key;
    std::string when = "step " + number_or_dash(s, k + "_step");
    if (s.contains(k + "_stage") && s[k + "_stage"].is_string())
      when += " (" + s[k + "_stage"].get<std::string>() + ")";
    if (json_number(s, k + "_cycle") > 0) when += ", cycle " + number_or_dash(s, k + "_cycle");
    table.push_back(
        {r.label, number_or_dash(s, k), r.unit, number_or_dash(s, k + "_chainage_m"), when});
  }
  table.push_back({"final start-end axial displacement",
                   number_or_dash(s, "start_axial_displacement_mm"), "mm", "0", "end of run"});
  table.push_back({"final end-end axial displacement",
                   number_or_dash(s, "end_axial_displacement_mm"), "mm",
                   format_value(json_number(s, "length_m")), "end of run"});
  page.table("main-results", {"quantity", "value", "unit", "chainage (m)", "when"}, table, 1);
  if (s.contains("cyclic_response")) {
    page.paragraph(
        "Cyclic response over " + number_or_dash(s, "cycle_count") +
        " cycles: " + s["cyclic_response"].get<std::string>() + "; walking in the last cycle " +
        number_or_dash(s, "walking_per_cycle_mm") + " mm (" +
        (s.contains("cyclic_response_criterion") ? s["cyclic_response_criterion"].get<std::string>()
                                                 : std::string()) +
        ").");
  }
}

void add_strain_checks(const RunData& run, ReportHtml& page) {
  if (!run.summary.contains("strain_checks")) return;
  const nlohmann::json& c = run.summary["strain_checks"];
  auto text = [&](const char* key) {
    return c.contains(key) && c[key].is_string() ? c[key].get<std::string>() : std::string("-");
  };
  std::vector<std::vector<std::string>> rows;
  if (c.contains("tensile_strain_limit"))
    rows.push_back({"tension", format_value(json_number(c, "tensile_strain_limit")),
                    format_value(json_number(run.summary, "max_tensile_axial_strain")),
                    format_value(json_number(c, "tensile_utilisation")),
                    format_value(json_number(c, "tensile_utilisation_chainage_m")),
                    text("tensile_strain_limit_source")});
  else
    rows.push_back({"tension", "-",
                    format_value(json_number(run.summary, "max_tensile_axial_strain")), "-", "-",
                    text("tensile_strain_limit_source")});
  rows.push_back({"compression", format_value(json_number(c, "compressive_strain_limit")),
                  format_value(json_number(run.summary, "max_compressive_axial_strain")),
                  format_value(json_number(c, "compressive_utilisation")),
                  format_value(json_number(c, "compressive_utilisation_chainage_m")),
                  text("compressive_strain_limit_source")});
  page.section("strain-checks", "Strain checks");
  const bool pass = c.contains("strain_checks_pass") && c["strain_checks_pass"].is_boolean() &&
                    c["strain_checks_pass"].get<bool>();
  page.paragraph("Largest utilisation " + format_value(json_number(c, "max_utilisation")) + ": " +
                 (pass ? "the strain checks pass." : "the strain checks FAIL.") +
                 " Strains are mechanical (total less the free strain alpha dT - nu sigma_h / E) "
                 "at the extreme fibre; each step is checked against the limit at its own "
                 "pressure.");
  page.table("strain-checks-table",
             {"check", "limit (m/m)", "extreme strain (m/m)", "utilisation (-)", "chainage (m)",
              "limit from"},
             rows, 1);
}

}  // namespace

void add_pipeline_sections(const RunData& run, ReportHtml& page) {
  page.section("results", "Main results");
  add_main_table(run, page);
  add_strain_checks(run, page);

  std::vector<ReportFigure> figures;
  const std::optional<HistoryTable> profiles = read_table(run, "profiles.csv");
  const std::optional<HistoryTable> envelopes = read_table(run, "envelopes.csv");
  if (profiles && profiles->rows() > 0) {
    const HistoryTable& p = *profiles;
    const std::vector<ProfileStep> steps = profile_steps(p, run);
    {
      SvgPlot plot = along_plot("plot-axial-force", "Axial force along the pipe",
                                "axial force N (kN, tension +)", p, steps, "axial_force_kN");
      if (envelopes) {
        plot.add({"envelope over the run", envelopes->column("chainage_m"),
                  envelopes->column("max_axial_force_kN"), line_style(7, true, 1.2)});
        plot.add({"", envelopes->column("chainage_m"), envelopes->column("min_axial_force_kN"),
                  line_style(7, true, 1.2)});
      }
      figures.push_back({plot.svg(),
                         "Axial force along the chainage at the chosen steps (profiles.csv), with "
                         "the largest and smallest force of every node over the whole run."});
    }
    {
      SvgPlot plot = along_plot("plot-axial-strain", "Axial strain along the pipe",
                                "mechanical axial strain (m/m, tension +)", p, steps,
                                "mechanical_axial_strain");
      if (envelopes) {
        plot.add({"extreme fibre envelope", envelopes->column("chainage_m"),
                  envelopes->column("max_mechanical_strain"), line_style(7, true, 1.2)});
        plot.add({"", envelopes->column("chainage_m"), envelopes->column("min_mechanical_strain"),
                  line_style(7, true, 1.2)});
      }
      figures.push_back({plot.svg(),
                         "Centreline axial strain less the free strain alpha dT - nu sigma_h / E "
                         "at the chosen steps; dashed: the extreme-fibre envelope (with bending) "
                         "over the run."});
    }
    figures.push_back({along_plot("plot-axial-displacement", "Axial displacement along the pipe",
                                  "axial displacement u_x (mm)", p, steps, "ux_mm")
                           .svg(),
                       "Axial pipe displacement along the chainage at the chosen steps."});
    if (any_nonzero(p.column("uy_mm")) || any_nonzero(p.column("uz_mm"))) {
      const ProfileStep& last = steps.back();
      SvgPlot plot("plot-transverse-displacement", "Lateral and vertical displacement",
                   "chainage x (m)", "displacement (mm)");
      plot.y_include_zero()
          .add({"lateral u_y, " + last.label, pick(p.column("chainage_m"), last.rows),
                pick(p.column("uy_mm"), last.rows), line_style(0)})
          .add({"vertical u_z, " + last.label, pick(p.column("chainage_m"), last.rows),
                pick(p.column("uz_mm"), last.rows), line_style(1)});
      figures.push_back({plot.svg(), "Transverse pipe displacement at the last chosen step."});
    }
    {
      const ProfileStep& last = steps.back();
      SvgPlot plot("plot-ground-movement", "Ground movement along the pipe", "chainage x (m)",
                   "ground displacement (mm)");
      plot.y_include_zero();
      const char* names[3] = {"ground_ux_mm", "ground_uy_mm", "ground_uz_mm"};
      const char* labels[3] = {"axial", "lateral", "vertical"};
      bool any = false;
      for (int c = 0; c < 3; ++c) {
        const std::vector<double> g = pick(p.column(names[c]), last.rows);
        if (!any_nonzero(g) && !(c == 2 && !any)) continue;
        any = true;
        plot.add({std::string(labels[c]) + ", " + last.label,
                  pick(p.column("chainage_m"), last.rows), g, line_style(c)});
      }
      figures.push_back(
          {plot.svg(), any_nonzero(p.column("ground_ux_mm")) ||
                               any_nonzero(p.column("ground_uy_mm")) ||
                               any_nonzero(p.column("ground_uz_mm"))
                           ? "Ground displacement applied at the far end of the soil springs "
                             "at the last chosen step."
                           : "This case moves no ground: the ground displacement is zero "
                             "everywhere."});
    }
  }
  if (envelopes && envelopes->rows() > 0) {
    const HistoryTable& e = *envelopes;
    SvgPlot plot("plot-utilisation", "Utilisation of the strain limits", "chainage x (m)",
                 "utilisation (-)");
    const std::vector<double>& x = e.column("chainage_m");
    plot.y_include_zero().add(
        {"compressive", x, e.column("compressive_utilisation"), line_style(0)});
    const bool tensile = run.summary.contains("strain_checks") &&
                         run.summary["strain_checks"].contains("tensile_strain_limit");
    if (tensile) plot.add({"tensile", x, e.column("tensile_utilisation"), line_style(1)});
    plot.add({"limit", {x.front(), x.back()}, {1.0, 1.0}, line_style(3, true, 1.2)});
    figures.push_back(
        {plot.svg(), std::string("Largest utilisation of every node over the run: compressive "
                                 "strain over its limit (summary: strain_checks)") +
                         (tensile ? ", tensile strain over the tensile limit." : ".")});
  }
  {
    const HistoryTable& h = run.history;
    if (h.has("step") && h.has("max_axial_force_kN")) {
      SvgPlot plot("plot-history", "Axial force extremes against the step", "step",
                   "axial force (kN)");
      plot.y_include_zero()
          .add({"largest", h.column("step"), h.column("max_axial_force_kN"), line_style(1)})
          .add({"smallest", h.column("step"), h.column("min_axial_force_kN"), line_style(0)});
      figures.push_back({plot.svg(),
                         "Largest and smallest axial force of the pipe at every "
                         "converged increment (history.csv)."});
    }
  }

  const nlohmann::json cycles =
      run.summary.contains("cycles") ? run.summary["cycles"] : nlohmann::json::array();
  if (cycles.is_array() && !cycles.empty()) {
    std::vector<double> k, e_t, e_c, n_max, n_min, u_end, u_start, walk;
    for (const nlohmann::json& c : cycles) {
      k.push_back(json_number(c, "cycle"));
      e_t.push_back(json_number(c, "max_tensile_axial_strain"));
      e_c.push_back(json_number(c, "max_compressive_axial_strain"));
      n_max.push_back(json_number(c, "max_axial_force_kN"));
      n_min.push_back(json_number(c, "min_axial_force_kN"));
      u_end.push_back(json_number(c, "end_axial_displacement_mm"));
      u_start.push_back(json_number(c, "start_axial_displacement_mm"));
      walk.push_back(json_number(c, "max_displacement_change_mm"));
    }
    SvgPlot strain("plot-cycle-strain", "Peak strain per cycle", "cycle k",
                   "mechanical axial strain (m/m)");
    strain.y_include_zero()
        .add({"largest tensile", k, e_t, marked(1)})
        .add({"largest compressive", k, e_c, marked(0)});
    figures.push_back({strain.svg(), "Extreme mechanical strains within each load cycle."});
    SvgPlot force("plot-cycle-force", "Peak axial force per cycle", "cycle k", "axial force (kN)");
    force.y_include_zero()
        .add({"largest", k, n_max, marked(1)})
        .add({"smallest", k, n_min, marked(0)});
    figures.push_back({force.svg(), "Extreme axial forces within each load cycle."});
    SvgPlot ends("plot-cycle-walking", "End displacement and walking per cycle", "cycle k",
                 "displacement (mm)");
    ends.y_include_zero()
        .add({"end-end u_x at the cycle end", k, u_end, marked(0)})
        .add({"start-end u_x at the cycle end", k, u_start, marked(2)})
        .add({"largest displacement change in the cycle", k, walk, marked(3)});
    figures.push_back({ends.svg(),
                       "Axial displacement of both pipe ends at the end of every cycle and the "
                       "largest displacement change of any node over the cycle: a curve that "
                       "flattens shakes down, one that keeps rising ratchets (pipeline "
                       "walking)."});
  }
  page.section("plots", "Plots");
  page.figures(figures);

  if (cycles.is_array() && !cycles.empty()) {
    page.section("cycles", "Cycles");
    std::vector<std::vector<std::string>> rows;
    const std::size_t n = cycles.size();
    for (std::size_t i = 0; i < n; ++i) {
      if (n > 40 && i >= 20 && i + 20 < n) continue;  // first and last twenty of long runs
      const nlohmann::json& c = cycles[i];
      rows.push_back({format_value(json_number(c, "cycle")),
                      format_value(json_number(c, "max_tensile_axial_strain")),
                      format_value(json_number(c, "max_compressive_axial_strain")),
                      format_value(json_number(c, "max_axial_force_kN")),
                      format_value(json_number(c, "min_axial_force_kN")),
                      format_value(json_number(c, "end_axial_displacement_mm")),
                      format_value(json_number(c, "end_walking_mm")),
                      format_value(json_number(c, "max_displacement_change_mm"))});
    }
    page.table("cycles-table",
               {"cycle", "max strain (m/m)", "min strain (m/m)", "max N (kN)", "min N (kN)",
                "end u_x (mm)", "end walking (mm)", "max change (mm)"},
               rows, 0);
  }
}

}  // namespace aspi::report
