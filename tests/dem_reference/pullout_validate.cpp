// Validate the reduced pull-out (thesis Chapter 7 model, coarse) against its stored curve in
// dem_reference/results/pullout, run in two legs to check --resume, with physical checks.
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
#include "run_files.hpp"
#include "support/scratch_dir.hpp"

namespace aspi::dem {
namespace {

namespace fs = std::filesystem;
using testing::read_history;
using testing::slurp;
using testing::summary_value;

const std::string kSrc = ASPI_SOURCE_DIR;

// Columns of history.csv.
constexpr int kTime = 1, kDisp = 2, kForce = 3, kTop = 5, kTopZ = 6, kMean = 7;

/// Column col of rows at displacement d [mm], linear between rows.
double at_displacement(const std::vector<std::vector<double>>& rows, double d, int col) {
  for (std::size_t k = 1; k < rows.size(); ++k)
    if (rows[k][kDisp] >= d) {
      const double w = (d - rows[k - 1][kDisp]) / (rows[k][kDisp] - rows[k - 1][kDisp]);
      return rows[k - 1][col] + w * (rows[k][col] - rows[k - 1][col]);
    }
  return rows.back()[col];
}

TEST(PulloutReduced, MatchesStoredCurveAcrossAResumeAndRisesToAPeak) {
  const std::string base = slurp(kSrc + "/dem_reference/cases/pullout_rough_reduced.yaml");
  const std::string leg = "pull_displacement: 8 mm";
  const auto at = base.find(leg);
  ASSERT_NE(at, std::string::npos);
  std::string half = base;
  half.replace(at, leg.size(), "pull_displacement: 4 mm");
  const fs::path dir = test_support::empty_scratch_dir("dem_pullout_validate");
  std::ofstream(dir / "half.yaml") << half;
  std::ofstream(dir / "full.yaml") << base;
  const fs::path out = dir / "out";
  // Leg 1 pulls 4 mm; leg 2 resumes its checkpoint and pulls on to the case's 8 mm.
  ASSERT_EQ(run_case((dir / "half.yaml").string(), out.string(), false), 0);
  const double steps_half = summary_value(out / "summary.json", "steps");
  ASSERT_EQ(run_case((dir / "full.yaml").string(), out.string(), true), 0);
  const auto got = read_history(out / "history.csv");
  const fs::path store = kSrc + "/dem_reference/results/pullout/pullout_rough_reduced";
  const auto ref = read_history(store / "history.csv");
  ASSERT_GT(ref.size(), 50u);
  ASSERT_GT(got.size(), 50u);
  EXPECT_GT(summary_value(out / "summary.json", "steps"), steps_half);
  EXPECT_NEAR(got.back()[kDisp], 8.0, 0.01);

  // The stored curve: this build reproduces it bit for bit (single thread); the tolerance is for
  // other compilers and libraries, where the DEM's chaos gives another realisation of the same
  // packing statistics: 10 % of the stored peak beyond 0.5 mm, 5 % on the peak itself.
  const double peak_ref = summary_value(store / "summary.json", "peak_force_kN_per_m");
  const double peak_got = summary_value(out / "summary.json", "peak_force_kN_per_m");
  ASSERT_GT(peak_ref, 1.0);
  double err = 0.0;
  for (const auto& r : ref) {
    if (r[kDisp] < 0.5) continue;
    err = std::max(err, std::fabs(at_displacement(got, r[kDisp], kForce) - r[kForce]));
  }
  EXPECT_LT(err, 0.10 * peak_ref) << "pull force [kN/m] off the stored curve";
  EXPECT_NEAR(peak_got, peak_ref, 0.05 * peak_ref);

  // Physics: the resistance starts from (near) zero and rises to a peak well above it.
  EXPECT_LT(std::fabs(got.front()[kForce]), 0.05 * peak_got) << "the pull starts unloaded";
  EXPECT_LT(at_displacement(got, 0.5, kForce), 0.75 * peak_got) << "the resistance builds up";
  const double d_peak = summary_value(out / "summary.json", "displacement_at_peak_mm");
  EXPECT_GT(d_peak, 1.0);
  // The servo holds the top wall at sigma_c' - gamma' H_c0 = 34 - 17 x 0.199 = 30.62 kPa at the
  // start; while the soil dilates and lifts the wall at v, a proportional servo runs at
  // sigma = sigma_0 + v / gain, gain = 0.1 x 4 r / (k_n/r dt) with r = 2.25 mm, the top zone's
  // mean radius (at this pull rate v reaches about 25 mm/s: about 5 kPa, 16 %).
  EXPECT_NEAR(got.front()[kTop], 30.617, 0.01 * 30.617);
  const double dt = summary_value(out / "summary.json", "time_step_s");
  const double gain = 0.4 * 2.25e-3 / (60e6 * dt);  // [m/(s Pa)]
  double servo_err = 0.0;                           // [kPa]
  for (std::size_t k = 5; k + 5 < got.size(); ++k) {
    const double v = (got[k + 5][kTopZ] - got[k - 5][kTopZ]) * 1e-3 /
                     (got[k + 5][kTime] - got[k - 5][kTime]);  // [m/s]
    servo_err = std::max(servo_err, std::fabs(got[k][kTop] - 30.617 - 1e-3 * v / gain));
  }
  EXPECT_LT(servo_err, 1.0) << "top wall stress [kPa] off the servo law";
  // Geostatic start: the mean soil-pipe normal stress lies near the vertical stress at the
  // pipe's centre level (the top wall's plus the DEM soil's own weight above). Closed forms of
  // a rigid inclusion bracket it between (1 + K0) / 2 sigma_v (K0 of the sand about 0.4: 0.7)
  // and about 1.3 sigma_v (a stiff inclusion attracts load); [0.6, 1.4] adds the few contacts.
  const double sv = summary_value(out / "summary.json", "initial_vertical_stress_at_centre_kPa");
  // Soil weight above the centre: rho_s (1 - n) g = 2650 x 0.604 x 9.81 = 15.7 kN/m^3 over
  // (60 x 75 - pi 25.5^2 / 4) / 60 = 66.5 mm of plan-averaged height: 1.04 kPa (n as generated;
  // the settling densifies it a little).
  EXPECT_NEAR(sv, 30.617 + 1.04, 0.5);
  EXPECT_GT(got.front()[kMean], 0.6 * sv);
  EXPECT_LT(got.front()[kMean], 1.4 * sv);
}

}  // namespace
}  // namespace aspi::dem
