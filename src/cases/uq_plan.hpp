// A study made concrete against its pipeline case: each sample's inputs and its case text.
#pragma once

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "uq/random_field.hpp"
#include "uq/sampling_design.hpp"
#include "uq/study.hpp"
#include "uq/truncated_multivariate_normal.hpp"

namespace aspi::cases {

/// One sample's drawn inputs: a column name, its SI value and the unit it is written in.
struct SampleValue {
  std::string column;  ///< e.g. "cover_m", "delta_cs_deg", "cover_field_3_m"
  double si = 0.0;
  std::string unit;
};

/// The study against its case: the sampling design, the copula, each interface group's
/// truncated normal (means from the model file), each field's segments and expansion.
/// Sample i's inputs are a function of (seed, i, N) only (docs/uq.md, "Reproducibility").
class UqPlan {
 public:
  /// Checks every target against the case (it must exist and hold a value with the input's
  /// unit), each interface zone's `axial.model` and every parameter key in it, and builds
  /// sample 0's case once (an input error there is the study's). `samples` overrides the
  /// study's count when > 0. Throws core::InputError at the study's key.
  UqPlan(uq::Study study, std::size_t samples);

  /// Base samples N (the study's, or the override).
  std::size_t samples() const { return base_; }
  /// Pipeline runs: N, or N (k + 2) with sensitivity (run j: base row j / (k + 2), variant
  /// j % (k + 2): 0 = A, 1 = B, 2 + g = A with group g from B).
  std::size_t runs() const;
  /// The input groups of the sensitivity analysis: each scalar input, each interface group
  /// (named by its first parameter's name and "..."), each field.
  std::vector<std::string> groups() const;
  /// Base row and variant of run j (variant 0 without sensitivity).
  std::pair<std::size_t, std::size_t> row_and_variant(std::size_t run) const;
  const uq::Study& study() const { return study_; }
  /// The input columns, in the order values() gives them.
  std::vector<std::string> columns() const;
  /// The drawn inputs of run i (may throw std::runtime_error for a truncation that holds no
  /// probability).
  std::vector<SampleValue> values(std::size_t i) const;
  /// The case text of sample i with `values` written in; interface model files of the sample
  /// are written under `work_dir` (returned in `written` so the caller can remove them).
  std::string case_text(std::size_t i, const std::vector<SampleValue>& values,
                        const std::filesystem::path& work_dir,
                        std::vector<std::filesystem::path>& written) const;
  const std::filesystem::path& case_file() const { return study_.case_file; }

 private:
  struct Interface {
    std::vector<std::filesystem::path> model_files;  ///< per zone of the group
    std::vector<std::string> model_texts;
    std::optional<uq::TruncatedMultivariateNormal> normal;
  };
  struct Field {
    std::vector<double> starts;  ///< segment starts (m)
    std::optional<uq::RandomField1d> expansion;
    std::size_t first_coordinate = 0;  ///< its first coordinate of the design
  };
  uq::Study study_;
  std::string case_source_;  ///< the case's text
  std::vector<Interface> interfaces_;
  std::vector<Field> fields_;
  uq::SamplingDesign design_;
  std::size_t base_ = 0;
  /// Design row of each group's values in run i (A: row r, B: row r + N).
  std::size_t group_row(std::size_t run, std::size_t group) const;
};

/// Splits "soil_zones[0].axial.friction_angle" into keys and indices and returns that node of
/// `root` (a clone's node, writable), or an undefined node when it is not there.
YAML::Node find_case_node(YAML::Node root, const std::string& path);

}  // namespace aspi::cases
