// The study plan against its case: drawn values land at their targets, a field splits its zone.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cases/pipeline_case.hpp"
#include "cases/uq_plan.hpp"
#include "core/errors.hpp"
#include "io/input_node.hpp"

namespace aspi::cases {
namespace {

namespace fs = std::filesystem;

const char* kCase = R"(kind: pipeline
title: two zones
pipe: {diameter: 323.9 mm, wall_thickness: 9.5 mm, youngs_modulus: 207 GPa,
       poisson_ratio: 0.3, thermal_expansion: 11.7e-6 1/K, density: 7850 kg/m^3}
length: 200 m
element_size: 10 m
soil_zones:
  - from: 0 m
    cover: 1.2 m
    unit_weight: 18 kN/m^3
    friction_angle: 36 deg
    axial: {law: ala_bilinear, coating: fusion_bonded_epoxy, slip_displacement: 3 mm}
    lateral: {law: ala_bilinear}
    vertical: {law: ala_bilinear}
  - from: 100 m
    cover: 2 m
    unit_weight: 18 kN/m^3
    friction_angle: 36 deg
    axial: {law: ala_bilinear, coating: fusion_bonded_epoxy, slip_displacement: 3 mm}
    lateral: {law: ala_bilinear}
    vertical: {law: ala_bilinear}
loads:
  stages:
    - {name: heat, temperature_change: 30 K, steps: 2}
)";

const char* kStudy = R"(kind: uq_study
case: case.yaml
sampling: {method: latin_hypercube, samples: 8, seed: 5}
inputs:
  - {name: dT, target: 'loads.stages[0].temperature_change', unit: K, distribution: normal,
     mean: 30 K, sd: 5 K}
  - {name: gamma2, target: 'soil_zones[1].unit_weight', unit: kN/m^3, distribution: uniform,
     lower: 16 kN/m^3, upper: 20 kN/m^3}
fields:
  - {name: cover, zone: 0, key: cover, unit: m, distribution: lognormal, mean: 1.2 m, sd: 0.1 m,
     covariance: exponential, correlation_length: 30 m, segment_length: 25 m}
)";

class UqPlanTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("aspi_uq_plan_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    std::ofstream(dir_ / "case.yaml") << kCase;
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path study(const std::string& text) {
    std::ofstream(dir_ / "study.yaml") << text;
    return dir_ / "study.yaml";
  }
  fs::path dir_;
};

TEST_F(UqPlanTest, ValuesLandAtTheirTargetsAndTheFieldSplitsItsZone) {
  const cases::UqPlan plan(uq::read_study_file(study(kStudy)), 0);
  EXPECT_EQ(plan.samples(), 8u);
  const std::vector<std::string> columns = plan.columns();
  ASSERT_EQ(columns.size(), 2u + 4u);  // zone 0 (100 m) in 4 segments of 25 m
  EXPECT_EQ(columns[0], "dT_K");
  EXPECT_EQ(columns[1], "gamma2_kN_per_m3");
  EXPECT_EQ(columns[2], "cover_0_m");
  for (std::size_t i = 0; i < plan.samples(); ++i) {
    const std::vector<cases::SampleValue> v = plan.values(i);
    EXPECT_EQ(v.size(), columns.size());
    std::vector<fs::path> written;
    const std::string text = plan.case_text(i, v, dir_ / "work", written);
    const cases::PipelineCase c =
        cases::read_pipeline_case(io::InputNode::from_string(text, (dir_ / "case.yaml").string()));
    ASSERT_EQ(c.zones.size(), 5u);
    for (std::size_t s = 0; s < 4; ++s) {
      EXPECT_NEAR(c.zones[s].from, 25.0 * double(s), 1e-9);
      EXPECT_NEAR(c.zones[s].cover, v[2 + s].si, 1e-9 * v[2 + s].si);
    }
    EXPECT_NEAR(c.zones[4].from, 100.0, 1e-9);  // the second zone, untouched but its gamma
    EXPECT_NEAR(c.zones[4].cover, 2.0, 1e-12);
    EXPECT_NEAR(c.zones[4].unit_weight, v[1].si, 1e-9 * v[1].si);
    EXPECT_GE(v[1].si, 16e3);
    EXPECT_LE(v[1].si, 20e3);
    ASSERT_EQ(c.setup.stages.size(), 1u);
    EXPECT_NEAR(c.setup.stages[0].dT, v[0].si, 1e-9 * std::abs(v[0].si));
    // The same sample again: the same values (a function of the seed and the index).
    const std::vector<cases::SampleValue> again = plan.values(i);
    for (std::size_t k = 0; k < v.size(); ++k) EXPECT_EQ(again[k].si, v[k].si);
  }
}

