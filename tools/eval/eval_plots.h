#pragma once
// The evaluation report's figures: negrasp-eval runs tools/eval/plot_results.py (matplotlib,
// Debian's python3-matplotlib) on the files it has just written, so the same script redraws the
// committed figures under docs/results/ from their tables without rerunning anything.
//
//   std::ofstream(out / "report.md") << md;   // the per-cell figure reads its table
//   ASSIGN_OR_RETURN(std::string figures, eval::WritePlots(out.string(), "full"));
//   md += figures;                            // image links with their captions
//
// Not a plotting library: the figures' contents and captions live in the script.

#include <string>

#include "absl/status/statusor.h"

namespace negrasp::eval {

// Draws methods.png, cells.png (for `cell_method`) and, when results.json holds full steering at
// two or more particle counts, versus_n.png into `out_dir` from out_dir/results.json and
// out_dir/report.md. Returns the report's figure section (markdown). Errors: INTERNAL with the
// script's exit status when it fails (a missing python3-matplotlib, unreadable inputs); the
// script says why on stderr.
absl::StatusOr<std::string> WritePlots(const std::string& out_dir, const std::string& cell_method);

}  // namespace negrasp::eval
