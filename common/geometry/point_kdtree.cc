#include "common/geometry/point_kdtree.h"

#include <limits>
#include <nanoflann.hpp>

namespace negrasp::geometry {

namespace {
struct CloudAdaptor {
  const std::vector<Eigen::Vector3f>* points;
  size_t kdtree_get_point_count() const { return points->size(); }
  float kdtree_get_pt(size_t idx, size_t dim) const { return (*points)[idx][dim]; }
  template <class BBox>
  bool kdtree_get_bbox(BBox&) const {
    return false;
  }
};
// nanoflann result set for one nearest neighbour whose search starts from a known bound: only
// points strictly closer than the current best are offered (searchLevel compares to worstDist()).
class BoundedNearest {
 public:
  BoundedNearest(uint32_t index, float dist_sq) : index_(index), dist_sq_(dist_sq) {}
  bool full() const { return true; }
  float worstDist() const { return dist_sq_; }
  bool addPoint(float dist_sq, uint32_t index) {
    if (dist_sq < dist_sq_) {
      dist_sq_ = dist_sq;
      index_ = index;
    }
    return true;
  }
  uint32_t index() const { return index_; }
  float dist_sq() const { return dist_sq_; }

 private:
  uint32_t index_;
  float dist_sq_;
};

using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, CloudAdaptor>,
                                                 CloudAdaptor, 3, uint32_t>;
}  // namespace

struct PointKdTree::Index {
  CloudAdaptor adaptor;
  Tree tree;
  explicit Index(const std::vector<Eigen::Vector3f>* points)
      : adaptor{points}, tree(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(10)) {
    tree.buildIndex();
  }
};

PointKdTree::PointKdTree(std::vector<Eigen::Vector3f> points) : points_(std::move(points)) {
  if (!points_.empty()) index_ = std::make_unique<Index>(&points_);
}
PointKdTree::~PointKdTree() = default;
PointKdTree::PointKdTree(PointKdTree&& other) noexcept
    : points_(std::move(other.points_)), index_(std::move(other.index_)) {
  if (index_) index_->adaptor.points = &points_;
}
PointKdTree& PointKdTree::operator=(PointKdTree&& other) noexcept {
  points_ = std::move(other.points_);
  index_ = std::move(other.index_);
  if (index_) index_->adaptor.points = &points_;
  return *this;
}

int PointKdTree::Nearest(const Eigen::Vector3f& query, float* distance) const {
  if (!index_) {
    if (distance) *distance = std::numeric_limits<float>::infinity();
    return -1;
  }
  uint32_t idx = 0;
  float dist_sq = 0.f;
  nanoflann::KNNResultSet<float, uint32_t> result(1);
  result.init(&idx, &dist_sq);
  index_->tree.findNeighbors(result, query.data(), nanoflann::SearchParams());
  if (distance) *distance = std::sqrt(dist_sq);
  return static_cast<int>(idx);
}

int PointKdTree::Nearest(const Eigen::Vector3f& query, float* distance, int hint) const {
  if (!index_ || hint < 0 || static_cast<size_t>(hint) >= points_.size()) {
    return Nearest(query, distance);
  }
  BoundedNearest result(static_cast<uint32_t>(hint), (points_[hint] - query).squaredNorm());
  index_->tree.findNeighbors(result, query.data(), nanoflann::SearchParams());
  if (distance) *distance = std::sqrt(result.dist_sq());
  return static_cast<int>(result.index());
}

float PointKdTree::NearestDistance(const Eigen::Vector3f& query) const {
  float d = 0.f;
  Nearest(query, &d);
  return d;
}

std::vector<int> PointKdTree::WithinRadius(const Eigen::Vector3f& query, float radius) const {
  std::vector<int> out;
  if (!index_) return out;
  std::vector<std::pair<uint32_t, float>> matches;
  index_->tree.radiusSearch(query.data(), radius * radius, matches, nanoflann::SearchParams());
  out.reserve(matches.size());
  for (const auto& m : matches) out.push_back(static_cast<int>(m.first));
  return out;
}

}  // namespace negrasp::geometry
