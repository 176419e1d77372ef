#pragma once
// Small PNG plots for the evaluation report (no text: the report's captions name the series).

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "absl/status/status.h"

namespace negrasp::eval {

struct BarGroup {
  std::string label;
  std::array<double, 2> values;  // [Viol, CSR] in [0, 1]
};
// One group per method, left to right in order: a red bar (Viol) and a green bar (CSR), with
// grid lines every 10 %.
absl::Status WriteBarChart(const std::string& path, const std::vector<BarGroup>& groups);
// Lines of Viol (red) and CSR (green) against x on a log2 axis.
absl::Status WriteLinePlot(const std::string& path,
                           std::vector<std::pair<double, std::array<double, 2>>> points);

}  // namespace negrasp::eval
