#pragma once
// negrasp-eval's report of a scored run (eval_scoring.h): results.json, every number the tables
// and figures show, and report.md, laid out like the paper's Tables 1-3 with the statistics of
// eval_stats.h beside them. The figures are eval_plots.h, drawn from these two files.
//
//   ReportOptions options;
//   options.split = "test";
//   Report report = MakeReport(ScoreRun(...), options);
//   std::ofstream(out / "results.json") << report.results.dump(2) << "\n";

#include <string>

#include "nlohmann/json.hpp"
#include "tools/eval/eval_scoring.h"

namespace negrasp::eval {

struct ReportOptions {
  std::string split;                // named in the title
  std::string baseline = "bon";     // the tables' bootstrap differences are taken against it
  int bootstrap_resamples = 10000;  // B
};

struct Report {
  nlohmann::json results;
  std::string markdown;  // without the figures' section (WritePlots returns it)
};

// REQUIRES: run.methods is not empty.
Report MakeReport(const ScoredRun& run, const ReportOptions& options);

}  // namespace negrasp::eval
