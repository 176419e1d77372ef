// Hand-object measures against analytic set-ups: the first finger's distal capsule pushed into a
// box, a pose far away, exact per-link distances against brute force, and scene export.

#include "common/hand/hand_object.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "common/geometry/mesh_io.h"
#include "common/geometry/primitives.h"
#include "common/hand/scene_export.h"

namespace negrasp::hand {
namespace {

// Zero pose: the ff distal capsule spans z in [0.165, 0.189] at x = 0.033, radius 0.00705, so
// its tip reaches z = 0.19605. A box whose bottom face is at z = 0.19605 - depth, spanning
// x in [0.02, 0.05], touches only that capsule.
geometry::TriangleMesh BoxAtFingertip(double depth) {
  const float bottom = static_cast<float>(0.19605 - depth);
  geometry::TriangleMesh box = geometry::MakeBox(
      {0.015f, 0.05f, 0.05f}, Eigen::Affine3f(Eigen::Translation3f(0.035f, 0.f, bottom + 0.05f)));
  geometry::SetAllFaceLabels(&box, 0, "block_top");
  return box;
}

TEST(HandObjectTest, FingertipPushedIntoBoxPenetratesByTheDepth) {
  auto collider = geometry::MeshCollider::Create(BoxAtFingertip(0.002));
  ASSERT_TRUE(collider.ok());
  std::array<double, kPoseDim> pose{};
  const HandMeshPenetration pen = HandPenetrationIntoMesh(**collider, pose.data());
  EXPECT_NEAR(pen.max_depth_m, 0.002, 1e-4);
  EXPECT_EQ(pen.deepest_link, kFfDistal);
  EXPECT_NEAR(pen.link_signed_distance_m[kFfDistal], -0.002, 1e-4);
  EXPECT_NEAR(pen.min_signed_distance_m, -0.002, 1e-4);
  // mf distal: segment end (0.011, 0, 0.193) to the box edge (0.02, 0, 0.19405), minus radius.
  EXPECT_NEAR(pen.link_signed_distance_m[kMfDistal], std::hypot(0.009, 0.00105) - 0.00705, 1e-4);
  EXPECT_GT(pen.link_signed_distance_m[kPalm], 0.05);
  // Pushed deeper, the depth grows.
  auto deeper = geometry::MeshCollider::Create(BoxAtFingertip(0.006));
  EXPECT_NEAR(HandPenetrationIntoMesh(**deeper, pose.data()).max_depth_m, 0.006, 1e-4);
  // Far away: nothing penetrates.
  pose[0] = 1.0;
  const HandMeshPenetration far = HandPenetrationIntoMesh(**collider, pose.data());
  EXPECT_EQ(far.max_depth_m, 0.0);
  EXPECT_EQ(far.deepest_link, kNoLink);
  EXPECT_GT(far.min_signed_distance_m, 0.8);
}

TEST(HandObjectTest, PosedShapesMatchLinkFrames) {
  std::array<double, kPoseDim> pose{};
  pose[2] = 0.1;
  const PosedShapes shapes = PoseCollisionShapes(pose.data());
  EXPECT_EQ(shapes.boxes.size(), 3u);
  EXPECT_EQ(shapes.capsules.size(), 15u);
  for (size_t i = 0; i < shapes.capsules.size(); ++i) {
    if (shapes.capsule_links[i] == kFfMiddle) {
      EXPECT_LE((shapes.capsules[i].a - Eigen::Vector3d(0.033, 0, 0.240)).norm(), 1e-12);
      EXPECT_LE((shapes.capsules[i].b - Eigen::Vector3d(0.033, 0, 0.265)).norm(), 1e-12);
      EXPECT_DOUBLE_EQ(shapes.capsules[i].radius_m, 0.00805);
    }
  }
  EXPECT_LE((shapes.boxes[0].pose.translation() - Eigen::Vector3d(0.011, 0, 0.138)).norm(), 1e-12);
}

TEST(HandObjectTest, ObjectPointDepthAndContactsAgreeWithBruteForce) {
  const geometry::PointCloud cloud = geometry::SampleSurface(BoxAtFingertip(0.002), 20000, 9);
  geometry::PointKdTree tree(cloud.points);
  std::array<double, kPoseDim> pose{};
  int deepest_link = -1;
  const double depth = MaxObjectPointDepthInHand(tree, pose.data(), &deepest_link);
  EXPECT_NEAR(depth, 0.002, 2e-4);
  EXPECT_EQ(deepest_link, kFfDistal);

  const LinkContacts contacts = LinkContactsWithCloud(tree, pose.data(), 0.004);
  // Brute force: min over all points and the link's shapes of the exact signed distance.
  const auto& hand = ShadowHandModel::Default();
  const auto links = hand.LinkTransformsEigen(pose.data());
  for (int l = 0; l < kNumLinks; ++l) {
    double best = 1e9;
    for (const auto& p : cloud.points) {
      const Eigen::Vector3d local = links[l].inverse() * p.cast<double>();
      for (const auto& s : hand.CollisionShapes()) {
        if (s.link == l) best = std::min(best, SignedDistanceToShape(s, local));
      }
    }
    if (best < 0.03) {
      EXPECT_NEAR(contacts.min_distance_m[l], best, 1e-9) << LinkName(l);
    } else {
      EXPECT_GE(contacts.min_distance_m[l], best - 1e-9) << LinkName(l);  // an upper bound
    }
    EXPECT_EQ(contacts.in_contact[l], contacts.min_distance_m[l] < 0.004) << LinkName(l);
  }
  EXPECT_TRUE(contacts.in_contact[kFfDistal]);
  EXPECT_TRUE(contacts.in_contact[kMfDistal]);  // ~2 mm away
  EXPECT_FALSE(contacts.in_contact[kPalm]);
  EXPECT_FALSE(contacts.in_contact[kThDistal]);
  EXPECT_GE(contacts.nearest_point[kFfDistal], 0);
  EXPECT_LT(contacts.min_distance_m[kFfDistal], 0.0);

  const SurfacePointDistances sp = SurfacePointDistancesToCloud(tree, pose.data());
  ASSERT_EQ(sp.distance_m.size(), static_cast<size_t>(hand.num_surface_points()));
  // Surface points are an upper bound of the exact link distance.
  for (size_t i = 0; i < sp.distance_m.size(); ++i) {
    EXPECT_GE(sp.distance_m[i], contacts.min_distance_m[hand.surface_point_links()[i]] - 1e-6);
  }
  // Per part: the box's single part gives the same distances.
  const auto per_part = LinkDistancesPerPart(cloud, pose.data());
  ASSERT_EQ(per_part.size(), 1u);
  for (int l = 0; l < kNumLinks; ++l) EXPECT_EQ(per_part[0][l], contacts.min_distance_m[l]);
  // Empty cloud: +inf everywhere, no contact.
  geometry::PointKdTree empty(std::vector<Eigen::Vector3f>{});
  const LinkContacts none = LinkContactsWithCloud(empty, pose.data(), 0.004);
  EXPECT_EQ(none.num_links_in_contact, 0);
  EXPECT_EQ(none.nearest_point[kPalm], -1);
}

TEST(HandObjectTest, ScenePlyHoldsObjectAndHand) {
  geometry::TriangleMesh body = geometry::MakeCylinder(0.04f, 0.1f, 24);
  geometry::SetAllFaceLabels(&body, 0, "mug_body");
  geometry::TriangleMesh handle = geometry::MakeTorusSegment(0.03f, 0.006f, -1.5f, 1.5f, 12, 8);
  geometry::SetAllFaceLabels(&handle, 1, "mug_handle");
  const geometry::TriangleMesh mug = geometry::MergeMeshes({body, handle});
  std::array<double, kPoseDim> pose{};
  pose[1] = -0.1;
  const std::string path = "/tmp/negrasp_scene_" + std::to_string(::getpid()) + ".ply";
  ASSERT_TRUE(WriteScenePly(path, mug, {1}, pose.data()).ok());
  auto back = geometry::ReadMesh(path);
  ASSERT_TRUE(back.ok()) << back.status();
  const size_t hand_faces = ShadowHandModel::Default().PosedMesh(pose.data()).triangles.size();
  EXPECT_EQ(back->triangles.size(), mug.triangles.size() + hand_faces);
  // The file carries colours: red for the forbidden handle.
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(bytes.find("property uchar red"), std::string::npos);
  EXPECT_NE(bytes.find(std::string("\xdc\x1e\x1e", 3)), std::string::npos);  // (220, 30, 30)

  const geometry::PointCloud cloud = geometry::SampleSurface(mug, 300, 1);
  ASSERT_TRUE(WriteScenePly(path, cloud, {}, nullptr).ok());
  back = geometry::ReadMesh(path);
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back->triangles.size(), 4u * 300);
  std::array<double, kPoseDim> bad{};
  bad[5] = std::nan("");
  EXPECT_EQ(WriteScenePly(path, cloud, {}, bad.data()).code(), absl::StatusCode::kInvalidArgument);
  std::remove(path.c_str());
}

}  // namespace
}  // namespace negrasp::hand

