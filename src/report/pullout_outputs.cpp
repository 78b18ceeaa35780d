// Pull-out outputs: SI results converted to kN/m, kPa and mm, named with their units.
#include "report/pullout_outputs.hpp"

#include "interface/pipe_section.hpp"
#include "io/csv_writer.hpp"
#include "io/json_number.hpp"
#include "report/measured_json.hpp"
#include "report/summary_header.hpp"

namespace aspi::report {

using namespace report_unit;

nlohmann::json pullout_summary(const cases::CaseResult& result) {
  const cases::CaseDefinition& c = result.prepared.definition;
  const drivers::PulloutMetrics& m = *result.metrics;
  const interface::PipeSectionSetup& section = result.prepared.pullout.section;
  nlohmann::json s = case_summary_header(c);
  io::put_number(s, "nominal_pressure_kPa", c.nominal_pressure / kPa);
  io::put_number(s, "suction_kPa", c.suction / kPa);
  io::put_number(s, "diameter_mm", c.pipe.D / mm);
  io::put_number(s, "k_cns_kPa_per_mm", section.k_cns / kPa_per_mm);
  io::put_number(s, "K0", section.K0);
  io::put_number(s, "initial_mean_contact_pressure_kPa",
                 result.pullout.front().mean_pressure / kPa);
  io::put_number(s, "peak_resistance_kN_per_m", m.peak_resistance / kN_per_m);
  io::put_number(s, "critical_displacement_mm", m.critical_displacement / mm);
  io::put_number(s, "peak_displacement_mm", m.peak_displacement / mm);
  io::put_number(s, "residual_resistance_kN_per_m", m.residual_resistance / kN_per_m);
  io::put_number(s, "final_settlement_mm", m.final_settlement / mm);
  s["steps"] = result.pullout.size() - 1;
  if (!m.cycles.empty()) {
    nlohmann::json cycles = nlohmann::json::array();
    for (std::size_t k = 0; k < m.cycles.size(); ++k) {
      nlohmann::json row = nlohmann::json::object();
      row["cycle"] = k + 1;
      io::put_number(row, "loading_peak_kN_per_m", m.cycles[k].loading_peak / kN_per_m);
      io::put_number(row, "unloading_peak_kN_per_m", m.cycles[k].unloading_peak / kN_per_m);
      cycles.push_back(row);
    }
    s["cycles"] = cycles;
  }
  if (m.degradation_factor) io::put_number(s, "degradation_factor", *m.degradation_factor);
  if (m.post_cyclic_factor) io::put_number(s, "post_cyclic_factor", *m.post_cyclic_factor);
  const nlohmann::json measured = measured_json(c.measured);
  if (!measured.empty()) s["measured"] = measured;
  return s;
}

std::string pullout_history_csv(const cases::CaseResult& result) {
  std::vector<std::string> columns = {"step", "displacement_mm", "force_kN_per_m",
                                      "mean_contact_pressure_kPa"};
  for (const char* name : interface::PipeSection::point_names())
    columns.push_back(std::string(name) + "_pressure_kPa");
  columns.push_back("mean_shear_stress_kPa");
  columns.push_back("settlement_mm");
  io::CsvWriter csv(columns);
  std::vector<double> row(columns.size());
  for (std::size_t i = 0; i < result.pullout.size(); ++i) {
    const drivers::PulloutRecord& r = result.pullout[i];
    std::size_t j = 0;
    row[j++] = static_cast<double>(i);
    row[j++] = r.u / mm;
    row[j++] = r.T / kN_per_m;
    row[j++] = r.mean_pressure / kPa;
    for (double p : r.pressure) row[j++] = p / kPa;
    row[j++] = r.mean_shear / kPa;
    row[j++] = r.settlement / mm;
    csv.add_row(row);
  }
  return csv.str();
}

}  // namespace aspi::report
