#include "common/geometry/point_kdtree.h"

#include <gtest/gtest.h>

#include <limits>
#include <random>

namespace negrasp::geometry {
namespace {

// Brute-force nearest point, the reference for both searches.
int BruteNearest(const std::vector<Eigen::Vector3f>& points, const Eigen::Vector3f& q) {
  int best = 0;
  for (size_t i = 1; i < points.size(); ++i) {
    if ((points[i] - q).squaredNorm() < (points[best] - q).squaredNorm())
      best = static_cast<int>(i);
  }
  return best;
}

TEST(PointKdTreeTest, HintedNearestIsTheExactNearestWhateverTheHint) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-0.1f, 0.1f);
  std::vector<Eigen::Vector3f> points(2048);
  for (auto& p : points) p = {u(rng), u(rng), u(rng)};
  const PointKdTree tree(points);
  std::uniform_int_distribution<int> any(0, static_cast<int>(points.size()) - 1);
  for (int trial = 0; trial < 500; ++trial) {
    const Eigen::Vector3f q(u(rng), u(rng), u(rng));
    const int truth = BruteNearest(points, q);
    float plain_m = 0.f, hinted_m = 0.f, far_hint_m = 0.f;
    EXPECT_EQ(tree.Nearest(q, &plain_m), truth);
    // A good hint (the truth's neighbour), a random one, and the truth itself.
    EXPECT_EQ(tree.Nearest(q, &hinted_m, any(rng)), truth);
    EXPECT_EQ(tree.Nearest(q, &far_hint_m, truth), truth);
    EXPECT_FLOAT_EQ(hinted_m, plain_m);
    EXPECT_FLOAT_EQ(far_hint_m, plain_m);
  }
}

TEST(PointKdTreeTest, HintOutOfRangeOrEmptyTreeFallsBack) {
  const PointKdTree tree({{0.f, 0.f, 0.f}, {1.f, 0.f, 0.f}});
  float d = 0.f;
  EXPECT_EQ(tree.Nearest({0.9f, 0.f, 0.f}, &d, -1), 1);
  EXPECT_EQ(tree.Nearest({0.9f, 0.f, 0.f}, &d, 7), 1);
  EXPECT_NEAR(d, 0.1f, 1e-6f);
  const PointKdTree empty(std::vector<Eigen::Vector3f>{});
  EXPECT_EQ(empty.Nearest({0.f, 0.f, 0.f}, &d, 0), -1);
  EXPECT_EQ(d, std::numeric_limits<float>::infinity());
}

}  // namespace
}  // namespace negrasp::geometry
