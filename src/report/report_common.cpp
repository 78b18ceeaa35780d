// Shared report parts: key -> (name, unit), value formats, the inputs, case-file and summary
// sections.
#include "report/report_common.hpp"

#include <cmath>
#include <cstdio>

namespace aspi::report {

std::pair<std::string, std::string> name_and_unit(const std::string& key) {
  // Longest suffixes first, so "_kPa_per_mm" is not read as "_mm".
  static const std::vector<std::pair<std::string, std::string>> suffixes = {
      {"_kN_per_m3", "kN/m^3"},
      {"_kg_per_m3", "kg/m^3"},
      {"_kPa_per_mm", "kPa/mm"},
      {"_kN_per_m", "kN/m"},
      {"_per_K", "1/K"},
      {"_kPa", "kPa"},
      {"_MPa", "MPa"},
      {"_GPa", "GPa"},
      {"_kN", "kN"},
      {"_mm", "mm"},
      {"_deg", "deg"},
      {"_HRA", "HRA"},
      {"_s", "s"},
      {"_K", "K"},
      {"_m", "m"}};
  std::string name = key, unit;
  for (const auto& [suffix, u] : suffixes) {
    if (key.size() > suffix.size() &&
        key.compare(key.size() - suffix.size(), suffix.size(), suffix) == 0) {
      name = key.substr(0, key.size() - suffix.size());
      unit = u;
      break;
    }
  }
  for (char& c : name)
    if (c == '_') c = ' ';
  return {name, unit};
}

std::string format_value(double value) {
  if (!std::isfinite(value)) return "-";
  char buffer[48];
  if (value == std::round(value) && std::abs(value) < 1e9)
    std::snprintf(buffer, sizeof buffer, "%.0f", value);
  else
    std::snprintf(buffer, sizeof buffer, "%.4g", value);
  return buffer;
}

std::vector<std::vector<std::string>> scalar_rows(const nlohmann::json& object,
                                                  const std::string& prefix) {
  std::vector<std::vector<std::string>> rows;
  if (!object.is_object()) return rows;
  for (auto it = object.begin(); it != object.end(); ++it) {
    const nlohmann::json& v = it.value();
    if (v.is_object()) {
      const auto sub = scalar_rows(v, prefix + it.key() + ".");
      rows.insert(rows.end(), sub.begin(), sub.end());
      continue;
    }
    if (v.is_array() || v.is_null()) continue;
    auto [name, unit] = name_and_unit(it.key());
    name = prefix + name;
    if (v.is_number()) {
      rows.push_back({name, format_value(v.get<double>()), unit});
    } else if (v.is_boolean()) {
      rows.push_back({name, v.get<bool>() ? "yes" : "no", unit});
    } else if (v.is_string()) {
      rows.push_back({name, v.get<std::string>(), unit});
    }
  }
  return rows;
}

void add_input_sections(const RunData& run, ReportHtml& page) {
  page.section("inputs", "Inputs");
  if (run.inputs.empty()) {
    page.paragraph(
        "This run directory has no inputs.json (it was written by an older aspi): the "
        "resolved inputs and the interface envelopes are not shown. Run the case again "
        "to get them.");
  } else {
    page.paragraph(
        "The inputs as the run resolved them (models read, defaults applied), in the "
        "units of each row; names follow the case-file keys.");
    page.table("inputs-table", {"input", "value", "unit"}, scalar_rows(run.inputs), 1);
  }
  if (!run.case_text.empty()) {
    page.section("case-file", "Case file (case.yaml, as read by the run)");
    page.preformatted("case-yaml", run.case_text);
  }
}

void add_summary_section(const RunData& run, ReportHtml& page) {
  page.section("summary", "Every number of summary.json");
  page.table("summary-table", {"quantity", "value", "unit"}, scalar_rows(run.summary), 1);
}

std::size_t first_pull_end(const std::vector<double>& displacement) {
  for (std::size_t i = 0; i + 1 < displacement.size(); ++i)
    if (displacement[i + 1] < displacement[i]) return i;
  return displacement.empty() ? 0 : displacement.size() - 1;
}

}  // namespace aspi::report
