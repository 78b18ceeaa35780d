// Contact law composition: the slot registry table, option validation and fixed evaluation order.
#include "dem/contact_law.hpp"

#include <cmath>
#include <functional>
#include <stdexcept>

#include "dem/capillary_models.hpp"
#include "dem/contact_kernel.hpp"
#include "dem/normal_models.hpp"
#include "dem/rolling_models.hpp"
#include "dem/tangential_models.hpp"

namespace aspi::dem {

void set_capillary(ContactLawSpec& law, const std::string& model, double contact_angle,
                   double suction, double bridge_volume) {
  if (model == "none") return;
  law.capillary = model;
  law.options["contact_angle"] = contact_angle;
  if (model == "laplace_young") {
    law.options["suction"] = suction;
  } else {
    law.options["bridge_volume"] = bridge_volume;
  }
}

const std::vector<RegistryEntry>& contact_registry() {
  static const std::vector<RegistryEntry> table = {
      {"normal", "linear", {}},
      {"normal", "linear_dashpot", {"clip_tension"}},
      {"tangential", "none", {}},
      {"tangential", "coulomb", {}},
      {"rolling", "none", {}},
      {"rolling", "epp", {}},
      {"capillary", "none", {}},
      {"capillary", "willett", {"bridge_volume", "contact_angle"}},
      {"capillary", "rabinovich", {"bridge_volume", "contact_angle"}},
      {"capillary", "laplace_young", {"suction", "contact_angle"}},
  };
  return table;
}

namespace {

const RegistryEntry& find_entry(const std::string& slot, const std::string& name) {
  std::string known;
  for (const auto& e : contact_registry()) {
    if (e.slot != slot) continue;
    if (e.name == name) return e;
    known += (known.empty() ? "" : ", ") + e.name;
  }
  throw std::invalid_argument("contact law: unknown " + slot + " model '" + name +
                              "' (known: " + known + ")");
}

double option(const ContactLawSpec& s, const std::string& key, double fallback) {
  const auto it = s.options.find(key);
  return it == s.options.end() ? fallback : it->second;
}

}  // namespace

ContactLaw::ContactLaw(const ContactLawSpec& spec) : spec_(spec) {
  const RegistryEntry* used[4] = {
      &find_entry("normal", spec.normal), &find_entry("tangential", spec.tangential),
      &find_entry("rolling", spec.rolling), &find_entry("capillary", spec.capillary)};
  for (const auto& [key, value] : spec.options) {
    bool known = false;
    for (const auto* e : used)
      for (const auto& o : e->options) known = known || o == key;
    if (!known)
      throw std::invalid_argument("contact law: option '" + key +
                                  "' is not read by the chosen models");
    if (!std::isfinite(value))
      throw std::invalid_argument("contact law: option '" + key + "' is not finite");
  }
  if (spec.normal == "linear") {
    normal_ = std::make_unique<NormalLinear>();
  } else {
    normal_ = std::make_unique<NormalLinearDashpot>(option(spec, "clip_tension", 1.0) != 0.0);
  }
  if (spec.tangential == "none") {
    tangential_ = std::make_unique<TangentialNone>();
  } else {
    tangential_ = std::make_unique<TangentialCoulomb>();
  }
  if (spec.rolling == "none") {
    rolling_ = std::make_unique<RollingNone>();
  } else {
    rolling_ = std::make_unique<RollingEpp>();
  }
  if (spec.capillary == "none") {
    capillary_ = std::make_unique<CapillaryNone>();
  } else if (spec.capillary == "laplace_young") {
    if (!spec.options.count("suction"))
      throw std::invalid_argument("contact law: capillary 'laplace_young' needs suction");
    capillary_ = std::make_unique<CapillaryLaplaceYoung>(option(spec, "suction", 0.0),
                                                         option(spec, "contact_angle", 0.0));
  } else {
    if (!spec.options.count("bridge_volume"))
      throw std::invalid_argument("contact law: capillary '" + spec.capillary +
                                  "' needs bridge_volume");
    const auto law = spec.capillary == "willett" ? CapillaryClosedForm::Law::willett
                                                 : CapillaryClosedForm::Law::rabinovich;
    capillary_ = std::make_unique<CapillaryClosedForm>(law, option(spec, "bridge_volume", 0.0),
                                                       option(spec, "contact_angle", 0.0));
  }
  off_t_ = normal_->history_size();
  off_r_ = off_t_ + tangential_->history_size();
  const int off_c = off_r_ + rolling_->history_size();
  stride_ = off_c + capillary_->history_size();
  layout_.dashpot = spec.normal == "linear_dashpot";
  layout_.clip_tension = option(spec, "clip_tension", 1.0) != 0.0;
  layout_.tangential = tangential_->active();
  layout_.rolling = rolling_->active();
  layout_.capillary = capillary_->active();
  layout_.off_t = off_t_;
  layout_.off_r = off_r_;
  layout_.off_c = off_c;
}

bool ContactLaw::evaluate(const ContactGeometry& g, const PairParams& p, double* history,
                          ContactResult& out) const {
  return with_kernel(*this,
                     [&](auto kernel) { return kernel.evaluate(*this, g, p, history, out); });
}

double ContactLaw::stored_energy(const ContactGeometry& g, const PairParams& p,
                                 const double* history) const {
  if (g.delta <= 0.0) return 0.0;
  return normal_->stored_energy(g, p, history) + tangential_->stored_energy(p, history + off_t_) +
         rolling_->stored_energy(p, history + off_r_);
}

}  // namespace aspi::dem
