// A finished run directory read back for the report: summary.json, history.csv and the inputs.
#pragma once

#include <nlohmann/json.hpp>

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace aspi::report {

/// history.csv as columns of numbers, looked up by their header name (`displacement_mm`).
class HistoryTable {
 public:
  /// Parses CSV text with one header line; every other line must have as many numbers. Throws
  /// core::InputError naming `file`, the line and the column for anything else.
  static HistoryTable parse(const std::string& text, const std::string& file);

  bool has(const std::string& name) const;
  /// The column; core::InputError naming the file and the column when it is missing.
  const std::vector<double>& column(const std::string& name) const;
  std::size_t rows() const { return columns_.empty() ? 0 : columns_.front().size(); }
  const std::vector<std::string>& names() const { return names_; }

 private:
  std::string file_;
  std::vector<std::string> names_;
  std::vector<std::vector<double>> columns_;
};

/// What `aspi report` reads from a run directory.
struct RunData {
  std::filesystem::path dir;
  nlohmann::json summary;    ///< summary.json (required: its presence means the run finished)
  HistoryTable history;      ///< history.csv (required)
  nlohmann::json inputs;     ///< inputs.json, or an empty object for older run directories
  std::string case_text;     ///< case.yaml, or "" when absent
  std::string kind() const;  ///< summary["kind"] ("pullout", "direct_shear", ...)
};

/// Reads a run directory. A missing directory, summary.json or history.csv, or malformed content
/// is core::InputError naming the file (exit code 2).
RunData read_run_data(const std::filesystem::path& dir);

/// The cells of one line of a run's CSV file (numbers and plain names, no quoting); a trailing
/// comma gives an empty last cell (a failed sample's result).
std::vector<std::string> csv_cells(const std::string& line);

/// The whole of `file`; core::InputError naming it when it cannot be read ("cannot read
/// WHAT", e.g. "the study's file").
std::string read_run_file(const std::filesystem::path& file, const std::string& what);

/// A number of a JSON object by key, or NaN when absent or not a number (the plots skip NaN).
double json_number(const nlohmann::json& object, const std::string& key);

}  // namespace aspi::report
