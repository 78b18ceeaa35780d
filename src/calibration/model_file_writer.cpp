// Writes a calibrated interface model file (models/<name>.yaml) with its calibration provenance.
#include "calibration/model_file_writer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "calibration/model_parameters.hpp"
#include "io/input_node.hpp"

namespace aspi::calibration {

namespace fs = std::filesystem;

namespace {

std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string quoted(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    o += c;
  }
  return o + "\"";
}

/// The key path of a fitted constant in the model file, "none" when no single key holds it
/// (band_thickness is written as the band_thickness_d50 pair; de_Gamma_s in an inline soil).
std::string model_key(const std::string& name) {
  if (name == "delta_cs") return "friction.delta_cs";
  if (name == "kappa_int") return "unsaturated.kappa_int";
  if (name == "c_s") return "unsaturated.capillary_cohesion";
  if (name == "h_b") return "unsaturated.hardening_stiffening";
  if (name == "t_b") return "unsaturated.band_thickening";
  if (name == "c_int") return "cns_model.cohesion";
  if (name == "band_thickness" || name == "de_Gamma_s") return "none";
  return "cns_model." + name;
}

/// The `fit` block: each fitted constant's key, value and standard deviation in the unit its key
/// holds, and the fit's correlation matrix, so that a probabilistic study can draw the constants
/// from the fit's asymptotic normal (Seber & Wild 1989, ch. 5; docs/uq.md).
std::string fit_block(const CalibrationResult& r) {
  std::ostringstream o;
  o << "fit:\n  source: \"aspi calibrate: asymptotic normal of the least-squares fit, sd from s^2 "
       "(J^T J)^-1 (none: not determined by the data); the values are this file's keys\"\n";
  o << "  parameters:\n";
  for (const ParameterOutcome& q : r.parameters) {
    const std::string u = parameter_unit(q.spec.name);
    const std::string unit = u.empty() ? "" : " " + u;
    o << "    - {name: " << q.spec.name << ", key: " << model_key(q.spec.name)
      << ", value: " << num(to_display_unit(q.spec.name, q.value)) << unit << ", sd: "
      << (std::isfinite(q.std_dev) ? num(to_display_unit(q.spec.name, q.std_dev)) + unit
                                   : std::string("none"))
      << "}\n";
  }
  o << "  correlation:\n";
  const std::size_t n = r.parameters.size();
  for (std::size_t a = 0; a < n; ++a) {
    o << "    - [";
    for (std::size_t b = 0; b < n; ++b) {
      // Written from the upper triangle so the matrix is symmetric as written.
      const double v = a == b ? 1.0 : r.fit.correlation[std::min(a, b)][std::max(a, b)];
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.4g", std::isfinite(v) ? v : 0.0);
      o << (b ? ", " : "") << buf;
    }
    o << "]\n";
  }
  return o.str();
}

}  // namespace

