#include "tools/export_objects/raster.h"

#include <stb/stb_easy_font.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace negrasp::tools {

Image::Image(int w, int h, Rgb background) : width(w), height(h), rgb(3 * w * h) {
  for (int i = 0; i < w * h; ++i) std::copy(background.begin(), background.end(), &rgb[3 * i]);
}

void Image::Set(int x, int y, Rgb c) {
  if (x < 0 || y < 0 || x >= width || y >= height) return;
  std::copy(c.begin(), c.end(), &rgb[3 * (y * width + x)]);
}

Rgb Image::Get(int x, int y) const {
  const uint8_t* p = &rgb[3 * (std::clamp(y, 0, height - 1) * width + std::clamp(x, 0, width - 1))];
  return {p[0], p[1], p[2]};
}

namespace {

// A camera on the unit sphere at (azimuth, elevation) looking at the origin: c towards the camera,
// r screen right, u screen up, and the key light from its upper left, so faces turned to the
// viewer are bright.
struct Camera {
  Eigen::Vector3d c, r, u, light;
};

Camera CameraFor(const View& view) {
  Camera cam;
  cam.c = Eigen::Vector3d(std::cos(view.elevation_rad) * std::cos(view.azimuth_rad),
                          std::cos(view.elevation_rad) * std::sin(view.azimuth_rad),
                          std::sin(view.elevation_rad));
  cam.r = Eigen::Vector3d(-std::sin(view.azimuth_rad), std::cos(view.azimuth_rad), 0.0);
  cam.u = cam.c.cross(cam.r);
  cam.light = (cam.c + 0.6 * cam.u - 0.5 * cam.r).normalized();
  return cam;
}

// `points` in camera coordinates (x right, y up, z towards the camera), with the scale (pixels per
// metre) and centre that fit them into a width x height box with a margin.
struct Projection {
  std::vector<Eigen::Vector3d> screen;
  double scale = 1, cx = 0, cy = 0;
};

Projection Project(const std::vector<Eigen::Vector3f>& points, const Camera& cam, int width,
                   int height) {
  Projection out;
  out.screen.reserve(points.size());
  double xmin = 1e30, xmax = -1e30, ymin = 1e30, ymax = -1e30;
  for (const Eigen::Vector3f& point : points) {
    const Eigen::Vector3d p = point.cast<double>();
    out.screen.emplace_back(p.dot(cam.r), p.dot(cam.u), p.dot(cam.c));
    xmin = std::min(xmin, out.screen.back().x());
    xmax = std::max(xmax, out.screen.back().x());
    ymin = std::min(ymin, out.screen.back().y());
    ymax = std::max(ymax, out.screen.back().y());
  }
  out.scale =
      0.84 * std::min(width / std::max(xmax - xmin, 1e-6), height / std::max(ymax - ymin, 1e-6));
  out.cx = 0.5 * (xmin + xmax);
  out.cy = 0.5 * (ymin + ymax);
  return out;
}

}  // namespace

Rgb PartColour(int label) {
  static constexpr Rgb kPalette[] = {{86, 134, 196}, {232, 128, 48}, {84, 172, 92},
                                     {168, 92, 188}, {200, 70, 80},  {60, 170, 170}};
  constexpr int n = sizeof(kPalette) / sizeof(kPalette[0]);
  return kPalette[((label % n) + n) % n];
}

