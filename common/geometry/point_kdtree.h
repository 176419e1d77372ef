#pragma once
// PointKdTree: nearest-neighbour distance queries over a fixed 3-D point set (metres).
//
// Built once per request (the forbidden region F and the object O of Algorithm 1) and queried
// many times. Backed by nanoflann. An empty tree answers +infinity for every distance.
//
//   PointKdTree tree(points);
//   float d = tree.NearestDistance({0.f, 0.f, 0.1f});
//
// Thread safety: const methods may be called concurrently.

#include <Eigen/Core>
#include <memory>
#include <vector>

namespace negrasp::geometry {

class PointKdTree {
 public:
  explicit PointKdTree(std::vector<Eigen::Vector3f> points);
  ~PointKdTree();
  PointKdTree(PointKdTree&&) noexcept;
  PointKdTree& operator=(PointKdTree&&) noexcept;
  PointKdTree(const PointKdTree&) = delete;
  PointKdTree& operator=(const PointKdTree&) = delete;

  // Euclidean distance (m) from `query` to the nearest point; +inf when the tree is empty.
  float NearestDistance(const Eigen::Vector3f& query) const;
  // Index of the nearest point and its distance; -1 and +inf when empty.
  int Nearest(const Eigen::Vector3f& query, float* distance) const;
  // The same nearest point, found faster when `hint` (an index in [0, size())) is close to it: the
  // search starts with the hint's distance as its bound, so it prunes from the first node (used for
  // a query point that has moved a little since its last query). Between points at exactly the
  // same distance it may answer a different one than the unhinted search.
  int Nearest(const Eigen::Vector3f& query, float* distance, int hint) const;
  // Indices of all points within `radius` (m) of `query`.
  std::vector<int> WithinRadius(const Eigen::Vector3f& query, float radius) const;

  size_t size() const { return points_.size(); }
  bool empty() const { return points_.empty(); }
  const std::vector<Eigen::Vector3f>& points() const { return points_; }

 private:
  struct Index;
  std::vector<Eigen::Vector3f> points_;
  std::unique_ptr<Index> index_;
};

}  // namespace negrasp::geometry
