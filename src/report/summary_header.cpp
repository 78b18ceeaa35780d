// The identity block at the top of every summary.json.
#include "report/summary_header.hpp"

namespace aspi::report {

nlohmann::json case_summary_header(const cases::CaseDefinition& c) {
  nlohmann::json s = nlohmann::json::object();
  s["case"] = c.name;
  s["case_file"] = c.file.string();
  s["title"] = c.title;
  s["kind"] = cases::case_kind_name(c.kind);
  s["interface_model"] = c.interface.name;
  return s;
}

}  // namespace aspi::report