TEST_F(UqPlanTest, TargetsTheCaseDoesNotHaveAreInputErrors) {
  std::string text = kStudy;
  text.replace(text.find("soil_zones[1].unit_weight"), 25, "soil_zones[2].unit_weight");
  try {
    cases::UqPlan plan(uq::read_study_file(study(text)), 0);
    FAIL() << "accepted";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.key(), "inputs[1].target") << e.what();
  }
  text = kStudy;
  text.replace(text.find("zone: 0"), 7, "zone: 3");
  EXPECT_THROW(cases::UqPlan(uq::read_study_file(study(text)), 0), core::InputError);
  text = kStudy;
  text.replace(text.find("unit: kN/m^3"), 12, "unit: m");  // 16 kN/m^3 is not a length
  EXPECT_THROW(cases::UqPlan(uq::read_study_file(study(text)), 0), core::InputError);
}

/// An interface model with aspi calibrate's `fit` block (sd and correlation of two constants).
std::string model_with_fit(bool fit) {
  std::string m =
      "kind: interface\nname: fitted\nsoil: " ASPI_SOURCE_DIR
      "/models/soils/fujian_sand_dense.yaml\n"
      "surface: {name: s, R_max: 0.38 mm, hardness_HRA: 59}\n"
      "friction: {delta_peak: 49.7 deg, delta_cs: 34 deg}\n"
      "cns_model: {k_t: 2e4 kPa/mm, k_n: 400 kPa/mm, n_e: 1, h_hat: 59.3, A_d: 0.29,\n"
      "  n_d: 20, n_b: 2.4, c_alpha: 500 1/m, A_z: 0.3, c_zeta: 2e4 1/m, de_zeta: 0.18,\n"
      "  psi_formed: 0.05, band_thickness_d50: {smooth: 34, rough: 34}}\n";
  if (fit)
    m += "fit:\n  parameters:\n"
         "    - {name: delta_cs, key: friction.delta_cs, value: 34 deg, sd: 0.25 deg}\n"
         "    - {name: k_t, key: cns_model.k_t, value: 2e4 kPa/mm, sd: none}\n"
         "    - {name: h_hat, key: cns_model.h_hat, value: 59.3, sd: 2.3}\n"
         "  correlation: [[1, 0, -0.6], [0, 1, 0], [-0.6, 0, 1]]\n";
  return m;
}

const char* kInterfaceStudy = R"(kind: uq_study
case: case.yaml
sampling: {method: monte_carlo, samples: 8, seed: 5}
interface_parameters:
  - zones: [0]
    parameters:
      - {name: delta_cs, key: friction.delta_cs, unit: deg, SD_DELTA lower: 30 deg, upper: 37 deg}
      - {name: h_hat, key: cns_model.h_hat, SD_H lower: 1, upper: 200}
    CORRELATION
)";

TEST_F(UqPlanTest, InterfaceStatisticsComeFromTheModelsFitBlock) {
  std::string c = kCase;
  const std::string axial =
      "axial: {law: ala_bilinear, coating: fusion_bonded_epoxy, slip_displacement: 3 mm}";
  c.replace(c.find(axial), axial.size(), "axial: {law: interface, model: model.yaml}");
  std::ofstream(dir_ / "case.yaml") << c;
  std::ofstream(dir_ / "model.yaml") << model_with_fit(true);
  auto text = [](const std::string& sd_delta, const std::string& sd_h, const std::string& r) {
    std::string t = kInterfaceStudy;
    t.replace(t.find("SD_DELTA "), 9, sd_delta);
    t.replace(t.find("SD_H "), 5, sd_h);
    t.replace(t.find("CORRELATION"), 11, r);
    return t;
  };
  // From the model: the sd of each key's entry and the submatrix of the two constants.
  const UqPlan from_model(uq::read_study_file(study(text("", "", "correlation: from_model"))), 0);
  const UqPlan given(uq::read_study_file(study(text("sd: 0.25 deg, ", "sd: 2.3, ",
                                                    "correlation: [[1, -0.6], [-0.6, 1]]"))),
                     0);
  const UqPlan independent(uq::read_study_file(study(text("", "", ""))), 0);
  bool differs = false;
  for (std::size_t i = 0; i < 8; ++i) {
    const std::vector<SampleValue> a = from_model.values(i), b = given.values(i),
                                   u = independent.values(i);
    ASSERT_EQ(a.size(), 2u);
    for (std::size_t k = 0; k < a.size(); ++k) EXPECT_EQ(a[k].si, b[k].si) << i << " " << k;
    differs = differs || u[1].si != a[1].si;  // the correlation changes h_hat's draws
  }
  EXPECT_TRUE(differs);
  // A model without the block: the study must give the sd.
  std::ofstream(dir_ / "model.yaml") << model_with_fit(false);
  try {
    UqPlan plan(uq::read_study_file(study(text("", "sd: 2.3, ", ""))), 0);
    FAIL() << "accepted";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.key(), "interface_parameters[0].parameters[0].sd") << e.what();
    EXPECT_NE(std::string(e.what()).find("no `fit` block"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace aspi::cases
