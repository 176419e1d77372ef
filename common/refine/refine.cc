#include "common/refine/refine.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "absl/strings/str_cat.h"
#include "common/hand/hand_object.h"
#include "common/physics/protocol.h"
#include "common/random/random.h"
#include "common/scores/scores.h"

namespace negrasp::refine {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
// Clearances equal up to float rounding of the two distance paths (double here, float k-d tree).
constexpr double kClearanceSlack_m = 1e-6;
// Measured penetration may rise by this much (m) without counting as worse (float noise).
constexpr float kPenetrationSlack_m = 1e-5f;
// Below this length (m) a direction is undefined; the gradient term is skipped.
constexpr double kTinyLength_m = 1e-12;
// Nearest neighbours are queried afresh every this many steps (Energy::operator()).
constexpr int kNeighbourRefreshSteps = 4;
// Hand points farther than the margin plus this from F at a refresh are not queried against F until
// the next one: in kNeighbourRefreshSteps steps a hand point moves less (step sizes of
// refine_config.h on the hand's ~0.2 m lever arms: about 2 mm a step at most).
constexpr double kForbiddenRequery_m = 0.01;
// At a refresh, a hand point is queried against the object again unless it was this far (m)
// outside the object at its last query, counted along the nearest point's normal (s_O), plus how
// far it has moved since: s_O against a fixed tangent plane changes by at most the distance moved,
// so a skipped point stays beyond every penetration term's reach (the clearance targets are 1-2
// mm), as points do between refreshes. A point beside the object's rim, whose s_O is small while
// its distance is large, is queried at every refresh.
constexpr double kObjectRequery_m = 0.01;
// Adam (Kingma and Ba): the paper's defaults.
constexpr double kAdamBeta1 = 0.9, kAdamBeta2 = 0.999, kAdamEpsilon = 1e-8;

using Vec3 = Eigen::Vector3d;

// Finger of a link for E_spen: 0 palm, 1 first, 2 middle, 3 ring, 4 little, 5 thumb.
int FingerOfLink(int link) {
  if (link == hand::kPalm) return 0;
  if (link <= hand::kFfDistal) return 1;
  if (link <= hand::kMfDistal) return 2;
  if (link <= hand::kRfDistal) return 3;
  if (link <= hand::kLfDistal) return 4;
  return 5;
}

// E_spen keypoints: the ends and middle of every finger capsule, with its radius, and the pairs on
// different fingers.
struct Keypoints {
  std::vector<int> link;
  std::vector<Vec3> local;
  std::vector<double> radius;
  std::vector<std::pair<int, int>> pairs;
};

const Keypoints& FingerKeypoints() {
  static const Keypoints* k = [] {
    auto* out = new Keypoints;
    std::vector<int> finger;
    for (const hand::CollisionShape& s : hand::ShadowHandModel::Default().CollisionShapes()) {
      if (s.type != hand::CollisionShape::Type::kCapsule) continue;
      for (double z : {0.0, 0.5 * s.length_m, s.length_m}) {
        out->link.push_back(s.link);
        out->local.emplace_back(0, 0, z);
        out->radius.push_back(s.radius_m);
        finger.push_back(FingerOfLink(s.link));
      }
    }
    for (size_t i = 0; i < finger.size(); ++i) {
      for (size_t j = i + 1; j < finger.size(); ++j) {
        if (finger[i] != finger[j])
          out->pairs.emplace_back(static_cast<int>(i), static_cast<int>(j));
      }
    }
    return out;
  }();
  return *k;
}

// Signed distance (m) of a point in a shape's link frame to the shape, and its gradient.
double ShapeDistance(const hand::CollisionShape& s, const Vec3& p, Vec3* gradient) {
  if (s.type == hand::CollisionShape::Type::kCapsule) {
    const Vec3 v = p - Vec3(0, 0, std::clamp(p.z(), 0.0, s.length_m));
    const double n = v.norm();
    *gradient = n > kTinyLength_m ? Vec3(v / n) : Vec3::UnitX();
    return n - s.radius_m;
  }
  const Vec3 offset = p - s.center_m;
  const Vec3 sign = offset.unaryExpr([](double x) { return x < 0 ? -1.0 : 1.0; });
  const Vec3 excess = offset.cwiseAbs() - s.half_extents_m;
  const Vec3 outside = excess.cwiseMax(0.0);
  const double out_norm = outside.norm();
  if (out_norm > 0) {
    *gradient = sign.cwiseProduct(outside) / out_norm;
    return out_norm;
  }
  int axis = 0;
  const double inside = excess.maxCoeff(&axis);
  *gradient = Vec3::Zero();
  (*gradient)[axis] = sign[axis];
  return inside;
}

// s_O(h) of refine.h against object point j (the nearest to h), and its gradient in h: along
// j's outward normal when the scene has normals, else the unsigned distance.
double SurfaceDistance(const RefineScene& scene, const Vec3& h, int j, Vec3* gradient) {
  const Vec3 offset = h - scene.object->points()[j].cast<double>();
  if (scene.object_normals != nullptr && !scene.object_normals->empty()) {
    *gradient = (*scene.object_normals)[j].cast<double>();
    return offset.dot(*gradient);
  }
  const double s = offset.norm();
  *gradient = s > kTinyLength_m ? Vec3(offset / s) : Vec3::Zero();
  return s;
}

// Per candidate: the object points near each collision shape at the unrefined pose, within the
// shape's reach grown by kObjectNeighbourhood_m (the most a shape moves in one refinement).
std::vector<std::vector<int>> ShapeNeighbourhoods(const geometry::PointKdTree& object,
                                                  const Pose& pose) {
  const hand::ShadowHandModel& model = hand::ShadowHandModel::Default();
  const auto links = model.LinkTransformsEigen(pose.data());
  std::vector<std::vector<int>> near;
  for (const hand::CollisionShape& s : model.CollisionShapes()) {
    const bool capsule = s.type == hand::CollisionShape::Type::kCapsule;
    const Vec3 center = capsule ? Vec3(0, 0, 0.5 * s.length_m) : s.center_m;
    const double radius = capsule ? 0.5 * s.length_m + s.radius_m : s.half_extents_m.norm();
    const Eigen::Isometry3d to_link = links[s.link].inverse();
    std::vector<int>& kept = near.emplace_back();
    Vec3 unused;
    for (int idx : object.WithinRadius((links[s.link] * center).cast<float>(),
                                       static_cast<float>(radius) + kObjectNeighbourhood_m)) {
      const Vec3 local = to_link * object.points()[idx].cast<double>();
      if (ShapeDistance(s, local, &unused) <= kObjectNeighbourhood_m) kept.push_back(idx);
    }
  }
  return near;
}

// The energy of refine.h at one pose, its gradient and the final-selection clearance.
struct Evaluation {
  double energy = 0.0;
  EnergyTerms terms;  // unweighted
  std::array<double, hand::kPoseDim> gradient{};
  double clearance_m = std::numeric_limits<double>::infinity();
  std::array<double, hand::kNumLinks> link_distance_m{};  // d_l of every link
};

class Energy {
 public:
  // Every link gets a contact target: kContactTarget_m for the named ones, +inf (none) for the rest
  // until KeepContacts.
  // `clearance_m`: the penetration terms' c (refine_config.h: test-time refinement and synthesis
  // use different ones). `force_closure`: add E_fc over the named links (synthesis), about
  // `object_center`.
  Energy(const RefineScene& scene, const std::vector<int>& named_links,
         std::vector<std::vector<int>> near, double clearance_m, bool force_closure = false,
         const Vec3& object_center = Vec3::Zero())
      : scene_(scene),
        near_(std::move(near)),
        clearance_m_(clearance_m),
        force_closure_(force_closure),
        object_center_(object_center) {
    SetContacts(named_links);
    has_forbidden_ = scene.forbidden != nullptr && !scene.forbidden->empty();
  }

