// The rule backend on the held-out negation table (testdata/heldout_negations.tsv, issue 17):
// hand-written phrasings by family, never read by the rule code and not used to tune it. Prints
// accuracy by family, the silent-drop rate and the wrong-part rate, and checks every prompt A.
//
// Scoring of one row:
//   correct     the forbidden set equals the expected set, and an unresolved negation is
//               reported exactly when the row expects one;
//   silent drop the row forbids something (or expects an unresolved report) but the parse misses
//               an expected part and reports nothing unresolved: the constraint vanished;
//   wrong part  the parse forbids a part the row does not (the target, or a neighbour).

#include <gtest/gtest.h>

#include <iomanip>
#include <iostream>
#include <map>
#include <set>

#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "common/ontology/ontology.h"
#include "services/parser/negation_cues.h"
#include "services/parser/rewrite_check.h"
#include "services/parser/rule_parser.h"
#include "services/parser/test_tables.h"

namespace negrasp::parser {
namespace {

// The bar for the held-out table.
constexpr double kMinAccuracy = 0.95;
constexpr double kMaxWrongPartRate = 0.01;

struct Row {
  std::string family, category, instruction;
  std::set<std::string> forbidden;
  std::string unresolved;  // "" when none is expected.
};

std::vector<Row> LoadHeldOut(const std::string& file_name) {
  std::vector<Row> rows;
  for (const std::vector<std::string>& f : ReadTestTable(file_name, 5)) {
    Row row{f[0], f[1], f[2], {}, f[4] == "-" ? "" : f[4]};
    if (f[3] != "-") {
      for (absl::string_view p : absl::StrSplit(f[3], ',')) row.forbidden.emplace(p);
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

struct Tally {
  int rows = 0, correct = 0, silent = 0, wrong = 0, bad_rewrite = 0;
};

// Scores every row of `file_name`, prints the misses and the by-family table; returns the total.
Tally ScoreTable(const std::string& file_name) {
  const std::vector<Row> rows = LoadHeldOut(file_name);
  RuleParser rules;
  std::map<std::string, Tally> by_family;
  Tally all;
  for (const Row& row : rows) {
    const ontology::CategorySpec* spec = ontology::FindCategory(row.category);
    EXPECT_NE(spec, nullptr) << row.category;
    if (spec == nullptr) continue;
    for (const std::string& p : row.forbidden) {
      EXPECT_GE(ontology::PartIndex(*spec, p), 0) << p << " is not a part of " << row.category;
    }
    absl::StatusOr<ParseResult> parsed = rules.Parse(row.category, row.instruction);
    EXPECT_TRUE(parsed.ok()) << parsed.status();
    if (!parsed.ok()) continue;
    const ParseResult& r = *parsed;
    const std::vector<std::string> got_list = r.ForbiddenParts();
    const std::set<std::string> got(got_list.begin(), got_list.end());
    const bool reported = !r.unresolved.empty();
    const bool expects_report = !row.unresolved.empty();
    bool missed = false, wrong = false;
    for (const std::string& p : row.forbidden) missed = missed || got.count(p) == 0;
    for (const std::string& p : got) wrong = wrong || row.forbidden.count(p) == 0;
    const bool correct = !missed && !wrong && reported == expects_report;
    const bool silent = (missed || (expects_report && got.empty())) && !reported;
    const std::string problem = RewriteProblem(r.positive_instruction);
    for (Tally* t : {&by_family[row.family], &all}) {
      ++t->rows;
      t->correct += correct;
      t->silent += silent;
      t->wrong += wrong;
      t->bad_rewrite += !problem.empty();
    }
    if (!correct || !problem.empty()) {
      std::vector<std::string> notes;
      for (const UnresolvedNegation& u : r.unresolved) {
        notes.push_back(u.reason + " \"" + u.phrase + "\"");
      }
      std::cout << (silent     ? "SILENT "
                    : wrong    ? "WRONG  "
                    : !correct ? "MISS   "
                               : "       ")
                << row.family << " | " << row.category << " | " << row.instruction << "\n    -> \""
                << r.positive_instruction << "\" [" << absl::StrJoin(got_list, ",") << "] want ["
                << absl::StrJoin(row.forbidden, ",") << "]"
                << (notes.empty() ? "" : " unresolved: " + absl::StrJoin(notes, "; "))
                << (problem.empty() ? "" : " rewrite " + problem) << "\n";
    }
  }
  const auto pct = [](int k, int n) { return n == 0 ? 0.0 : 100.0 * k / n; };
  std::cout << "\n"
            << file_name
            << ":\n| family | rows | correct | silent drops | wrong part | bad prompt A |\n"
            << "|---|---|---|---|---|---|\n"
            << std::fixed << std::setprecision(1);
  for (const auto& [family, t] : by_family) {
    std::cout << "| " << family << " | " << t.rows << " | " << pct(t.correct, t.rows) << " % | "
              << t.silent << " | " << t.wrong << " | " << t.bad_rewrite << " |\n";
  }
  std::cout << "| all | " << all.rows << " | " << pct(all.correct, all.rows) << " % | "
            << all.silent << " (" << pct(all.silent, all.rows) << " %) | " << all.wrong << " ("
            << pct(all.wrong, all.rows) << " %) | " << all.bad_rewrite << " |\n";
  return all;
}

TEST(RuleParserHeldOutTest, ByFamily) {
  const Tally all = ScoreTable("heldout_negations.tsv");
  ASSERT_GE(all.rows, 300) << "the held-out table must hold at least 300 rows";
  EXPECT_GE(static_cast<double>(all.correct) / all.rows, kMinAccuracy);
  EXPECT_EQ(all.silent, 0);
  EXPECT_LE(static_cast<double>(all.wrong) / all.rows, kMaxWrongPartRate);
  EXPECT_EQ(all.bad_rewrite, 0);
}

// The second table, written after the first had been used to find bugs: never silent and
// every prompt A well formed; its accuracy and wrong-part rate are printed, not required (60
// rows: one row is 1.7 %).
TEST(RuleParserHeldOutTest, FreshTable) {
  const Tally all = ScoreTable("heldout_negations_fresh.tsv");
  ASSERT_GE(all.rows, 60);
  EXPECT_EQ(all.silent, 0);
  EXPECT_EQ(all.bad_rewrite, 0);
}

// The checker of prompt A catches what it is meant to catch (a fault put there on purpose).
TEST(RuleParserHeldOutTest, RewriteCheckerCatchesBrokenRewrites) {
  EXPECT_EQ(RewriteProblem("Lift the kettle by the handle, and the spout should see."),
            "ends in \"see\"");
  EXPECT_EQ(RewriteProblem("Hold the mug but never the handle."), "keeps the cue \"never\"");
  EXPECT_EQ(RewriteProblem("Grip."), "is the one word \"grip\"");
  EXPECT_EQ(RewriteProblem("Hold the spray bottle by the body; and the lid must."),
            "ends in \"must\"");
  EXPECT_EQ(RewriteProblem(""), "empty");
  EXPECT_EQ(RewriteProblem("Lift the kettle by the handle."), "");
}

}  // namespace
}  // namespace negrasp::parser