namespace negrasp::hand {
namespace {

geometry::TriangleMesh MugBody() { return geometry::MakeCylinder(0.04f, 0.10f, 128); }

TEST(HandObjectCrossCheck, MeshAndPointDepthsAgreeForAPalmPressedIntoAMug) {
  // Palm normal is -y; its -y face sits at pose_y - 0.0111. With pose_y = 0.0481 that face is
  // 3 mm below the top (y = 0.04) of the cylinder; straight fingers also dip 1.9 mm.
  std::array<double, kPoseDim> pose{};
  pose[1] = 0.0481;
  pose[2] = -0.07;
  auto collider = geometry::MeshCollider::Create(MugBody());
  ASSERT_TRUE(collider.ok());
  const HandMeshPenetration pen = HandPenetrationIntoMesh(**collider, pose.data());
  const geometry::PointCloud cloud = geometry::SampleSurface(MugBody(), 60000, 5);
  geometry::PointKdTree tree(cloud.points);
  int link = -1;
  const double point_depth = MaxObjectPointDepthInHand(tree, pose.data(), &link);
  EXPECT_NEAR(pen.link_signed_distance_m[kPalm], -0.003, 1e-4);
  EXPECT_GE(pen.max_depth_m, 0.003 - 1e-4);
  EXPECT_NEAR(point_depth, pen.max_depth_m, 3e-4);
  EXPECT_EQ(link, pen.deepest_link);
  // 3 mm proud of the surface: nothing penetrates, and the palm is 3 mm away.
  pose[1] = 0.04 + 0.0111 + 0.003;
  const HandMeshPenetration apart = HandPenetrationIntoMesh(**collider, pose.data());
  EXPECT_EQ(apart.max_depth_m, 0.0);
  EXPECT_NEAR(apart.link_signed_distance_m[kPalm], 0.003, 1e-4);
  EXPECT_EQ(MaxObjectPointDepthInHand(tree, pose.data()), 0.0);
}

}  // namespace
}  // namespace negrasp::hand
