// Reads a `kind: uq_study` file: the pipeline case, the sampling and the uncertain inputs
// (docs/uq.md).
#pragma once

#include <Eigen/Dense>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "io/input_node.hpp"
#include "uq/marginal.hpp"
#include "uq/random_field.hpp"
#include "uq/sampling_design.hpp"

namespace aspi::uq {

/// A scalar input: one value per sample written into the case at `target`.
struct ScalarInput {
  std::string name;
  std::string target;  ///< key path in the case, e.g. "soil_zones[0].cover"
  std::string unit;    ///< unit the value is written in ("" for a plain number)
  Marginal marginal;   ///< in SI
  core::SourceLocation location;
};

/// One interface model constant drawn from the calibration's normal.
struct InterfaceParameter {
  std::string name;
  std::string key;  ///< key path inside the model file, e.g. "friction.delta_cs"
  std::string unit;
  double sd = 0.0;  ///< standard deviation of the fit (SI); 0: the model file's `fit` gives it
  double lower = 0.0, upper = 0.0;  ///< parameter bounds (SI)
  core::SourceLocation location;
};

/// The interface model of some zones, its constants drawn from N(fit, D R D) truncated to bounds.
struct InterfaceGroup {
  std::vector<int> zones;  ///< soil zones whose `axial.model` is replaced per sample
  std::vector<InterfaceParameter> parameters;
  Eigen::MatrixXd correlation;          ///< identity when not given
  bool correlation_from_model = false;  ///< `correlation: from_model`: the model file's `fit`
  core::SourceLocation location;
};

/// A random field along the line in one soil zone: the zone is split into segments, each with
/// the field's value at its centre written at `key` (zone-relative).
struct FieldInput {
  std::string name;
  int zone = 0;
  std::string key;  ///< e.g. "cover" or "axial.friction_angle"
  std::string unit;
  Marginal marginal;  ///< of the field's value at each point (SI)
  FieldCovariance covariance = FieldCovariance::exponential;
  double correlation_length = 0.0;  ///< theta (m)
  double segment_length = 0.0;      ///< length of each segment (m)
  double energy = 0.99;             ///< KL energy fraction kept
  core::SourceLocation location;
};

/// A correlation of two scalar inputs (of their normal scores, Gaussian copula).
struct InputCorrelation {
  std::string a, b;
  double value = 0.0;
};

/// Exceedance limits of the summary quantities (plain strains, tension + / compression +).
struct StudyLimits {
  std::vector<double> tensile_strain;      ///< limits on the largest tensile strain (-)
  std::vector<double> compressive_strain;  ///< limits on the largest compressive strain (> 0)
};

/// Sobol indices of the governing strain by the pick-freeze design (Saltelli et al. 2010): with
/// N = `samples` base rows and k input groups (each scalar input, each interface group, each
/// field), the study runs N (k + 2) pipelines: A, B and, per group, A with that group from B.
struct StudySensitivity {
  bool enabled = false;
  std::size_t resamples = 200;  ///< bootstrap resamples of the index intervals
};

struct Study {
  std::filesystem::path file;
  std::string text;  ///< the study's text as read
  std::string title;
  std::filesystem::path case_file;
  SamplingMethod method = SamplingMethod::latin_hypercube;
  std::uint64_t seed = 1;
  std::size_t samples = 0;
  double confidence = 0.95;  ///< level of the exceedance intervals
  std::vector<ScalarInput> inputs;
  Eigen::MatrixXd correlation;  ///< of the scalar inputs (identity when none given)
  std::vector<InterfaceGroup> interfaces;
  std::vector<FieldInput> fields;
  StudyLimits limits;
  StudySensitivity sensitivity;
};

/// Reads a study. Errors are core::InputError at the key: unknown keys, units, distributions
/// (normal/lognormal: mean, sd > 0; uniform: lower < upper; truncated_normal: mu, sigma, lower <
/// upper), correlations naming known inputs with |value| < 1 and a positive-definite matrix,
/// samples >= 1, seed >= 0.
Study read_study(const io::InputNode& root);
Study read_study_file(const std::filesystem::path& file);

/// The SI dimension of values written in `unit` (a temperature is taken as a difference).
core::Dimension dimension_of_unit(const std::string& unit);

}  // namespace aspi::uq
