// The `run` subcommand: input phase (exit 2), computation (exit 1), atomic output writing.
#include "app/run_command.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <optional>

#include "app/pipeline_run.hpp"
#include "cases/case_runner.hpp"
#include "cases/pipeline_case.hpp"
#include "core/error_report.hpp"
#include "core/errors.hpp"
#include "core/quantity.hpp"
#include "io/json_number.hpp"
#include "io/run_directory.hpp"
#include "io/run_manifest.hpp"
#include "report/direct_shear_outputs.hpp"
#include "report/pullout_outputs.hpp"
#include "report/report_inputs.hpp"
#include "report/report_page.hpp"

namespace aspi::app {

CLI::App* add_run_command(CLI::App& app, RunOptions& options) {
  CLI::App* run = app.add_subcommand(
      "run", "Run one case (a pull-out or direct-shear test, or a pipeline) and write its results");
  run->add_option("case", options.case_file,
                  "Case file (YAML), e.g. cases/thesis/pullout_rough_34.yaml")
      ->required();
  run->add_option("--out,-o", options.out, "Output directory for summary.json and history.csv")
      ->required();
  auto* quiet = run->add_flag("--quiet,-q", options.quiet, "Print errors only");
  run->add_flag("--verbose,-v", options.verbose, "Print details of the input and the results")
      ->excludes(quiet);
  run->add_flag("--report", options.report, "Also write DIR/report.html (see `aspi report`)");
  run->add_flag("--resume", options.resume,
                "Pipeline: continue from DIR/checkpoint.bin after an interruption (SIGINT, "
                "SIGTERM or a kill); element tests take seconds and simply run again");
  run->add_option("--checkpoint-interval", options.checkpoint_interval_s,
                  "Pipeline: seconds of wall time between checkpoints (0: every increment)")
      ->check(CLI::NonNegativeNumber);
  run->add_option("--max-steps", options.max_steps,
                  "Pipeline: stop after this many increments with a checkpoint (exit 75), to "
                  "continue later with --resume (e.g. batch-queue time slots)")
      ->check(CLI::Range(1, 1000000000));
  run->footer(
      "Example:\n  aspi run cases/thesis/pullout_rough_34.yaml --out runs/pullout_rough_34 "
      "--report\n\n"
      "Writes DIR/summary.json (peak, critical displacement, residual, settlement, cyclic "
      "factors),\nDIR/history.csv (one row per step, units in the header), DIR/case.yaml (a copy "
      "of the case)\nand DIR/inputs.json (the resolved inputs); with --report also "
      "DIR/report.html. Exit codes: 0 ok, "
      "1 the\ncomputation failed, 2 bad input (nothing is written). A pipeline case "
      "(kind: pipeline,\ne.g. cases/pipeline/hot_pipeline_1km.yaml) writes summary.json, "
      "history.csv (per load step),\nprofiles.csv and envelopes.csv (fields along the chainage), "
      "pipeline.pvd with vtu/ (ParaView),\ncase.yaml and checkpoint.bin. An interrupted pipeline "
      "run (Ctrl-C, SIGTERM: exit 128 + signal)\ncontinues with --resume:\n"
      "  aspi run cases/pipeline/hot_pipeline_2km_cycles.yaml --out runs/hot2 --resume\n"
      "Several MPI ranks: mpirun -n 2 aspi run CASE --out DIR (same results as one rank).");
  return run;
}

namespace {}  // namespace

void check_out_folder(const std::string& out) {
  namespace fs = std::filesystem;
  if (out.empty())
    throw core::InputError({}, "--out", "is empty (an unset shell variable?); give a directory");
  std::error_code ec;
  if (fs::exists(out, ec) && !fs::is_directory(out, ec))
    throw core::InputError({}, "--out", "'" + out + "' exists and is not a directory");
  // The folder, or the nearest existing folder above it where it would be created, must be
  // writable: an unwritable --out is bad input found before the run, not a failure after it.
  fs::path existing = fs::absolute(out, ec);
  while (!existing.empty() && !fs::exists(existing, ec) && existing != existing.parent_path())
    existing = existing.parent_path();
  if (!fs::is_directory(existing, ec))
    throw core::InputError(
        {}, "--out", "cannot create '" + out + "': '" + existing.string() + "' is not a directory");
  if (::access(existing.c_str(), W_OK | X_OK) != 0)
    throw core::InputError({}, "--out",
                           "cannot write '" + out + "': '" + existing.string() +
                               "' is not writable (" + std::strerror(errno) + ")");
}

int run_command(const RunOptions& options) {
  core::set_log_level(options.quiet     ? core::LogLevel::quiet
                      : options.verbose ? core::LogLevel::verbose
                                        : core::LogLevel::normal);
  // A pipeline case has its own reader, solver (PETSc) and outputs.
  if (cases::is_pipeline_case_file(options.case_file)) return run_pipeline_command(options);
  if (options.resume)
    core::log_info("--resume: an element test has no checkpoint (it takes seconds); running it");
  namespace fs = std::filesystem;
  // 1. Input: the whole case, its model and its setup, and the output folder.
  std::optional<cases::PreparedCase> prepared;
  try {
    prepared = cases::prepare_case(options.case_file);
    check_out_folder(options.out);
  } catch (...) {
    return core::report_failure(std::current_exception(), core::Phase::input);
  }
  const cases::CaseDefinition& c = prepared->definition;
  core::log_info("running " + c.name + ": " + c.title);
  core::log_verbose("  interface model: " + c.interface.name);
  if (c.kind == cases::CaseKind::pullout) {
    core::log_verbose(
        "  k_cns = 4G/D = " + core::format_quantity(prepared->pullout.section.k_cns, "kPa/mm", 4) +
        ", K0 = " + core::format_number(prepared->pullout.section.K0, 4));
  }

  // 2. Computation.
  std::optional<cases::CaseResult> result;
  try {
    result = cases::run_case(*prepared);
  } catch (...) {
    return core::report_failure(std::current_exception(), core::Phase::computation);
  }

  // 3. Output: both documents are built before the first write (a NaN stops both), and
  // summary.json is written last, so its presence means the run is complete.
  const bool pullout = c.kind == cases::CaseKind::pullout;
  std::string history;
  nlohmann::json summary;
  try {
    history =
        pullout ? report::pullout_history_csv(*result) : report::direct_shear_history_csv(*result);
    summary = pullout ? report::pullout_summary(*result) : report::direct_shear_summary(*result);
    io::require_finite(summary, "summary");
  } catch (...) {
    return core::report_failure(std::current_exception(), core::Phase::computation);
  }
  const io::RunDirectory directory(options.out);
  directory.journal();  // a killed run's files stay listed (io::RunDirectory::journal)
  try {
    directory.write("history.csv", history);
    report::write_run_inputs(directory, *prepared);
    directory.write_json("summary.json", summary);
  } catch (...) {
    return core::report_failure(std::current_exception(), core::Phase::output);
  }

  if (pullout) {
    const drivers::PulloutMetrics& m = *result->metrics;
    std::string line = "peak " + core::format_quantity(m.peak_resistance, "kN/m", 4) + " at u_c " +
                       core::format_quantity(m.critical_displacement, "mm", 3) + ", residual " +
                       core::format_quantity(m.residual_resistance, "kN/m", 4);
    if (m.degradation_factor) line += ", T_u/T_1 " + core::format_number(*m.degradation_factor, 3);
    if (m.post_cyclic_factor) line += ", T_p/T_1 " + core::format_number(*m.post_cyclic_factor, 3);
    core::log_info(line);
  }
  core::log_verbose("  " + std::to_string(result->seconds) + " s");
  std::string report_file;
  try {
    if (options.report) report_file = report::write_report(options.out).string();
    // The directory's manifest: this run's files; an earlier run's others go (io::run_manifest).
    if (options.report) directory.record("report.html");
    io::update_manifest(options.out, directory.written(), false);
  } catch (...) {
    return core::report_failure(std::current_exception(), core::Phase::output);
  }
  if (!options.quiet) {
    const fs::path dir(options.out);
    std::printf("results: %s and %s\n", (dir / "summary.json").string().c_str(),
                (dir / "history.csv").string().c_str());
    if (!report_file.empty()) std::printf("report: %s\n", report_file.c_str());
  }
  return core::kExitOk;
}

}  // namespace aspi::app
