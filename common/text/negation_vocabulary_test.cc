#include "common/text/negation_vocabulary.h"

#include <gtest/gtest.h>

#include <set>

#include "absl/strings/str_split.h"

namespace negrasp::text {
namespace {

std::vector<std::string> W(const char* text) {
  return absl::StrSplit(text, ' ', absl::SkipEmpty());
}

TEST(NegationVocabularyTest, HoldsThePaperScanList) {
  std::set<std::string> paper;
  for (const NegationCue& c : NegationCueTable()) {
    if (c.paper) paper.insert(c.phrase);
  }
  EXPECT_EQ(paper, (std::set<std::string>{"avoid", "not", "never", "without", "do not", "don't",
                                          "except", "refrain", "away from"}));
}

TEST(NegationVocabularyTest, PhrasesAreUniqueAndLowerCase) {
  std::set<std::string> seen;
  for (const NegationCue& c : NegationCueTable()) {
    EXPECT_TRUE(seen.insert(c.phrase).second) << c.phrase << " listed twice";
    for (char ch : c.phrase) EXPECT_FALSE(ch >= 'A' && ch <= 'Z') << c.phrase;
  }
}

TEST(NegationVocabularyTest, FindsCuesInTextOrder) {
  EXPECT_EQ(FirstNegationCue(W("grasp the mug by the body")), "");
  EXPECT_EQ(FirstNegationCue(W("grasp it but avoid the handle")), "avoid");
  EXPECT_EQ(FirstNegationCue(W("do not touch it")), "do not");
  EXPECT_EQ(FirstNegationCue(W("under no circumstances should the blade be touched")), "under no");
  EXPECT_EQ(FirstNegationCue(W("leave the lid alone")), "leave ... alone");
  EXPECT_EQ(FirstNegationCue(W("you hadn't")), "hadn't");
}

TEST(NegationVocabularyTest, ContextCuesNeedTheirContext) {
  EXPECT_EQ(FirstNegationCue(W("keep your fingers off the lid")), "off");
  EXPECT_EQ(FirstNegationCue(W("take off the lid")), "");
  EXPECT_EQ(FirstNegationCue(W("grip anything but the head")), "but");
  EXPECT_EQ(FirstNegationCue(W("grip the handle but gently")), "");
}

TEST(NegationVocabularyTest, RestrictiveWordsAreNotNegations) {
  EXPECT_EQ(FirstNegationCue(W("hold it by the handle only")), "");
  EXPECT_EQ(FirstNegationCue(W("touch the cap and nothing else")), "nothing else");
}

}  // namespace
}  // namespace negrasp::text
