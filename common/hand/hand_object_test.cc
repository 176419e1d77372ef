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

class GraspSceneTest : public ::testing::Test {
 protected:
  void SetUp() override {
    geometry::TriangleMesh body = geometry::MakeCylinder(0.04f, 0.1f, 24);
    geometry::SetAllFaceLabels(&body, 0, "mug_body");
    geometry::TriangleMesh handle = geometry::MakeTorusSegment(0.03f, 0.006f, -1.5f, 1.5f, 12, 8);
    geometry::SetAllFaceLabels(&handle, 1, "mug_handle");
    body_faces_ = body.triangles.size();
    handle_faces_ = handle.triangles.size();
    mug_ = geometry::MergeMeshes({body, handle});
    chosen_[1] = -0.1;
    particles_.resize(3, chosen_);
    for (size_t i = 0; i < particles_.size(); ++i) particles_[i][0] = 0.01 * i;
  }
  std::string Path(const std::string& name) const { return ::testing::TempDir() + "/" + name; }
  geometry::TriangleMesh mug_;
  size_t body_faces_ = 0, handle_faces_ = 0;
  Pose chosen_{};
  std::vector<Pose> particles_;
};

TEST_F(GraspSceneTest, GlbReadsBackWithPartsHandAndParticles) {
  auto scene = MakeGraspScene(mug_, {1}, chosen_.data(), particles_);
  ASSERT_TRUE(scene.ok()) << scene.status();
  ASSERT_TRUE(scene::WriteSceneFile(*scene, Path("grasp.glb")).ok());
  auto read = scene::ReadGlb(Path("grasp.glb"));
  ASSERT_TRUE(read.ok()) << read.status();
  const auto& meshes = read->scene.meshes;
  ASSERT_EQ(meshes.size(), 2u + 1u + particles_.size());
  EXPECT_EQ(meshes[0].name, "object/mug_body");
  EXPECT_EQ(meshes[0].mesh.triangles.size(), body_faces_);
  EXPECT_EQ(meshes[1].name, "object/mug_handle (F)");
  EXPECT_EQ(meshes[1].mesh.triangles.size(), handle_faces_);
  EXPECT_EQ(meshes[1].colour, kForbiddenColour);
  EXPECT_NE(meshes[0].colour, kForbiddenColour);
  const geometry::TriangleMesh hand = ShadowHandModel::Default().PosedMesh(chosen_.data());
  EXPECT_EQ(meshes[2].name, "hand");
  EXPECT_EQ(meshes[2].colour, kHandColour);
  EXPECT_EQ(meshes[2].mesh.triangles.size(), hand.triangles.size());
  // The chosen hand sits where forward kinematics puts it: same bounds, object frame.
  const geometry::Aabb box = geometry::BoundingBox(hand);
  for (int k = 0; k < 3; ++k) {
    EXPECT_FLOAT_EQ(read->position_min[2][k], box.min[k]);
    EXPECT_FLOAT_EQ(read->position_max[2][k], box.max[k]);
  }
  // Particle 2 is the chosen hand moved 2 cm along x, and translucent.
  EXPECT_EQ(meshes[5].name, "particle 2");
  EXPECT_LT(meshes[5].colour[3], 1.f);
  EXPECT_NEAR(read->position_min[5][0], box.min[0] + 0.02f, 1e-5);
  EXPECT_NEAR(read->position_max[5][1], box.max[1], 1e-5);
}

TEST_F(GraspSceneTest, PointCloudsBecomeMarkersAndBadPosesAreRefused) {
  const geometry::PointCloud cloud = geometry::SampleSurface(mug_, 300, 1);
  auto scene = MakeGraspScene(cloud, {1}, nullptr);
  ASSERT_TRUE(scene.ok()) << scene.status();
  size_t faces = 0;
  for (const auto& m : scene->meshes) faces += m.mesh.triangles.size();
  EXPECT_EQ(faces, 4u * 300);
  ASSERT_TRUE(scene::WriteSceneFile(*scene, Path("cloud.ply")).ok());
  auto back = geometry::ReadMesh(Path("cloud.ply"));
  ASSERT_TRUE(back.ok()) << back.status();
  EXPECT_EQ(back->triangles.size(), 4u * 300);
  Pose bad{};
  bad[5] = std::nan("");
  EXPECT_EQ(MakeGraspScene(cloud, {}, bad.data()).status().message(), "hand pose[5] is not finite");
  EXPECT_EQ(MakeGraspScene(mug_, {}, nullptr, {chosen_, bad}).status().message(),
            "particle 1 pose[5] is not finite");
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
