// Pipeline outputs fed step by step by the analysis' observer: summary.json, history.csv,
// profiles.csv at chosen steps, envelopes.csv, and the VTU/PVD time series for ParaView.
#pragma once

#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cases/pipeline_case.hpp"
#include "io/run_directory.hpp"
#include "io/vtu_writer.hpp"
#include "pipeline/pipeline_analysis.hpp"
#include "pipeline/results/pipeline_cycles.hpp"
#include "pipeline/results/pipeline_envelopes.hpp"

namespace aspi::report {

namespace results = pipeline::results;

/// Everything a pipeline run writes, accumulated from the observer so that no profile is kept
/// per step or stage (thousands of cycles stay in constant memory). observe() runs on every rank
/// and does nothing where the profile is empty (ranks other than 0). VTU files are written as
/// the run goes (each one atomically, to DIR/vtu/step_NNNNNN.vtu), and so are the profiles.csv
/// rows of the chosen steps: appended to DIR/profiles.csv.part as each step completes, renamed
/// to profiles.csv by finish_profiles(). A checkpoint records how much of the part file belongs
/// to the steps before it; on resume the file is cut back to that (rows of steps after the
/// checkpoint are computed again), so no row is lost or repeated. Without a directory the rows
/// stay in memory. The other documents are built at the end.
///
/// Units: SI inside; the documents use kN, mm, MPa and m/m with the unit in each key or column.
/// Strains of the envelopes and checks are mechanical (mechanical_strain: extreme fibre with
/// bending, less the free strain alpha dT - nu sigma_h / E, tension +).
class PipelineOutputs {
 public:
  /// `vtu_directory` is where VTU files go (none are written when empty).
  PipelineOutputs(const cases::PipelineCase& c, std::optional<io::RunDirectory> vtu_directory);

  /// The observer: record, envelopes, cycles, profiles.csv rows and VTU files that are due.
  void observe(const pipeline::StepRecord& r, const pipeline::Profile& p);
  /// Closes the open cycle after the last increment.
  void finish();

  /// summary.json: case identity, mesh and zones, then the envelopes with chainage, step, stage
  /// and cycle, the end displacements and support reactions, the largest element chord rotation,
  /// the strain checks, the cycles, the counts and `warnings` (a list of texts: e.g. chord
  /// rotations beyond the element's validity).
  nlohmann::json summary(const std::vector<pipeline::StepRecord>& history, double wall_s) const;
  /// profiles.csv: one row per node at every step the `output.profiles` schedule chose (with a
  /// directory: the part file's text so far, or the finished file's).
  std::string profiles_csv() const;
  /// With a directory: completes DIR/profiles.csv.part (the header alone if no step was chosen)
  /// and renames it to DIR/profiles.csv; without one, nothing.
  void finish_profiles();
  /// envelopes.csv: per node, the extremes over the run.
  std::string envelopes_csv() const;
  /// pipeline.pvd: the VTU files written, time = the step number.
  std::string pvd() const { return io::pvd_collection(vtu_files_); }
  int vtu_files() const { return static_cast<int>(vtu_files_.size()); }
  int steps() const { return steps_; }

  const results::PipelineEnvelopes& envelopes() const { return envelopes_; }
  const results::PipelineCycles& cycles() const { return cycles_; }

  /// The accumulators as text for a checkpoint, and back (same case).
  /// The wall time (s) of this invocation so far, saved with the state so that a resumed run's
  /// summary has the total (wall_time_total_s); none set: 0.
  void set_clock(std::function<double()> elapsed_s) { elapsed_s_ = std::move(elapsed_s); }
  std::string save() const;
  void load(const std::string& text);

 private:
  void add_profile_rows(const results::StepTag& at, const pipeline::StepRecord& r,
                        const pipeline::Profile& p);
  void write_vtu(const results::StepTag& at, const pipeline::StepRecord& r,
                 const pipeline::Profile& p);

  /// Opens the part file for appending, cut back to profiles_bytes_ (header first if empty).
  void open_profiles();

  const cases::PipelineCase& case_;
  std::optional<io::RunDirectory> vtu_directory_;
  int steps_ = 0;
  // Streamed profiles.csv (with a directory): the part file, its stream, and its length in
  // bytes up to the last observed step (what a checkpoint keeps).
  std::optional<std::filesystem::path> profiles_part_;
  std::ofstream profiles_out_;
  std::uintmax_t profiles_bytes_ = 0;
  results::PipelineEnvelopes envelopes_;
  results::PipelineCycles cycles_;
  std::string profile_rows_;  // rows of profiles.csv without the header (no directory)
  std::vector<io::PvdEntry> vtu_files_;
  // The final state's end-node translations (m): start ux uy uz, end ux uy uz.
  std::array<double, 6> last_ends_{};
  // The final state's support reactions: start then end, forces (N) x y z, moments (N m) x y z.
  std::array<double, 12> last_reactions_{};
  // Largest element chord rotation over the run (rad), at the element midpoint's chainage;
  // with the corotational element also its largest local rotation (its deformation), which is
  // then the one kChordRotationLimit bounds.
  results::Extreme chord_rotation_, local_rotation_;
  const results::Extreme& validity_rotation() const {
    return local_rotation_.set ? local_rotation_ : chord_rotation_;
  }
  bool rotation_warned_ = false;  // the warning beyond kChordRotationLimit was logged
  // Wall time (s) of the earlier invocations of a resumed run, and this one's clock.
  double wall_before_s_ = 0.0;
  std::function<double()> elapsed_s_ = [] { return 0.0; };
};

/// inputs.json of a pipeline run, in report units with the unit in each key: pipe, mesh, soil
/// zones, load stages, strain limits and output schedules as the run used them.
nlohmann::json pipeline_inputs_json(const cases::PipelineCase& c);

/// history.csv: one row per converged load increment.
std::string pipeline_history_csv(const std::vector<pipeline::StepRecord>& history);

/// The columns of profiles.csv, in order.
const std::vector<std::string>& pipeline_profile_columns();

}  // namespace aspi::report
