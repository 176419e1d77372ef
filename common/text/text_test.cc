#include "common/text/text.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace negrasp::text {
namespace {

using Words = std::vector<std::string>;

TEST(FoldTypographicApostrophesTest, FoldsRightQuoteAndOptionallyLeft) {
  EXPECT_EQ(FoldTypographicApostrophes("don\u2019t"), "don't");
  EXPECT_EQ(FoldTypographicApostrophes("\u2018lid\u2019"), "'lid'");
  EXPECT_EQ(FoldTypographicApostrophes("\u2018lid\u2019", /*left_too=*/false), "\u2018lid'");
  // Other three-byte marks and a truncated sequence stay as they are.
  EXPECT_EQ(FoldTypographicApostrophes("a\u2014b"), "a\u2014b");
  EXPECT_EQ(FoldTypographicApostrophes(std::string("x\xE2\x80", 3)), std::string("x\xE2\x80", 3));
}

TEST(LowerWordsTest, DefaultSplitsOnEverythingButAsciiAlnum) {
  EXPECT_EQ(LowerWords("Grasp the Mug-Handle, NOW!"),
            (Words{"grasp", "the", "mug", "handle", "now"}));
  EXPECT_EQ(LowerWords("don't"), (Words{"don", "t"}));
  EXPECT_EQ(LowerWords("caf\u00e9 2x"), (Words{"caf", "2x"}));
  EXPECT_EQ(LowerWords(""), Words{});
  EXPECT_EQ(LowerWords(" ,;. "), Words{});
}

TEST(LowerWordsTest, InnerApostrophesStayTrailingAndLeadingGo) {
  const WordOptions inner{Apostrophes::kInner, false};
  EXPECT_EQ(LowerWords("Don't touch the mug's lid", inner),
            (Words{"don't", "touch", "the", "mug's", "lid"}));
  EXPECT_EQ(LowerWords("'handle' the cups' rims''", inner),
            (Words{"handle", "the", "cups", "rims"}));
  EXPECT_EQ(LowerWords("''' a", inner), (Words{"a"}));
}

TEST(LowerWordsTest, KeptApostrophesAndNonAsciiBytes) {
  const WordOptions keep{Apostrophes::kKeep, true};
  EXPECT_EQ(LowerWords("'Handle' CAF\u00c9", keep), (Words{"'handle'", "caf\u00c9"}));
  EXPECT_EQ(LowerWords("a-b", keep), (Words{"a", "b"}));
}

TEST(Fnv1aTest, PublishedVectorsWithThePublishedBasis) {
  EXPECT_EQ(Fnv1a("", kFnv1aPublishedBasis), 0xcbf29ce484222325ull);
  EXPECT_EQ(Fnv1a("a", kFnv1aPublishedBasis), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(Fnv1a("foobar", kFnv1aPublishedBasis), 0x85944171f73967e8ull);
}

TEST(Fnv1aTest, ProjectSeedValuesTheShippedModelsDependOn) {
  EXPECT_EQ(HashHex(Fnv1a("")), "14650fb0739d0383");
  EXPECT_EQ(HashHex(Fnv1a("mug_handle")), "ab611b221e298d95");
  EXPECT_EQ(HashHex(Fnv1a("w:handle")), "b629bc11be8cc2ac");
}

TEST(Fnv1aTest, PiecesChainAndBytesMatchStrings) {
  EXPECT_EQ(Fnv1a("bar", Fnv1a("foo")), Fnv1a("foobar"));
  const float values[3] = {1.f, -2.5f, 0.f};
  const std::string as_string(reinterpret_cast<const char*>(values), sizeof(values));
  EXPECT_EQ(Fnv1aBytes(values, sizeof(values)), Fnv1a(as_string));
  EXPECT_NE(Fnv1a("ab"), Fnv1a("ba"));
}

TEST(HashHexTest, SixteenLowerCaseDigits) {
  EXPECT_EQ(HashHex(0), "0000000000000000");
  EXPECT_EQ(HashHex(0xABCDEF0123456789ull), "abcdef0123456789");
}

}  // namespace
}  // namespace negrasp::text
