// `aspi bench pipeline`: wall time, steps, Newton iterations and memory of a thermal-cycling run.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace aspi::app {

struct BenchOptions {
  double length_km = 10.0;          ///< pipeline length (km)
  double element_m = 0.5;           ///< element size (m)
  int cycles = 50;                  ///< start-up/shut-down cycles (-)
  int steps = 2;                    ///< nominal increments per heat-up or cool-down (-)
  std::string axial = "interface";  ///< axial law: interface or ala_bilinear
  bool print_case = false;          ///< print the generated case instead of running it
  bool quiet = false;               ///< no progress lines on stderr (the JSON line stays)
};

/// Registers `bench` with its `pipeline` subcommand; returns the `pipeline` subcommand.
CLI::App* add_bench_command(CLI::App& app, BenchOptions& options);

/// Builds the benchmark case (the same reader as `aspi run`), runs it on every rank of
/// PETSC_COMM_WORLD and prints one JSON object on its last line (rank 0): elements, ranks,
/// cycles, steps, newton_iterations, wall_s, setup_s, solve_s, peak_rss_mb (largest rank),
/// us_per_element_step. Returns the exit code.
int bench_pipeline_command(const BenchOptions& options);

}  // namespace aspi::app
