// `aspi bench pipeline`: a generated hot-pipeline case through N thermal cycles, timed.
#include "app/bench_command.hpp"

#include <sys/resource.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <exception>
#include <sstream>

#include "app/data_root.hpp"
#include "app/petsc_session.hpp"
#include "cases/pipeline_case.hpp"
#include "core/error_report.hpp"
#include "core/errors.hpp"
#include "core/logger.hpp"
#include "io/input_node.hpp"
#include "pipeline/pipeline_analysis.hpp"

namespace aspi::app {

namespace {

/// The benchmark scenario as a case file: NPS 12 in dense sand, 10 MPa, N cycles 0 -> +60 K.
std::string bench_case_yaml(const BenchOptions& o) {
  std::ostringstream y;
  y << "kind: pipeline\n"
       "title: benchmark, "
    << o.length_km << " km hot pipeline, " << o.cycles << " cycles\n"
    << "pipe: {diameter: 323.9 mm, wall_thickness: 9.5 mm, youngs_modulus: 207 GPa,\n"
       "       poisson_ratio: 0.3, thermal_expansion: 11.7e-6 1/K, density: 7850 kg/m^3}\n"
    << "length: " << o.length_km << " km\n"
    << "element_size: " << o.element_m << " m\n"
    << "soil_zones:\n"
       "  - from: 0 m\n"
       "    cover: 1.2 m\n"
       "    unit_weight: 17 kN/m^3\n"
       "    friction_angle: 39.6 deg\n";
  if (o.axial == "interface")
    y << "    axial: {law: interface, model: ../../models/interfaces/fujian_sand_rough.yaml}\n";
  else
    y << "    axial: {law: ala_bilinear, coating: fusion_bonded_epoxy, slip_displacement: 3 mm}\n";
  y << "    lateral: {law: ala_bilinear}\n"
       "    vertical: {law: ala_bilinear}\n"
       "loads:\n"
       "  stages:\n"
       "    - {name: pressurise, pressure: 10 MPa, steps: "
    << o.steps << "}\n";
  for (int k = 1; k <= o.cycles; ++k)
    y << "    - {name: heat " << k << ", temperature_change: 60 K, steps: " << o.steps << "}\n"
      << "    - {name: cool " << k << ", temperature_change: 0 K, steps: " << o.steps << "}\n";
  return y.str();
}

double peak_rss_mb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // Linux: kilobytes
}

}  // namespace

CLI::App* add_bench_command(CLI::App& app, BenchOptions& options) {
  CLI::App* bench = app.add_subcommand("bench", "Benchmarks (not tests): timing and memory");
  bench->require_subcommand(1);
  bench->footer("Example:\n  aspi bench pipeline --length-km 10 --element-m 0.5 --cycles 50");
  CLI::App* p = bench->add_subcommand(
      "pipeline", "Time a hot pipeline through thermal cycles with the interface axial law");
  p->add_option("--length-km", options.length_km, "Pipeline length (km)")
      ->check(CLI::Range(0.01, 1000.0));
  p->add_option("--element-m", options.element_m, "Element size (m)")
      ->check(CLI::Range(0.01, 1000.0));
  p->add_option("--cycles", options.cycles, "Start-up/shut-down cycles")
      ->check(CLI::Range(0, 100000));
  p->add_option("--steps", options.steps, "Nominal increments per heat-up or cool-down")
      ->check(CLI::Range(1, 1000));
  p->add_option("--axial", options.axial, "Axial soil law")
      ->check(CLI::IsMember({"interface", "ala_bilinear"}));
  p->add_flag("--print-case", options.print_case, "Print the generated case file and stop");
  p->add_flag("--quiet,-q", options.quiet, "No progress lines on stderr (the JSON line stays)");
  p->footer(
      "Example:\n  aspi bench pipeline --length-km 10 --element-m 0.5 --cycles 50\n"
      "  mpirun -n 2 aspi bench pipeline --length-km 10 --cycles 50\n\n"
      "Parallel work is MPI ranks (mpirun), not threads, so there is no --threads.\n"
      "Prints progress on stderr and one JSON object on the last line of stdout: elements,\n"
      "ranks, cycles, steps, newton_iterations, wall_s, setup_s, solve_s, peak_rss_mb (largest\n"
      "rank), us_per_element_step. A benchmark, never part of the test suite.");
  return p;
}

int bench_pipeline_command(const BenchOptions& options) {
  const std::string yaml = bench_case_yaml(options);
  if (options.print_case) {
    std::fputs(yaml.c_str(), stdout);
    return core::kExitOk;
  }
  try {
    PetscSession petsc;
    const auto t0 = std::chrono::steady_clock::now();
    // The pseudo file sits in cases/pipeline so that the model path resolves as in a case.
    const cases::PipelineCase c = cases::read_pipeline_case(io::InputNode::from_string(
        yaml, (data_root() / "cases" / "pipeline" / "bench.yaml").string()));
    const auto t1 = std::chrono::steady_clock::now();
    pipeline::PipelineAnalysis analysis(c.setup);
    int ranks = 1;
    MPI_Comm_size(PETSC_COMM_WORLD, &ranks);
    analysis.set_observer([&](const pipeline::StepRecord& r, const pipeline::Profile&) {
      if (!options.quiet && analysis.rank() == 0 && r.lambda >= 1.0)
        std::fprintf(stderr, "stage %d/%zu: %zu steps so far\n", r.stage + 1, c.setup.stages.size(),
                     analysis.history().size());
    });
    analysis.run();
    const auto t2 = std::chrono::steady_clock::now();
    long iterations = 0;
    for (const pipeline::StepRecord& r : analysis.history()) iterations += r.newton_iterations;
    double rss = peak_rss_mb(), rss_max = 0.0;
    MPI_Allreduce(&rss, &rss_max, 1, MPI_DOUBLE, MPI_MAX, PETSC_COMM_WORLD);
    if (analysis.rank() != 0) return core::kExitOk;
    const double setup_s = std::chrono::duration<double>(t1 - t0).count();
    const double solve_s = std::chrono::duration<double>(t2 - t1).count();
    const auto steps = static_cast<double>(analysis.history().size());
    nlohmann::json j;
    j["length_km"] = options.length_km;
    j["element_m"] = options.element_m;
    j["elements"] = c.setup.elements;
    j["ranks"] = ranks;
    j["axial_law"] = options.axial;
    j["cycles"] = options.cycles;
    j["steps"] = analysis.history().size();
    j["newton_iterations"] = iterations;
    j["wall_s"] = setup_s + solve_s;
    j["setup_s"] = setup_s;
    j["solve_s"] = solve_s;
    j["peak_rss_mb"] = rss_max;
    j["us_per_element_step"] = steps > 0 ? 1e6 * solve_s / (steps * c.setup.elements) : 0.0;
    std::printf("%s\n", j.dump().c_str());
  } catch (...) {
    return core::report_failure(std::current_exception(), core::Phase::computation);
  }
  return core::kExitOk;
}

}  // namespace aspi::app
