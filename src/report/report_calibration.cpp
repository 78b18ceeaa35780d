// Writes the calibration report: DIR/calibration.md with SVG plots, curves as CSV, results JSON.
#include "report/report_calibration.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <sstream>

#include "calibration/model_parameters.hpp"
#include "report/svg_plot.hpp"

namespace aspi::report {

namespace {

using calibration::TestOutcome;

std::string f(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

std::vector<double> scaled(const std::vector<double>& v, double s) {
  std::vector<double> o(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) o[i] = v[i] * s;
  return o;
}

double pct(double model, double dem) { return dem != 0.0 ? 100.0 * (model / dem - 1.0) : 0.0; }

/// One plot of a curve kind: DEM seeds (thin), DEM mean, start model (dashed), fitted model.
std::string plot(const TestOutcome& t, const std::string& kind, double f_s) {
  const bool tau = kind == "tau", dil = kind == "dilation";
  const double s = dil ? 1e3 : 1e-3;
  const std::string ylabel =
      tau ? "shear stress tau (kPa)" : (dil ? "dilation v (mm)" : "normal stress sigma_n (kPa)");
  SvgPlot p("cal_" + t.test.name + "_" + kind, t.test.name + ": " + ylabel, "travel (mm)", ylabel);
  p.x_include_zero().y_include_zero();
  auto pick = [&](const calibration::ShearCurve& c) {
    return scaled(tau ? c.tau : (dil ? c.dilation : c.sigma_n), s);
  };
  int k = 0;
  for (const calibration::DemCurve& d : t.dem) {
    std::vector<double> x, y;
    double travel = 0.0;
    for (std::size_t i = 0; i < d.rows.size(); ++i) {
      if (i > 0) travel += std::abs(d.rows[i].displacement - d.rows[i - 1].displacement) / f_s;
      x.push_back(travel * 1e3);
      const auto& r = d.rows[i];
      const double tau_v =
          !t.test.cns && r.sigma_n > 0 ? r.tau * t.test.sigma_n / r.sigma_n : r.tau;
      y.push_back((tau ? tau_v : (dil ? r.dilation / f_s : r.sigma_n)) * s);
    }
    LineStyle st;
    st.color = "#bbbbbb";
    st.width_px = 0.8;
    p.add({k++ == 0 ? "DEM seeds" : "", x, y, st});
  }
  const std::vector<double> x = scaled(t.dem_mean.travel, 1e3);
  LineStyle mean;
  mean.color = "#222222";
  mean.width_px = 2.0;
  p.add({"DEM mean", x, pick(t.dem_mean), mean});
  LineStyle start;
  start.color = palette(1);
  start.dashed = true;
  p.add({"start model", x, pick(t.start_model), start});
  LineStyle fit;
  fit.color = palette(0);
  fit.width_px = 2.0;
  p.add({"fitted model", x, pick(t.fitted), fit});
  return p.svg();
}

std::string curves_csv(const TestOutcome& t) {
  std::ostringstream o;
  o.precision(8);
  o << "travel_mm,displacement_mm,dem_tau_kPa,dem_sigma_n_kPa,dem_dilation_mm,start_tau_kPa,"
       "start_dilation_mm,fitted_tau_kPa,fitted_sigma_n_kPa,fitted_dilation_mm\n";
  for (std::size_t k = 0; k < t.dem_mean.travel.size(); ++k)
    o << t.dem_mean.travel[k] * 1e3 << ',' << t.dem_mean.displacement[k] * 1e3 << ','
      << t.dem_mean.tau[k] * 1e-3 << ',' << t.dem_mean.sigma_n[k] * 1e-3 << ','
      << t.dem_mean.dilation[k] * 1e3 << ',' << t.start_model.tau[k] * 1e-3 << ','
      << t.start_model.dilation[k] * 1e3 << ',' << t.fitted.tau[k] * 1e-3 << ','
      << t.fitted.sigma_n[k] * 1e-3 << ',' << t.fitted.dilation[k] * 1e3 << '\n';
  return o.str();
}

}  // namespace

void write_calibration_report(const io::RunDirectory& dir, const calibration::CalibrationSpec& spec,
                              const calibration::CalibrationResult& r,
                              const std::string& model_file) {
  using calibration::parameter_unit;
  using calibration::to_display_unit;
  std::ostringstream md;
  md << "# Calibration: " << spec.title << "\n\n";
  md << "Spec `" << spec.file.string() << "`, start model `" << spec.start_model.string()
     << "`, fitted model written to `" << model_file << "`. Run " << r.date
     << ", DEM engine commit `" << r.commit << "`. DEM tests: " << r.dem_runs << " run now ("
     << f("%.1f", r.dem_seconds) << " s wall), " << r.dem_reused << " reused from `"
     << spec.store.string() << "`. Fit: " << r.fit.evaluations << " model evaluations, "
     << f("%.1f", r.fit_seconds) << " s.\n\n";
  if (spec.dem.length_scale != 1.0)
    md << "DEM lengths (slip, dilation) are divided by the length scale f_s = "
       << spec.dem.length_scale
       << " of the DEM particles against the model's soil (geometric similarity); CNS "
          "stiffnesses are multiplied by it. Every length below is at the model's scale.\n\n";
  md << "Curves are binned along the travel (cumulative |slip|) in " << spec.fit.points
     << " bins and averaged over the seeds; CNL shear stresses are referred to the nominal "
        "normal stress (tau sigma_n0/sigma_n) to remove the DEM servo's error. Residuals are "
        "normalised by each DEM curve's peak magnitude and weighted (shear stress "
     << spec.fit.shear_stress.weight << ", dilation " << spec.fit.dilation.weight
     << ", CNS normal stress " << spec.fit.normal_stress.weight << ").\n\n";

  md << "## Fitted parameters\n\n| parameter | start | fitted | std. dev. | bounds | unit |\n"
        "|---|---|---|---|---|---|\n";
  for (const auto& q : r.parameters) {
    const std::string& n = q.spec.name;
    md << "| " << n << " | " << f("%.4g", to_display_unit(n, q.spec.start)) << " | "
       << f("%.4g", to_display_unit(n, q.value)) << " | "
       << (std::isfinite(q.std_dev) ? f("%.2g", to_display_unit(n, q.std_dev)) : "unidentifiable")
       << " | [" << f("%.3g", to_display_unit(n, q.spec.lo)) << ", "
       << f("%.3g", to_display_unit(n, q.spec.hi)) << "] | " << parameter_unit(n) << " |\n";
  }
  md << "\nStandard deviations from s^2 (J^T J)^-1 with s^2 = sum r^2/(n - p) at the optimum, "
        "over the parameters not pinned at a bound and with any parameter that has no effect "
        "there held at its fitted value (cost 0.5 sum r^2 = "
     << f("%.5g", r.fit.cost) << ", n = " << r.fit.residuals.size() << ").\n\n";
  md << "Parameters the data do not constrain: ";
  if (r.fit.unconstrained.empty()) md << "none.";
  for (const auto& u : r.fit.unconstrained) md << "\n- " << u;
  md << "\n\nSingular values of the Jacobian (relative parameter changes):";
  for (double s : r.fit.singular_values) md << ' ' << f("%.3g", s);
  md << "; weakest direction:";
  for (std::size_t j = 0; j < r.parameters.size(); ++j)
    md << ' ' << r.parameters[j].spec.name << ' ' << f("%+.2f", r.fit.weakest_direction[j]);
  md << ".\n\n### Correlations\n\n|   |";
  for (const auto& q : r.parameters) md << ' ' << q.spec.name << " |";
  md << "\n|---|";
  for (std::size_t j = 0; j < r.parameters.size(); ++j) md << "---|";
  md << '\n';
  for (std::size_t a = 0; a < r.parameters.size(); ++a) {
    md << "| " << r.parameters[a].spec.name << " |";
    for (std::size_t b = 0; b < r.parameters.size(); ++b)
      md << ' ' << f("%+.2f", r.fit.correlation[a][b]) << " |";
    md << '\n';
  }
  md << "\n### Starts\n\n| start | cost | iterations | status |\n|---|---|---|---|\n";
  for (std::size_t k = 0; k < r.fit.starts.size(); ++k)
    md << "| " << k + 1 << " | " << f("%.5g", r.fit.starts[k].cost) << " | "
       << r.fit.starts[k].iterations << " | " << r.fit.starts[k].status << " |\n";

  md << "\n## Fit quality per test\n\n| test | control | sigma_n0 kPa | suction kPa | weight | "
        "RMSE tau kPa | RMSE v mm | RMSE sigma_n kPa | DEM peak kPa | model peak (err) | DEM crit. "
        "kPa | model crit. (err) | DEM max v mm | model max v mm |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const TestOutcome& t : r.tests) {
    const auto& d = t.dem_metrics;
    const auto& m = t.fitted_metrics;
    md << "| " << t.test.name << " | " << (t.test.cns ? "CNS" : "CNL")
       << (t.test.cycles > 0 ? " cyclic" : "") << " | " << f("%.0f", t.test.sigma_n * 1e-3) << " | "
       << f("%.0f", t.test.suction * 1e-3) << " | " << t.test.weight << " | "
       << f("%.2f", t.rmse_tau * 1e-3) << " | " << f("%.3f", t.rmse_dilation * 1e3) << " | "
       << (t.test.cns ? f("%.2f", t.rmse_sigma * 1e-3) : "-") << " | "
       << f("%.2f", d.peak_tau * 1e-3) << " | " << f("%.2f", m.peak_tau * 1e-3) << " ("
       << f("%+.1f %%", pct(m.peak_tau, d.peak_tau)) << ") | " << f("%.2f", d.critical_tau * 1e-3)
       << " | " << f("%.2f", m.critical_tau * 1e-3) << " ("
       << f("%+.1f %%", pct(m.critical_tau, d.critical_tau)) << ") | "
       << f("%.3f", d.max_dilation * 1e3) << " | " << f("%.3f", m.max_dilation * 1e3) << " |\n";
  }
  if (!r.retention.points.empty()) {
    const interface::RetentionCurve& c = r.retention.curve;
    md << "\n## Retention curve (fit.retention: dem)\n\nVan Genuchten curve (m = 1 - 1/n) fitted "
          "to the DEM's degree of saturation (bridge liquid over void volume, mean over the shear "
          "rows of every seed), least squares in ln S_r: a = "
       << f("%.4g", c.a * 1e3) << " 1/kPa, n = " << f("%.4g", c.n)
       << ", RMS of ln(S_r model / DEM) " << f("%.3f", r.retention.rms_log)
       << ".\n\n| suction kPa | DEM S_r | DEM S_r range in shear | model S_r "
          "|\n|---|---|---|---|\n";
    for (const auto& q : r.retention.points)
      md << "| " << f("%.0f", q.suction * 1e-3) << " | " << f("%.5f", q.S_r) << " | "
         << f("%.5f", q.S_r_min) << "-" << f("%.5f", q.S_r_max) << " | "
         << f("%.5f", c.degree_of_saturation(q.suction)) << " |\n";
  }
  if (!r.lab.empty()) {
    md << "\n## Lab targets (the thesis's interface direct shear)\n\n| quantity | sigma_n kPa | "
          "measured deg | weight | start model deg | fitted deg |\n|---|---|---|---|---|---|\n";
    for (const auto& l : r.lab)
      md << "| " << l.target.quantity << " | " << f("%.0f", l.target.sigma_n * 1e-3) << " | "
         << f("%.2f", l.target.value * 180 / M_PI) << " | " << l.target.weight << " | "
         << f("%.2f", l.start_value * 180 / M_PI) << " | " << f("%.2f", l.fitted_value * 180 / M_PI)
         << " |\n";
  }
  if (!r.pullout.empty()) {
    md << "\n## Pull-out targets (the thesis's pull-out programme)\n\n| case | quantity | "
          "measured | weight | start model | fitted |\n|---|---|---|---|---|---|\n";
    for (const auto& t : r.pullout) {
      const std::string& q = t.target.quantity;
      const std::string u = calibration::pullout_display_unit(q);
      auto show = [&](double si) {
        return f("%.3f", calibration::pullout_display_value(q, si)) + (u.empty() ? "" : " " + u);
      };
      md << "| `" << t.target.case_file.filename().string() << "` | " << q << " | "
         << show(t.target.value) << " | " << t.target.weight << " | " << show(t.start_value)
         << " | " << show(t.fitted_value) << " |\n";
    }
  }
  md << "\n## DEM runs\n\n| test | seed | hash | R_n realised | particles | wall s | commit | "
        "source |\n|---|---|---|---|---|---|---|---|\n";
  for (const TestOutcome& t : r.tests)
    for (const auto& c : t.dem)
      md << "| " << t.test.name << " | " << c.seed << " | `" << c.hash << "` | "
         << f("%.3f", c.roughness) << " | " << c.particles << " | " << f("%.1f", c.wall_seconds)
         << " | `" << c.commit << "` | " << (c.reused ? "store" : "run now") << " |\n";

