// The report page: escaped text, tables, figures and one inline style sheet.
#include "report/report_html.hpp"

#include <utility>

#include "report/svg_plot.hpp"

namespace aspi::report {

namespace {

const char* const kStyle = R"css(
body { font-family: sans-serif; margin: 24px; color: #222; background: #fafafa; max-width: 1180px; }
h1 { font-size: 22px; margin: 0 0 4px 0; }
.subtitle { color: #555; margin: 0 0 16px 0; }
h2 { font-size: 17px; border-bottom: 1px solid #ccc; padding-bottom: 3px; margin-top: 26px; }
table { border-collapse: collapse; margin: 8px 0; font-size: 13px; background: #fff; }
th, td { border: 1px solid #ddd; padding: 3px 8px; text-align: left; }
th { background: #eef2f7; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
pre { background: #fff; border: 1px solid #ddd; padding: 8px; font-size: 12px; overflow-x: auto; }
.figures { display: flex; flex-wrap: wrap; gap: 12px; }
figure { margin: 0; background: #fff; border: 1px solid #ddd; padding: 4px; }
figcaption { font-size: 12px; color: #444; max-width: 540px; padding: 2px 4px; }
footer { margin-top: 30px; font-size: 12px; color: #666; border-top: 1px solid #ccc;
         padding-top: 6px; }
)css";

}  // namespace

ReportHtml::ReportHtml(std::string title, std::string subtitle)
    : title_(std::move(title)), subtitle_(std::move(subtitle)) {}

void ReportHtml::close_section() {
  if (in_section_) body_ += "</section>\n";
  in_section_ = false;
}

void ReportHtml::section(const std::string& id, const std::string& heading) {
  close_section();
  body_ += "<section id=\"" + xml_escape(id) + "\"><h2>" + xml_escape(heading) + "</h2>\n";
  in_section_ = true;
}

void ReportHtml::paragraph(const std::string& text) {
  body_ += "<p>" + xml_escape(text) + "</p>\n";
}

void ReportHtml::table(const std::string& id, const std::vector<std::string>& header,
                       const std::vector<std::vector<std::string>>& rows,
                       std::size_t numeric_from) {
  body_ += "<table id=\"" + xml_escape(id) + "\"><tr>";
  for (const std::string& h : header) body_ += "<th>" + xml_escape(h) + "</th>";
  body_ += "</tr>\n";
  for (const auto& row : rows) {
    body_ += "<tr>";
    for (std::size_t j = 0; j < row.size(); ++j)
      body_ += (j >= numeric_from ? "<td class=\"num\">" : "<td>") + xml_escape(row[j]) + "</td>";
    body_ += "</tr>\n";
  }
  body_ += "</table>\n";
}

void ReportHtml::preformatted(const std::string& id, const std::string& text) {
  body_ += "<pre id=\"" + xml_escape(id) + "\">" + xml_escape(text) + "</pre>\n";
}

void ReportHtml::figures(const std::vector<ReportFigure>& figures) {
  body_ += "<div class=\"figures\">\n";
  for (const ReportFigure& f : figures)
    body_ +=
        "<figure>" + f.svg + "<figcaption>" + xml_escape(f.caption) + "</figcaption></figure>\n";
  body_ += "</div>\n";
}

void ReportHtml::footer(const std::string& text) { footer_ = text; }

std::string ReportHtml::str() const {
  std::string page = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>" +
                     xml_escape(title_) + "</title>\n<style>" + kStyle +
                     "</style></head>\n<body>\n";
  page += "<h1>" + xml_escape(title_) + "</h1>\n<p class=\"subtitle\">" + xml_escape(subtitle_) +
          "</p>\n";
  page += body_;
  if (in_section_) page += "</section>\n";
  if (!footer_.empty()) page += "<footer>" + xml_escape(footer_) + "</footer>\n";
  page += "</body></html>\n";
  return page;
}

}  // namespace aspi::report
