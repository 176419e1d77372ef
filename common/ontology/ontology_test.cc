#include "common/ontology/ontology.h"

#include <set>

#include "gtest/gtest.h"

namespace negrasp::ontology {
namespace {

TEST(OntologyTest, AtLeastTwentyCategoriesWithUniqueSnakeCaseParts) {
  EXPECT_GE(Categories().size(), 20u);
  std::set<std::string> categories;
  for (const CategorySpec& c : Categories()) {
    EXPECT_TRUE(categories.insert(c.name).second) << c.name;
    ASSERT_FALSE(c.parts.empty()) << c.name;
    std::set<std::string> parts;
    for (const PartSpec& p : c.parts) {
      EXPECT_TRUE(parts.insert(p.name).second) << p.name;
      EXPECT_EQ(p.name, NormalizeName(p.name)) << p.name;
      EXPECT_EQ(p.name.rfind(c.noun + "_", 0), 0u) << p.name << " should start with " << c.noun;
      EXPECT_EQ(p.synonyms.front(), p.display);
    }
  }
}

TEST(OntologyTest, FindsByNameDisplayAndAlias) {
  ASSERT_NE(FindCategory("frying_pan"), nullptr);
  EXPECT_EQ(FindCategory("Frying Pan")->name, "frying_pan");
  EXPECT_EQ(FindCategory("skillet")->name, "frying_pan");
  EXPECT_EQ(FindCategory("spectacles")->name, "eyeglasses");
  EXPECT_EQ(FindCategory("spaceship"), nullptr);
  EXPECT_EQ(FindCategory(""), nullptr);
}

TEST(OntologyTest, PromptBIsAffirmative) {
  const CategorySpec* mug = FindCategory("mug");
  ASSERT_NE(mug, nullptr);
  EXPECT_EQ(PromptB(*mug, mug->parts[PartIndex(*mug, "mug_handle")]),
            "Grasp the mug by the handle");
  EXPECT_EQ(PromptB("frying_pan", "pan_handle"), "Grasp the frying pan by the handle");
  EXPECT_EQ(PromptB("robot", "robot_left_arm"), "Grasp the robot by the left arm");
}

TEST(OntologyTest, NormalizeName) {
  EXPECT_EQ(NormalizeName("  Left  Ear-Cup "), "left_ear_cup");
  EXPECT_EQ(NormalizeName("mug__handle"), "mug_handle");
}

}  // namespace
}  // namespace negrasp::ontology
