// A pipeline run stopped part-way (as by a kill after a checkpoint) resumes with --resume to the
// uninterrupted run's summary.json and history.csv.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "process/hot_pipeline_case.hpp"
#include "process/summary_compare.hpp"

namespace {

namespace fs = std::filesystem;

const std::string kCase =
    aspi::test::hot_pipeline_case("resume check, 400 m hot pipeline, 3 cycles");

using aspi::test::exit_code;

class PipelineResume : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("aspi_resume_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    std::ofstream(dir_ / "case.yaml") << kCase;
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string run(const std::string& out, const std::string& flags) const {
    return std::string(ASPI_BINARY_DIR "/aspi run ") + (dir_ / "case.yaml").string() + " --out " +
           (dir_ / out).string() + " -q " + flags;
  }
  nlohmann::json summary(const std::string& out) const {
    nlohmann::json j;
    std::ifstream(dir_ / out / "summary.json") >> j;
    return j;
  }
  fs::path dir_;
};

TEST_F(PipelineResume, AStoppedRunResumesToTheUninterruptedSummary) {
  ASSERT_EQ(exit_code(std::system(run("whole", "").c_str())), 0);
  // --max-steps stops after 9 increments (mid-way through cycle 1's cool-down), checkpointed,
  // with exit 75 and no summary: what a kill leaves behind after that checkpoint.
  ASSERT_EQ(exit_code(std::system(run("parts", "--max-steps 9 --checkpoint-interval 0").c_str())),
            75);
  EXPECT_FALSE(fs::exists(dir_ / "parts" / "summary.json"));
  ASSERT_TRUE(fs::exists(dir_ / "parts" / "checkpoint.bin"));
  ASSERT_EQ(exit_code(std::system(run("parts", "--resume --max-steps 7").c_str())), 75);
  ASSERT_EQ(exit_code(std::system(run("parts", "--resume").c_str())), 0);
  int compared = 0;
  aspi::test::expect_same_summary(summary("whole"), summary("parts"), "summary", compared);
  EXPECT_GT(compared, 20);
  // The history is whole too: one row per increment of the uninterrupted run.
  std::ifstream a(dir_ / "whole" / "history.csv"), b(dir_ / "parts" / "history.csv");
  std::string la, lb;
  int rows = 0;
  while (std::getline(a, la)) {
    ASSERT_TRUE(static_cast<bool>(std::getline(b, lb)));
    EXPECT_EQ(la, lb);
    ++rows;
  }
  EXPECT_FALSE(static_cast<bool>(std::getline(b, lb)));
  EXPECT_EQ(rows, 1 + 2 + 3 * 8);
}

TEST_F(PipelineResume, ResumeWithoutACheckpointIsBadInput) {
  EXPECT_EQ(exit_code(std::system(run("none", "--resume 2>/dev/null").c_str())), 2);
}

}  // namespace
