// Unit tests of dem/checksum.hpp: the published FNV-1a 64 test vectors.
#include "dem/checksum.hpp"

#include <gtest/gtest.h>

#include <string>

namespace aspi::dem {
namespace {

TEST(Checksum, PublishedFnv1aValues) {
  // Test vectors of FNV-1a 64 (Fowler, Noll and Vo).
  EXPECT_EQ(fnv1a64("", 0), 0xcbf29ce484222325ULL);
  EXPECT_EQ(fnv1a64("a", 1), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(fnv1a64("foobar", 6), 0x85944171f73967e8ULL);
}

TEST(Checksum, PiecesHashAsTheirConcatenation) {
  const std::string whole = "checkpoint bytes";
  EXPECT_EQ(fnv1a64(whole.data() + 5, whole.size() - 5, fnv1a64(whole.data(), 5)),
            fnv1a64(whole.data(), whole.size()));
  std::string changed = whole;
  changed[7] ^= 1;
  EXPECT_NE(fnv1a64(changed.data(), changed.size()), fnv1a64(whole.data(), whole.size()));
}

}  // namespace
}  // namespace aspi::dem
