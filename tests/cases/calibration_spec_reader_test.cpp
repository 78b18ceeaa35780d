// Unit tests of the calibration spec reader: units, unknown keys, bounds, the DEM test matrix.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "cases/calibration_spec_reader.hpp"
#include "core/errors.hpp"
#include "dem/material.hpp"
#include "support/scratch_dir.hpp"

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
  const fs::path p =
      test_support::scratch_dir("calibration_spec") / ("aspi_calibration_spec_" + name + ".yaml");
  std::ofstream(p) << text;
  return p;
}

calibration::CalibrationSpec read(const std::string& name, const std::string& text) {
  return cases::read_calibration_spec(write(name, text), "/tmp/store");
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
  EXPECT_EQ(d.across_spacing, 0.0);  // square grid unless given
}

TEST(CalibrationSpec, SurfaceRowsAcrossTheShearDirectionReachTheDemTests) {
  std::string text = spec_text(kTest, kParam);
  const std::string key = "roughness: 0.3,";
  text.replace(text.find(key), key.size(), key + " across_spacing: 1.07 mm,");
  const auto s = read("across", text);
  EXPECT_DOUBLE_EQ(s.dem.base.across_spacing, 1.07e-3);
  EXPECT_DOUBLE_EQ(calibration::dem_spec_of(s, s.tests[0], 1).across_spacing, 1.07e-3);
  text.replace(text.find("1.07 mm"), 7, "1.07");  // a bare number is not a length
  EXPECT_THROW(read("across_bare", text), core::InputError);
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

// A test with suction runs the DEM with suction-controlled Laplace-Young bridges and the
// prototype's surface tension times f_s (docs/theory.md section 8 scaling law); a dry test keeps
// the base materials and no capillary slot, so its content hash is the one stored before suction.
TEST(CalibrationSpec, SuctionGivesLaplaceYoungBridgesWithScaledSurfaceTension) {
  std::string text = spec_text(kTest +
                                   "\n  - {name: s_100, normal_stress: 34 kPa, suction: 100 kPa}"
                                   "\n  - {name: s_500, normal_stress: 34 kPa, suction: 0.5 MPa}",
                               "    - {name: kappa_int, start: 1, min: 0.1, max: 3}");
  text.replace(text.find("  seeds:"), 0,
               "  length_scale: 4\n  capillary: {surface_tension: 0.072 N/m, contact_angle: "
               "10 deg}\n");
  text += "  retention: dem\n";
  const auto s = read("suction", text);
  EXPECT_DOUBLE_EQ(s.tests[1].suction, 100e3);
  EXPECT_DOUBLE_EQ(s.dem.capillary.f_s, 4.0);  // defaults to length_scale
  EXPECT_EQ(s.fit.retention, "dem");
  const auto wet = calibration::dem_spec_of(s, s.tests[1], 1);
  EXPECT_EQ(wet.capillary, "laplace_young");
  EXPECT_DOUBLE_EQ(wet.suction, 100e3);
  EXPECT_NEAR(wet.contact_angle, 10.0 * M_PI / 180.0, 1e-12);
  EXPECT_DOUBLE_EQ(wet.soil.surface_tension, 0.072 * 4.0);
  EXPECT_DOUBLE_EQ(wet.surface.surface_tension, 0.072 * 4.0);
  const auto dry = calibration::dem_spec_of(s, s.tests[0], 1);
  EXPECT_EQ(dry.capillary, "none");
  EXPECT_DOUBLE_EQ(dry.soil.surface_tension, dem::Material{}.surface_tension);
  EXPECT_DOUBLE_EQ(dry.surface.surface_tension, dem::Material{}.surface_tension);
}

TEST(CalibrationSpec, CapillaryScaleGivenApartFromTheLengthScale) {
  std::string text = spec_text(
                         "  - {name: s_100, normal_stress: 34 kPa, suction: 100 kPa}\n"
                         "  - {name: s_200, normal_stress: 34 kPa, suction: 200 kPa}",
                         "    - {name: de_Gamma_s, start: 0.1, min: 0, max: 1}") +
                     "  retention: dem\n";
  text.replace(text.find("  seeds:"), 0, "  capillary: {model: laplace_young, f_s: 100}\n");
  const auto s = read("capillary_fs", text);
  EXPECT_DOUBLE_EQ(s.dem.length_scale, 1.0);
  EXPECT_DOUBLE_EQ(calibration::dem_spec_of(s, s.tests[0], 1).soil.surface_tension, 7.3);
}

TEST(CalibrationSpec, SuctionErrorsNameTheKey) {
  auto message = [&](const std::string& name, const std::string& text) {
    try {
      read(name, text);
    } catch (const core::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  // Negative suction.
  std::string m =
      message("neg", spec_text("  - {name: s, normal_stress: 34 kPa, suction: -1 kPa}", kParam));
  EXPECT_NE(m.find("suction"), std::string::npos) << m;
  // The start model has no retention curve: S_r would be 1 at every suction.
  m = message("noswrc",
              spec_text("  - {name: s, normal_stress: 34 kPa, suction: 100 kPa}", kParam));
  EXPECT_NE(m.find("suction"), std::string::npos) << m;
  EXPECT_NE(m.find("retention"), std::string::npos) << m;
  // retention: dem needs two suction levels.
  m = message("onelevel",
              spec_text("  - {name: s, normal_stress: 34 kPa, suction: 100 kPa}", kParam) +
                  "  retention: dem\n");
  EXPECT_NE(m.find("retention"), std::string::npos) << m;
  // The surface tension is the capillary section's, not a material's.
  std::string text = spec_text(kTest, kParam);
  text.replace(text.find("friction: 22 deg}"), 0, "surface_tension: 7.3 N/m, ");
  m = message("material_gamma", text);
  EXPECT_NE(m.find("surface_tension"), std::string::npos) << m;
  // An unknown capillary model.
  text = spec_text(kTest, kParam);
  text.replace(text.find("  seeds:"), 0, "  capillary: {model: willett}\n");
  m = message("willett", text);
  EXPECT_NE(m.find("model"), std::string::npos) << m;
}

TEST(CalibrationSpec, DuplicateTestNamesAreAnError) {
  EXPECT_THROW(read("dup", spec_text(kTest + "\n" + kTest, kParam)), core::InputError);
}

// Pull-out targets take their value from the case's `measured:` block and name the key when the
// case cannot give the quantity.
TEST(CalibrationSpec, PulloutTargetsReadTheirCasesMeasuredValue) {
  const std::string thesis = std::string(ASPI_SOURCE_DIR) + "/cases/thesis/";
  auto with_targets = [&](const std::string& lines) {
    return spec_text(kTest, kParam) + "  pullout_targets:\n" + lines;
  };
  const auto s = read(
      "pullout_ok", with_targets("    - {case: " + thesis +
                                 "pullout_rough_34.yaml, quantity: peak_resistance, weight: 20}\n"
                                 "    - {case: " +
                                 thesis + "cyclic_R-34-A20.yaml, quantity: degradation_factor}\n"));
  ASSERT_EQ(s.fit.pullout_targets.size(), 2u);
  EXPECT_DOUBLE_EQ(s.fit.pullout_targets[0].value, 9.49e3);
  EXPECT_DOUBLE_EQ(s.fit.pullout_targets[0].weight, 20.0);
  EXPECT_DOUBLE_EQ(s.fit.pullout_targets[1].value, 0.32);
  EXPECT_DOUBLE_EQ(s.fit.pullout_targets[1].weight, 1.0);
  auto message = [&](const std::string& name, const std::string& line) {
    try {
      read(name, with_targets(line));
    } catch (const core::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  // The monotonic case measured no degradation factor.
  std::string m = message("pullout_nomeasured", "    - {case: " + thesis +
                                                    "pullout_rough_34.yaml, quantity: "
                                                    "degradation_factor}\n");
  EXPECT_NE(m.find("quantity"), std::string::npos) << m;
  EXPECT_NE(m.find("measured.degradation_factor"), std::string::npos) << m;
  // An unknown quantity lists the known ones.
  m = message("pullout_unknown",
              "    - {case: " + thesis + "pullout_rough_34.yaml, quantity: peak}\n");
  EXPECT_NE(m.find("peak_resistance"), std::string::npos) << m;
}

}  // namespace
