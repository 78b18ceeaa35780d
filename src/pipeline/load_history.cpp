// Temperature and pressure histories: tables and generated thermal cycles as load stages.
#include "pipeline/load_history.hpp"

#include <cmath>
#include <stdexcept>

namespace aspi::pipeline {

std::vector<LoadStage> table_stages(const std::vector<LoadHistoryRow>& rows, int steps,
                                    const LoadStage& start) {
  if (steps < 1) throw std::invalid_argument("a history table needs steps >= 1 per row");
  std::vector<LoadStage> stages;
  stages.reserve(rows.size());
  LoadStage previous = start;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const LoadHistoryRow& r = rows[i];
    const std::string name = r.label.empty() ? "row " + std::to_string(i + 1) : r.label;
    if (!std::isfinite(r.dT) || !std::isfinite(r.pressure))
      throw std::invalid_argument("history row '" + name + "' has a non-finite value");
    if (r.pressure < 0.0)
      throw std::invalid_argument("history row '" + name + "' has a negative pressure");
    if (r.dT == previous.dT && r.pressure == previous.pressure) continue;
    LoadStage s = previous;
    s.name = name;
    s.dT = r.dT;
    s.pressure = r.pressure;
    s.steps = steps;
    stages.push_back(s);
    previous = s;
  }
  number_cycles(stages, start);
  return stages;
}

void ThermalCycles::validate() const {
  if (count < 1) throw std::invalid_argument("thermal cycles need count >= 1");
  if (!std::isfinite(dT_low) || !std::isfinite(dT_high) || !(dT_high > dT_low))
    throw std::invalid_argument("thermal cycles need temperature_high > temperature_low");
  if (!(pressure_low >= 0.0) || !(pressure_high >= 0.0) || !std::isfinite(pressure_low) ||
      !std::isfinite(pressure_high))
    throw std::invalid_argument("thermal cycles need finite pressures >= 0");
  if (steps_heat < 1 || steps_cool < 1 || steps_hold < 0)
    throw std::invalid_argument("thermal cycles need steps_heat, steps_cool >= 1, steps_hold >= 0");
}

std::vector<LoadStage> cycle_stages(const ThermalCycles& c, const LoadStage& start) {
  c.validate();
  std::vector<LoadStage> stages;
  stages.reserve(static_cast<std::size_t>(c.count) * (c.steps_hold > 0 ? 3 : 2) + 1);
  LoadStage low = start;
  low.dT = c.dT_low;
  low.pressure = c.pressure_low;
  low.steps = c.steps_cool;
  low.cycle = 0;
  if (start.dT != c.dT_low || start.pressure != c.pressure_low) {
    low.name = "to shut-down state";
    stages.push_back(low);
  }
  LoadStage high = low;
  high.dT = c.dT_high;
  high.pressure = c.pressure_high;
  for (int k = 1; k <= c.count; ++k) {
    const std::string n = std::to_string(k);
    high.name = "heat " + n;
    high.steps = c.steps_heat;
    high.cycle = k;
    stages.push_back(high);
    if (c.steps_hold > 0) {
      LoadStage hold = high;
      hold.name = "hold " + n;
      hold.steps = c.steps_hold;
      stages.push_back(hold);
    }
    low.name = "cool " + n;
    low.cycle = k;
    stages.push_back(low);
  }
  return stages;
}

void number_cycles(std::vector<LoadStage>& stages, const LoadStage& start) {
  int cycle = 0, last_direction = 0;  // last direction of a temperature change: +1, -1, 0
  double dT = start.dT;
  for (LoadStage& s : stages) {
    const int direction = s.dT > dT ? 1 : (s.dT < dT ? -1 : 0);
    if (direction > 0 && last_direction <= 0) ++cycle;
    if (direction != 0) last_direction = direction;
    s.cycle = cycle;
    dT = s.dT;
  }
}

}  // namespace aspi::pipeline
