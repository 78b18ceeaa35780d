// Unit tests of the interface direct shear: wet (Laplace-Young bridges at a given suction with
// refinement zones give a pendular degree of saturation and a tensile capillary stress) and the
// surface grid (square by default, ridges across the shear direction with across_spacing).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "dem/case_run.hpp"
#include "dem/direct_shear.hpp"
#include "support/scratch_dir.hpp"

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
  const fs::path dir = test_support::empty_scratch_dir("dem_shear_wet");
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

TEST(DirectShearSurface, AcrossSpacingMakesRidgesDefaultIsSquare) {
  std::ifstream in(std::string(ASPI_SOURCE_DIR) + "/dem_reference/cases/shear_rough_reduced.yaml");
  const std::string text(std::istreambuf_iterator<char>(in), {});
  const fs::path dir = test_support::scratch_dir("dem_shear_surface");
  std::ofstream(dir / "square.yaml") << text;
  std::string ridged = text;
  const auto at = ridged.find("  roughness: 0.3\n");
  ASSERT_NE(at, std::string::npos);
  ridged.insert(at + 17, "  across_spacing: 1.07 mm\n");
  std::ofstream(dir / "ridges.yaml") << ridged;
  const CaseSpec square = read_case((dir / "square.yaml").string());
  const CaseSpec ridges = read_case((dir / "ridges.yaml").string());
  EXPECT_EQ(square.shear.across_spacing, 0.0);
  EXPECT_DOUBLE_EQ(ridges.shear.across_spacing, 1.07e-3);
  const DirectShear a(square.shear);
  const DirectShear b(ridges.shear);
  // Along x both have the spacing of R_n; across, the square grid repeats it, the ridged one
  // has the whole number of 1.07 mm rows nearest the 12 mm width (11 rows of 1.0909 mm).
  EXPECT_DOUBLE_EQ(a.spacing(), b.spacing());
  EXPECT_DOUBLE_EQ(a.spacing_across(), a.spacing());
  EXPECT_NEAR(b.spacing_across(), 12e-3 / 11, 1e-15);
  EXPECT_NEAR(b.roughness(), a.roughness(), 1e-15);
  const std::size_t members_a = a.sim().clumps.members.size();
  const std::size_t members_b = b.sim().clumps.members.size();
  EXPECT_EQ(members_b * std::lround(12e-3 / a.spacing()), members_a * 11);
  std::string bad = ridged;
  bad.replace(bad.find("1.07 mm"), 7, "5 mm");
  std::ofstream(dir / "bad.yaml") << bad;
  EXPECT_EQ(run_case((dir / "bad.yaml").string(), (dir / "bad_out").string(), false), 2)
      << "across_spacing not below the sphere diameter";
}

