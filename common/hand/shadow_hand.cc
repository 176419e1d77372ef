// Plain (Eigen, double precision) half of the ShadowHand model: tables, forward kinematics,
// collision shapes, surface points, posed meshes. The torch half is shadow_hand_torch.cc.

#include "common/hand/shadow_hand.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "common/geometry/primitives.h"
#include "common/hand/link_names.h"
#include "common/hand/shadow_hand_internal.h"

namespace negrasp::hand {
namespace {

struct JointRow {
  const char* name;
  double lower, upper;
};

// docs/reference.md, ShadowHand, "Joint order and limits" (DexGraspNet / DexGYS).
constexpr JointRow kJoints[kNumJoints] = {
    {"FFJ3", -0.349, 0.349}, {"FFJ2", 0.0, 1.571},    {"FFJ1", 0.0, 1.571}, {"FFJ0", 0.0, 1.571},
    {"MFJ3", -0.349, 0.349}, {"MFJ2", 0.0, 1.571},    {"MFJ1", 0.0, 1.571}, {"MFJ0", 0.0, 1.571},
    {"RFJ3", -0.349, 0.349}, {"RFJ2", 0.0, 1.571},    {"RFJ1", 0.0, 1.571}, {"RFJ0", 0.0, 1.571},
    {"LFJ4", 0.0, 0.785},    {"LFJ3", -0.349, 0.349}, {"LFJ2", 0.0, 1.571}, {"LFJ1", 0.0, 1.571},
    {"LFJ0", 0.0, 1.571},    {"THJ4", -1.047, 1.047}, {"THJ3", 0.0, 1.222}, {"THJ2", -0.209, 0.209},
    {"THJ1", -0.524, 0.524}, {"THJ0", -1.571, 0.0},
};

Eigen::Isometry3d RootTransform(const double* pose) {
  Eigen::Isometry3d root = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d aa(pose[kRotationOffset], pose[kRotationOffset + 1],
                           pose[kRotationOffset + 2]);
  const double angle = aa.norm();
  if (angle > 1e-12) root.linear() = Eigen::AngleAxisd(angle, aa / angle).toRotationMatrix();
  root.translation() = Eigen::Vector3d(pose[kTranslationOffset], pose[kTranslationOffset + 1],
                                       pose[kTranslationOffset + 2]);
  return root;
}

// All 23 body frames in the object frame: T_child = T_parent Trans(pos) Rot(quat) Rot(axis, q).
std::array<Eigen::Isometry3d, internal::kNumBodies> BodyTransforms(const double* pose) {
  const auto& bodies = internal::Bodies();
  std::array<Eigen::Isometry3d, internal::kNumBodies> frames;
  frames[0] = RootTransform(pose);
  for (int b = 1; b < internal::kNumBodies; ++b) {
    const internal::Body& body = bodies[b];
    Eigen::Isometry3d local = Eigen::Isometry3d::Identity();
    local.translation() = body.pos;
    local.linear() = body.rot.toRotationMatrix() *
                     Eigen::AngleAxisd(pose[kJointOffset + b - 1], body.axis).toRotationMatrix();
    frames[b] = frames[body.parent] * local;
  }
  return frames;
}

geometry::TriangleMesh ShapeMesh(const CollisionShape& s, int segments) {
  if (s.type == CollisionShape::Type::kCapsule) {
    return geometry::MakeCapsule(
        static_cast<float>(s.radius_m), static_cast<float>(s.length_m), std::max(2, segments / 4),
        segments, Eigen::Affine3f(Eigen::Translation3f(0.f, 0.f, 0.5f * s.length_m)));
  }
  return geometry::MakeBox(s.half_extents_m.cast<float>(),
                           Eigen::Affine3f(Eigen::Translation3f(s.center_m.cast<float>())));
}

}  // namespace

// ---- Tables ----

std::string_view JointName(int joint) {
  return joint >= 0 && joint < kNumJoints ? kJoints[joint].name : "";
}
double JointLower(int joint) { return kJoints[joint].lower; }
double JointUpper(int joint) { return kJoints[joint].upper; }

const std::array<double, kNumJoints>& JointLowerLimits() {
  static const std::array<double, kNumJoints> limits = [] {
    std::array<double, kNumJoints> a;
    for (int j = 0; j < kNumJoints; ++j) a[j] = kJoints[j].lower;
    return a;
  }();
  return limits;
}
const std::array<double, kNumJoints>& JointUpperLimits() {
  static const std::array<double, kNumJoints> limits = [] {
    std::array<double, kNumJoints> a;
    for (int j = 0; j < kNumJoints; ++j) a[j] = kJoints[j].upper;
    return a;
  }();
  return limits;
}

Eigen::Vector3d JointAxis(int joint) { return internal::Bodies()[joint + 1].axis; }

std::string_view LinkName(int link) {
  if (link == kNoLink) return kNoLinkName;
  return link >= 0 && link < kNumLinks ? kLinkNames[link] : "";
}
int LinkFromName(std::string_view name) {
  for (int l = 0; l < kNumLinks; ++l) {
    if (name == kLinkNames[l]) return l;
  }
  return -1;
}
int JointFromName(std::string_view name) {
  for (int j = 0; j < kNumJoints; ++j) {
    if (name == kJoints[j].name) return j;
  }
  return -1;
}

const std::array<double, kNumJoints>& CanonicalJoints() {
  // docs/reference.md, DexGraspNet's grasp energy: the initial joint vector mu.
  static const std::array<double, kNumJoints> mu = {
      0.1, 0, 0.6, 0, 0, 0, 0.6, 0, -0.1, 0, 0.6, 0, 0, -0.2, 0, 0.6, 0, 0, 1.2, 0, -0.2, 0};
  return mu;
}

void NormalizePose(const double* pose, double* out) {
  for (int k = 0; k < 3; ++k)
    out[kTranslationOffset + k] = pose[kTranslationOffset + k] / kTranslationRange_m;
  for (int k = 0; k < 3; ++k)
    out[kRotationOffset + k] = pose[kRotationOffset + k] / kRotationRange_rad;
  for (int j = 0; j < kNumJoints; ++j) {
    const double mid = 0.5 * (kJoints[j].upper + kJoints[j].lower);
    const double half = 0.5 * (kJoints[j].upper - kJoints[j].lower);
    out[kJointOffset + j] = (pose[kJointOffset + j] - mid) / half;
  }
}

void DenormalizePose(const double* normalized, double* out) {
  for (int k = 0; k < 3; ++k)
    out[kTranslationOffset + k] = normalized[kTranslationOffset + k] * kTranslationRange_m;
  for (int k = 0; k < 3; ++k)
    out[kRotationOffset + k] = normalized[kRotationOffset + k] * kRotationRange_rad;
  for (int j = 0; j < kNumJoints; ++j) {
    const double mid = 0.5 * (kJoints[j].upper + kJoints[j].lower);
    const double half = 0.5 * (kJoints[j].upper - kJoints[j].lower);
    out[kJointOffset + j] = normalized[kJointOffset + j] * half + mid;
  }
}

double SignedDistanceToShape(const CollisionShape& s, const Eigen::Vector3d& p) {
  if (s.type == CollisionShape::Type::kCapsule) {
    const double z = std::clamp(p.z(), 0.0, s.length_m);
    return (p - Eigen::Vector3d(0, 0, z)).norm() - s.radius_m;
  }
  // Box: outside distance from the clamped excess, inside the largest (negative) margin.
  const Eigen::Vector3d q = (p - s.center_m).cwiseAbs() - s.half_extents_m;
  const double outside = q.cwiseMax(0.0).norm();
  const double inside = std::min(q.maxCoeff(), 0.0);
  return outside + inside;
}

namespace internal {

const std::array<Body, kNumBodies>& Bodies() {
  static const std::array<Body, kNumBodies> bodies = [] {
    const Eigen::Quaterniond id = Eigen::Quaterniond::Identity();
    const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY();
    const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
    std::array<Body, kNumBodies> b;
    b[0] = {"palm", -1, zero, id, zero};
    // First, middle and ring fingers: knuckle (abduction about y), proximal, middle, distal.
    const std::array<Eigen::Vector3d, 3> knuckles = {Eigen::Vector3d(0.033, 0, 0.095),
                                                     Eigen::Vector3d(0.011, 0, 0.099),
                                                     Eigen::Vector3d(-0.011, 0, 0.095)};
    const char* names[3][4] = {{"ffknuckle", "ffproximal", "ffmiddle", "ffdistal"},
                               {"mfknuckle", "mfproximal", "mfmiddle", "mfdistal"},
                               {"rfknuckle", "rfproximal", "rfmiddle", "rfdistal"}};
    for (int f = 0; f < 3; ++f) {
      const int base = 1 + 4 * f;
      b[base] = {names[f][0], 0, knuckles[f], id, y};
      b[base + 1] = {names[f][1], base, zero, id, x};
      b[base + 2] = {names[f][2], base + 1, Eigen::Vector3d(0, 0, 0.045), id, x};
      b[base + 3] = {names[f][3], base + 2, Eigen::Vector3d(0, 0, 0.025), id, x};
    }
    // Little finger: metacarpal (LFJ4 about a tilted axis), then as the others.
    b[13] = {"lfmetacarpal", 0, Eigen::Vector3d(-0.017, 0, 0.044), id,
             Eigen::Vector3d(0.570977, 0, 0.820966).normalized()};
    b[14] = {"lfknuckle", 13, Eigen::Vector3d(-0.017, 0, 0.044), id, y};
    b[15] = {"lfproximal", 14, zero, id, x};
    b[16] = {"lfmiddle", 15, Eigen::Vector3d(0, 0, 0.045), id, x};
    b[17] = {"lfdistal", 16, Eigen::Vector3d(0, 0, 0.025), id, x};
    // Thumb: base rotated 45 degrees about +y (quat wxyz 0.923956, 0, 0.382499, 0).
    b[18] = {"thbase", 0, Eigen::Vector3d(0.034, -0.009, 0.029),
             Eigen::Quaterniond(0.923956, 0, 0.382499, 0).normalized(), Eigen::Vector3d(0, 0, -1)};
    b[19] = {"thproximal", 18, zero, id, x};
    b[20] = {"thhub", 19, Eigen::Vector3d(0, 0, 0.038), id, x};
    b[21] = {"thmiddle", 20, zero, id, y};
    b[22] = {"thdistal", 21, Eigen::Vector3d(0, 0, 0.032), id, y};
    return b;
  }();
  return bodies;
}

const std::array<int, kNumLinks>& LinkBodies() {
  static const std::array<int, kNumLinks> link_bodies = {0,  2,  3,  4,  6,  7,  8,  10, 11,
                                                         12, 13, 15, 16, 17, 19, 21, 22};
  return link_bodies;
}

std::vector<CollisionShape> BuildCollisionShapes() {
  // docs/reference.md, ShadowHand: the collision geometry table.
  auto capsule = [](int link, double r, double len) {
    CollisionShape s;
    s.type = CollisionShape::Type::kCapsule;
    s.link = link;
    s.radius_m = r;
    s.length_m = len;
    return s;
  };
  auto box = [](int link, const Eigen::Vector3d& half, const Eigen::Vector3d& center) {
    CollisionShape s;
    s.type = CollisionShape::Type::kBox;
    s.link = link;
    s.half_extents_m = half;
    s.center_m = center;
    return s;
  };
  std::vector<CollisionShape> shapes;
  shapes.push_back(box(kPalm, {0.032, 0.0111, 0.049}, {0.011, 0, 0.038}));
  shapes.push_back(box(kPalm, {0.011, 0.0111, 0.025}, {-0.032, 0, 0.014}));
  for (int proximal : {kFfProximal, kMfProximal, kRfProximal}) {
    shapes.push_back(capsule(proximal, 0.010, 0.045));
    shapes.push_back(capsule(proximal + 1, 0.00805, 0.025));
    shapes.push_back(capsule(proximal + 2, 0.00705, 0.024));
  }
  shapes.push_back(box(kLfMetacarpal, {0.0095, 0.0111, 0.025}, {-0.0165, 0, 0.01}));
  shapes.push_back(capsule(kLfProximal, 0.010, 0.045));
  shapes.push_back(capsule(kLfMiddle, 0.00805, 0.025));
  shapes.push_back(capsule(kLfDistal, 0.00705, 0.024));
  shapes.push_back(capsule(kThProximal, 0.013, 0.038));
  shapes.push_back(capsule(kThMiddle, 0.011, 0.032));
  shapes.push_back(capsule(kThDistal, 0.00918, 0.026));
  return shapes;
}

void BuildSurfacePoints(const std::vector<CollisionShape>& shapes,
                        std::vector<Eigen::Vector3d>* points, std::vector<int>* links) {
  // Points per link: more on the palm and fingertips, where grasps make contact.
  std::array<int, kNumLinks> per_link;
  per_link.fill(24);
  per_link[kPalm] = 64;
  for (int l : {kFfProximal, kMfProximal, kRfProximal, kLfProximal, kThProximal}) per_link[l] = 32;
  for (int l : {kFfDistal, kMfDistal, kRfDistal, kLfDistal, kThDistal}) per_link[l] = 32;
  std::mt19937_64 rng(20240229);
  points->clear();
  links->clear();
  for (int link = 0; link < kNumLinks; ++link) {
    // Dense candidates on the link's shapes, minus those hidden inside another shape of the same
    // link (the palm's two boxes share a face), then farthest-point sampling for even spacing.
    std::vector<Eigen::Vector3d> candidates;
    for (const CollisionShape& s : shapes) {
      if (s.link != link) continue;
      const geometry::TriangleMesh mesh = ShapeMesh(s, 48);
      const geometry::PointCloud cloud = geometry::SampleSurface(mesh, 1500, rng());
      for (const auto& pf : cloud.points) {
        Eigen::Vector3d p = pf.cast<double>();
        if (s.type == CollisionShape::Type::kCapsule) {
          // Project onto the exact capsule surface (the tessellation sits slightly inside).
          const Eigen::Vector3d c(0, 0, std::clamp(p.z(), 0.0, s.length_m));
          if ((p - c).norm() > 1e-9) p = c + s.radius_m * (p - c).normalized();
        }
        bool hidden = false;
        for (const CollisionShape& other : shapes) {
          if (&other != &s && other.link == link && SignedDistanceToShape(other, p) < 1e-6) {
            hidden = true;
          }
        }
        if (!hidden) candidates.push_back(p);
      }
    }
    const int want = std::min<int>(per_link[link], static_cast<int>(candidates.size()));
    std::vector<double> dist(candidates.size(), std::numeric_limits<double>::infinity());
    int next = 0;
    for (int k = 0; k < want; ++k) {
      points->push_back(candidates[next]);
      links->push_back(link);
      int best = 0;
      for (size_t i = 0; i < candidates.size(); ++i) {
        dist[i] = std::min(dist[i], (candidates[i] - candidates[next]).squaredNorm());
        if (dist[i] > dist[best]) best = static_cast<int>(i);
      }
      next = best;
    }
  }
}

}  // namespace internal

// ---- Model, plain path ----

ShadowHandModel::ShadowHandModel() {
  shapes_ = internal::BuildCollisionShapes();
  internal::BuildSurfacePoints(shapes_, &points_local_, &point_links_);
}

ShadowHandModel::~ShadowHandModel() = default;

const ShadowHandModel& ShadowHandModel::Default() {
  static const ShadowHandModel* model = new ShadowHandModel();  // never destroyed
  return *model;
}

std::array<Eigen::Isometry3d, kNumLinks> ShadowHandModel::LinkTransformsEigen(
    const double* pose28) const {
  const auto frames = BodyTransforms(pose28);
  std::array<Eigen::Isometry3d, kNumLinks> links;
  for (int l = 0; l < kNumLinks; ++l) links[l] = frames[internal::LinkBodies()[l]];
  return links;
}

Eigen::Matrix<double, 3, kNumJoints> ShadowHandModel::PointJacobianEigen(
    const double* pose28, int link, const Eigen::Vector3d& point) const {
  Eigen::Matrix<double, 3, kNumJoints> jacobian = Eigen::Matrix<double, 3, kNumJoints>::Zero();
  if (link < 0 || link >= kNumLinks) return jacobian;
  const auto frames = BodyTransforms(pose28);
  const auto& bodies = internal::Bodies();
  // Each joint sits at its body's origin; its axis is fixed in the body frame (Rot(axis, q)
  // leaves it invariant), so the world axis is the body rotation times the local axis.
  for (int b = internal::LinkBodies()[link]; b > 0; b = bodies[b].parent) {
    const Eigen::Vector3d axis = frames[b].linear() * bodies[b].axis;
    jacobian.col(b - 1) = axis.cross(point - frames[b].translation());
  }
  return jacobian;
}

std::array<double, kPoseDim> ShadowHandModel::PoseGradientFromLinkWrenchesEigen(
    const double* pose28, const std::array<Eigen::Vector3d, kNumLinks>& force,
    const std::array<Eigen::Vector3d, kNumLinks>& moment) const {
  std::array<double, kPoseDim> grad{};
  const auto frames = BodyTransforms(pose28);
  const auto& bodies = internal::Bodies();
  // Force and moment per body, then summed up the tree (children are listed after parents).
  std::array<Eigen::Vector3d, internal::kNumBodies> f, m;
  f.fill(Eigen::Vector3d::Zero());
  m.fill(Eigen::Vector3d::Zero());
  for (int l = 0; l < kNumLinks; ++l) {
    f[internal::LinkBodies()[l]] += force[l];
    m[internal::LinkBodies()[l]] += moment[l];
  }
  for (int b = internal::kNumBodies - 1; b > 0; --b) {
    const Eigen::Vector3d axis = frames[b].linear() * bodies[b].axis;
    grad[kJointOffset + b - 1] = axis.dot(m[b] - frames[b].translation().cross(f[b]));
    f[bodies[b].parent] += f[b];
    m[bodies[b].parent] += m[b];
  }
  const Eigen::Vector3d t = frames[0].translation();
  const Eigen::Vector3d torque = m[0] - t.cross(f[0]);
  // d(world rotation) = J_l(aa) d(aa), J_l = I + (1 − cos θ)/θ² K + (θ − sin θ)/θ³ K², K = [aa]×.
  const Eigen::Vector3d aa(pose28[kRotationOffset], pose28[kRotationOffset + 1],
                           pose28[kRotationOffset + 2]);
  const double theta = aa.norm();
  Eigen::Matrix3d k;
  k << 0, -aa.z(), aa.y(), aa.z(), 0, -aa.x(), -aa.y(), aa.x(), 0;
  const double a =
      theta < 1e-6 ? 0.5 - theta * theta / 24 : (1 - std::cos(theta)) / (theta * theta);
  const double c = theta < 1e-6 ? 1.0 / 6 - theta * theta / 120
                                : (theta - std::sin(theta)) / (theta * theta * theta);
  const Eigen::Matrix3d left_jacobian = Eigen::Matrix3d::Identity() + a * k + c * k * k;
  const Eigen::Vector3d grad_aa = left_jacobian.transpose() * torque;
  for (int i = 0; i < 3; ++i) {
    grad[kTranslationOffset + i] = f[0][i];
    grad[kRotationOffset + i] = grad_aa[i];
  }
  return grad;
}

std::vector<Eigen::Vector3d> ShadowHandModel::SurfacePointsEigen(const double* pose28) const {
  const auto links = LinkTransformsEigen(pose28);
  std::vector<Eigen::Vector3d> out(points_local_.size());
  for (size_t i = 0; i < points_local_.size(); ++i)
    out[i] = links[point_links_[i]] * points_local_[i];
  return out;
}

geometry::TriangleMesh ShadowHandModel::PosedMesh(const double* pose28, int segments) const {
  const auto links = LinkTransformsEigen(pose28);
  geometry::TriangleMesh out;
  for (int l = 0; l < kNumLinks; ++l) out.part_names.emplace_back(LinkName(l));
  for (const CollisionShape& s : shapes_) {
    geometry::TriangleMesh m = ShapeMesh(s, segments);
    geometry::Transform(&m, links[s.link].cast<float>());
    const int base = static_cast<int>(out.vertices.size());
    out.vertices.insert(out.vertices.end(), m.vertices.begin(), m.vertices.end());
    for (const auto& f : m.triangles) {
      out.triangles.push_back(f + Eigen::Vector3i::Constant(base));
      out.face_labels.push_back(s.link);
    }
  }
  return out;
}

geometry::TriangleMesh ShadowHandModel::PosedMesh(const float* pose28, int segments) const {
  double pose[kPoseDim];
  for (int i = 0; i < kPoseDim; ++i) pose[i] = pose28[i];
  return PosedMesh(pose, segments);
}

void ShadowHandModel::ClampJointsInPlace(double* pose28) {
  for (int j = 0; j < kNumJoints; ++j) {
    pose28[kJointOffset + j] =
        std::clamp(pose28[kJointOffset + j], kJoints[j].lower, kJoints[j].upper);
  }
}

}  // namespace negrasp::hand