  // The named links get the contact target kContactTarget_m, every other link none.
  void SetContacts(const std::vector<int>& named_links) {
    target_.fill(std::numeric_limits<double>::infinity());
    named_ = named_links;
    for (int l : named_links) target_[l] = kContactTarget_m;
  }

  // The object-inside-hand neighbourhoods afresh at `pose` (for runs that move the hand further
  // than kObjectNeighbourhood_m).
  void RefreshNeighbourhoods(const Pose& pose) {
    near_ = ShapeNeighbourhoods(*scene_.object, pose);
  }

  // The links within the squeeze reach at `start` (`in_reach`) keep their contact: their target
  // becomes the larger of kContactTarget_m and their distance d_l at `start`, so a contact is held
  // where it is rather than pulled closer.
  void KeepContacts(const std::array<bool, hand::kNumLinks>& in_reach,
                    const std::array<double, hand::kNumLinks>& start_distance_m) {
    for (int l = 0; l < hand::kNumLinks; ++l) {
      if (in_reach[l] && !std::isfinite(target_[l])) {
        target_[l] = std::max(kContactTarget_m, start_distance_m[l]);
      }
    }
  }

  // `refresh`: query afresh every nearest neighbour that may have come within reach
  // (kObjectRequery_m, kForbiddenRequery_m). Otherwise each hand point keeps its last nearest
  // object point (its tangent plane moves little over kNeighbourRefreshSteps steps), and only the
  // hand points that were within kForbiddenRequery_m of the margin query F again (the rest cannot
  // reach the margin before the next refresh and would saturate C anyway).
  Evaluation operator()(const Pose& pose, bool refresh = true) {
    const hand::ShadowHandModel& model = hand::ShadowHandModel::Default();
    const auto links = model.LinkTransformsEigen(pose.data());
    Evaluation out;
    std::array<Vec3, hand::kNumLinks> force, moment;
    force.fill(Vec3::Zero());
    moment.fill(Vec3::Zero());
    // dE/dx = g at a point x attached to `link`.
    auto push = [&](int link, const Vec3& x, const Vec3& g) {
      force[link] += g;
      moment[link] += x.cross(g);
    };

    // Hand surface points against the object (s_O) and against F (d_F).
    const auto& local = model.surface_points_local();
    const auto& point_links = model.surface_point_links();
    std::array<double, hand::kNumLinks> link_s;
    std::array<int, hand::kNumLinks> link_arg;
    std::array<Vec3, hand::kNumLinks> link_dir;
    link_s.fill(std::numeric_limits<double>::infinity());
    link_arg.fill(-1);
    std::vector<Vec3> points(local.size());
    if (object_nearest_.size() != local.size()) {
      object_nearest_.assign(local.size(), -1);
      forbidden_nearest_.assign(local.size(), -1);
      forbidden_distance_m_.assign(local.size(), std::numeric_limits<double>::infinity());
      object_query_.assign(local.size(), {Vec3::Zero(), 0.0});
      forbidden_query_.assign(local.size(), {Vec3::Zero(), 0.0});
      refresh = true;
    }
    for (size_t i = 0; i < local.size(); ++i) {
      const int l = point_links[i];
      const Vec3 h = links[l] * local[i];
      points[i] = h;
      float unused = 0.f;
      // The last nearest point bounds the fresh search (the hand moved little since).
      const bool requery = refresh && object_query_[i].MayBeWithin(h, kObjectRequery_m);
      if (requery) {
        object_nearest_[i] = scene_.object->Nearest(h.cast<float>(), &unused, object_nearest_[i]);
      }
      Vec3 ds_dh;  // gradient of s_O at h
      const double s = SurfaceDistance(scene_, h, object_nearest_[i], &ds_dh);
      if (requery) object_query_[i] = {h, s};
      if (s < clearance_m_) {
        out.terms.penetration += clearance_m_ - s;
        out.energy += kPenetrationWeight * (clearance_m_ - s);
        push(l, h, -kPenetrationWeight * ds_dh);
      }
      if (s < link_s[l]) {
        link_s[l] = s;
        link_arg[l] = static_cast<int>(i);
        link_dir[l] = ds_dh;
      }
      if (has_forbidden_) {
        // A point that cannot have come within the margin plus kForbiddenRequery_m of F keeps its
        // nearest F point even at a refresh: its distance to that point only overestimates the
        // true one, which lies beyond the margin, so neither the barrier nor C changes.
        const double requery_m = scene_.margin_m + kForbiddenRequery_m;
        if ((refresh && forbidden_query_[i].MayBeWithin(h, requery_m)) ||
            forbidden_distance_m_[i] < requery_m) {
          forbidden_nearest_[i] =
              scene_.forbidden->Nearest(h.cast<float>(), &unused, forbidden_nearest_[i]);
          forbidden_query_[i] = {h, unused};
        }
        const Vec3 away = h - scene_.forbidden->points()[forbidden_nearest_[i]].cast<double>();
        const double d = away.norm();
        if (refresh) forbidden_distance_m_[i] = d;
        out.clearance_m = std::min(out.clearance_m, d);
        if (d < scene_.margin_m && d > kTinyLength_m) {
          out.terms.forbidden += scene_.margin_m - d;
          out.energy += kForbiddenBarrierWeight * (scene_.margin_m - d);
          push(l, h, -kForbiddenBarrierWeight * away / d);
        }
      }
    }
    // Named links onto the surface: relu(d_l − a) at the link's point of least s_O.
    for (int l = 0; l < hand::kNumLinks; ++l) {
      out.link_distance_m[l] = link_s[l];
      if (link_arg[l] < 0 || link_s[l] <= target_[l]) continue;
      out.terms.distance += link_s[l] - target_[l];
      out.energy += kContactWeight * (link_s[l] - target_[l]);
      push(l, points[link_arg[l]], kContactWeight * link_dir[l]);
    }
    if (force_closure_) AddForceClosure(points, link_arg, link_dir, push, &out);

    // Object points against the hand's shapes: relu(c − sd_hand(p)). Moving the shape by u changes
    // sd by −∇sd·u, so the point pushes on the hand with dE/dx = w ∇sd (world frame).
    const auto& shapes = model.CollisionShapes();
    for (size_t k = 0; k < shapes.size(); ++k) {
      const hand::CollisionShape& s = shapes[k];
      const Eigen::Isometry3d to_link = links[s.link].inverse();
      for (int idx : near_[k]) {
        const Vec3 p = scene_.object->points()[idx].cast<double>();
        Vec3 grad_local;
        const double sd = ShapeDistance(s, to_link * p, &grad_local);
        if (sd >= clearance_m_) continue;
        out.terms.penetration += clearance_m_ - sd;
        out.energy += kPenetrationWeight * (clearance_m_ - sd);
        push(s.link, p, kPenetrationWeight * (links[s.link].linear() * grad_local));
      }
    }

    // Fingers out of each other.
    const Keypoints& keys = FingerKeypoints();
    std::vector<Vec3> key_world(keys.link.size());
    for (size_t i = 0; i < keys.link.size(); ++i)
      key_world[i] = links[keys.link[i]] * keys.local[i];
    for (const auto& [i, j] : keys.pairs) {
      const Vec3 d = key_world[i] - key_world[j];
      const double gap = d.norm();
      const double reach = keys.radius[i] + keys.radius[j];
      if (gap >= reach || gap < kTinyLength_m) continue;
      out.terms.self_penetration += reach - gap;
      out.energy += kSelfPenetrationWeight * (reach - gap);
      push(keys.link[i], key_world[i], -kSelfPenetrationWeight * d / gap);
      push(keys.link[j], key_world[j], kSelfPenetrationWeight * d / gap);
    }

    out.gradient = model.PoseGradientFromLinkWrenchesEigen(pose.data(), force, moment);
    // E_joints (DexGraspNet): the limit violation, linear.
    for (int j = 0; j < hand::kNumJoints; ++j) {
      const double q = pose[hand::kJointOffset + j];
      if (q > hand::JointUpper(j)) {
        out.terms.joints += q - hand::JointUpper(j);
        out.energy += kJointLimitWeight * (q - hand::JointUpper(j));
        out.gradient[hand::kJointOffset + j] += kJointLimitWeight;
      } else if (q < hand::JointLower(j)) {
        out.terms.joints += hand::JointLower(j) - q;
        out.energy += kJointLimitWeight * (hand::JointLower(j) - q);
        out.gradient[hand::kJointOffset + j] -= kJointLimitWeight;
      }
    }
    return out;
  }

