// Runs a measured pull-out case with a candidate interface and picks the targeted quantity.
#include "calibration/pullout_target.hpp"

#include <stdexcept>

#include "drivers/case_setup.hpp"
#include "drivers/pullout.hpp"
#include "drivers/pullout_metrics.hpp"
#include "interface/cns_interface_model.hpp"

namespace aspi::calibration {

const std::vector<std::string>& pullout_target_quantities() {
  static const std::vector<std::string> q = {"peak_resistance", "peak_displacement",
                                             "critical_displacement", "degradation_factor",
                                             "post_cyclic_factor"};
  return q;
}

std::optional<double> measured_value(const drivers::CaseDefinition& c,
                                     const std::string& quantity) {
  if (quantity == "peak_resistance") return c.measured.peak_resistance;
  if (quantity == "peak_displacement") return c.measured.peak_displacement;
  if (quantity == "critical_displacement") return c.measured.critical_displacement;
  if (quantity == "degradation_factor") return c.measured.degradation_factor;
  if (quantity == "post_cyclic_factor") return c.measured.post_cyclic_factor;
  throw std::invalid_argument("not a pull-out target quantity: " + quantity);
}

double pullout_display_value(const std::string& quantity, double si) {
  if (quantity == "peak_resistance") return si * 1e-3;  // N/m -> kN/m
  if (quantity == "peak_displacement" || quantity == "critical_displacement")
    return si * 1e3;  // m -> mm
  return si;
}

std::string pullout_display_unit(const std::string& quantity) {
  if (quantity == "peak_resistance") return "kN/m";
  if (quantity == "peak_displacement" || quantity == "critical_displacement") return "mm";
  return "";
}

double model_pullout_value(const PulloutTarget& t, const drivers::InterfaceDefinition& interface) {
  drivers::CaseDefinition c = t.pullout;
  c.interface = interface;
  const drivers::PulloutSetup setup = drivers::make_pullout_setup(c);
  const interface::CnsInterfaceModel model(interface.parameters);
  const drivers::PulloutMetrics m =
      drivers::pullout_metrics(drivers::run_pullout(model, setup), setup.protocol);
  std::optional<double> v;
  if (t.quantity == "peak_resistance") v = m.peak_resistance;
  if (t.quantity == "peak_displacement") v = m.peak_displacement;
  if (t.quantity == "critical_displacement") v = m.critical_displacement;
  if (t.quantity == "degradation_factor") v = m.degradation_factor;
  if (t.quantity == "post_cyclic_factor") v = m.post_cyclic_factor;
  if (!v) throw std::runtime_error(t.case_file.string() + " gives no " + t.quantity);
  return *v;
}

}  // namespace aspi::calibration
