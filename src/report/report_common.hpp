// Report parts every kind of run shares: units from key names, number formats, input tables.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <utility>
#include <vector>

#include "report/report_html.hpp"
#include "report/report_run_data.hpp"

namespace aspi::report {

/// Splits an output key into its name and unit: "peak_resistance_kN_per_m" -> {"peak
/// resistance", "kN/m"}, "K0" -> {"K0", ""}. Underscores of the name become spaces.
std::pair<std::string, std::string> name_and_unit(const std::string& key);

/// A value for a table: 4 significant digits, integers as integers, "-" for NaN.
std::string format_value(double value);

/// Rows {name, value, unit} of every scalar in `object`, nested objects as "pipe.diameter";
/// arrays are left out (they have their own tables and plots).
std::vector<std::vector<std::string>> scalar_rows(const nlohmann::json& object,
                                                  const std::string& prefix = "");

/// The first sections of every report: the inputs with units (inputs.json, or a note that the
/// run directory has none) and the case file as the run read it.
void add_input_sections(const RunData& run, ReportHtml& page);

/// The last section: every scalar of summary.json.
void add_summary_section(const RunData& run, ReportHtml& page);

/// The first pull of a history: the rows up to the first reversal of `displacement` (the whole
/// history for a monotonic test), as [0, end] indices.
std::size_t first_pull_end(const std::vector<double>& displacement);

}  // namespace aspi::report
