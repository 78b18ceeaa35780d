// The pipeline branch of `aspi run`: input phase (exit 2), PETSc solve with observer-fed outputs
// and progress (exit 1), atomic outputs, and the report on request.
#include "app/pipeline_run.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/petsc_session.hpp"
#include "cases/pipeline_case.hpp"
#include "core/error_report.hpp"
#include "core/errors.hpp"
#include "core/logger.hpp"
#include "core/progress.hpp"
#include "core/quantity.hpp"
#include "io/input_node.hpp"
#include "io/json_number.hpp"
#include "io/run_directory.hpp"
#include "io/run_manifest.hpp"
#include "io/stop_signals.hpp"
#include "pipeline/pipeline_analysis.hpp"
#include "report/pipeline_outputs.hpp"
#include "report/report_page.hpp"

namespace aspi::app {

namespace {

using Clock = std::chrono::steady_clock;

/// Exit code of a run paused by --max-steps (EX_TEMPFAIL: not finished, continue later).
constexpr int kExitPaused = 75;

/// Progress of the load programme: the share of the stages' nominal increments done (a cut
/// step does not move it back), the cycle k/N inside cycles.
class RunProgress {
 public:
  RunProgress(const cases::PipelineCase& c, bool quiet)
      : stages_(c.setup.stages), progress_(core::Progress::mode_for(quiet)), start_(Clock::now()) {
    double sum = 0.0;
    for (const pipeline::LoadStage& s : stages_) {
      before_.push_back(sum);
      sum += s.steps;
      cycles_ = std::max(cycles_, s.cycle);
    }
    total_ = sum > 0.0 ? sum : 1.0;
  }
  void update(const pipeline::StepRecord& r) {
    core::ProgressState st;
    st.step = ++steps_;
    st.stage = r.stage + 1;
    st.stages = static_cast<int>(stages_.size());
    if (r.stage >= 0 && r.stage < st.stages) {
      st.stage_name = stages_[r.stage].name;
      st.fraction = (before_[r.stage] + r.lambda * stages_[r.stage].steps) / total_;
    }
    st.lambda = r.lambda;
    st.cycle = r.cycle;
    st.cycles = cycles_;
    st.newton_iterations = r.newton_iterations;
    st.elapsed_s = std::chrono::duration<double>(Clock::now() - start_).count();
    progress_.update(st);
  }
  void finish() { progress_.finish(); }

