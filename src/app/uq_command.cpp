// `aspi uq STUDY.yaml --out DIR`: sample a pipeline case's uncertain inputs over MPI ranks.
#include "app/uq_command.hpp"

#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "app/petsc_session.hpp"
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
  uq->add_option("--samples,-n", options.samples, "Number of samples (overrides the study's)")
      ->check(CLI::PositiveNumber);
  auto* quiet = uq->add_flag("--quiet,-q", options.quiet, "Print errors only");
  uq->add_flag("--verbose,-v", options.verbose, "Print each sample's result")->excludes(quiet);
  uq->footer(
      "Example:\n  aspi uq cases/uq/block_pgd_verification.yaml --out runs/uq_block_pgd\n"
      "  mpiexec -n 2 aspi uq cases/uq/landslide_1km_rough_interface.yaml --out "
      "runs/uq_landslide\n\n"
      "Each sample is one pipeline run on one MPI rank (sample i on rank i mod size). Finished\n"
      "samples are stored in DIR/samples/ as they end; running the same command again continues\n"
      "where a stopped study ended. Writes DIR/samples.csv and DIR/summary.json (docs/uq.md).\n"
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

}  // namespace

int uq_command(const UqOptions& options) {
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
    PetscSession petsc;
    int rank = 0, size = 1;
    MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
    MPI_Comm_size(PETSC_COMM_WORLD, &size);
    const io::RunDirectory directory(dir);
    const std::size_t n = plan->runs();
    if (rank == 0) {
      nlohmann::json stamp{
          {"digest", digest}, {"study", plan->study().file.string()}, {"samples", n}};
      directory.write_json("study.json", stamp);
      core::log_info("study " + plan->study().title + ": " + std::to_string(n) + " runs (" +
                     uq::sampling_method_name(plan->study().method) + ", seed " +
                     std::to_string(plan->study().seed) + ") on " + std::to_string(size) + " rank" +
                     (size > 1 ? "s" : ""));
    }
    MPI_Barrier(PETSC_COMM_WORLD);
    const std::filesystem::path work = dir / "work" / ("rank_" + std::to_string(rank));
    std::size_t ran = 0, reused = 0;
    for (std::size_t i = std::size_t(rank); i < n; i += std::size_t(size)) {
      if (stored_record(dir, i)) {
        ++reused;
        continue;
      }
      const nlohmann::json record = run_sample(*plan, i, work);
      directory.write(sample_record_name(i), record.dump(1) + "\n");
      ++ran;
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
    if (!options.quiet)
      std::printf("results: %s and %s\n", (dir / "samples.csv").string().c_str(),
                  (dir / "summary.json").string().c_str());
    return finished > 0 ? core::kExitOk : core::kExitComputation;
  } catch (...) {
    return report_failure(std::current_exception(), Phase::computation);
  }
}

}  // namespace aspi::app
