// Unit tests of the calibration spec reader: units, unknown keys, bounds, the DEM test matrix.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "calibration/calibration_spec.hpp"
#include "core/errors.hpp"

namespace {

using namespace aspi;
namespace fs = std::filesystem;

const std::string kModel =
    std::string(ASPI_SOURCE_DIR) + "/models/interfaces/fujian_sand_rough.yaml";

std::string spec_text(const std::string& test_line, const std::string& param_line) {
  return "kind: calibration\nname: t_rough\nstart_model: " + kModel +
         "\n"
         "dem:\n"
         "  specimen: {length: 12 mm, width: 12 mm, height: 8 mm, d_min: 1 mm, d_max: 2 mm}\n"
         "  soil: {kn_over_r: 60 MPa, friction: 22 deg}\n"
         "  surface: {sphere_diameter: 4.5 mm, roughness: 0.3, material: {kn_over_r: 300 MPa, "
         "friction: 20 deg}}\n"
         "  loading: {velocity: 50 mm/s, displacement: 2 mm}\n"
         "  seeds: [1, 7]\n"
         "tests:\n" +
         test_line +
         "\n"
         "fit:\n"
         "  parameters:\n" +
         param_line + "\n";
}

fs::path write(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("aspi_calibration_spec_" + name + ".yaml");
  std::ofstream(p) << text;
  return p;
}

calibration::CalibrationSpec read(const std::string& name, const std::string& text) {
  return calibration::read_calibration_spec(write(name, text), "/tmp/store");
}

const std::string kTest = "  - {name: cnl_34, normal_stress: 34 kPa}";
const std::string kParam = "    - {name: k_t, start: 200 kPa/mm, min: 10 kPa/mm, max: 5000 kPa/mm}";

TEST(CalibrationSpec, ReadsUnitsSeedsAndDefaults) {
  const auto s = read("ok", spec_text(kTest + "\n  - {name: cns_50, control: cns, normal_stress: "
                                              "50 kPa, cns_stiffness: 100 kPa/mm, cycles: 2, "
                                              "amplitude: 1 mm, weight: 0.5}",
                                      kParam + "\n    - {name: delta_cs, start: 33 deg, min: "
                                               "20 deg, max: 45 deg}"));
  EXPECT_EQ(s.name, "t_rough");
  ASSERT_EQ(s.tests.size(), 2u);
  EXPECT_DOUBLE_EQ(s.tests[0].sigma_n, 34e3);
  EXPECT_FALSE(s.tests[0].cns);
  EXPECT_DOUBLE_EQ(s.tests[0].displacement, 2e-3);
  EXPECT_DOUBLE_EQ(s.tests[0].roughness, 0.3);
  EXPECT_TRUE(s.tests[1].cns);
  EXPECT_DOUBLE_EQ(s.tests[1].k_cns, 100e6);  // 100 kPa/mm = 1e8 Pa/m
  EXPECT_EQ(s.tests[1].cycles, 2);
  EXPECT_DOUBLE_EQ(s.tests[1].weight, 0.5);
  ASSERT_EQ(s.dem.seeds.size(), 2u);
  EXPECT_EQ(s.dem.seeds[1], 7u);
  EXPECT_DOUBLE_EQ(s.dem.base.soil.kn_over_r, 60e6);
  ASSERT_EQ(s.fit.parameters.size(), 2u);
  EXPECT_DOUBLE_EQ(s.fit.parameters[0].start, 200e6);
  EXPECT_NEAR(s.fit.parameters[1].hi, 45.0 * M_PI / 180.0, 1e-12);
  EXPECT_EQ(s.store, fs::path("/tmp/store"));
  const auto d = calibration::dem_spec_of(s, s.tests[1], 7);
  EXPECT_TRUE(d.cns);
  EXPECT_EQ(d.seed, 7u);
  EXPECT_DOUBLE_EQ(d.sigma_n, 50e3);
  EXPECT_DOUBLE_EQ(d.amplitude, 1e-3);
}

TEST(CalibrationSpec, BareNumberForADimensionalKeyNamesFileLineAndColumn) {
  try {
    read("bare", spec_text("  - {name: cnl_34, normal_stress: 34}", kParam));
    FAIL() << "expected an InputError";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.location().line, 11);
    EXPECT_GT(e.location().column, 0);
    EXPECT_NE(std::string(e.what()).find("normal_stress"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("aspi_calibration_spec_bare.yaml"), std::string::npos);
  }
}

TEST(CalibrationSpec, UnknownKeyWithSuggestion) {
  try {
    read("unknown", spec_text("  - {name: cnl_34, normal_stres: 34 kPa}", kParam));
    FAIL() << "expected an InputError";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("normal_stres"), std::string::npos) << e.what();
  }
}

TEST(CalibrationSpec, RejectsStartOutsideBoundsAndUnknownParameter) {
  EXPECT_THROW(read("bounds", spec_text(kTest,
                                        "    - {name: k_t, start: 1 kPa/mm, min: 10 "
                                        "kPa/mm, max: 5000 kPa/mm}")),
               core::InputError);
  EXPECT_THROW(read("name", spec_text(kTest, "    - {name: k_q, start: 1, min: 0, max: 2}")),
               core::InputError);
  EXPECT_THROW(read("unit", spec_text(kTest, "    - {name: A_d, start: 1 kPa, min: 0, max: 2}")),
               core::InputError);
}

TEST(CalibrationSpec, SuctionNeedsACapillarySlotInTheDemShear) {
  try {
    read("suction",
         spec_text("  - {name: s_100, normal_stress: 34 kPa, suction: 100 kPa}", kParam));
    FAIL() << "expected an InputError";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("capillary"), std::string::npos) << e.what();
  }
}

TEST(CalibrationSpec, DuplicateTestNamesAreAnError) {
  EXPECT_THROW(read("dup", spec_text(kTest + "\n" + kTest, kParam)), core::InputError);
}

}  // namespace
