// The report page of a run directory: the kind's sections, inputs and summary as report.html.
#include "report/report_page.hpp"

#include "core/errors.hpp"
#include "io/run_directory.hpp"
#include "io/run_manifest.hpp"
#include "report/report_calibration_html.hpp"
#include "report/report_common.hpp"
#include "report/report_element.hpp"
#include "report/report_html.hpp"
#include "report/report_pipeline.hpp"
#include "report/report_uq.hpp"

namespace aspi::report {

namespace {

/// The sections each kind of run adds between the header and the inputs. A new kind (pipeline,
/// calibration) adds one row and its own report_<kind>.cpp.
struct ReportKind {
  const char* kind;
  const char* heading;
  void (*add_sections)(const RunData&, ReportHtml&);
};

const ReportKind kReportKinds[] = {
    {"pullout", "pipe-section pull-out test", add_pullout_sections},
    {"direct_shear", "interface direct shear test", add_direct_shear_sections},
    {"pipeline", "buried pipeline", add_pipeline_sections},
};

const ReportKind* find_kind(const std::string& kind) {
  for (const ReportKind& k : kReportKinds)
    if (kind == k.kind) return &k;
  return nullptr;
}

std::string text_of(const nlohmann::json& object, const std::string& key) {
  const auto it = object.find(key);
  return it != object.end() && it->is_string() ? it->get<std::string>() : std::string();
}

}  // namespace

std::string report_html(const RunData& run) {
  const std::string kind = run.kind();
  const ReportKind* k = find_kind(kind);
  if (k == nullptr)
    throw core::InputError({(run.dir / "summary.json").string(), 0, 0}, "kind",
                           "no report for runs of kind '" + kind + "'");
  const std::string name = text_of(run.summary, "case");
  const std::string title = text_of(run.summary, "title");
  ReportHtml page("aspi report: " + (name.empty() ? run.dir.filename().string() : name),
                  title + (title.empty() ? "" : " \u2014 ") + k->heading +
                      (text_of(run.summary, "interface_model").empty()
                           ? std::string()
                           : ", interface model: " + text_of(run.summary, "interface_model")));
  k->add_sections(run, page);
  add_input_sections(run, page);
  add_summary_section(run, page);
  const std::string version = text_of(run.inputs, "aspi_version");
  page.footer("Written by aspi " ASPI_VERSION " from " + run.dir.string() +
              (version.empty() ? "" : " (run made by aspi " + version + ")") +
              ". The plots are inline SVG drawn by aspi's own small SVG writer "
              "(src/report/svg_plot.cpp) rather than gnuplot or matplotlib: no extra runtime "
              "dependency, no temporary files or fonts, one self-contained page that opens "
              "offline, and plot ids and titles that tests can check.");
  return page.str();
}

std::filesystem::path write_report(const std::filesystem::path& run_dir,
                                   const std::filesystem::path& file) {
  // A calibration directory (aspi calibrate --out) has calibration.md instead of summary.json.
  std::error_code ec;
  const bool calibration =
      is_calibration_directory(run_dir) && !std::filesystem::exists(run_dir / "summary.json", ec);
  // A study directory (aspi uq --out) has summary.json and samples.csv, no history.csv.
  const std::string page = calibration                ? calibration_report_html(run_dir)
                           : is_uq_directory(run_dir) ? uq_report_html(run_dir)
                                                      : report_html(read_run_data(run_dir));
  const std::filesystem::path target =
      file.empty() ? run_dir / "report.html" : std::filesystem::absolute(file);
  io::RunDirectory(target.parent_path()).write(target.filename().string(), page);
  // A report written into a run directory belongs to that run (a rerun replaces or removes it).
  if (file.empty() && std::filesystem::exists(run_dir / io::kManifestName, ec))
    io::update_manifest(run_dir, {"report.html"}, true);
  return target;
}

}  // namespace aspi::report
