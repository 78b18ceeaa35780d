// Compares two summary.json documents of the same case: results to 1e-8 relative, counters and
// timings excluded (they may differ between solvers and runs).
#pragma once

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace aspi::test {

/// Counters and timings may differ between rank counts (round-off in the assembly order can
/// change an iteration); results not.
inline bool is_counter(const std::string& key) {
  return key == "wall_time_s" || key == "wall_time_total_s" || key == "newton_iterations" ||
         key == "step_cuts" || key == "ranks" || key.find("iterations") != std::string::npos;
}

inline void expect_same_summary(const nlohmann::json& a, const nlohmann::json& b,
                                const std::string& path, int& compared) {
  if (a.is_object()) {
    for (auto it = a.begin(); it != a.end(); ++it) {
      if (is_counter(it.key())) continue;
      ASSERT_TRUE(b.contains(it.key())) << path << "." << it.key();
      expect_same_summary(it.value(), b.at(it.key()), path + "." + it.key(), compared);
    }
  } else if (a.is_array()) {
    ASSERT_EQ(a.size(), b.size()) << path;
    for (std::size_t i = 0; i < a.size(); ++i)
      expect_same_summary(a[i], b[i], path + "[" + std::to_string(i) + "]", compared);
  } else if (a.is_number_float()) {
    const double x = a.get<double>(), y = b.get<double>();
    EXPECT_LE(std::abs(x - y), 1e-8 * std::max(std::abs(x), 1e-300) + 1e-300)
        << path << ": " << x << " against " << y;
    ++compared;
  } else {
    EXPECT_EQ(a, b) << path;
  }
}

}  // namespace aspi::test
