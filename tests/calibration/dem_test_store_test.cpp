// Unit tests of the DEM result store: canonical inputs, content hash, reading a stored curve.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "calibration/dem_test_store.hpp"
#include "core/errors.hpp"
#include "support/scratch_dir.hpp"

namespace {

using namespace aspi;
namespace fs = std::filesystem;

TEST(DemTestStore, HashIsFnv1a) {
  EXPECT_EQ(calibration::content_hash(""), "cbf29ce484222325");
  EXPECT_EQ(calibration::content_hash("a"), "af63dc4c8601ec8c");
}

TEST(DemTestStore, CanonicalInputsFollowEveryInput) {
  dem::DirectShearSpec a;
  const std::string base = calibration::canonical_inputs(a, 500);
  EXPECT_EQ(base, calibration::canonical_inputs(a, 500));
  dem::DirectShearSpec b = a;
  b.seed = 2;
  EXPECT_NE(calibration::canonical_inputs(b, 500), base);
  b = a;
  b.sigma_n = std::nextafter(a.sigma_n, 1e9);  // 17 digits: the last bit counts
  EXPECT_NE(calibration::canonical_inputs(b, 500), base);
  b = a;
  b.soil.friction_angle += 1e-6;
  EXPECT_NE(calibration::canonical_inputs(b, 500), base);
  EXPECT_NE(calibration::canonical_inputs(a, 400), base);
  b = a;
  b.k_cns = 1e8;  // ignored under CNL
  EXPECT_EQ(calibration::canonical_inputs(b, 500), base);
  b.cns = true;
  EXPECT_NE(calibration::canonical_inputs(b, 500), base);
  b = a;
  b.soil.surface_tension = 7.3;  // a dry test's materials enter the hash as they are
  EXPECT_NE(calibration::canonical_inputs(b, 500), base);
  b = a;
  b.capillary = "laplace_young";  // bridges, with their suction, enter the hash
  b.suction = 100e3;
  const std::string wet = calibration::canonical_inputs(b, 500);
  EXPECT_NE(wet, base);
  b.suction = 200e3;
  EXPECT_NE(calibration::canonical_inputs(b, 500), wet);
  b = a;
  b.across_spacing = 1.07e-3;  // ridges instead of the square grid (the default keeps old hashes)
  EXPECT_NE(calibration::canonical_inputs(b, 500), base);
}

TEST(DemTestStore, LoadsAStoredCurveAndReportsMissingOnes) {
  const fs::path root = test_support::scratch_dir("dem_store") / "store";
  fs::remove_all(root);
  const calibration::DemTestStore store(root, "abc");
  EXPECT_FALSE(store.has("0123456789abcdef"));
  fs::create_directories(root / "0123456789abcdef");
  std::ofstream(root / "0123456789abcdef" / "metadata.json")
      << R"({"case": "cnl_34 seed 1", "seed": 1, "commit": "6ce37bc", "wall_time_s": 12.5,
            "roughness_Rn": 1.01, "particles": 600})";
  std::ofstream(root / "0123456789abcdef" / "history.csv")
      << "step,time_s,displacement_mm,shear_stress_kPa,normal_stress_kPa,dilation_mm,"
         "coordination,unbalanced_force_ratio,capillary_stress_zz_kPa\n"
         "1,0,0,0,34,0,4,0.001,0\n2,0.01,0.5,20,34.5,0.01,4,0.001,0\n"
         "3,0.02,1.0,30,33.5,0.05,4,0.001,0\n";
  ASSERT_TRUE(store.has("0123456789abcdef"));
  const calibration::DemCurve c = store.load("0123456789abcdef");
  EXPECT_TRUE(c.reused);
  EXPECT_EQ(c.seed, 1u);
  EXPECT_EQ(c.commit, "6ce37bc");
  ASSERT_EQ(c.rows.size(), 3u);
  EXPECT_DOUBLE_EQ(c.rows[2].displacement, 1e-3);
  EXPECT_DOUBLE_EQ(c.rows[2].tau, 30e3);
  EXPECT_DOUBLE_EQ(c.rows[2].sigma_n, 33.5e3);
  EXPECT_DOUBLE_EQ(c.rows[2].dilation, 0.05e-3);
  EXPECT_DOUBLE_EQ(c.rows[2].saturation, 0.0);  // stored before the column existed
  // Entries with capillary bridges carry the degree of saturation as a last column.
  std::ofstream(root / "0123456789abcdef" / "history.csv")
      << "step,time_s,displacement_mm,shear_stress_kPa,normal_stress_kPa,dilation_mm,"
         "coordination,unbalanced_force_ratio,capillary_stress_zz_kPa,degree_of_saturation\n"
         "1,0,0,0,34,0,4,0.001,9.5,0.02\n2,0.01,0.5,20,34.5,0.01,4,0.001,9.1,0.018\n"
         "3,0.02,1.0,30,33.5,0.05,4,0.001,8.8,0.015\n";
  const calibration::DemCurve w = store.load("0123456789abcdef");
  EXPECT_DOUBLE_EQ(w.rows[2].capillary_zz, 8.8e3);
  EXPECT_DOUBLE_EQ(w.rows[2].saturation, 0.015);
  std::ofstream(root / "0123456789abcdef" / "history.csv") << "header\n1,2,x\n";
  EXPECT_THROW(store.load("0123456789abcdef"), core::InputError);
  fs::remove_all(root);
}

}  // namespace
