// The rule parser on generated NegGrasp sentences from both instruction writers (issue 16, item
// 3): TemplateWriter, whose templates and lexicon the parser's tables were built from, and
// FamilyWriter (common/instructions), whose sentence families the rule code was not written
// against. Every (category, part) of the ontology is forbidden in turn, with another part as the
// target; each writer's sentences go through the paper's filter, dedup and cap
// (GenerateNegGrasp), then through RuleParser. Prints accuracy by writer and by family.
//
// Scoring of one sentence (the paper's F and prompt B come from the first flagged part):
//   correct     the forbidden part is flagged and no target part is;
//   first       the first flagged part is the forbidden part;
//   silent drop the forbidden part is not flagged and nothing is reported unresolved;
//   wrong part  a target part is flagged.

#include <gtest/gtest.h>

#include <iomanip>
#include <iostream>
#include <map>
#include <set>

#include "common/instructions/instructions.h"
#include "common/ontology/ontology.h"
#include "services/parser/rule_parser.h"

namespace negrasp::parser {
namespace {

// Floors under the figures this test printed when it was written (196 sentences per writer):
// template 100 % correct, 0 silent drops; families 97.4 % correct, with 4 silent drops and 4
// wrong parts, all in the passive "Contact with the X is to be avoided: the Y is held by the Z"
// (the parser flags the target Z instead). A parser change that loses ground on either writer
// fails here; fixing the passive case against this writer would make it a tuning set, not a
// held-out one.
constexpr double kMinTemplateAccuracy = 0.98;
constexpr double kMinFamilyAccuracy = 0.95;

std::vector<instructions::NegatedRequest> OntologyRequests(int repeats) {
  std::vector<instructions::NegatedRequest> out;
  for (int r = 0; r < repeats; ++r) {
    for (const ontology::CategorySpec& spec : ontology::Categories()) {
      if (spec.parts.size() < 2) continue;
      for (size_t f = 0; f < spec.parts.size(); ++f) {
        instructions::NegatedRequest req;
        req.facts.category = spec.name;
        for (const ontology::PartSpec& p : spec.parts) req.facts.part_names.push_back(p.name);
        // Another part as the target, a different one on each repeat where there are several.
        const size_t n = spec.parts.size();
        size_t t = (f + 1 + r) % n;
        if (t == f) t = (f + 1) % n;
        const int target = static_cast<int>(t);
        req.facts.link_contact_part.fill(-1);
        for (int link : {0, 3, 6, 16}) req.facts.link_contact_part[link] = target;
        req.facts.touched_parts = {target};
        req.forbidden_part = spec.parts[f].name;
        req.avoid_margin_m = 0.03f;
        out.push_back(std::move(req));
      }
    }
  }
  return out;
}

struct Tally {
  int rows = 0, correct = 0, first = 0, silent = 0, wrong = 0;
};

// Generates one writer's sentences for `requests`, parses them, prints the table and returns the
// total. `family_of` names the family of an accepted text ("" for one-family writers).
Tally ScoreWriter(const std::string& name, const instructions::SentenceWriter& writer,
                  const std::vector<instructions::NegatedRequest>& requests) {
  std::map<std::string, std::string> family_of;
  instructions::NegGraspOptions options;
  options.seed = 16;
  options.writer = [&](const instructions::Directive& d) {
    std::optional<std::string> text = writer(d);
    if (text && name == "families") family_of[*text] = instructions::FamilyOf(d);
    return text;
  };
  const instructions::NegGraspResult result = instructions::GenerateNegGrasp(requests, options);
  RuleParser rules;
  std::map<std::string, Tally> by_family;
  Tally all;
  for (size_t i = 0; i < requests.size(); ++i) {
    if (!result.instructions[i]) continue;
    const instructions::NegatedInstruction& inst = *result.instructions[i];
    const instructions::NegatedRequest& req = requests[i];
    absl::StatusOr<ParseResult> parsed = rules.Parse(req.facts.category, inst.text);
    EXPECT_TRUE(parsed.ok()) << parsed.status();
    if (!parsed.ok()) continue;
    const std::vector<std::string> got_list = parsed->ForbiddenParts();
    const std::set<std::string> got(got_list.begin(), got_list.end());
    const bool hit = got.count(req.forbidden_part) > 0;
    bool wrong = false;
    for (const std::string& t : inst.target_parts) wrong = wrong || got.count(t) > 0;
    const bool silent = !hit && parsed->unresolved.empty();
    const std::string family = name == "families" ? family_of[inst.text] : inst.clause_order;
    for (Tally* t : {&by_family[family], &all}) {
      ++t->rows;
      t->correct += hit && !wrong;
      t->first += parsed->forbidden_part == req.forbidden_part;
      t->silent += silent;
      t->wrong += wrong;
    }
    if (!hit || wrong) {
      std::cout << (silent  ? "SILENT "
                    : wrong ? "WRONG  "
                            : "MISS   ")
                << name << " " << family << " | " << req.facts.category << " | " << inst.text
                << "\n    -> [" << (got_list.empty() ? "" : got_list.front())
                << (got_list.size() > 1 ? ",..." : "") << "] want " << req.forbidden_part << "\n";
    }
  }
  const auto pct = [](int k, int n) { return n == 0 ? 0.0 : 100.0 * k / n; };
  std::cout << "\nwriter " << name << " (" << result.stats.accepted << " of "
            << result.stats.requested << " requests written):\n"
            << "| family | rows | correct | first flagged right | silent drops | wrong part |\n"
            << "|---|---|---|---|---|---|\n"
            << std::fixed << std::setprecision(1);
  for (const auto& [family, t] : by_family) {
    std::cout << "| " << family << " | " << t.rows << " | " << pct(t.correct, t.rows) << " % | "
              << pct(t.first, t.rows) << " % | " << t.silent << " | " << t.wrong << " |\n";
  }
  std::cout << "| all | " << all.rows << " | " << pct(all.correct, all.rows) << " % | "
            << pct(all.first, all.rows) << " % | " << all.silent << " | " << all.wrong << " |\n";
  return all;
}

TEST(ParserOnWriterFamiliesTest, BothWritersScoredSeparately) {
  const std::vector<instructions::NegatedRequest> requests = OntologyRequests(4);
  const Tally templates = ScoreWriter(
      "template", instructions::MakeWriter(instructions::WriterKind::kTemplate), requests);
  const Tally families = ScoreWriter(
      "families", instructions::MakeWriter(instructions::WriterKind::kFamilies), requests);
  ASSERT_GE(templates.rows, 150);
  ASSERT_GE(families.rows, 150);
  EXPECT_GE(static_cast<double>(templates.correct) / templates.rows, kMinTemplateAccuracy);
  EXPECT_EQ(templates.silent, 0);
  EXPECT_GE(static_cast<double>(families.correct) / families.rows, kMinFamilyAccuracy);
}

}  // namespace
}  // namespace negrasp::parser
