// Unit tests of dem/checkpoint_file: the checksummed write and read, and the history framing.
#include "dem/checkpoint_file.hpp"
#include "support/scratch_dir.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace aspi::dem {
namespace {

namespace fs = std::filesystem;

struct Row {
  double x;
  int n;
};

class CheckpointFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test_support::empty_scratch_dir(
        "dem_checkpoint_" +
        std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string bytes_of(const fs::path& f) {
    std::ifstream in(f, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  }
  void write(const fs::path& f, const std::string& b) { std::ofstream(f, std::ios::binary) << b; }
  fs::path dir_;
};

TEST_F(CheckpointFile, RoundTripsTheStateAndTheHistory) {
  std::ostringstream body;
  body << "engine state";
  const std::vector<Row> rows{{1.5, 1}, {-2.25, 2}, {3.0, 3}};
  put_history(body, rows, 0.375);
  const fs::path f = dir_ / "checkpoint.bin";
  write_checked_checkpoint(f, body.str());
  EXPECT_FALSE(fs::exists(dir_ / "checkpoint.bin.tmp"));
  std::istringstream in(read_checked_checkpoint(f));
  std::string state(12, ' ');
  in.read(state.data(), 12);
  EXPECT_EQ(state, "engine state");
  std::vector<Row> back;
  double extra = 0.0;
  get_history(in, back, extra);
  ASSERT_EQ(back.size(), rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    EXPECT_EQ(back[k].x, rows[k].x);
    EXPECT_EQ(back[k].n, rows[k].n);
  }
  EXPECT_EQ(extra, 0.375);
}

TEST_F(CheckpointFile, RefusesAChangedCutOrMissingFileNamingIt) {
  const fs::path f = dir_ / "checkpoint.bin";
  write_checked_checkpoint(f, std::string(1000, 'x'));
  const std::string good = bytes_of(f);
  auto refusal = [&](const std::string& content) {
    write(f, content);
    try {
      read_checked_checkpoint(f);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  std::string changed = good;
  changed[300] ^= 0x01;
  EXPECT_NE(refusal(changed).find("damaged"), std::string::npos);
  EXPECT_NE(refusal(good.substr(0, good.size() - 3)).find("no checksum"), std::string::npos);
  EXPECT_NE(refusal(std::string(1000, 'x')).find("no checksum"), std::string::npos);
  EXPECT_NE(refusal(changed).find(f.string()), std::string::npos);
  write(f, good);
  EXPECT_EQ(read_checked_checkpoint(f), std::string(1000, 'x'));
  fs::remove(f);
  EXPECT_THROW(read_checked_checkpoint(f), std::invalid_argument);
}

TEST_F(CheckpointFile, RefusesAnInconsistentHistory) {
  std::ostringstream body;
  const std::uint64_t absurd = 1ULL << 40;
  body.write(reinterpret_cast<const char*>(&absurd), sizeof absurd);
  std::istringstream in(body.str());
  std::vector<Row> rows;
  double extra = 0.0;
  EXPECT_THROW(get_history(in, rows, extra), std::runtime_error);
}

}  // namespace
}  // namespace aspi::dem
