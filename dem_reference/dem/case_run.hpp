// `aspi-dem run CASE.yaml --out DIR`: the case file read, the output directory checked, the
// case's virtual test run in the shared run frame.
#pragma once

#include <cstdint>
#include <string>

#include "dem/case_file.hpp"

namespace aspi::dem {

/// Runs a case into out_dir: history.csv, summary.json, snapshots/*.vtu with particles.pvd,
/// checkpoint.bin (not for a triaxial case). resume: continue from out_dir/checkpoint.bin.
/// Returns the process exit code (0 ok, 1 numerical failure, 2 bad input) after printing any
/// message to stderr. threads > 0 replaces the case's `threads:` (the command line's
/// --threads); 0 keeps it. An unusable out_dir (empty, a file, not writable) is bad input.
/// SIGINT or SIGTERM stops a run at the end of its chunk of steps (with a checkpoint where it
/// has them) and exits 128 + signal; resuming a finished run leaves its outputs.
/// DIR/.aspi-manifest lists the run's files; a fresh run removes those of an earlier run that
/// it does not write again (io/run_manifest.hpp).
int run_case(const std::string& case_path, const std::string& out_dir, bool resume, int threads = 0,
             std::uintmax_t input_limit = kDefaultInputSizeLimit);

}  // namespace aspi::dem
