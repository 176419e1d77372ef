#include "common/instructions/instructions.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <map>
#include <set>

namespace negrasp::instructions {
namespace {

GraspFacts Facts(const std::string& category, std::vector<std::string> parts,
                 const std::vector<std::pair<int, int>>& link_parts) {
  GraspFacts f;
  f.category = category;
  f.part_names = std::move(parts);
  f.link_contact_part.fill(-1);
  std::set<int> touched;
  for (auto [link, part] : link_parts) {
    f.link_contact_part[link] = part;
    touched.insert(part);
  }
  f.touched_parts.assign(touched.begin(), touched.end());
  return f;
}

// A mixed split: mugs avoiding the handle, knives avoiding the blade, teapots avoiding spout/lid.
std::vector<NegatedRequest> MixedRequests(int per_group) {
  std::vector<NegatedRequest> out;
  for (int i = 0; i < per_group; ++i) {
    out.push_back({Facts("mug", {"mug_body", "mug_handle"}, {{0, 0}, {3, 0}, {6, 0}, {16, 0}}),
                   "mug_handle", 0.02f});
    out.push_back({Facts("knife", {"knife_blade", "knife_handle"}, {{2, 1}, {5, 1}, {15, 1}}),
                   "knife_blade", 0.03f});
    out.push_back({Facts("teapot", {"teapot_body", "teapot_spout", "teapot_handle", "teapot_lid"},
                         {{3, 2}, {6, 2}, {9, 2}, {16, 0}}),
                   i % 2 ? "teapot_spout" : "teapot_lid", 0.05f});
  }
  return out;
}

TEST(Tables, SizesMatchProtocol) {
  EXPECT_EQ(Tones().size(), 5u);
  EXPECT_EQ(ClauseOrders().size(), 3u);
  EXPECT_EQ(AvoidanceExpressions().size(), 12u);
  EXPECT_EQ(Intents().size(), 4u);
  std::set<std::string> ids;
  for (const auto& e : AvoidanceExpressions()) ids.insert(e.id);
  EXPECT_EQ(ids.size(), 12u);
  EXPECT_EQ(ExpressionIndex("never_touch"), 2);
  EXPECT_EQ(ExpressionIndex("nope"), -1);
}

TEST(Tables, EveryTemplatePassesTheFilter) {
  for (const auto& e : AvoidanceExpressions()) {
    ASSERT_FALSE(e.clauses.empty()) << e.id;
    ASSERT_FALSE(e.embedded.empty()) << e.id;
    for (const auto& list : {e.clauses, e.embedded}) {
      for (std::string t : list) {
        const size_t pos = t.find("{part}");
        ASSERT_NE(pos, std::string::npos) << t;
        t.replace(pos, 6, "handle");
        EXPECT_TRUE(HasExplicitNegativeNaming("Hold the mug by the body, " + t + ".", {"handle"}))
            << t;
      }
    }
  }
}

TEST(Filter, AcceptsOnlyANegativeNamingThePart) {
  const std::vector<std::string> handle = {"handle", "grip"};
  EXPECT_TRUE(HasExplicitNegativeNaming("Grasp the mug, but never touch the handle.", handle));
  EXPECT_TRUE(HasExplicitNegativeNaming("Don't grab the grip; hold the body.", handle));
  EXPECT_TRUE(HasExplicitNegativeNaming("Leave the handle alone and lift the mug.", handle));
  EXPECT_FALSE(HasExplicitNegativeNaming("Grasp the mug by the handle.", handle));
  // The negative is about an outcome, not the part (the paper's 18 false cues).
  EXPECT_FALSE(HasExplicitNegativeNaming("Hold the handle, do not drop it.", handle));
  EXPECT_FALSE(HasExplicitNegativeNaming("Never touch the body.", handle));
  // Whole-word matching: "handles" is not "handle", "note" is not "not".
  EXPECT_FALSE(HasExplicitNegativeNaming("Note the handles here.", {"handle"}));
  EXPECT_TRUE(
      HasExplicitNegativeNaming("Avoid the left ear cup - hold the band.", {"left ear cup"}));
}

TEST(Similarity, FourGramJaccard) {
  EXPECT_DOUBLE_EQ(FourGramSimilarity("a b c d e", "a b c d e"), 1.0);
  EXPECT_DOUBLE_EQ(FourGramSimilarity("a b c d e", "v w x y z"), 0.0);
  // grams {abcd, bcde} vs {abcd, bcdf}: 1 shared of 3.
  EXPECT_NEAR(FourGramSimilarity("A b, c d e.", "a b c d f"), 1.0 / 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(FourGramSimilarity("hi there", "hi there"), 1.0);
}

TEST(Fingers, PhrasesFollowContacts) {
  GraspFacts f = Facts("mug", {"mug_body", "mug_handle"}, {{3, 1}, {16, 1}});
  EXPECT_EQ(FingerPhrase(f, {1}), "the thumb and index finger");
  EXPECT_EQ(FingerPhrase(f, {0}), "");
  f = Facts("mug", {"mug_body"}, {{2, 0}, {5, 0}, {8, 0}, {12, 0}, {15, 0}});
  EXPECT_EQ(FingerPhrase(f, {}), "all five fingers");
  f = Facts("mug", {"mug_body"}, {{0, 0}, {2, 0}, {5, 0}});
  EXPECT_EQ(FingerPhrase(f, {}), "the palm and the index and middle fingers");
}

TEST(PartMentions, DisplayFirstAndUnambiguous) {
  const auto m = PartMentions("power_drill", "drill_body");
  ASSERT_FALSE(m.empty());
  EXPECT_EQ(m[0], "body");
  // "top" is not shared in the drill; "handle" belongs to the grip and must not name the body.
  EXPECT_EQ(std::count(m.begin(), m.end(), "handle"), 0);
  const auto pan = PartMentions("frying_pan", "pan_body");
  EXPECT_EQ(std::count(pan.begin(), pan.end(), "pan"), 0);  // the object's own name.
  EXPECT_EQ(PartMentions("unknown_thing", "unknown_thing_lever")[0], "lever");
}

TEST(Positive, NamesTouchedPartWithoutNegation) {
  GraspFacts f = Facts("mug", {"mug_body", "mug_handle"}, {{3, 1}, {6, 1}, {16, 1}});
  for (uint64_t seed = 0; seed < 50; ++seed) {
    PositiveInstruction p = WritePositive(f, seed);
    ASSERT_EQ(p.target_parts, std::vector<std::string>{"mug_handle"});
    bool named = false;
    for (const auto& m : PartMentions("mug", "mug_handle")) {
      named = named || p.text.find(m) != std::string::npos;
    }
    EXPECT_TRUE(named) << p.text;
    EXPECT_FALSE(HasExplicitNegativeNaming(p.text, PartMentions("mug", "mug_handle"))) << p.text;
    EXPECT_NE(std::find(Intents().begin(), Intents().end(), p.intent), Intents().end());
    EXPECT_EQ(p.text, WritePositive(f, seed).text);
  }
}

class NegGraspTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    requests_ = new std::vector<NegatedRequest>(MixedRequests(150));
    NegGraspOptions options;
    options.seed = 11;
    result_ = new NegGraspResult(GenerateNegGrasp(*requests_, options));
  }
  static void TearDownTestSuite() {
    delete result_;
    delete requests_;
  }
  static std::vector<NegatedRequest>* requests_;
  static NegGraspResult* result_;
};
std::vector<NegatedRequest>* NegGraspTest::requests_ = nullptr;
NegGraspResult* NegGraspTest::result_ = nullptr;

TEST_F(NegGraspTest, MostCasesAccepted) {
  EXPECT_EQ(result_->stats.requested, 450);
  EXPECT_GE(result_->stats.accepted, 430) << "dropped " << result_->stats.dropped;
  EXPECT_EQ(result_->stats.accepted + result_->stats.dropped + result_->stats.rejected_cap, 450);
}

TEST_F(NegGraspTest, EveryInstructionNamesItsForbiddenPartWithANegative) {
  for (size_t i = 0; i < requests_->size(); ++i) {
    const auto& inst = result_->instructions[i];
    if (!inst) continue;
    const NegatedRequest& req = (*requests_)[i];
    EXPECT_EQ(inst->forbidden_part, req.forbidden_part);
    EXPECT_TRUE(
        HasExplicitNegativeNaming(inst->text, PartMentions(req.facts.category, req.forbidden_part)))
        << inst->text;
    for (const auto& t : inst->target_parts) EXPECT_NE(t, req.forbidden_part);
  }
}

TEST_F(NegGraspTest, WithinGroupSimilarityBounded) {
  std::map<std::pair<std::string, std::string>, std::vector<std::string>> groups;
  for (size_t i = 0; i < requests_->size(); ++i) {
    if (const auto& inst = result_->instructions[i]) {
      groups[{(*requests_)[i].facts.category, inst->forbidden_part}].push_back(inst->text);
    }
  }
  EXPECT_EQ(groups.size(), 4u);
  for (const auto& [key, texts] : groups) {
    for (size_t a = 0; a < texts.size(); ++a) {
      for (size_t b = a + 1; b < texts.size(); ++b) {
        ASSERT_LE(FourGramSimilarity(texts[a], texts[b]), 0.55) << texts[a] << " | " << texts[b];
      }
    }
  }
}

TEST_F(NegGraspTest, ExpressionCapToneOrderCoverage) {
  std::map<std::string, int> expr, tone, order;
  int n = 0;
  for (const auto& inst : result_->instructions) {
    if (!inst) continue;
    ++n;
    ++expr[inst->expression];
    ++tone[inst->tone];
    ++order[inst->clause_order];
  }
  EXPECT_EQ(expr.size(), 12u);
  EXPECT_EQ(tone.size(), 5u);
  EXPECT_EQ(order.size(), 3u);
  for (const auto& [id, count] : expr) EXPECT_LE(count, 0.25 * n) << id;
}

TEST_F(NegGraspTest, ReasonAndTargetShares) {
  int n = 0, reasons = 0, targets = 0;
  for (const auto& inst : result_->instructions) {
    if (!inst) continue;
    ++n;
    reasons += inst->has_reason;
    targets += !inst->target_parts.empty();
  }
  ASSERT_GT(n, 0);
  EXPECT_NEAR(static_cast<double>(reasons) / n, 0.15, 0.05);
  EXPECT_NEAR(static_cast<double>(targets) / n, 0.75, 0.07);
}

TEST_F(NegGraspTest, DeterministicForASeed) {
  NegGraspOptions options;
  options.seed = 11;
  NegGraspResult again = GenerateNegGrasp(*requests_, options);
  ASSERT_EQ(again.instructions.size(), result_->instructions.size());
  for (size_t i = 0; i < again.instructions.size(); ++i) {
    ASSERT_EQ(again.instructions[i].has_value(), result_->instructions[i].has_value());
    if (again.instructions[i]) {
      EXPECT_EQ(again.instructions[i]->text, result_->instructions[i]->text);
    }
  }
  options.seed = 12;
  NegGraspResult other = GenerateNegGrasp(*requests_, options);
  int differ = 0;
  for (size_t i = 0; i < other.instructions.size(); ++i) {
    if (other.instructions[i] && result_->instructions[i] &&
        other.instructions[i]->text != result_->instructions[i]->text) {
      ++differ;
    }
  }
  EXPECT_GT(differ, 300);
}

TEST(NegGraspHooks, DedupRejectsRepeatedSentences) {
  NegGraspOptions options;
  options.max_attempts = 5;
  options.writer = [](const Directive&) {
    return std::optional<std::string>("Hold the mug by the body, but never touch the handle.");
  };
  NegGraspResult r = GenerateNegGrasp(MixedRequests(3), options);
  // Only the first mug case survives; the knife and teapot groups fail the filter.
  EXPECT_EQ(r.stats.accepted, 1);
  EXPECT_EQ(r.stats.rejected_similar, 2 * 5);
  EXPECT_GT(r.stats.rejected_filter, 0);
}

TEST(NegGraspHooks, FilterRejectsWriterWithoutNegative) {
  NegGraspOptions options;
  options.max_attempts = 3;
  options.writer = [](const Directive& d) {
    return std::optional<std::string>("Grasp the object by the " + d.forbidden_mention + ".");
  };
  NegGraspResult r = GenerateNegGrasp(MixedRequests(2), options);
  EXPECT_EQ(r.stats.accepted, 0);
  EXPECT_EQ(r.stats.rejected_filter, 6 * 3);
  EXPECT_EQ(r.stats.dropped, 6);
}

TEST(NegGraspHooks, CapHoldsWhenTheWriterManagesFewExpressions) {
  // A writer that only manages four expressions: each must still stay at or under 25 %.
  NegGraspOptions options;
  const std::set<std::string> ok = {"avoid", "never_touch", "except", "dont_grab"};
  options.writer = [&ok](const Directive& d) -> std::optional<std::string> {
    if (!ok.count(AvoidanceExpressions()[d.expression].id)) return std::nullopt;
    return TemplateWriter(d);
  };
  NegGraspResult r = GenerateNegGrasp(MixedRequests(20), options);
  std::map<std::string, int> expr;
  for (const auto& inst : r.instructions) {
    if (inst) ++expr[inst->expression];
  }
  EXPECT_GE(r.stats.accepted, 16);
  for (const auto& [id, count] : expr) {
    EXPECT_TRUE(ok.count(id)) << id;
    EXPECT_LE(count, 0.25 * r.stats.accepted + 1e-9) << id;
  }
}

}  // namespace
}  // namespace negrasp::instructions

