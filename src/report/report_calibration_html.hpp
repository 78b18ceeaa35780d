// The calibration report as one self-contained HTML page (DIR/report.html) from calibration.md.
#pragma once

#include <filesystem>
#include <string>

namespace aspi::report {

/// True when `dir` holds a calibration's report (calibration.md, written by `aspi calibrate`).
bool is_calibration_directory(const std::filesystem::path& dir);

/// The page: calibration.md of `dir` (headings, paragraphs, lists and tables as aspi writes
/// them) with its plots/*.svg inlined, in the style of the other reports. core::InputError
/// when calibration.md or a plot it names cannot be read.
std::string calibration_report_html(const std::filesystem::path& dir);

}  // namespace aspi::report