 private:
  // E_fc = ‖Σ n_l‖² + ‖Σ (x_l − o) × n_l‖² over the named links (DexGraspNet's force-closure
  // relaxation, docs/reference.md): x_l the link's point of least s_O, n_l the outward normal
  // there (∇s_O), o the object centre. Unit forces along the contact normals must cancel in force
  // and moment. The normals are piecewise constant in the pose (nearest-point normals), so only
  // the moment term has a gradient: dE/dx_l = 2 n_l × τ; the force term moves by the annealing's
  // accepted jumps and contact switches.
  template <typename Push>
  void AddForceClosure(const std::vector<Vec3>& points,
                       const std::array<int, hand::kNumLinks>& link_arg,
                       const std::array<Vec3, hand::kNumLinks>& link_dir, Push& push,
                       Evaluation* out) const {
    Vec3 force = Vec3::Zero(), torque = Vec3::Zero();
    for (int l : named_) {
      if (link_arg[l] < 0) continue;
      force += link_dir[l];
      torque += (points[link_arg[l]] - object_center_).cross(link_dir[l]);
    }
    out->terms.force_closure = force.squaredNorm() + torque.squaredNorm();
    out->energy += kForceClosureWeight * out->terms.force_closure;
    for (int l : named_) {
      if (link_arg[l] >= 0) {
        push(l, points[link_arg[l]], kForceClosureWeight * 2.0 * link_dir[l].cross(torque));
      }
    }
  }

