// Unit tests of aspi-dem case files: bad input exits 2 naming the file, line and key.
#include "dem/case_run.hpp"
#include "support/scratch_dir.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <tuple>

namespace aspi::dem {
namespace {

namespace fs = std::filesystem;

std::string reduced_case() {
  std::ifstream f(std::string(ASPI_SOURCE_DIR) + "/dem_reference/cases/shear_rough_reduced.yaml");
  return std::string(std::istreambuf_iterator<char>(f), {});
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

fs::path write_case(const std::string& name, const std::string& text) {
  const fs::path p = test_support::scratch_dir("dem_case") / name;
  std::ofstream(p) << text;
  return p;
}

TEST(CaseFile, ReducedCaseReads) {
  const CaseSpec c = read_case(write_case("ok.yaml", reduced_case()).string());
  EXPECT_EQ(c.kind, "direct_shear");
  EXPECT_DOUBLE_EQ(c.shear.sigma_n, 50e3);
  EXPECT_DOUBLE_EQ(c.shear.sphere_diameter, 4.5e-3);
  EXPECT_NEAR(c.shear.soil.friction_angle, 22.0 * M_PI / 180.0, 1e-15);
}

TEST(CaseFile, TakesTheUnitSpellingsOfAspiCases) {
  // The same unit parser as aspi's cases (core::parse_quantity): "34 kN/m^2" is 34 kPa.
  const CaseSpec kpa = read_case(write_case(
      "kpa.yaml", replace(reduced_case(), "normal_stress: 50 kPa", "normal_stress: 34 kPa")));
  const CaseSpec kn = read_case(write_case(
      "kn.yaml", replace(reduced_case(), "normal_stress: 50 kPa", "normal_stress: 34 kN/m^2")));
  EXPECT_EQ(kn.shear.sigma_n, 34e3);
  EXPECT_EQ(kn.shear.sigma_n, kpa.shear.sigma_n);
  const CaseSpec stiff =
      read_case(write_case("cns.yaml", replace(reduced_case(), "control: cnl",
                                               "control: cns\n  cns_stiffness: 100 kN/m^2/mm")));
  EXPECT_DOUBLE_EQ(stiff.shear.k_cns, 100e6);  // [Pa/m]
  // A unit of another dimension is still refused at its key.
  const fs::path p = write_case(
      "len.yaml", replace(reduced_case(), "normal_stress: 50 kPa", "normal_stress: 34 kN/m"));
  try {
    read_case(p.string());
    ADD_FAILURE() << "a force per length accepted as a stress";
  } catch (const CaseError& e) {
    EXPECT_NE(std::string(e.what()).find(p.string() + ":"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("loading.normal_stress"), std::string::npos) << e.what();
  }
}

TEST(CaseFile, BareNumberNamesFileLineAndKey) {
  const fs::path p = write_case(
      "bare.yaml", replace(reduced_case(), "normal_stress: 50 kPa", "normal_stress: 50"));
  try {
    read_case(p.string());
    FAIL() << "bare number accepted";
  } catch (const CaseError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(p.string() + ":"), std::string::npos) << m;
    EXPECT_NE(m.find("loading.normal_stress"), std::string::npos) << m;
    EXPECT_NE(m.find("stress"), std::string::npos) << m;
  }
}

TEST(CaseFile, UnknownKeySuggestsTheClosest) {
  const fs::path p =
      write_case("typo.yaml", replace(reduced_case(), "velocity: 50", "velocty: 50"));
  try {
    read_case(p.string());
    FAIL() << "unknown key accepted";
  } catch (const CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'velocity'"), std::string::npos) << e.what();
  }
}

TEST(CaseFile, RunExitsTwoOnBadInputAndWritesNothing) {
  const fs::path out = test_support::scratch_dir("dem_case") / "bad_out";
  fs::remove_all(out);
  const fs::path p = write_case(
      "badkind.yaml", replace(reduced_case(), "kind: direct_shear", "kind: triaxial_shear"));
  EXPECT_EQ(run_case(p.string(), out.string(), false), 2);
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  const fs::path q =
      write_case("badphys.yaml", replace(reduced_case(), "roughness: 0.3", "roughness: 5.0"));
  EXPECT_EQ(run_case(q.string(), out.string(), false), 2);
  EXPECT_EQ(run_case(write_case("ok2.yaml", reduced_case()).string(), out.string(), true), 2)
      << "--resume without a checkpoint is bad input";
}

TEST(CaseFile, GradationZonesAndCapillaryRead) {
  std::string text =
      replace(reduced_case(), "  porosity: 0.40",
              "  porosity: 0.40\n"
              "  gradation: [[1 mm, 0], [1.5 mm, 0.3], [2 mm, 1]]\n"
              "  zones:\n"
              "    - {from: 0 mm, to: 4 mm, f_s: 1}\n"
              "    - {from: 4 mm, to: 8 mm, f_s: 1.5, scale_surface_tension: false}");
  text += "capillary:\n  model: laplace_young\n  suction: 20 kPa\n  contact_angle: 5 deg\n";
  const CaseSpec c = read_case(write_case("wet.yaml", text).string());
  ASSERT_EQ(c.shear.gradation.diameters.size(), 3u);
  EXPECT_DOUBLE_EQ(c.shear.gradation.diameters[1], 1.5e-3);
  EXPECT_DOUBLE_EQ(c.shear.gradation.passing[1], 0.3);
  ASSERT_EQ(c.shear.zones.size(), 2u);
  EXPECT_DOUBLE_EQ(c.shear.zones[1].z_lo, 4e-3);
  EXPECT_DOUBLE_EQ(c.shear.zones[1].f_s, 1.5);
  EXPECT_FALSE(c.shear.zones[1].scale_surface_tension);
  EXPECT_EQ(c.shear.capillary, "laplace_young");
  EXPECT_DOUBLE_EQ(c.shear.suction, 20e3);
  EXPECT_NEAR(c.shear.contact_angle, 5.0 * M_PI / 180.0, 1e-15);
}

TEST(CaseFile, BadGradationAndZoneNameTheKey) {
  const std::string bad_grad = replace(reduced_case(), "  porosity: 0.40",
                                       "  porosity: 0.40\n  gradation: [[1 mm, 0], [2 mm, 0.8]]");
  const std::string bad_zone =
      replace(reduced_case(), "  porosity: 0.40",
              "  porosity: 0.40\n  zones:\n    - {from: 0 mm, to: 9 mm, f_s: 2}");
  const std::string bad_suction =
      reduced_case() + "capillary:\n  model: laplace_young\n  suction: 20\n";
  for (const auto& [name, text, key] :
       {std::tuple<std::string, std::string, std::string>{"g.yaml", bad_grad, "specimen.gradation"},
        {"z.yaml", bad_zone, "specimen.zones[0]"},
        {"s.yaml", bad_suction, "capillary.suction"}}) {
    const fs::path p = write_case(name, text);
    try {
      read_case(p.string());
      ADD_FAILURE() << name << " accepted";
    } catch (const CaseError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(p.string() + ":"), std::string::npos) << m;
      EXPECT_NE(m.find(key), std::string::npos) << m;
    }
  }
}

/// The CaseError message of reading `path` (fails the test when there is none).
std::string case_error(const std::string& path, std::uintmax_t limit = kDefaultInputSizeLimit) {
  try {
    read_case(path, limit);
  } catch (const CaseError& e) {
    return e.what();
  }
  ADD_FAILURE() << path << " accepted";
  return "";
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(CaseFile, DuplicateKeysAreRefusedWithBothLines) {
  const fs::path p = write_case("dup.yaml", replace(reduced_case(), "  velocity: 50 mm/s",
                                                    "  velocity: 50 mm/s\n  velocity: 5 mm/s"));
  const std::string m = case_error(p.string());
  EXPECT_TRUE(has(m, p.string() + ":31:3: velocity: duplicate key (first given at line 30)")) << m;
}

TEST(CaseFile, WhatIsNoRegularFileOrTooLargeIsRefusedBeforeReading) {
  EXPECT_TRUE(has(case_error("/dev/zero"), "character device")) << case_error("/dev/zero");
  const fs::path dir = test_support::scratch_dir("dem_case");
  EXPECT_TRUE(has(case_error(dir.string()), "a directory"));
  const fs::path fifo = dir / "case.fifo";
  fs::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_TRUE(has(case_error(fifo.string()), "FIFO"));
  fs::remove(fifo);
  const std::string m = case_error(write_case("ok3.yaml", reduced_case()).string(), 100);
  EXPECT_TRUE(has(m, "input size limit")) << m;
  EXPECT_TRUE(has(m, "--max-input-mb")) << m;
}

TEST(CaseFile, AnAliasBombIsRefused) {
  std::string text = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int k = 1; k <= 10; ++k) {
    const std::string p = "*a" + std::to_string(k - 1);
    text += "a" + std::to_string(k) + ": &a" + std::to_string(k) + " [" + p;
    for (int j = 1; j < 10; ++j) text += ", " + p;
    text += "]\n";
  }
  EXPECT_TRUE(has(case_error(write_case("bomb.yaml", text).string()), "aliases"));
}

TEST(CaseFile, ASpecimenOfTooManyParticlesOrStepsIsRefusedAtItsKey) {
  // Grains of 0.01 to 0.02 mm in the 12 x 12 x 8 mm box: about 4e8 particles.
  const fs::path p =
      write_case("fine.yaml", replace(replace(reduced_case(), "d_min: 1 mm", "d_min: 0.01 mm"),
                                      "d_max: 2 mm", "d_max: 0.02 mm"));
  const std::string m = case_error(p.string());
  EXPECT_TRUE(has(m, p.string() + ":9:10: specimen.d_min")) << m;
  EXPECT_TRUE(has(m, "particles; at most 2e+06")) << m;
  // d_min 0.001 mm: few particles (uniform by number up to 2 mm), but a time step a thousand
  // times shorter: about 3e7 steps for the 2 mm of shear.
  const fs::path q =
      write_case("steps.yaml", replace(reduced_case(), "d_min: 1 mm", "d_min: 0.001 mm"));
  const std::string n = case_error(q.string());
  EXPECT_TRUE(has(n, q.string() + ":9:10: specimen.d_min")) << n;
  EXPECT_TRUE(has(n, "time steps of 1.36e-09 s")) << n;
  EXPECT_TRUE(has(n, "at most 1e+07")) << n;
  // The stored reduced case holds a few thousand: far inside.
  EXPECT_NO_THROW(read_case(write_case("ok4.yaml", reduced_case()).string()));
  const fs::path tri =
      write_case("tri.yaml",
                 "kind: triaxial\nspecimen: {side: 1 m, d_min: 1 mm, d_max: 2 mm}\n"
                 "loading: {confining_stress: 100 kPa}\n");
  EXPECT_TRUE(has(case_error(tri.string()), "specimen: the specimen would hold about"));
  // Every stored case is far inside both limits.
  for (const auto& e :
       fs::directory_iterator(std::string(ASPI_SOURCE_DIR) + "/dem_reference/cases"))
    if (e.path().extension() == ".yaml") EXPECT_NO_THROW(read_case(e.path().string())) << e.path();
}

TEST(CaseFile, EmptyOrUnwritableOutIsBadInput) {
  const fs::path p = write_case("ok5.yaml", reduced_case());
  EXPECT_EQ(run_case(p.string(), "", false), 2);
  EXPECT_EQ(run_case(p.string(), p.string(), false), 2) << "a file as --out";
}

}  // namespace
}  // namespace aspi::dem
