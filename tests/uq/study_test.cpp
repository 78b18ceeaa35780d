// The study reader: a full study, and each kind of bad input as an error at its key.
#include <gtest/gtest.h>

#include <string>

#include "core/errors.hpp"
#include "uq/study.hpp"

namespace aspi::uq {
namespace {

const std::string kStudy = R"(kind: uq_study
title: test
case: case.yaml
sampling: {method: latin_hypercube, samples: 50, seed: 4}
inputs:
  - {name: cover, target: 'soil_zones[0].cover', unit: m, distribution: normal, mean: 1.2 m, sd: 0.1 m}
  - {name: phi, target: 'soil_zones[0].friction_angle', unit: deg, distribution: truncated_normal,
     mu: 36 deg, sigma: 2 deg, lower: 30 deg, upper: 42 deg}
correlations:
  - {between: [cover, phi], value: -0.3}
interface_parameters:
  - zones: [0]
    parameters:
      - {name: delta_cs, key: friction.delta_cs, unit: deg, sd: 0.3 deg, lower: 30 deg, upper: 40 deg}
      - {name: h_hat, key: cns_model.h_hat, sd: 2, lower: 1}
    correlation: [[1, 0.2], [0.2, 1]]
fields:
  - {name: gamma, zone: 0, key: unit_weight, unit: kN/m^3, distribution: lognormal, mean: 18 kN/m^3,
     sd: 1 kN/m^3, covariance: exponential, correlation_length: 40 m, segment_length: 10 m}
limits: {tensile_strain: [0.02, 0.025], compressive_strain: [0.005]}
)";

Study read(const std::string& text) {
  return read_study(io::InputNode::from_string(text, "/tmp/study.yaml"));
}

std::string error_of(const std::string& text) {
  try {
    read(text);
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

std::string with(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(Study, ReadsEveryPart) {
  const Study s = read(kStudy);
  EXPECT_EQ(s.samples, 50u);
  EXPECT_EQ(s.method, SamplingMethod::latin_hypercube);
  ASSERT_EQ(s.inputs.size(), 2u);
  EXPECT_DOUBLE_EQ(s.inputs[0].marginal.mean(), 1.2);
  EXPECT_NEAR(s.inputs[1].marginal.from_standard_normal(0.0), 36.0 * M_PI / 180, 1e-12);
  EXPECT_DOUBLE_EQ(s.correlation(0, 1), -0.3);
  ASSERT_EQ(s.interfaces.size(), 1u);
  EXPECT_NEAR(s.interfaces[0].parameters[0].sd, 0.3 * M_PI / 180, 1e-15);
  EXPECT_TRUE(std::isinf(s.interfaces[0].parameters[1].upper));
  ASSERT_EQ(s.fields.size(), 1u);
  EXPECT_DOUBLE_EQ(s.fields[0].correlation_length, 40.0);
  EXPECT_NEAR(s.fields[0].marginal.mean(), 18e3, 1e-9);
  EXPECT_EQ(s.limits.tensile_strain.size(), 2u);
  EXPECT_EQ(s.case_file, std::filesystem::path("/tmp/case.yaml"));
}

TEST(Study, BadInputIsAnErrorAtItsKey) {
  EXPECT_NE(error_of(with(kStudy, "mean: 1.2 m", "mean: 1.2")).find("inputs[0].mean"),
            std::string::npos);
  EXPECT_NE(error_of(with(kStudy, "distribution: normal", "distribution: gamma")).find("normal"),
            std::string::npos);
  EXPECT_NE(error_of(with(kStudy, "value: -0.3", "value: 1.3")).find("correlations[0].value"),
            std::string::npos);
  EXPECT_NE(
      error_of(with(kStudy, "[[1, 0.2], [0.2, 1]]", "[[1, 0.2], [0.3, 1]]")).find("not symmetric"),
      std::string::npos);
  EXPECT_NE(error_of(with(kStudy, "samples: 50", "samples: 0")).find("samples"), std::string::npos);
  // Counts are bounded before anything is drawn (a hostile 2e9 samples would fill the memory).
  EXPECT_NE(error_of(with(kStudy, "samples: 50", "samples: 2000000000"))
                .find("sampling.samples': must be an integer in [1, 1000000]; got 2000000000"),
            std::string::npos);
  EXPECT_NE(error_of(with(kStudy, "seed: 4", "seed: -1")).find("sampling.seed"), std::string::npos);
  EXPECT_NE(error_of(with(kStudy, "latin_hypercube", "monte_carlo") +
                     "sensitivity: {resamples: 1000000000}\n")
                .find("sensitivity.resamples': must be an integer in [10, 100000]"),
            std::string::npos);
  EXPECT_NE(error_of(with(kStudy, "sd: 0.1 m", "sd: 0 m")).find("inputs[0].sd"), std::string::npos);
  EXPECT_NE(error_of(with(kStudy, "segment_length", "segment_lenght")).find("did you mean"),
            std::string::npos);
  EXPECT_NE(error_of(with(kStudy, "between: [cover, phi]", "between: [cover, psi]")).find("psi"),
            std::string::npos);
  // The pick-freeze design needs two independent Monte Carlo matrices.
  EXPECT_NE(error_of(kStudy + "sensitivity: {resamples: 50}\n").find("sampling.method"),
            std::string::npos);
  EXPECT_TRUE(read(with(kStudy, "latin_hypercube", "monte_carlo") + "sensitivity: {}\n")
                  .sensitivity.enabled);
}

}  // namespace
}  // namespace aspi::uq
