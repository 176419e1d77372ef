#include "tools/gen_dataset/grasp_synth.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "common/hand/hand_object.h"
#include "common/hand/shadow_hand.h"
#include "common/physics/protocol.h"
#include "common/random/random.h"
#include "common/refine/refine.h"

namespace negrasp::gen_dataset {
namespace {

using Eigen::Vector3d;
using hand::kJointOffset;
using hand::kNumLinks;
using hand::kPoseDim;

// Clearance stored for a part that has no points in the cloud (m).
constexpr float kNoPartClearance_m = 10.f;

using random::SplitMix64;

// Raw mt19937_64 draws (the engine is specified by the standard; its distributions are not, so
// none is used). Not common/random's Rng: the committed records (data/records) were synthesised
// from this sequence, and another generator would change every grasp it makes.
class Rng {
 public:
  explicit Rng(uint64_t seed) : gen_(SplitMix64(seed)) {}
  double Real() { return static_cast<double>(gen_() >> 11) * (1.0 / 9007199254740992.0); }
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Real(); }
  int Index(size_t n) { return n <= 1 ? 0 : static_cast<int>(gen_() % n); }
  bool Chance(double p) { return Real() < p; }
  Vector3d UnitVector() {
    const double z = Uniform(-1.0, 1.0);
    const double phi = Uniform(0.0, 2.0 * M_PI);
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    return {r * std::cos(phi), r * std::sin(phi), z};
  }

 private:
  std::mt19937_64 gen_;
};

// Signed distance to the object surface approximated from a dense point cloud: distance to the
// nearest point, negative when the query lies behind that point's outward normal.
class CloudSdf {
 public:
  explicit CloudSdf(const geometry::PointCloud& cloud) : cloud_(cloud), tree_(cloud.points) {}
  double Signed(const Vector3d& q) const {
    float d = 0.f;
    const int i = tree_.Nearest(q.cast<float>(), &d);
    if (i < 0) return std::numeric_limits<double>::infinity();
    const Vector3d p = cloud_.points[i].cast<double>();
    const Vector3d n = cloud_.normals[i].cast<double>();
    return (q - p).dot(n) >= 0.0 ? d : -static_cast<double>(d);
  }
  const geometry::PointKdTree& tree() const { return tree_; }

 private:
  const geometry::PointCloud& cloud_;
  geometry::PointKdTree tree_;
};

// Sample points of the hand's collision shapes in their link frames; a link's signed distance
// to the object is min over its samples of (sdf(sample) − radius).
struct LinkSample {
  int link;
  Vector3d local;
  double radius;
};

const std::vector<LinkSample>& LinkSamples() {
  static const std::vector<LinkSample>* const kSamples = [] {
    auto* out = new std::vector<LinkSample>();
    for (const hand::CollisionShape& s : hand::ShadowHandModel::Default().CollisionShapes()) {
      if (s.type == hand::CollisionShape::Type::kCapsule) {
        for (int k = 0; k <= 4; ++k) {
          out->push_back({s.link, Vector3d(0, 0, s.length_m * k / 4.0), s.radius_m});
        }
      } else {
        // A 3 × 3 grid on each face of the box.
        for (int axis = 0; axis < 3; ++axis) {
          for (int sign = -1; sign <= 1; sign += 2) {
            for (int a = -1; a <= 1; ++a) {
              for (int b = -1; b <= 1; ++b) {
                Vector3d u;
                u[axis] = sign;
                u[(axis + 1) % 3] = a;
                u[(axis + 2) % 3] = b;
                out->push_back({s.link, s.center_m + u.cwiseProduct(s.half_extents_m), 0.0});
              }
            }
          }
        }
      }
    }
    return out;
  }();
  return *kSamples;
}

struct Finger {
  std::vector<int> joints;  // indices into the 22 joints.
  std::vector<int> links;
};

// docs/reference.md, ShadowHand: ff J3..J0 = 0..3 (links 1-3), mf 4..7 (4-6), rf 8..11 (7-9),
// lf J4..J0 = 12..16 (10-13), th J4..J0 = 17..21 (14-16).
const std::vector<Finger>& Fingers() {
  static const std::vector<Finger>* const kFingers = new std::vector<Finger>{
      {{0, 1, 2, 3}, {1, 2, 3}},
      {{4, 5, 6, 7}, {4, 5, 6}},
      {{8, 9, 10, 11}, {7, 8, 9}},
      {{12, 13, 14, 15, 16}, {10, 11, 12, 13}},
      {{17, 18, 19, 20, 21}, {14, 15, 16}},
  };
  return *kFingers;
}

bool IsSideJoint(int j) {
  // Abduction / opposition joints move sideways: smaller steps.
  return j == 0 || j == 4 || j == 8 || j == 12 || j == 13 || j == 17 || j == 19;
}

class Evaluator {
 public:
  // clearance_m: the closing aims the links this far off the surface (SynthConfig).
  Evaluator(const CloudSdf& sdf, double clearance_m) : clearance_m_(clearance_m), sdf_(sdf) {}

