// Hostile input and faults against the aspi and aspi-dem binaries: damaged and cut checkpoints,
// devices, FIFOs and alias bombs as case files, an empty --out, SIGTERM to a DEM run and its
// resume. Each is refused with exit 2 and a message, and writes nothing; no run hangs.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <utility>

#include "process/hot_pipeline_case.hpp"

namespace {

namespace fs = std::filesystem;

const std::string kAspi = ASPI_BINARY_DIR "/aspi";
const std::string kDem = ASPI_BINARY_DIR "/aspi-dem";

const std::string kPipeline =
    aspi::test::hot_pipeline_case("hostile input check, 400 m hot pipeline, 3 cycles");

using aspi::test::exit_code;

std::string slurp(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void spit(const fs::path& file, const std::string& text) {
  std::ofstream(file, std::ios::binary) << text;
}

class Hostile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("aspi_hostile_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  /// Runs a shell command with stderr (and stdout) into dir_/log; its exit code.
  int sh(const std::string& command) const {
    return exit_code(
        std::system(("(" + command + ") > " + (dir_ / "log").string() + " 2>&1").c_str()));
  }
  std::string log() const { return slurp(dir_ / "log"); }
  /// `aspi run`, killed after 120 s: a regression that hangs (a FIFO read) fails instead.
  std::string run(const fs::path& file, const std::string& out, const std::string& flags) const {
    return "timeout 120 " + kAspi + " run " + file.string() + " --out " + out + " -q " + flags;
  }
  fs::path dir_;
};

TEST_F(Hostile, ADamagedOrCutPipelineCheckpointIsRefusedNamingTheFile) {
  const fs::path file = dir_ / "case.yaml";
  spit(file, kPipeline);
  const fs::path out = dir_ / "out";
  ASSERT_EQ(sh(run(file, out.string(), "--max-steps 9 --checkpoint-interval 0")), 75) << log();
  const fs::path checkpoint = out / "checkpoint.bin";
  const std::string good = slurp(checkpoint);
  ASSERT_GT(good.size(), 1000u);
  // Four bytes changed at 30 % and at 70 %, then the file cut at half: each refused with exit 2,
  // the file named, the advice to rerun, and no summary written.
  for (const double at : {0.3, 0.7}) {
    std::string bad = good;
    const std::size_t k = static_cast<std::size_t>(at * static_cast<double>(bad.size()));
    for (std::size_t j = k; j < k + 4; ++j) bad[j] = static_cast<char>(bad[j] ^ 0x5a);
    spit(checkpoint, bad);
    EXPECT_EQ(sh(run(file, out.string(), "--resume")), 2) << at << ": " << log();
    EXPECT_NE(log().find(checkpoint.string()), std::string::npos) << log();
    EXPECT_NE(log().find("damaged"), std::string::npos) << log();
    EXPECT_NE(log().find("without --resume"), std::string::npos) << log();
    EXPECT_FALSE(fs::exists(out / "summary.json"));
  }
  spit(checkpoint, good.substr(0, good.size() / 2));
  EXPECT_EQ(sh(run(file, out.string(), "--resume")), 2) << log();
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  // The intact checkpoint still resumes to the end.
  spit(checkpoint, good);
  EXPECT_EQ(sh(run(file, out.string(), "--resume")), 0) << log();
  ASSERT_TRUE(fs::exists(out / "summary.json"));
  // The wall time of both invocations, and of this one.
  const nlohmann::json summary = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_GT(summary.at("wall_time_total_s").get<double>(), summary.at("wall_time_s").get<double>());
}

TEST_F(Hostile, DevicesFifosAndAliasBombsAreRefusedAtOnce) {
  const fs::path out = dir_ / "out";
  EXPECT_EQ(sh(run("/dev/zero", out.string(), "")), 2) << log();
  EXPECT_NE(log().find("character device"), std::string::npos) << log();
  EXPECT_EQ(sh(run(dir_, out.string(), "")), 2) << log();
  EXPECT_NE(log().find("directory"), std::string::npos) << log();
  ASSERT_EQ(::mkfifo((dir_ / "case.fifo").c_str(), 0600), 0);
  EXPECT_EQ(sh(run(dir_ / "case.fifo", out.string(), "")), 2) << log();
  EXPECT_NE(log().find("FIFO"), std::string::npos) << log();
  std::string bomb = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int k = 1; k <= 10; ++k) {
    const std::string p = "*a" + std::to_string(k - 1);
    bomb += "a" + std::to_string(k) + ": &a" + std::to_string(k) + " [" + p;
    for (int j = 1; j < 10; ++j) bomb += ", " + p;
    bomb += "]\n";
  }
  spit(dir_ / "bomb.yaml", "kind: pullout\n" + bomb);
  EXPECT_EQ(sh(run(dir_ / "bomb.yaml", out.string(), "")), 2) << log();
  EXPECT_NE(log().find("aliases"), std::string::npos) << log();
  // A file over the limit names the limit; the flag raises it.
  spit(dir_ / "big.yaml", std::string(2 << 20, '#') + "\n");
  EXPECT_EQ(sh(run(dir_ / "big.yaml", out.string(), "--max-input-mb 1")), 2) << log();
  EXPECT_NE(log().find("limit of 1 MB"), std::string::npos) << log();
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(Hostile, AnEmptyOutIsBadInputForEveryCommandAndWritesNothing) {
  const fs::path work = dir_ / "cwd";
  fs::create_directories(work);
  const std::string element = std::string(ASPI_SOURCE_DIR) + "/cases/thesis/pullout_rough_34.yaml";
  const std::string cd = "cd " + work.string() + " && ";
  EXPECT_EQ(sh(cd + kAspi + " run " + element + " --out \"\""), 2) << log();
  spit(dir_ / "case.yaml", kPipeline);
  EXPECT_EQ(sh(cd + kAspi + " run " + (dir_ / "case.yaml").string() + " --out \"\""), 2) << log();
  EXPECT_EQ(sh(cd + kAspi + " calibrate " + ASPI_SOURCE_DIR +
               "/cases/calibration/fujian_sand_rough.yaml --no-run --out \"\""),
            2)
      << log();
  EXPECT_EQ(sh(cd + kAspi + " report " + work.string() + " --out \"\""), 2) << log();
  EXPECT_EQ(sh(cd + kDem + " run " + ASPI_SOURCE_DIR +
               "/dem_reference/cases/shear_rough_reduced.yaml --out \"\""),
            2)
      << log();
  EXPECT_NE(log().find("--out is empty"), std::string::npos) << log();
  EXPECT_TRUE(fs::is_empty(work)) << "nothing written in the current directory";
}

/// The reduced DEM case with a six times longer shear (about 7 s on an idle core, where the
/// stored 2 mm take 1.5 s), so that a signal after 1 s arrives mid-way on any machine.
std::string dem_case() {
  std::string text =
      slurp(std::string(ASPI_SOURCE_DIR) + "/dem_reference/cases/shear_rough_reduced.yaml");
  for (const auto& [from, to] :
       {std::pair<std::string, std::string>{"checkpoint_every: 10000", "checkpoint_every: 1000000"},
        {"displacement: 2 mm", "displacement: 12 mm"}}) {
    const std::size_t at = text.find(from);
    if (at == std::string::npos) throw std::runtime_error("the reduced DEM case has no " + from);
    text.replace(at, from.size(), to);
  }
  return text;
}

TEST_F(Hostile, ADemRunStopsCleanlyOnSigtermAndResumes) {
  const fs::path file = dir_ / "dem.yaml";
  spit(file, dem_case());
  const std::string out = (dir_ / "dem").string();
  // SIGTERM during the shear (the run takes several seconds): exit 128 + 15, a checkpoint, the
  // advice. A signal that comes while the sample is still being made (a loaded machine) leaves
  // nothing to continue from: then the signal is sent later, up to 16 s.
  int code = 0;
  for (const int seconds : {1, 2, 4, 8, 16}) {
    fs::remove_all(out);
    code = sh("timeout --preserve-status -s TERM " + std::to_string(seconds) + " " + kDem +
              " run " + file.string() + " --out " + out + " -j 1");
    if (code == 0) GTEST_SKIP() << "the run finished within " << seconds << " s; no interrupt";
    if (code == 128 + 15 && fs::exists(out + "/checkpoint.bin")) break;
  }
  ASSERT_EQ(code, 128 + 15) << log();
  EXPECT_NE(log().find("--resume"), std::string::npos) << log();
  ASSERT_TRUE(fs::exists(out + "/checkpoint.bin"));
  EXPECT_FALSE(fs::exists(out + "/summary.json"));
  // A damaged checkpoint is refused, the intact one resumes.
  const std::string good = slurp(out + "/checkpoint.bin");
  std::string bad = good;
  bad[bad.size() / 3] = static_cast<char>(bad[bad.size() / 3] ^ 0x01);
  spit(out + "/checkpoint.bin", bad);
  EXPECT_EQ(sh(kDem + " run " + file.string() + " --out " + out + " --resume"), 2) << log();
  EXPECT_NE(log().find("damaged"), std::string::npos) << log();
  spit(out + "/checkpoint.bin", good.substr(0, good.size() - 3));
  EXPECT_EQ(sh(kDem + " run " + file.string() + " --out " + out + " --resume"), 2) << log();
  spit(out + "/checkpoint.bin", good);
  ASSERT_EQ(sh(kDem + " run " + file.string() + " --out " + out + " --resume -j 1"), 0) << log();
  const std::string summary = slurp(out + "/summary.json");
  EXPECT_EQ(summary.find("\"particle_steps_per_second\": 0\n"), std::string::npos) << summary;
  // Resuming the finished run leaves its outputs as they are.
  EXPECT_EQ(sh(kDem + " run " + file.string() + " --out " + out + " --resume"), 0) << log();
  EXPECT_NE(log().find("had finished"), std::string::npos) << log();
  EXPECT_EQ(slurp(out + "/summary.json"), summary);
}

}  // namespace