namespace negrasp::instructions {
namespace {

TEST(Grammar, PluralObjectsAndWraps) {
  std::vector<NegatedRequest> requests;
  for (int i = 0; i < 120; ++i) {
    requests.push_back(
        {Facts("scissors", {"scissors_blades", "scissors_handles"}, {{3, 1}, {6, 1}, {16, 1}}),
         "scissors_blades", 0.02f});
  }
  NegGraspOptions options;
  options.seed = 5;
  const NegGraspResult r = GenerateNegGrasp(requests, options);
  ASSERT_GT(r.stats.accepted, 100);
  for (const auto& inst : r.instructions) {
    if (!inst) continue;
    for (const char* bad : {" hold it", " lift it", " grab it", " use it", " pass it", " hand it",
                            " raise it", " its "}) {
      EXPECT_EQ(inst->text.find(bad), std::string::npos) << inst->text;
    }
    for (const char* bad : {"Please without", "Please except", "Please the ", "Please your",
                            "Carefully never", "Could you never", "Just do not"}) {
      EXPECT_NE(inst->text.rfind(bad, 0), 0u) << inst->text;
    }
  }
  GraspFacts f =
      Facts("eyeglasses", {"glasses_frame", "glasses_left_temple", "glasses_right_temple"},
            {{3, 0}, {16, 0}});
  for (uint64_t seed = 0; seed < 40; ++seed) {
    const std::string text = WritePositive(f, seed).text;
    EXPECT_EQ(text.find(" it"), std::string::npos) << text;
  }
  // A synonym that is a word of the object's own name does not name a part.
  const auto spray = PartMentions("spray_bottle", "spray_body");
  EXPECT_EQ(std::count(spray.begin(), spray.end(), "bottle"), 0);
}

// ---- The held-out family writer (issue 16) ----

TEST(FamilyWriter, EveryFamilyWritesAFilteredSentenceForEveryRequest) {
  const std::vector<NegatedRequest> requests = MixedRequests(4);
  std::map<std::string, int> per_family;
  for (size_t i = 0; i < requests.size(); ++i) {
    for (uint64_t seed = 0; seed < 60; ++seed) {
      Directive d;
      d.request = &requests[i];
      d.target_parts = i % 2 ? std::vector<std::string>{}
                             : std::vector<std::string>{requests[i].facts.part_names[0]};
      d.want_reason = seed % 3 == 0;
      d.reason = "it is hot";
      d.forbidden_mention = PartMentions(requests[i].facts.category, requests[i].forbidden_part)[0];
      d.seed = seed * 7919 + i;
      const std::optional<std::string> text = FamilyWriter(d);
      ASSERT_TRUE(text.has_value());
      ++per_family[FamilyOf(d)];
      EXPECT_TRUE(HasExplicitNegativeNaming(*text, {d.forbidden_mention}))
          << FamilyOf(d) << ": " << *text;
      EXPECT_TRUE(std::isupper(static_cast<unsigned char>((*text)[0]))) << *text;
      EXPECT_EQ(text->find('{'), std::string::npos) << *text;
      EXPECT_EQ(*text, *FamilyWriter(d)) << "deterministic for a directive";
    }
  }
  ASSERT_EQ(per_family.size(), HeldOutFamilies().size());
  for (const auto& [family, n] : per_family) EXPECT_GE(n, 40) << family;
}

// The family writer's texts for the mug grasped by `target`, `forbidden` mentioned as
// `mention`, over 300 seeds, by family.
std::map<std::string, std::vector<std::string>> MugTexts(const std::string& target,
                                                         const std::string& forbidden,
                                                         const std::string& mention) {
  const int t = target == "mug_body" ? 0 : 1;
  const NegatedRequest mug{Facts("mug", {"mug_body", "mug_handle"}, {{0, t}, {3, t}}), forbidden,
                           0.02f};
  std::map<std::string, std::vector<std::string>> texts;
  for (uint64_t seed = 0; seed < 300; ++seed) {
    Directive d;
    d.request = &mug;
    d.target_parts = {target};
    d.forbidden_mention = mention;
    d.seed = seed;
    texts[FamilyOf(d)].push_back(*FamilyWriter(d));
  }
  return texts;
}

TEST(FamilyWriter, FamiliesReadAsIntended) {
  std::map<std::string, std::vector<std::string>> texts =
      MugTexts("mug_body", "mug_handle", "handle");
  auto any = [&texts](const std::string& family, const std::string& words) {
    for (const std::string& t : texts[family]) {
      if (t.find(words) != std::string::npos) return true;
    }
    return false;
  };
  EXPECT_TRUE(any("negation_before_part", "Not the handle: "));
  EXPECT_TRUE(any("passive", "The handle must not be touched"));
  EXPECT_TRUE(any("list", "not one of them on the handle"));  // one allowed part: no list
  EXPECT_TRUE(any("reason_first", ", do not touch the handle"));
  EXPECT_TRUE(any("coreference", "mug itself"));  // the body is the target: "the mug itself"
  EXPECT_TRUE(any("exclusive", "only by the body, never by the handle"));
  // With the body forbidden, "itself" would name the forbidden part: "its" instead.
  const auto body = MugTexts("mug_handle", "mug_body", "body");
  ASSERT_FALSE(body.at("coreference").empty());
  for (const std::string& text : body.at("coreference")) {
    EXPECT_EQ(text.find("itself"), std::string::npos) << text;
    EXPECT_NE(text.find("its body"), std::string::npos) << text;
  }
}

TEST(FamilyWriter, SelectableAndThroughTheNegGraspPipeline) {
  EXPECT_EQ(ParseWriterKind("template"), WriterKind::kTemplate);
  EXPECT_EQ(ParseWriterKind("families"), WriterKind::kFamilies);
  EXPECT_FALSE(ParseWriterKind("llm").has_value());
  const std::vector<NegatedRequest> requests = MixedRequests(60);
  NegGraspOptions options;
  options.seed = 5;
  options.writer = MakeWriter(WriterKind::kFamilies);
  const NegGraspResult families = GenerateNegGrasp(requests, options);
  options.writer = MakeWriter(WriterKind::kTemplate);
  const NegGraspResult templates = GenerateNegGrasp(requests, options);
  // The dedup bound holds for the new writer too, at little cost in dropped cases.
  EXPECT_GE(families.stats.accepted, 170) << "dropped " << families.stats.dropped;
  int differ = 0;
  for (size_t i = 0; i < requests.size(); ++i) {
    if (!families.instructions[i] || !templates.instructions[i]) continue;
    EXPECT_TRUE(HasExplicitNegativeNaming(
        families.instructions[i]->text,
        PartMentions(requests[i].facts.category, requests[i].forbidden_part)))
        << families.instructions[i]->text;
    differ += families.instructions[i]->text != templates.instructions[i]->text;
  }
  EXPECT_GE(differ, 150);
}

}  // namespace
}  // namespace negrasp::instructions
