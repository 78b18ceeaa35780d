// Soil and interface model files: units at the boundary, derived and calibrated parameters.
#include "cases/model_file.hpp"

#include <algorithm>
#include <cmath>

#include "cases/model_file_schema.hpp"
#include "core/quantity.hpp"
#include "drivers/direct_shear.hpp"
#include "interface/cns_interface_model.hpp"
#include "soil/k0.hpp"
#include "soil/roughness.hpp"
#include "soil/void_ratio.hpp"

namespace aspi::cases {

using drivers::InterfaceDefinition;
using drivers::SoilProperties;

SoilProperties read_soil(const io::InputNode& node) {
  const io::InputSchema& schema = soil_model_schema();
  const io::InputSection& root = schema.section("");
  root.expect_keys(node);
  SoilProperties s;
  s.name = node.text("name");
  s.d50 = root.read(node, "d50");
  s.e_max = root.read(node, "e_max");
  s.e_min = root.read_in(node, "e_min", {0.0, s.e_max, false, false});
  if (node.has("void_ratio")) {
    s.e_0 = root.read_in(node, "void_ratio", {s.e_min, s.e_max, false, true});
  } else {
    const double I_D = root.read(node, "relative_density");
    s.e_0 = s.e_max - I_D * (s.e_max - s.e_min);
    if (!(s.e_0 > s.e_min)) node.fail("relative_density", "must be below 1 so that e_0 > e_min");
  }
  s.unit_weight = root.read(node, "unit_weight");
  s.phi_peak = root.read(node, "phi_peak");
  s.phi_cs = root.read_in(node, "phi_cs", {0.0, s.phi_peak, false, true});
  s.K0 = node.has("K0") ? root.read(node, "K0") : soil::k0_jaky(s.phi_peak);
  s.K0_unsaturated_drop = root.read_or(node, "K0_unsaturated_drop", 0.0);
  const io::InputNode g = node.at("shear_modulus");
  const io::InputSection& modulus = schema.section("shear_modulus");
  modulus.expect_keys(g);
  s.G_A = modulus.read(g, "A");
  s.G_m = modulus.read(g, "m");
  s.G_p_ref = modulus.read_or(g, "p_ref", 100e3);
  s.G_ref = modulus.read_or(g, "G_ref", 100e3);
  s.kappa_G = modulus.read_or(g, "kappa", 1.0);
  if (auto r = node.find("retention")) {
    const io::InputSection& retention = schema.section("retention");
    retention.expect_keys(*r);
    s.retention.a = retention.read(*r, "a");
    s.retention.n = retention.read(*r, "n");
    s.retention.m = retention.read(*r, "m");
  }
  const io::InputNode cs = node.at("critical_state");
  const io::InputSection& critical = schema.section("critical_state");
  critical.expect_keys(cs);
  s.e_Gamma = critical.read_in(cs, "e_Gamma", {s.e_min, critical.range("e_Gamma").hi, false, true});
  s.lambda_c = critical.read(cs, "lambda");
  s.xi = critical.read(cs, "xi");
  s.de_Gamma_s = critical.read_or(cs, "rise_with_desaturation", 0.0);
  return s;
}

namespace {

/// Peak stress ratio of a CNL direct shear (the lab test the friction angles come from).
double cnl_peak_ratio(const interface::CnsInterfaceParameters& p, double sigma_n) {
  const interface::CnsInterfaceModel model(p);
  drivers::DirectShearSetup setup;
  setup.sigma_n0 = sigma_n;
  setup.protocol.monotonic_displacement = 12e-3;
  setup.du = 10e-6;
  double best = 0.0;
  // The friction angle is the slope of the envelope tau = c_int + sigma tan(delta).
  for (const auto& r : drivers::run_direct_shear(model, setup))
    best = std::max(best, (r.tau - p.c_int) / r.sigma_n);
  return best;
}

/// The `fit` block's shape: a named entry per constant and a p x p correlation matrix
/// (symmetric, unit diagonal, entries in [-1, 1]). The model itself does not use it.
void check_fit(const io::InputSchema& schema, const io::InputNode& fit) {
  schema.section("fit").expect_keys(fit);
  const io::InputNode list = fit.at("parameters");
  if (!list.is_sequence() || list.size() == 0)
    fit.fail("parameters", "expected a list of the fitted constants");
  for (std::size_t i = 0; i < list.size(); ++i) {
    schema.section("fit.parameters[]").expect_keys(list[i]);
    for (const char* k : {"name", "key", "value", "sd"}) list[i].text(k);
  }
  const std::size_t n = list.size();
  const io::InputNode r = fit.at("correlation");
  if (!r.is_sequence() || r.size() != n)
    fit.fail("correlation", "expected " + std::to_string(n) + " rows, one per fitted constant");
  for (std::size_t i = 0; i < n; ++i) {
    if (!r[i].is_sequence() || r[i].size() != n)
      r.fail("", "row " + std::to_string(i + 1) + " must hold " + std::to_string(n) + " numbers");
    for (std::size_t j = 0; j < n; ++j) {
      const double v = r[i][j].as_number();
      if (!(v >= -1.0 && v <= 1.0) || (i == j && v != 1.0) || v != r[j][i].as_number())
        r[i][j].fail("",
                     "a correlation matrix is symmetric with a unit diagonal and entries "
                     "in [-1, 1]");
    }
  }
}

}  // namespace

InterfaceDefinition read_interface_model(const io::InputNode& node) {
  const io::InputSchema& schema = interface_model_schema();
  schema.section("").expect_keys(node);
  InterfaceDefinition d;
  d.name = node.text("name");
  d.soil = read_soil(node.include_or_inline("soil"));
  const SoilProperties& soil = d.soil;

  const io::InputNode surface = node.at("surface");
  const io::InputSection& surface_keys = schema.section("surface");
  surface_keys.expect_keys(surface);
  d.surface = surface.text("name");
  const double R_max = surface_keys.read(surface, "R_max");
  d.hardness_HRA = surface_keys.read(surface, "hardness_HRA");
  d.R_n = R_max / soil.d50;
  const double R_eff = soil::effective_roughness(d.R_n, d.hardness_HRA);
  const double f_R = soil::roughness_factor(R_eff);
  const double f_min = soil::roughness_factor(0.0);  // the law's lower bound (R_n = 0.02)
  const double f_max = soil::roughness_factor(1e9);  // its upper bound (R_n = 0.5)
  d.roughness_share = std::clamp((f_R - f_min) / (f_max - f_min), 0.0, 1.0);

  // Friction: measured interface direct-shear angles where given, otherwise the f_R law.
  if (auto fr = node.find("friction")) {
    const io::InputSection& friction = schema.section("friction");
    friction.expect_keys(*fr);
    d.delta_peak = friction.read(*fr, "delta_peak");
    d.delta_cs = friction.read_in(*fr, "delta_cs", {0.0, d.delta_peak, false, true});
  } else {
    d.delta_peak = f_R * soil.phi_peak;
    d.delta_cs = f_R * soil.phi_cs;
  }

  interface::CnsInterfaceParameters& p = d.parameters;
  const io::InputNode m = node.at("cns_model");
  const io::InputSection& cns = schema.section("cns_model");
  cns.expect_keys(m);
  p.M_c = std::tan(d.delta_cs);
  p.k_t = cns.read(m, "k_t");
  p.k_n = cns.read(m, "k_n");
  p.n_e = cns.read(m, "n_e");
  p.A_d = cns.read(m, "A_d");
  p.n_d = cns.read(m, "n_d");
  p.c_alpha = cns.read(m, "c_alpha");
  p.A_z = cns.read(m, "A_z");
  p.c_zeta = cns.read(m, "c_zeta");
  p.de_zeta = cns.read(m, "de_zeta");
  p.psi_formed = cns.read(m, "psi_formed");
  p.c_int = cns.read_or(m, "cohesion", 0.0);
  d.unloading_ratio = cns.read_or(m, "unloading_ratio", 1.0);
  const io::InputNode band = m.at("band_thickness_d50");
  const io::InputSection& thickness = schema.section("cns_model.band_thickness_d50");
  thickness.expect_keys(band);
  const double n_min = thickness.read(band, "smooth");
  const double n_max = thickness.read_in(band, "rough", {n_min, thickness.range("smooth").hi});
  p.t_s = soil.d50 * (n_min + (n_max - n_min) * d.roughness_share);
  p.h = cns.read(m, "h_hat") / p.t_s;
  p.e_Gamma = soil.e_Gamma;
  p.lambda_c = soil.lambda_c;
  p.xi = soil.xi;
  p.e_0 = soil.e_0;
  p.e_min = soil.e_min;
  p.swrc = soil.retention;
  p.de_Gamma_s = soil.de_Gamma_s;
  if (auto u = node.find("unsaturated")) {
    const io::InputSection& unsaturated = schema.section("unsaturated");
    unsaturated.expect_keys(*u);
    p.kappa_int = unsaturated.read(*u, "kappa_int");
    // Pendular bridges beyond the Bishop shift (CnsInterfaceParameters::c_s, h_b, t_b).
    p.c_s = unsaturated.read_or(*u, "capillary_cohesion", p.c_s);
    p.h_b = unsaturated.read_or(*u, "hardening_stiffening", p.h_b);
    p.t_b = unsaturated.read_or(*u, "band_thickening", p.t_b);
  }

  // n_b: a number, or `auto` = the value for which CNL direct shear peaks at delta_peak.
  if (m.text("n_b") == "auto") {
    const double sigma_ref = cns.read_or(m, "peak_reference_stress", 34e3);
    const double target = std::tan(d.delta_peak);
    // The peak ratio rises with n_b (M_b grows): bracket the root by doubling from 1 inside
    // the key's own range (so the steep high end, where the direct shear's integration may
    // fail, is reached only if it must be), then bisect.
    const io::ValueRange range = cns.range("n_b");
    const auto short_of_target = [&](double n_b) {
      p.n_b = n_b;
      try {
        return cnl_peak_ratio(p, sigma_ref) < target;
      } catch (const std::runtime_error& e) {
        m.fail("n_b", "`auto`: the CNL direct shear at n_b = " + core::format_number(n_b) +
                          " failed (" + e.what() + "); give n_b a number or check the inputs");
      }
    };
    double lo = range.lo, hi = std::min(1.0, range.hi);
    while (short_of_target(hi)) {
      if (hi >= range.hi)
        m.fail("n_b", "no n_b " + cns.key("n_b").range +
                          " reaches delta_peak in CNL direct shear; check the inputs");
      lo = hi;
      hi = std::min(2.0 * hi, range.hi);
    }
    for (int it = 0; it < 30 && hi - lo > 1e-4; ++it) {
      const double mid = 0.5 * (lo + hi);
      (short_of_target(mid) ? lo : hi) = mid;
    }
    p.n_b = 0.5 * (lo + hi);
  } else {
    p.n_b = cns.read(m, "n_b");
  }
  try {
    p.validate();
  } catch (const std::invalid_argument& e) {
    node.fail("cns_model", e.what());
  }
  if (auto fit = node.find("fit")) check_fit(schema, *fit);
  return d;
}

}  // namespace aspi::cases
