// The case-file reader's shared pieces: key suggestions, materials, gradations, capillarity.
#include "dem/case_reader.hpp"

#include <algorithm>
#include <vector>

namespace aspi::dem {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

void read_material(Reader r, Material& m) {
  r.quantity("density", Dimension::density, m.density);
  r.quantity("kn_over_r", Dimension::stress, m.kn_over_r);
  r.number("ks_over_kn", m.ks_over_kn);
  r.quantity("friction", Dimension::angle, m.friction_angle);
  r.number("rolling_stiffness", m.rolling_stiffness);
  r.number("rolling_strength", m.rolling_strength);
  r.quantity("surface_tension", Dimension::surface_tension, m.surface_tension);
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
    out.diameters.push_back(g.quantity_of(grad[k][0], key, Dimension::length));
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
  g.quantity("suction", Dimension::stress, suction, model == "laplace_young");
  g.quantity("bridge_volume", Dimension::volume, volume,
             model == "willett" || model == "rabinovich");
  g.quantity("contact_angle", Dimension::angle, theta);
  g.finish();
}

}  // namespace aspi::dem
