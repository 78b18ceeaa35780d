// Validate the reduced interface direct shear against its stored curve (dem_reference/results),
// and check restart, roughness, CNS and cyclic behaviour of the virtual test.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "dem/case_run.hpp"
#include "run_files.hpp"
#include "support/scratch_dir.hpp"

namespace aspi::dem {
namespace {

namespace fs = std::filesystem;
using testing::read_history;
using testing::slurp;
using testing::summary_value;

const std::string kSrc = ASPI_SOURCE_DIR;

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

/// Runs the reduced case with edits; returns the output folder.
fs::path run(const std::string& name, const std::string& text, bool resume = false) {
  const fs::path dir = test_support::scratch_dir("dem_shear_validate");
  const fs::path c = dir / (name + ".yaml");
  std::ofstream(c) << text;
  const fs::path out = dir / name;
  if (!resume) fs::remove_all(out);
  EXPECT_EQ(run_case(c.string(), out.string(), resume), 0) << name;
  return out;
}

// Columns of history.csv.
constexpr int kDisp = 2, kSigma = 4, kDil = 5, kPhi = 6;

TEST(DirectShear, ReducedRoughMatchesStoredCurveAndRestarts) {
  const std::string base = slurp(kSrc + "/dem_reference/cases/shear_rough_reduced.yaml");
  const fs::path a = run("rough", base);
  const auto got = read_history(a / "history.csv");
  const auto ref = read_history(kSrc + "/dem_reference/results/shear_rough_reduced/history.csv");
  ASSERT_GT(ref.size(), 20u);
  ASSERT_EQ(got.size(), ref.size());
  double err_phi = 0.0;
  double err_dil = 0.0;
  for (std::size_t k = 0; k < ref.size(); ++k) {
    if (ref[k][kDisp] < 0.2) continue;  // the first tenth: stress build-up, noisy ratio
    err_phi = std::max(err_phi, std::fabs(got[k][kPhi] - ref[k][kPhi]));
    err_dil = std::max(err_dil, std::fabs(got[k][kDil] - ref[k][kDil]));
  }
  EXPECT_LT(err_phi, 1.5) << "friction angle [deg] off the stored curve";
  EXPECT_LT(err_dil, 0.03) << "dilation [mm] off the stored curve";
  EXPECT_GT(got.back()[kDil], 0.1) << "a rough interface dilates";
  EXPECT_NEAR(got.back()[kSigma], 50.0, 10.0) << "CNL keeps the normal stress";

  // Restart: shear 1 mm, then resume the 2 mm programme: the end state is the same.
  const std::string half = replace(base, "displacement: 2 mm", "displacement: 1 mm");
  run("restart", half);
  const fs::path b = run("restart", base, true);
  const auto resumed = read_history(b / "history.csv");
  ASSERT_FALSE(resumed.empty());
  for (int col : {kDisp, kSigma, kDil, kPhi})
    EXPECT_EQ(resumed.back()[col], got.back()[col]) << "column " << col;
  EXPECT_TRUE(fs::exists(a / "particles.pvd"));
  EXPECT_TRUE(fs::exists(a / "checkpoint.bin"));
}

TEST(DirectShear, SmoothInterfaceIsWeakerAndBarelyDilates) {
  const std::string base = slurp(kSrc + "/dem_reference/cases/shear_rough_reduced.yaml");
  const fs::path rough = run("rough_cmp", base);
  const fs::path smooth = run("smooth", replace(base, "roughness: 0.3", "roughness: 0.02"));
  const double phi_r = summary_value(rough / "summary.json", "critical_friction_angle_deg");
  const double phi_s = summary_value(smooth / "summary.json", "critical_friction_angle_deg");
  EXPECT_LT(phi_s, phi_r - 5.0);
  EXPECT_LT(summary_value(smooth / "summary.json", "max_dilation_mm"),
            0.5 * summary_value(rough / "summary.json", "max_dilation_mm"));
}

TEST(DirectShear, CnsRaisesNormalStressWithDilationAndCyclesCount) {
  const std::string base = slurp(kSrc + "/dem_reference/cases/shear_rough_reduced.yaml");
  std::string cns = replace(base, "control: cnl", "control: cns\n  cns_stiffness: 100 kPa/mm");
  const fs::path out = run("cns", cns);
  const auto h = read_history(out / "history.csv");
  const double dil = h.back()[kDil];  // [mm]
  ASSERT_GT(dil, 0.05);
  // The servo follows sigma_0 + k dv within its tolerance.
  EXPECT_NEAR(h.back()[kSigma], 50.0 + 100.0 * dil, 0.1 * 100.0 * dil + 3.0);
  std::string cyc = replace(base, "displacement: 2 mm", "cycles: 1\n  amplitude: 0.5 mm");
  const fs::path c = run("cyclic", cyc);
  EXPECT_EQ(summary_value(c / "summary.json", "cycles_done"), 1.0);
  const auto hc = read_history(c / "history.csv");
  double d_min = 0.0;
  for (const auto& r : hc) d_min = std::min(d_min, r[kDisp]);
  EXPECT_LT(d_min, -0.45) << "two-way: the surface went back to -amplitude";
}

}  // namespace
}  // namespace aspi::dem
