#include "tools/eval/eval_plots.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

namespace negrasp::eval {
namespace {

namespace fs = std::filesystem;

// The shape negrasp-eval score writes: macro rates per method and the bootstrap against bon.
constexpr char kResults[] = R"({
  "cases_evaluated": 3,
  "bootstrap_vs_bon": {
    "full": {"viol": {"difference": -0.02, "low": -0.04, "high": 0.0},
             "csr": {"difference": 0.01, "low": -0.02, "high": 0.05}}%s
  },
  "methods": {
    "bon": {"cells": 2, "macro": {"viol": 0.05, "csr": 0.80}},
    "full": {"cells": 2, "macro": {"viol": 0.03, "csr": 0.81}}%s
  }
})";
constexpr char kReport[] = R"(# report

## Per cell (Viol. / CSR, %)

| cell | n | bon | full |
|---|---|---|---|
| mug/mug_handle | 2 | 0 / 100 | 0 / 50 |
| knife/knife_blade | 1 | 100 / 0 | 0 / 100 |
)";

class EvalPlotsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) /
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void Write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
  }
  void WriteResults(bool with_n_sweep) {
    char buffer[2048];
    std::snprintf(buffer, sizeof(buffer), kResults,
                  with_n_sweep ? R"(, "full@N=4": {"viol": {"low": 0.0, "high": 0.06},
                                    "csr": {"low": -0.2, "high": -0.05}})"
                               : "",
                  with_n_sweep ? R"(, "full@N=4": {"cells": 2, "macro": {"viol": 0.08,
                                    "csr": 0.66}})"
                               : "");
    Write("results.json", buffer);
  }
  absl::StatusOr<std::string> Plot(bool with_n_sweep) {
    WriteResults(with_n_sweep);
    Write("report.md", kReport);
    return WritePlots(dir_.string(), "full");
  }
  bool IsPng(const std::string& name) {
    std::ifstream in(dir_ / name, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), {});
    return bytes.size() > 1000 && bytes.substr(0, 8) == std::string("\x89PNG\r\n\x1a\n", 8);
  }
  fs::path dir_;
};

TEST_F(EvalPlotsTest, DrawsMethodsAndCellsAndReturnsTheirCaptions) {
  auto markdown = Plot(/*with_n_sweep=*/false);
  ASSERT_TRUE(markdown.ok()) << markdown.status();
  EXPECT_TRUE(IsPng("methods.png"));
  EXPECT_TRUE(IsPng("cells.png"));
  EXPECT_FALSE(fs::exists(dir_ / "versus_n.png"));  // one particle count only
  EXPECT_NE(markdown->find("](methods.png)"), std::string::npos) << *markdown;
  EXPECT_NE(markdown->find("](cells.png)"), std::string::npos) << *markdown;
  EXPECT_EQ(markdown->find("versus_n"), std::string::npos) << *markdown;
}

TEST_F(EvalPlotsTest, DrawsTheParticleSweepWhenTwoCountsExist) {
  auto markdown = Plot(/*with_n_sweep=*/true);
  ASSERT_TRUE(markdown.ok()) << markdown.status();
  EXPECT_TRUE(IsPng("versus_n.png"));
  EXPECT_NE(markdown->find("](versus_n.png)"), std::string::npos) << *markdown;
}

// The sweep tables' layout as negrasp-eval writes it (eval_tables.h: SweepTablesSection).
TEST_F(EvalPlotsTest, DrawsOnePanelPerSweptAxisFromTheTablesLayout) {
  Write("results.json", R"json({
    "cases_evaluated": 3,
    "sweep_tables": [{"title": "Table 5", "blocks": [
      {"axis": "Particles N", "rows": [{"label": "N = 4", "method": "full@N=4"},
                                       {"label": "N = 16 (final)", "method": "full"}]},
      {"axis": "Churn strength", "rows": [{"label": "eta = 0", "method": "full@eta=0"},
                                          {"label": "eta = 0.1 (final)", "method": "full"}]}]}],
    "bootstrap_vs_full": {"full@N=4": {"viol": {"difference": 0.05, "low": 0.01, "high": 0.09}}},
    "methods": {
      "full": {"cells": 2, "macro": {"viol": 0.03, "csr": 0.81, "tsr": 0.40}},
      "full@N=4": {"cells": 2, "macro": {"viol": 0.08, "csr": 0.66, "tsr": 0.30}},
      "full@eta=0": {"cells": 2, "macro": {"viol": 0.04, "csr": 0.80, "tsr": null}}
    }
  })json");
  Write("report.md", kReport);
  auto markdown = WritePlots(dir_.string(), "full");
  ASSERT_TRUE(markdown.ok()) << markdown.status();
  EXPECT_TRUE(IsPng("sweeps.png"));
  EXPECT_NE(markdown->find("](sweeps.png)"), std::string::npos) << *markdown;
}

TEST_F(EvalPlotsTest, NoSweepFigureWithoutTheTablesLayout) {
  auto markdown = Plot(/*with_n_sweep=*/true);
  ASSERT_TRUE(markdown.ok()) << markdown.status();
  EXPECT_FALSE(fs::exists(dir_ / "sweeps.png"));
}

TEST_F(EvalPlotsTest, MissingOrMalformedInputsFail) {
  auto missing = WritePlots(dir_.string(), "full");
  EXPECT_EQ(missing.status().code(), absl::StatusCode::kInternal);
  EXPECT_NE(missing.status().message().find("plot_results.py failed with status 1"),
            std::string::npos)
      << missing.status();
  // A per-cell row with a column missing is refused, not drawn shifted.
  WriteResults(/*with_n_sweep=*/false);
  Write("report.md", std::string(kReport) + "| pen/pen_cap | 1 | 0 / 0 |\n");
  EXPECT_EQ(WritePlots(dir_.string(), "full").status().code(), absl::StatusCode::kInternal);
  EXPECT_FALSE(fs::exists(dir_ / "cells.png"));
}

}  // namespace
}  // namespace negrasp::eval
