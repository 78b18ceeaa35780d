// `aspi uq STUDY.yaml --out DIR`: sample a pipeline case's uncertain inputs over MPI ranks.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace aspi::app {

struct UqOptions {
  std::string study_file;
  std::string out;
  int samples = 0;           ///< overrides the study's sample count when > 0
  int ranks_per_sample = 1;  ///< ranks of the group that solves one sample (divides the size)
  bool report = false;       ///< also write DIR/report.html
  bool quiet = false;
  bool verbose = false;
};

/// Registers the `uq` subcommand on `app`, filling `options`; returns it.
CLI::App* add_uq_command(CLI::App& app, UqOptions& options);

/// Runs the study: input checked completely first (exit 2, nothing written); the ranks of
/// MPI_COMM_WORLD split into groups of `ranks_per_sample` (PETSc sub-communicators) and the
/// samples go round-robin over the groups (sample i on group i mod groups), each stored in
/// DIR/samples/ when it ends, so a rerun of the same command continues; rank 0 then writes
/// DIR/samples.csv and DIR/summary.json (and DIR/report.html with `report`). Returns 0, 1
/// (every sample failed) or 2.
int uq_command(const UqOptions& options);

}  // namespace aspi::app
