// `aspi-dem run` for `kind: pullout`: the case reader's pull-out section and the run loop.
#pragma once

#include <string>

#include "dem/case_reader.hpp"
#include "dem/case_run.hpp"

namespace aspi::dem {

/// Reads the pull-out keys of a case file (after kind, title, threads) into c.pullout and
/// c.output. Throws CaseError.
void read_pullout(Reader& r, const YAML::Node& root, const std::string& path, CaseSpec& c);

/// Runs a pull-out case into out (history.csv, summary.json, snapshots, checkpoint.bin; resume
/// continues from the checkpoint). Returns the exit code (0 ok, 1 numerical failure, 2 input).
int run_pullout(const CaseSpec& c, const std::string& case_path, const std::string& out_dir,
                bool resume);

}  // namespace aspi::dem
