#include "services/parser/rules/lexicon.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "services/parser/rules/word_classes.h"

namespace negrasp::parser::rules {
namespace {

TEST(WordClassesTest, ClassesHoldTheirWords) {
  EXPECT_TRUE(In(GraspVerbs(), "grab"));
  EXPECT_TRUE(In(OutcomeWords(), "spilling"));
  EXPECT_TRUE(In(HandWords(), "thumb"));
  EXPECT_FALSE(In(HandWords(), "handle"));
  EXPECT_TRUE(In(ClauseConnectives(), "but"));
  EXPECT_TRUE(StartsClause("grasp"));  // a grasp verb starts a clause,
  EXPECT_TRUE(StartsClause("then"));   // and so does a sequencer,
  EXPECT_FALSE(StartsClause("the"));   // not a determiner.
}

TEST(WordClassesTest, GraspVerbBaseUndoesTheIngSpellingRules) {
  EXPECT_EQ(GraspVerbBase("lifting"), "lift");
  EXPECT_EQ(GraspVerbBase("holding"), "hold");
  EXPECT_EQ(GraspVerbBase("gripping"), "grip");  // doubled consonant
  EXPECT_EQ(GraspVerbBase("grabbing"), "grab");
  EXPECT_EQ(GraspVerbBase("taking"), "take");  // silent e
  EXPECT_EQ(GraspVerbBase("securing"), "secure");
  EXPECT_EQ(GraspVerbBase("carrying"), "carry");
  EXPECT_EQ(GraspVerbBase("supporting"), "support");  // two syllables: no doubling
  EXPECT_EQ(GraspVerbBase("cupping"), "");            // "cup" is no grasp verb of the list
  EXPECT_EQ(GraspVerbBase("spilling"), "");           // not a grasp verb
  EXPECT_EQ(GraspVerbBase("grasp"), "");              // not an -ing form
}

TEST(LexiconTest, KnownCategoryPhrasesLongestFirst) {
  const ontology::CategorySpec* mug = ontology::FindCategory("mug");
  ASSERT_NE(mug, nullptr);
  const CategoryLexicon lex = BuildKnownLexicon(*mug);
  EXPECT_EQ(lex.spec, mug);
  ASSERT_FALSE(lex.phrases.empty());
  bool handle = false, object = false;
  for (size_t k = 0; k < lex.phrases.size(); ++k) {
    const Phrase& p = lex.phrases[k];
    if (k > 0) {
      EXPECT_LE(p.words.size(), lex.phrases[k - 1].words.size());
    }
    if (p.words == std::vector<std::string>{"handle"}) {
      handle = true;
      EXPECT_EQ(mug->parts[p.part].name, "mug_handle");
    }
    object = object || (p.object && p.words == std::vector<std::string>{"mug"});
  }
  EXPECT_TRUE(handle);
  EXPECT_TRUE(object);
}

TEST(LexiconTest, GenericLexiconKeysAndNumber) {
  const CategoryLexicon lex = BuildGenericLexicon();
  EXPECT_EQ(lex.spec, nullptr);
  bool shoulder_strap = false;
  for (const Phrase& p : lex.phrases) {
    ASSERT_GE(p.part, 0);
    if (lex.keys[p.part] == "shoulder_strap") shoulder_strap = true;
    EXPECT_NE(lex.keys[p.part], "blades");  // plurals of listed words are dropped
  }
  EXPECT_TRUE(shoulder_strap);
}

TEST(LexiconTest, MatchAtTakesEitherNumberOnTheLastWord) {
  const std::vector<Token> t = Tokenize("avoid the ear cups, grip the mug");
  EXPECT_EQ(MatchAt(t, 2, {"ear", "cup"}), 2u);
  EXPECT_EQ(MatchAt(t, 2, {"ears", "cup"}), 0u);  // only the last word is stemmed
  EXPECT_EQ(MatchAt(t, 7, {"mug", "body"}), 0u);  // runs past the end
  EXPECT_TRUE(WordMatches("cups", "cup", /*last=*/true));
  EXPECT_FALSE(WordMatches("cups", "cup", /*last=*/false));
}

TEST(LexiconTest, PartNamesUsedAsVerbs) {
  const Phrase grip{{"grip"}, 0, false, -1};
  const Phrase handle{{"handle"}, 0, false, -1};
  EXPECT_TRUE(UsedAsVerb(Tokenize("grip the mug"), 0, grip));
  EXPECT_FALSE(UsedAsVerb(Tokenize("the grip is wet"), 1, grip));
  EXPECT_TRUE(UsedAsVerb(Tokenize("handle it with care"), 0, handle));
  EXPECT_TRUE(UsedAsVerb(Tokenize("do not tip over"), 2, Phrase{{"tip"}, 0, false, -1}));
}

}  // namespace
}  // namespace negrasp::parser::rules
