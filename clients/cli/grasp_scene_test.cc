#include "clients/cli/grasp_scene.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/convert/convert.h"
#include "common/hand/scene_export.h"
#include "common/hand/shadow_hand.h"
#include "common/objects/objects.h"

namespace negrasp::cli {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

class GraspSceneTest : public ::testing::Test {
 protected:
  void SetUp() override {
    request_.mutable_object()->set_category("mug");
    request_.set_example_seed(3);
    std::array<float, hand::kPoseDim> pose{};
    pose[1] = -0.1f;
    convert::PoseToProto(pose.data(), response_.mutable_pose());
    for (int i = 0; i < 2; ++i) {
      pose[0] = 0.01f * i;
      convert::PoseToProto(pose.data(),
                           response_.mutable_sample()->add_particles()->mutable_pose());
    }
    auto* parse = response_.mutable_parse();
    parse->add_parts()->set_name("mug_body");
    auto* handle = parse->add_parts();
    handle->set_name("mug_handle");
    handle->set_forbidden(true);
    response_.set_forbidden_points(412);
  }
  static std::vector<std::string> Names(const scene::Scene& s) {
    std::vector<std::string> names;
    for (const auto& m : s.meshes) names.push_back(m.name);
    return names;
  }
  v1::GraspRequest request_;
  v1::GraspResponse response_;
};

TEST_F(GraspSceneTest, BuiltInExampleHasItsPartsWithTheForbiddenOneRed) {
  auto s = GraspSceneOf(request_, response_, /*particles=*/true);
  ASSERT_TRUE(s.ok()) << s.status();
  EXPECT_THAT(Names(s->scene), ElementsAre("object/mug_body", "object/mug_handle (F)", "hand",
                                           "particle 0", "particle 1"));
  EXPECT_EQ(s->scene.meshes[1].colour, hand::kForbiddenColour);
  EXPECT_EQ(s->note, "F drawn as object part mug_handle; the grounding's F: 412 points");
  // The object is the gateway's example: the same mesh, face for face.
  const auto mug = objects::MakeObject("mug", 3);
  ASSERT_TRUE(mug.ok());
  EXPECT_EQ(s->scene.meshes[0].mesh.triangles.size() + s->scene.meshes[1].mesh.triangles.size(),
            mug->mesh.triangles.size());
}

TEST_F(GraspSceneTest, ALabelledMeshFromAFileKeepsItsParts) {
  // As export_objects writes it and ReadMesh reads it back: face labels with part names.
  geometry::TriangleMesh mesh = objects::MakeObject("mug", 5)->mesh;
  request_.mutable_object()->clear_category();
  convert::MeshToProto(mesh, request_.mutable_object()->mutable_mesh());
  auto s = GraspSceneOf(request_, response_, /*particles=*/false, &mesh);
  ASSERT_TRUE(s.ok()) << s.status();
  EXPECT_THAT(Names(s->scene), ElementsAre("object/mug_body", "object/mug_handle (F)", "hand"));
}

TEST_F(GraspSceneTest, CallerMeshesHaveNoPartsAndBadResponsesAreRefused) {
  geometry::TriangleMesh box;
  box.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  box.triangles = {{0, 1, 2}};
  convert::MeshToProto(box, request_.mutable_object()->mutable_mesh());
  auto s = GraspSceneOf(request_, response_, /*particles=*/false);
  ASSERT_TRUE(s.ok()) << s.status();
  EXPECT_THAT(Names(s->scene), ElementsAre("object", "hand"));
  EXPECT_EQ(s->note,
            "no F drawn (the object has no labelled part the parser forbade); the "
            "grounding's F: 412 points");

  v1::GraspResponse no_pose = response_;
  no_pose.mutable_pose()->clear_joints();
  EXPECT_EQ(GraspSceneOf(request_, no_pose, false).status().message(),
            "response: pose needs 3 + 3 + 22 values");
  v1::GraspRequest unknown;
  unknown.mutable_object()->set_category("spaceship");
  const absl::Status bad = GraspSceneOf(unknown, response_, false).status();
  EXPECT_EQ(bad.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(bad.message(), HasSubstr("'spaceship' is not a built-in category"));
}

// Look-ahead trajectories become one marker mesh per step with an occupied slot, at the slots'
// positions; a step with none is left out, and a trajectory of the wrong size is refused.
TEST_F(GraspSceneTest, LookaheadStepsBecomeOneMarkerMeshEach) {
  v1::LookaheadTrajectories* lookahead = response_.mutable_sample()->mutable_lookahead();
  const int steps = 3, particles = 2;
  lookahead->set_num_steps(steps);
  lookahead->set_num_particles(particles);
  for (int i = 0; i < steps; ++i) {
    for (int k = 0; k < particles; ++k) {
      for (int j = 0; j < 8; ++j) {
        // Step 1 has no occupied slot; elsewhere slot 0 of each particle at x = 1 cm x step.
        const bool occupied = i != 1 && j == 0;
        for (float v : {0.01f * i, 0.02f * k, 0.f, occupied ? 1.f : 0.f})
          lookahead->add_contacts(v);
      }
    }
  }
  auto s = GraspSceneOf(request_, response_, /*particles=*/false);
  ASSERT_TRUE(s.ok()) << s.status();
  EXPECT_THAT(Names(s->scene), ElementsAre("object/mug_body", "object/mug_handle (F)", "hand",
                                           "lookahead/step 0", "lookahead/step 2"));
  const scene::SceneMesh& last = s->scene.meshes.back();
  EXPECT_EQ(last.mesh.triangles.size(), 2u * 4u);  // two occupied slots, a tetrahedron each
  Eigen::Vector3f mean = Eigen::Vector3f::Zero();
  for (const auto& v : last.mesh.vertices) mean += v;
  mean /= static_cast<float>(last.mesh.vertices.size());
  EXPECT_NEAR(mean.x(), 0.02f, 1e-6f);
  EXPECT_NEAR(mean.y(), 0.01f, 1e-6f);
  EXPECT_NE(last.colour, hand::kForbiddenColour);
  EXPECT_NE(last.colour, s->scene.meshes[3].colour);  // steps are told apart by shade

  lookahead->add_contacts(0.f);
  auto bad = GraspSceneOf(request_, response_, /*particles=*/false);
  EXPECT_EQ(bad.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(bad.status().message()), HasSubstr("response.sample.lookahead"));
}

}  // namespace
}  // namespace negrasp::cli
