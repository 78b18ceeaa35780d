// The report page of a run directory (`aspi report`, `--report`): self-contained HTML, inline SVG.
#pragma once

#include <filesystem>
#include <string>

#include "report/report_run_data.hpp"

namespace aspi::report {

/// The report page of a run: header, the kind's own sections (element tests now; pipelines and
/// calibrations add theirs in report_kinds), inputs, case file, summary and footer. A kind
/// without report sections is core::InputError.
std::string report_html(const RunData& run);

/// Reads RUN_DIR, writes the report (to a temporary name renamed into place) and returns its path.
/// `file` "" means RUN_DIR/report.html. Throws core::InputError for a bad run directory.
std::filesystem::path write_report(const std::filesystem::path& run_dir,
                                   const std::filesystem::path& file = {});

}  // namespace aspi::report
