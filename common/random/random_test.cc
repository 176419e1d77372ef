#include "common/random/random.h"

#include <gtest/gtest.h>

namespace negrasp::random {
namespace {

// The published SplitMix64 sequence for seed 0 (Vigna's reference splitmix64.c): objects built
// from a seed must not change shape when this header changes.
TEST(RandomTest, MatchesTheReferenceSplitMix64Sequence) {
  Rng rng(0);
  EXPECT_EQ(rng.Next(), 0xE220A8397B1DCDAFULL);
  EXPECT_EQ(rng.Next(), 0x6E789E6AA1B965F4ULL);
  EXPECT_EQ(rng.Next(), 0x06C45D188009454FULL);
}

TEST(RandomTest, UniformStaysInItsRangeAndIsDeterministic) {
  Rng a(42), b(42);
  for (int i = 0; i < 10000; ++i) {
    const double u = a.Uniform(-2.0, 3.0);
    EXPECT_GE(u, -2.0);
    EXPECT_LT(u, 3.0);
    EXPECT_EQ(u, b.Uniform(-2.0, 3.0));
    const int k = a.UniformInt(3, 5);
    EXPECT_GE(k, 3);
    EXPECT_LE(k, 5);
    b.UniformInt(3, 5);
  }
}

// Standard FNV-1a's published test values: seeds drawn from names must not change.
TEST(RandomTest, HashNameIsTheReferenceFnv1a) {
  EXPECT_EQ(HashName(""), 0xCBF29CE484222325ULL);
  EXPECT_EQ(HashName("a"), 0xAF63DC4C8601EC8CULL);
  EXPECT_EQ(HashName("foobar"), 0x85944171F73967E8ULL);
}

TEST(RandomTest, MixSeedDependsOnOrder) {
  EXPECT_NE(MixSeed(1, 2), MixSeed(2, 1));
  EXPECT_EQ(HashName("mug"), HashName("mug"));
  EXPECT_NE(HashName("mug"), HashName("cup"));
}

}  // namespace
}  // namespace negrasp::random