double DrawMesh(const geometry::TriangleMesh& mesh, const std::vector<Rgb>& face_colours,
                const View& view, const Cell& cell, Image* image) {
  constexpr int kSuper = 2;  // supersampling factor per axis
  const Camera cam = CameraFor(view);
  const int w = cell.width * kSuper, h = cell.height * kSuper;
  Projection projection = Project(mesh.vertices, cam, w, h);
  const double scale = projection.scale;
  std::vector<Eigen::Vector3d>& screen = projection.screen;
  for (auto& s : screen) {
    s.x() = 0.5 * w + scale * (s.x() - projection.cx);
    s.y() = 0.5 * h - scale * (s.y() - projection.cy);
  }

  std::vector<Rgb> colour(w * h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x)
      colour[y * w + x] = image->Get(cell.x0 + x / kSuper, cell.y0 + y / kSuper);
  }
  std::vector<double> depth(w * h, -std::numeric_limits<double>::infinity());
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    const Eigen::Vector3i& t = mesh.triangles[f];
    const Eigen::Vector3d n = geometry::FaceNormal(mesh, static_cast<int>(f)).cast<double>();
    if (n.dot(cam.c) <= 0.0) continue;  // back face of a closed shell
    const Eigen::Vector3d &a = screen[t[0]], &b = screen[t[1]], &d = screen[t[2]];
    const double area = (b.x() - a.x()) * (d.y() - a.y()) - (b.y() - a.y()) * (d.x() - a.x());
    if (std::abs(area) < 1e-12) continue;
    const double shade = 0.38 + 0.62 * std::max(0.0, n.dot(cam.light));
    const Rgb base = f < face_colours.size() ? face_colours[f] : Rgb{160, 160, 160};
    const Rgb lit = {static_cast<uint8_t>(std::min(255.0, base[0] * shade)),
                     static_cast<uint8_t>(std::min(255.0, base[1] * shade)),
                     static_cast<uint8_t>(std::min(255.0, base[2] * shade))};
    const int x0 = std::max(0, static_cast<int>(std::floor(std::min({a.x(), b.x(), d.x()}))));
    const int x1 = std::min(w - 1, static_cast<int>(std::ceil(std::max({a.x(), b.x(), d.x()}))));
    const int y0 = std::max(0, static_cast<int>(std::floor(std::min({a.y(), b.y(), d.y()}))));
    const int y1 = std::min(h - 1, static_cast<int>(std::ceil(std::max({a.y(), b.y(), d.y()}))));
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const double px = x + 0.5, py = y + 0.5;
        // Barycentric weights from edge functions (either winding on screen).
        const double w0 = ((b.x() - px) * (d.y() - py) - (b.y() - py) * (d.x() - px)) / area;
        const double w1 = ((d.x() - px) * (a.y() - py) - (d.y() - py) * (a.x() - px)) / area;
        const double w2 = 1.0 - w0 - w1;
        if (w0 < 0 || w1 < 0 || w2 < 0) continue;
        const double z = w0 * a.z() + w1 * b.z() + w2 * d.z();
        if (z <= depth[y * w + x]) continue;
        depth[y * w + x] = z;
        colour[y * w + x] = lit;
      }
    }
  }
  // Box-filter down to the cell.
  for (int y = 0; y < cell.height; ++y) {
    for (int x = 0; x < cell.width; ++x) {
      int sum[3] = {0, 0, 0};
      for (int sy = 0; sy < kSuper; ++sy) {
        for (int sx = 0; sx < kSuper; ++sx) {
          const Rgb& s = colour[(y * kSuper + sy) * w + x * kSuper + sx];
          for (int k = 0; k < 3; ++k) sum[k] += s[k];
        }
      }
      constexpr int n = kSuper * kSuper;
      image->Set(cell.x0 + x, cell.y0 + y,
                 {static_cast<uint8_t>(sum[0] / n), static_cast<uint8_t>(sum[1] / n),
                  static_cast<uint8_t>(sum[2] / n)});
    }
  }
  // 5 cm scale bar.
  const double px_per_m = scale / kSuper;
  const int bar = static_cast<int>(std::lround(0.05 * px_per_m));
  for (int x = 0; x < bar; ++x) {
    for (int y = 0; y < 3; ++y)
      image->Set(cell.x0 + 8 + x, cell.y0 + cell.height - 10 + y, {60, 60, 60});
  }
  for (int y = -3; y < 6; ++y) {
    image->Set(cell.x0 + 8, cell.y0 + cell.height - 10 + y, {60, 60, 60});
    image->Set(cell.x0 + 8 + bar - 1, cell.y0 + cell.height - 10 + y, {60, 60, 60});
  }
  DrawText("5 cm", cell.x0 + 12 + bar, cell.y0 + cell.height - 14, 1, {60, 60, 60}, image);
  return px_per_m;
}

double DrawPoints(const geometry::PointCloud& cloud, const std::vector<Rgb>& point_colours,
                  const View& view, const Cell& cell, int radius_px, Image* image) {
  const Camera cam = CameraFor(view);
  const Projection projection = Project(cloud.points, cam, cell.width, cell.height);
  const std::vector<Eigen::Vector3d>& screen = projection.screen;
  const double scale = projection.scale, cx = projection.cx, cy = projection.cy;
  std::vector<double> depth(cell.width * cell.height, -std::numeric_limits<double>::infinity());
  for (size_t i = 0; i < screen.size(); ++i) {
    const double nc = cloud.has_normals() ? cloud.normals[i].cast<double>().dot(cam.c) : 1.0;
    if (nc <= 0.0) continue;
    const double shade =
        cloud.has_normals()
            ? 0.45 + 0.55 * std::max(0.0, cloud.normals[i].cast<double>().dot(cam.light))
            : 1.0;
    const Rgb base = i < point_colours.size() ? point_colours[i] : Rgb{160, 160, 160};
    const Rgb lit = {static_cast<uint8_t>(base[0] * shade), static_cast<uint8_t>(base[1] * shade),
                     static_cast<uint8_t>(base[2] * shade)};
    const int px = static_cast<int>(0.5 * cell.width + scale * (screen[i].x() - cx));
    const int py = static_cast<int>(0.5 * cell.height - scale * (screen[i].y() - cy));
    for (int dy = -radius_px; dy <= radius_px; ++dy) {
      for (int dx = -radius_px; dx <= radius_px; ++dx) {
        const int x = px + dx, y = py + dy;
        if (dx * dx + dy * dy > radius_px * radius_px || x < 0 || y < 0 || x >= cell.width ||
            y >= cell.height || screen[i].z() <= depth[y * cell.width + x]) {
          continue;
        }
        depth[y * cell.width + x] = screen[i].z();
        image->Set(cell.x0 + x, cell.y0 + y, lit);
      }
    }
  }
  return scale;
}

int DrawText(const std::string& text, int x, int y, int scale, Rgb colour, Image* image) {
  // stb_easy_font emits axis-aligned quads of 4 vertices, 16 bytes each (x, y, z, rgba).
  std::vector<char> text_copy(text.begin(), text.end());
  text_copy.push_back('\0');
  std::vector<float> quads(4 * 4 * (text.size() * 80 + 1));  // ~80 quads per glyph at most
  const int count = stb_easy_font_print(0, 0, text_copy.data(), nullptr, quads.data(),
                                        static_cast<int>(quads.size() * sizeof(float)));
  for (int q = 0; q < count; ++q) {
    const float* v = &quads[16 * q];  // vertex k at v[4 * k], v[4 * k + 1]
    const int x0 = static_cast<int>(v[0]), y0 = static_cast<int>(v[1]);
    const int x1 = static_cast<int>(v[8]), y1 = static_cast<int>(v[9]);
    for (int py = y0 * scale; py < y1 * scale; ++py) {
      for (int px = x0 * scale; px < x1 * scale; ++px) image->Set(x + px, y + py, colour);
    }
  }
  return scale * stb_easy_font_width(text_copy.data());
}

}  // namespace negrasp::tools