  // Per-link signed distance (m) for the links in `mask` (others +inf).
  std::array<double, kNumLinks> LinkDistances(const double* pose,
                                              const std::array<bool, kNumLinks>& mask) const {
    const auto frames = hand::ShadowHandModel::Default().LinkTransformsEigen(pose);
    std::array<double, kNumLinks> d;
    d.fill(std::numeric_limits<double>::infinity());
    for (const LinkSample& s : LinkSamples()) {
      if (!mask[s.link]) continue;
      const double v = sdf_.Signed(frames[s.link] * s.local) - s.radius;
      d[s.link] = std::min(d[s.link], v);
    }
    return d;
  }

  double MinDistance(const double* pose) const {
    std::array<bool, kNumLinks> all;
    all.fill(true);
    const auto d = LinkDistances(pose, all);
    return *std::min_element(d.begin(), d.end());
  }

  // Closing objective of one finger: pull every link to the surface, punish penetration.
  double FingerCost(const double* pose, const Finger& f) const {
    std::array<bool, kNumLinks> mask{};
    for (int l : f.links) mask[l] = true;
    auto d = LinkDistances(pose, mask);
    for (double& v : d) v -= clearance_m_;
    constexpr double kTarget_m = 0.0005;
    constexpr double kPenTolerance_m = 0.001;
    double cost = 0.0;
    for (int l : f.links) {
      if (d[l] > kTarget_m) cost += d[l] - kTarget_m;
      if (d[l] < -kPenTolerance_m) cost += 20.0 * (-d[l] - kPenTolerance_m);
    }
    return cost;
  }

  double clearance_m() const { return clearance_m_; }

 private:
  double clearance_m_ = 0.0;
  const CloudSdf& sdf_;
};

void CloseFinger(const Evaluator& eval, const Finger& f, const SynthConfig& config, double* pose) {
  const auto& lower = hand::JointLowerLimits();
  const auto& upper = hand::JointUpperLimits();
  double best = eval.FingerCost(pose, f);
  double step = config.close_step_rad;
  for (int it = 0; it < config.close_iterations && best > 1e-7 && step > 0.008; ++it) {
    int best_joint = -1;
    double best_value = 0.0;
    for (int j : f.joints) {
      const double saved = pose[kJointOffset + j];
      const double scale = IsSideJoint(j) ? 0.35 : 1.0;
      for (int sign = -1; sign <= 1; sign += 2) {
        const double v = std::clamp(saved + sign * step * scale, lower[j], upper[j]);
        if (v == saved) continue;
        pose[kJointOffset + j] = v;
        const double c = eval.FingerCost(pose, f);
        if (c < best - 1e-7) {
          best = c;
          best_joint = j;
          best_value = v;
        }
      }
      pose[kJointOffset + j] = saved;
    }
    if (best_joint < 0) {
      step *= 0.5;
    } else {
      pose[kJointOffset + best_joint] = best_value;
    }
  }
}

// Opened DexGraspNet canonical μ (docs/reference.md, DexGraspNet's grasp energy) with
// jitter: flexions scaled down so the hand can approach, abductions jittered.
void OpenJoints(Rng* rng, double* pose) {
  const auto& mu = hand::CanonicalJoints();
  const auto& lower = hand::JointLowerLimits();
  const auto& upper = hand::JointUpperLimits();
  for (int j = 0; j < hand::kNumJoints; ++j) {
    double v = mu[j];
    if (j < 17) {
      v = IsSideJoint(j) ? mu[j] + rng->Uniform(-0.1, 0.1) : mu[j] * rng->Uniform(0.0, 0.4);
    } else {
      v = mu[j] + rng->Uniform(-0.2, 0.2);
    }
    pose[kJointOffset + j] = std::clamp(v, lower[j], upper[j]);
  }
}

// The annealing's initial contacts (kSynthesisContacts links): the links within the physics
// squeeze reach of the closed pose, thumb and fingertips first, then nearest first; when fewer
// touch, fingertips that do not yet (thumb first) fill the set, so that E_dis closes them.
std::vector<int> InitialContacts(const geometry::PointKdTree& object, const double* pose) {
  const hand::LinkContacts near =
      hand::LinkContactsWithCloud(object, pose, physics::kSqueezeReach_m);
  constexpr std::array<int, 5> kTips = {hand::kThDistal, hand::kFfDistal, hand::kMfDistal,
                                        hand::kRfDistal, hand::kLfDistal};
  auto is_tip = [&](int l) { return std::find(kTips.begin(), kTips.end(), l) != kTips.end(); };
  std::vector<int> touching;
  for (int l = 0; l < kNumLinks; ++l) {
    if (near.in_contact[l]) touching.push_back(l);
  }
  std::stable_sort(touching.begin(), touching.end(), [&](int a, int b) {
    if (is_tip(a) != is_tip(b)) return is_tip(a);
    return near.min_distance_m[a] < near.min_distance_m[b];
  });
  std::vector<int> out;
  for (int l : touching) {
    if (static_cast<int>(out.size()) < refine::kSynthesisContacts) out.push_back(l);
  }
  for (int l : kTips) {
    if (static_cast<int>(out.size()) >= refine::kSynthesisContacts) break;
    if (std::find(out.begin(), out.end(), l) == out.end()) out.push_back(l);
  }
  return out;
}

}  // namespace

