// Reading a run directory back: a strict CSV parser for history.csv and tolerant JSON look-ups.
#include "report/report_run_data.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>

#include "core/errors.hpp"

namespace aspi::report {

namespace {

bool read_text(const std::filesystem::path& file, std::string& text) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return false;
  std::ostringstream buffer;
  buffer << in.rdbuf();
  text = buffer.str();
  return true;
}

core::InputError file_error(const std::filesystem::path& file, const std::string& message,
                            int line = 0) {
  return core::InputError({file.string(), line, line > 0 ? 1 : 0}, "", message);
}

}  // namespace

std::vector<std::string> csv_cells(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

std::string read_run_file(const std::filesystem::path& file, const std::string& what) {
  std::string text;
  if (!read_text(file, text)) throw file_error(file, "cannot read " + what);
  return text;
}

HistoryTable HistoryTable::parse(const std::string& text, const std::string& file) {
  HistoryTable t;
  t.file_ = file;
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::vector<std::string> cells = csv_cells(line);
    if (t.names_.empty()) {
      t.names_ = cells;
      t.columns_.assign(cells.size(), {});
      continue;
    }
    if (cells.size() != t.names_.size())
      throw core::InputError({file, line_no, 1}, "",
                             std::to_string(cells.size()) + " values for " +
                                 std::to_string(t.names_.size()) + " columns");
    for (std::size_t j = 0; j < cells.size(); ++j) {
      const char* begin = cells[j].c_str();
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(begin, &end);
      if (end == begin || *end != '\0' || !std::isfinite(v))
        throw core::InputError({file, line_no, 1}, t.names_[j],
                               "'" + cells[j] + "' is not a finite number");
      t.columns_[j].push_back(v);
    }
  }
  if (t.names_.empty()) throw core::InputError({file, 0, 0}, "", "no header line");
  return t;
}

bool HistoryTable::has(const std::string& name) const {
  for (const std::string& n : names_)
    if (n == name) return true;
  return false;
}

const std::vector<double>& HistoryTable::column(const std::string& name) const {
  for (std::size_t j = 0; j < names_.size(); ++j)
    if (names_[j] == name) return columns_[j];
  throw core::InputError({file_, 1, 1}, name, "history has no column '" + name + "'");
}

std::string RunData::kind() const {
  const auto it = summary.find("kind");
  return it != summary.end() && it->is_string() ? it->get<std::string>() : std::string();
}

RunData read_run_data(const std::filesystem::path& dir) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec))
    throw core::InputError({}, "RUN_DIR", "'" + dir.string() + "' is not a run directory");
  RunData d;
  d.dir = dir;
  std::string text;
  const std::filesystem::path summary = dir / "summary.json";
  if (!read_text(summary, text))
    throw file_error(summary, "missing: run `aspi run CASE.yaml --out " + dir.string() +
                                  "` first (summary.json is written last, when a run completes)");
  try {
    d.summary = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw file_error(summary, std::string("not valid JSON: ") + e.what());
  }
  if (!d.summary.is_object()) throw file_error(summary, "not a JSON object");
  const std::filesystem::path history = dir / "history.csv";
  if (!read_text(history, text)) throw file_error(history, "missing");
  d.history = HistoryTable::parse(text, history.string());
  d.inputs = nlohmann::json::object();
  const std::filesystem::path inputs = dir / "inputs.json";
  if (read_text(inputs, text)) {
    try {
      d.inputs = nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception& e) {
      throw file_error(inputs, std::string("not valid JSON: ") + e.what());
    }
  }
  if (!read_text(dir / "case.yaml", d.case_text)) d.case_text.clear();
  return d;
}

double json_number(const nlohmann::json& object, const std::string& key) {
  if (!object.is_object()) return std::numeric_limits<double>::quiet_NaN();
  const auto it = object.find(key);
  return it != object.end() && it->is_number() ? it->get<double>()
                                               : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace aspi::report
