#include "common/physics/testing/grasp_fixtures.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "common/geometry/primitives.h"
#include "common/hand/shadow_hand.h"

namespace negrasp::physics::testing {
namespace {

using hand::CollisionShape;
constexpr double kInf = std::numeric_limits<double>::infinity();
// Links stop closing this close to the surface (m): touching, not penetrating.
constexpr double kClosingGap_m = 0.0005;
constexpr double kClosingStep_rad = 0.004;

// Fingers: (first joint index of the flexion chain J2, J1, J0) and their three
// links.
struct Finger {
  int j2;
  int links[3];
};
constexpr Finger kFingers[4] = {
    {1, {hand::kFfProximal, hand::kFfMiddle, hand::kFfDistal}},
    {5, {hand::kMfProximal, hand::kMfMiddle, hand::kMfDistal}},
    {9, {hand::kRfProximal, hand::kRfMiddle, hand::kRfDistal}},
    {14, {hand::kLfProximal, hand::kLfMiddle, hand::kLfDistal}},
};
constexpr int kThj4 = 17, kThj3 = 18, kThj1 = 20, kThj0 = 21;
constexpr int kThumbLinks[3] = {hand::kThProximal, hand::kThMiddle, hand::kThDistal};

double ShapeSignedDistance(const CollisionShape& s, const Eigen::Isometry3d& frame, double radius_m,
                           double height_m) {
  double best = kInf;
  if (s.type == CollisionShape::Type::kCapsule) {
    constexpr int kSamples = 13;
    for (int i = 0; i < kSamples; ++i) {
      const Eigen::Vector3d p = frame * Eigen::Vector3d(0, 0, s.length_m * i / (kSamples - 1));
      best = std::min(best, CylinderSignedDistance(radius_m, height_m, p) - s.radius_m);
    }
    return best;
  }
  // Box: a 5 x 5 grid on each face.
  for (int axis = 0; axis < 3; ++axis) {
    for (int side = -1; side <= 1; side += 2) {
      for (int u = 0; u < 5; ++u) {
        for (int v = 0; v < 5; ++v) {
          Eigen::Vector3d local;
          local[axis] = side;
          local[(axis + 1) % 3] = -1 + 0.5 * u;
          local[(axis + 2) % 3] = -1 + 0.5 * v;
          const Eigen::Vector3d p = frame * (s.center_m + local.cwiseProduct(s.half_extents_m));
          best = std::min(best, CylinderSignedDistance(radius_m, height_m, p));
        }
      }
    }
  }
  return best;
}

double FramesLinkDistance(const std::array<Eigen::Isometry3d, hand::kNumLinks>& frames, int link,
                          double r, double h) {
  double best = kInf;
  for (const CollisionShape& s : hand::ShadowHandModel::Default().CollisionShapes()) {
    if (s.link == link) best = std::min(best, ShapeSignedDistance(s, frames[link], r, h));
  }
  return best;
}

double MinLinkDistance(const GraspPose& pose, const int* links, int count, double r, double h) {
  const auto frames = hand::ShadowHandModel::Default().LinkTransformsEigen(pose.data());
  double best = kInf;
  for (int i = 0; i < count; ++i) best = std::min(best, FramesLinkDistance(frames, links[i], r, h));
  return best;
}

// Raises joint `joint` from its current value in steps of `step` (sign gives
// the direction) until one of `links` comes within the closing gap; stops
// before penetrating. Returns whether contact was reached before the limit.
bool CloseJoint(GraspPose* pose, int joint, double step, const int* links, int count, double r,
                double h) {
  double& q = (*pose)[hand::kJointOffset + joint];
  const double lo = hand::JointLower(joint), hi = hand::JointUpper(joint);
  while (true) {
    const double d = MinLinkDistance(*pose, links, count, r, h);
    if (d <= kClosingGap_m) {
      if (d < 0) q = std::clamp(q - step, lo, hi);  // back off the step that penetrated
      return true;
    }
    const double next = q + step;
    if (next < lo || next > hi) return false;
    q = next;
  }
}

void CloseFinger(GraspPose* pose, const Finger& f, double r, double h) {
  for (int k = 0; k < 3; ++k) {
    CloseJoint(pose, f.j2 + k, kClosingStep_rad, f.links + k, 3 - k, r, h);
  }
}

int CountLinksInContact(const GraspPose& pose, double r, double h, double gap_m) {
  int n = 0;
  for (int l = 0; l < hand::kNumLinks; ++l) {
    if (LinkSignedDistance(pose, l, r, h) < gap_m) ++n;
  }
  return n;
}

double MinHandDistance(const GraspPose& pose, double r, double h) {
  const auto frames = hand::ShadowHandModel::Default().LinkTransformsEigen(pose.data());
  double best = kInf;
  for (int l = 0; l < hand::kNumLinks; ++l)
    best = std::min(best, FramesLinkDistance(frames, l, r, h));
  return best;
}

// Pose whose palm frame maps to the object frame by rotation `rot` with the
// point `center_hand` (hand frame) at the object origin.
GraspPose PlacePalm(const Eigen::Matrix3d& rot, const Eigen::Vector3d& center_hand) {
  GraspPose pose{};
  const Eigen::Vector3d t = -rot * center_hand;
  const Eigen::AngleAxisd aa(rot);
  const Eigen::Vector3d v = aa.axis() * aa.angle();
  for (int k = 0; k < 3; ++k) {
    pose[hand::kTranslationOffset + k] = t[k];
    pose[hand::kRotationOffset + k] = v[k];
  }
  return pose;
}

geometry::TriangleMesh CylinderMesh(double radius_m, double height_m) {
  return geometry::MakeCylinder(static_cast<float>(radius_m), static_cast<float>(height_m), 48);
}

}  // namespace

double CylinderSignedDistance(double radius_m, double height_m, const Eigen::Vector3d& p) {
  const double radial = std::hypot(p.x(), p.y()) - radius_m;
  const double axial = std::abs(p.z()) - 0.5 * height_m;
  if (radial <= 0 && axial <= 0) return std::max(radial, axial);
  return std::hypot(std::max(radial, 0.0), std::max(axial, 0.0));
}

double LinkSignedDistance(const GraspPose& pose, int link, double radius_m, double height_m) {
  const auto frames = hand::ShadowHandModel::Default().LinkTransformsEigen(pose.data());
  return FramesLinkDistance(frames, link, radius_m, height_m);
}

namespace {

// Palm `palm_gap_m` from the side of a cylinder lying across it; the fingers in
// `fingers` (bit f = kFingers[f]) and the thumb closed onto it, the others left
// straight. With require_clear, a placement where any link other than the
// closed fingers' and the thumb's comes within 6 mm of the surface is rejected.
CylinderGrasp WrapCylinder(double radius_m, double height_m, double palm_gap_m, int fingers,
                           bool require_clear) {
  // Hand x -> object z (the cylinder axis), hand y -> object x, hand z ->
  // object y.
  Eigen::Matrix3d rot;
  rot.col(0) = Eigen::Vector3d::UnitZ();
  rot.col(1) = Eigen::Vector3d::UnitX();
  rot.col(2) = Eigen::Vector3d::UnitY();
  // Palm front face at y = -0.0111 (docs/reference.md, ShadowHand); 1 mm gap to
  // the cylinder.
  const double y = -(0.0111 + radius_m + palm_gap_m);
  CylinderGrasp best;
  best.links_in_contact = -1;
  // Height of the cylinder along the palm: a few candidates, keep the one
  // touching most links. Low placements collide with the thumb base; the thumb
  // is placed by its own search.
  static constexpr int kNonThumb[14] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13};
  for (double z = 0.04; z <= 0.10 + 1e-9; z += 0.01) {
    GraspPose pose = PlacePalm(rot, Eigen::Vector3d(0.011, y, z));
    if (MinLinkDistance(pose, kNonThumb, 14, radius_m, height_m) < 0) continue;
    for (int f = 0; f < 4; ++f) {
      if (fingers & (1 << f)) CloseFinger(&pose, kFingers[f], radius_m, height_m);
    }
    // Thumb: try oppositions, abductions and distal starts; close THJ3 then
    // THJ0; keep the configuration with the most thumb links touching and none
    // penetrating.
    GraspPose best_thumb = pose;
    double best_thumb_score = -kInf;
    for (double thj4 = -1.047; thj4 <= 1.047 + 1e-9; thj4 += 0.2617) {
      for (double thj1 = -0.5; thj1 <= 0.5 + 1e-9; thj1 += 0.25) {
        for (double thj0 = 0.0; thj0 >= -1.0 - 1e-9; thj0 -= 0.5) {
          GraspPose p = pose;
          p[hand::kJointOffset + kThj4] = thj4;
          p[hand::kJointOffset + kThj1] = thj1;
          p[hand::kJointOffset + kThj0] = thj0;
          p[hand::kJointOffset + kThj3] = 0.0;
          if (MinLinkDistance(p, kThumbLinks, 3, radius_m, height_m) <= 0) continue;
          CloseJoint(&p, kThj3, kClosingStep_rad, kThumbLinks, 3, radius_m, height_m);
          CloseJoint(&p, kThj0, -kClosingStep_rad, kThumbLinks + 2, 1, radius_m, height_m);
          int touching = 0;
          double sum = 0;
          bool penetrating = false;
          for (int l : kThumbLinks) {
            const double d = LinkSignedDistance(p, l, radius_m, height_m);
            if (d < 0) penetrating = true;
            if (d < 0.002) ++touching;
            sum += std::min(d, 0.05);
          }
          if (penetrating) continue;
          const double score = touching - sum;
          if (score > best_thumb_score) {
            best_thumb_score = score;
            best_thumb = p;
          }
        }
      }
    }
    if (best_thumb_score == -kInf) continue;  // no thumb placement clears the cylinder
    pose = best_thumb;
    const int n = CountLinksInContact(pose, radius_m, height_m, 0.002);
    bool clear = true;
    if (require_clear) {
      for (int l = 0; l < hand::kNumLinks && clear; ++l) {
        bool closed = l >= hand::kThProximal;
        for (int f = 0; f < 4; ++f) {
          if (!(fingers & (1 << f))) continue;
          for (int fl : kFingers[f].links) closed = closed || fl == l;
        }
        if (!closed && LinkSignedDistance(pose, l, radius_m, height_m) < 0.006) clear = false;
      }
    }
    if (clear && MinHandDistance(pose, radius_m, height_m) >= 0 && n > best.links_in_contact) {
      best.pose = pose;
      best.links_in_contact = n;
    }
  }
  best.object = CylinderMesh(radius_m, height_m);
  best.radius_m = radius_m;
  best.height_m = height_m;
  best.palm_normal = rot * Eigen::Vector3d(0, -1, 0);
  return best;
}

}  // namespace

CylinderGrasp PowerGraspOnCylinder(double radius_m, double height_m) {
  return WrapCylinder(radius_m, height_m, 0.001, 0b1111, false);
}

CylinderGrasp TwoFingerPinch(double radius_m, double height_m) {
  return WrapCylinder(radius_m, height_m, 0.02, 0b0001, true);
}

GraspPose MovedAway(const CylinderGrasp& grasp, double distance_m) {
  GraspPose pose = grasp.pose;
  for (int k = 0; k < 3; ++k) {
    pose[hand::kTranslationOffset + k] -= distance_m * grasp.palm_normal[k];
  }
  return pose;
}

GraspPose Opened(const GraspPose& pose) {
  GraspPose out = pose;
  for (int j = 0; j < hand::kNumJoints; ++j) out[hand::kJointOffset + j] = 0.0;
  return out;
}

}  // namespace negrasp::physics::testing
