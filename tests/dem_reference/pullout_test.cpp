// Unit tests of the pull-out model's geometry (thesis Chapter 7): clump spacing from R_n, the
// Table 7.1 zone layout, sector assignment and sector stresses, and the case reader's checks.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "dem/case_run.hpp"
#include "dem/pullout.hpp"
#include "run_files.hpp"
#include "support/scratch_dir.hpp"

namespace aspi::dem {
namespace {

namespace fs = std::filesystem;
using testing::slurp;
constexpr double kDeg = M_PI / 180.0;

TEST(PulloutGeometry, AxialSpacingInvertsTheRoughnessFormula) {
  // Thesis rough pipe: d = 4.5 mm, R_n 1.01 by d50 of zone A = 1.5 mm:
  // dl = sqrt(d^2 - (d - 2 R_n d50)^2) = sqrt(20.25 - 1.47^2) mm = 4.2531 mm.
  const double dl = axial_spacing(4.5e-3, 1.01, 1.5e-3);
  EXPECT_NEAR(dl, std::sqrt(20.25 - 1.47 * 1.47) * 1e-3, 1e-15);
  EXPECT_NEAR((4.5e-3 - std::sqrt(4.5e-3 * 4.5e-3 - dl * dl)) / 2.0 / 1.5e-3, 1.01, 1e-12);
  // 34 mm of period: 34 / 4.2531 = 7.99, so 8 spacings and a 34.02 mm period.
  const AxialLayout a = axial_layout(4.5e-3, 1.01, 1.5e-3, 34e-3);
  EXPECT_EQ(a.count, 8);
  EXPECT_NEAR(a.period, 8 * dl, 1e-15);
  EXPECT_NEAR(a.roughness, 1.01, 1e-12);
  // Smooth pipe (R_n 0.04): dl = sqrt(20.25 - 4.38^2) = 1.0328 mm.
  EXPECT_NEAR(axial_spacing(4.5e-3, 0.04, 1.5e-3), std::sqrt(20.25 - 4.38 * 4.38) * 1e-3, 1e-15);
  // R_n at or beyond d / (2 d50) = 1.5 has no spacing.
  EXPECT_THROW(axial_spacing(4.5e-3, 1.5, 1.5e-3), std::invalid_argument);
  EXPECT_THROW(axial_spacing(4.5e-3, 0.0, 1.5e-3), std::invalid_argument);
  // 1.2 degree rows: 150 intervals over the half circumference.
  EXPECT_EQ(circumferential_intervals(1.2 * kDeg), 150);
}

TEST(PulloutGeometry, SectorsArePlusMinusFiveDegrees) {
  EXPECT_EQ(sector_of(0.0), 0);
  EXPECT_EQ(sector_of(4.8 * kDeg), 0);
  EXPECT_EQ(sector_of(5.0 * kDeg), 0);
  EXPECT_EQ(sector_of(6.0 * kDeg), -1);
  EXPECT_EQ(sector_of(39.6 * kDeg), -1);
  EXPECT_EQ(sector_of(40.8 * kDeg), 1);
  EXPECT_EQ(sector_of(90.0 * kDeg), 2);
  EXPECT_EQ(sector_of(130.8 * kDeg), 3);
  EXPECT_EQ(sector_of(174.0 * kDeg), -1);
  EXPECT_EQ(sector_of(175.2 * kDeg), 4);
  EXPECT_EQ(sector_of(M_PI), 4);
}

TEST(PulloutGeometry, TableSevenOneZonesTileTheHalfSection) {
  // D 102 mm, W 0.3 m, H 0.71 m, centre 0.35 m; A-D 24, 25, 50, 50 mm: b = 75, 100, 150, 200 mm.
  ZoneLayout z;
  z.R = 0.051;
  z.W = 0.3;
  z.H = 0.71;
  z.zc = 0.35;
  z.outer = {0.075, 0.100, 0.150, 0.200, INFINITY};
  const double half_disc = 0.5 * M_PI * 0.051 * 0.051;
  EXPECT_NEAR(z.area(0), 0.075 * 0.150 - half_disc, 1e-15);
  EXPECT_NEAR(z.area(1), 0.100 * 0.200 - 0.075 * 0.150, 1e-15);
  EXPECT_NEAR(z.area(2), 0.150 * 0.300 - 0.100 * 0.200, 1e-15);
  EXPECT_NEAR(z.area(3), 0.200 * 0.400 - 0.150 * 0.300, 1e-15);
  EXPECT_NEAR(z.area(4), 0.300 * 0.710 - 0.200 * 0.400, 1e-15);
  double sum = 0.0;
  for (int k = 0; k < 5; ++k) sum += z.area(k);
  EXPECT_NEAR(sum, 0.3 * 0.71 - half_disc, 1e-15);
  EXPECT_EQ(z.zone_of(0.0, 0.35 + 0.060), 0);    // crown, 9 mm above the pipe
  EXPECT_EQ(z.zone_of(0.074, 0.35), 0);          // springline side
  EXPECT_EQ(z.zone_of(0.074, 0.35 + 0.076), 1);  // the square's corner is beyond A
  EXPECT_EQ(z.zone_of(0.12, 0.35 - 0.02), 2);
  EXPECT_EQ(z.zone_of(0.01, 0.35 - 0.199), 3);
  EXPECT_EQ(z.zone_of(0.01, 0.70), 4);
  // The clipped square: a layout whose zone reaches the bottom keeps only what lies inside.
  ZoneLayout c = z;
  c.zc = 0.1;
  EXPECT_NEAR(c.area(3), 0.200 * (0.300 - 0.0) - 0.150 * (0.250 - 0.0), 1e-15);
}

/// The thesis' full case, read and built (no particles placed).
CaseSpec full_case() {
  return read_case(std::string(ASPI_SOURCE_DIR) + "/dem_reference/cases/pullout_rough34_full.yaml");
}

TEST(PulloutModel, FullCaseBuildsTheThesisPipeAndWalls) {
  const CaseSpec c = full_case();
  ASSERT_EQ(c.kind, "pullout");
  ASSERT_EQ(c.pullout.zones.size(), 5u);
  EXPECT_DOUBLE_EQ(c.pullout.zones[4].f_s, 20.25);
  EXPECT_NEAR(c.pullout.top_stress(), 34e3 - 17e3 * 0.199, 1e-9);
  const Pullout po(c.pullout);
  EXPECT_EQ(po.axial().count, 8);
  EXPECT_EQ(po.rows(), 150);
  EXPECT_EQ(po.sim().clumps.members.size(), 8u * 151u);
  EXPECT_TRUE(po.sim().domain.periodic[0]);
  EXPECT_FALSE(po.sim().domain.periodic[1]);
  ASSERT_EQ(po.sim().walls.size(), 4u);
  // Centre and side frictionless, top and bottom 90 degrees; the centre wall leaves the pipe.
  const auto& mats = po.sim().materials;
  EXPECT_EQ(mats[po.sim().walls[0].material].friction_angle, 0.0);
  EXPECT_EQ(mats[po.sim().walls[1].material].friction_angle, 0.0);
  EXPECT_DOUBLE_EQ(mats[po.sim().walls[2].material].friction_angle, M_PI / 2);
  EXPECT_DOUBLE_EQ(mats[po.sim().walls[3].material].friction_angle, M_PI / 2);
  EXPECT_FALSE(po.sim().walls[0].acts_on_members);
  // Every pipe sphere's outer edge lies on the pipe diameter.
  const Particles& P = po.sim().particles;
  for (int a : po.sim().clumps.members) {
    const double dy = P.x[a].y, dz = P.x[a].z - 0.35;
    EXPECT_NEAR(std::sqrt(dy * dy + dz * dz) + P.r[a], 0.051, 1e-12);
  }
}

TEST(PulloutModel, SectorStressesOfAUniformLoadAreThatLoad) {
  // Each pipe sphere given the force of a uniform normal pressure p and axial shear tau over
  // its row's arc (half at the crown and invert rows): every sector and the mean read p, tau.
  CaseSpec c = full_case();
  Pullout po(c.pullout);
  Simulation& sim = po.sim();
  const double p = 30e3, tau = 12e3;  // [Pa]
  const double R = 0.051, L = po.axial().period;
  const int n = po.rows();
  const double row_area = R * (M_PI / n) * po.axial().spacing;  // one sphere's share [m^2]
  const auto& C = sim.clumps;
  double fx = 0.0;
  for (int m = C.member_first[0]; m < C.member_first[1]; ++m) {
    const int k = (m - C.member_first[0]) % (n + 1);
    const double th = k * M_PI / n;
    const double w = (k == 0 || k == n) ? 0.5 : 1.0;
    const int a = C.members[m];
    sim.particles.f[a] = {-tau * w * row_area, -p * w * row_area * std::sin(th),
                          -p * w * row_area * std::cos(th)};
    fx += sim.particles.f[a].x;
  }
  sim.clumps.f[0] = {fx, 0.0, 0.0};
  const PulloutRecord r = po.record();
  for (int s = 0; s < kSectors; ++s) {
    EXPECT_NEAR(r.pressure[s], p, 1e-9 * p) << kSectorNames[s];
    EXPECT_NEAR(r.shear[s], tau, 1e-9 * tau) << kSectorNames[s];
  }
  EXPECT_NEAR(r.mean_pressure, p, 1e-9 * p);
  // T per metre of the full pipe: tau pi D.
  EXPECT_NEAR(r.force, tau * M_PI * 2.0 * R, 1e-9 * tau * M_PI * 2.0 * R);
  (void)L;
}

TEST(PulloutModel, SuctionScalesSurfaceTensionPerZone) {
  // Capillary bridges at a given suction; each zone's gamma_t is the soil's times its f_s (the
  // capillary scaling law), so 0.073 N/m becomes 0.292 ... 1.478 N/m in zones A-E.
  std::string t =
      slurp(std::string(ASPI_SOURCE_DIR) + "/dem_reference/cases/pullout_rough34_full.yaml");
  const std::string soil = "  rolling_strength: 0.5\nloading:";
  const auto at = t.find(soil);
  ASSERT_NE(at, std::string::npos);
  t.replace(at, soil.size(),
            "  rolling_strength: 0.5\n  surface_tension: 0.073 N/m\n"
            "capillary:\n  model: laplace_young\n  suction: 20 kPa\nloading:");
  const fs::path dir = test_support::scratch_dir("dem_pullout_wet");
  std::ofstream(dir / "wet.yaml") << t;
  const CaseSpec c = read_case((dir / "wet.yaml").string());
  EXPECT_EQ(c.pullout.capillary, "laplace_young");
  EXPECT_DOUBLE_EQ(c.pullout.suction, 20e3);
  const Pullout po(c.pullout);
  EXPECT_TRUE(po.sim().law().has_capillary());
  const double f_s[5] = {4, 6, 9, 13.5, 20.25};
  for (int k = 0; k < 5; ++k)
    EXPECT_DOUBLE_EQ(po.sim().materials[3 + k].surface_tension, 0.073 * f_s[k]) << "zone " << k;
}

TEST(PulloutCase, BadInputIsRejectedWithTheKey) {
  const std::string base =
      slurp(std::string(ASPI_SOURCE_DIR) + "/dem_reference/cases/pullout_rough34_full.yaml");
  const fs::path dir = test_support::scratch_dir("dem_pullout_case");
  auto expect_error = [&](const std::string& from, const std::string& to,
                          const std::string& needle) {
    std::string t = base;
    const auto at = t.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    t.replace(at, from.size(), to);
    std::ofstream(dir / "bad.yaml") << t;
    try {
      read_case((dir / "bad.yaml").string());
      ADD_FAILURE() << "accepted: " << to;
    } catch (const CaseError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  expect_error("diameter: 102 mm", "diameter: 0.102", "pipe.diameter");
  expect_error("roughness: 1.01", "roughness: 2.0", "roughness R_n");
  expect_error("crown_depth: 199 mm", "crown_depth: 3 m", "top wall stress");
  expect_error("- {f_s: 6, thickness: 25 mm}", "- {f_s: 6}", "thickness");
  expect_error("pull_velocity: 5 mm/s", "pull_velocty: 5 mm/s", "did you mean");
  expect_error("pull_time_step_factor: 2", "pull_time_step_factor: 3",
               "pull_time_step_factor must be in (0, 2.5]");
}

}  // namespace
}  // namespace aspi::dem
