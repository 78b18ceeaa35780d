// Stored DEM direct-shear curves, keyed by a content hash of their inputs; runs the missing ones.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "dem/direct_shear.hpp"

namespace aspi::calibration {

/// Format version of the DEM direct-shear inputs and outputs: part of every hash, so a change of
/// the engine's physics that should invalidate stored curves bumps it.
inline constexpr const char* kDemStoreFormat = "aspi-dem direct_shear store v1";

/// One stored or freshly run DEM test.
struct DemCurve {
  std::string hash;   ///< content hash of the inputs (16 hex digits)
  std::string label;  ///< test name and seed, "cnl_34 seed 1"
  std::uint64_t seed = 0;
  double roughness = 0.0;              ///< realised R_n [-]
  int particles = 0;                   ///< free particles
  double wall_seconds = 0.0;           ///< wall time of the run that made it [s]
  std::string commit;                  ///< engine commit of that run
  bool reused = false;                 ///< true when read from the store, false when run now
  std::vector<dem::ShearRecord> rows;  ///< shear phase, every history_every steps
};

/// Canonical text of a DEM direct-shear input: every field of the spec with 17 significant
/// digits, in a fixed order, with the store format and the recording interval. Equal texts mean
/// the same run (single-thread DEM runs are bitwise reproducible).
std::string canonical_inputs(const dem::DirectShearSpec& spec, long history_every);
/// 64-bit FNV-1a of the canonical text, as 16 hex digits.
std::string content_hash(const std::string& canonical);

/// dem_reference/results/calibration/<hash>/ {history.csv, metadata.json, inputs.txt}. history.csv
/// has one row per record (units in the header); entries made since the capillary tests end with
/// a degree_of_saturation column (bridge liquid over void volume), older ones without it.
class DemTestStore {
 public:
  /// `root` is created when a curve is first stored; `commit` is written into new metadata.
  DemTestStore(std::filesystem::path root, std::string commit);

  const std::filesystem::path& root() const { return root_; }
  const std::string& commit() const { return commit_; }
  bool has(const std::string& hash) const;
  /// Reads a stored curve; throws core::InputError if the files are missing or malformed.
  DemCurve load(const std::string& hash) const;
  /// Runs the DEM test (one thread) and stores it; throws core::ComputationError when the
  /// DEM fails (consolidation, non-finite stresses).
  DemCurve run_and_store(const dem::DirectShearSpec& spec, long history_every,
                         const std::string& label) const;
  /// load() when stored, else run_and_store().
  DemCurve get(const dem::DirectShearSpec& spec, long history_every,
               const std::string& label) const;

 private:
  std::filesystem::path root_;
  std::string commit_;
};  // class DemTestStore

/// The engine commit of a source tree (`git rev-parse --short=12 HEAD`, "+dirty" when
/// dem_reference/ has uncommitted changes), or "unknown" when git is not available.
std::string engine_commit(const std::filesystem::path& source_dir);

}  // namespace aspi::calibration
