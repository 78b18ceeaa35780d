// Unit tests of io/run_manifest.hpp: a rerun removes the earlier run's files it does not write
// again, a resumed run adds to the list, a journalling run lists each file before making it (so
// a killed run's files are known to the next), and files no manifest names are left alone.
#include "io/run_manifest.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "io/run_directory.hpp"

namespace aspi::io {
namespace {

namespace fs = std::filesystem;

class RunManifest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("aspi_run_manifest_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(RunManifest, ARerunRemovesOnlyTheEarlierRunsFilesItDoesNotWrite) {
  const RunDirectory first(dir_);
  first.write("summary.json", "{}\n");
  first.write("profiles.csv", "a\n");
  first.write("vtu/step_0001.vtu", "v\n");
  first.record("checkpoint.bin");
  update_manifest(dir_, first.written(), false);
  EXPECT_EQ(read_manifest(dir_).size(), 4u);
  std::ofstream(dir_ / "notes.txt") << "the user's own file\n";

  const RunDirectory second(dir_);
  second.write("summary.json", "{\"second\": true}\n");
  second.write("history.csv", "h\n");
  update_manifest(dir_, second.written(), false);
  EXPECT_TRUE(fs::exists(dir_ / "summary.json"));
  EXPECT_TRUE(fs::exists(dir_ / "history.csv"));
  EXPECT_FALSE(fs::exists(dir_ / "profiles.csv"));
  EXPECT_FALSE(fs::exists(dir_ / "vtu")) << "the folder the stale file left empty goes too";
  EXPECT_TRUE(fs::exists(dir_ / "notes.txt")) << "a file no manifest lists is never touched";
  EXPECT_EQ(read_manifest(dir_), (std::set<std::string>{"history.csv", "summary.json"}));
}

TEST_F(RunManifest, AResumedRunKeepsWhatTheInterruptedRunWrote) {
  const RunDirectory part(dir_);
  part.write("vtu/step_0001.vtu", "v\n");
  update_manifest(dir_, part.written(), false);
  const RunDirectory resumed(dir_);
  resumed.write("vtu/step_0002.vtu", "v\n");
  update_manifest(dir_, resumed.written(), true);
  EXPECT_TRUE(fs::exists(dir_ / "vtu/step_0001.vtu"));
  EXPECT_EQ(read_manifest(dir_), (std::set<std::string>{"vtu/step_0001.vtu", "vtu/step_0002.vtu"}));
}

TEST_F(RunManifest, AKilledRunsFilesAreListedAsTheyAreMadeAndTheNextRunRemovesThem) {
  const RunDirectory earlier(dir_);
  earlier.write("summary.json", "{}\n");
  earlier.write("profiles.csv", "a\n");
  update_manifest(dir_, earlier.written(), false);

  // A run killed outright: it never reaches update_manifest.
  const RunDirectory killed(dir_);
  killed.journal();
  killed.write("vtu/step_0001.vtu", "v\n");
  EXPECT_EQ(read_manifest(dir_),
            (std::set<std::string>{"profiles.csv", "summary.json", "vtu/step_0001.vtu"}))
      << "listed with the earlier run's files as soon as it was made";
  killed.expect("checkpoint.bin");
  std::ofstream(dir_ / "checkpoint.bin") << "solver's own write\n";
  EXPECT_EQ(read_manifest(dir_).count("checkpoint.bin"), 1u);
  EXPECT_EQ(killed.written().count("checkpoint.bin"), 0u) << "expected, not written by it";

  const RunDirectory next(dir_);
  next.journal();
  next.write("summary.json", "{\"next\": true}\n");
  update_manifest(dir_, next.written(), false);
  EXPECT_FALSE(fs::exists(dir_ / "vtu")) << "the killed run's snapshot goes";
  EXPECT_FALSE(fs::exists(dir_ / "checkpoint.bin"));
  EXPECT_FALSE(fs::exists(dir_ / "profiles.csv"));
  EXPECT_EQ(read_manifest(dir_), (std::set<std::string>{"summary.json"}));
}

TEST_F(RunManifest, WithoutAJournalNothingIsListedBeforeTheEnd) {
  const RunDirectory plain(dir_);
  plain.write("summary.json", "{}\n");
  EXPECT_FALSE(fs::exists(dir_ / kManifestName));
}

TEST_F(RunManifest, NamesOutsideTheDirectoryAreIgnored) {
  fs::create_directories(dir_ / "run");
  std::ofstream(dir_ / "keep.txt") << "outside\n";
  std::ofstream(dir_ / "run" / kManifestName) << "# x\n../keep.txt\n/etc/passwd\n\nok.txt\n";
  EXPECT_EQ(read_manifest(dir_ / "run"), (std::set<std::string>{"ok.txt"}));
  update_manifest(dir_ / "run", {}, false);
  EXPECT_TRUE(fs::exists(dir_ / "keep.txt"));
}

}  // namespace
}  // namespace aspi::io
