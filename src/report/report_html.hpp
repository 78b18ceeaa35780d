// A self-contained HTML report (inline CSS and SVG, no network resources) built section by section.
#pragma once

#include <string>
#include <vector>

namespace aspi::report {

/// One figure of a section: an inline `<svg>` (from SvgPlot or SvgPolarPlot) and its caption.
struct ReportFigure {
  std::string svg;
  std::string caption;
};

/// The report page. Text given to it is escaped; only `figures` and `raw_html` take markup.
/// Element tests, pipelines and calibrations each add their sections to the same document, so
/// every report looks alike.
class ReportHtml {
 public:
  ReportHtml(std::string title, std::string subtitle);

  /// Starts a section `<section id=...><h2>heading</h2>`; later blocks go into it.
  void section(const std::string& id, const std::string& heading);
  void paragraph(const std::string& text);
  /// A table with a header row; `numeric_from` is the first column aligned right.
  void table(const std::string& id, const std::vector<std::string>& header,
             const std::vector<std::vector<std::string>>& rows, std::size_t numeric_from = 1);
  /// Preformatted text (the case file).
  void preformatted(const std::string& id, const std::string& text);
  /// A row of figures that wraps with the page width.
  void figures(const std::vector<ReportFigure>& figures);
  void footer(const std::string& text);

  /// The whole page.
  std::string str() const;

 private:
  void close_section();

  std::string title_, subtitle_, footer_;
  std::string body_;
  bool in_section_ = false;
};

}  // namespace aspi::report
