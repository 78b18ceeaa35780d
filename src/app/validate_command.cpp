// The `validate` subcommand: the thesis validation table on stdout and optionally as JSON.
#include "app/validate_command.hpp"

#include <cstdio>
#include <exception>
#include <filesystem>

#include "app/data_root.hpp"
#include "cases/case_runner.hpp"
#include "core/error_report.hpp"
#include "core/errors.hpp"
#include "core/logger.hpp"
#include "io/run_directory.hpp"
#include "report/validation_document.hpp"
#include "report/validation_table.hpp"

namespace aspi::app {

std::string default_validation_cases() { return (data_root() / "cases" / "thesis").string(); }

CLI::App* add_validate_command(CLI::App& app, ValidateOptions& options) {
  CLI::App* validate = app.add_subcommand(
      "validate",
      "Compare aspi with the thesis pull-out tests, ALA 2001 and the thesis closed form");
  options.cases = default_validation_cases();
  validate->add_option("--cases", options.cases, "Folder of case files")->capture_default_str();
  auto* json =
      validate->add_option("--json", options.json, "Also write the table as JSON to this file");
  validate
      ->add_option("--doc", options.doc,
                   "Write the validation document (Markdown, docs/validation.md) to this file "
                   "instead: every case of --cases and every calibration against its stored "
                   "DEM curves")
      ->excludes(json);
  validate->add_option("--threads,-j", options.threads, "Cases run in parallel")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  validate->add_flag("--quiet,-q", options.quiet, "Print errors only (no table)");
  validate->footer(
      "Examples:\n  aspi validate --json runs/validation.json\n"
      "  aspi validate --doc docs/validation.md\n\n"
      "Runs every case of the folder whose `measured:` gives a peak_resistance and prints, for\n"
      "the dry and the unsaturated sets: test, measured T, aspi T, ALA 2001 T and the thesis\n"
      "closed-form T (kN/m), and the RMSE of T/(pi D) (kPa) per column. --doc writes the whole\n"
      "comparison with the measurements and the DEM as docs/validation.md (a test checks it).");
  return validate;
}

namespace {

int write_validation_document(const ValidateOptions& options) {
  namespace fs = std::filesystem;
  const fs::path data = data_root();
  std::string text;
  try {
    text = report::validation_document(
        options.cases, data, data / "dem_reference" / "results" / "calibration", options.threads);
  } catch (...) {
    core::log_error(core::one_line_message(std::current_exception()));
    return core::exit_code_for(std::current_exception(), core::Phase::input);
  }
  try {
    const fs::path file = fs::absolute(options.doc);
    io::RunDirectory(file.parent_path()).write(file.filename().string(), text);
  } catch (...) {
    core::log_error(core::one_line_message(std::current_exception()));
    return core::exit_code_for(std::current_exception(), core::Phase::output);
  }
  core::log_info("validation document written to " + options.doc);
  return core::kExitOk;
}

}  // namespace

int validate_command(const ValidateOptions& options) {
  core::set_log_level(options.quiet ? core::LogLevel::quiet : core::LogLevel::normal);
  namespace fs = std::filesystem;
  std::vector<fs::path> files;
  {
    std::error_code ec;
    if (!fs::is_directory(options.cases, ec)) {
      core::log_error("key '--cases': '" + options.cases + "' is not a folder");
      return core::kExitInput;
    }
    files = report::validation_case_files(options.cases);
  }
  if (!options.doc.empty()) return write_validation_document(options);
  if (files.empty()) {
    core::log_error("key '--cases': no case with a measured peak_resistance in '" + options.cases +
                    "'");
    return core::kExitInput;
  }
  core::log_info("running " + std::to_string(files.size()) + " cases from " + options.cases +
                 " in " + std::to_string(options.threads) + " threads");
  const std::vector<cases::BatchOutcome> outcomes = cases::run_cases(files, options.threads);
  int code = core::kExitOk;
  std::vector<const cases::CaseResult*> results;
  for (const cases::BatchOutcome& o : outcomes) {
    if (o.result) {
      results.push_back(&*o.result);
      continue;
    }
    core::log_error(o.message);
    if (o.exit_code == core::kExitInput || code == core::kExitOk) code = o.exit_code;
  }
  report::ValidationTable table;
  try {
    table = report::build_validation_table(results);
  } catch (...) {
    core::log_error(core::one_line_message(std::current_exception()));
    return core::exit_code_for(std::current_exception(), core::Phase::input);
  }
  if (!options.quiet) std::fputs(report::validation_text(table).c_str(), stdout);
  if (!options.json.empty()) {
    try {
      const fs::path file = fs::absolute(options.json);
      io::RunDirectory(file.parent_path())
          .write_json(file.filename().string(), report::validation_json(table));
      if (!options.quiet) std::printf("\ntable written to %s\n", options.json.c_str());
    } catch (...) {
      core::log_error(core::one_line_message(std::current_exception()));
      return core::exit_code_for(std::current_exception(), core::Phase::output);
    }
  }
  return code;
}

}  // namespace aspi::app
