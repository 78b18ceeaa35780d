// Runs a measured pull-out case with a candidate interface and picks the targeted quantity.
#include "calibration/pullout_target.hpp"

#include <stdexcept>

#include "drivers/pullout.hpp"
#include "drivers/pullout_metrics.hpp"
#include "interface/cns_interface_model.hpp"

namespace aspi::calibration {

namespace {

/// One quantity a target may name: where the model's value is, and how reports print it (the
/// case's measured value is picked by the calibration-spec reader, cases::measured_value).
struct Quantity {
  const char* name;
  std::optional<double> (*model)(const drivers::PulloutMetrics&);
  double display_scale;  ///< SI -> the printed unit
  const char* unit;
};

const std::vector<Quantity>& quantities() {
  using drivers::PulloutMetrics;
  using Value = std::optional<double>;
  static const std::vector<Quantity> q = {
      {"peak_resistance", [](const PulloutMetrics& m) -> Value { return m.peak_resistance; }, 1e-3,
       "kN/m"},
      {"peak_displacement", [](const PulloutMetrics& m) -> Value { return m.peak_displacement; },
       1e3, "mm"},
      {"critical_displacement",
       [](const PulloutMetrics& m) -> Value { return m.critical_displacement; }, 1e3, "mm"},
      {"degradation_factor", [](const PulloutMetrics& m) { return m.degradation_factor; }, 1.0, ""},
      {"post_cyclic_factor", [](const PulloutMetrics& m) { return m.post_cyclic_factor; }, 1.0, ""},
  };
  return q;
}

const Quantity& quantity_named(const std::string& name) {
  for (const Quantity& q : quantities())
    if (name == q.name) return q;
  throw std::invalid_argument("not a pull-out target quantity: " + name);
}

}  // namespace

const std::vector<std::string>& pullout_target_quantities() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const Quantity& q : quantities()) n.push_back(q.name);
    return n;
  }();
  return names;
}

double pullout_display_value(const std::string& quantity, double si) {
  return si * quantity_named(quantity).display_scale;
}

std::string pullout_display_unit(const std::string& quantity) {
  return quantity_named(quantity).unit;
}

double model_pullout_value(const PulloutTarget& t, const drivers::InterfaceDefinition& interface) {
  const Quantity& q = quantity_named(t.quantity);
  const drivers::PulloutSetup setup = drivers::make_pullout_setup(interface, t.box);
  const interface::CnsInterfaceModel model(interface.parameters);
  const std::optional<double> v =
      q.model(drivers::pullout_metrics(drivers::run_pullout(model, setup), setup.protocol));
  if (!v) throw std::runtime_error(t.case_file.string() + " gives no " + t.quantity);
  return *v;
}

}  // namespace aspi::calibration
