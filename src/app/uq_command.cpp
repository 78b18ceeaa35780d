// `aspi uq STUDY.yaml --out DIR`: sample a pipeline case's uncertain inputs over MPI ranks.
#include "app/uq_command.hpp"

#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "app/petsc_session.hpp"
#include "app/report_command.hpp"
#include "app/run_command.hpp"
#include "app/uq_runner.hpp"
#include "app/uq_summary.hpp"
#include "cases/uq_plan.hpp"
#include "core/content_hash.hpp"
#include "core/error_report.hpp"
#include "core/errors.hpp"
#include "core/logger.hpp"
#include "core/quantity.hpp"
#include "io/run_directory.hpp"
#include "report/report_page.hpp"
#include "uq/study_schema.hpp"

namespace aspi::app {

using core::Phase;
using core::report_failure;

CLI::App* add_uq_command(CLI::App& app, UqOptions& options) {
  CLI::App* uq = app.add_subcommand(
      "uq",
      "Probabilistic study of a pipeline case: sampled inputs, strain distributions and "
      "exceedance probabilities");
  uq->add_option("study", options.study_file,
                 "Study file (YAML, kind: uq_study), e.g. "
                 "cases/uq/landslide_1km_rough_interface.yaml")
      ->required();
  uq->add_option("--out,-o", options.out, "Output directory for samples.csv and summary.json")
      ->required();
  // The study key's own bounds (docs/input_reference.md).
  const io::ValueRange samples = uq::uq_study_schema().section("sampling").range("samples");
  uq->add_option("--samples,-n", options.samples, "Number of samples (overrides the study's)")
      ->check(CLI::Range(static_cast<int>(samples.lo), static_cast<int>(samples.hi)));
  uq->add_option("--ranks-per-sample,-k", options.ranks_per_sample,
                 "MPI ranks that solve one sample together (a long line); must divide the "
                 "number of ranks")
      ->check(CLI::PositiveNumber);
  uq->add_flag("--report", options.report, "Also write DIR/report.html (see `aspi report`)");
  auto* quiet = uq->add_flag("--quiet,-q", options.quiet, "Print errors only");
  uq->add_flag("--verbose,-v", options.verbose, "Print each sample's result")->excludes(quiet);
  uq->footer(
      "Example:\n  aspi uq cases/uq/block_pgd_verification.yaml --out runs/uq_block_pgd\n"
      "  mpiexec -n 2 aspi uq cases/uq/landslide_1km_rough_interface.yaml --out "
      "runs/uq_landslide --report\n"
      "  mpiexec -n 4 aspi uq STUDY --out DIR --ranks-per-sample 2   (two groups of two)\n\n"
      "Each sample is one pipeline run on one MPI rank (sample i on rank i mod size), or with\n"
      "--ranks-per-sample K on a group of K ranks (sample i on group i mod (size / K)). Finished\n"
      "samples are stored in DIR/samples/ as they end; running the same command again continues\n"
      "where a stopped study ended. Writes DIR/samples.csv and DIR/summary.json (docs/uq.md),\n"
      "DIR/timing.json (where the time went) and, with --report, DIR/report.html.\n"
      "Exit codes: 0 ok, 1 every sample failed, 2 bad input.");
  return uq;
}

namespace {

std::string read_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Identity of the study's samples: the study's and the case's text and the sample count.
std::string study_digest(const uq::Study& s, std::size_t samples) {
  return core::hex16(core::fnv1a64(s.text + "\n--\n" + read_file(s.case_file) + "\n--\n" +
                                   std::to_string(samples)));
}

/// A stored record of sample i, if DIR has one of this study.
std::optional<nlohmann::json> stored_record(const std::filesystem::path& dir, std::size_t i) {
  const std::filesystem::path f = dir / sample_record_name(i);
  if (!std::filesystem::exists(f)) return std::nullopt;
  try {
    return nlohmann::json::parse(read_file(f));
  } catch (const std::exception&) {
    return std::nullopt;  // written atomically, so only a foreign file; run the sample again
  }
}

/// Where the study's time went (docs/uq.md, "Speed"): this invocation's wall time and ranks,
/// and per finished sample (its stored record, so a resumed study counts every sample) the
/// mean of its case building, solver setup and solve times and its Newton iterations.
nlohmann::json timing_json(const std::vector<nlohmann::json>& records, int ranks,
                           int ranks_per_sample, std::size_t ran_on_rank_0, double petsc_s,
                           double wall_s) {
  double n = 0, wall = 0, case_s = 0, setup_s = 0, solve_s = 0, iterations = 0, cuts = 0;
  for (const nlohmann::json& r : records) {
    if (!r.value("ok", false) || !r.contains("timing")) continue;
    const nlohmann::json& t = r["timing"];
    n += 1;
    wall += r.value("wall_s", 0.0);
    case_s += t.value("case_s", 0.0);
    setup_s += t.value("setup_s", 0.0);
    solve_s += t.value("solve_s", 0.0);
    iterations += t.value("newton_iterations", 0.0);
    cuts += t.value("step_cuts", 0.0);
  }
  auto mean = [n](double x) { return n > 0 ? x / n : 0.0; };
  return {{"ranks", ranks},
          {"ranks_per_sample", ranks_per_sample},
          {"wall_s", wall_s},
          {"petsc_initialise_s", petsc_s},
          {"samples_run_by_rank_0", ran_on_rank_0},
          {"samples_timed", std::size_t(n)},
          {"sample_wall_s_total", wall},
          {"per_sample",
           {{"wall_s", mean(wall)},
            {"case_s", mean(case_s)},
            {"setup_s", mean(setup_s)},
            {"solve_s", mean(solve_s)},
            {"newton_iterations", mean(iterations)},
            {"step_cuts", mean(cuts)}}}};
}

}  // namespace

int uq_command(const UqOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  core::set_log_level(options.quiet     ? core::LogLevel::quiet
                      : options.verbose ? core::LogLevel::verbose
                                        : core::LogLevel::normal);
  std::optional<UqPlan> plan;
  std::string digest;
  const std::filesystem::path dir(options.out);
  try {
    plan.emplace(uq::read_study_file(options.study_file), std::size_t(options.samples));
    check_out_folder(options.out);
    digest = study_digest(plan->study(), plan->runs());
    const std::filesystem::path stamp = dir / "study.json";
    if (std::filesystem::exists(stamp)) {
      const nlohmann::json j = nlohmann::json::parse(read_file(stamp), nullptr, false);
      if (j.is_discarded() || j.value("digest", "") != digest)
        throw core::InputError({}, "--out",
                               options.out +
                                   " holds samples of another study (or another "
                                   "sample count); choose a new --out");
    }
  } catch (...) {
    return report_failure(std::current_exception(), Phase::input);
  }
  try {
    const auto before_petsc = std::chrono::steady_clock::now();
    PetscSession petsc;
    const double petsc_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - before_petsc).count();
    int rank = 0, size = 1;
    MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
    MPI_Comm_size(PETSC_COMM_WORLD, &size);
    if (size % options.ranks_per_sample != 0)  // before anything is written
      throw core::InputError({}, "--ranks-per-sample",
                             std::to_string(options.ranks_per_sample) + " does not divide the " +
                                 std::to_string(size) + " ranks of the run");
    const io::RunDirectory directory(dir);
    const std::size_t n = plan->runs();
    if (rank == 0) {
      nlohmann::json stamp{
          {"digest", digest}, {"study", plan->study().file.string()}, {"samples", n}};
      directory.write_json("study.json", stamp);
      core::log_info("study " + plan->study().title + ": " + std::to_string(n) + " runs (" +
                     uq::sampling_method_name(plan->study().method) + ", seed " +
                     std::to_string(plan->study().seed) + ") on " + std::to_string(size) + " rank" +
                     (size > 1 ? "s" : "") +
                     (options.ranks_per_sample > 1
                          ? " in groups of " + std::to_string(options.ranks_per_sample)
                          : std::string()));
    }
    MPI_Barrier(PETSC_COMM_WORLD);
    // Groups of K consecutive ranks, each on its own communicator; the group's rank 0 decides
    // what is stored already and writes the records.
    const int k = options.ranks_per_sample;
    const int group = rank / k, groups = size / k;
    MPI_Comm comm = MPI_COMM_SELF;
    if (k > 1) MPI_Comm_split(PETSC_COMM_WORLD, group, rank, &comm);
    int group_rank = 0;
    MPI_Comm_rank(comm, &group_rank);
    const std::filesystem::path work = dir / "work" / ("rank_" + std::to_string(rank));
    std::size_t ran = 0, reused = 0;
    for (std::size_t i = std::size_t(group); i < n; i += std::size_t(groups)) {
      int stored = group_rank == 0 && stored_record(dir, i) ? 1 : 0;
      if (k > 1) MPI_Bcast(&stored, 1, MPI_INT, 0, comm);
      if (stored) {
        ++reused;
        continue;
      }
      const nlohmann::json record = run_sample(*plan, i, work, comm);
      ++ran;
      if (group_rank != 0) continue;
      directory.write(sample_record_name(i), record.dump(1) + "\n");
      if (record.value("ok", false))
        core::log_verbose("sample " + std::to_string(i) + ": tensile strain " +
                          core::format_number(record["results"]["max_tensile_strain"], 4) +
                          ", compressive " +
                          core::format_number(record["results"]["max_compressive_strain"], 4));
      else
        core::log_warning("sample " + std::to_string(i) + " failed: " + record.value("reason", ""));
    }
    if (reused > 0)
      core::log_verbose("rank " + std::to_string(rank) + ": " + std::to_string(reused) +
                        " samples were stored already, " + std::to_string(ran) + " run");
    if (k > 1) MPI_Comm_free(&comm);
    std::error_code ec;
    std::filesystem::remove_all(work, ec);
    MPI_Barrier(PETSC_COMM_WORLD);
    if (rank != 0) return core::kExitOk;
    std::filesystem::remove(dir / "work", ec);
    std::vector<nlohmann::json> records;
    for (std::size_t i = 0; i < n; ++i) {
      std::optional<nlohmann::json> r = stored_record(dir, i);
      if (!r) throw core::ComputationError("uq", "sample " + std::to_string(i) + " has no record");
      records.push_back(*r);
    }
    const nlohmann::json summary = uq_summary(*plan, records);
    directory.write("samples.csv", uq_samples_csv(*plan, records));
    directory.write_json("summary.json", summary);
    directory.write_json(
        "timing.json",
        timing_json(
            records, size, options.ranks_per_sample, ran, petsc_s,
            std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count()));
    const std::size_t finished = summary["finished"].get<std::size_t>();
    core::log_info(std::to_string(finished) + " of " +
                   std::to_string(summary["samples"].get<std::size_t>()) + " samples finished, " +
                   std::to_string(summary["failed"].get<std::size_t>()) + " failed");
    if (finished > 0) {
      const nlohmann::json& t = summary["quantities"]["max_tensile_strain"];
      core::log_info("max tensile strain: mean " + core::format_number(t["mean"], 4) + ", sd " +
                     core::format_number(t["sd"], 4) + ", 95 % " +
                     core::format_number(t["p95"], 4));
      for (const nlohmann::json& e : summary["exceedance"])
        core::log_info("P(" + e["quantity"].get<std::string>() + " > " +
                       core::format_number(e["limit"], 4) +
                       ") = " + core::format_number(e["probability"], 4) + " [" +
                       core::format_number(e["wilson_low"], 3) + ", " +
                       core::format_number(e["wilson_high"], 3) + "]");
    }
    if (summary.contains("sensitivity"))
      for (const nlohmann::json& g : summary["sensitivity"]["indices"])
        core::log_info(
            "Sobol " + g["group"].get<std::string>() + ": first " +
            core::format_number(g["first"], 3) + " [" + core::format_number(g["first_low"], 3) +
            ", " + core::format_number(g["first_high"], 3) + "], total " +
            core::format_number(g["total"], 3) + " [" + core::format_number(g["total_low"], 3) +
            ", " + core::format_number(g["total_high"], 3) + "]");
    std::string report_file;
    if (options.report) {
      try {
        report_file = report::write_report(dir).string();
      } catch (...) {
        return report_failure(std::current_exception(), Phase::output);
      }
    }
    if (!options.quiet)
      std::printf("results: %s and %s\n", (dir / "samples.csv").string().c_str(),
                  (dir / "summary.json").string().c_str());
    if (!options.quiet && !report_file.empty()) std::printf("report: %s\n", report_file.c_str());
    return finished > 0 ? core::kExitOk : core::kExitComputation;
  } catch (...) {
    return report_failure(std::current_exception(), Phase::computation);
  }
}

}  // namespace aspi::app
