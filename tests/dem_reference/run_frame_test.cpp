// Unit tests of the aspi-dem run frame: summary.json is valid JSON whatever the title says, and
// the manifest and the .pvd list the run's files.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "dem/case_run.hpp"
#include "run_files.hpp"
#include "support/scratch_dir.hpp"

namespace aspi::dem {
namespace {

namespace fs = std::filesystem;
using testing::slurp;

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? s : s.replace(at, from.size(), to);
}

TEST(RunFrame, ATitleWithQuotesAndBackslashesGivesValidSummaryJson) {
  const std::string title = R"(Rough "34" \ 'reduced' box)";
  std::string text =
      slurp(std::string(ASPI_SOURCE_DIR) + "/dem_reference/cases/shear_rough_reduced.yaml");
  text = replace(text, "displacement: 2 mm", "displacement: 0.1 mm");
  const auto at = text.find("title:");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, text.find('\n', at) - at, "title: 'Rough \"34\" \\ ''reduced'' box'");
  const fs::path dir = test_support::empty_scratch_dir("dem_run_frame");
  std::ofstream(dir / "quoted.yaml") << text;
  ASSERT_EQ(run_case((dir / "quoted.yaml").string(), (dir / "out").string(), false), 0);

  const nlohmann::json s = nlohmann::json::parse(slurp(dir / "out" / "summary.json"));
  EXPECT_EQ(s.at("title"), title);
  EXPECT_EQ(s.at("kind"), "direct_shear");
  EXPECT_GT(s.at("steps").get<long>(), 0);
  EXPECT_TRUE(s.at("peak_friction_angle_deg").is_number());

  // The manifest lists what the run wrote; the collection lists the snapshots in it.
  const std::string manifest = slurp(dir / "out" / ".aspi-manifest");
  for (const char* name : {"history.csv", "summary.json", "checkpoint.bin", "particles.pvd"})
    EXPECT_NE(manifest.find(std::string("\n") + name + "\n"), std::string::npos) << name;
  const std::string pvd = slurp(dir / "out" / "particles.pvd");
  int listed = 0;
  for (const auto& e : fs::directory_iterator(dir / "out" / "snapshots")) {
    ++listed;
    EXPECT_NE(pvd.find("snapshots/" + e.path().filename().string()), std::string::npos) << e.path();
  }
  EXPECT_GE(listed, 2) << "the first and the last snapshot";
}

}  // namespace
}  // namespace aspi::dem
