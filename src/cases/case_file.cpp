// Case files: keys, units and ranges checked at the input boundary, SI inside (docs/design.md).
#include "cases/case_file.hpp"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "cases/case_file_schema.hpp"
#include "core/constants.hpp"
#include "core/dimension.hpp"
#include "core/quantity.hpp"

namespace aspi::cases {

namespace dim = core::dim;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// A section of the case-file schema (case_file_schema.cpp): its keys and choices.
const io::InputSection& schema(const std::string& path) {
  return element_case_schema().section(path);
}

/// An optional quantity checked against [lo, hi] (SI).
std::optional<double> optional_quantity(const io::InputNode& node, const std::string& key,
                                        const core::Dimension& dimension, double lo, double hi,
                                        bool lo_inclusive = true, bool hi_inclusive = true) {
  if (!node.has(key)) return std::nullopt;
  return node.quantity_in(key, dimension, lo, hi, lo_inclusive, hi_inclusive);
}

std::optional<double> optional_number(const io::InputNode& node, const std::string& key, double lo,
                                      double hi, bool lo_inclusive = true,
                                      bool hi_inclusive = true) {
  if (!node.has(key)) return std::nullopt;
  return node.number_in(key, lo, hi, lo_inclusive, hi_inclusive);
}

/// Reads `protocol:`; `step` (m) is the displacement increment already read.
drivers::ShearProtocol read_protocol(const io::InputNode& root, double step) {
  const io::InputNode p = root.at("protocol");
  const std::string type = schema("protocol").choice(p, "type");
  schema("protocol").expect_keys(p, type);
  drivers::ShearProtocol protocol;
  if (type == "monotonic") {
    protocol.monotonic_displacement =
        p.quantity_in("displacement", dim::length, 0.0, kMaxProtocolTravel, false, true);
    if (protocol.monotonic_displacement < step)
      p.fail("displacement", "must be at least one step (" + core::format_quantity(step, "mm") +
                                 "); got " + p.text("displacement"));
    return protocol;
  }
  protocol.cycles = p.integer("cycles");
  if (protocol.cycles < 0) p.fail("cycles", "must be an integer >= 0; got " + p.text("cycles"));
  protocol.amplitude = p.quantity_in("amplitude", dim::length, 0.0, kInf, true, true);
  if (p.has("post_cyclic_displacement"))
    protocol.post_cyclic_displacement = p.quantity_in("post_cyclic_displacement", dim::length, 0.0,
                                                      kMaxProtocolTravel, false, true);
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
  // them together must stay within kMaxProtocolTravel.
  if (protocol.amplitude <= 0.0)
    p.fail("cycles", std::to_string(protocol.cycles) +
                         " cycles do not fit a displacement protocol of amplitude " +
                         p.text("amplitude") + " (the amplitude must be > 0)");
  const double travel =
      4.0 * protocol.amplitude * protocol.cycles + protocol.post_cyclic_displacement;
  if (travel > kMaxProtocolTravel)
    p.fail("cycles",
           std::to_string(protocol.cycles) + " cycles of amplitude " + p.text("amplitude") +
               " do not fit the displacement protocol: total travel " +
               "4*A*cycles + post-cyclic = " + core::format_quantity(travel, "m", 4) +
               " exceeds the limit of " + core::format_quantity(kMaxProtocolTravel, "m") + "");
  if (protocol.amplitude < step)
    p.fail("amplitude", "must be at least one step (" + core::format_quantity(step, "mm") +
                            "); got " + p.text("amplitude"));
  return protocol;
}

drivers::PipeGeometry read_pipe(const io::InputNode& root) {
  const io::InputNode p = root.at("pipe");
  schema("pipe").expect_keys(p);
  drivers::PipeGeometry pipe;
  pipe.D = p.quantity_in("diameter", dim::length, 0.0, 10.0, false, true);
  pipe.wall = p.quantity_in("wall_thickness", dim::length, 0.0, 0.5 * pipe.D, false, false);
  pipe.density = p.quantity_in("density", dim::density, 0.0, 1e5, false, true);
  pipe.contents_weight =
      optional_quantity(p, "contents_weight", dim::force_per_length, 0.0, kInf).value_or(0.0);
  return pipe;
}

MeasuredResults read_measured(const io::InputNode& root, CaseKind kind) {
  MeasuredResults m;
  const auto node = root.find("measured");
  if (!node) return m;
  const io::InputNode& n = *node;
  schema("measured").expect_keys(n, case_kind_name(kind));
  m.peak_resistance =
      optional_quantity(n, "peak_resistance", dim::force_per_length, 0.0, kInf, false);
  m.critical_displacement =
      optional_quantity(n, "critical_displacement", dim::length, 0.0, 1.0, false);
  m.peak_displacement = optional_quantity(n, "peak_displacement", dim::length, 0.0, 1.0, false);
  m.residual_resistance =
      optional_quantity(n, "residual_resistance", dim::force_per_length, 0.0, kInf);
  m.degradation_factor = optional_number(n, "degradation_factor", 0.0, 10.0, false);
  m.post_cyclic_factor = optional_number(n, "post_cyclic_factor", 0.0, 10.0, false);
  m.settlement = optional_quantity(n, "settlement", dim::length, -1.0, 1.0);
  m.dgamma = optional_quantity(n, "dgamma", dim::unit_weight, -1e5, 1e5);
  m.psi_max = optional_quantity(n, "psi_max", dim::angle, 0.0, core::pi / 2, true, false);
  m.degree_of_saturation = optional_number(n, "degree_of_saturation", 0.0, 1.0);
  m.peak_shear_stress = optional_quantity(n, "peak_shear_stress", dim::pressure, 0.0, kInf, false);
  m.peak_friction_angle =
      optional_quantity(n, "peak_friction_angle", dim::angle, 0.0, core::pi / 2, false, false);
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
  c.step = root.has("step") ? root.quantity_in("step", dim::length, 0.0, kMaxStep, false, true)
                            : kDefaultStep;

  // Everything of the case itself first, so that a typo there is reported before the (slower)
  // interface model is read and calibrated.
  if (c.kind == CaseKind::pullout) {
    c.pipe = read_pipe(root);
    const io::InputNode pipe = root.at("pipe");
    if (pipe.has("ala_coating")) c.ala_coating = schema("pipe").choice(pipe, "ala_coating");
    const io::InputNode box = root.at("box");
    schema("box").expect_keys(box);
    c.nominal_pressure = box.quantity_in("nominal_pressure", dim::pressure, 0.0, 1e8, false, true);
  } else {
    const io::InputNode normal = root.at("normal");
    const std::string type = schema("normal").choice(normal, "type");
    schema("normal").expect_keys(normal, type);
    c.normal_stress = normal.quantity_in("stress", dim::pressure, 0.0, 1e8, false, true);
    c.normal = type == "cns" ? interface::NormalCondition::cns(normal.quantity_in(
                                   "stiffness", dim::stiffness_per_area, 0.0, 1e15, false, true))
                             : interface::NormalCondition::cnl();
  }
  c.suction = root.has("suction") ? root.quantity_in("suction", dim::pressure, 0.0, 1e8) : 0.0;
  c.protocol = read_protocol(root, c.step);
  check_step_count(root, c.protocol, c.step);
  c.measured = read_measured(root, c.kind);

  c.interface = drivers::read_interface_model(root.include_or_inline("interface"));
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
