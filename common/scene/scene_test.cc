#include "common/scene/scene.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <iterator>

#include "common/geometry/mesh_io.h"
#include "common/geometry/primitives.h"

namespace negrasp::scene {
namespace {

using ::testing::HasSubstr;

uint32_t U32At(const std::string& bytes, size_t offset) {
  uint32_t v = 0;
  std::memcpy(&v, bytes.data() + offset, 4);  // glTF is little-endian, like this machine
  return v;
}

class SceneTest : public ::testing::Test {
 protected:
  void SetUp() override {
    box_ = geometry::MakeBox(Eigen::Vector3f(0.05f, 0.02f, 0.1f),
                             Eigen::Affine3f(Eigen::Translation3f(0.01f, -0.02f, 0.1f)));
    ball_ = geometry::MakeSphere(0.01f, 6, 8);
    scene_.meshes.push_back({"object/box", box_, {0.2f, 0.4f, 0.8f, 1.f}});
    scene_.meshes.push_back({"particle 3", ball_, {0.5f, 0.5f, 0.5f, 0.25f}});
  }
  std::string Path(const std::string& name) { return ::testing::TempDir() + "/" + name; }
  geometry::TriangleMesh box_, ball_;
  Scene scene_;
};

TEST_F(SceneTest, GlbHasTheBinaryLayoutOfTheSpec) {
  const std::string path = Path("layout.glb");
  ASSERT_TRUE(WriteGlb(scene_, path).ok());
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), {});
  ASSERT_GT(bytes.size(), 28u);
  EXPECT_EQ(U32At(bytes, 0), 0x46546C67u);  // "glTF"
  EXPECT_EQ(U32At(bytes, 4), 2u);
  EXPECT_EQ(U32At(bytes, 8), bytes.size());
  const uint32_t json_length = U32At(bytes, 12);
  EXPECT_EQ(U32At(bytes, 16), 0x4E4F534Au);  // JSON
  EXPECT_EQ(json_length % 4, 0u);
  const std::string json = bytes.substr(20, json_length);
  EXPECT_THAT(json, HasSubstr("\"BLEND\""));
  EXPECT_THAT(json, HasSubstr("\"negrasp object frame, z up\""));
  const size_t bin = 20 + json_length;
  EXPECT_EQ(U32At(bytes, bin + 4), 0x004E4942u);  // BIN
  EXPECT_EQ(bin + 8 + U32At(bytes, bin), bytes.size());
}

TEST_F(SceneTest, EncodeGlbGivesTheBytesWriteGlbWrites) {
  const std::string path = Path("encoded.glb");
  ASSERT_TRUE(WriteGlb(scene_, path).ok());
  std::ifstream in(path, std::ios::binary);
  const std::string written((std::istreambuf_iterator<char>(in)), {});
  absl::StatusOr<std::string> encoded = EncodeGlb(scene_);
  ASSERT_TRUE(encoded.ok()) << encoded.status();
  EXPECT_EQ(*encoded, written);
  EXPECT_EQ(EncodeGlb(Scene{}).status().message(), "scene: no meshes");
}

TEST_F(SceneTest, GlbReadsBackWithCountsBoundsAndColours) {
  const std::string path = Path("round_trip.glb");
  ASSERT_TRUE(WriteGlb(scene_, path).ok());
  absl::StatusOr<GlbContents> read = ReadGlb(path);
  ASSERT_TRUE(read.ok()) << read.status();
  ASSERT_EQ(read->scene.meshes.size(), 2u);
  EXPECT_EQ(read->root_rotation, kZUpToYUp);
  for (size_t i = 0; i < 2; ++i) {
    const SceneMesh& want = scene_.meshes[i];
    const SceneMesh& got = read->scene.meshes[i];
    EXPECT_EQ(got.name, want.name);
    EXPECT_EQ(got.colour, want.colour);
    EXPECT_EQ(got.mesh.vertices, want.mesh.vertices);
    EXPECT_EQ(got.mesh.triangles, want.mesh.triangles);
    const geometry::Aabb box = geometry::BoundingBox(want.mesh);
    for (int k = 0; k < 3; ++k) {
      EXPECT_FLOAT_EQ(read->position_min[i][k], box.min[k]) << want.name << " axis " << k;
      EXPECT_FLOAT_EQ(read->position_max[i][k], box.max[k]) << want.name << " axis " << k;
    }
  }
  EXPECT_FLOAT_EQ(read->position_max[0][2], 0.2f);  // the box's top, object frame (z up)
}

TEST_F(SceneTest, PlyHoldsEveryMesh) {
  const std::string path = Path("scene.ply");
  ASSERT_TRUE(WriteSceneFile(scene_, path).ok());
  absl::StatusOr<geometry::TriangleMesh> read = geometry::ReadMesh(path);
  ASSERT_TRUE(read.ok()) << read.status();
  EXPECT_EQ(read->vertices.size(), box_.vertices.size() + ball_.vertices.size());
  EXPECT_EQ(read->triangles.size(), box_.triangles.size() + ball_.triangles.size());
}

TEST_F(SceneTest, BadScenesAndNamesAreRefused) {
  EXPECT_EQ(WriteGlb(Scene{}, Path("empty.glb")).message(), "scene: no meshes");
  Scene bad = scene_;
  bad.meshes[1].mesh.triangles[0][1] = 9999;
  const absl::Status index = WriteGlb(bad, Path("bad.glb"));
  EXPECT_EQ(index.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(index.message(), HasSubstr("scene mesh 'particle 3': mesh triangle 0 index 9999"));
  bad = scene_;
  bad.meshes[0].colour[3] = 1.5f;
  EXPECT_THAT(WritePly(bad, Path("bad.ply")).message(), HasSubstr("outside [0, 1]"));
  EXPECT_EQ(WriteSceneFile(scene_, Path("scene.obj")).message(),
            "scene file '" + Path("scene.obj") + "': the name must end in .glb or .ply");
  EXPECT_EQ(WriteGlb(scene_, "/nonexistent-dir/x.glb").code(), absl::StatusCode::kNotFound);
  EXPECT_EQ(ReadGlb(Path("scene.ply")).status().code(), absl::StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace negrasp::scene
