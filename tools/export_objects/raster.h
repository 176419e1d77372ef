#pragma once
// A tiny software rasteriser for looking at procedural objects: orthographic projection,
// z-buffer, flat shading per face colour, 2x supersampling, and labels in stb's bitmap font. It
// draws the contact sheet in docs/images/objects.png; it is a debugging aid, not a renderer for
// training data. PNG files are written by common/image (stb_image_write).
//
//   Image sheet(1540, 660, {255, 255, 255});
//   DrawMesh(mesh, colours, View{}, Cell{0, 0, 220, 220}, &sheet);
//   DrawText("mug", 8, 8, /*scale=*/2, {40, 40, 40}, &sheet);
//   RETURN_IF_ERROR(image::WriteRgbPng("objects.png", sheet.width, sheet.height, sheet.rgb));

#include <array>
#include <cstdint>
#include <string>
#include <vector>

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

// Draws `mesh` (one colour per face) fitted into `cell` with a margin, and a 5 cm scale bar
// labelled "5 cm" in the cell's lower-left corner. Returns the scale used (pixels per metre).
double DrawMesh(const geometry::TriangleMesh& mesh, const std::vector<Rgb>& face_colours,
                const View& view, const Cell& cell, Image* image);

// Draws points as z-buffered dots of `radius_px`, fitted into `cell` like DrawMesh; only points
// whose normal faces the camera are drawn, shaded by that normal. Returns pixels per metre.
double DrawPoints(const geometry::PointCloud& cloud, const std::vector<Rgb>& point_colours,
                  const View& view, const Cell& cell, int radius_px, Image* image);

// ASCII `text` in stb_easy_font's bitmap font, its top-left corner at (x, y) pixels, each font
// pixel drawn as a scale x scale square. Returns the text's width in pixels.
int DrawText(const std::string& text, int x, int y, int scale, Rgb colour, Image* image);

// Distinct colours for part labels 0, 1, 2, ... (wraps around).
Rgb PartColour(int label);

}  // namespace negrasp::tools