// ---------------------------------------------------------------------------------------------

void FilterCounts::Add(const FilterCounts& o) {
  candidates += o.candidates;
  placed += o.placed;
  pass_energy += o.pass_energy;
  pass_dexgraspnet_thresholds += o.pass_dexgraspnet_thresholds;
  pass_penetration += o.pass_penetration;
  pass_contact += o.pass_contact;
  pass_opposition += o.pass_opposition;
  pass_physics += o.pass_physics;
  kept += o.kept;
}

ContactRecorder::ContactRecorder(const geometry::PointCloud& cloud, float contact_threshold_m)
    : cloud_(cloud),
      threshold_m_(contact_threshold_m),
      tree_(std::make_unique<geometry::PointKdTree>(cloud.points)) {
  std::vector<std::vector<Eigen::Vector3f>> by_part(cloud.part_names.size());
  for (size_t i = 0; i < cloud.points.size() && i < cloud.labels.size(); ++i) {
    const int l = cloud.labels[i];
    if (l >= 0 && l < static_cast<int>(by_part.size())) by_part[l].push_back(cloud.points[i]);
  }
  for (auto& pts : by_part) {
    part_trees_.push_back(std::make_unique<geometry::PointKdTree>(std::move(pts)));
  }
}

ContactRecorder::~ContactRecorder() = default;

dataset::GraspRecord ContactRecorder::Measure(const double* pose28) const {
  const hand::ShadowHandModel& model = hand::ShadowHandModel::Default();
  dataset::GraspRecord rec;
  for (int i = 0; i < kPoseDim; ++i) rec.pose[i] = static_cast<float>(pose28[i]);
  const std::vector<Vector3d> hand_points = model.SurfacePointsEigen(pose28);
  const std::vector<int>& links = model.surface_point_links();

  std::array<float, kNumLinks> link_dist;
  link_dist.fill(std::numeric_limits<float>::infinity());
  std::array<int, kNumLinks> link_point;
  link_point.fill(-1);
  std::vector<float> part_clear(part_trees_.size(), std::numeric_limits<float>::infinity());
  for (size_t k = 0; k < hand_points.size(); ++k) {
    const Eigen::Vector3f q = hand_points[k].cast<float>();
    float d = 0.f;
    const int idx = tree_->Nearest(q, &d);
    if (idx >= 0 && d < link_dist[links[k]]) {
      link_dist[links[k]] = d;
      link_point[links[k]] = idx;
    }
    for (size_t p = 0; p < part_trees_.size(); ++p) {
      if (part_trees_[p]->empty()) continue;
      part_clear[p] = std::min(part_clear[p], part_trees_[p]->NearestDistance(q));
    }
  }
  for (size_t p = 0; p < part_clear.size(); ++p) {
    if (!std::isfinite(part_clear[p])) part_clear[p] = kNoPartClearance_m;
  }
  rec.part_clearance_m = part_clear;
  for (size_t p = 0; p < part_clear.size(); ++p) {
    if (part_clear[p] < threshold_m_) rec.touched_parts.push_back(static_cast<int32_t>(p));
  }

  rec.link_contact_part.fill(-1);
  std::vector<std::pair<float, int>> touching;  // (distance, link)
  for (int l = 0; l < kNumLinks; ++l) {
    if (link_point[l] >= 0 && link_dist[l] < threshold_m_) {
      rec.link_contact_part[l] = cloud_.labels.empty() ? -1 : cloud_.labels[link_point[l]];
      touching.push_back({link_dist[l], l});
    }
  }
  // One slot per touching link, the 8 closest, ordered by link index (dataset.h).
  std::sort(touching.begin(), touching.end());
  if (touching.size() > dataset::kNumContactSlots) touching.resize(dataset::kNumContactSlots);
  std::sort(touching.begin(), touching.end(),
            [](const auto& a, const auto& b) { return a.second < b.second; });
  for (size_t s = 0; s < touching.size(); ++s) {
    const int l = touching[s].second;
    const Eigen::Vector3f& p = cloud_.points[link_point[l]];
    rec.contacts[s].xyz = {p.x(), p.y(), p.z()};
    rec.contacts[s].occupied = 1.f;
    rec.contacts[s].link = l;
  }
  rec.penetration_m = static_cast<float>(hand::MaxObjectPointDepthInHand(*tree_, pose28));
  return rec;
}

