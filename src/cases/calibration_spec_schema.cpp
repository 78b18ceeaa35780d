// The schema of calibration specs: the keys read_calibration_spec accepts, with units and meanings
// (DEM micro-parameters: docs/theory.md section 8).
#include "cases/calibration_spec_schema.hpp"

#include "calibration/calibration_spec.hpp"

namespace aspi::cases {

namespace {

/// The DEM material of the soil particles or of the surface spheres.
io::InputSection material(const std::string& path, const std::string& rolling_stiffness) {
  return io::InputSection(
      path, "",
      {
          {"density", "density", "2650 kg/m^3", "solid density"},
          {"kn_over_r",
           "pressure",
           "required",
           "normal contact stiffness per radius",
           {},
           {},
           "in (0, 1e13 Pa]"},
          {"ks_over_kn", "number", "0.3", "tangential over normal contact stiffness"},
          {"friction",
           "angle",
           "required",
           "inter-particle (or wall) friction angle",
           {},
           {},
           "in [0, 90) deg"},
          {"rolling_stiffness", "number", rolling_stiffness, "dimensionless rolling stiffness"},
          {"rolling_strength", "number", "0.8", "dimensionless rolling strength"},
      });
}

io::InputSection curve(const std::string& key, bool compare) {
  std::vector<io::InputKey> keys = {
      {"weight",
       "number",
       "required",
       "relative weight of the " + key + " curves (0 leaves them out)",
       {},
       {},
       "in [0, 1e6]"}};
  if (compare)
    keys.push_back({"compare",
                    "",
                    "level",
                    "shape: scale the model's tau by the DEM's critical tau over its own first",
                    {"level", "shape"}});
  return io::InputSection("fit.curves." + key, "", std::move(keys));
}

io::InputSchema build() {
  using io::InputSection;
  std::vector<InputSection> s;
  s.push_back(InputSection(
      "", "",
      {
          {"kind", "", "required", "a calibration spec", {"calibration"}},
          {"name", "text", "required",
           "model name (letters, digits, '_', '-'): the output is NAME.yaml"},
          {"title", "text", "the name", "one line shown in the report"},
          {"start_model", "path", "required", "interface model file the fit starts from"},
          {"model_out", "path", "DIR/NAME.yaml", "where the fitted model file is written"},
          {"store", "path", "dem_reference/results/calibration", "store of DEM test results"},
          {"dem", "mapping", "required", "the DEM virtual direct shear (`dem.*`)"},
          {"tests", "list", "required", "the virtual tests (`tests[].*`), unique names"},
          {"fit", "mapping", "required", "what is fitted and how (`fit.*`)"},
          {"notes", "text", "none", "free text"},
      }));
  s.push_back(InputSection(
      "dem", "",
      {
          {"specimen", "mapping", "required", "the periodic box and its particles"},
          {"soil", "mapping", "required", "soil particle material (`dem.soil.*`)"},
          {"surface", "mapping", "required", "the rough surface of spheres"},
          {"loading", "mapping", "50 mm/s, 3 mm", "shearing speed and travel"},
          {"numerics", "mapping", "defaults below", "damping, gravity, time step"},
          {"seeds", "list of integers", "[1]", "packing seeds: every test runs once per seed"},
          {"history_every", "integer", "500", "steps between recorded rows", {}, {}, ">= 1"},
          {"length_scale",
           "number",
           "1",
           "particle-size scale f_s: DEM slip and dilation are divided by it before the fit",
           {},
           {},
           "in (0, 1e4]"},
          {"capillary", "mapping", "defaults below",
           "liquid bridges of the tests with suction (`dem.capillary.*`)"},
      }));
  s.push_back(InputSection(
      "dem.capillary", "",
      {
          {"model",
           "",
           "laplace_young",
           "suction-controlled Laplace-Young bridges (pendular regime, docs/theory.md section 8)",
           {"laplace_young"}},
          {"surface_tension",
           "surface tension",
           "0.073 N/m",
           "gamma_t of the prototype's liquid; the DEM's is gamma_t * f_s (scaling law)",
           {},
           {},
           "in (0, 10 N/m]"},
          {"contact_angle",
           "angle",
           "0 deg",
           "liquid-solid contact angle",
           {},
           {},
           "in [0, 90) deg"},
          {"f_s",
           "number",
           "dem.length_scale",
           "particle-size scale of the DEM against the prototype whose capillarity it models",
           {},
           {},
           "in (0, 1e4]"},
      },
      "Only tests with suction > 0 get bridges (and the scaled gamma_t on every material); dry "
      "tests run without, so their stored results keep their hashes."));
  s.push_back(InputSection(
      "dem.specimen", "",
      {
          {"length", "length", "required", "box length along the shear", {}, {}, "in (0, 1 m]"},
          {"width", "length", "required", "box width", {}, {}, "in (0, 1 m]"},
          {"height",
           "length",
           "required",
           "specimen height above the surface spheres",
           {},
           {},
           "in (0, 1 m]"},
          {"d_min", "length", "required", "smallest particle diameter", {}, {}, "in (0, 0.1 m]"},
          {"d_max", "length", "required", "largest particle diameter, >= d_min and <= 0.1 m"},
          {"porosity", "number", "0.40", "target porosity", {}, {}, "in [0.2, 0.9]"},
      }));
  s.push_back(material("dem.soil", "0.8"));
  s.push_back(InputSection(
      "dem.surface", "",
      {
          {"sphere_diameter",
           "length",
           "required",
           "diameter of the surface spheres",
           {},
           {},
           "in (0, 0.1 m]"},
          {"roughness",
           "number",
           "required",
           "normalised roughness R_n = R_max/d50",
           {},
           {},
           "in (0, 10]"},
          {"across_spacing",
           "length",
           "square grid",
           "sphere spacing across the shear direction (the thesis' pipe: 1.07 mm rows)",
           {},
           {},
           "in (0, 0.1 m]"},
          {"material", "mapping", "required", "their material (`dem.surface.material.*`)"},
      }));
  s.push_back(material("dem.surface.material", "0.7"));
  s.push_back(InputSection(
      "dem.loading", "",
      {
          {"velocity", "velocity", "50 mm/s", "surface speed", {}, {}, "> 0"},
          {"displacement", "length", "3 mm", "shear travel of a monotonic test", {}, {}, "> 0"},
      }));
  s.push_back(
      InputSection("dem.numerics", "",
                   {
                       {"damping", "number", "0.2", "local non-viscous damping"},
                       {"gravity", "acceleration", "9.81 m/s^2", "along -z"},
                       {"time_step_factor", "number", "1", "time step over the critical one"},
                   }));
  s.push_back(InputSection(
      "tests[]", "",
      {
          {"name", "text", "required", "unique within the spec (`cnl_34`)"},
          {"control", "", "cnl", "constant normal load or stiffness", {"cnl", "cns"}},
          {"normal_stress",
           "pressure",
           "required",
           "normal stress (initial for CNS), compression +",
           {},
           {},
           "in (0, 100 MPa]"},
          {"cns_stiffness",
           "pressure/length",
           "required for cns",
           "CNS stiffness d sigma_n / d v (control: cns only)",
           {},
           {},
           "in [0, 1e10 kPa/m]"},
          {"roughness",
           "number",
           "dem.surface.roughness",
           "R_n of this test",
           {},
           {},
           "in (0, 10]"},
          {"suction",
           "pressure",
           "0 kPa",
           "matric suction, constant while shearing; > 0: DEM with dem.capillary bridges, model "
           "at this suction",
           {},
           {},
           "in [0, 100 MPa]"},
          {"displacement", "length", "dem.loading.displacement", "monotonic travel", {}, {}, "> 0"},
          {"cycles", "integer", "0", "two-way cycles (0: monotonic)", {}, {}, "in [0, 1000000]"},
          {"amplitude",
           "length",
           "required when cycles > 0",
           "cyclic amplitude",
           {},
           {},
           "in (0, 0.1 m]"},
          {"weight",
           "number",
           "1",
           "weight of this test's curves in the fit",
           {},
           {},
           "in [0, 1e6]"},
      }));
  s.push_back(InputSection(
      "fit", "",
      {
          {"parameters", "list", "required", "the model parameters fitted (`fit.parameters[].*`)"},
          {"curves", "mapping", "defaults below", "weights of the curve kinds"},
          {"lab_targets", "list", "none", "lab data the fitted model must also reproduce"},
          {"pullout_targets", "list", "none",
           "measured pull-outs (cases with `measured:`) the fitted model must also reproduce"},
          {"retention",
           "",
           "start_model",
           "the model's S_r(s): the start model's, or dem: van Genuchten (m = 1 - 1/n) fitted to "
           "the DEM's degree of saturation of the tests with suction",
           {"start_model", "dem"}},
          {"points", "integer", "60", "bins per curve along the travel", {}, {}, "in [5, 2000]"},
          {"starts", "integer", "3", "starting points of the fit", {}, {}, "in [1, 50]"},
          {"max_iterations", "integer", "60", "trust-region iterations per start", {}, {}, ">= 1"},
          {"model_step",
           "length",
           "0.01 mm",
           "slip increment of the model's element tests",
           {},
           {},
           "in (0, 0.1 mm]"},
      }));
  s.push_back(InputSection(
      "fit.parameters[]", "",
      {
          {"name", "", "required",
           "a cns_model constant (delta_cs: M_c = tan delta_cs; band_thickness: t_s)",
           calibration::fittable_parameters()},
          {"start", "the parameter's unit", "required",
           "starting value, strictly between min and max"},
          {"min", "the parameter's unit", "required", "lower bound"},
          {"max", "the parameter's unit", "required", "upper bound, > min"},
      },
      "delta_cs is an angle, band_thickness a length, k_t and k_n pressure/length, c_alpha and "
      "c_zeta 1/length, c_int (the apparent cohesion c_int') and c_s pressures; the others are "
      "plain numbers; each name at most once. For suction: kappa_int (chi_int = S_r^kappa_int), "
      "de_Gamma_s (e_Gamma + de_Gamma_s (1 - S_r)), and the pendular bridges' c_s (cohesion "
      "c_s (1 - S_r)), h_b (h_hat (1 + h_b (1 - S_r))) and t_b (t_s S_r^(-t_b))."));
  s.push_back(InputSection(
      "fit.curves", "",
      {
          {"shear_stress", "mapping", "weight 1", "tau against travel, by the DEM peak |tau|"},
          {"dilation", "mapping", "weight 0.5", "dilation against travel, by its peak"},
          {"normal_stress", "mapping", "weight 0.5",
           "sigma_n against travel (CNS tests), by its peak"},
      }));
  s.push_back(curve("shear_stress", true));
  s.push_back(curve("dilation", false));
  s.push_back(curve("normal_stress", false));
  s.push_back(InputSection(
      "fit.lab_targets[]", "",
      {
          {"quantity",
           "",
           "required",
           "the measured angle",
           {"peak_friction_angle", "critical_friction_angle"}},
          {"normal_stress",
           "pressure",
           "required",
           "normal stress of the model's CNL test",
           {},
           {},
           "in (0, 100 MPa]"},
          {"value", "angle", "required", "measured angle", {}, {}, "in (0, 90) deg"},
          {"weight", "number", "1", "weight against one whole DEM curve", {}, {}, "in [0, 1e6]"},
          {"source", "text", "none", "where the value comes from"},
      }));
  s.push_back(InputSection(
      "fit.pullout_targets[]", "",
      {
          {"case", "path", "required",
           "a pull-out case (kind: pullout) whose `measured:` block gives the quantity; run with "
           "the candidate interface in place of its own"},
          {"quantity", "", "required", "the measured result",
           calibration::pullout_target_quantities()},
          {"weight", "number", "1", "weight against one whole DEM curve", {}, {}, "in [0, 1e6]"},
      }));
  return io::InputSchema(
      "calibration", "Calibration specs (`kind: calibration`)",
      "What `aspi calibrate SPEC.yaml` fits and to which DEM virtual direct-shear tests, e.g. "
      "`cases/calibration/*.yaml`.",
      std::move(s));
}

}  // namespace

const io::InputSchema& calibration_spec_schema() {
  static const io::InputSchema schema = build();
  return schema;
}

}  // namespace aspi::cases
