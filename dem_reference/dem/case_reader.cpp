// The case-file reader's shared pieces: key suggestions, materials, gradations, capillarity.
#include "dem/case_reader.hpp"

#include <vector>

#include "core/did_you_mean.hpp"
#include "core/quantity.hpp"
#include "io/input_file.hpp"
#include "io/input_node.hpp"

namespace aspi::dem {

CaseError case_error(const core::InputError& e) {
  const core::SourceLocation& at = e.location();
  std::string text = at.file;
  if (at.line > 0) text += ":" + std::to_string(at.line) + ":" + std::to_string(at.column);
  if (!e.key().empty()) text += ": " + e.key();
  return CaseError(text + ": " + e.message());
}

YAML::Node load_case_yaml(const std::string& path, std::uintmax_t limit) {
  try {
    return io::InputNode::from_string(io::read_input_file(path, limit), path).yaml();
  } catch (const core::InputError& e) {
    throw case_error(e);
  }
}

double Reader::quantity_of(const YAML::Node& v, const std::string& key,
                           const core::Dimension& d) const {
  if (!v.IsScalar()) fail(v, key, "expected a " + d.to_string());
  try {
    return core::parse_quantity(v.Scalar(), d);
  } catch (const core::QuantityError& e) {
    fail(v, key, e.what());
  }
}

void Reader::finish() const {
  const std::vector<std::string> allowed(allowed_.begin(), allowed_.end());
  for (const auto& kv : node_) {
    const std::string key = kv.first.as<std::string>();
    if (allowed_.count(key)) continue;
    const std::string suggestion = core::closest_match(key, allowed);
    fail(kv.first, full(key),
         "unknown key" + (suggestion.empty() ? "" : " (did you mean '" + suggestion + "'?)"));
  }
}

void read_material(Reader r, Material& m) {
  r.quantity("density", dim::density, m.density);
  r.quantity("kn_over_r", dim::pressure, m.kn_over_r);
  r.number("ks_over_kn", m.ks_over_kn);
  r.quantity("friction", dim::angle, m.friction_angle);
  r.number("rolling_stiffness", m.rolling_stiffness);
  r.number("rolling_strength", m.rolling_strength);
  r.quantity("surface_tension", dim::surface_tension, m.surface_tension);
  r.finish();
  try {
    m.validate();
  } catch (const std::invalid_argument& e) {
    throw CaseError(e.what());
  }
}

/// specimen.gradation: [[diameter, mass fraction passing], ...], e.g. [["1 mm", 0], ["2 mm", 1]]
/// (absent: `out` stays empty and the uniform [d_min, d_max] applies).
void read_gradation(Reader& g, SizeDistribution& out) {
  const YAML::Node grad = g.sequence("gradation");
  if (!grad) return;
  for (std::size_t k = 0; k < grad.size(); ++k) {
    const std::string key = "specimen.gradation[" + std::to_string(k) + "]";
    if (!grad[k].IsSequence() || grad[k].size() != 2)
      g.fail(grad[k], key, "expected [diameter, passing fraction]");
    out.diameters.push_back(g.quantity_of(grad[k][0], key, dim::length));
    out.passing.push_back(g.number_of(grad[k][1], key));
  }
  try {
    out.validate();
  } catch (const std::invalid_argument& e) {
    g.fail(grad, "specimen.gradation", e.what());
  }
}

void read_capillary(Reader& r, const YAML::Node& root, std::string& model, double& suction,
                    double& volume, double& theta) {
  Reader g = r.child("capillary");
  g.text("model", model);
  if (model != "none" && model != "willett" && model != "rabinovich" && model != "laplace_young")
    g.fail(root["capillary"]["model"], "capillary.model",
           "unknown model '" + model + "' (known: none, willett, rabinovich, laplace_young)");
  g.quantity("suction", dim::pressure, suction, model == "laplace_young");
  g.quantity("bridge_volume", dim::volume, volume, model == "willett" || model == "rabinovich");
  g.quantity("contact_angle", dim::angle, theta);
  g.finish();
}

}  // namespace aspi::dem