  const RefineScene& scene_;
  std::vector<std::vector<int>> near_;
  double clearance_m_;
  bool force_closure_ = false;
  Vec3 object_center_;
  std::vector<int> named_;
  std::array<double, hand::kNumLinks> target_;  // per link: d_l target (m), +inf for none
  // Nearest-neighbour caches per hand surface point (see operator()).
  std::vector<int> object_nearest_, forbidden_nearest_;
  std::vector<double> forbidden_distance_m_;  // at the last refresh
  // Where a hand point was at its last query and its distance then (m): for the object s_O, for F
  // the distance to the nearest point. Either, less the distance moved since, bounds the same
  // distance now from below (against the same point or plane, by the triangle inequality).
  struct LastQuery {
    Vec3 point;
    double distance_m;
    bool MayBeWithin(const Vec3& now, double reach_m) const {
      return distance_m - (now - point).norm() < reach_m;
    }
  };
  std::vector<LastQuery> object_query_, forbidden_query_;
  bool has_forbidden_ = false;
};

// Adam's step size per pose value: translation, rotation, joints (refine_config.h).
double StepSize(int i) {
  if (i < hand::kRotationOffset) return kTranslationStep_m;
  if (i < hand::kJointOffset) return kRotationStep_rad;
  return kJointStep_rad;
}

absl::Status Invalid(const std::string& what) {
  return absl::InvalidArgumentError(absl::StrCat("refine: ", what));
}

absl::Status ValidateInputs(const RefineScene& scene, const std::vector<Pose>& poses,
                            const std::vector<std::vector<int>>& named_links,
                            const RefineConfig& config) {
  if (absl::Status s = ValidateRefineConfig(config); !s.ok()) return s;
  if (poses.empty()) return Invalid("no candidates");
  if (static_cast<int>(poses.size()) > kMaxTopK) {
    return Invalid(absl::StrCat(poses.size(), " candidates exceed the limit of ", kMaxTopK));
  }
  if (named_links.size() != poses.size()) {
    return Invalid(
        absl::StrCat(named_links.size(), " contact-link lists for ", poses.size(), " candidates"));
  }
  if (scene.object == nullptr || scene.object->empty()) return Invalid("empty object");
  if (scene.object_normals != nullptr && !scene.object_normals->empty()) {
    if (scene.object_normals->size() != scene.object->size()) {
      return Invalid(absl::StrCat(scene.object_normals->size(), " normals for ",
                                  scene.object->size(), " object points"));
    }
    for (size_t i = 0; i < scene.object_normals->size(); ++i) {
      const Eigen::Vector3f& n = (*scene.object_normals)[i];
      if (!n.allFinite() || std::abs(n.norm() - 1.f) > 1e-3f) {
        return Invalid(absl::StrCat("normal ", i, " is not a finite unit vector"));
      }
    }
  }
  if (!std::isfinite(scene.margin_m) || scene.margin_m < 0.f) {
    return Invalid(absl::StrCat("margin_m must be finite and >= 0, got ", scene.margin_m));
  }
  for (size_t k = 0; k < poses.size(); ++k) {
    for (int i = 0; i < hand::kPoseDim; ++i) {
      if (!std::isfinite(poses[k][i])) {
        return Invalid(absl::StrCat("candidate ", k, ": pose[", i, "] is not finite"));
      }
    }
    for (int link : named_links[k]) {
      if (link < 0 || link >= hand::kNumLinks) {
        return Invalid(
            absl::StrCat("candidate ", k, ": link ", link, " outside [0, ", hand::kNumLinks, ")"));
      }
    }
  }
  return absl::OkStatus();
}

// C(x) = min(clearance, m) of refine.h.
double SaturatedClearance(double clearance_m, float margin_m) {
  return std::min(clearance_m, static_cast<double>(margin_m));
}

// One candidate: Adam on the 28 pose values, keeping the admissible iterate of lowest energy.
RefinedGrasp RefineOne(const RefineScene& scene, const Pose& start, const std::vector<int>& named,
                       const RefineConfig& config) {
  Energy energy(scene, named, ShapeNeighbourhoods(*scene.object, start), kClearanceTarget_m);
  // The contacts the sampled grasp already makes are kept while its overlap is resolved: every link
  // within the physics squeeze reach (or inside the object) at the start.
  energy.KeepContacts(
      hand::LinkContactsWithCloud(*scene.object, start.data(), physics::kSqueezeReach_m).in_contact,
      energy(start).link_distance_m);
  RefinedGrasp r;
  Pose x = start, best = start;
  std::array<double, hand::kPoseDim> m{}, v{};
  double best_energy = 0.0, start_clearance = 0.0;
  int best_step = 0;
  for (int step = 0; step <= config.steps; ++step) {
    const Evaluation e = energy(x, step % kNeighbourRefreshSteps == 0);
    r.steps_run = step;
    const double c = SaturatedClearance(e.clearance_m, scene.margin_m);
    if (step == 0) {
      r.energy_before = best_energy = e.energy;
      start_clearance = c;
    } else if (c >= start_clearance - kClearanceSlack_m && e.energy < best_energy) {
      best_energy = e.energy;
      best = x;
      best_step = step;
    }
    if (e.energy == 0.0 || step == config.steps) break;
    const double bias1 = 1.0 - std::pow(kAdamBeta1, step + 1);
    const double bias2 = 1.0 - std::pow(kAdamBeta2, step + 1);
    for (int i = 0; i < hand::kPoseDim; ++i) {
      m[i] = kAdamBeta1 * m[i] + (1 - kAdamBeta1) * e.gradient[i];
      v[i] = kAdamBeta2 * v[i] + (1 - kAdamBeta2) * e.gradient[i] * e.gradient[i];
      x[i] -= StepSize(i) * (m[i] / bias1) / (std::sqrt(v[i] / bias2) + kAdamEpsilon);
    }
  }

  r.before = MeasureGrasp(scene, start);
  r.pose = start;
  r.after = r.before;
  r.energy_after = r.energy_before;
  if (best_step == 0) {
    r.rejected_reason =
        r.energy_before == 0.0 ? "nothing to refine" : "no admissible step lowered the energy";
    return r;
  }
  hand::ShadowHandModel::ClampJointsInPlace(best.data());
  const GraspMeasures after = MeasureGrasp(scene, best);
  if (SaturatedClearance(after.forbidden_clearance_m, scene.margin_m) <
      SaturatedClearance(r.before.forbidden_clearance_m, scene.margin_m) - kClearanceSlack_m) {
    r.rejected_reason = "closer to the forbidden region";
    return r;
  }
  if (after.max_penetration_m > r.before.max_penetration_m + kPenetrationSlack_m) {
    r.rejected_reason = "deeper penetration";
    return r;
  }
  r.accepted = true;
  r.pose = best;
  r.after = after;
  r.energy_after = best_energy;
  return r;
}

}  // namespace

