// `aspi keys`: prints the input reference generated from the readers' own schemas, or puts it
// into docs/input_reference.md between its marker lines.
#include "app/keys_command.hpp"

#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error_report.hpp"
#include "core/errors.hpp"
#include "core/logger.hpp"
#include "io/run_directory.hpp"
#include "report/input_reference.hpp"

namespace aspi::app {

CLI::App* add_keys_command(CLI::App& app, KeysOptions& options) {
  CLI::App* keys = app.add_subcommand(
      "keys", "Print the input reference: every key of every input file, its unit and meaning");
  keys->add_option("kind", options.kinds,
                   "Only these kinds: case, soil, interface, pipeline, calibration (default all)");
  auto* readme = keys->add_option(
      "--doc,--readme", options.readme,
      "Write the full reference into this file (docs/input_reference.md) between its lines "
      "'<!-- BEGIN generated: aspi keys -->' and '<!-- END generated: aspi keys -->' instead of "
      "printing it (--readme is an old name)");
  keys->add_flag("--quiet,-q", options.quiet, "Print errors only (with --doc)");
  readme->excludes(keys->get_option("kind"));
  keys->footer(
      "Examples:\n  aspi keys pipeline\n  aspi keys --doc docs/input_reference.md\n\n"
      "The reference is generated from the same tables the readers check keys against, so a key\n"
      "is accepted only where it is documented. docs/input_reference.md is this output;\n"
      "a test fails when they differ. Exit codes: 0 ok, 2 unknown kind or no markers in the file.");
  return keys;
}

int keys_command(const KeysOptions& options) {
  core::set_log_level(options.quiet ? core::LogLevel::quiet : core::LogLevel::normal);
  std::string reference;
  try {
    reference = report::input_reference_markdown(options.kinds);
  } catch (const std::invalid_argument& e) {
    core::log_error(std::string("key 'kind': ") + e.what());
    return core::kExitInput;
  }
  if (options.readme.empty()) {
    std::fputs(reference.c_str(), stdout);
    return core::kExitOk;
  }
  namespace fs = std::filesystem;
  std::ifstream in(options.readme, std::ios::binary);
  if (!in) {
    core::log_error("key '--doc': cannot read '" + options.readme + "'");
    return core::kExitInput;
  }
  std::ostringstream text;
  text << in.rdbuf();
  std::string updated;
  try {
    updated = report::with_generated_reference(text.str(), reference);
  } catch (const std::invalid_argument& e) {
    core::log_error("key '--doc': " + options.readme + ": " + e.what());
    return core::kExitInput;
  }
  try {
    const fs::path file = fs::absolute(options.readme);
    io::RunDirectory(file.parent_path()).write(file.filename().string(), updated);
  } catch (...) {
    return core::report_failure(std::current_exception(), core::Phase::output);
  }
  core::log_info(updated == text.str() ? options.readme + ": input reference already up to date"
                                       : options.readme + ": input reference rewritten");
  return core::kExitOk;
}

}  // namespace aspi::app
