// Validation table: runs' peaks, ALA 2001 and thesis closed-form baselines, RMSE of T/(pi D).
#include "report/validation_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/constants.hpp"
#include "io/input_node.hpp"
#include "io/json_number.hpp"
#include "report/guideline_baselines.hpp"

namespace aspi::report {

std::vector<std::filesystem::path> validation_case_files(const std::filesystem::path& directory) {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(directory))
    if (entry.is_regular_file() && entry.path().extension() == ".yaml")
      files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  std::vector<std::filesystem::path> selected;
  for (const auto& file : files) {
    try {
      const io::InputNode root = io::InputNode::load_file(file);
      const auto measured = root.find("measured");
      if (measured && measured->has("peak_resistance")) selected.push_back(file);
    } catch (const std::exception&) {
      selected.push_back(file);  // running it reports the error with its location
    }
  }
  return selected;
}

double rmse_normalised(const std::vector<ValidationTest>& tests, double ValidationTest::*column) {
  if (tests.empty()) return 0.0;
  double sum = 0.0;
  for (const auto& t : tests) {
    const double error = (t.*column - t.measured) / (core::pi * t.D);
    sum += error * error;
  }
  return std::sqrt(sum / static_cast<double>(tests.size()));
}

ValidationTable build_validation_table(const std::vector<const cases::CaseResult*>& results) {
  ValidationTable table;
  for (const cases::CaseResult* r : results) {
    const cases::CaseDefinition& c = r->prepared.definition;
    if (c.kind != cases::CaseKind::pullout || !r->metrics || !c.measured.peak_resistance) continue;
    ValidationTest t;
    t.name = c.name;
    t.D = c.pipe.D;
    t.measured = *c.measured.peak_resistance;
    t.aspi = r->metrics->peak_resistance;
    t.ala2001 = ala2001_baseline_T(c);
    t.thesis = thesis_baseline_T(c);
    (in_unsaturated_set(c) ? table.unsaturated : table.dry).tests.push_back(t);
  }
  for (ValidationSet* set : {&table.dry, &table.unsaturated}) {
    set->rmse_aspi = rmse_normalised(set->tests, &ValidationTest::aspi);
    set->rmse_ala2001 = rmse_normalised(set->tests, &ValidationTest::ala2001);
    set->rmse_thesis = rmse_normalised(set->tests, &ValidationTest::thesis);
  }
  return table;
}

namespace {

nlohmann::json set_json(const ValidationSet& set) {
  nlohmann::json out = nlohmann::json::object();
  nlohmann::json rmse = nlohmann::json::object();
  if (!set.tests.empty()) {
    io::put_number(rmse, "aspi", set.rmse_aspi / 1e3);
    io::put_number(rmse, "ala2001", set.rmse_ala2001 / 1e3);
    io::put_number(rmse, "thesis", set.rmse_thesis / 1e3);
  }
  out["rmse_kPa"] = rmse;
  nlohmann::json tests = nlohmann::json::array();
  for (const auto& t : set.tests) {
    nlohmann::json row = nlohmann::json::object();
    row["name"] = t.name;
    io::put_number(row, "measured_kN_per_m", t.measured / 1e3);
    io::put_number(row, "aspi_kN_per_m", t.aspi / 1e3);
    io::put_number(row, "ala2001_kN_per_m", t.ala2001 / 1e3);
    io::put_number(row, "thesis_kN_per_m", t.thesis / 1e3);
    tests.push_back(row);
  }
  out["tests"] = tests;
  return out;
}

void append_set(std::string& out, const char* heading, const ValidationSet& set) {
  char line[200];
  out += heading;
  out += "\n";
  std::snprintf(line, sizeof line, "  %-24s %10s %10s %10s %10s\n", "test", "measured", "aspi",
                "ALA 2001", "thesis");
  out += line;
  for (const auto& t : set.tests) {
    std::snprintf(line, sizeof line, "  %-24s %10.2f %10.2f %10.2f %10.2f\n", t.name.c_str(),
                  t.measured / 1e3, t.aspi / 1e3, t.ala2001 / 1e3, t.thesis / 1e3);
    out += line;
  }
  if (set.tests.empty()) {
    out += "  (no case with a measured peak)\n";
    return;
  }
  std::snprintf(line, sizeof line, "  %-24s %10s %10.2f %10.2f %10.2f\n", "RMSE of T/(pi D), kPa",
                "", set.rmse_aspi / 1e3, set.rmse_ala2001 / 1e3, set.rmse_thesis / 1e3);
  out += line;
}

}  // namespace

nlohmann::json validation_json(const ValidationTable& table) {
  nlohmann::json sets = nlohmann::json::object();
  sets["dry"] = set_json(table.dry);
  sets["unsaturated"] = set_json(table.unsaturated);
  nlohmann::json out = nlohmann::json::object();
  out["sets"] = sets;
  return out;
}

std::string validation_text(const ValidationTable& table) {
  std::string out =
      "Peak axial resistance T per length (kN/m): measured (thesis), aspi, ALA 2001 "
      "and the thesis closed form\n\n";
  append_set(out, "Dry sand", table.dry);
  out += "\n";
  append_set(out, "Clayey sand (saturated and unsaturated)", table.unsaturated);
  return out;
}

}  // namespace aspi::report
