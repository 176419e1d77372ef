#include "services/parser/rules/tokenizer.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace negrasp::parser::rules {
namespace {

std::vector<std::string> Lowers(const std::vector<Token>& tokens) {
  std::vector<std::string> out;
  for (const Token& t : tokens) out.push_back(t.lower);
  return out;
}

TEST(TokenizerTest, WordsAndMarks) {
  const std::vector<Token> t = Tokenize("Grasp the Mug, then stop; now: go!?");
  EXPECT_EQ(Lowers(t), (std::vector<std::string>{"grasp", "the", "mug", ",", "then", "stop", ";",
                                                 "now", ":", "go", "!?"}));
  EXPECT_EQ(t[0].text, "Grasp");
  EXPECT_TRUE(IsWord(t[0]));
  EXPECT_EQ(t[3].kind, TokenKind::kComma);
  EXPECT_EQ(t[6].kind, TokenKind::kSemicolon);
  EXPECT_EQ(t[8].kind, TokenKind::kColon);
  EXPECT_TRUE(IsTerminal(t[10]));
  EXPECT_TRUE(IsInnerPunct(t[3]) && !IsInnerPunct(t[10]));
  EXPECT_TRUE(t[1].space_before);
  EXPECT_FALSE(t[3].space_before);
}

TEST(TokenizerTest, ApostrophesContractionsAndPossessives) {
  const std::vector<Token> t = Tokenize("Don\u2019t touch the mug's lid; dont grab it");
  EXPECT_EQ(Lowers(t), (std::vector<std::string>{"don't", "touch", "the", "mug", "'s", "lid", ";",
                                                 "don't", "grab", "it"}));
  EXPECT_EQ(t[0].text, "Don't");
  // A quote that opens or closes a phrase is a quote token, not part of a word.
  const std::vector<Token> q = Tokenize("the 'spout'");
  ASSERT_EQ(q.size(), 4u);
  EXPECT_EQ(q[1].kind, TokenKind::kQuote);
  EXPECT_EQ(q[2].lower, "spout");
  EXPECT_FALSE(IsPunct(q[1]));
}

TEST(TokenizerTest, HyphensDashesBracketsAndSymbols) {
  const std::vector<Token> t = Tokenize("off-limits -- the lid \u2014 (or [cap]) a/b");
  EXPECT_EQ(Lowers(t), (std::vector<std::string>{"off", "limits", "-", "the", "lid", "-", "(", "or",
                                                 "(", "cap", ")", ")", "a", "/", "b"}));
  EXPECT_TRUE(t[1].hyphen_before);
  EXPECT_EQ(t[2].kind, TokenKind::kDash);
  EXPECT_EQ(t[5].kind, TokenKind::kDash);
  EXPECT_EQ(t[6].kind, TokenKind::kOpen);
  EXPECT_EQ(t[10].kind, TokenKind::kClose);
  EXPECT_TRUE(IsWord(t[13]));  // "/" stands alone as a word.
}

TEST(TokenizerTest, PhraseWordsAndAccessors) {
  EXPECT_EQ(PhraseWords("Ear cups, left!"), (std::vector<std::string>{"ear", "cups", "left"}));
  const std::vector<Token> t = Tokenize("keep off");
  EXPECT_EQ(LowerAt(t, 1), "off");
  EXPECT_EQ(LowerAt(t, 2), "");
  EXPECT_TRUE(WordAt(t, 0, "keep"));
  EXPECT_FALSE(WordAt(t, 0, "off"));
  EXPECT_FALSE(WordAt(t, 5, "keep"));
}

}  // namespace
}  // namespace negrasp::parser::rules
