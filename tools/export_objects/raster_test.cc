#include "tools/export_objects/raster.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <iterator>

#include "common/geometry/primitives.h"

namespace negrasp::tools {
namespace {

TEST(RasterTest, NearerShellHidesFartherOne) {
  // Two boxes on the camera axis (view from +x): the nearer (red) one must cover the centre.
  geometry::TriangleMesh mesh = geometry::MakeBox(
      Eigen::Vector3f(0.01f, 0.05f, 0.05f), Eigen::Affine3f(Eigen::Translation3f(-0.1f, 0, 0)));
  const size_t far_faces = mesh.triangles.size();
  const geometry::TriangleMesh near = geometry::MakeBox(
      Eigen::Vector3f(0.01f, 0.02f, 0.02f), Eigen::Affine3f(Eigen::Translation3f(0.1f, 0, 0)));
  const int base = static_cast<int>(mesh.vertices.size());
  mesh.vertices.insert(mesh.vertices.end(), near.vertices.begin(), near.vertices.end());
  for (auto t : near.triangles) mesh.triangles.push_back(t + Eigen::Vector3i::Constant(base));
  std::vector<Rgb> colours(mesh.triangles.size(), Rgb{0, 0, 255});
  for (size_t f = far_faces; f < colours.size(); ++f) colours[f] = {255, 0, 0};
  Image image(100, 100, {255, 255, 255});
  const double px_per_m = DrawMesh(mesh, colours, View{0.0, 0.0}, Cell{0, 0, 100, 100}, &image);
  EXPECT_GT(px_per_m, 100.0);
  const Rgb centre = image.Get(50, 50);
  EXPECT_GT(centre[0], 100);  // red, shaded
  EXPECT_EQ(centre[2], 0);
  const Rgb side = image.Get(50, 15);  // only the big far box reaches here
  EXPECT_EQ(side[0], 0);
  EXPECT_GT(side[2], 100);
  EXPECT_EQ(image.Get(2, 2), (Rgb{255, 255, 255}));  // background untouched
}

TEST(RasterTest, WritesAPng) {
  Image image(8, 4, {10, 20, 30});
  const std::string path = ::testing::TempDir() + "/raster_test.png";
  ASSERT_TRUE(WritePng(path, image).ok());
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(bytes.size(), 40u);
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(bytes.substr(12, 4), "IHDR");
  EXPECT_EQ(bytes.substr(bytes.size() - 8, 4), "IEND");
  EXPECT_EQ(WritePng("/nonexistent-dir/x.png", image).code(), absl::StatusCode::kNotFound);
}

}  // namespace
}  // namespace negrasp::tools