std::string model_file_text(const CalibrationSpec& spec, const CalibrationResult& r,
                            const fs::path& out_file) {
  const drivers::InterfaceDefinition& d = r.fitted;
  const interface::CnsInterfaceParameters& p = d.parameters;
  const io::InputNode start = io::InputNode::load_file(spec.start_model);
  auto fitted = [&r](const std::string& name) {
    return std::any_of(r.parameters.begin(), r.parameters.end(),
                       [&name](const ParameterOutcome& q) { return q.spec.name == name; });
  };
  const bool fitted_de_Gamma_s = fitted("de_Gamma_s"), fitted_kappa_int = fitted("kappa_int");
  const bool new_retention = !r.retention.points.empty();
  std::string soil;
  if (new_retention || fitted_de_Gamma_s || !start.at("soil").is_scalar()) {
    // An inline soil, or one whose constants the calibration changed (retention curve, CSL rise
    // with desaturation), is written inline: the start model's, with those replaced.
    const io::InputNode given = start.include_or_inline("soil");
    YAML::Node n = YAML::Clone(given.yaml());
    if (new_retention) {
      YAML::Node ret;
      ret["a"] = num(p.swrc.a * 1e3) + " 1/kPa";
      ret["n"] = num(p.swrc.n);
      ret["m"] = num(p.swrc.m);
      ret["source"] =
          "van Genuchten (m = 1 - 1/n) fitted by aspi calibrate to the DEM's degree "
          "of saturation at " +
          std::to_string(r.retention.points.size()) + " suctions (RMS of ln S_r " +
          num(r.retention.rms_log) + ")";
      n["retention"] = ret;
    }
    if (fitted_de_Gamma_s) n["critical_state"]["rise_with_desaturation"] = num(p.de_Gamma_s);
    YAML::Emitter e;
    e << YAML::BeginMap;
    for (const auto& kv : n) e << YAML::Key << kv.first << YAML::Value << kv.second;
    e << YAML::EndMap;  // block style, indented under `soil:`
    std::istringstream lines(e.c_str());
    for (std::string line; std::getline(lines, line);) soil += "\n  " + line;
  } else {
    const fs::path abs = fs::weakly_canonical(start.path("soil"));
    const fs::path dir = fs::weakly_canonical(fs::absolute(out_file).parent_path());
    soil = fs::relative(abs, dir).generic_string();
  }
  std::ostringstream o;
  o << "# " << spec.name << ".yaml, " << d.surface
    << ": CNS interface model calibrated by `aspi calibrate` on DEM direct shear.\n";
  o << "kind: interface\n";
  o << "name: " << quoted(spec.title) << "\n";
  std::ostringstream prov;
  prov << "Calibrated by aspi calibrate " << fs::path(spec.file).filename().string() << " on "
       << r.date << " with the DEM engine at commit " << r.commit
       << " (dem_reference/, one thread, "
       << "seeds";
  for (auto s : spec.dem.seeds) prov << ' ' << s;
  prov << ")";
  if (spec.dem.length_scale != 1.0)
    prov << ", DEM slips and dilations divided by the particle-size scale f_s = "
         << num(spec.dem.length_scale) << " (CNS stiffness times f_s)";
  if (std::any_of(spec.tests.begin(), spec.tests.end(),
                  [](const VirtualTest& t) { return t.suction > 0.0; }))
    prov << "; tests with suction: Laplace-Young bridges (pendular), DEM gamma_t "
         << num(spec.dem.capillary.surface_tension) << " N/m x f_s " << num(spec.dem.capillary.f_s)
         << " (capillary scaling law)";
  prov << ". Start model: " << fs::path(spec.start_model).filename().string()
       << ". Fitted by GSL multifit_nlinear (trust region, " << spec.fit.starts
       << " starts) on whole curves (shear stress, dilation";
  if (spec.fit.normal_stress.weight > 0) prov << ", CNS normal stress";
  prov << ") of the DEM tests:";
  for (const TestOutcome& t : r.tests) {
    prov << ' ' << t.test.name << " [weight " << num(t.test.weight);
    if (t.test.suction > 0.0) prov << ", suction " << num(t.test.suction * 1e-3) << " kPa";
    prov << ", DEM";
    for (const DemCurve& c : t.dem) prov << ' ' << c.hash;
    prov << "; RMSE tau " << num(t.rmse_tau * 1e-3) << " kPa, v " << num(t.rmse_dilation * 1e3)
         << " mm";
    if (t.test.cns) prov << ", sigma_n " << num(t.rmse_sigma * 1e-3) << " kPa";
    prov << "]";
  }
  if (new_retention) {
    prov << ". Retention: van Genuchten a " << num(p.swrc.a * 1e3) << " 1/kPa, n " << num(p.swrc.n)
         << ", m " << num(p.swrc.m) << " fitted to the DEM's degree of saturation (s kPa: S_r)";
    for (const SaturationPoint& q : r.retention.points)
      prov << ' ' << num(q.suction * 1e-3) << ": " << num(q.S_r);
  }
  prov << ". Lab targets:";
  if (r.lab.empty()) prov << " none";
  for (const LabOutcome& l : r.lab)
    prov << ' ' << l.target.quantity << " at " << num(l.target.sigma_n * 1e-3) << " kPa "
         << num(l.target.value * 180 / M_PI) << " deg (weight " << num(l.target.weight)
         << ", fitted " << num(l.fitted_value * 180 / M_PI) << " deg)";
  if (!r.pullout.empty()) prov << ". Pull-out targets:";
  for (const PulloutOutcome& t : r.pullout) {
    const std::string& q = t.target.quantity;
    const std::string u = pullout_display_unit(q);
    prov << ' ' << t.target.case_file.filename().string() << ' ' << q << ' '
         << num(pullout_display_value(q, t.target.value)) << (u.empty() ? "" : " " + u)
         << " (weight " << num(t.target.weight) << ", fitted "
         << num(pullout_display_value(q, t.fitted_value)) << ")";
  }
  prov << ". Fitted:";
  for (const ParameterOutcome& q : r.parameters)
    prov << ' ' << q.spec.name << ' ' << num(to_display_unit(q.spec.name, q.value)) << " +- "
         << num(to_display_unit(q.spec.name, q.std_dev)) << ' ' << parameter_unit(q.spec.name)
         << ';';
  prov << " not constrained by the data:";
  if (r.fit.unconstrained.empty()) prov << " none";
  for (const auto& u : r.fit.unconstrained) prov << ' ' << u << ';';
  prov << " Other constants are the start model's. Report: calibration.md of the run.";
  o << "provenance: " << quoted(prov.str()) << "\n";
  o << "soil: " << soil << "\n";
  o << "surface:\n  name: " << quoted(d.surface) << "\n  R_max: " << num(d.R_n * d.soil.d50 * 1e3)
    << " mm\n  hardness_HRA: " << num(d.hardness_HRA) << "\n  source: start model\n";
  o << "friction:\n  delta_peak: " << num(d.delta_peak * 180 / M_PI)
    << " deg\n  delta_cs: " << num(d.delta_cs * 180 / M_PI) << " deg\n"
    << "  source: delta_cs fitted or from the start model; delta_peak the model's CNL peak at "
       "34 kPa\n";
  o << "cns_model:\n";
  o << "  k_t: " << num(p.k_t * 1e-6) << " kPa/mm\n";
  o << "  k_n: " << num(p.k_n * 1e-6) << " kPa/mm\n";
  o << "  n_e: " << num(p.n_e) << "\n";
  o << "  h_hat: " << num(p.h * p.t_s) << "\n";
  o << "  A_d: " << num(p.A_d) << "\n";
  o << "  n_d: " << num(p.n_d) << "\n";
  o << "  n_b: " << num(p.n_b) << "\n";
  o << "  c_alpha: " << num(p.c_alpha) << " 1/m\n";
  o << "  A_z: " << num(p.A_z) << "\n";
  o << "  c_zeta: " << num(p.c_zeta) << " 1/m\n";
  o << "  de_zeta: " << num(p.de_zeta) << "\n";
  o << "  psi_formed: " << num(p.psi_formed) << "\n";
  const double n_band = p.t_s / d.soil.d50;
  o << "  band_thickness_d50: {smooth: " << num(n_band) << ", rough: " << num(n_band)
    << "}   # t_s of this model (fitted, or the start model's)\n";
  o << "  unloading_ratio: " << num(d.unloading_ratio) << "\n";
  if (p.c_int != 0.0) o << "  cohesion: " << num(p.c_int * 1e-3) << " kPa\n";
  const bool fitted_unsaturated =
      fitted_kappa_int || fitted("c_s") || fitted("h_b") || fitted("t_b");
  if (fitted_unsaturated || start.has("unsaturated")) {
    o << "unsaturated:\n  kappa_int: " << num(p.kappa_int) << "\n";
    if (p.c_s != 0.0) o << "  capillary_cohesion: " << num(p.c_s * 1e-3) << " kPa\n";
    if (p.h_b != 0.0) o << "  hardening_stiffening: " << num(p.h_b) << "\n";
    if (p.t_b != 0.0) o << "  band_thickening: " << num(p.t_b) << "\n";
    o << "  source: "
      << (fitted_unsaturated ? "fitted by aspi calibrate where the provenance says so, else the "
                               "start model's"
                             : "start model")
      << "\n";
  }
  // Last, so that everything above is written exactly as before the block existed.
  if (!r.parameters.empty() && r.fit.correlation.size() == r.parameters.size()) o << fit_block(r);
  return o.str();
}

}  // namespace aspi::calibration
