// The tests' scratch folders (tests/support/scratch_dir.hpp): one root per process, and the DEM
// tests write nowhere else, so that two suites running at once never share a folder.
#include "support/scratch_dir.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

TEST(ScratchDir, IsTheProcessesOwnAndKeepsWhatWasWritten) {
  const fs::path a = aspi::test_support::scratch_dir("scratch_a");
  EXPECT_TRUE(fs::is_directory(a));
  EXPECT_EQ(a.parent_path().parent_path(), fs::temp_directory_path());
  EXPECT_EQ(a.parent_path().filename().string(), "aspi_test_" + std::to_string(::getpid()));
  std::ofstream(a / "kept.txt") << "x";
  EXPECT_EQ(aspi::test_support::scratch_dir("scratch_a"), a);
  EXPECT_TRUE(fs::exists(a / "kept.txt"));
  EXPECT_EQ(aspi::test_support::empty_scratch_dir("scratch_a"), a);
  EXPECT_TRUE(fs::is_empty(a));
}

TEST(ScratchDir, DemTestsWriteOnlyIntoScratchFolders) {
  std::size_t scanned = 0;
  for (const auto& e : fs::directory_iterator(fs::path(ASPI_SOURCE_DIR) / "tests/dem_reference")) {
    if (e.path().extension() != ".cpp" && e.path().extension() != ".hpp") continue;
    std::ifstream in(e.path());
    std::ostringstream text;
    text << in.rdbuf();
    ++scanned;
    EXPECT_EQ(text.str().find("temp_directory_path"), std::string::npos)
        << e.path() << ": use test_support::scratch_dir (a folder of this process) instead";
  }
  EXPECT_GT(scanned, 5u);
}

}  // namespace
