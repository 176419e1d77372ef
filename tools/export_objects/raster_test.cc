#include "tools/export_objects/raster.h"

#include <gtest/gtest.h>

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

TEST(RasterTest, TextIsDrawnScaledFromItsTopLeftCorner) {
  Image image(120, 40, {255, 255, 255});
  const int width = DrawText("mug", 10, 5, /*scale=*/2, {0, 0, 0}, &image);
  EXPECT_GT(width, 20);
  EXPECT_LT(width, 60);
  int inked = 0, outside = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      if (image.Get(x, y) != Rgb{0, 0, 0}) continue;
      ++inked;
      if (x < 10 || x >= 10 + width || y < 5 || y >= 5 + 2 * 12) ++outside;
    }
  }
  EXPECT_GT(inked, 40);  // three glyphs at 2x
  EXPECT_EQ(outside, 0);
}

}  // namespace
}  // namespace negrasp::tools
