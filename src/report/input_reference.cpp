// The input reference: every input schema as Markdown, and the block of docs/input_reference.md.
#include "report/input_reference.hpp"

#include <stdexcept>

#include "cases/calibration_spec_schema.hpp"
#include "cases/case_file_schema.hpp"
#include "cases/model_file_schema.hpp"
#include "cases/pipeline_case_schema.hpp"
#include "uq/study_schema.hpp"

namespace aspi::report {

namespace {

/// Positions of the generated text: [begin, end) between the marker lines; npos when absent.
std::pair<std::size_t, std::size_t> block_of(const std::string& document) {
  const std::string begin = std::string(kReferenceBegin) + "\n";
  const std::string end = std::string("\n") + kReferenceEnd;
  const std::size_t b = document.find(begin);
  if (b == std::string::npos) return {std::string::npos, std::string::npos};
  const std::size_t from = b + begin.size();
  const std::size_t e = document.find(end, from > 0 ? from - 1 : from);
  if (e == std::string::npos) return {std::string::npos, std::string::npos};
  return {from, e + 1};
}

}  // namespace

std::vector<const io::InputSchema*> input_schemas() {
  return {&cases::element_case_schema(),     &cases::soil_model_schema(),
          &cases::interface_model_schema(),  &cases::pipeline_case_schema(),
          &cases::calibration_spec_schema(), &uq::uq_study_schema()};
}

std::string input_reference_markdown(const std::vector<std::string>& ids) {
  const std::vector<const io::InputSchema*> all = input_schemas();
  std::vector<const io::InputSchema*> chosen;
  for (const std::string& id : ids) {
    const io::InputSchema* found = nullptr;
    for (const io::InputSchema* s : all)
      if (s->id() == id) found = s;
    if (found == nullptr) {
      std::string known;
      for (const io::InputSchema* s : all) known += (known.empty() ? "" : ", ") + s->id();
      throw std::invalid_argument("unknown input kind '" + id + "' (known: " + known + ")");
    }
    chosen.push_back(found);
  }
  if (ids.empty()) chosen = all;
  std::string md;
  for (std::size_t i = 0; i < chosen.size(); ++i) md += (i ? "\n" : "") + chosen[i]->markdown();
  return md;
}

std::optional<std::string> generated_reference(const std::string& document) {
  const auto [from, to] = block_of(document);
  if (from == std::string::npos) return std::nullopt;
  return document.substr(from, to - from);
}

std::string with_generated_reference(const std::string& document, const std::string& reference) {
  const auto [from, to] = block_of(document);
  if (from == std::string::npos)
    throw std::invalid_argument(std::string("no lines '") + kReferenceBegin + "' and '" +
                                kReferenceEnd + "' to put the reference between");
  return document.substr(0, from) + reference + document.substr(to);
}

}  // namespace aspi::report
