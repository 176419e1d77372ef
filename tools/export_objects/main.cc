// export_objects: writes procedural objects as part-coloured PLY meshes (and optionally their
// sampled, labelled point clouds), and draws a contact sheet PNG, to look at the generator.
//
//   export_objects --out_dir=/tmp/objects --seeds=3 --points=2048
//   export_objects --out_dir=/tmp/objects --seeds=0 --png=docs/images/objects.png
//
// Writes <out_dir>/<id>.ply (coloured mesh, labels as the face property "label", part names in
// header comments) for seeds 0..seeds-1 of every category (or --categories=mug,knife), and
// <id>_points.ply when --points > 0. The contact sheet shows one instance (--png_seed) per
// category in ontology order (--png_count instances each, from --png_instance), each cell
// scaled to fit and named, with a 5 cm scale bar.

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "common/geometry/mesh_io.h"
#include "common/image/png.h"
#include "common/objects/objects.h"
#include "common/ontology/ontology.h"
#include "tools/export_objects/raster.h"

ABSL_FLAG(std::string, out_dir, "objects_out", "directory for the PLY files");
ABSL_FLAG(std::string, categories, "all", "comma-separated category names, or 'all'");
ABSL_FLAG(int, seeds, 2, "instances per category (instance indices 0..seeds-1)");
ABSL_FLAG(uint64_t, dataset_seed, 0, "dataset seed passed to MakeInstance");
ABSL_FLAG(int, points, 0, "also write this many sampled points per object (0: none)");
ABSL_FLAG(std::string, png, "", "write a contact sheet PNG here (empty: none)");
ABSL_FLAG(int, png_instance, 0, "first instance index drawn on the contact sheet");
ABSL_FLAG(int, png_count, 1, "instances per category on the contact sheet");
ABSL_FLAG(int, png_points, 0,
          "draw this many sampled points per object on the sheet instead of the mesh (0: mesh)");
ABSL_FLAG(int, cell_px, 220, "contact sheet cell size in pixels");
ABSL_FLAG(int, columns, 7, "contact sheet columns");

namespace negrasp::tools {
namespace {

int Fail(const absl::Status& status) {
  std::fprintf(stderr, "export_objects: %s\n", status.ToString().c_str());
  return 1;
}

int Run() {
  std::vector<std::string> categories;
  if (absl::GetFlag(FLAGS_categories) == "all") {
    for (const auto& c : ontology::Categories()) categories.push_back(c.name);
  } else {
    categories = absl::StrSplit(absl::GetFlag(FLAGS_categories), ',', absl::SkipEmpty());
  }
  const std::string dir = absl::GetFlag(FLAGS_out_dir);
  const uint64_t dataset_seed = absl::GetFlag(FLAGS_dataset_seed);
  if (absl::GetFlag(FLAGS_seeds) > 0) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec)
      return Fail(absl::InternalError(absl::StrCat("cannot create ", dir, ": ", ec.message())));
  }
  for (const std::string& name : categories) {
    for (int i = 0; i < absl::GetFlag(FLAGS_seeds); ++i) {
      auto object = objects::MakeInstance(name, i, dataset_seed);
      if (!object.ok()) return Fail(object.status());
      geometry::ColoredMesh coloured;
      coloured.mesh = object->mesh;
      coloured.colors.resize(object->mesh.vertices.size());
      for (size_t f = 0; f < object->mesh.triangles.size(); ++f) {
        const Rgb c = PartColour(object->mesh.face_labels[f]);
        for (int k = 0; k < 3; ++k)
          coloured.colors[object->mesh.triangles[f][k]] << c[0], c[1], c[2];
      }
      const std::string path = absl::StrCat(dir, "/", object->id, ".ply");
      if (auto s = geometry::WriteColoredMeshPly(path, coloured); !s.ok()) return Fail(s);
      const geometry::Aabb box = geometry::BoundingBox(object->mesh);
      std::printf("%s  %zu faces  %zu shells  extent %.3f x %.3f x %.3f m%s\n", path.c_str(),
                  object->mesh.triangles.size(), object->component_first_face.size(),
                  box.extent().x(), box.extent().y(), box.extent().z(),
                  objects::IsTestInstance(name, i) ? "  [test]" : "");
      if (absl::GetFlag(FLAGS_points) > 0) {
        const geometry::PointCloud cloud =
            objects::SampleObjectPoints(*object, absl::GetFlag(FLAGS_points), /*seed=*/1);
        const std::string cloud_path = absl::StrCat(dir, "/", object->id, "_points.ply");
        if (auto s = geometry::WritePointCloudPly(cloud_path, cloud); !s.ok()) return Fail(s);
      }
    }
  }
  const std::string png = absl::GetFlag(FLAGS_png);
  if (!png.empty()) {
    const int cell = absl::GetFlag(FLAGS_cell_px), cols = absl::GetFlag(FLAGS_columns);
    const int count = std::max(1, absl::GetFlag(FLAGS_png_count));
    const int cells = static_cast<int>(categories.size()) * count;
    const int rows = (cells + cols - 1) / cols;
    Image sheet(cols * cell, rows * cell, {250, 250, 250});
    for (int k = 0; k < cells; ++k) {
      auto object = objects::MakeInstance(
          categories[k / count], absl::GetFlag(FLAGS_png_instance) + k % count, dataset_seed);
      if (!object.ok()) return Fail(object.status());
      // A band at the top of each cell holds the name, so tall objects never run under it.
      const int text_scale = std::max(1, cell / 110), band = 12 * text_scale;
      const int x0 = static_cast<int>(k % cols) * cell, y0 = static_cast<int>(k / cols) * cell;
      const Cell c{x0, y0 + band, cell, cell - band};
      std::vector<Rgb> colours;
      if (const int n = absl::GetFlag(FLAGS_png_points); n > 0) {
        const geometry::PointCloud cloud = objects::SampleObjectPoints(*object, n, /*seed=*/1);
        for (int label : cloud.labels) colours.push_back(PartColour(label));
        DrawPoints(cloud, colours, View{}, c, std::max(1, cell / 160), &sheet);
      } else {
        for (int label : object->mesh.face_labels) colours.push_back(PartColour(label));
        DrawMesh(object->mesh, colours, View{}, c, &sheet);
      }
      DrawText(count > 1 ? object->id : object->category_name, x0 + 8, y0 + 4, text_scale,
               {40, 40, 40}, &sheet);
    }
    if (auto s = image::WriteRgbPng(png, sheet.width, sheet.height, sheet.rgb); !s.ok()) {
      return Fail(s);
    }
    std::printf("%s  %d x %d px\n", png.c_str(), sheet.width, sheet.height);
  }
  return 0;
}

}  // namespace
}  // namespace negrasp::tools

int main(int argc, char** argv) {
  absl::ParseCommandLine(argc, argv);
  return negrasp::tools::Run();
}