float ContactOpposition(const dataset::GraspRecord& record, const geometry::PointCloud& cloud,
                        const geometry::PointKdTree& tree) {
  std::vector<Eigen::Vector3f> normals;
  for (const dataset::ContactSlot& s : record.contacts) {
    if (s.occupied < 0.5f) continue;
    float d = 0.f;
    const int i = tree.Nearest(Eigen::Vector3f(s.xyz[0], s.xyz[1], s.xyz[2]), &d);
    if (i >= 0 && i < static_cast<int>(cloud.normals.size())) normals.push_back(cloud.normals[i]);
  }
  float best = -1.f;
  for (size_t a = 0; a < normals.size(); ++a) {
    for (size_t b = a + 1; b < normals.size(); ++b) {
      best = std::max(best, -normals[a].dot(normals[b]));
    }
  }
  return best;
}

int ContactRecorder::NumContactLinks(const dataset::GraspRecord& record) {
  int n = 0;
  for (int32_t p : record.link_contact_part) n += p >= 0;
  return n;
}

SynthResult SynthesizeGrasps(const objects::ObjectInstance& object,
                             const geometry::PointCloud& cloud, const SynthConfig& config,
                             uint64_t seed) {
  SynthResult result;
  Rng rng(seed);
  const geometry::PointCloud dense =
      objects::SampleObjectPoints(object, 6000, SplitMix64(seed + 17));
  const CloudSdf sdf(dense);
  const Evaluator eval(sdf, config.clearance_m);
  const ContactRecorder recorder(cloud, config.contact_threshold_m);
  const std::vector<objects::PartRegion> regions = objects::PartRegions(dense);
  const refine::RefineScene scene{&sdf.tree(), &dense.normals, nullptr, 0.f};

  // Parts worth aiming at (at least 1 % of the surface), in a random cycling order.
  std::vector<std::vector<int>> part_points(object.part_names.size());
  for (size_t i = 0; i < dense.points.size(); ++i) {
    const int l = dense.labels[i];
    if (l >= 0 && l < static_cast<int>(part_points.size())) part_points[l].push_back(i);
  }
  std::vector<int> targets;
  for (size_t p = 0; p < part_points.size(); ++p) {
    if (part_points[p].size() >= dense.points.size() / 100) targets.push_back(p);
  }
  if (targets.empty()) return result;
  for (size_t i = targets.size(); i > 1; --i) std::swap(targets[i - 1], targets[rng.Index(i)]);
  std::vector<int> kept_per_part(object.part_names.size(), 0);
  std::vector<int> failed_per_part(object.part_names.size(), 0);

  const int budget = config.grasps_per_object * config.candidates_per_grasp;
  for (int attempt = 0;
       attempt < budget && static_cast<int>(result.grasps.size()) < config.grasps_per_object;
       ++attempt) {
    // Aim at the part with the fewest kept grasps so far, discounting parts that keep failing
    // (ties: cycling order), so the grasps touch different parts.
    auto score = [&](int p) { return kept_per_part[p] + 0.2 * failed_per_part[p]; };
    int target = targets[attempt % targets.size()];
    for (int t : targets) {
      if (score(t) < score(target)) target = t;
    }
    ++failed_per_part[target];  // undone below when the candidate is kept.
    ++result.counts.candidates;
    const std::vector<int>& pts = part_points[target];
    const int pick = pts[rng.Index(pts.size())];
    const Vector3d s = dense.points[pick].cast<double>();
    const Vector3d n = dense.normals[pick].cast<double>().normalized();

    // Hand frame: y = n (the palm, −y, faces the object), z (fingers) across the part's major
    // axis most of the time so the fingers wrap around it, plus a random roll.
    Vector3d z;
    const Vector3d major = regions[target].axes.col(0).cast<double>();
    Vector3d across = n.cross(major);
    if (rng.Chance(0.7) && across.norm() > 0.3) {
      z = across.normalized() * (rng.Chance(0.5) ? 1.0 : -1.0);
    } else {
      Vector3d r = rng.UnitVector();
      z = (r - r.dot(n) * n);
      if (z.norm() < 1e-6) z = n.unitOrthogonal();
      z.normalize();
    }
    z = Eigen::AngleAxisd(rng.Uniform(-0.3, 0.3), n) * z;
    const Vector3d x = n.cross(z);
    Eigen::Matrix3d R;
    R.col(0) = x;
    R.col(1) = n;
    R.col(2) = z;
    // Grasp centre in the hand frame: on the palm face between its middle and the knuckles.
    const Vector3d g(0.011 + rng.Uniform(-0.012, 0.012), -0.0111, rng.Uniform(0.035, 0.095));

    double pose[kPoseDim];
    const Eigen::AngleAxisd aa(R);
    const Vector3d rot = aa.angle() * aa.axis();
    OpenJoints(&rng, pose);
    Vector3d t = s - R * g + 0.06 * n;
    auto set_t = [&](const Vector3d& v) {
      for (int k = 0; k < 3; ++k) pose[k] = v[k];
    };
    for (int k = 0; k < 3; ++k) pose[3 + k] = rot[k];
    set_t(t);
    // Approach along −n in 2 mm steps until some link touches.
    bool placed = false;
    for (int step = 0; step < 70; ++step) {
      if (eval.MinDistance(pose) <= 0.001 + eval.clearance_m()) {
        placed = true;
        break;
      }
      t -= 0.002 * n;
      set_t(t);
    }
    if (!placed) continue;
    ++result.counts.placed;
    // Back off a random gap: half the grasps keep the palm on the surface.
    if (!rng.Chance(0.5)) {
      t += rng.Uniform(0.0, 0.012) * n;
      set_t(t);
    }
    // Close the fingers, thumb last so it opposes the closed fingers.
    for (const Finger& f : Fingers()) CloseFinger(eval, f, config, pose);
    if (config.anneal_steps > 0) {
      refine::Pose start;
      std::copy(pose, pose + kPoseDim, start.begin());
      refine::AnnealConfig anneal;
      anneal.steps = config.anneal_steps;
      anneal.seed = SplitMix64(seed ^ SplitMix64(static_cast<uint64_t>(attempt) + 1));
      const absl::StatusOr<refine::AnnealedGrasp> annealed =
          refine::AnnealGrasp(scene, start, InitialContacts(sdf.tree(), pose), anneal);
      // The gate is the protocol's: estimated penetration under 1 mm (with the contact-link and
      // physics filters below). DexGraspNet's E_fc and E_dis thresholds are counted, not applied:
      // on data/tiny's objects E_fc < 0.3 kept a third as many candidates with no gain in the
      // stable share under physics (README, "Energy-based synthesis").
      if (!annealed.ok() ||
          annealed->measures.max_penetration_m >= physics::kPenetrationThreshold_m) {
        continue;
      }
      if (annealed->passes_thresholds) ++result.counts.pass_dexgraspnet_thresholds;
      std::copy(annealed->pose.begin(), annealed->pose.end(), pose);
    }
    ++result.counts.pass_energy;

    dataset::GraspRecord rec = recorder.Measure(pose);
    const float dense_depth = static_cast<float>(hand::MaxObjectPointDepthInHand(sdf.tree(), pose));
    rec.penetration_m = std::max(rec.penetration_m, dense_depth);
    // A link swallowed by a thick part has no surface point inside it: catch it by the signed
    // distance of its samples.
    const double min_signed = eval.MinDistance(pose);
    const float depth = std::max(rec.penetration_m, static_cast<float>(-min_signed));
    if (depth > config.max_penetration_m) continue;
    rec.penetration_m = depth;
    ++result.counts.pass_penetration;
    if (ContactRecorder::NumContactLinks(rec) < config.min_contact_links) continue;
    ++result.counts.pass_contact;
    if (config.min_opposition > 0.f &&
        ContactOpposition(rec, cloud, recorder.tree()) < config.min_opposition) {
      continue;
    }
    ++result.counts.pass_opposition;
    if (config.physics) {
      rec.stable = config.physics(object, pose);
      if (rec.stable == 0) continue;
    }
    ++result.counts.pass_physics;
    rec.object_id = object.id;
    rec.target_part = target;
    ++kept_per_part[target];
    --failed_per_part[target];
    result.grasps.push_back(std::move(rec));
    ++result.counts.kept;
  }
  return result;
}

}  // namespace negrasp::gen_dataset
