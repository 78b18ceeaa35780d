// Unit tests of aspi-dem case files: bad input exits 2 naming the file, line and key.
#include "dem/case_run.hpp"

#include <gtest/gtest.h>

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
  const fs::path dir = fs::temp_directory_path() / "aspi_dem_case_test";
  fs::create_directories(dir);
  const fs::path p = dir / name;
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
  const fs::path out = fs::temp_directory_path() / "aspi_dem_case_test" / "bad_out";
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

}  // namespace
}  // namespace aspi::dem
