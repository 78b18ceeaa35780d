// Pipeline case files: keys, units and ranges checked at the input boundary, springs per zone
// from ALA 2001 (Appendix B; docs/theory.md section 5) or the interface model's hybrid section
// (docs/theory.md section 3).
#include "cases/pipeline_case.hpp"
#include "cases/pipeline_case_parts.hpp"
#include "cases/pipeline_case_schema.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <stdexcept>
#include <utility>

#include "cases/model_file.hpp"
#include "core/constants.hpp"
#include "core/dimension.hpp"
#include "core/machine_memory.hpp"
#include "core/quantity.hpp"
#include "drivers/pullout_section_builder.hpp"
#include "guidelines/ala2001_axial.hpp"
#include "guidelines/ala2001_transverse.hpp"
#include "guidelines/tzsimple1.hpp"
#include "interface/cns_interface_model.hpp"
#include "io/input_file.hpp"
#include "pipeline/hyperbolic_spring.hpp"
#include "pipeline/soil_spring.hpp"
#include "pipeline/tz_simple1_spring.hpp"

namespace aspi::cases {

namespace dim = core::dim;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kMaxElements = 1e6;

// Mobilisation of the ALA uplift spring as a fraction of H: dense sand and stiff clay.
constexpr double kUpliftFractionGranular = 0.01;
constexpr double kUpliftFractionCohesive = 0.1;

/// A section of the pipeline-case schema (pipeline_case_schema.cpp): its keys and choices.
const io::InputSection& schema(const std::string& path) {
  return pipeline_case_schema().section(path);
}

pipeline::SpringFactory linear_factory(double k) {
  return [k](double) { return std::make_unique<pipeline::LinearSpring>(k); };
}

pipeline::SpringFactory bilinear_factory(double r_pos, double z_pos, double r_neg) {
  return [r_pos, z_pos, r_neg](double) {
    return std::make_unique<pipeline::BilinearSpring>(r_pos, z_pos, r_neg);
  };
}

pipeline::SpringFactory hyperbolic_factory(pipeline::HyperbolicBranch pos,
                                           pipeline::HyperbolicBranch neg) {
  return [pos, neg](double) { return std::make_unique<pipeline::HyperbolicSpring>(pos, neg); };
}

/// The springs of one zone.
struct ZoneFactories {
  double from = 0.0;
  pipeline::SpringFactory axial, lateral, vertical;
};

/// Interface models read once per file (reading calibrates n_b by direct shears).
using ModelCache =
    std::map<std::string, std::pair<drivers::InterfaceDefinition,
                                    std::shared_ptr<const interface::CnsInterfaceModel>>>;

/// Soil strength of a zone as the ALA formulas need it.
struct ZoneSoil {
  double H = 0.0, gamma = 0.0, phi = 0.0, c_u = 0.0;
  bool has_phi = false;
  guidelines::SoilBehaviour behaviour() const {
    return c_u > 0.0 && phi == 0.0 ? guidelines::SoilBehaviour::cohesive
                                   : guidelines::SoilBehaviour::granular;
  }
  guidelines::Ala2001TransverseInput transverse(double D) const {
    return guidelines::Ala2001TransverseInput{D, H, gamma, phi, c_u};
  }
};

/// A `law:` mapping of a transverse direction (lateral: component 1, vertical: 2).
pipeline::SpringFactory read_transverse(const io::InputNode& zone, const std::string& key,
                                        const ZoneSoil& soil, double D, std::string& law) {
  const io::InputNode n = zone.at(key);
  const io::InputSection& section = schema("soil_zones[]." + key);
  law = section.choice(n, "law");
  section.expect_keys(n, law);
  if (law == "linear") {
    return linear_factory(section.read(n, "stiffness"));
  }
  if (!soil.has_phi && !(soil.c_u > 0.0))
    zone.fail(key, "ala_bilinear needs the zone's friction_angle or undrained_strength");
  const guidelines::Ala2001TransverseInput ala = soil.transverse(D);
  if (key == "lateral") {
    const double P_u = guidelines::ala2001_lateral_P_u(ala);
    const double y_u = guidelines::ala2001_lateral_yield_displacement(soil.H, D);
    if (!(P_u > 0.0)) zone.fail(key, "the ALA lateral capacity of this zone is 0");
    if (law == "ala_hyperbolic") return hyperbolic_factory({P_u, y_u}, {P_u, y_u});
    return bilinear_factory(P_u, y_u, P_u);
  }
  // Vertical: uplift (Q_u) above, bearing (Q_d) below. BilinearSpring has one elastic slope,
  // taken from the uplift branch; the bearing branch yields at Q_d / k.
  const double Q_u = guidelines::ala2001_uplift_Q_u(ala);
  const double Q_d = guidelines::ala2001_bearing_Q_d(ala);
  const guidelines::SoilBehaviour b = soil.behaviour();
  const double z_u = guidelines::ala2001_uplift_yield_displacement(
      soil.H, D, b,
      b == guidelines::SoilBehaviour::cohesive ? kUpliftFractionCohesive : kUpliftFractionGranular);
  if (!(Q_u > 0.0) || !(Q_d > 0.0))
    zone.fail(key, "the ALA uplift or bearing capacity of this zone is 0");
  // The hyperbolic spring has a backbone per side: bearing mobilises over 0.1 D (granular) or
  // 0.2 D (cohesive).
  if (law == "ala_hyperbolic")
    return hyperbolic_factory({Q_u, z_u},
                              {Q_d, guidelines::ala2001_bearing_yield_displacement(D, b)});
  return bilinear_factory(Q_u, z_u, Q_d);
}

ZoneFactories read_zone(const io::InputNode& zone, const PipeInput& pipe, PipelineSoilZone& out,
                        ModelCache& cache) {
  const io::InputSection& section = schema("soil_zones[]");
  section.expect_keys(zone);
  const double D = pipe.properties.D;
  ZoneSoil soil;
  soil.H = section.read(zone, "cover");
  soil.gamma = section.read(zone, "unit_weight");
  soil.has_phi = zone.has("friction_angle");
  if (soil.has_phi) soil.phi = section.read(zone, "friction_angle");
  if (zone.has("undrained_strength")) soil.c_u = section.read(zone, "undrained_strength");
  out.cover = soil.H;
  out.unit_weight = soil.gamma;
  const double sigma_c = soil.gamma * soil.H;  // vertical stress at the centreline

  ZoneFactories f;
  const io::InputNode a = zone.at("axial");
  const io::InputSection& axial = schema("soil_zones[].axial");
  out.axial_law = axial.choice(a, "law");
  axial.expect_keys(a, out.axial_law);
  // ALA 2001 T_u of the zone from the axial mapping's coating and optional K0.
  auto ala_T_u = [&]() {
    if (!soil.has_phi && !(soil.c_u > 0.0))
      zone.fail("axial", out.axial_law + " needs the zone's friction_angle or undrained_strength");
    guidelines::Ala2001AxialInput in{};
    in.D = D;
    in.sigma_c = sigma_c;
    in.K0 = axial.read_or(a, "K0", 1.0 - std::sin(soil.phi));
    in.phi = soil.phi;
    in.f = guidelines::coating_factor(axial.choice(a, "coating"));
    in.c_u = soil.c_u;
    const double T_u = guidelines::ala2001_axial_T(in);
    if (!(T_u > 0.0)) zone.fail("axial", "the ALA axial capacity of this zone is 0");
    return T_u;
  };
  if (out.axial_law == "linear") {
    f.axial = linear_factory(axial.read(a, "stiffness"));
  } else if (out.axial_law == "ala_bilinear") {
    const double T_u = ala_T_u();
    const double slip = axial.read(a, "slip_displacement");
    out.axial_capacity = T_u;
    f.axial = bilinear_factory(T_u, slip, T_u);
  } else if (out.axial_law == "tz_simple1") {
    // t_ult given, or the ALA T_u of the zone (coating and optional K0), never both.
    guidelines::TzSimple1Backbone b{};
    b.type = static_cast<guidelines::TzSimple1Type>(axial.read_integer(a, "type"));
    if (a.has("t_ult")) {
      if (a.has("coating") || a.has("K0"))
        a.fail(a.has("coating") ? "coating" : "K0",
               "give either t_ult or the ALA coating (and K0), not both");
      b.t_ult = axial.read(a, "t_ult");
    } else {
      if (!a.has("coating")) a.fail("", "tz_simple1 needs t_ult or the ALA coating that sets T_u");
      b.t_ult = ala_T_u();
    }
    b.z50 = axial.read(a, "z50");
    out.axial_capacity = b.t_ult;
    f.axial = [b](double) { return std::make_unique<pipeline::TzSimple1Spring>(b); };
  } else {
    const double suction = axial.read_or(a, "suction", 0.0);
    const std::string key = a.path("model").lexically_normal().string();
    auto it = cache.find(key);
    if (it == cache.end()) {
      drivers::InterfaceDefinition def = read_interface_model(a.include_or_inline("model"));
      auto model = std::make_shared<const interface::CnsInterfaceModel>(def.parameters, def.name);
      it = cache.emplace(key, std::make_pair(std::move(def), std::move(model))).first;
    }
    const drivers::InterfaceDefinition& def = it->second.first;
    if (suction > 0.0 && !(def.soil.retention.a > 0.0))
      a.fail("suction", "the soil of interface '" + def.name +
                            "' has no retention curve, so it cannot carry suction");
    interface::PipeSectionSetup section =
        drivers::build_pullout_section(def, pipe.geometry, sigma_c, suction);
    // A pipeline's Newton iterates move a node by millimetres at once, and its anchored
    // stretches by round-off: adaptive substeps (PipeSectionSetup::min_substep), and the
    // committed tangent for increments below 1 nm.
    // Bounded below so that a node's slip takes at most 1e5 substeps per metre once the
    // substeps have grown (a 1e-12 m max_substep would take 1e12).
    section.min_substep = axial.read_or(a, "min_substep", 1e-5);
    section.max_substep = axial.read_or(a, "max_substep", std::max(2e-3, section.min_substep));
    if (section.max_substep < section.min_substep)
      a.fail("max_substep", "must be at least min_substep");
    section.substep_tolerance = axial.read_or(a, "substep_tolerance", 2e-3);
    section.linear_slip = 1e-9;
    std::shared_ptr<const interface::InterfaceModel> model = it->second.second;
    out.interface_model = def.name;
    f.axial = [model, section](double) {
      return std::make_unique<pipeline::PipeSectionSpring>(model, section);
    };
  }
  f.lateral = read_transverse(zone, "lateral", soil, D, out.lateral_law);
  f.vertical = read_transverse(zone, "vertical", soil, D, out.vertical_law);
  return f;
}

/// Picks the spring of the zone that holds chainage x (a node on a boundary takes the later).
pipeline::SpringFactory by_chainage(std::vector<ZoneFactories> zones,
                                    pipeline::SpringFactory ZoneFactories::*which) {
  return [zones = std::move(zones), which](double x) {
    std::size_t k = 0;
    while (k + 1 < zones.size() && zones[k + 1].from <= x) ++k;
    return (zones[k].*which)(x);
  };
}

/// One end: `free`, `anchored` (all six dofs held), or a mapping of dofs (ux uy uz rx ry rz) to
/// `fixed`, `free` or a prescribed movement at ground factor 1 (a length for ux uy uz, an angle
/// for rx ry rz, global axes); dofs not listed keep the default (torsion held at the start).
void read_end(const io::InputNode& ends, const std::string& key, std::array<bool, 6>& fixed,
              std::array<double, 6>& prescribed) {
  const io::InputNode n = ends.at(key);
  if (!n.is_map()) {
    const std::string how = ends.choice(key, {"free", "anchored"});
    fixed.fill(how == "anchored");
    if (key == "start" && how == "free") fixed[3] = true;  // torsion: no soil spring holds it
    return;
  }
  static const std::vector<std::string> dofs = {"ux", "uy", "uz", "rx", "ry", "rz"};
  schema("ends." + key).expect_keys(n);
  for (int c = 0; c < 6; ++c) {
    if (!n.has(dofs[c])) continue;
    const std::string text = n.text(dofs[c]);
    if (text == "fixed" || text == "free") {
      fixed[c] = text == "fixed";
      continue;
    }
    fixed[c] = true;
    prescribed[c] = schema("ends." + key).read(n, dofs[c]);
  }
}

void read_ends(const io::InputNode& root, pipeline::PipelineSetup& s) {
  const auto node = root.find("ends");
  if (!node) return;
  schema("ends").expect_keys(*node);
  if (node->has("start")) read_end(*node, "start", s.fixed_start, s.prescribed_start);
  if (node->has("end")) read_end(*node, "end", s.fixed_end, s.prescribed_end);
}

}  // namespace

