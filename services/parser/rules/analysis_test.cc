#include "services/parser/rules/analysis.h"

#include <gtest/gtest.h>

#include <string>

namespace negrasp::parser::rules {
namespace {

// One analysis on the mug's lexicon; returns prompt A.
std::string RewriteOf(const std::string& text, std::vector<int>* forbidden = nullptr) {
  static const CategoryLexicon* const kMug =
      new CategoryLexicon(BuildKnownLexicon(*ontology::FindCategory("mug")));
  Analysis a(*kMug, "mug", text);
  a.Run();
  if (forbidden != nullptr) *forbidden = a.Forbidden();
  return a.Rewrite("mug", a.FallbackTarget() < 0 ? "" : "body");
}

TEST(AnalysisTest, StripsTheNegatedClauseWithItsPunctuationAndConnective) {
  std::vector<int> forbidden;
  EXPECT_EQ(RewriteOf("Grasp the mug by the body but never touch the handle.", &forbidden),
            "Grasp the mug by the body.");
  EXPECT_EQ(forbidden.size(), 1u);
  EXPECT_EQ(RewriteOf("Avoid the handle, and hold the mug by its body."),
            "Hold the mug by its body.");
  EXPECT_EQ(RewriteOf("Do not touch the handle. Lift the mug."), "Lift the mug.");
}

TEST(AnalysisTest, LeadingWhileBecomesTheGraspVerb) {
  EXPECT_EQ(RewriteOf("While lifting the mug by its body, avoid the handle."),
            "Lift the mug by its body.");
  EXPECT_EQ(RewriteOf("While gripping the body, never touch the handle."), "Grip the body.");
  EXPECT_EQ(RewriteOf("When taking the mug, do not touch the handle."), "Take the mug.");
  EXPECT_EQ(RewriteOf("While you lift the mug, avoid the handle."), "Lift the mug.");
}

TEST(AnalysisTest, FragmentsGetTheGraspFrame) {
  EXPECT_EQ(RewriteOf("By the body, not the handle."), "Grasp the mug by the body.");
  EXPECT_EQ(RewriteOf("The body; never the handle."), "Grasp the mug by the body.");
}

TEST(AnalysisTest, NothingLeftFallsBackToTheAllowedPart) {
  EXPECT_EQ(RewriteOf("Nothing but the body."), "Grasp the mug by the body.");
  EXPECT_EQ(RewriteOf("Don't touch the handle!"), "Grasp the mug.");
}

TEST(AnalysisTest, TheFinalMarkIsKept) {
  EXPECT_EQ(RewriteOf("Grasp the mug \u2014 not the handle!"), "Grasp the mug!");
  EXPECT_EQ(RewriteOf("grip the mug, avoid the handle"), "Grip the mug");
}

}  // namespace
}  // namespace negrasp::parser::rules
