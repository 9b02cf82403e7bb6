// FNV-1a 64 (sim/hash.h), the one hash of scene texts and solver states: the published test vectors
// of Fowler, Noll and Vo, and the incremental hasher equal to the one-shot hash of the concatenation.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "sim/hash.h"

namespace saw {
namespace {

TEST(Fnv1a64, PublishedTestVectors) {
  EXPECT_EQ(fnv1a64Hex(""), "cbf29ce484222325");
  EXPECT_EQ(fnv1a64Hex("a"), "af63dc4c8601ec8c");
  EXPECT_EQ(fnv1a64Hex("foobar"), "85944171f73967e8");
  EXPECT_EQ(Fnv1a64().value(), 0xcbf29ce484222325ull);
  EXPECT_EQ(Fnv1a64().add("foobar").value(), 0x85944171f73967e8ull);
}

TEST(Fnv1a64, IncrementalEqualsOneShot) {
  Fnv1a64 h;
  h.add("foo").add(std::string("ba"));
  const char r = 'r';
  h.add(&r, 1);
  EXPECT_EQ(h.hex(), fnv1a64Hex("foobar"));
  // Bytes of binary data, as World::stateHash mixes them: order matters.
  const std::uint32_t words[2] = {1, 2}, swapped[2] = {2, 1};
  EXPECT_NE(Fnv1a64().add(words, sizeof words).value(), Fnv1a64().add(swapped, sizeof swapped).value());
  EXPECT_EQ(Fnv1a64().add(words, 4).add(words + 1, 4).value(), Fnv1a64().add(words, sizeof words).value());
}

}  // namespace
}  // namespace saw
