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

namespace aspi::app {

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

  std::size_t samples() const { return design_.samples(); }
  const uq::Study& study() const { return study_; }
  /// The input columns, in the order values() gives them.
  std::vector<std::string> columns() const;
  /// The drawn inputs of sample i (may throw std::runtime_error for a truncation that holds no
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
};

/// Splits "soil_zones[0].axial.friction_angle" into keys and indices and returns that node of
/// `root` (a clone's node, writable), or an undefined node when it is not there.
YAML::Node find_case_node(YAML::Node root, const std::string& path);

}  // namespace aspi::app