bool is_pipeline_case_file(const std::filesystem::path& file) {
  try {
    const YAML::Node root = YAML::Load(io::read_input_file(file));
    return root.IsMap() && root["kind"] && root["kind"].IsScalar() &&
           root["kind"].as<std::string>() == "pipeline";
  } catch (const std::exception&) {
    return false;
  }
}

PipelineCase read_pipeline_case(const io::InputNode& root) {
  PipelineCase c;
  c.file = root.file();
  c.name = root.file().stem().string();
  schema("").choice(root, "kind");
  schema("").expect_keys(root);
  c.title = root.text("title");
  const PipeInput pipe = read_pipe(root);
  pipeline::PipelineSetup& s = c.setup;
  s.pipe = pipe.properties;
  s.steel = pipe.steel;
  s.fibres = pipe.fibres;
  read_alignment(root, s);                         // alignment: and geometry: (pipeline_case_pipe)
  s.length = read_pipe_length(root, s.alignment);  // length: or the alignment's
  c.element_size = schema("").read_in(root, "element_size", {0.0, s.length, false, true});
  const double n = std::round(s.length / c.element_size);
  if (n > kMaxElements)
    root.fail("element_size", "gives " + core::format_number(n, 3) + " elements; at most " +
                                  core::format_number(kMaxElements, 3) + " are allowed");
  s.elements = std::max(1, static_cast<int>(n));
  read_ends(root, s);
  read_petsc_options(root, s);              // pipeline_case_solver.cpp
  c.outputs = read_pipeline_outputs(root);  // output: and strain_limits: (pipeline_case_outputs)

  const io::InputNode loads = root.at("loads");
  schema("loads").expect_keys(loads);
  s.ground = read_ground(loads, s.length);
  s.stages = read_stages(loads, s.ground, s.moves_ends());

  // Zones last: an interface model is slow to read (n_b calibration).
  const io::InputNode zones = root.at("soil_zones");
  if (!zones.is_sequence() || zones.size() == 0)
    root.fail("soil_zones", "must be a non-empty list of zones (the first `from: 0 m`)");
  std::vector<ZoneFactories> factories;
  ModelCache cache;
  for (std::size_t i = 0; i < zones.size(); ++i) {
    const io::InputNode z = zones[i];
    if (!z.is_map()) z.fail("", "a soil zone must be a mapping");
    PipelineSoilZone zone;
    zone.from = schema("soil_zones[]").read_in(z, "from", {0.0, s.length, true, false});
    if (i == 0 && zone.from != 0.0)
      z.fail("from", "the first zone must start at 0 m; got " + z.text("from"));
    if (i > 0 && !(zone.from > c.zones.back().from))
      z.fail("from", "zones must be in increasing chainage; got " + z.text("from") + " after " +
                         core::format_quantity(c.zones.back().from, "m"));
    ZoneFactories f = read_zone(z, pipe, zone, cache);
    f.from = zone.from;
    factories.push_back(std::move(f));
    c.zones.push_back(zone);
  }
  s.axial = by_chainage(factories, &ZoneFactories::axial);
  s.lateral = by_chainage(factories, &ZoneFactories::lateral);
  s.vertical = by_chainage(std::move(factories), &ZoneFactories::vertical);
  try {
    s.validate();
  } catch (const std::invalid_argument& e) {
    root.fail("", e.what());
  }
  if (const double machine = core::machine_memory_bytes(); machine > 0.0)
    check_pipeline_memory(root, c, machine);
  // The root's own text, then the files it included, as the reader parsed them.
  const std::vector<io::InputNode::SourceFile>& sources = root.sources();
  c.text = sources.front().text;
  for (std::size_t k = 1; k < sources.size(); ++k)
    c.included_text += sources[k].file.string() + "\n" + sources[k].text + "\n";
  return c;
}

// The need is the measured growth of `aspi bench pipeline`'s peak memory with the element count
// (one rank, 4000 to 16000 elements): 9.5 kB per element with the interface axial law, 4.7 kB
// with the other laws; counted low (8 and 4 kB), so a run that fits is never refused.
void check_pipeline_memory(const io::InputNode& root, const PipelineCase& c, double machine) {
  bool interface = false;
  for (const PipelineSoilZone& z : c.zones) interface = interface || z.axial_law == "interface";
  const double need = c.setup.elements * (interface ? 8e3 : 4e3);  // bytes
  if (need <= machine) return;
  root.fail("element_size", "the pipeline's " + std::to_string(c.setup.elements) +
                                " elements need about " + core::format_number(need / 1e9, 3) +
                                " GB of memory; this machine has " +
                                core::format_number(machine / 1e9, 3) +
                                " GB (use longer elements or a shorter pipe)");
}

PipelineCase read_pipeline_case_file(const std::filesystem::path& file) {
  return read_pipeline_case(io::InputNode::load_file(file));
}

}  // namespace aspi::cases
