// negrasp-cli as a user runs it: the real binary against the five real services.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <memory>
#include <utility>
#include <vector>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "common/geometry/mesh_io.h"
#include "common/geometry/primitives.h"
#include "common/hand/shadow_hand.h"
#include "common/scene/scene.h"
#include "common/testing/service_process.h"
#include "google/protobuf/util/json_util.h"
#include "tests/integration/cluster_suite.h"

namespace negrasp {
namespace {

using ::testing::HasSubstr;
using ::testing::MatchesRegex;

using CliRun = testing::BinaryRun;

CliRun RunCli(const std::vector<std::string>& args, bool capture_stderr = false) {
  return testing::RunBinary("negrasp-cli", args, capture_stderr);
}

TEST(CliTest, UnknownEnumValuesAreRefusedBeforeAnyCall) {
  // Nothing listens on port 1: the flag check must come first.
  const CliRun mode = RunCli({"grasp", "--target=127.0.0.1:1", "--mode=fulll"}, true);
  EXPECT_EQ(mode.exit_code, 2);
  EXPECT_EQ(mode.output,
            "grasp: --mode: unknown value 'fulll' (expected one of: full, bon, cfg, smc, "
            "single)\n");
  const CliRun backend = RunCli({"grasp", "--target=127.0.0.1:1", "--parser_backend=gpt"}, true);
  EXPECT_EQ(backend.exit_code, 2);
  EXPECT_THAT(backend.output, HasSubstr("--parser_backend: unknown value 'gpt'"));
  const CliRun region =
      RunCli({"grasp", "--target=127.0.0.1:1", "--forbidden_region=intersection"}, true);
  EXPECT_EQ(region.exit_code, 2);
  EXPECT_EQ(region.output,
            "grasp: --forbidden_region: unknown value 'intersection' (expected one of: union, "
            "first_part)\n");
}

// A mug of two boxes, mug_body for x < 0.02 m and mug_handle (the part the instruction forbids)
// for x > 0.03 m, each box labelled by part.
geometry::TriangleMesh TwoBoxMug() {
  geometry::TriangleMesh body = geometry::MakeBox(
      {0.035f, 0.03f, 0.04f}, Eigen::Affine3f(Eigen::Translation3f(-0.015f, 0.f, 0.f)));
  geometry::SetAllFaceLabels(&body, 0, "mug_body");
  geometry::TriangleMesh handle = geometry::MakeBox(
      {0.01f, 0.01f, 0.02f}, Eigen::Affine3f(Eigen::Translation3f(0.04f, 0.f, 0.f)));
  geometry::SetAllFaceLabels(&handle, 1, "mug_handle");
  return geometry::MergeMeshes({body, handle});
}
constexpr float kHandleFromX_m = 0.025f;  // between the boxes

// The mug as an ASCII PLY whose labels are on the vertex element.
std::string WriteVertexLabelledPly(const geometry::TriangleMesh& mesh, const std::string& path) {
  std::vector<int> vertex_labels(mesh.num_vertices(), -1);
  for (size_t t = 0; t < mesh.num_triangles(); ++t) {
    for (int k = 0; k < 3; ++k) vertex_labels[mesh.triangles[t][k]] = mesh.face_labels[t];
  }
  std::ofstream out(path);
  out << "ply\nformat ascii 1.0\ncomment part 0 mug_body\ncomment part 1 mug_handle\n"
      << "element vertex " << mesh.num_vertices()
      << "\nproperty float x\nproperty float y\nproperty float z\nproperty int label\n"
      << "element face " << mesh.num_triangles()
      << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (size_t v = 0; v < mesh.num_vertices(); ++v) {
    out << mesh.vertices[v].x() << " " << mesh.vertices[v].y() << " " << mesh.vertices[v].z() << " "
        << vertex_labels[v] << "\n";
  }
  for (const Eigen::Vector3i& t : mesh.triangles) {
    out << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
  }
  return path;
}

TEST(CliTest, BadLabelsAndGroundingBackendsAreRefusedBeforeAnyCall) {
  const CliRun backend =
      RunCli({"grasp", "--target=127.0.0.1:1", "--grounding_backend=find3d"}, true);
  EXPECT_EQ(backend.exit_code, 2);
  EXPECT_EQ(backend.output,
            "grasp: --grounding_backend: unknown value 'find3d' (expected one of: '', labels, "
            "learned, torchscript)\n");
  const std::string unnamed = ::testing::TempDir() + "/cli_unnamed_label.ply";
  std::ofstream(unnamed) << "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                            "property float y\nproperty float z\nelement face 1\nproperty "
                            "list uchar int vertex_indices\nproperty int label\nend_header\n"
                            "0 0 0\n0.05 0 0\n0 0.05 0\n3 0 1 2 1\n";
  const CliRun label = RunCli({"grasp", "--target=127.0.0.1:1", "--object=" + unnamed}, true);
  EXPECT_EQ(label.exit_code, 2);
  EXPECT_EQ(label.output, "grasp: --object: " + unnamed +
                              ": face 0 has label 1, which has no name; add the header line "
                              "'comment part 1 <name>'\n");
  const std::string plain = ::testing::TempDir() + "/cli_unlabelled.obj";
  ASSERT_TRUE(geometry::WriteMeshObj(plain, geometry::MakeBox({0.03f, 0.03f, 0.03f})).ok());
  const CliRun labels = RunCli(
      {"grasp", "--target=127.0.0.1:1", "--object=" + plain, "--grounding_backend=labels"}, true);
  EXPECT_EQ(labels.exit_code, 2);
  EXPECT_EQ(labels.output, "grasp: --grounding_backend=labels: " + plain +
                               " has no part labels (PLY: a `label` property; OBJ: `g` groups)\n");
}

class CliClusterTest : public testing::ClusterSuite {
 protected:
  // The README's mug, small enough for a test, with more flags.
  static CliRun GraspMug(const std::vector<std::string>& flags, bool capture_stderr = false) {
    if (cluster_ == nullptr) return {};
    std::vector<std::string> args = {
        "grasp",
        "--target=" + cluster_->gateway().address(),
        "--category=mug",
        "--instruction=Grasp the mug by the body but never touch the handle",
        "--example_seed=3",
        "--seed=7",
        "--particles=4",
        "--steps=5"};
    args.insert(args.end(), flags.begin(), flags.end());
    return RunCli(args, capture_stderr);
  }
};

TEST_F(CliClusterTest, GraspPrintsTheSummaryByDefault) {
  const CliRun run = GraspMug({"--validate"});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_THAT(run.output, HasSubstr("  prompt A        Grasp the mug by the body\n"));
  EXPECT_THAT(run.output, HasSubstr("  forbidden part  mug_handle\n"));
  EXPECT_THAT(run.output, HasSubstr("  prompt B        Grasp the mug by the handle\n"));
  EXPECT_THAT(run.output, MatchesRegex("(.|\n)*forbidden region F: [1-9][0-9]* points\n(.|\n)*"));
  EXPECT_THAT(run.output, MatchesRegex("(.|\n)*  distance to F +[0-9.]+ mm\n(.|\n)*"));
  EXPECT_THAT(run.output, MatchesRegex("(.|\n)*physics: (stable|UNSTABLE)(.|\n)*"));
  EXPECT_THAT(run.output, HasSubstr("  gravity -z "));
  EXPECT_THAT(run.output, MatchesRegex("(.|\n)*time [0-9.]+ s: parse [0-9.]+ s, ground [0-9.]+ "
                                       "s, sample [0-9.]+ s, validate [0-9.]+ s\n(.|\n)*"));
  EXPECT_EQ(run.output.find('{'), std::string::npos) << "summary, not JSON";
}

TEST_F(CliClusterTest, JsonPrintsTheWholeResponse) {
  const CliRun run = GraspMug({"--json"});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  v1::GraspResponse response;
  ASSERT_TRUE(google::protobuf::util::JsonStringToMessage(run.output, &response).ok())
      << run.output;
  EXPECT_EQ(response.parse().forbidden_part(), "mug_handle");
  EXPECT_EQ(response.pose().joints_size(), hand::kNumJoints);
  EXPECT_GT(response.forbidden_points(), 0);
}

TEST_F(CliClusterTest, SceneWritesTheGraspForAViewer) {
  const std::string path = ::testing::TempDir() + "/cli_mug.glb";
  const CliRun run = GraspMug({"--scene=" + path, "--scene_particles"}, /*capture_stderr=*/true);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_THAT(run.output, HasSubstr("scene: wrote " + path +
                                    " (7 meshes; F drawn as object part "
                                    "mug_handle; the grounding's F: "));
  absl::StatusOr<scene::GlbContents> glb = scene::ReadGlb(path);
  ASSERT_TRUE(glb.ok()) << glb.status();
  std::vector<std::string> names;
  for (const auto& m : glb->scene.meshes) names.push_back(m.name);
  EXPECT_EQ(absl::StrJoin(names, ", "),
            "object/mug_body, object/mug_handle (F), hand, particle 0, particle 1, particle 2, "
            "particle 3");
  // The hand is within reach of the mug (the mug fits in a 0.3 m box around the origin).
  for (int k = 0; k < 3; ++k) {
    EXPECT_GT(glb->position_max[2][k], -0.3f) << k;
    EXPECT_LT(glb->position_min[2][k], 0.3f) << k;
  }
  const CliRun bad = GraspMug({"--scene=" + path + ".obj"}, true);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.output, HasSubstr("--scene: '" + path + ".obj' must end in .glb or .ply"));
}

// --lookahead through the real gateway and sampler: the same seeded grasp as without it, the
// record counted in the summary and drawn in --scene one marker mesh per step, near the mug; over
// the size cap the gateway refuses the request naming return_lookahead.
TEST_F(CliClusterTest, LookaheadIsRecordedWithoutChangingTheGrasp) {
  v1::GraspResponse plain, recorded;
  for (auto [flags, response] :
       {std::pair{std::vector<std::string>{"--json"}, &plain},
        std::pair{std::vector<std::string>{"--json", "--lookahead"}, &recorded}}) {
    const CliRun run = GraspMug(flags);
    ASSERT_EQ(run.exit_code, 0) << run.output;
    ASSERT_TRUE(google::protobuf::util::JsonStringToMessage(run.output, response).ok());
  }
  EXPECT_FALSE(plain.sample().has_lookahead());
  EXPECT_EQ(recorded.sample().lookahead().num_steps(), 5);
  EXPECT_EQ(recorded.sample().lookahead().num_particles(), 4);
  EXPECT_EQ(recorded.pose().SerializeAsString(), plain.pose().SerializeAsString());
  EXPECT_EQ(recorded.sample().selected(), plain.sample().selected());

  const std::string path = ::testing::TempDir() + "/cli_mug_lookahead.glb";
  const CliRun run = GraspMug({"--lookahead", "--scene=" + path}, /*capture_stderr=*/true);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_THAT(run.output, HasSubstr("  look-ahead          5 steps x 4 particles recorded"));
  absl::StatusOr<scene::GlbContents> glb = scene::ReadGlb(path);
  ASSERT_TRUE(glb.ok()) << glb.status();
  int steps = 0;
  for (size_t m = 0; m < glb->scene.meshes.size(); ++m) {
    if (!absl::StartsWith(glb->scene.meshes[m].name, "lookahead/step ")) continue;
    ++steps;
    for (int k = 0; k < 3; ++k) {
      EXPECT_GT(glb->position_min[m][k], -0.5f) << glb->scene.meshes[m].name;
      EXPECT_LT(glb->position_max[m][k], 0.5f) << glb->scene.meshes[m].name;
    }
  }
  EXPECT_GE(steps, 1);
  EXPECT_LE(steps, 5);

  const CliRun refused = GraspMug({"--lookahead", "--particles=256", "--steps=31"}, true);
  EXPECT_NE(refused.exit_code, 0);
  EXPECT_THAT(refused.output, HasSubstr("code 3: "));  // INVALID_ARGUMENT
  EXPECT_THAT(refused.output, HasSubstr("return_lookahead: N 256 x S 31"));
}

// The file's part labels reach the grounding's labels backend, whichever format carries them:
// F is exactly the points of the labelled handle. --grounding_backend=learned overrides them.
TEST_F(CliClusterTest, PartLabelsOfTheObjectFileReachTheLabelsBackend) {
  const geometry::TriangleMesh mug = TwoBoxMug();
  const std::string dir = ::testing::TempDir();
  ASSERT_TRUE(geometry::WriteMeshPly(dir + "/cli_faces.ply", mug).ok());
  ASSERT_TRUE(geometry::WriteMeshObj(dir + "/cli_groups.obj", mug).ok());
  const std::string files[] = {dir + "/cli_faces.ply", dir + "/cli_groups.obj",
                               WriteVertexLabelledPly(mug, dir + "/cli_vertices.ply")};
  for (const std::string& file : files) {
    SCOPED_TRACE(file);
    const CliRun run = GraspMug({"--object=" + file, "--json", "--return_grounding"});
    ASSERT_EQ(run.exit_code, 0) << run.output;
    v1::GraspResponse response;
    ASSERT_TRUE(google::protobuf::util::JsonStringToMessage(run.output, &response).ok());
    EXPECT_EQ(response.grounding().backend(), "labels");
    const auto& xyz = response.object_points().xyz();
    std::vector<int> handle;
    for (int i = 0; 3 * i < xyz.size(); ++i) {
      if (xyz[3 * i] > kHandleFromX_m) handle.push_back(i);
    }
    EXPECT_GT(handle.size(), 0u);
    EXPECT_EQ(std::vector<int>(response.grounding().forbidden_indices().begin(),
                               response.grounding().forbidden_indices().end()),
              handle);
    EXPECT_EQ(response.forbidden_points(), static_cast<int>(handle.size()));
  }
  const CliRun learned = GraspMug(
      {"--object=" + files[0], "--grounding_backend=learned", "--json", "--return_grounding"});
  ASSERT_EQ(learned.exit_code, 0) << learned.output;
  v1::GraspResponse response;
  ASSERT_TRUE(google::protobuf::util::JsonStringToMessage(learned.output, &response).ok());
  EXPECT_EQ(response.grounding().backend(), "learned");
}

}  // namespace
}  // namespace negrasp
