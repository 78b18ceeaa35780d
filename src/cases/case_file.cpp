// Case files: keys, units and ranges checked at the input boundary, SI inside (docs/design.md).
#include "cases/case_file.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "cases/case_file_schema.hpp"
#include "cases/model_file.hpp"
#include "core/quantity.hpp"

namespace aspi::cases {

namespace {

/// A section of the case-file schema (case_file_schema.cpp): its keys and choices.
const io::InputSection& schema(const std::string& path) {
  return element_case_schema().section(path);
}

/// Reads `protocol:`; `step` (m) is the displacement increment already read.
drivers::ShearProtocol read_protocol(const io::InputNode& root, double step) {
  const io::InputNode p = root.at("protocol");
  const io::InputSection& section = schema("protocol");
  const std::string type = section.choice(p, "type");
  section.expect_keys(p, type);
  // The longest pull is also the limit of the protocol's whole travel (the section's note).
  const double max_travel = section.range("displacement").hi;
  drivers::ShearProtocol protocol;
  if (type == "monotonic") {
    protocol.monotonic_displacement = section.read(p, "displacement");
    if (protocol.monotonic_displacement < step)
      p.fail("displacement", "must be at least one step (" + core::format_quantity(step, "mm") +
                                 "); got " + p.text("displacement"));
    return protocol;
  }
  protocol.cycles = section.read_integer(p, "cycles");
  protocol.amplitude = section.read(p, "amplitude");
  protocol.post_cyclic_displacement =
      section.read_or(p, "post_cyclic_displacement", protocol.post_cyclic_displacement);
  if (protocol.cycles == 0) {
    // No cycles: the protocol is the post-cyclic pull alone (a monotonic test).
    if (protocol.post_cyclic_displacement <= 0.0)
      p.fail("cycles",
             "a cyclic protocol with 0 cycles needs a post_cyclic_displacement (or use type: "
             "monotonic)");
    protocol.monotonic_displacement = protocol.post_cyclic_displacement;
    protocol.post_cyclic_displacement = 0.0;
    protocol.amplitude = 0.0;
    return protocol;
  }
  // "More cycles than fit the displacement protocol": a cycle needs travel (A > 0) and all of
  // them together must stay within max_travel.
  if (protocol.amplitude <= 0.0)
    p.fail("cycles", std::to_string(protocol.cycles) +
                         " cycles do not fit a displacement protocol of amplitude " +
                         p.text("amplitude") + " (the amplitude must be > 0)");
  const double travel =
      4.0 * protocol.amplitude * protocol.cycles + protocol.post_cyclic_displacement;
  if (travel > max_travel)
    p.fail("cycles", std::to_string(protocol.cycles) + " cycles of amplitude " +
                         p.text("amplitude") +
                         " do not fit the displacement protocol: total travel " +
                         "4*A*cycles + post-cyclic = " + core::format_quantity(travel, "m", 4) +
                         " exceeds the limit of " + core::format_quantity(max_travel, "m") + "");
  if (protocol.amplitude < step)
    p.fail("amplitude", "must be at least one step (" + core::format_quantity(step, "mm") +
                            "); got " + p.text("amplitude"));
  return protocol;
}

drivers::PipeGeometry read_pipe(const io::InputNode& root) {
  const io::InputNode p = root.at("pipe");
  const io::InputSection& section = schema("pipe");
  section.expect_keys(p);
  drivers::PipeGeometry pipe;
  pipe.D = section.read(p, "diameter");
  pipe.wall = section.read_in(p, "wall_thickness", {0.0, 0.5 * pipe.D, false, false});
  pipe.density = section.read(p, "density");
  pipe.contents_weight = section.read_or(p, "contents_weight", 0.0);
  return pipe;
}

MeasuredResults read_measured(const io::InputNode& root, CaseKind kind) {
  MeasuredResults m;
  const auto node = root.find("measured");
  if (!node) return m;
  const io::InputNode& n = *node;
  const io::InputSection& section = schema("measured");
  section.expect_keys(n, case_kind_name(kind));
  m.peak_resistance = section.read_optional(n, "peak_resistance");
  m.critical_displacement = section.read_optional(n, "critical_displacement");
  m.peak_displacement = section.read_optional(n, "peak_displacement");
  m.residual_resistance = section.read_optional(n, "residual_resistance");
  m.degradation_factor = section.read_optional(n, "degradation_factor");
  m.post_cyclic_factor = section.read_optional(n, "post_cyclic_factor");
  m.settlement = section.read_optional(n, "settlement");
  m.dgamma = section.read_optional(n, "dgamma");
  m.psi_max = section.read_optional(n, "psi_max");
  m.degree_of_saturation = section.read_optional(n, "degree_of_saturation");
  m.peak_shear_stress = section.read_optional(n, "peak_shear_stress");
  m.peak_friction_angle = section.read_optional(n, "peak_friction_angle");
  return m;
}

/// The increments a test runs are its travel over the step; each keeps a history row, so the
/// count is bounded before anything runs (1e6: the longest protocol, 2 m, at 2 um steps).
constexpr double kMaxSteps = 1e6;

void check_step_count(const io::InputNode& root, const drivers::ShearProtocol& p, double step) {
  const double travel = p.cycles > 0 ? 4.0 * p.amplitude * p.cycles + p.post_cyclic_displacement
                                     : p.monotonic_displacement;
  const double steps = travel / step;
  if (steps > kMaxSteps)
    root.fail(root.has("step") ? "step" : "protocol",
              "the protocol's " + core::format_quantity(travel, "mm") + " of travel in steps of " +
                  core::format_quantity(step, "mm") + " are " + core::format_number(steps, 3) +
                  " steps; at most " + core::format_number(kMaxSteps, 3) +
                  " are allowed (use a larger step)");
}

}  // namespace

const char* case_kind_name(CaseKind kind) {
  return kind == CaseKind::pullout ? "pullout" : "direct_shear";
}

CaseDefinition read_case(const io::InputNode& root) {
  CaseDefinition c;
  c.file = root.file();
  c.name = root.file().stem().string();
  const std::string kind = schema("").choice(root, "kind");
  c.kind = kind == "pullout" ? CaseKind::pullout : CaseKind::direct_shear;
  schema("").expect_keys(root, kind);
  c.title = root.text("title");
  c.step = schema("").read_or(root, "step", kDefaultStep);

  // Everything of the case itself first, so that a typo there is reported before the (slower)
  // interface model is read and calibrated.
  if (c.kind == CaseKind::pullout) {
    c.pipe = read_pipe(root);
    const io::InputNode pipe = root.at("pipe");
    if (pipe.has("ala_coating")) c.ala_coating = schema("pipe").choice(pipe, "ala_coating");
    const io::InputNode box = root.at("box");
    schema("box").expect_keys(box);
    c.nominal_pressure = schema("box").read(box, "nominal_pressure");
  } else {
    const io::InputNode normal = root.at("normal");
    const io::InputSection& section = schema("normal");
    const std::string type = section.choice(normal, "type");
    section.expect_keys(normal, type);
    c.normal_stress = section.read(normal, "stress");
    c.normal = type == "cns" ? interface::NormalCondition::cns(section.read(normal, "stiffness"))
                             : interface::NormalCondition::cnl();
  }
  c.suction = schema("").read_or(root, "suction", 0.0);
  c.protocol = read_protocol(root, c.step);
  check_step_count(root, c.protocol, c.step);
  c.measured = read_measured(root, c.kind);

  c.interface = read_interface_model(root.include_or_inline("interface"));
  if (c.suction > 0.0 && !(c.interface.soil.retention.a > 0.0))
    root.fail("suction", "the soil of interface '" + c.interface.name +
                             "' has no retention curve, so it cannot carry suction; use 0 kPa "
                             "or a model with `retention:`");
  return c;
}

CaseDefinition read_case_file(const std::filesystem::path& file) {
  return read_case(io::InputNode::load_file(file));
}

}  // namespace aspi::cases
