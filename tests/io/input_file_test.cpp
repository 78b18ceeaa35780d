// Unit tests of io/input_file.hpp and the bounds of io::InputNode on hostile input: what is not a
// regular file, a file over the size limit, alias bombs, text keys given a mapping.
#include "io/input_file.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/errors.hpp"
#include "io/input_node.hpp"
#include "io/input_schema.hpp"

namespace aspi::io {
namespace {

namespace fs = std::filesystem;
using core::InputError;

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

template <typename Action>
std::string input_error(Action action) {
  try {
    action();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError thrown";
  return "";
}

class InputFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("aspi_input_file_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    set_input_size_limit(kDefaultInputSizeLimit);
    fs::remove_all(dir_);
  }
  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name, std::ios::binary) << text;
    return dir_ / name;
  }
  fs::path dir_;
};

TEST_F(InputFile, ReadsARegularFileWhole) {
  EXPECT_EQ(read_input_file(write("a.yaml", "x: 1\n")), "x: 1\n");
  EXPECT_EQ(not_a_regular_file(dir_ / "a.yaml"), "");
}

TEST_F(InputFile, SaysWhatAPathIsWhenItIsNoRegularFile) {
  EXPECT_EQ(not_a_regular_file(dir_ / "absent.yaml"), "no such file");
  EXPECT_EQ(not_a_regular_file(dir_), "a directory");
  EXPECT_TRUE(contains(not_a_regular_file("/dev/null"), "character device"));
  ASSERT_EQ(::mkfifo((dir_ / "fifo").c_str(), 0600), 0);
  EXPECT_EQ(not_a_regular_file(dir_ / "fifo"), "a FIFO (named pipe)");
  // Each is refused before it is opened: a FIFO without a writer would block, /dev/zero never
  // ends.
  EXPECT_TRUE(contains(input_error([&] { read_input_file(dir_ / "fifo"); }), "FIFO"));
  EXPECT_TRUE(contains(input_error([&] { read_input_file("/dev/zero"); }), "character device"));
  EXPECT_TRUE(contains(input_error([&] { read_input_file(dir_); }), "a directory"));
  EXPECT_TRUE(contains(input_error([&] { InputNode::load_file("/dev/zero"); }), "/dev/zero"));
}

TEST_F(InputFile, AFileOverTheLimitIsRefusedWithTheLimitAndTheFlag) {
  set_input_size_limit(1000);
  const fs::path big = write("big.yaml", "x: [" + std::string(2000, '1') + "]\n");
  const std::string m = input_error([&] { InputNode::load_file(big); });
  EXPECT_TRUE(contains(m, big.string())) << m;
  EXPECT_TRUE(contains(m, "limit of 0.0009537 MB")) << m;
  EXPECT_TRUE(contains(m, "--max-input-mb")) << m;
  set_input_size_limit(4000);
  EXPECT_EQ(InputNode::load_file(big).at("x").size(), 1u);
  EXPECT_EQ(kDefaultInputSizeLimit, 4u << 20);
}

TEST_F(InputFile, AnIncludedDirectoryOrDeviceIsNamedAsSuch) {
  fs::create_directories(dir_ / "models.yaml");
  write("case.yaml", "interface: models.yaml\nother: /dev/null\n");
  const InputNode root = InputNode::load_file(dir_ / "case.yaml");
  const std::string a = input_error([&] { root.include_or_inline("interface"); });
  EXPECT_TRUE(contains(a, "case.yaml:1:12")) << a;
  EXPECT_TRUE(contains(a, "is a directory")) << a;
  const std::string b = input_error([&] { root.include_or_inline("other"); });
  EXPECT_TRUE(contains(b, "character device")) << b;
  EXPECT_FALSE(contains(b, "not found")) << b;
}

/// A 1.3 kB document whose nested aliases stand for 10^10 values.
std::string alias_bomb() {
  std::string text = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int k = 1; k <= 10; ++k) {
    const std::string p = "*a" + std::to_string(k - 1);
    text += "a" + std::to_string(k) + ": &a" + std::to_string(k) + " [" + p;
    for (int j = 1; j < 10; ++j) text += ", " + p;
    text += "]\n";
  }
  return text;
}

TEST_F(InputFile, AnAliasBombIsRefusedInsteadOfWalked) {
  const std::string bomb = alias_bomb();
  EXPECT_LT(bomb.size(), 1400u);
  const std::string m = input_error([&] { InputNode::from_string(bomb, "bomb.yaml"); });
  EXPECT_TRUE(contains(m, "bomb.yaml:")) << m;
  EXPECT_TRUE(contains(m, "aliases")) << m;
  // An ordinary alias still reads.
  const InputNode ok = InputNode::from_string("a: &p 2 m\nb: *p\n", "ok.yaml");
  EXPECT_EQ(ok.text("b"), "2 m");
}

TEST_F(InputFile, TabIndentationIsNamedInTheYamlError) {
  const std::string m =
      input_error([] { InputNode::from_string("pipe:\n\tdiameter: 102 mm\n", "tab.yaml"); });
  EXPECT_TRUE(contains(m, "line 2 is indented with a tab")) << m;
}

TEST_F(InputFile, ATextKeyTakesTextOnly) {
  const InputSection section("", "", {{"notes", "text", "none", "free text"}});
  const InputNode ok = InputNode::from_string("notes: anything at all\n", "ok.yaml");
  section.expect_keys(ok);
  const InputNode map = InputNode::from_string("notes: {a: 1}\n", "map.yaml");
  const std::string m = input_error([&] { section.expect_keys(map); });
  EXPECT_TRUE(contains(m, "map.yaml:1:8: key 'notes'")) << m;
  EXPECT_TRUE(contains(m, "expected text")) << m;
  const InputNode list = InputNode::from_string("notes:\n  - a\n", "list.yaml");
  EXPECT_TRUE(contains(input_error([&] { section.expect_keys(list); }), "got a list"));
}

}  // namespace
}  // namespace aspi::io
