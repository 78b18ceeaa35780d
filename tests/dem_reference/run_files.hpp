// Reading what an aspi-dem run wrote, for the DEM tests: whole files, history.csv as numbers,
// one number of summary.json.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

namespace aspi::dem::testing {

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream f(p);
  return std::string(std::istreambuf_iterator<char>(f), {});
}

/// history.csv rows as numbers (header skipped).
inline std::vector<std::vector<double>> read_history(const std::filesystem::path& p) {
  std::ifstream f(p);
  std::string line;
  std::getline(f, line);
  std::vector<std::vector<double>> rows;
  while (std::getline(f, line)) {
    std::vector<double> r;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) r.push_back(std::stod(cell));
    rows.push_back(r);
  }
  return rows;
}

/// The number at `key` of a summary.json; a test failure and NaN when the key is missing.
inline double summary_value(const std::filesystem::path& p, const std::string& key) {
  const std::string s = slurp(p);
  const auto at = s.find("\"" + key + "\":");
  EXPECT_NE(at, std::string::npos) << key;
  return at == std::string::npos ? NAN : std::stod(s.substr(at + key.size() + 3));
}

}  // namespace aspi::dem::testing
