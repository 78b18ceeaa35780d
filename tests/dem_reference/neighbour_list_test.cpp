// Unit tests of the cell-list pair search against brute force, periodic axes included.
#include "dem/neighbour_list.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <utility>
#include <vector>

namespace aspi::dem {
namespace {

TEST(PairList, MatchesBruteForceInAPeriodicBox) {
  std::mt19937_64 rng(1);
  auto u = [&]() { return (rng() >> 11) * 0x1.0p-53; };
  Particles p;
  Domain dom{{0, 0, 0}, {0.02, 0.02, 0.02}, {true, true, false}};
  for (int a = 0; a < 400; ++a)
    p.add({0.02 * u(), 0.02 * u(), 0.02 * u()}, 5e-4 + 5e-4 * u(), 0, 1.0);
  const double skin = 1e-4;
  PairList list;
  build_pair_list(
      list, p, dom, skin, 0.0, [](int, int) { return true; }, [](int, int) { return 0.0; });
  std::set<std::pair<int, int>> found;
  for (std::size_t k = 0; k < list.size(); ++k) {
    EXPECT_LT(list.i[k], list.j[k]);
    found.insert({list.i[k], list.j[k]});
  }
  std::size_t expected = 0;
  for (int a = 0; a < 400; ++a)
    for (int b = a + 1; b < 400; ++b) {
      Vec3 d = p.x[b] - p.x[a];
      d += dom.image_shift(d);
      const double reach = p.r[a] + p.r[b] + skin;
      if (norm2(d) < reach * reach) {
        ++expected;
        EXPECT_TRUE(found.count({a, b})) << a << " " << b;
      }
    }
  EXPECT_EQ(found.size(), expected);
  EXPECT_GT(expected, 50u);
}

// Zoned, strongly polydisperse sample (radii over a factor 20, as the pull-out's zones A-E): the
// multi-level search must give exactly the brute-force pair set in the canonical (i, j) order,
// with the same image shifts, a filter and a per-pair range included.
TEST(PairList, PolydisperseMatchesBruteForceInOrder) {
  std::mt19937_64 rng(7);
  auto u = [&]() { return (rng() >> 11) * 0x1.0p-53; };
  Particles p;
  Domain dom{{0, -0.01, 0}, {0.03, 0.06, 0.08}, {true, false, false}};
  for (int a = 0; a < 1500; ++a) {
    const double z = 0.08 * u();
    // small spheres low down, large ones high up, some of every size everywhere
    const double r = (z < 0.03 || u() < 0.1) ? 2.5e-4 + 2.5e-4 * u() : 1e-3 + 4e-3 * u();
    p.add({0.03 * u() - 0.01, 0.06 * u(), z}, r, 0, 1.0);  // x partly outside the period
  }
  const double skin = 3e-4;
  const double max_range = 2e-4;
  const PairFilter filter = [](int a, int b) { return (a + b) % 7 != 0; };
  const PairRange range = [&](int a, int b) {
    return std::min(max_range, 0.2 * std::min(p.r[a], p.r[b]));
  };
  PairList list;
  build_pair_list(list, p, dom, skin, max_range, filter, range);
  std::vector<std::pair<int, int>> expected;
  std::vector<Vec3> shifts;
  const int n = static_cast<int>(p.size());
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) {
      const Vec3 d = p.x[b] - p.x[a];
      const Vec3 s = dom.image_shift(d);
      const double reach = p.r[a] + p.r[b] + range(a, b) + skin;
      if (filter(a, b) && norm2(d + s) < reach * reach) {
        expected.push_back({a, b});
        shifts.push_back(s);
      }
    }
  ASSERT_EQ(list.size(), expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k) {
    ASSERT_EQ(list.i[k], expected[k].first) << k;
    ASSERT_EQ(list.j[k], expected[k].second) << k;
    EXPECT_EQ(list.shift[k].x, shifts[k].x) << k;
    EXPECT_EQ(list.shift[k].y, shifts[k].y) << k;
    EXPECT_EQ(list.shift[k].z, shifts[k].z) << k;
  }
  EXPECT_GT(expected.size(), 2000u);
}

// Spheres on one line (each class flat along y and z: its grid's cells are zero wide there)
// of three sizes: every touching pair is found and no other.
TEST(PairList, FindsPairsOfFlatClassesOnALine) {
  Particles p;
  Domain dom{{0, 0, 0}, {1, 1, 1}, {false, false, false}};
  p.add({0.100, 0.5, 0.5}, 1e-2, 0, 1.0);
  p.add({0.115, 0.5, 0.5}, 1e-2, 0, 1.0);    // touches 0
  p.add({0.126, 0.5, 0.5}, 2e-3, 0, 1.0);    // touches 1
  p.add({0.150, 0.5, 0.5}, 2.5e-4, 0, 1.0);  // alone
  p.add({0.2, 0.5, 0.5005}, 2.5e-4, 0, 1.0);
  p.add({0.2, 0.5, 0.5}, 2.5e-4, 0, 1.0);  // touches 4
  PairList list;
  build_pair_list(
      list, p, dom, 1e-5, 0.0, [](int, int) { return true; }, [](int, int) { return 0.0; });
  ASSERT_EQ(list.size(), 3u);
  EXPECT_EQ(list.i[0], 0);
  EXPECT_EQ(list.j[0], 1);
  EXPECT_EQ(list.i[1], 1);
  EXPECT_EQ(list.j[1], 2);
  EXPECT_EQ(list.i[2], 4);
  EXPECT_EQ(list.j[2], 5);
}

TEST(PairList, RejectsTooShortPeriodicLength) {
  Particles p;
  p.add({0, 0, 0}, 1e-3, 0, 1.0);
  Domain dom{{0, 0, 0}, {2e-3, 1, 1}, {true, false, false}};
  PairList list;
  EXPECT_THROW(
      build_pair_list(
          list, p, dom, 1e-4, 0.0, [](int, int) { return true; }, [](int, int) { return 0.0; }),
      std::runtime_error);
}

}  // namespace
}  // namespace aspi::dem