 private:
  const std::vector<pipeline::LoadStage>& stages_;
  std::vector<double> before_;
  double total_ = 1.0;
  int cycles_ = 0, steps_ = 0;
  core::Progress progress_;
  Clock::time_point start_;
};

/// The checkpoint of a run in DIR: the committed state after the last checkpointed increment.
std::filesystem::path checkpoint_file(const RunOptions& options) {
  return std::filesystem::path(options.out) / "checkpoint.bin";
}

/// 1. Input: the whole case (interface models included) and the output folder; --resume needs
/// the folder's checkpoint.
cases::PipelineCase read_input(const RunOptions& options) {
  cases::PipelineCase c = cases::read_pipeline_case_file(options.case_file);
  // A checkpoint resumes only the same inputs: the case text, the files it included and what
  // was read from them.
  c.setup.input_digest = c.text + c.included_text + report::pipeline_inputs_json(c).dump();
  check_out_folder(options.out);
  if (options.resume && !std::filesystem::exists(checkpoint_file(options)))
    throw core::InputError({}, "--resume",
                           "there is no checkpoint " + checkpoint_file(options).string() +
                               " to continue from; run without --resume to start");
  return c;
}

/// The solver options PETSc refused, as bad input at their key in the case: the first option
/// nothing reads, or the one whose value PETSc's message names (an unknown type), else the
/// `petsc_options` mapping; options of the environment (PETSC_OPTIONS) without a location.
core::InputError bad_petsc_options(const cases::PipelineCase& c,
                                   const pipeline::PipelineAnalysis::BadOptions& e) {
  const std::string what = e.what();
  const io::InputNode root = io::InputNode::load_file(c.file);  // read before: reads again
  const auto node = root.find("petsc_options");
  if (!node)
    return core::InputError({}, "PETSC_OPTIONS", "PETSc refused the solver options: " + what);
  std::string key = e.unused.empty() ? "" : e.unused.front();
  for (const auto& [name, value] : c.setup.petsc_options)
    if (key.empty() && !value.empty() && what.find(value) != std::string::npos) key = name;
  const std::string message =
      e.unused.empty()
          ? "PETSc refused it: " + what
          : what +
                " while the solver is set up (a typo? options that PETSc reads only later, such "
                "as viewers, go in PETSC_OPTIONS)";
  return core::InputError(node->location(key),
                          key.empty() ? "petsc_options" : "petsc_options." + key, message);
}

/// Options of the environment (PETSC_OPTIONS, ~/.petscrc) that nothing read: a warning.
void warn_unused_petsc_options() {
  PetscInt n = 0;
  char** names = nullptr;
  char** values = nullptr;
  if (PetscOptionsLeftGet(nullptr, &n, &names, &values) != 0) return;
  std::string list;
  for (PetscInt k = 0; k < n; ++k) list += std::string(list.empty() ? "-" : ", -") + names[k];
  PetscOptionsLeftRestore(nullptr, &n, &names, &values);
  if (!list.empty()) core::log_warning("PETSc options that nothing read (typos?): " + list);
}

void log_case(const cases::PipelineCase& c) {
  core::log_info("running " + c.name + ": " + c.title);
  core::log_verbose("  " + std::to_string(c.setup.elements) + " elements of " +
                    core::format_quantity(c.setup.length / c.setup.elements, "m", 4) + ", " +
                    std::to_string(c.setup.stages.size()) + " load stages, " +
                    std::to_string(c.zones.size()) + " soil zones");
  for (const cases::PipelineSoilZone& z : c.zones) {
    std::string line =
        "  zone from " + core::format_quantity(z.from, "m", 6) + ": axial " + z.axial_law;
    if (z.axial_capacity > 0.0)
      line += " T_u " + core::format_quantity(z.axial_capacity, "kN/m", 4);
    if (!z.interface_model.empty()) line += " (" + z.interface_model + ")";
    core::log_verbose(line + ", lateral " + z.lateral_law + ", vertical " + z.vertical_law);
  }
}

/// 2. The solve: every converged increment goes to the outputs and the progress report. The
/// analysis checkpoints to DIR/checkpoint.bin (with the outputs' accumulators as its caller
/// block) every --checkpoint-interval seconds, at the end and on SIGINT/SIGTERM.
void solve(pipeline::PipelineAnalysis& analysis, report::PipelineOutputs& outputs,
           RunProgress* progress, const cases::PipelineCase& c, const RunOptions& options) {
  analysis.set_observer(
      [&outputs, progress](const pipeline::StepRecord& r, const pipeline::Profile& p) {
        outputs.observe(r, p);
        if (progress) progress->update(r);
      });
  analysis.set_checkpoint(checkpoint_file(options).string(), options.checkpoint_interval_s);
  analysis.set_checkpoint_extra([&outputs] { return outputs.save(); },
                                [&outputs](const std::string& text) { outputs.load(text); });
  if (options.resume) analysis.resume_from(checkpoint_file(options).string());
  if (options.max_steps > 0) analysis.set_max_increments(options.max_steps);
  const io::StopSignals signals;
  analysis.set_stop_request([] { return io::StopSignals::requested(); });
  try {
    analysis.run();
  } catch (const pipeline::PipelineAnalysis::Interrupted&) {
    throw;
  } catch (const pipeline::PipelineAnalysis::CheckpointRefused& e) {
    throw core::InputError({}, "--resume", e.what());  // bad input, exit 2
  } catch (const core::ComputationError&) {
    throw;
  } catch (const std::invalid_argument&) {
    throw;
  } catch (const std::exception& e) {
    throw core::ComputationError(c.file.string() + " (pipeline)", e.what());
  }
  outputs.finish();
}

/// Every document of a finished run, built before the first write (a NaN stops them all).
struct PipelineDocuments {
  std::string history, envelopes, pvd, case_text;
  nlohmann::json inputs, summary;
};

PipelineDocuments build_documents(const cases::PipelineCase& c,
                                  const report::PipelineOutputs& outputs,
                                  const std::vector<pipeline::StepRecord>& history, double wall_s) {
  PipelineDocuments d;
  d.history = report::pipeline_history_csv(history);
  d.envelopes = outputs.envelopes_csv();
  if (outputs.vtu_files() > 0) d.pvd = outputs.pvd();
  d.case_text = c.text;
  d.inputs = report::pipeline_inputs_json(c);
  io::require_finite(d.inputs, "inputs");
  d.summary = outputs.summary(history, wall_s);
  io::require_finite(d.summary, "summary");
  return d;
}

/// 3. Output: summary.json last, so its presence means the run is complete. profiles.csv was
/// streamed during the run: its part file is renamed into place.
void write_documents(const io::RunDirectory& directory, const PipelineDocuments& d,
                     report::PipelineOutputs& outputs) {
  directory.write("history.csv", d.history);
  outputs.finish_profiles();
  directory.write("envelopes.csv", d.envelopes);
  if (!d.pvd.empty()) directory.write("pipeline.pvd", d.pvd);
  directory.write("case.yaml", d.case_text);
  directory.write_json("inputs.json", d.inputs);
  directory.write_json("summary.json", d.summary);
}

void log_results(const nlohmann::json& s, double wall_s) {
  core::log_info("axial strain " + core::format_number(s["max_tensile_axial_strain"], 4) + " to " +
                 core::format_number(s["max_compressive_axial_strain"], 4) + ", axial force " +
                 core::format_number(s["min_axial_force_kN"], 4) + " to " +
                 core::format_number(s["max_axial_force_kN"], 4) + " kN, " +
                 std::to_string(s["steps"].get<int>()) + " steps, " +
                 std::to_string(s["newton_iterations"].get<int>()) + " Newton iterations");
  const nlohmann::json& checks = s["strain_checks"];
  // Without strain_limits.tensile only the compressive limit was checked: say so.
  const bool tensile_checked = checks.contains("tensile_strain_limit");
  core::log_info("strain utilisation " + core::format_number(checks["max_utilisation"], 3) +
                 (checks["strain_checks_pass"].get<bool>() ? " (pass)" : " (FAILS)") +
                 (tensile_checked ? "" : "; no tensile check was made (no strain_limits.tensile)"));
  if (s.contains("cyclic_response"))
    core::log_info(std::to_string(s["cycle_count"].get<int>()) +
                   " cycles: " + s["cyclic_response"].get<std::string>() + ", walking " +
                   core::format_number(s["walking_per_cycle_mm"], 3) + " mm in the last cycle");
  core::log_verbose("  " + std::to_string(wall_s) + " s");
}

}  // namespace

int run_pipeline_command(const RunOptions& options) {
  std::optional<cases::PipelineCase> c;
  try {
    c = read_input(options);
  } catch (...) {
    return core::report_failure(std::current_exception(), core::Phase::input);
  }
  log_case(*c);

  std::string report_file;
  try {
    PetscSession petsc;
    const auto start = Clock::now();
    std::optional<pipeline::PipelineAnalysis> analysis;
    try {
      analysis.emplace(c->setup);
    } catch (const pipeline::PipelineAnalysis::BadOptions& e) {
      throw bad_petsc_options(*c, e);
    } catch (const std::invalid_argument&) {
      throw;
    } catch (const std::exception& e) {
      throw core::ComputationError(c->file.string() + " (pipeline)", e.what());
    }
    const bool root = analysis->rank() == 0;
    const io::RunDirectory directory(options.out);
    directory.journal();  // a killed run's files stay listed (io::RunDirectory::journal)
    report::PipelineOutputs outputs(
        *c, root ? std::optional<io::RunDirectory>(directory) : std::nullopt);
    outputs.set_clock(
        [start] { return std::chrono::duration<double>(Clock::now() - start).count(); });
    std::optional<RunProgress> progress;
    if (root) progress.emplace(*c, options.quiet);
    std::error_code error;
    const bool existed = std::filesystem::exists(options.out, error);
    if (root) {
      std::filesystem::create_directories(options.out, error);
      if (error)
        throw core::InputError({}, "--out",
                               "cannot create '" + options.out + "': " + error.message());
    }
    if (root) {  // the files the solver and the profile stream write themselves
      directory.expect("checkpoint.bin");
      directory.expect("profiles.csv.part");
    }
    MPI_Barrier(PETSC_COMM_WORLD);
    try {
      solve(*analysis, outputs, progress ? &*progress : nullptr, *c, options);
    } catch (const pipeline::PipelineAnalysis::BadOptions& e) {
      // Refused as the solver was built, before any output: the folder this run made goes.
      if (root && !existed) std::filesystem::remove_all(options.out, error);
      throw bad_petsc_options(*c, e);
    } catch (const pipeline::PipelineAnalysis::Interrupted& e) {
      if (progress) progress->finish();
      if (root) {  // what the interrupted run wrote belongs to it (and to its --resume)
        directory.record("checkpoint.bin");
        directory.record("profiles.csv.part");
        io::update_manifest(options.out, directory.written(), options.resume);
      }
      const int sig = io::StopSignals::signal_number();
      const std::string how =
          "; continue with `aspi run " + options.case_file + " --out " + options.out + " --resume`";
      if (sig == 0) {  // --max-steps
        core::log_info(std::string("paused: ") + e.what() + how);
        return kExitPaused;
      }
      core::log_error(std::string("interrupted: ") + e.what() + how);
      return 128 + sig;
    }
    if (analysis->resumed())
      core::log_verbose("  continued from " + checkpoint_file(options).string());
    if (progress) progress->finish();
    if (root) warn_unused_petsc_options();
    const double wall_s = std::chrono::duration<double>(Clock::now() - start).count();
    if (!root) return core::kExitOk;  // rank 0 holds the gathered results
    PipelineDocuments documents;
    try {
      documents = build_documents(*c, outputs, analysis->history(), wall_s);
    } catch (...) {
      return core::report_failure(std::current_exception(), core::Phase::computation);
    }
    try {
      write_documents(directory, documents, outputs);
      if (options.report) report_file = report::write_report(options.out).string();
      for (const char* name : {"checkpoint.bin", "profiles.csv"}) directory.record(name);
      if (options.report) directory.record("report.html");
      io::update_manifest(options.out, directory.written(), options.resume);
    } catch (...) {
      return core::report_failure(std::current_exception(), core::Phase::output);
    }
    log_results(documents.summary, wall_s);
  } catch (...) {
    return core::report_failure(std::current_exception(), core::Phase::computation);
  }
  if (!options.quiet) {
    const std::filesystem::path dir(options.out);
    std::printf("results: %s, %s and %s\n", (dir / "summary.json").string().c_str(),
                (dir / "history.csv").string().c_str(), (dir / "profiles.csv").string().c_str());
    if (std::filesystem::exists(dir / "pipeline.pvd"))
      std::printf("ParaView: %s\n", (dir / "pipeline.pvd").string().c_str());
    if (!report_file.empty()) std::printf("report: %s\n", report_file.c_str());
  }
  return core::kExitOk;
}

}  // namespace aspi::app
