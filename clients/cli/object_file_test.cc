#include "clients/cli/object_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "proto/request_limits.h"

namespace negrasp::cli {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

std::string Write(const std::string& name, const std::string& text) {
  std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

// A 4 cm square of two triangles, (0 1 2) and (0 2 3), with `vertex_label` / `face_label`
// property lines and values, and the header `comments`.
std::string SquarePly(const std::string& comments, const std::string& vertex_label,
                      const std::string& face_label, const std::vector<std::string>& vertex_values,
                      const std::vector<std::string>& face_values) {
  std::string ply = "ply\nformat ascii 1.0\n" + comments +
                    "element vertex 4\nproperty float x\nproperty float y\nproperty float z\n" +
                    vertex_label + "element face 2\nproperty list uchar int vertex_indices\n" +
                    face_label + "end_header\n";
  const char* xyz[4] = {"-0.02 -0.02 0", "0.02 -0.02 0", "0.02 0.02 0", "-0.02 0.02 0"};
  for (int v = 0; v < 4; ++v) {
    ply += std::string(xyz[v]) + (vertex_values.empty() ? "" : " " + vertex_values[v]) + "\n";
  }
  ply += "3 0 1 2" + (face_values.empty() ? "" : " " + face_values[0]) + "\n";
  ply += "3 0 2 3" + (face_values.empty() ? "" : " " + face_values[1]) + "\n";
  return ply;
}

constexpr char kParts[] = "comment part 0 mug_body\ncomment part 1 mug_handle\n";

TEST(ObjectFileTest, PlyFaceLabelsBecomeSampledPointLabels) {
  const std::string path =
      Write("faces.ply", SquarePly(kParts, "", "property int label\n", {}, {"0", "1"}));
  absl::StatusOr<ObjectFile> file = ReadObjectFile(path);
  ASSERT_TRUE(file.ok()) << file.status();
  EXPECT_TRUE(file->is_mesh());
  EXPECT_THAT(file->mesh.face_labels, ElementsAre(0, 1));
  v1::ObjectModel object;
  ObjectFileToProto(*file, /*sample_seed=*/2, &object);
  EXPECT_EQ(object.mesh().triangles_size(), 6);
  ASSERT_EQ(object.points().xyz_size(), 3 * v1::kMeshSamplePoints);
  ASSERT_EQ(object.point_labels_size(), v1::kMeshSamplePoints);
  EXPECT_THAT(object.part_names(), ElementsAre("mug_body", "mug_handle"));
  // Triangle (0 1 2) lies below the diagonal y = x, (0 2 3) above it.
  for (int i = 0; i < v1::kMeshSamplePoints; ++i) {
    const float x = object.points().xyz(3 * i), y = object.points().xyz(3 * i + 1);
    if (std::abs(x - y) > 1e-4f) {
      EXPECT_EQ(object.point_labels(i), y > x ? 1 : 0) << i;
    }
  }
}

TEST(ObjectFileTest, PlyVertexLabelsAreVotedOntoFaces) {
  // Vertices 0, 2, 3 are the handle: face (0 1 2) has two handle corners, (0 2 3) three.
  const std::string path = Write(
      "vertices.ply", SquarePly(kParts, "property int label\n", "", {"1", "0", "1", "1"}, {}));
  absl::StatusOr<ObjectFile> file = ReadObjectFile(path);
  ASSERT_TRUE(file.ok()) << file.status();
  EXPECT_THAT(file->mesh.face_labels, ElementsAre(1, 1));
  EXPECT_THAT(file->part_names(), ElementsAre("mug_body", "mug_handle"));
}

TEST(ObjectFileTest, ObjGroupsNameTheParts) {
  const std::string path = Write("groups.obj",
                                 "v -0.02 -0.02 0\nv 0.02 -0.02 0\nv 0.02 0.02 0\nv -0.02 0.02 0\n"
                                 "g body\nf 1 2 3\ng handle\nf 1 3 4\n");
  absl::StatusOr<ObjectFile> file = ReadObjectFile(path);
  ASSERT_TRUE(file.ok()) << file.status();
  EXPECT_THAT(file->mesh.face_labels, ElementsAre(0, 1));
  EXPECT_THAT(file->part_names(), ElementsAre("body", "handle"));
}

TEST(ObjectFileTest, UnlabelledMeshGoesOutAsTheMeshAlone) {
  const std::string path = Write("plain.ply", SquarePly("", "", "", {}, {}));
  absl::StatusOr<ObjectFile> file = ReadObjectFile(path);
  ASSERT_TRUE(file.ok()) << file.status();
  EXPECT_FALSE(file->labelled());
  v1::ObjectModel object;
  ObjectFileToProto(*file, 2, &object);
  EXPECT_EQ(object.mesh().triangles_size(), 6);
  EXPECT_EQ(object.points().xyz_size(), 0);  // the gateway samples it
  EXPECT_EQ(object.point_labels_size(), 0);
}

TEST(ObjectFileTest, LabelledPointCloudKeepsItsLabels) {
  const std::string path = Write(
      "points.ply", std::string("ply\nformat ascii 1.0\n") + kParts +
                        "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                        "property int label\nend_header\n0 0 0 0\n0.02 0 0 1\n0 0.02 0 1\n");
  absl::StatusOr<ObjectFile> file = ReadObjectFile(path);
  ASSERT_TRUE(file.ok()) << file.status();
  v1::ObjectModel object;
  ObjectFileToProto(*file, 2, &object);
  EXPECT_EQ(object.points().xyz_size(), 9);
  EXPECT_THAT(object.point_labels(), ElementsAre(0, 1, 1));
  EXPECT_THAT(object.part_names(), ElementsAre("mug_body", "mug_handle"));
}

TEST(ObjectFileTest, BadLabelsNameTheFileAndTheElement) {
  const std::string unnamed =
      Write("unnamed.ply",
            SquarePly("comment part 0 mug_body\n", "", "property int label\n", {}, {"0", "2"}));
  absl::StatusOr<ObjectFile> file = ReadObjectFile(unnamed);
  EXPECT_EQ(file.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(file.status().message(),
            unnamed +
                ": face 1 has label 2, which has no name; add the header line 'comment "
                "part 2 <name>'");

  const std::string no_comments =
      Write("no_comments.ply", SquarePly("", "property int label\n", "", {"0", "0", "1", "1"}, {}));
  file = ReadObjectFile(no_comments);
  EXPECT_EQ(file.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(file.status().message(), HasSubstr(no_comments + ": vertex 0 has label 0"));

  const std::string partial = Write(
      "partial.ply", SquarePly(kParts, "property int label\n", "", {"0", "-1", "1", "1"}, {}));
  file = ReadObjectFile(partial);
  EXPECT_EQ(file.status().message(),
            partial +
                ": vertex 1 has no part while others have one (label -1); label every "
                "vertex or none");

  const std::string ungrouped =
      Write("ungrouped.obj",
            "v 0 0 0\nv 0.02 0 0\nv 0 0.02 0\nv 0.02 0.02 0\nf 1 2 3\ng handle\n"
            "f 2 4 3\n");
  file = ReadObjectFile(ungrouped);
  EXPECT_EQ(file.status().message(),
            ungrouped +
                ": face 0 has no part while others have one (outside every g group); "
                "label every face or none");

  file = ReadObjectFile(Write("mesh.stl", "solid"));
  EXPECT_EQ(file.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(file.status().message(), HasSubstr("mesh.stl"));
}

}  // namespace
}  // namespace negrasp::cli
