// Reads a calibration spec (SPEC.yaml): start model, DEM micro-parameters, test matrix, fit setup.
#include "cases/calibration_spec_reader.hpp"

#include <cmath>
#include <set>
#include <stdexcept>

#include "calibration/model_parameters.hpp"
#include "cases/calibration_spec_schema.hpp"
#include "cases/case_setup.hpp"
#include "cases/model_file.hpp"
#include "core/dimension.hpp"
#include "core/errors.hpp"
#include "dem/direct_shear.hpp"
#include "io/input_node.hpp"

namespace aspi::cases {

using calibration::CalibrationSpec;
using calibration::CurveWeight;
using calibration::DemSettings;
using calibration::FitParameter;
using calibration::FitSettings;
using calibration::LabTarget;
using calibration::PulloutTarget;
using calibration::VirtualTest;

namespace {

namespace dim = core::dim;
namespace fs = std::filesystem;

/// A section of the calibration-spec schema (calibration_spec_schema.cpp).
const io::InputSection& schema(const std::string& path) {
  return calibration_spec_schema().section(path);
}

/// `section`: the schema path of `m` ("dem.soil" or "dem.surface.material").
void read_material(const io::InputNode& m, const std::string& section, dem::Material& out) {
  const io::InputSection& keys = schema(section);
  keys.expect_keys(m);
  out.density = keys.read_or(m, "density", out.density);
  out.kn_over_r = keys.read(m, "kn_over_r");
  out.ks_over_kn = keys.read_or(m, "ks_over_kn", out.ks_over_kn);
  out.friction_angle = keys.read(m, "friction");
  out.rolling_stiffness = keys.read_or(m, "rolling_stiffness", out.rolling_stiffness);
  out.rolling_strength = keys.read_or(m, "rolling_strength", out.rolling_strength);
  // No surface_tension here: the tests with suction set it from dem.capillary (scaling law),
  // and a dry test keeps the engine's default so that its content hash stays the stored one.
  try {
    out.validate();
  } catch (const std::invalid_argument& e) {
    m.fail("", e.what());
  }
}

DemSettings read_dem(const io::InputNode& d) {
  schema("dem").expect_keys(d);
  DemSettings s;
  dem::DirectShearSpec& b = s.base;
  const io::InputNode g = d.at("specimen");
  const io::InputSection& specimen = schema("dem.specimen");
  specimen.expect_keys(g);
  b.length = specimen.read(g, "length");
  b.width = specimen.read(g, "width");
  b.height = specimen.read(g, "height");
  b.d_min = specimen.read(g, "d_min");
  b.d_max = specimen.read_in(g, "d_max", {b.d_min, specimen.range("d_min").hi});
  b.porosity = specimen.read_or(g, "porosity", b.porosity);
  b.soil.name = "soil";
  b.soil.friction_angle = 22.0 * M_PI / 180.0;
  b.soil.rolling_stiffness = 0.8;
  b.soil.rolling_strength = 0.8;
  read_material(d.at("soil"), "dem.soil", b.soil);
  const io::InputNode f = d.at("surface");
  const io::InputSection& surface = schema("dem.surface");
  surface.expect_keys(f);
  b.sphere_diameter = surface.read(f, "sphere_diameter");
  b.roughness = surface.read(f, "roughness");
  b.across_spacing = surface.read_or(f, "across_spacing", b.across_spacing);
  b.surface.name = "surface";
  b.surface.kn_over_r = 300e6;
  b.surface.friction_angle = 20.0 * M_PI / 180.0;
  b.surface.rolling_stiffness = 0.7;
  b.surface.rolling_strength = 0.8;
  read_material(f.at("material"), "dem.surface.material", b.surface);
  if (auto l = d.find("loading")) {
    const io::InputSection& loading = schema("dem.loading");
    loading.expect_keys(*l);
    b.velocity = loading.read_or(*l, "velocity", b.velocity);
    b.displacement = loading.read_or(*l, "displacement", b.displacement);
  }
  if (auto n = d.find("numerics")) {
    const io::InputSection& numerics = schema("dem.numerics");
    numerics.expect_keys(*n);
    b.damping = numerics.read_or(*n, "damping", b.damping);
    b.gravity = numerics.read_or(*n, "gravity", b.gravity);
    b.time_step_factor = numerics.read_or(*n, "time_step_factor", b.time_step_factor);
  }
  if (auto q = d.find("seeds")) {
    if (!q->is_sequence() || q->size() == 0) d.fail("seeds", "must be a list of integers");
    s.seeds.clear();
    for (std::size_t i = 0; i < q->size(); ++i) {
      const double v = (*q)[i].as_number();
      if (v < 0.0 || v != std::floor(v)) d.fail("seeds", "must be non-negative integers");
      s.seeds.push_back(static_cast<std::uint64_t>(v));
    }
  }
  s.history_every = schema("dem").read_integer_or(d, "history_every", 500);
  s.length_scale = schema("dem").read_or(d, "length_scale", s.length_scale);
  s.capillary.f_s = s.length_scale;
  if (auto c = d.find("capillary")) {
    const io::InputSection& capillary = schema("dem.capillary");
    capillary.expect_keys(*c);
    if (c->has("model")) capillary.choice(*c, "model");  // laplace_young only
    s.capillary.surface_tension =
        capillary.read_or(*c, "surface_tension", s.capillary.surface_tension);
    s.capillary.contact_angle = capillary.read_or(*c, "contact_angle", s.capillary.contact_angle);
    s.capillary.f_s = capillary.read_or(*c, "f_s", s.capillary.f_s);
  }
  return s;
}

VirtualTest read_test(const io::InputNode& t, const dem::DirectShearSpec& base) {
  const io::InputSection& keys = schema("tests[]");
  keys.expect_keys(t);
  VirtualTest v;
  v.name = t.text("name");
  v.sigma_n = keys.read(t, "normal_stress");
  v.cns = t.has("control") && keys.choice(t, "control") == "cns";
  if (v.cns) v.k_cns = keys.read(t, "cns_stiffness");
  if (!v.cns && t.has("cns_stiffness")) t.fail("cns_stiffness", "only for control: cns");
  v.roughness = keys.read_or(t, "roughness", base.roughness);
  v.suction = keys.read_or(t, "suction", 0.0);
  v.displacement = keys.read_or(t, "displacement", base.displacement);
  v.cycles = keys.read_integer_or(t, "cycles", 0);
  if (v.cycles > 0) v.amplitude = keys.read(t, "amplitude");
  v.weight = keys.read_or(t, "weight", 1.0);
  return v;
}

FitParameter read_parameter(const io::InputNode& p) {
  schema("fit.parameters[]").expect_keys(p);
  FitParameter f;
  f.name = schema("fit.parameters[]").choice(p, "name");
  const core::Dimension d = calibration::parameter_dimension(f.name);
  const bool plain = d == dim::dimensionless;
  auto value = [&](const std::string& key) { return plain ? p.number(key) : p.quantity(key, d); };
  f.lo = value("min");
  f.hi = value("max");
  if (!(f.hi > f.lo)) p.fail("max", "must be above min");
  f.start = value("start");
  if (!(f.start > f.lo && f.start < f.hi)) p.fail("start", "must lie strictly between min and max");
  return f;
}

LabTarget read_lab_target(const io::InputNode& t) {
  const io::InputSection& keys = schema("fit.lab_targets[]");
  keys.expect_keys(t);
  LabTarget l;
  l.quantity = keys.choice(t, "quantity");
  l.sigma_n = keys.read(t, "normal_stress");
  l.value = keys.read(t, "value");
  l.weight = keys.read_or(t, "weight", 1.0);
  l.source = t.text_or("source", "");
  return l;
}

PulloutTarget read_pullout_target(const io::InputNode& t) {
  schema("fit.pullout_targets[]").expect_keys(t);
  PulloutTarget p;
  p.case_file = t.path("case");
  const CaseDefinition c = read_case_file(p.case_file);
  if (c.kind != CaseKind::pullout) t.fail("case", "must be a pull-out case");
  p.interface = c.interface;
  p.box = pullout_box(c);
  p.quantity = schema("fit.pullout_targets[]").choice(t, "quantity");
  const std::optional<double> v = measured_value(c, p.quantity);
  if (!v) t.fail("quantity", "the case gives no measured." + p.quantity);
  const drivers::ShearProtocol& pr = p.box.protocol;
  const bool cyclic_quantity =
      p.quantity == "degradation_factor" || p.quantity == "post_cyclic_factor";
  if (cyclic_quantity && pr.cycles == 0) t.fail("quantity", p.quantity + " needs a cyclic case");
  if (p.quantity == "post_cyclic_factor" && !(pr.post_cyclic_displacement > 0.0))
    t.fail("quantity", "post_cyclic_factor needs a case with a post-cyclic pull");
  p.value = *v;
  p.weight = schema("fit.pullout_targets[]").read_or(t, "weight", 1.0);
  return p;
}

FitSettings read_fit(const io::InputNode& f) {
  schema("fit").expect_keys(f);
  FitSettings s;
  const io::InputNode ps = f.at("parameters");
  if (!ps.is_sequence() || ps.size() == 0) f.fail("parameters", "must be a non-empty list");
  std::set<std::string> seen;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    s.parameters.push_back(read_parameter(ps[i]));
    if (!seen.insert(s.parameters.back().name).second) ps[i].fail("name", "parameter listed twice");
  }
  if (auto c = f.find("curves")) {
    schema("fit.curves").expect_keys(*c);
    auto weight = [&](const std::string& key, CurveWeight& w) {
      if (auto n = c->find(key)) {
        schema("fit.curves." + key).expect_keys(*n);
        w.weight = schema("fit.curves." + key).read(*n, "weight");
        if (n->has("compare"))
          w.shape_only = schema("fit.curves." + key).choice(*n, "compare") == "shape";
      }
    };
    weight("shear_stress", s.shear_stress);
    weight("dilation", s.dilation);
    weight("normal_stress", s.normal_stress);
  }
  if (auto l = f.find("lab_targets")) {
    if (!l->is_sequence()) f.fail("lab_targets", "must be a list");
    for (std::size_t i = 0; i < l->size(); ++i) s.lab_targets.push_back(read_lab_target((*l)[i]));
  }
  if (auto l = f.find("pullout_targets")) {
    if (!l->is_sequence()) f.fail("pullout_targets", "must be a list");
    for (std::size_t i = 0; i < l->size(); ++i)
      s.pullout_targets.push_back(read_pullout_target((*l)[i]));
  }
  if (f.has("retention")) s.retention = schema("fit").choice(f, "retention");
  s.points = schema("fit").read_integer_or(f, "points", s.points);
  s.starts = schema("fit").read_integer_or(f, "starts", s.starts);
  s.max_iterations = schema("fit").read_integer_or(f, "max_iterations", s.max_iterations);
  s.model_step = schema("fit").read_or(f, "model_step", s.model_step);
  return s;
}

}  // namespace