TEST(DirectShearRigidBox, FiveFrictionlessWallsAndALongerClump) {
  // The thesis' calibration box (Chapter 7): rigid side walls instead of periodic sides.
  std::ifstream in(std::string(ASPI_SOURCE_DIR) + "/dem_reference/cases/shear_rough_reduced.yaml");
  const std::string text(std::istreambuf_iterator<char>(in), {});
  const fs::path dir = test_support::empty_scratch_dir("dem_shear_rigid");
  std::string rigid = text;
  const auto at = rigid.find("  porosity: 0.40\n");
  ASSERT_NE(at, std::string::npos);
  rigid.insert(at, "  boundary: rigid\n");
  std::ofstream(dir / "periodic.yaml") << text;
  std::ofstream(dir / "rigid.yaml") << rigid;
  const CaseSpec cp = read_case((dir / "periodic.yaml").string());
  const CaseSpec cr = read_case((dir / "rigid.yaml").string());
  EXPECT_FALSE(cp.shear.rigid_walls);
  ASSERT_TRUE(cr.shear.rigid_walls);
  const DirectShear p(cp.shear);
  const DirectShear r(cr.shear);
  EXPECT_TRUE(p.sim().domain.periodic[0] && p.sim().domain.periodic[1]);
  EXPECT_FALSE(r.sim().domain.periodic[0] || r.sim().domain.periodic[1]);
  ASSERT_EQ(p.sim().walls.size(), 2u);
  ASSERT_EQ(r.sim().walls.size(), 6u);
  for (std::size_t w = 2; w < 6; ++w) {
    const Wall& wall = r.sim().walls[w];
    EXPECT_EQ(r.sim().materials[wall.material].friction_angle, 0.0) << wall.name;
    EXPECT_FALSE(wall.acts_on_members) << wall.name;
  }
  // Bottom plane frictionless, top 90 degrees, as in the periodic box.
  EXPECT_EQ(r.sim().materials[r.sim().walls[0].material].friction_angle, 0.0);
  EXPECT_DOUBLE_EQ(r.sim().materials[r.sim().walls[1].material].friction_angle, M_PI / 2);
  // Same spacing and R_n; the clump reaches beyond both side walls by the 2 mm travel plus a
  // sphere diameter (whole spacings), so the specimen always sees the same surface.
  EXPECT_DOUBLE_EQ(r.spacing(), p.spacing());
  EXPECT_DOUBLE_EQ(r.roughness(), p.roughness());
  const double dl = r.spacing();
  const int n_ext = static_cast<int>(std::ceil((2e-3 + 4.5e-3) / dl));
  const long nx = std::lround(12e-3 / dl);
  EXPECT_EQ(r.sim().clumps.members.size(), p.sim().clumps.members.size() * (nx + 2 * n_ext) / nx);
  double x_lo = 1.0, x_hi = -1.0;
  for (int a : r.sim().clumps.members) {
    x_lo = std::min(x_lo, r.sim().particles.x[a].x);
    x_hi = std::max(x_hi, r.sim().particles.x[a].x);
  }
  EXPECT_LT(x_lo, -(2e-3 + 4.5e-3) + dl);
  EXPECT_GT(x_hi, 12e-3 + 2e-3 + 4.5e-3 - dl);
  // The soil sees the same free volume (the clump's share under the box) and stress area; the
  // clumps' voxel unions are not periodic, so each line's two end spheres lack the overlap of a
  // neighbour: a fixed excess that the longer rigid clump spreads thinner (0.7 % of this box).
  EXPECT_NEAR(r.free_volume(), p.free_volume(), 0.01 * p.free_volume());
  EXPECT_GT(r.free_volume(), p.free_volume());
  EXPECT_DOUBLE_EQ(r.area(), p.area());
  EXPECT_DOUBLE_EQ(r.sim().walls[1].area, p.area());

  // A short shear: the specimen resists the surface under the servoed normal stress.
  std::string short_rigid = rigid;
  short_rigid.replace(short_rigid.find("displacement: 2 mm"), 18, "displacement: 0.3 mm");
  std::ofstream(dir / "short.yaml") << short_rigid;
  ASSERT_EQ(run_case((dir / "short.yaml").string(), (dir / "out").string(), false), 0);
  std::ifstream h(dir / "out" / "history.csv");
  std::string line, last;
  std::getline(h, line);
  while (std::getline(h, line)) last = line;
  std::vector<double> row;
  std::stringstream ss(last);
  std::string cell;
  while (std::getline(ss, cell, ',')) row.push_back(std::stod(cell));
  ASSERT_GE(row.size(), 5u);
  EXPECT_GT(row[3], 0.0) << "shear stress resists the surface's motion";
  EXPECT_NEAR(row[4], 50.0, 10.0) << "the servo keeps the normal stress";
  std::string bad = rigid;
  bad.replace(bad.find("boundary: rigid"), 15, "boundary: walls");
  std::ofstream(dir / "bad.yaml") << bad;
  EXPECT_EQ(run_case((dir / "bad.yaml").string(), (dir / "bad_out").string(), false), 2);
}

}  // namespace
}  // namespace aspi::dem
