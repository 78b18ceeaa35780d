// Test fixture that runs the `aspi` command line in-process inside a fresh temporary folder.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli.hpp"
#include "core/logger.hpp"

namespace aspi::app {

/// A temporary folder per test (named after the test, removed afterwards) and the Logger's
/// output captured in `log()`.
class CliFixture : public ::testing::Test {
 protected:
  explicit CliFixture(std::string prefix) : prefix_(std::move(prefix)) {}

  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() /
           (prefix_ + std::to_string(::getpid()) + "_" + info->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    core::Logger::set_stream(&log_);
  }
  void TearDown() override {
    core::Logger::set_stream(nullptr);
    core::Logger::set_level(core::LogLevel::normal);
    std::filesystem::remove_all(dir_);
  }

  /// Runs `aspi args...` in-process and returns the exit code.
  int aspi(std::initializer_list<std::string> args) {
    return aspi_args(std::vector<std::string>(args));
  }
  int aspi_args(const std::vector<std::string>& args) {
    std::vector<std::string> storage = {"aspi"};
    storage.insert(storage.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& s : storage) argv.push_back(s.data());
    argv.push_back(nullptr);
    return run_cli(static_cast<int>(storage.size()), argv.data());
  }

  /// Writes a file into the test's folder and returns its path.
  std::filesystem::path write(const std::string& name, const std::string& text) const {
    const std::filesystem::path file = dir_ / name;
    std::ofstream(file) << text;
    return file;
  }

  std::string log() const { return log_.str(); }

  std::string prefix_;
  std::filesystem::path dir_;
  std::ostringstream log_;
};

}  // namespace aspi::app
