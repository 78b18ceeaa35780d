// Soil and interface model files: units at the boundary, derived and calibrated parameters.
#include "drivers/interface_model_file.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/dimension.hpp"
#include "drivers/direct_shear.hpp"
#include "drivers/model_file_schema.hpp"
#include "interface/cns_interface_model.hpp"
#include "soil/k0.hpp"
#include "soil/roughness.hpp"
#include "soil/void_ratio.hpp"

namespace aspi::drivers {

namespace dim = core::dim;

SoilProperties read_soil(const io::InputNode& node) {
  const io::InputSchema& schema = soil_model_schema();
  schema.section("").expect_keys(node);
  SoilProperties s;
  s.name = node.text("name");
  s.d50 = node.quantity_in("d50", dim::length, 1e-7, 0.1, false, true);
  s.e_max = node.number_in("e_max", 0.0, 5.0, false, true);
  s.e_min = node.number_in("e_min", 0.0, s.e_max, false, false);
  if (node.has("void_ratio")) {
    s.e_0 = node.number_in("void_ratio", s.e_min, s.e_max, false, true);
  } else {
    const double I_D = node.number_in("relative_density", 0.0, 1.0, true, true);
    s.e_0 = s.e_max - I_D * (s.e_max - s.e_min);
    if (!(s.e_0 > s.e_min)) node.fail("relative_density", "must be below 1 so that e_0 > e_min");
  }
  s.unit_weight = node.quantity_in("unit_weight", dim::unit_weight, 1e3, 3e4, false, true);
  s.phi_peak = node.quantity_in("phi_peak", dim::angle, 0.0, M_PI / 2, false, false);
  s.phi_cs = node.quantity_in("phi_cs", dim::angle, 0.0, s.phi_peak, false, true);
  s.K0 = node.has("K0") ? node.number_in("K0", 0.0, 3.0, false, true) : soil::k0_jaky(s.phi_peak);
  s.K0_unsaturated_drop = node.number_or("K0_unsaturated_drop", 0.0);
  const io::InputNode g = node.at("shear_modulus");
  schema.section("shear_modulus").expect_keys(g);
  s.G_A = g.number_in("A", 0.0, 1e6, false, true);
  s.G_m = g.number_in("m", 0.0, 2.0, true, true);
  s.G_p_ref = g.quantity_or("p_ref", dim::pressure, 100e3);
  s.G_ref = g.quantity_or("G_ref", dim::pressure, 100e3);
  s.kappa_G = g.number_or("kappa", 1.0);
  if (auto r = node.find("retention")) {
    schema.section("retention").expect_keys(*r);
    s.retention.a = r->quantity_in("a", dim::inverse_pressure, 0.0, 1.0, false, true);
    s.retention.n = r->number_in("n", 0.0, 20.0, false, true);
    s.retention.m = r->number_in("m", 0.0, 20.0, false, true);
  }
  const io::InputNode cs = node.at("critical_state");
  schema.section("critical_state").expect_keys(cs);
  s.e_Gamma = cs.number_in("e_Gamma", s.e_min, 5.0, false, true);
  s.lambda_c = cs.number_in("lambda", 0.0, 1.0, true, true);
  s.xi = cs.number_in("xi", 0.0, 2.0, false, true);
  s.de_Gamma_s = cs.number_or("rise_with_desaturation", 0.0);
  return s;
}

namespace {

/// Peak stress ratio of a CNL direct shear (the lab test the friction angles come from).
double cnl_peak_ratio(const interface::CnsInterfaceParameters& p, double sigma_n) {
  const interface::CnsInterfaceModel model(p);
  DirectShearSetup setup;
  setup.sigma_n0 = sigma_n;
  setup.protocol.monotonic_displacement = 12e-3;
  setup.du = 10e-6;
  double best = 0.0;
  // The friction angle is the slope of the envelope tau = c_int + sigma tan(delta).
  for (const auto& r : run_direct_shear(model, setup))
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
  schema.section("surface").expect_keys(surface);
  d.surface = surface.text("name");
  const double R_max = surface.quantity_in("R_max", dim::length, 0.0, 0.1, true, true);
  d.hardness_HRA = surface.number_in("hardness_HRA", 0.0, 100.0, false, true);
  d.R_n = R_max / soil.d50;
  const double R_eff = soil::effective_roughness(d.R_n, d.hardness_HRA);
  const double f_R = soil::roughness_factor(R_eff);
  const double f_min = soil::roughness_factor(0.0);  // the law's lower bound (R_n = 0.02)
  const double f_max = soil::roughness_factor(1e9);  // its upper bound (R_n = 0.5)
  d.roughness_share = std::clamp((f_R - f_min) / (f_max - f_min), 0.0, 1.0);

  // Friction: measured interface direct-shear angles where given, otherwise the f_R law.
  if (auto fr = node.find("friction")) {
    schema.section("friction").expect_keys(*fr);
    d.delta_peak = fr->quantity_in("delta_peak", dim::angle, 0.0, M_PI / 2, false, false);
    d.delta_cs = fr->quantity_in("delta_cs", dim::angle, 0.0, d.delta_peak, false, true);
  } else {
    d.delta_peak = f_R * soil.phi_peak;
    d.delta_cs = f_R * soil.phi_cs;
  }

  interface::CnsInterfaceParameters& p = d.parameters;
  const io::InputNode m = node.at("cns_model");
  schema.section("cns_model").expect_keys(m);
  p.M_c = std::tan(d.delta_cs);
  p.k_t = m.quantity_in("k_t", dim::stiffness_per_area, 0.0, 1e12, false, true);
  p.k_n = m.quantity_in("k_n", dim::stiffness_per_area, 0.0, 1e12, false, true);
  p.n_e = m.number_in("n_e", 0.0, 1.0);
  p.A_d = m.number_in("A_d", 0.0, 10.0);
  p.n_d = m.number_in("n_d", 0.0, 20.0);
  p.c_alpha = m.quantity_in("c_alpha", dim::inverse_length, 0.0, 1e6);
  p.A_z = m.number_in("A_z", 0.0, 10.0);
  p.c_zeta = m.quantity_in("c_zeta", dim::inverse_length, 0.0, 1e7);
  p.de_zeta = m.number_in("de_zeta", 0.0, 1.0);
  p.psi_formed = m.number_in("psi_formed", 0.0, 1.0, false, true);
  p.c_int = m.quantity_or("cohesion", dim::pressure, 0.0);
  d.unloading_ratio = m.number_or("unloading_ratio", 1.0);
  if (d.unloading_ratio < 1.0) m.fail("unloading_ratio", "must be >= 1 (unloading is stiffer)");
  const io::InputNode band = m.at("band_thickness_d50");
  schema.section("cns_model.band_thickness_d50").expect_keys(band);
  const double n_min = band.number_in("smooth", 0.0, 1000.0, false, true);
  const double n_max = band.number_in("rough", n_min, 1000.0, true, true);
  p.t_s = soil.d50 * (n_min + (n_max - n_min) * d.roughness_share);
  p.h = m.number_in("h_hat", 0.0, 1e3, false, true) / p.t_s;
  p.e_Gamma = soil.e_Gamma;
  p.lambda_c = soil.lambda_c;
  p.xi = soil.xi;
  p.e_0 = soil.e_0;
  p.e_min = soil.e_min;
  p.swrc = soil.retention;
  p.de_Gamma_s = soil.de_Gamma_s;
  if (auto u = node.find("unsaturated")) {
    schema.section("unsaturated").expect_keys(*u);
    p.kappa_int = u->number_in("kappa_int", 0.0, 10.0);
    // Pendular bridges beyond the Bishop shift (CnsInterfaceParameters::c_s, h_b, t_b).
    constexpr double inf = std::numeric_limits<double>::infinity();
    if (u->has("capillary_cohesion"))
      p.c_s = u->quantity_in("capillary_cohesion", dim::pressure, 0.0, inf);
    if (u->has("hardening_stiffening")) p.h_b = u->number_in("hardening_stiffening", 0.0, inf);
    if (u->has("band_thickening")) p.t_b = u->number_in("band_thickening", 0.0, 1.0);
  }

  // n_b: a number, or `auto` = the value for which CNL direct shear peaks at delta_peak.
  if (m.text("n_b") == "auto") {
    const double sigma_ref = m.quantity_or("peak_reference_stress", dim::pressure, 34e3);
    const double target = std::tan(d.delta_peak);
    double lo = 0.0, hi = 8.0;
    p.n_b = hi;
    if (cnl_peak_ratio(p, sigma_ref) < target)
      m.fail("n_b", "no n_b in [0, 8] reaches delta_peak in CNL direct shear; check the inputs");
    for (int it = 0; it < 30 && hi - lo > 1e-4; ++it) {
      p.n_b = 0.5 * (lo + hi);
      (cnl_peak_ratio(p, sigma_ref) < target ? lo : hi) = p.n_b;
    }
    p.n_b = 0.5 * (lo + hi);
  } else {
    p.n_b = m.number_in("n_b", 0.0, 20.0);
  }
  try {
    p.validate();
  } catch (const std::invalid_argument& e) {
    node.fail("cns_model", e.what());
  }
  if (auto fit = node.find("fit")) check_fit(schema, *fit);
  return d;
}

}  // namespace aspi::drivers
