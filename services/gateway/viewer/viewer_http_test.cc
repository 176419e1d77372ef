#include "services/gateway/viewer/viewer_http.h"

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "common/scene/scene.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "nlohmann/json.hpp"

namespace negrasp::gateway {
namespace {

using ::testing::Contains;
using ::testing::HasSubstr;
using ::testing::StartsWith;

nlohmann::json HandPose() {
  return {{"translation", {0.0, -0.12, 0.06}},
          {"axisAngle", {1.5, 0.0, 0.0}},
          {"joints", std::vector<double>(22, 0.1)}};
}

// A built-in mug, the handle forbidden, and `particles` particles.
nlohmann::json SceneBody(int particles) {
  nlohmann::json response = {
      {"pose", HandPose()},
      {"parse",
       {{"parts", {{{"name", "mug_body"}}, {{"name", "mug_handle"}, {"forbidden", true}}}}}},
      {"forbiddenPoints", 120}};
  for (int i = 0; i < particles; ++i)
    response["sample"]["particles"].push_back({{"pose", HandPose()}});
  return {{"request", {{"object", {{"category", "mug"}}}}},
          {"response", response},
          {"particles", true}};
}

rpc::HttpResponse Post(const std::string& body) {
  return AnswerScene({"POST", "/v1/scene", {}, body});
}

void ExpectBadRequest(const rpc::HttpResponse& r, const std::string& message_part) {
  EXPECT_EQ(r.status, 400) << r.body;
  EXPECT_EQ(r.content_type, "application/json");
  const nlohmann::json body = nlohmann::json::parse(r.body, nullptr, false);
  ASSERT_TRUE(body.is_object()) << r.body;
  EXPECT_EQ(body.value("status", ""), "INVALID_ARGUMENT");
  EXPECT_THAT(body.value("message", ""), HasSubstr(message_part));
}

TEST(ViewerAssetsTest, PageLoadsTheEmbeddedBundle) {
  EXPECT_THAT(std::string(ViewerPage()),
              HasSubstr("script.src = attempt === 1 ? '/viewer/viewer.js'"));
  EXPECT_THAT(std::string(ViewerPage()), HasSubstr("id=\"scene-state\""));
  EXPECT_THAT(std::string(ViewerScript()), StartsWith("/* negrasp viewer bundle, sources sha256 "));
  EXPECT_GT(ViewerScript().size(), 100000u);  // three.js is in it
  EXPECT_THAT(std::string(ViewerScript()), HasSubstr("/v1/scene"));
}

TEST(SceneEndpointTest, DrawsObjectPartsForbiddenPartHandAndParticles) {
  const rpc::HttpResponse r = Post(SceneBody(2).dump());
  ASSERT_EQ(r.status, 200) << r.body;
  EXPECT_EQ(r.content_type, "model/gltf-binary");
  EXPECT_THAT(r.body, StartsWith("glTF"));
  const std::string path = absl::StrCat(::testing::TempDir(), "/viewer_scene.glb");
  std::ofstream(path, std::ios::binary) << r.body;
  absl::StatusOr<scene::GlbContents> glb = scene::ReadGlb(path);
  ASSERT_TRUE(glb.ok()) << glb.status();
  std::vector<std::string> names;
  for (const scene::SceneMesh& m : glb->scene.meshes) names.push_back(m.name);
  EXPECT_THAT(names, Contains("object/mug_handle (F)")) << absl::StrJoin(names, ", ");
  EXPECT_THAT(names, Contains("object/mug_body"));
  EXPECT_THAT(names, Contains("hand"));
  EXPECT_THAT(names, Contains("particle 1"));
  std::remove(path.c_str());
}

TEST(SceneEndpointTest, WithoutParticlesDrawsOnlyTheChosenHand) {
  nlohmann::json body = SceneBody(3);
  body["particles"] = false;
  const rpc::HttpResponse r = Post(body.dump());
  ASSERT_EQ(r.status, 200) << r.body;
  EXPECT_EQ(r.body.find("particle 0"), std::string::npos);
  EXPECT_NE(r.body.find("\"hand\""), std::string::npos);
}

TEST(SceneEndpointTest, RefusesBadBodiesNamingWhatIsWrong) {
  ExpectBadRequest(Post("not json"), "the body is not a JSON object");
  ExpectBadRequest(Post(R"({"request": {}})"), "'response' is missing");
  ExpectBadRequest(Post(R"({"request": {"nope": 1}, "response": {}})"),
                   "'request' is not a GraspRequest in proto3 JSON");
  nlohmann::json no_pose = SceneBody(0);
  no_pose["response"].erase("pose");
  ExpectBadRequest(Post(no_pose.dump()), "response: pose needs 3 + 3 + 22 values");
  ExpectBadRequest(Post(SceneBody(kMaxSceneParticles + 1).dump()), "257 particles; at most 256");
  nlohmann::json unknown = SceneBody(0);
  unknown["request"]["object"]["category"] = "spaceship";
  ExpectBadRequest(Post(unknown.dump()), "'spaceship' is not a built-in category");
}

}  // namespace
}  // namespace negrasp::gateway
