// `aspi run CASE.yaml --out DIR`: check the whole input, run the case, write summary and history.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

#include "core/logger.hpp"

namespace aspi::app {

struct RunOptions {
  std::string case_file;  ///< the case YAML
  std::string out;        ///< output directory
  bool quiet = false;
  bool verbose = false;
  bool report = false;                  ///< also write DIR/report.html
  bool resume = false;                  ///< continue a pipeline run from DIR/checkpoint.bin
  double checkpoint_interval_s = 60.0;  ///< wall time between pipeline checkpoints (s)
  int max_steps = -1;  ///< pipeline: stop (checkpointed) after this many increments, -1: none
};

/// Registers the `run` subcommand on `app`, filling `options`; returns it.
CLI::App* add_run_command(CLI::App& app, RunOptions& options);

/// Runs the command; returns the exit code (0 ok, 1 computation failed, 2 bad input). Input is
/// read and checked completely before anything runs, so bad input writes nothing; results go to
/// DIR/summary.json and DIR/history.csv through io::RunDirectory (temporary name + rename).
int run_command(const RunOptions& options);

/// Throws core::InputError (key '--out') if `out` is empty, exists and is not a directory, or
/// cannot be created or written (the nearest existing folder is checked; nothing is created).
void check_out_folder(const std::string& out);

}  // namespace aspi::app