float ForbiddenClearance(const geometry::PointKdTree& forbidden, const double* pose28) {
  if (forbidden.empty()) return kInf;
  const hand::SurfacePointDistances d = hand::SurfacePointDistancesToCloud(forbidden, pose28);
  float clearance = kInf;
  for (float v : d.distance_m) clearance = std::min(clearance, v);
  return clearance;
}

GraspMeasures MeasureGrasp(const RefineScene& scene, const Pose& pose) {
  GraspMeasures m;
  double depth = hand::MaxObjectPointDepthInHand(*scene.object, pose.data());
  if (scene.object_normals != nullptr && !scene.object_normals->empty()) {
    const hand::SurfacePointDistances d =
        hand::SurfacePointDistancesToCloud(*scene.object, pose.data());
    const std::vector<Vec3> points =
        hand::ShadowHandModel::Default().SurfacePointsEigen(pose.data());
    Vec3 unused;
    for (size_t i = 0; i < points.size(); ++i) {
      const int j = d.nearest_point[i];
      if (j >= 0) depth = std::max(depth, -SurfaceDistance(scene, points[i], j, &unused));
    }
  }
  m.max_penetration_m = static_cast<float>(depth);
  m.forbidden_clearance_m =
      scene.forbidden == nullptr ? kInf : ForbiddenClearance(*scene.forbidden, pose.data());
  m.contact_links =
      hand::LinkContactsWithCloud(*scene.object, pose.data(), scores::kContactThresholdM)
          .num_links_in_contact;
  return m;
}

