// The case files of `aspi-dem run CASE.yaml`: what a case says (CaseSpec) and its reader.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

#include "dem/case_reader.hpp"
#include "dem/direct_shear.hpp"
#include "dem/pullout.hpp"
#include "dem/triaxial.hpp"
#include "io/input_file.hpp"

namespace aspi::dem {

/// Output settings of a case.
struct CaseOutput {
  long history_every = 200;       ///< steps between history rows
  long snapshot_every = 0;        ///< steps between VTU snapshots (0: first and last only)
  long checkpoint_every = 20000;  ///< steps between checkpoints (always one at the end)
  double progress_every = 30.0;   ///< [s] wall time between progress lines (pull-out)
};                                // struct CaseOutput

/// Largest case file read by default (bytes): aspi::io's 4 MiB; `--max-input-mb` raises it.
inline constexpr std::uintmax_t kDefaultInputSizeLimit = io::kDefaultInputSizeLimit;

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

}  // namespace aspi::dem
