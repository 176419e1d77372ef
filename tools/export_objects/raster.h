#pragma once
// A tiny software rasteriser for looking at procedural objects: orthographic projection,
// z-buffer, flat shading per face colour, 2x supersampling, PNG output. It draws the contact
// sheet in docs/images/objects.png; it is a debugging aid, not a renderer for training data.
//
//   Image sheet(1540, 660, {255, 255, 255});
//   DrawMesh(mesh, colours, View{}, Cell{0, 0, 220, 220}, &sheet);
//   RETURN_IF_ERROR(WritePng("objects.png", sheet));

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "common/geometry/triangle_mesh.h"

namespace negrasp::tools {

using Rgb = std::array<uint8_t, 3>;

struct Image {
  Image(int w, int h, Rgb background);
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;  // row-major, 3 bytes per pixel
  void Set(int x, int y, Rgb c);
  Rgb Get(int x, int y) const;
};

// Camera direction (from the object towards the camera) by azimuth about +z from +x and
// elevation above the xy-plane; screen right is horizontal, screen up follows +z.
struct View {
  double azimuth_rad = -0.87;   // about -50 degrees: sees the +x (handle) and -y sides
  double elevation_rad = 0.42;  // about 24 degrees above
};

// Pixel rectangle of the image a mesh is drawn into.
struct Cell {
  int x0 = 0, y0 = 0, width = 0, height = 0;
};

// Draws `mesh` (one colour per face) fitted into `cell` with a margin, and a 5 cm scale bar in
// the cell's lower-left corner. Returns the scale used (pixels per metre).
double DrawMesh(const geometry::TriangleMesh& mesh, const std::vector<Rgb>& face_colours,
                const View& view, const Cell& cell, Image* image);

// Draws points as z-buffered dots of `radius_px`, fitted into `cell` like DrawMesh; only points
// whose normal faces the camera are drawn, shaded by that normal. Returns pixels per metre.
double DrawPoints(const geometry::PointCloud& cloud, const std::vector<Rgb>& point_colours,
                  const View& view, const Cell& cell, int radius_px, Image* image);

// 8-bit RGB PNG (zlib-compressed).
absl::Status WritePng(const std::string& path, const Image& image);

// Distinct colours for part labels 0, 1, 2, ... (wraps around).
Rgb PartColour(int label);

}  // namespace negrasp::tools
