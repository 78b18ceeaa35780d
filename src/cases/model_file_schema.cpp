// The schemas of soil and interface model files: the keys read_soil and read_interface_model
// accept, with units and meanings (docs/theory.md sections 1 and 10).
#include "cases/model_file_schema.hpp"

namespace aspi::cases {

namespace {

io::InputSchema build_soil() {
  using io::InputSection;
  std::vector<InputSection> s;
  s.push_back(InputSection(
      "", "",
      {
          {"kind", "text", "none",
           "`soil` (informative: the file's role comes from where it is named)"},
          {"name", "text", "required", "the soil's name, shown in outputs"},
          {"provenance", "text", "none", "where the values come from"},
          {"notes", "text", "none", "free text"},
          {"d50", "length", "required", "median grain size", {}, {}, "in (1e-7, 0.1] m"},
          {"specific_gravity", "number", "none", "G_s (information only)"},
          {"plastic_limit", "number", "none", "per cent (information only)"},
          {"liquid_limit", "number", "none", "per cent (information only)"},
          {"e_max", "number", "required", "loosest void ratio", {}, {}, "in (0, 5]"},
          {"e_min", "number", "required", "densest void ratio, in (0, e_max)"},
          {"relative_density",
           "number",
           "required unless void_ratio",
           "I_D (below 1): e_0 = e_max - I_D (e_max - e_min)",
           {},
           {},
           "in [0, 1]"},
          {"void_ratio", "number", "none",
           "placement void ratio e_0, in (e_min, e_max]; replaces "
           "relative_density"},
          {"unit_weight",
           "unit weight",
           "required",
           "bulk unit weight",
           {},
           {},
           "in (1, 30] kN/m^3"},
          {"phi_peak", "angle", "required", "peak friction angle phi'", {}, {}, "in (0, 90) deg"},
          {"phi_cs", "angle", "required", "critical-state friction angle, in (0, phi_peak]"},
          {"K0",
           "number",
           "1 - sin phi_peak",
           "at-rest earth pressure coefficient",
           {},
           {},
           "in (0, 3]"},
          {"K0_unsaturated_drop", "number", "0", "relative drop of K0 per unit (1 - S_r)"},
          {"shear_modulus", "mapping", "required", "Oztoprak-Bolton G (`shear_modulus.*`)"},
          {"retention", "mapping", "none (always saturated)",
           "van Genuchten water retention (`retention.*`)"},
          {"critical_state", "mapping", "required", "critical-state line of the shear band"},
      }));
  s.push_back(
      InputSection("shear_modulus", "",
                   {
                       {"A",
                        "number",
                        "required",
                        "coefficient: G/G_ref = A/(1+e)^3 (p'/p_ref)^m",
                        {},
                        {},
                        "in (0, 1e6]"},
                       {"m", "number", "required", "stress exponent", {}, {}, "in [0, 2]"},
                       {"p_ref", "pressure", "100 kPa", "reference stress"},
                       {"G_ref", "pressure", "100 kPa", "reference modulus"},
                       {"kappa", "number", "1", "chi = S_r^kappa in the Bishop stress of G"},
                       {"source", "text", "none", "where the values come from"},
                   }));
  s.push_back(
      InputSection("retention", "",
                   {
                       {"a", "1/pressure", "required", "van Genuchten a", {}, {}, "in (0, 1 1/Pa]"},
                       {"n", "number", "required", "van Genuchten n", {}, {}, "in (0, 20]"},
                       {"m", "number", "required", "van Genuchten m", {}, {}, "in (0, 20]"},
                       {"source", "text", "none", "where the values come from"},
                   }));
  s.push_back(InputSection(
      "critical_state", "",
      {
          {"e_Gamma",
           "number",
           "required",
           "critical void ratio at zero stress, > e_min",
           {},
           {},
           "<= 5"},
          {"lambda", "number", "required", "slope of the critical-state line", {}, {}, "in [0, 1]"},
          {"xi",
           "number",
           "required",
           "exponent: e_c = e_Gamma - lambda (p'/p_a)^xi",
           {},
           {},
           "in (0, 2]"},
          {"rise_with_desaturation", "number", "0",
           "rise of e_Gamma per unit (1 - S_r) in unsaturated soil"},
          {"source", "text", "none", "where the values come from"},
      }));
  return io::InputSchema("soil", "Soil model files (`models/soils/*.yaml`)",
                         "Named by an interface model's `soil:` (a path or inline).", std::move(s));
}

io::InputSchema build_interface() {
  using io::InputSection;
  std::vector<InputSection> s;
  s.push_back(InputSection(
      "", "",
      {
          {"kind", "text", "none", "`interface` (informative)"},
          {"name", "text", "required", "the model's name, shown in outputs"},
          {"provenance", "text", "none", "where the values come from"},
          {"notes", "text", "none", "free text"},
          {"soil", "path or mapping", "required", "soil model file or the soil inline"},
          {"surface", "mapping", "required", "the pipe surface (`surface.*`)"},
          {"friction", "mapping", "from roughness",
           "measured interface friction angles (`friction.*`); absent: f_R phi of the soil"},
          {"cns_model", "mapping", "required", "constants of the CNS interface model"},
          {"unsaturated", "mapping", "none", "unsaturated interface constants"},
          {"fit", "mapping", "none",
           "the calibration's fit statistics (`fit.*`, written by `aspi calibrate`): the "
           "asymptotic normal of the fitted constants that `aspi uq` draws from"},
      }));
  s.push_back(InputSection("surface", "",
                           {
                               {"name", "text", "required", "the surface's name"},
                               {"R_max",
                                "length",
                                "required",
                                "maximum roughness R_max; R_n = R_max/d50",
                                {},
                                {},
                                "in [0, 0.1 m]"},
                               {"hardness_HRA",
                                "number",
                                "required",
                                "surface hardness (Rockwell A)",
                                {},
                                {},
                                "in (0, 100]"},
                               {"source", "text", "none", "where the values come from"},
                           }));
  s.push_back(InputSection("friction", "",
                           {
                               {"delta_peak",
                                "angle",
                                "required",
                                "peak interface friction angle",
                                {},
                                {},
                                "in (0, 90) deg"},
                               {"delta_cs", "angle", "required",
                                "critical interface friction angle, in (0, delta_peak]"},
                               {"source", "text", "none", "where the values come from"},
                           }));
  s.push_back(InputSection(
      "cns_model", "",
      {
          {"k_t",
           "pressure/length",
           "required",
           "elastic shear stiffness at p_a",
           {},
           {},
           "in (0, 1e9 kPa/m]"},
          {"k_n",
           "pressure/length",
           "required",
           "elastic normal stiffness of the band at p_a",
           {},
           {},
           "in (0, 1e9 kPa/m]"},
          {"n_e", "number", "required", "stiffness exponent", {}, {}, "in [0, 1]"},
          {"h_hat",
           "number",
           "required",
           "plastic modulus h = h_hat / t_s",
           {},
           {},
           "in (0, 1000]"},
          {"A_d", "number", "required", "dilatancy constant", {}, {}, "in [0, 10]"},
          {"n_d",
           "number",
           "required",
           "phase-transformation sensitivity M_d = M_c exp(n_d psi)",
           {},
           {},
           "in [0, 20]"},
          {"n_b",
           "number or `auto`",
           "required",
           "peak sensitivity M_b = M_c exp(-n_b psi) (`auto`: the n_b at which CNL direct shear at "
           "peak_reference_stress peaks at delta_peak)",
           {},
           {},
           "in [0, 20]"},
          {"peak_reference_stress", "pressure", "34 kPa", "normal stress of the `n_b: auto` solve"},
          {"c_alpha", "1/length", "required", "back-stress rate", {}, {}, "in [0, 1e6] 1/m"},
          {"A_z",
           "number",
           "required",
           "contraction while slip opposes the back-stress",
           {},
           {},
           "in [0, 10]"},
          {"c_zeta", "1/length", "required", "band-memory rate", {}, {}, "in [0, 1e7] 1/m"},
          {"de_zeta",
           "number",
           "required",
           "critical void ratio lost by a fully cyclically structured band",
           {},
           {},
           "in [0, 1]"},
          {"psi_formed",
           "number",
           "required",
           "state parameter within which a band counts as formed",
           {},
           {},
           "in (0, 1]"},
          {"band_thickness_d50", "mapping", "required",
           "shear-band thickness t_s in d50, interpolated by roughness"},
          {"unloading_ratio",
           "number",
           "1",
           "unloading stiffness over loading stiffness (unloading is stiffer)",
           {},
           {},
           ">= 1"},
          {"cohesion", "pressure", "0 kPa", "apparent interface cohesion c_int'"},
          {"source", "text", "none", "where the values come from"},
      }));
  s.push_back(InputSection(
      "cns_model.band_thickness_d50", "",
      {
          {"smooth", "number", "required", "t_s/d50 of a smooth surface", {}, {}, "in (0, 1000]"},
          {"rough", "number", "required", "t_s/d50 of a rough one, >= smooth and <= 1000"},
      }));
  s.push_back(InputSection(
      "unsaturated", "",
      {
          {"kappa_int", "number", "required", "chi_int = S_r^kappa_int", {}, {}, "in [0, 10]"},
          {"capillary_cohesion",
           "pressure",
           "0 kPa",
           "c_s: cohesion c_int' + c_s (1 - S_r) of the bridges at grain contacts",
           {},
           {},
           ">= 0"},
          {"hardening_stiffening",
           "number",
           "0",
           "h_b: the bridges stiffen the hardening, h_hat (1 + h_b (1 - S_r))",
           {},
           {},
           ">= 0"},
          {"band_thickening",
           "number",
           "0",
           "t_b: the band thickens as the bridges shrink, t_s S_r^(-t_b)",
           {},
           {},
           "in [0, 1]"},
          {"source", "text", "none", "where the values come from"},
      }));
  s.push_back(InputSection(
      "fit", "",
      {
          {"source", "text", "none", "what the statistics are"},
          {"parameters", "list", "required",
           "the fitted constants (`fit.parameters[].*`), in the order of the matrix"},
          {"correlation", "list", "required",
           "their p x p correlation matrix (rows; symmetric, unit diagonal, entries in [-1, 1])"},
      },
      "The fitted values themselves are the model's keys; `fit` only records their statistics "
      "and is not read by the model."));
  s.push_back(InputSection(
      "fit.parameters[]", "",
      {
          {"name", "text", "required", "the fitted constant (aspi calibrate's name)"},
          {"key", "text", "required",
           "its key path in this file (friction.delta_cs, cns_model.h_hat, ...), `none` when no "
           "single key holds it (band_thickness: the band_thickness_d50 pair)"},
          {"value", "text", "required", "the fitted value in the key's unit (as the key holds it)"},
          {"sd", "text", "required",
           "its standard deviation in that unit, or `none` where the data do not determine it"},
      }));
  return io::InputSchema(
      "interface", "Interface model files (`models/interfaces/*.yaml`)",
      "Named by a case's `interface:` or a pipeline zone's `axial.model:` (a path or inline). "
      "`models/README.md` says where each value comes from.",
      std::move(s));
}

}  // namespace

const io::InputSchema& soil_model_schema() {
  static const io::InputSchema schema = build_soil();
  return schema;
}

const io::InputSchema& interface_model_schema() {
  static const io::InputSchema schema = build_interface();
  return schema;
}

}  // namespace aspi::cases
