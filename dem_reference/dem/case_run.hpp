// `aspi-dem run CASE.yaml --out DIR`: case file reading, run loop, history, summary, snapshots.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

#include "dem/case_reader.hpp"
#include "dem/direct_shear.hpp"
#include "dem/input_file.hpp"
#include "dem/pullout.hpp"
#include "dem/triaxial.hpp"

namespace aspi::dem {

/// Output settings of a case.
struct CaseOutput {
  long history_every = 200;       ///< steps between history rows
  long snapshot_every = 0;        ///< steps between VTU snapshots (0: first and last only)
  long checkpoint_every = 20000;  ///< steps between checkpoints (always one at the end)
  double progress_every = 30.0;   ///< [s] wall time between progress lines (pull-out)
};                                // struct CaseOutput

/// A parsed case file (kind: direct_shear, triaxial or pullout).
struct CaseSpec {
  std::string kind;
  std::string title;
  int threads = 1;
  DirectShearSpec shear;  ///< kind: direct_shear
  TriaxialSpec triaxial;  ///< kind: triaxial
  PulloutSpec pullout;    ///< kind: pullout
  CaseOutput output;
};  // struct CaseSpec

/// Reads and validates a case file (a regular file of at most `input_limit` bytes; duplicate
/// keys and specimens of more than 2e6 particles are refused). Throws CaseError.
CaseSpec read_case(const std::string& path, std::uintmax_t input_limit = kDefaultInputSizeLimit);

/// Runs a case into out_dir (created): history.csv, summary.json, snapshots/*.vtu with a .pvd,
/// checkpoint.bin. resume: continue from out_dir/checkpoint.bin. Returns the process exit code
/// (0 ok, 1 numerical failure, 2 bad input) after printing any message to stderr. threads > 0
/// replaces the case's `threads:` (the command line's --threads); 0 keeps it. An unusable
/// out_dir (empty, a file, not writable) is bad input. SIGINT or SIGTERM stops a direct shear
/// run with a checkpoint and exit 128 + signal; resuming a finished run leaves its outputs.
/// DIR/.aspi-manifest lists the run's files; a fresh run removes those of an earlier run that
/// it does not write again (run_manifest.hpp).
int run_case(const std::string& case_path, const std::string& out_dir, bool resume, int threads = 0,
             std::uintmax_t input_limit = kDefaultInputSizeLimit);

}  // namespace aspi::dem
