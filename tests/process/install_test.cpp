// `cmake --install` into a temporary prefix: the installed aspi finds its data under the prefix.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Exit code of a shell command (-1 if it did not exit normally).
int shell(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }

class Install : public ::testing::Test {
 protected:
  void SetUp() override {
    prefix_ = fs::temp_directory_path() / ("aspi_install_" + std::to_string(::getpid()));
    fs::remove_all(prefix_);
    fs::create_directories(prefix_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(prefix_);
  }
  fs::path prefix_;
};

// The prefix holds both commands and the data; the installed `aspi validate` runs the installed
// cases (not the build tree's), an installed case gives the build tree's summary, and ASPI_DATA
// overrides the data folder.
TEST_F(Install, InstalledAspiUsesThePrefixsData) {
  const fs::path log = prefix_ / "log.txt";
  ASSERT_EQ(shell(std::string(ASPI_CMAKE_COMMAND) + " --install " + quoted(ASPI_BINARY_DIR) +
                  " --prefix " + quoted(prefix_) + " > " + quoted(log) + " 2>&1"),
            0)
      << read_text(log);
  const fs::path data = prefix_ / "share" / "aspi";
  for (const fs::path& p :
       {prefix_ / "bin" / "aspi", prefix_ / "bin" / "aspi-dem",
        data / "cases" / "thesis" / "pullout_rough_34.yaml",
        data / "models" / "interfaces" / "fujian_sand_rough.yaml", data / "docs" / "theory.md",
        data / "docs" / "validation.md", data / "docs" / "input_reference.md",
        data / "dem_reference" / "results" / "calibration"})
    EXPECT_TRUE(fs::exists(p)) << p.string();

  const fs::path aspi = prefix_ / "bin" / "aspi";
  const fs::path json = prefix_ / "validation.json";
  ASSERT_EQ(shell("env -u ASPI_DATA " + quoted(aspi) + " validate --json " + quoted(json) + " > " +
                  quoted(log) + " 2>&1"),
            0)
      << read_text(log);
  const std::string out = read_text(log);
  EXPECT_NE(out.find("from " + (data / "cases" / "thesis").string()), std::string::npos) << out;
  EXPECT_EQ(out.find(ASPI_SOURCE_DIR), std::string::npos) << out;
  const nlohmann::json table = nlohmann::json::parse(read_text(json));
  EXPECT_EQ(table["sets"]["dry"]["tests"].size(), 3u);
  EXPECT_EQ(table["sets"]["unsaturated"]["tests"].size(), 2u);

  // One case from the prefix against the same case from the build tree.
  const fs::path installed_run = prefix_ / "run_installed", built_run = prefix_ / "run_built";
  ASSERT_EQ(shell("env -u ASPI_DATA " + quoted(aspi) + " run " +
                  quoted(data / "cases" / "thesis" / "pullout_rough_34.yaml") + " --out " +
                  quoted(installed_run) + " --quiet > " + quoted(log) + " 2>&1"),
            0)
      << read_text(log);
  ASSERT_EQ(shell(quoted(fs::path(ASPI_BINARY_DIR) / "aspi") + " run " +
                  quoted(fs::path(ASPI_SOURCE_DIR) / "cases" / "thesis" / "pullout_rough_34.yaml") +
                  " --out " + quoted(built_run) + " --quiet > " + quoted(log) + " 2>&1"),
            0)
      << read_text(log);
  const auto summary = [](const fs::path& dir) {
    return nlohmann::json::parse(read_text(dir / "summary.json"));
  };
  const nlohmann::json a = summary(installed_run), b = summary(built_run);
  EXPECT_EQ(a["peak_resistance_kN_per_m"], b["peak_resistance_kN_per_m"]);
  EXPECT_EQ(a["critical_displacement_mm"], b["critical_displacement_mm"]);
  EXPECT_EQ(a["steps"], b["steps"]);
  double validate_peak = 0.0;
  for (const auto& t : table["sets"]["dry"]["tests"])
    if (t["name"] == "pullout_rough_34") validate_peak = t["aspi_kN_per_m"].get<double>();
  EXPECT_NEAR(validate_peak, a["peak_resistance_kN_per_m"].get<double>(), 1e-9);

  // ASPI_DATA overrides the prefix: an empty data folder has no cases to validate.
  const fs::path empty = prefix_ / "empty";
  fs::create_directories(empty);
  EXPECT_EQ(shell("ASPI_DATA=" + quoted(empty) + " " + quoted(aspi) + " validate > " + quoted(log) +
                  " 2>&1"),
            2);
  EXPECT_NE(read_text(log).find((empty / "cases" / "thesis").string()), std::string::npos)
      << read_text(log);
  EXPECT_EQ(shell(quoted(prefix_ / "bin" / "aspi-dem") + " --help > " + quoted(log) + " 2>&1"), 0)
      << read_text(log);
}

}  // namespace
