#include "tools/eval/eval_plots.h"

#include <algorithm>
#include <cmath>

#include "tools/export_objects/raster.h"

namespace negrasp::eval {
namespace {

using tools::Image;
using tools::Rgb;
constexpr Rgb kRed = {214, 39, 40};
constexpr Rgb kGreen = {44, 160, 44};
constexpr Rgb kGrid = {225, 225, 225};
constexpr Rgb kAxis = {60, 60, 60};
constexpr int kW = 720, kH = 360, kLeft = 40, kBottom = 30, kTop = 20, kRight = 20;

int YOf(double v) { return kH - kBottom - static_cast<int>(std::lround(v * (kH - kBottom - kTop))); }

void Frame(Image* img) {
  for (int g = 0; g <= 10; ++g) {
    const int y = YOf(g / 10.0);
    for (int x = kLeft; x < kW - kRight; ++x) img->Set(x, y, g == 0 ? kAxis : kGrid);
  }
  for (int y = kTop; y <= kH - kBottom; ++y) img->Set(kLeft, y, kAxis);
}

void FillRect(Image* img, int x0, int x1, int y0, int y1, Rgb c) {
  for (int x = std::max(0, x0); x < std::min(kW, x1); ++x) {
    for (int y = std::max(0, y0); y < std::min(kH, y1); ++y) img->Set(x, y, c);
  }
}

void Line(Image* img, int x0, int y0, int x1, int y1, Rgb c) {
  const int steps = std::max(std::abs(x1 - x0), std::abs(y1 - y0)) + 1;
  for (int s = 0; s <= steps; ++s) {
    const int x = x0 + (x1 - x0) * s / steps, y = y0 + (y1 - y0) * s / steps;
    FillRect(img, x - 1, x + 2, y - 1, y + 2, c);
  }
}

}  // namespace

absl::Status WriteBarChart(const std::string& path, const std::vector<BarGroup>& groups) {
  Image img(kW, kH, {255, 255, 255});
  Frame(&img);
  const int n = std::max<int>(1, groups.size());
  const double slot = static_cast<double>(kW - kLeft - kRight) / n;
  for (int i = 0; i < static_cast<int>(groups.size()); ++i) {
    const int x = kLeft + static_cast<int>(i * slot + slot * 0.15);
    const int bar = static_cast<int>(slot * 0.33);
    for (int k = 0; k < 2; ++k) {
      const double v = std::clamp(groups[i].values[k], 0.0, 1.0);
      FillRect(&img, x + k * bar, x + (k + 1) * bar - 2, YOf(v), YOf(0), k == 0 ? kRed : kGreen);
    }
  }
  return tools::WritePng(path, img);
}

absl::Status WriteLinePlot(const std::string& path,
                           std::vector<std::pair<double, std::array<double, 2>>> points) {
  std::sort(points.begin(), points.end());
  Image img(kW, kH, {255, 255, 255});
  Frame(&img);
  const double lo = std::log2(points.front().first), hi = std::log2(points.back().first);
  auto x_of = [&](double x) {
    const double f = hi > lo ? (std::log2(x) - lo) / (hi - lo) : 0.5;
    return kLeft + 10 + static_cast<int>(f * (kW - kLeft - kRight - 20));
  };
  for (int k = 0; k < 2; ++k) {
    for (size_t i = 0; i + 1 < points.size(); ++i) {
      Line(&img, x_of(points[i].first), YOf(points[i].second[k]), x_of(points[i + 1].first),
           YOf(points[i + 1].second[k]), k == 0 ? kRed : kGreen);
    }
    for (const auto& p : points) {
      const int x = x_of(p.first), y = YOf(p.second[k]);
      FillRect(&img, x - 4, x + 5, y - 4, y + 5, k == 0 ? kRed : kGreen);
    }
  }
  return tools::WritePng(path, img);
}

}  // namespace negrasp::eval
