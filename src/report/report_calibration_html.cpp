// The calibration report as HTML: calibration.md (the subset of Markdown report_calibration.cpp
// writes) turned into ReportHtml sections with the SVG plots inline, so it opens offline.
#include "report/report_calibration_html.hpp"
#include "report/report_run_data.hpp"

#include <cctype>
#include <fstream>
#include <sstream>
#include <vector>

#include "core/errors.hpp"
#include "report/report_html.hpp"

namespace aspi::report {

namespace fs = std::filesystem;

namespace {

/// Markdown inline marks the report uses (`code`, **bold**) dropped: ReportHtml escapes text.
std::string plain(std::string text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '`') continue;
    if (text[i] == '*' && i + 1 < text.size() && text[i + 1] == '*') {
      ++i;
      continue;
    }
    out += text[i];
  }
  return out;
}

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t");
  const auto b = s.find_last_not_of(" \t");
  return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

std::vector<std::string> cells(const std::string& row) {
  std::vector<std::string> out;
  std::string r = trim(row);
  if (!r.empty() && r.front() == '|') r.erase(0, 1);
  if (!r.empty() && r.back() == '|') r.pop_back();
  std::stringstream ss(r);
  std::string c;
  while (std::getline(ss, c, '|')) out.push_back(plain(trim(c)));
  return out;
}

std::string slug(const std::string& heading) {
  std::string id;
  for (const char c : heading) {
    if (std::isalnum(static_cast<unsigned char>(c)))
      id += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    else if (!id.empty() && id.back() != '-')
      id += '-';
  }
  while (!id.empty() && id.back() == '-') id.pop_back();
  return "calibration-" + id;
}

}  // namespace

bool is_calibration_directory(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(dir / "calibration.md", ec);
}

std::string calibration_report_html(const fs::path& dir) {
  std::istringstream md(read_run_file(dir / "calibration.md", "the calibration report"));
  std::vector<std::string> lines;
  for (std::string line; std::getline(md, line);) lines.push_back(line);

  std::string title = "Calibration";
  std::size_t i = 0;
  if (!lines.empty() && lines[0].rfind("# ", 0) == 0) title = plain(lines[i++].substr(2));
  ReportHtml page("aspi report: " + dir.filename().string(), title);
  page.section("calibration-summary", "Summary");
  int tables = 0;
  std::string paragraph;
  auto flush = [&]() {
    if (!trim(paragraph).empty()) page.paragraph(plain(trim(paragraph)));
    paragraph.clear();
  };
  while (i < lines.size()) {
    const std::string& line = lines[i];
    if (line.rfind("## ", 0) == 0) {
      flush();
      page.section(slug(line.substr(3)), plain(line.substr(3)));
      ++i;
    } else if (line.rfind("### ", 0) == 0) {
      flush();
      page.paragraph(plain(line.substr(4)) + ":");
      ++i;
    } else if (line.rfind("|", 0) == 0) {
      flush();
      const std::vector<std::string> header = cells(line);
      std::vector<std::vector<std::string>> rows;
      ++i;
      if (i < lines.size() && lines[i].rfind("|---", 0) == 0) ++i;
      for (; i < lines.size() && lines[i].rfind("|", 0) == 0; ++i) rows.push_back(cells(lines[i]));
      page.table("calibration-table-" + std::to_string(++tables), header, rows);
    } else if (line.rfind("![", 0) == 0) {
      flush();
      std::vector<ReportFigure> figures;
      for (; i < lines.size() && lines[i].rfind("![", 0) == 0; ++i) {
        const std::string& l = lines[i];
        const auto close = l.find("](");
        const auto end = l.rfind(')');
        if (close == std::string::npos || end == std::string::npos || end < close)
          throw core::InputError({(dir / "calibration.md").string(), static_cast<int>(i + 1), 1},
                                 "", "malformed image line");
        std::string svg =
            read_run_file(dir / l.substr(close + 2, end - close - 2), "the calibration report");
        if (svg.rfind("<?xml", 0) == 0) svg.erase(0, svg.find('\n') + 1);
        figures.push_back({svg, plain(l.substr(2, close - 2))});
      }
      page.figures(figures);
    } else if (line.rfind("- ", 0) == 0) {
      flush();
      page.paragraph("\u2022 " + plain(line.substr(2)));
      ++i;
    } else {
      if (trim(line).empty())
        flush();
      else
        paragraph += (paragraph.empty() ? "" : " ") + line;
      ++i;
    }
  }
  flush();
  page.footer("Written by aspi " ASPI_VERSION " from " + dir.string() +
              "/calibration.md and its plots (curves in curves/*.csv, numbers in "
              "calibration.json).");
  return page.str();
}

}  // namespace aspi::report
