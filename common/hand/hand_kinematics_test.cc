// Plain-path tests of the ShadowHand model (no libtorch): tables, FK against
// docs/reference.md (ShadowHand), collision shapes, surface points, posed meshes, normalisation.

#include <gtest/gtest.h>

#include <cmath>

#include "common/hand/shadow_hand.h"

namespace negrasp::hand {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::array<double, kPoseDim> ZeroPose() {
  std::array<double, kPoseDim> p{};
  return p;
}

void ExpectNear(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double tol = 1e-9) {
  EXPECT_LE((a - b).norm(), tol) << "got " << a.transpose() << " want " << b.transpose();
}

TEST(HandTablesTest, JointOrderNamesAndLimits) {
  EXPECT_EQ(JointName(0), "FFJ3");
  EXPECT_EQ(JointName(3), "FFJ0");
  EXPECT_EQ(JointName(12), "LFJ4");
  EXPECT_EQ(JointName(17), "THJ4");
  EXPECT_EQ(JointName(21), "THJ0");
  EXPECT_EQ(JointFromName("RFJ1"), 10);
  EXPECT_EQ(JointFromName("XXJ9"), -1);
  EXPECT_DOUBLE_EQ(JointLower(17), -1.047);
  EXPECT_DOUBLE_EQ(JointUpper(18), 1.222);
  EXPECT_DOUBLE_EQ(JointLower(21), -1.571);
  EXPECT_DOUBLE_EQ(JointUpper(21), 0.0);
  EXPECT_DOUBLE_EQ(JointUpper(12), 0.785);
  ExpectNear(JointAxis(12), Eigen::Vector3d(0.570977, 0, 0.820966).normalized());
  ExpectNear(JointAxis(17), Eigen::Vector3d(0, 0, -1));
  ExpectNear(JointAxis(20), Eigen::Vector3d(0, 1, 0));
  EXPECT_EQ(LinkName(0), "palm");
  EXPECT_EQ(LinkName(10), "lfmetacarpal");
  EXPECT_EQ(LinkName(16), "thdistal");
  EXPECT_EQ(LinkName(kNoLink), "none");
  EXPECT_EQ(LinkFromName("mfmiddle"), kMfMiddle);
  EXPECT_EQ(LinkFromName("thbase"), -1);
  for (int j = 0; j < kNumJoints; ++j) {
    EXPECT_LT(JointLower(j), JointUpper(j));
    EXPECT_GE(CanonicalJoints()[j], JointLower(j)) << j;
    EXPECT_LE(CanonicalJoints()[j], JointUpper(j)) << j;
  }
  EXPECT_DOUBLE_EQ(CanonicalJoints()[18], 1.2);
}

TEST(HandKinematicsTest, ZeroPoseReproducesDocumentedOrigins) {
  const auto& hand = ShadowHandModel::Default();
  const auto pose = ZeroPose();
  const auto links = hand.LinkTransformsEigen(pose.data());
  auto origin = [&](int l) { return Eigen::Vector3d(links[l].translation()); };
  ExpectNear(origin(kPalm), {0, 0, 0});
  ExpectNear(origin(kFfProximal), {0.033, 0, 0.095});  // = ffknuckle
  ExpectNear(origin(kFfMiddle), {0.033, 0, 0.140});
  ExpectNear(origin(kFfDistal), {0.033, 0, 0.165});
  ExpectNear(links[kFfDistal] * Eigen::Vector3d(0, 0, 0.026), {0.033, 0, 0.191});  // tip
  ExpectNear(origin(kMfProximal), {0.011, 0, 0.099});
  ExpectNear(origin(kMfDistal), {0.011, 0, 0.169});
  ExpectNear(origin(kRfMiddle), {-0.011, 0, 0.140});
  ExpectNear(origin(kLfMetacarpal), {-0.017, 0, 0.044});
  ExpectNear(origin(kLfProximal), {-0.034, 0, 0.088});
  ExpectNear(origin(kLfDistal), {-0.034, 0, 0.158});
  ExpectNear(origin(kThProximal), {0.034, -0.009, 0.029});  // = thbase
  // thbase is rotated about +y by the MJCF quaternion (0.923956, 0, 0.382499, 0), 44.96 deg:
  // the thumb's z axis is (sin a, 0, cos a).
  const double a = 2.0 * std::atan2(0.382499, 0.923956);
  EXPECT_NEAR(a, kPi / 4, 1e-3);
  const Eigen::Vector3d axis(std::sin(a), 0, std::cos(a));
  ExpectNear(links[kThProximal].linear() * Eigen::Vector3d::UnitZ(), axis, 1e-12);
  ExpectNear(origin(kThMiddle), Eigen::Vector3d(0.034, -0.009, 0.029) + 0.038 * axis, 1e-12);
  ExpectNear(origin(kThDistal), Eigen::Vector3d(0.034, -0.009, 0.029) + 0.070 * axis, 1e-12);
  ExpectNear(links[kThDistal] * Eigen::Vector3d(0, 0, 0.0275),
             Eigen::Vector3d(0.034, -0.009, 0.029) + 0.0975 * axis, 1e-12);
}

TEST(HandKinematicsTest, FlexionCurlsTowardThePalmSide) {
  const auto& hand = ShadowHandModel::Default();
  auto pose = ZeroPose();
  pose[kJointOffset + 1] = kPi / 2;  // FFJ2
  auto links = hand.LinkTransformsEigen(pose.data());
  // Rot(x, 90 deg) maps +z to -y: the palm normal (grasping side) is -y.
  ExpectNear(links[kFfMiddle].translation(), {0.033, -0.045, 0.095}, 1e-9);
  pose = ZeroPose();
  pose[kJointOffset + 0] = 0.3;  // FFJ3 abduction about y
  links = hand.LinkTransformsEigen(pose.data());
  ExpectNear(links[kFfMiddle].translation(),
             {0.033 + 0.045 * std::sin(0.3), 0, 0.095 + 0.045 * std::cos(0.3)}, 1e-9);
  pose = ZeroPose();
  pose[kJointOffset + 17] = 0.5;  // THJ4 about -z of thbase
  links = hand.LinkTransformsEigen(pose.data());
  const Eigen::Matrix3d expected =
      Eigen::AngleAxisd(2.0 * std::atan2(0.382499, 0.923956), Eigen::Vector3d::UnitY())
          .toRotationMatrix() *
      Eigen::AngleAxisd(-0.5, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_LE((links[kThProximal].linear() - expected).norm(), 1e-6);
}

TEST(HandKinematicsTest, RootTransformMapsPointsAsRpPlusT) {
  const auto& hand = ShadowHandModel::Default();
  std::array<double, kPoseDim> pose{};
  for (int j = 0; j < kNumJoints; ++j) pose[kJointOffset + j] = CanonicalJoints()[j];
  const auto local = hand.LinkTransformsEigen(pose.data());
  const Eigen::Vector3d t(0.1, -0.2, 0.05), aa(0.3, -1.1, 0.7);
  for (int k = 0; k < 3; ++k) {
    pose[k] = t[k];
    pose[3 + k] = aa[k];
  }
  const auto moved = hand.LinkTransformsEigen(pose.data());
  const Eigen::Matrix3d r = Eigen::AngleAxisd(aa.norm(), aa.normalized()).toRotationMatrix();
  for (int l = 0; l < kNumLinks; ++l) {
    ExpectNear(moved[l].translation(), r * local[l].translation() + t, 1e-12);
    EXPECT_LE((moved[l].linear() - r * local[l].linear()).norm(), 1e-12);
  }
  const auto points = hand.SurfacePointsEigen(pose.data());
  for (size_t i = 0; i < points.size(); ++i) {
    ExpectNear(points[i], moved[hand.surface_point_links()[i]] * hand.surface_points_local()[i]);
  }
}

TEST(HandKinematicsTest, PointJacobianMatchesFiniteDifferences) {
  const auto& hand = ShadowHandModel::Default();
  std::array<double, kPoseDim> pose{};
  pose[0] = 0.05;
  pose[3] = 0.4;
  pose[4] = -0.9;
  for (int j = 0; j < kNumJoints; ++j) pose[kJointOffset + j] = CanonicalJoints()[j] + 0.05;
  const Eigen::Vector3d local(0.004, -0.006, 0.01);
  for (int link : {kPalm, kFfDistal, kLfMiddle, kLfMetacarpal, kThDistal}) {
    const Eigen::Vector3d p = hand.LinkTransformsEigen(pose.data())[link] * local;
    const auto jac = hand.PointJacobianEigen(pose.data(), link, p);
    for (int j = 0; j < kNumJoints; ++j) {
      auto plus = pose, minus = pose;
      const double h = 1e-6;
      plus[kJointOffset + j] += h;
      minus[kJointOffset + j] -= h;
      const Eigen::Vector3d fd = (hand.LinkTransformsEigen(plus.data())[link] * local -
                                  hand.LinkTransformsEigen(minus.data())[link] * local) /
                                 (2 * h);
      EXPECT_LE((jac.col(j) - fd).norm(), 1e-8) << LinkName(link) << " joint " << j;
    }
  }
  // The thumb tip depends on the five thumb joints only.
  const auto jac = hand.PointJacobianEigen(pose.data(), kThDistal, Eigen::Vector3d(0.1, 0, 0.1));
  EXPECT_EQ(jac.leftCols(17).norm(), 0.0);
  EXPECT_GT(jac.rightCols(5).colwise().norm().minCoeff(), 0.0);
}

TEST(HandShapesTest, CollisionShapesFollowTheReference) {
  const auto& shapes = ShadowHandModel::Default().CollisionShapes();
  ASSERT_EQ(shapes.size(), 18u);  // palm has two boxes
  std::array<int, kNumLinks> per_link{};
  for (const auto& s : shapes) ++per_link[s.link];
  EXPECT_EQ(per_link[kPalm], 2);
  for (int l = 1; l < kNumLinks; ++l) EXPECT_EQ(per_link[l], 1) << l;
  EXPECT_EQ(shapes[0].type, CollisionShape::Type::kBox);
  ExpectNear(shapes[0].half_extents_m, {0.032, 0.0111, 0.049});
  ExpectNear(shapes[1].center_m, {-0.032, 0, 0.014});
  for (const auto& s : shapes) {
    if (s.link == kThProximal) {
      EXPECT_DOUBLE_EQ(s.radius_m, 0.013);
      EXPECT_DOUBLE_EQ(s.length_m, 0.038);
    }
    if (s.link == kRfDistal) {
      EXPECT_DOUBLE_EQ(s.radius_m, 0.00705);
      EXPECT_DOUBLE_EQ(s.length_m, 0.024);
    }
    if (s.link == kLfMetacarpal) ExpectNear(s.center_m, {-0.0165, 0, 0.01});
  }
  CollisionShape cap;
  cap.radius_m = 0.01;
  cap.length_m = 0.04;
  EXPECT_NEAR(SignedDistanceToShape(cap, {0.03, 0, 0.02}), 0.02, 1e-12);
  EXPECT_NEAR(SignedDistanceToShape(cap, {0, 0, 0.07}), 0.02, 1e-12);
  EXPECT_NEAR(SignedDistanceToShape(cap, {0, 0.004, 0.01}), -0.006, 1e-12);
  CollisionShape box;
  box.type = CollisionShape::Type::kBox;
  box.center_m = {1, 0, 0};
  box.half_extents_m = {0.1, 0.2, 0.3};
  EXPECT_NEAR(SignedDistanceToShape(box, {1.4, 0.5, 0}), 0.3 * std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(SignedDistanceToShape(box, {1.0, 0.0, 0.5}), 0.2, 1e-12);
  EXPECT_NEAR(SignedDistanceToShape(box, {1.05, 0, 0}), -0.05, 1e-12);
}

TEST(HandShapesTest, SurfacePointsLieOnTheirLinksAndAreSpread) {
  const auto& hand = ShadowHandModel::Default();
  const auto& points = hand.surface_points_local();
  const auto& links = hand.surface_point_links();
  ASSERT_EQ(points.size(), links.size());
  EXPECT_EQ(hand.num_surface_points(), 528);
  std::array<int, kNumLinks> count{};
  for (size_t i = 0; i < points.size(); ++i) {
    ++count[links[i]];
    double d = 1e9;
    for (const auto& s : hand.CollisionShapes()) {
      if (s.link == links[i]) d = std::min(d, SignedDistanceToShape(s, points[i]));
    }
    EXPECT_NEAR(d, 0.0, 1e-6) << "point " << i << " link " << links[i];
  }
  EXPECT_EQ(count[kPalm], 64);
  EXPECT_EQ(count[kFfDistal], 32);
  EXPECT_EQ(count[kFfMiddle], 24);
  // Farthest-point sampling keeps points apart: no two points of a link closer than 2 mm.
  for (size_t i = 0; i < points.size(); ++i) {
    for (size_t j = i + 1; j < points.size(); ++j) {
      if (links[i] == links[j]) {
        EXPECT_GT((points[i] - points[j]).norm(), 0.002) << i << " " << j;
      }
    }
  }
  // Links are stored in order, so per-link slices are contiguous.
  EXPECT_TRUE(std::is_sorted(links.begin(), links.end()));
}

TEST(HandShapesTest, PosedMeshIsWatertightPerLinkAndLabelled) {
  const auto& hand = ShadowHandModel::Default();
  std::array<float, kPoseDim> pose{};
  pose[0] = 0.1f;
  pose[4] = 0.5f;
  for (int j = 0; j < kNumJoints; ++j)
    pose[kJointOffset + j] = static_cast<float>(CanonicalJoints()[j]);
  const geometry::TriangleMesh mesh = hand.PosedMesh(pose.data());
  ASSERT_TRUE(geometry::ValidateMesh(mesh).ok());
  ASSERT_EQ(mesh.part_names.size(), static_cast<size_t>(kNumLinks));
  EXPECT_EQ(mesh.part_names[kThDistal], "thdistal");
  for (int l = 0; l < kNumLinks; ++l) {
    geometry::TriangleMesh part;
    part.vertices = mesh.vertices;
    for (size_t t = 0; t < mesh.triangles.size(); ++t) {
      if (mesh.face_labels[t] == l) part.triangles.push_back(mesh.triangles[t]);
    }
    EXPECT_TRUE(geometry::IsWatertight(part)) << LinkName(l);
    EXPECT_GT(geometry::SignedVolume(part), 0.0) << LinkName(l);
  }
  // Volume check: a proximal capsule (r 1 cm, L 4.5 cm) within tessellation error.
  geometry::TriangleMesh ff;
  ff.vertices = mesh.vertices;
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    if (mesh.face_labels[t] == kFfProximal) ff.triangles.push_back(mesh.triangles[t]);
  }
  EXPECT_NEAR(geometry::SignedVolume(ff), kPi * 1e-4 * 0.045 + 4.0 / 3 * kPi * 1e-6,
              0.05 * 1.83e-5);
}

TEST(HandPoseTest, ClampAndNormalise) {
  std::array<double, kPoseDim> pose{};
  pose[kJointOffset + 1] = 2.0;    // above 1.571
  pose[kJointOffset + 21] = 0.3;   // above 0
  pose[kJointOffset + 17] = -5.0;  // below -1.047
  pose[0] = 7.0;                   // translation is never clamped
  ShadowHandModel::ClampJointsInPlace(pose.data());
  EXPECT_DOUBLE_EQ(pose[kJointOffset + 1], 1.571);
  EXPECT_DOUBLE_EQ(pose[kJointOffset + 21], 0.0);
  EXPECT_DOUBLE_EQ(pose[kJointOffset + 17], -1.047);
  EXPECT_DOUBLE_EQ(pose[0], 7.0);

  std::array<double, kPoseDim> p{}, n{}, back{};
  p[0] = 0.22;
  p[2] = -0.11;
  p[3] = kPi;
  for (int j = 0; j < kNumJoints; ++j) p[kJointOffset + j] = JointUpper(j);
  p[kJointOffset + 21] = JointLower(21);
  NormalizePose(p.data(), n.data());
  EXPECT_DOUBLE_EQ(n[0], 1.0);
  EXPECT_DOUBLE_EQ(n[2], -0.5);
  EXPECT_DOUBLE_EQ(n[3], 1.0);
  for (int j = 0; j < 21; ++j) EXPECT_NEAR(n[kJointOffset + j], 1.0, 1e-12) << j;
  EXPECT_NEAR(n[kJointOffset + 21], -1.0, 1e-12);
  DenormalizePose(n.data(), back.data());
  for (int i = 0; i < kPoseDim; ++i) EXPECT_NEAR(back[i], p[i], 1e-12) << i;
}

}  // namespace
}  // namespace negrasp::hand