CalibrationSpec read_calibration_spec(const fs::path& file, const fs::path& default_store) {
  const io::InputNode root = io::InputNode::load_file(file);
  schema("").expect_keys(root);
  if (schema("").choice(root, "kind") != "calibration") root.fail("kind", "must be calibration");
  CalibrationSpec s;
  s.file = file;
  s.name = root.text("name");
  for (char c : s.name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-'))
      root.fail("name", "use letters, digits, '_' and '-' only (it names the model file)");
  s.title = root.text_or("title", s.name);
  s.start_model = root.path("start_model");
  s.start = read_interface_model(io::InputNode::load_file(s.start_model));
  if (root.has("model_out")) s.model_out = root.path("model_out");
  s.store = root.has("store") ? root.path("store") : default_store;
  s.dem = read_dem(root.at("dem"));
  const io::InputNode tests = root.at("tests");
  if (!tests.is_sequence() || tests.size() == 0) root.fail("tests", "must be a non-empty list");
  std::set<std::string> names;
  for (std::size_t i = 0; i < tests.size(); ++i) {
    s.tests.push_back(read_test(tests[i], s.dem.base));
    if (!names.insert(s.tests.back().name).second) tests[i].fail("name", "test name used twice");
    try {
      dem::DirectShear probe(calibration::dem_spec_of(s, s.tests.back(), s.dem.seeds.front()));
    } catch (const std::invalid_argument& e) {
      tests[i].fail("", std::string("the DEM rejects this test: ") + e.what());
    }
  }
  s.fit = read_fit(root.at("fit"));
  if (s.fit.retention == "dem") {
    std::set<double> levels;
    for (const VirtualTest& t : s.tests)
      if (t.suction > 0.0) levels.insert(t.suction);
    if (levels.size() < 2)
      root.at("fit").fail("retention",
                          "dem needs tests at two or more suctions > 0 (their DEM degree of "
                          "saturation is what the retention curve is fitted to)");
  }
  for (std::size_t i = 0; i < tests.size(); ++i)
    if (s.tests[i].suction > 0.0 && s.fit.retention == "start_model" &&
        !(s.start.parameters.swrc.a > 0.0))
      tests[i].fail("suction",
                    "the start model has no retention curve (S_r = 1 at every suction); give "
                    "its soil a `retention` or set fit.retention: dem");
  return s;
}

std::optional<double> measured_value(const CaseDefinition& c, const std::string& quantity) {
  using Measured = std::optional<double> MeasuredResults::*;
  static const std::vector<std::pair<std::string, Measured>> fields = {
      {"peak_resistance", &MeasuredResults::peak_resistance},
      {"peak_displacement", &MeasuredResults::peak_displacement},
      {"critical_displacement", &MeasuredResults::critical_displacement},
      {"degradation_factor", &MeasuredResults::degradation_factor},
      {"post_cyclic_factor", &MeasuredResults::post_cyclic_factor},
  };
  for (const auto& [name, field] : fields)
    if (name == quantity) return c.measured.*field;
  throw std::invalid_argument("not a pull-out target quantity: " + quantity);
}

std::vector<fs::path> calibration_spec_folders(const fs::path& root) {
  return {root / "cases" / "calibration",
          root / "dem_reference" / "results" / "calibration_studies" / "specs"};
}

}  // namespace aspi::cases
