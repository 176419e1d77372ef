// The report of a scored run built by hand: where each method's row goes, what the intervals
// print, and what results.json records.
#include "tools/eval/eval_report.h"

#include <gtest/gtest.h>

namespace negrasp::eval {
namespace {

using scores::ScoredCase;

// Three cases in each of the cells a/x and b/y; `viol_in_a` says whether every a/x case
// violates (no b/y case does), `csr` is every case's CSR.
MethodScores Method(bool viol_in_a, bool csr) {
  MethodScores ms;
  for (const char* cell : {"a/x", "a/x", "a/x", "b/y", "b/y", "b/y"}) {
    ScoredCase c{cell, {}};
    c.score.viol = viol_in_a && cell[0] == 'a';
    c.score.csr = csr;
    ms.cases.push_back(c);
  }
  ms.macro_cases = ms.cases;
  ms.aggregate = scores::AggregateScores(ms.cases);
  return ms;
}

ScoredRun FourMethods() {
  ScoredRun run;
  run.cases_total = 7;
  run.shared = {0, 1, 2, 3, 4, 5};
  run.failed = 1;
  run.plan = PlanCells({"a/x", "a/x", "a/x", "b/y", "b/y", "b/y"}, 1);
  run.methods = {"bon", "full", "full@N=4", "full@margin=20"};
  run.seeds = {1};
  run.scores["bon"] = Method(true, true);
  run.scores["full"] = Method(false, true);
  run.scores["full@N=4"] = Method(false, false);
  run.scores["full@margin=20"] = Method(true, false);
  return run;
}

ReportOptions Options() {
  ReportOptions options;
  options.split = "test";
  options.bootstrap_resamples = 200;
  return options;
}

TEST(MakeReportTest, RowsCarryTheirDifferenceToTheBaseline) {
  const Report report = MakeReport(FourMethods(), Options());
  // bon violates in one cell of two: macro Viol 50 %; full never does, in every draw.
  EXPECT_NE(report.markdown.find("| best-of-N (decomposed) | 50.0 | 0.0 | 0.0 | 100.0 | 0.0 |\n"),
            std::string::npos)
      << report.markdown;
  EXPECT_NE(report.markdown.find("| ours: BoN + steering (full) | 0.0 (-50.0 [-50.0, -50.0]*) |"),
            std::string::npos)
      << report.markdown;
  const nlohmann::json& full = report.results["bootstrap_vs_bon"]["full"]["viol"];
  EXPECT_DOUBLE_EQ(full["difference"].get<double>(), -0.5);
  EXPECT_TRUE(full["excludes_zero"].get<bool>());
  // Every per-case difference of a/x is the same: no cell lets the interval vary.
  EXPECT_EQ(full["cells_contributing_variance"].get<int>(), 0);
  EXPECT_EQ(report.results["cases_total"].get<int>(), 7);
  EXPECT_EQ(report.results["cases_failed"].get<int>(), 1);
}

TEST(MakeReportTest, SweepSettingsAreComparedToFullAndOtherSettingsToTheBaseline) {
  const Report report = MakeReport(FourMethods(), Options());
  EXPECT_TRUE(report.results["bootstrap_vs_full"].contains("full@N=4"));
  EXPECT_FALSE(report.results["bootstrap_vs_full"].contains("full@margin=20"));
  const size_t other = report.markdown.find("## Other settings (differences to `bon`)");
  ASSERT_NE(other, std::string::npos) << report.markdown;
  const size_t extras = report.markdown.find("## Extras");
  const std::string section = report.markdown.substr(other, extras - other);
  EXPECT_NE(section.find("| full@margin=20 | 50.0 (+0.0 [+0.0, +0.0]) |"), std::string::npos)
      << section;
  EXPECT_EQ(section.find("full@N=4"), std::string::npos) << section;
}

TEST(MakeReportTest, SeedSectionOnlyWithSeveralSeedsAndMarksDifferencesUnderSigma) {
  EXPECT_EQ(MakeReport(FourMethods(), Options()).markdown.find("Run-to-run"), std::string::npos);
  ScoredRun run = FourMethods();
  run.seeds = {1, 2};
  run.by_seed["bon"] = {Method(true, true), Method(false, true)};    // Viol 50 %, 0 %: σ 35 %
  run.by_seed["full"] = {Method(false, true), Method(false, true)};  // Viol 0 %, 25 % below
  const Report report = MakeReport(run, Options());
  EXPECT_NE(report.markdown.find("| full | 2 | 0.0 ± 0.0 (-25.0 ≈) |"), std::string::npos)
      << report.markdown;
  EXPECT_TRUE(report.results["seeds"]["full"]["viol"]["within_seed_floor_vs_bon"].get<bool>());
  EXPECT_EQ(report.results["seeds"]["bon"]["viol"]["runs"].get<int>(), 2);
}

}  // namespace
}  // namespace negrasp::eval
