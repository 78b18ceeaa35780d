// Direct-shear outputs: stress ratios, friction angles and dilation in report units.
#include "report/direct_shear_outputs.hpp"

#include <cmath>
#include <stdexcept>

#include "core/constants.hpp"
#include "io/csv_writer.hpp"
#include "io/json_number.hpp"
#include "report/measured_json.hpp"
#include "report/summary_header.hpp"

namespace aspi::report {

using namespace report_unit;

namespace {
constexpr double deg = core::pi / 180.0;

double stress_ratio(const drivers::ShearRecord& r) {
  return r.sigma_n > 0.0 ? std::abs(r.tau) / r.sigma_n : 0.0;
}
}  // namespace

nlohmann::json direct_shear_summary(const cases::CaseResult& result) {
  const cases::CaseDefinition& c = result.prepared.definition;
  const auto& h = result.direct_shear;
  nlohmann::json s = case_summary_header(c);
  const bool cns = c.normal.kind == interface::NormalCondition::Kind::constant_stiffness;
  s["normal_condition"] = cns ? "cns" : "cnl";
  io::put_number(s, "initial_normal_stress_kPa", c.normal_stress / kPa);
  if (cns) io::put_number(s, "k_cns_kPa_per_mm", c.normal.stiffness / kPa_per_mm);
  io::put_number(s, "suction_kPa", c.suction / kPa);
  std::size_t peak = 0;
  double max_v = h.front().v;
  for (std::size_t i = 0; i < h.size(); ++i) {
    if (stress_ratio(h[i]) > stress_ratio(h[peak])) peak = i;
    max_v = std::max(max_v, h[i].v);
  }
  io::put_number(s, "peak_shear_stress_kPa", std::abs(h[peak].tau) / kPa);
  io::put_number(s, "peak_stress_ratio", stress_ratio(h[peak]));
  io::put_number(s, "peak_friction_angle_deg", std::atan(stress_ratio(h[peak])) / deg);
  io::put_number(s, "displacement_at_peak_mm", h[peak].u / mm);
  const drivers::ShearRecord& last = h.back();
  io::put_number(s, "final_shear_stress_kPa", last.tau / kPa);
  io::put_number(s, "final_normal_stress_kPa", last.sigma_n / kPa);
  io::put_number(s, "final_stress_ratio", stress_ratio(last));
  io::put_number(s, "final_friction_angle_deg", std::atan(stress_ratio(last)) / deg);
  io::put_number(s, "final_normal_displacement_mm", last.v / mm);
  io::put_number(s, "max_dilation_mm", max_v / mm);
  s["steps"] = h.size() - 1;
  const nlohmann::json measured = measured_json(c.measured);
  if (!measured.empty()) s["measured"] = measured;
  return s;
}

std::string direct_shear_history_csv(const cases::CaseResult& result) {
  const int e_index = result.prepared.model->info().index_of("void_ratio");
  if (e_index < 0)
    throw std::logic_error("direct shear output: the model has no 'void_ratio' variable");
  io::CsvWriter csv({"step", "displacement_mm", "shear_stress_kPa", "normal_stress_kPa",
                     "normal_displacement_mm", "void_ratio"});
  const auto& h = result.direct_shear;
  for (std::size_t i = 0; i < h.size(); ++i) {
    const drivers::ShearRecord& r = h[i];
    csv.add_row({static_cast<double>(i), r.u / mm, r.tau / kPa, r.sigma_n / kPa, r.v / mm,
                 r.internal.at(static_cast<std::size_t>(e_index))});
  }
  return csv.str();
}

}  // namespace aspi::report
