// Unit test of the wet interface direct shear: Laplace-Young bridges at a given suction with
// refinement zones give a pendular degree of saturation and a tensile capillary stress.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "dem/case_run.hpp"

namespace aspi::dem {
namespace {

namespace fs = std::filesystem;

TEST(DirectShearWet, SaturationAndCapillaryStressInHistory) {
  std::ifstream in(std::string(ASPI_SOURCE_DIR) + "/dem_reference/cases/shear_rough_reduced.yaml");
  std::string text(std::istreambuf_iterator<char>(in), {});
  const auto at = text.find("displacement: 2 mm");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 18, "displacement: 0.3 mm");
  const auto sp = text.find("  porosity: 0.40");
  ASSERT_NE(sp, std::string::npos);
  text.replace(sp, 16,
               "  porosity: 0.40\n  zones:\n    - {from: 0 mm, to: 4 mm, f_s: 1}\n"
               "    - {from: 4 mm, to: 8 mm, f_s: 1.2}");
  text += "capillary:\n  model: laplace_young\n  suction: 2 kPa\n";
  const fs::path dir = fs::temp_directory_path() / "aspi_dem_shear_wet";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "wet.yaml") << text;
  ASSERT_EQ(run_case((dir / "wet.yaml").string(), (dir / "out").string(), false), 0);
  std::ifstream h(dir / "out" / "history.csv");
  std::string header;
  std::getline(h, header);
  EXPECT_NE(header.find("degree_of_saturation"), std::string::npos);
  std::string line, last;
  while (std::getline(h, line)) last = line;
  std::vector<double> row;
  std::stringstream ss(last);
  std::string cell;
  while (std::getline(ss, cell, ',')) row.push_back(std::stod(cell));
  ASSERT_EQ(row.size(), 11u);
  EXPECT_GT(row[10], 1e-3) << "bridges hold liquid";
  EXPECT_LT(row[10], 0.15) << "pendular regime";
  EXPECT_GT(row[9], 0.0) << "capillary stress is tensile (+)";
}

}  // namespace
}  // namespace aspi::dem
