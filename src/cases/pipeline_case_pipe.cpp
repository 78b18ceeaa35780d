// Pipeline case reader, the pipe: section, elastic constants, density and contents, steel law,
// alignment and geometric nonlinearity.
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "cases/pipeline_case_parts.hpp"
#include "cases/pipeline_case_schema.hpp"
#include "core/dimension.hpp"

namespace aspi::cases {

namespace dim = core::dim;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// A section of the pipeline-case schema (pipeline_case_schema.cpp): its keys and choices.
const io::InputSection& schema(const std::string& path) {
  return pipeline_case_schema().section(path);
}

pipeline::SteelLaw read_steel(const io::InputNode& p, const pipeline::PipeProperties& pp,
                              int& fibres) {
  pipeline::SteelLaw steel;
  steel.E = pp.E;
  const auto node = p.find("steel");
  if (!node) return steel;
  const io::InputNode& st = *node;
  if (!st.is_map()) p.fail("steel", "must be a mapping with `law:` and the grade");
  const std::string law = schema("pipe.steel").choice(st, "law");
  schema("pipe.steel").expect_keys(st, law);
  if (law == "elastic") return steel;
  if (law == "bilinear") {
    steel.kind = pipeline::SteelLaw::Kind::bilinear;
  } else {
    steel.kind = pipeline::SteelLaw::Kind::ramberg_osgood;
  }
  // Yield is the stress at 0.5 % total strain, so it must lie below E * 0.5 %.
  const io::InputSection& sec = schema("pipe.steel");
  steel.sigma_y = sec.read_in(st, "yield_strength", {0.0, 0.005 * pp.E, false, false});
  steel.sigma_u = sec.read_in(st, "ultimate_strength", {steel.sigma_y, kInf});
  if (steel.kind == pipeline::SteelLaw::Kind::bilinear) {
    steel.eps_u = st.has("uniform_strain")
                      ? sec.read_in(st, "uniform_strain", {steel.sigma_y / pp.E, 1.0, false, true})
                      : 0.05;
    if (!(steel.eps_u > steel.sigma_y / pp.E))
      st.fail("uniform_strain", "must exceed the yield strain yield_strength / youngs_modulus");
  } else {
    steel.n = sec.read(st, "exponent");
  }
  fibres = sec.read_integer_or(st, "fibres", fibres);
  return steel;
}

pipeline::AlignmentVertex read_vertex(const io::InputNode& v, bool interior) {
  pipeline::AlignmentVertex out;
  if (v.is_sequence()) {
    if (v.size() != 3)
      v.fail("", "a vertex is [x, y, z] with units (e.g. [0 m, 0 m, -1.2 m]) or a mapping");
    out.x = v[0].as_quantity(dim::length);
    out.y = v[1].as_quantity(dim::length);
    out.z = v[2].as_quantity(dim::length);
    return out;
  }
  if (!v.is_map())
    v.fail("", "a vertex is [x, y, z] with units (e.g. [0 m, 0 m, -1.2 m]) or {x: , y: , z: }");
  schema("alignment[]").expect_keys(v, interior ? "interior" : "");
  const io::InputSection& sec = schema("alignment[]");
  out.x = sec.read(v, "x");
  out.y = sec.read(v, "y");
  out.z = sec.read(v, "z");
  if (v.has("bend_radius")) out.bend_radius = sec.read(v, "bend_radius");
  return out;
}

}  // namespace

PipeInput read_pipe(const io::InputNode& root) {
  const io::InputNode p = root.at("pipe");
  const io::InputSection& sec = schema("pipe");
  sec.expect_keys(p);
  PipeInput pipe;
  pipeline::PipeProperties& pp = pipe.properties;
  pp.D = sec.read(p, "diameter");
  pp.t = sec.read_in(p, "wall_thickness", {0.0, 0.5 * pp.D, false, false});
  pp.E = sec.read(p, "youngs_modulus");
  pp.nu = sec.read(p, "poisson_ratio");
  pp.alpha = sec.read(p, "thermal_expansion");
  pipe.geometry.D = pp.D;
  pipe.geometry.wall = pp.t;
  pipe.geometry.density = sec.read(p, "density");
  pipe.geometry.contents_weight = sec.read_or(p, "contents_weight", 0.0);
  pipe.steel = read_steel(p, pp, pipe.fibres);
  return pipe;
}

void read_alignment(const io::InputNode& root, pipeline::PipelineSetup& s) {
  if (root.has("geometry")) {
    using Geometry = pipeline::PipelineSetup::Geometry;
    const std::string g = schema("").choice(root, "geometry");
    s.geometry = g == "corotational" ? Geometry::corotational
                 : g == "nonlinear"  ? Geometry::nonlinear
                                     : Geometry::linear;
  }
  const auto node = root.find("alignment");
  if (!node) return;
  const io::InputNode& a = *node;
  if (!a.is_sequence() || a.size() < 2)
    root.fail("alignment", "must be a list of at least two vertices, e.g. [0 m, 0 m, -1.2 m]");
  std::vector<pipeline::AlignmentVertex> vertices;
  for (std::size_t i = 0; i < a.size(); ++i)
    vertices.push_back(read_vertex(a[i], i > 0 && i + 1 < a.size()));
  try {
    s.alignment = pipeline::Alignment(std::move(vertices));
  } catch (const std::invalid_argument& e) {
    root.fail("alignment", e.what());
  }
}

double read_pipe_length(const io::InputNode& root, const pipeline::Alignment& alignment) {
  if (!root.has("length") && !alignment.empty()) return alignment.length();
  const double length = schema("").read(root, "length");
  if (!alignment.empty() && std::abs(length - alignment.length()) > 1e-3)
    root.fail("length", "differs from the alignment's path length " +
                            std::to_string(alignment.length()) +
                            " m; leave `length:` out to take the alignment's");
  return alignment.empty() ? length : alignment.length();
}

}  // namespace aspi::cases