  md << "\n## Curves\n\nGrey: DEM seeds; black: their mean; dashed: start model; blue: fitted "
        "model. Data in `curves/<test>.csv`.\n\n";
  for (const TestOutcome& t : r.tests) {
    md << "### " << t.test.name << "\n\n";
    std::vector<std::string> kinds = {"tau", "dilation"};
    if (t.test.cns) kinds.push_back("sigma");
    for (const auto& k : kinds) {
      const std::string name = "plots/" + t.test.name + "_" + k + ".svg";
      dir.write(name, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n" +
                          plot(t, k, spec.dem.length_scale) + "\n");
      md << "![" << t.test.name << " " << k << "](" << name << ")\n";
    }
    md << '\n';
    dir.write("curves/" + t.test.name + ".csv", curves_csv(t));
  }

  nlohmann::json j;
  j["spec"] = spec.file.string();
  j["model_file"] = model_file;
  j["date"] = r.date;
  j["commit"] = r.commit;
  j["cost"] = r.fit.cost;
  j["evaluations"] = r.fit.evaluations;
  j["fit_seconds"] = r.fit_seconds;
  j["dem_runs"] = r.dem_runs;
  j["dem_reused"] = r.dem_reused;
  j["dem_seconds"] = r.dem_seconds;
  j["unconstrained"] = r.fit.unconstrained;
  j["singular_values"] = r.fit.singular_values;
  for (const auto& q : r.parameters) {
    nlohmann::json p;
    p["name"] = q.spec.name;
    p["unit"] = parameter_unit(q.spec.name);
    p["start"] = to_display_unit(q.spec.name, q.spec.start);
    p["fitted"] = to_display_unit(q.spec.name, q.value);
    p["std_dev"] = std::isfinite(q.std_dev)
                       ? nlohmann::json(to_display_unit(q.spec.name, q.std_dev))
                       : nlohmann::json(nullptr);
    j["parameters"].push_back(p);
  }
  j["correlation"] = r.fit.correlation;
  for (const TestOutcome& t : r.tests) {
    nlohmann::json o;
    o["name"] = t.test.name;
    o["suction_kPa"] = t.test.suction * 1e-3;
    o["rmse_tau_kPa"] = t.rmse_tau * 1e-3;
    o["rmse_dilation_mm"] = t.rmse_dilation * 1e3;
    o["rmse_sigma_n_kPa"] = t.rmse_sigma * 1e-3;
    o["dem_peak_tau_kPa"] = t.dem_metrics.peak_tau * 1e-3;
    o["model_peak_tau_kPa"] = t.fitted_metrics.peak_tau * 1e-3;
    o["dem_critical_tau_kPa"] = t.dem_metrics.critical_tau * 1e-3;
    o["model_critical_tau_kPa"] = t.fitted_metrics.critical_tau * 1e-3;
    o["dem_max_dilation_mm"] = t.dem_metrics.max_dilation * 1e3;
    o["model_max_dilation_mm"] = t.fitted_metrics.max_dilation * 1e3;
    for (const auto& c : t.dem) o["dem_hashes"].push_back(c.hash);
    j["tests"].push_back(o);
  }
  for (const auto& l : r.lab) {
    nlohmann::json o;
    o["quantity"] = l.target.quantity;
    o["normal_stress_kPa"] = l.target.sigma_n * 1e-3;
    o["measured_deg"] = l.target.value * 180 / M_PI;
    o["fitted_deg"] = l.fitted_value * 180 / M_PI;
    j["lab_targets"].push_back(o);
  }
  for (const auto& t : r.pullout) {
    nlohmann::json o;
    o["case"] = t.target.case_file.filename().string();
    o["quantity"] = t.target.quantity;
    o["unit"] = calibration::pullout_display_unit(t.target.quantity);
    o["measured"] = calibration::pullout_display_value(t.target.quantity, t.target.value);
    o["start_model"] = calibration::pullout_display_value(t.target.quantity, t.start_value);
    o["fitted"] = calibration::pullout_display_value(t.target.quantity, t.fitted_value);
    o["weight"] = t.target.weight;
    j["pullout_targets"].push_back(o);
  }
  if (!r.retention.points.empty()) {
    nlohmann::json o;
    o["a_per_kPa"] = r.retention.curve.a * 1e3;
    o["n"] = r.retention.curve.n;
    o["rms_log"] = r.retention.rms_log;
    for (const auto& q : r.retention.points)
      o["points"].push_back({{"suction_kPa", q.suction * 1e-3},
                             {"dem_S_r", q.S_r},
                             {"model_S_r", r.retention.curve.degree_of_saturation(q.suction)}});
    j["retention"] = o;
  }
  dir.write_json("calibration.json", j);
  dir.write("calibration.md", md.str());
}

}  // namespace aspi::report