absl::StatusOr<std::vector<RefinedGrasp>> RefineGrasps(
    const RefineScene& scene, const std::vector<Pose>& poses,
    const std::vector<std::vector<int>>& named_links, const RefineConfig& config) {
  if (absl::Status s = ValidateInputs(scene, poses, named_links, config); !s.ok()) return s;
  std::vector<RefinedGrasp> out;
  out.reserve(poses.size());
  for (size_t k = 0; k < poses.size(); ++k) {
    Pose start = poses[k];
    hand::ShadowHandModel::ClampJointsInPlace(start.data());
    out.push_back(RefineOne(scene, start, named_links[k], config));
  }
  return out;
}

absl::StatusOr<AnnealedGrasp> AnnealGrasp(const RefineScene& scene, const Pose& start,
                                          const std::vector<int>& contact_links,
                                          const AnnealConfig& config) {
  if (absl::Status s = ValidateAnnealConfig(config); !s.ok()) return s;
  if (absl::Status s = ValidateInputs(scene, {start}, {contact_links}, RefineConfig{}); !s.ok()) {
    return s;
  }
  if (contact_links.empty() || static_cast<int>(contact_links.size()) > kSynthesisContacts) {
    return Invalid(absl::StrCat("contact_links: need 1 to ", kSynthesisContacts, " links, got ",
                                contact_links.size()));
  }
  for (size_t i = 0; i < contact_links.size(); ++i) {
    for (size_t j = i + 1; j < contact_links.size(); ++j) {
      if (contact_links[i] == contact_links[j]) {
        return Invalid(absl::StrCat("contact_links: link ", contact_links[i], " twice"));
      }
    }
  }
  Vec3 center = Vec3::Zero();
  for (const Eigen::Vector3f& p : scene.object->points()) center += p.cast<double>();
  center /= static_cast<double>(scene.object->size());

  Pose x = start;
  hand::ShadowHandModel::ClampJointsInPlace(x.data());
  std::vector<int> contacts = contact_links;
  Energy energy(scene, contacts, ShapeNeighbourhoods(*scene.object, x), kSynthesisClearance_m,
                /*force_closure=*/true, center);
  random::Rng rng(config.seed);
  Evaluation current = energy(x);
  AnnealedGrasp out;
  out.energy_start = current.energy;
  out.start = current.terms;
  const double start_clearance = SaturatedClearance(current.clearance_m, scene.margin_m);
  Pose best = x;
  Evaluation best_eval = current;
  std::vector<int> best_contacts = contacts;
  std::array<double, hand::kPoseDim> rms{};
  const double compression = static_cast<double>(config.steps) / kDexGraspNetSteps;
  const double temperature_period =
      std::max(1.0, std::round(kAnnealTemperaturePeriod * compression));
  const double step_period = std::max(1.0, std::round(kAnnealStepPeriod * compression));
  for (int step = 1; step <= config.steps; ++step) {
    if (step % kAnnealNeighbourhoodRefreshSteps == 0) {
      energy.RefreshNeighbourhoods(x);
      current = energy(x);
    }
    // DexGraspNet's schedule compressed to this run's length (refine_config.h).
    const double temperature =
        kAnnealInitialTemperature *
        std::pow(kAnnealTemperatureDecay, std::floor(step / temperature_period));
    const double scale =
        kAnnealStepScale * std::pow(kAnnealStepDecay, std::floor(step / step_period));
    // RMSProp proposal (bias-corrected second moment, so the first step is one step size).
    Pose y = x;
    const double bias = 1.0 - std::pow(kAnnealRmsDecay, step);
    for (int i = 0; i < hand::kPoseDim; ++i) {
      const double g = current.gradient[i];
      rms[i] = kAnnealRmsDecay * rms[i] + (1 - kAnnealRmsDecay) * g * g;
      y[i] -= scale * StepSize(i) * g / (std::sqrt(rms[i] / bias) + kAdamEpsilon);
    }
    std::vector<int> proposed = contacts;
    if (rng.Bernoulli(kContactSwitchProbability)) {
      const int slot = rng.UniformInt(0, static_cast<int>(proposed.size()) - 1);
      int link = rng.UniformInt(0, hand::kNumLinks - 1);
      while (std::find(proposed.begin(), proposed.end(), link) != proposed.end()) {
        link = (link + 1) % hand::kNumLinks;
      }
      proposed[slot] = link;
    }
    energy.SetContacts(proposed);
    const Evaluation next = energy(y);
    const double drop = current.energy - next.energy;
    if (drop >= 0.0 || rng.Unit() < std::exp(drop / temperature)) {
      x = y;
      current = next;
      contacts = std::move(proposed);
      ++out.accepted_steps;
      if (SaturatedClearance(current.clearance_m, scene.margin_m) >=
              start_clearance - kClearanceSlack_m &&
          current.energy < best_eval.energy) {
        best = x;
        best_eval = current;
        best_contacts = contacts;
      }
    } else {
      energy.SetContacts(contacts);
    }
  }
  hand::ShadowHandModel::ClampJointsInPlace(best.data());
  out.pose = best;
  out.energy_end = best_eval.energy;
  out.end = best_eval.terms;
  out.contact_links = best_contacts;
  out.measures = MeasureGrasp(scene, best);
  out.passes_thresholds = out.end.force_closure < kAcceptForceClosure &&
                          out.end.distance < kAcceptDistance_m &&
                          out.measures.max_penetration_m < physics::kPenetrationThreshold_m;
  return out;
}

}  // namespace negrasp::refine
