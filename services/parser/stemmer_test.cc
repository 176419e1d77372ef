#include "services/parser/stemmer.h"

#include <gtest/gtest.h>

#include <thread>

namespace negrasp::parser {
namespace {

TEST(StemmerTest, PartNamesInEitherNumber) {
  EXPECT_EQ(Stem("batteries"), Stem("battery"));
  EXPECT_TRUE(SameNoun("blades", "blade"));
  EXPECT_TRUE(SameNoun("blade", "blades"));
  EXPECT_TRUE(SameNoun("batteries", "battery"));
  EXPECT_TRUE(SameNoun("brushes", "brush"));
  EXPECT_TRUE(SameNoun("lenses", "lens"));
  EXPECT_TRUE(SameNoun("ring", "rings"));
  EXPECT_TRUE(SameNoun("bristle", "bristles"));
}

TEST(StemmerTest, VerbFormsAndOtherWordsAreNotTheNoun) {
  EXPECT_FALSE(SameNoun("handling", "handle"));
  EXPECT_FALSE(SameNoun("handled", "handle"));
  EXPECT_FALSE(SameNoun("capped", "cap"));
  EXPECT_FALSE(SameNoun("armies", "arm"));
  EXPECT_FALSE(SameNoun("basic", "base"));
}

TEST(StemmerTest, EachThreadHasItsOwnStemmer) {
  std::string a, b;
  std::thread t1([&] { a = Stem("batteries"); });
  std::thread t2([&] { b = Stem("batteries"); });
  t1.join();
  t2.join();
  EXPECT_EQ(a, Stem("battery"));
  EXPECT_EQ(b, a);
}

}  // namespace
}  // namespace negrasp::parser
