// The run frame every aspi-dem virtual test shares: specimen (or checkpoint) -> loading loop ->
// outputs (history.csv, summary.json, VTU snapshots, checkpoint.bin, the run manifest).
#pragma once

#include <nlohmann/json.hpp>

#include <istream>
#include <ostream>
#include <stdexcept>
#include <string>

#include "dem/case_file.hpp"
#include "dem/simulation.hpp"
#include "io/run_directory.hpp"

namespace aspi::dem {

/// A numerical failure found in a history row (a stress that is not finite): exit code 1.
class NumericalFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};  // class NumericalFailure

/// Where a virtual test writes its particle snapshots: DIR/snapshots/particles_<step>.vtu, each
/// recorded for the run manifest and listed in DIR/particles.pvd at the end.
class Snapshots {
 public:
  explicit Snapshots(const io::RunDirectory& out) : out_(out) {}
  void write(const Simulation& sim) const;

 private:
  const io::RunDirectory& out_;
};  // class Snapshots

/// One virtual laboratory test (direct shear, triaxial, pull-out) as the run frame drives it.
/// The frame owns the loop, the signals, the files and the exit codes; a test owns its driver,
/// its history rows and what its files say.
class VirtualTest {
 public:
  virtual ~VirtualTest() = default;

  /// Makes the specimen of a fresh run and records its first history row if it has one.
  virtual void prepare() = 0;
  /// Whether the test can checkpoint (and so be resumed and be stopped with a checkpoint).
  virtual bool checkpoints() const { return true; }
  /// The engine's state and the history so far, and back (the checkpoint's content).
  virtual void save(std::ostream& out) const = 0;
  virtual void load(std::istream& in) = 0;

  /// True while the loading programme (consolidation, shear, pull ...) has steps left.
  virtual bool loading() const = 0;
  /// One chunk of steps and its history row; NumericalFailure when the row is not finite.
  virtual void advance(const Snapshots& snapshots) = 0;

  virtual const Simulation& sim() const = 0;
  /// history.csv and summary.json of the run so far.
  virtual std::string history_csv() const = 0;
  virtual nlohmann::json summary() const = 0;
};  // class VirtualTest

/// What `aspi-dem run` asked for.
struct RunRequest {
  std::string case_path;  ///< the case file, for messages and the --resume advice
  std::string out_dir;    ///< --out
  bool resume = false;    ///< --resume: continue from out_dir/checkpoint.bin
};                        // struct RunRequest

/// Runs `test` into request.out_dir and returns the exit code after printing any message:
/// 0 ok (also a resumed run that had finished: its outputs stay), 1 numerical failure, 2 bad
/// input (a missing or damaged checkpoint; std::invalid_argument from the drivers), 128 +
/// signal when SIGINT or SIGTERM stopped it (with a checkpoint when the test has them).
int run_virtual_test(VirtualTest& test, const CaseSpec& c, const RunRequest& request);

}  // namespace aspi::dem
