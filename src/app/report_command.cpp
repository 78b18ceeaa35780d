// The `report` subcommand: reads a run directory and writes report.html with the kind's sections.
#include "app/report_command.hpp"

#include <cstdio>
#include <exception>

#include "app/report_calibration_html.hpp"
#include "app/report_common.hpp"
#include "app/report_element.hpp"
#include "app/report_html.hpp"
#include "app/report_pipeline.hpp"
#include "core/error_report.hpp"
#include "core/errors.hpp"
#include "core/logger.hpp"
#include "io/run_directory.hpp"
#include "io/run_manifest.hpp"

namespace aspi::app {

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

CLI::App* add_report_command(CLI::App& app, ReportOptions& options) {
  CLI::App* report = app.add_subcommand(
      "report", "Write RUN_DIR/report.html: inputs, main numbers and plots of a finished run");
  report
      ->add_option("run_dir", options.run_dir,
                   "Run directory written by `aspi run --out` or `aspi calibrate --out`")
      ->required();
  report->add_option("--out,-o", options.out, "Report file (default RUN_DIR/report.html)");
  auto* quiet = report->add_flag("--quiet,-q", options.quiet, "Print errors only");
  report->add_flag("--verbose,-v", options.verbose, "Print what the report was made from")
      ->excludes(quiet);
  report->footer(
      "Examples:\n  aspi report runs/R-34-A5\n"
      "  (runs/R-34-A5 written by `aspi run cases/thesis/cyclic_R-34-A5.yaml --out "
      "runs/R-34-A5`)\n"
      "  aspi report runs/cal_rough\n"
      "  (written by `aspi calibrate cases/calibration/fujian_sand_rough.yaml --out "
      "runs/cal_rough`)\n\n"
      "The page is self-contained (inline SVG plots and CSS, no network resources) and opens\n"
      "offline in any browser. It reads summary.json, history.csv and, where the run wrote\n"
      "them, inputs.json and case.yaml; for a calibration, calibration.md and its plots.\n"
      "`aspi run ... --report` and `aspi calibrate ... --report` write it at the end.\n"
      "Exit codes: 0 ok, 2 not a finished run directory or the report cannot be written.");
  return report;
}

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
              "(src/app/svg_plot.cpp) rather than gnuplot or matplotlib: no extra runtime "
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
  const std::string page =
      calibration ? calibration_report_html(run_dir) : report_html(read_run_data(run_dir));
  const std::filesystem::path target =
      file.empty() ? run_dir / "report.html" : std::filesystem::absolute(file);
  io::RunDirectory(target.parent_path()).write(target.filename().string(), page);
  // A report written into a run directory belongs to that run (a rerun replaces or removes it).
  if (file.empty() && std::filesystem::exists(run_dir / io::kManifestName, ec))
    io::update_manifest(run_dir, {"report.html"}, true);
  return target;
}

int report_command(const ReportOptions& options) {
  core::set_log_level(options.quiet     ? core::LogLevel::quiet
                      : options.verbose ? core::LogLevel::verbose
                                        : core::LogLevel::normal);
  std::filesystem::path written;
  try {
    written = write_report(options.run_dir, options.out);
  } catch (...) {
    return core::report_failure(std::current_exception(), core::Phase::output);
  }
  core::log_verbose("  read " + options.run_dir + "/summary.json and history.csv");
  if (!options.quiet) std::printf("report: %s\n", written.string().c_str());
  return core::kExitOk;
}

}  // namespace aspi::app
