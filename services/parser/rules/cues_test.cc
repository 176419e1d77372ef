#include "services/parser/rules/cues.h"

#include <gtest/gtest.h>

namespace negrasp::parser::rules {
namespace {

// The cue at word `i` of `text`, or a test failure.
Cue CueOf(const char* text, size_t i) {
  Cue cue;
  EXPECT_TRUE(CueAt(Tokenize(text), i, &cue)) << text << " @" << i;
  return cue;
}

bool HasCue(const char* text, size_t i) {
  Cue cue;
  return CueAt(Tokenize(text), i, &cue);
}

TEST(CuesTest, LongestPhraseWins) {
  const Cue c = CueOf("do not touch the lid", 0);
  EXPECT_EQ(c.role, CueRole::kNegator);
  EXPECT_EQ(c.end, 2u);
  EXPECT_EQ(CueOf("grab it except for the lid", 2).end, 4u);
  EXPECT_EQ(CueOf("avoid the spout", 0).role, CueRole::kAvoid);
  EXPECT_EQ(CueOf("avoidance of the spout", 0).end, 2u);
}

TEST(CuesTest, RoleSpecificExtents) {
  EXPECT_EQ(CueOf("no contact with the spout", 0).end, 3u);  // "with" joins the cue
  EXPECT_TRUE(CueOf("no contact with the spout", 0).post_ok);
  EXPECT_TRUE(CueOf("the lid must not be touched", 2).post_ok);
  const Cue predicate = CueOf("the spout is a no-go zone", 4);
  EXPECT_TRUE(predicate.post);
  EXPECT_EQ(predicate.end, 7u);
}

TEST(CuesTest, ContextBoundCues) {
  const Cue off = CueOf("keep your fingers off the spout", 3);
  EXPECT_EQ(off.role, CueRole::kKeepOff);
  EXPECT_FALSE(off.strong);
  EXPECT_EQ(off.strip_begin, 2u);  // the nearest keeper, "fingers"; Strip extends from there
  EXPECT_FALSE(HasCue("take off the lid", 1));
  EXPECT_TRUE(HasCue("anything but the blade", 1));
  EXPECT_FALSE(HasCue("grasp it but gently", 2));
  // A universal over the hand is no exception over parts: "but" is a conjunction there.
  EXPECT_FALSE(HasCue("use all five fingers but keep the fingers off the lid", 4));
  EXPECT_TRUE(HasCue("grasp all of it but the lid", 4));
}

TEST(CuesTest, GapsLabelsAndNonNegations) {
  const Cue leave = CueOf("leave the lid alone", 0);
  EXPECT_TRUE(leave.leave);
  EXPECT_EQ(leave.leave_close, 3u);
  EXPECT_FALSE(HasCue("leave the lid. alone", 0));  // no punctuation inside the gap
  EXPECT_TRUE(HasCue("Head: no.", 2));
  EXPECT_FALSE(HasCue("no grasp is fine", 0));  // a bare "no" only as a label's value
  EXPECT_FALSE(HasCue("not only the body", 0));
  EXPECT_FALSE(HasCue("never mind the lid", 0));
  EXPECT_EQ(CueOf("you hadn't better touch it", 1).end, 2u);  // any contraction of not
  EXPECT_TRUE(IsLabelSeparator(Tokenize("Blade: no"), 1));
  EXPECT_FALSE(IsLabelSeparator(Tokenize("Blade: no"), 0));
}

TEST(CuesTest, EveryTableCueIsIndexedByItsFirstWord) {
  for (const text::NegationCue& c : text::NegationCueTable()) {
    const std::string first = c.phrase.substr(0, c.phrase.find(' '));
    const auto it = CuesByFirstWord().find(first);
    ASSERT_NE(it, CuesByFirstWord().end()) << c.phrase;
    bool found = false;
    for (const TableCue* t : it->second) found = found || t->cue == &c;
    EXPECT_TRUE(found) << c.phrase;
  }
  EXPECT_FALSE(Keepers().empty());
}

}  // namespace
}  // namespace negrasp::parser::rules
