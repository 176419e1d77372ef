// negrasp-render-grasps: a debugging aid that renders grasps of a dataset to a PNG (three
// orthographic views per grasp: object points coloured by part, hand surface points in red,
// links in contact in yellow), so synthesized grasps can be inspected without a 3-D viewer.
//
//   negrasp-render-grasps --dataset=DIR --out=OUT.png [--first=0] [--count=4]

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "absl/flags/usage.h"
#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "common/dataset/dataset.h"
#include "common/hand/shadow_hand.h"
#include "common/image/png.h"

ABSL_FLAG(std::string, dataset, "", "Dataset directory (common/dataset format)");
ABSL_FLAG(std::string, out, "", "PNG file to write");
ABSL_FLAG(int, first, 0, "Index of the first grasp to render");
ABSL_FLAG(int, count, 4, "Grasps to render, one row of three views each");

namespace {

// One row is kCell pixels high; more rows than this make an image no viewer shows whole.
constexpr int kMaxCount = 64;

// OK, or INVALID_ARGUMENT naming the flag at fault (--first is checked against the dataset later).
absl::Status CheckFlags(const std::vector<char*>& positional) {
  if (positional.size() > 1) {
    return absl::InvalidArgumentError(
        absl::StrCat("unexpected argument '", positional[1],
                     "': pass the dataset and the image as --dataset=DIR --out=OUT.png"));
  }
  if (absl::GetFlag(FLAGS_dataset).empty()) {
    return absl::InvalidArgumentError("--dataset is required (a dataset directory)");
  }
  if (absl::GetFlag(FLAGS_out).empty()) {
    return absl::InvalidArgumentError("--out is required (the PNG file to write)");
  }
  if (absl::GetFlag(FLAGS_first) < 0) {
    return absl::InvalidArgumentError(
        absl::StrCat("--first must be >= 0, got ", absl::GetFlag(FLAGS_first)));
  }
  const int count = absl::GetFlag(FLAGS_count);
  if (count < 1 || count > kMaxCount) {
    return absl::InvalidArgumentError(
        absl::StrCat("--count must be in [1, ", kMaxCount, "], got ", count));
  }
  return absl::OkStatus();
}

struct Image {
  int w, h;
  std::vector<uint8_t> rgb;
  std::vector<float> depth;
  Image(int w_, int h_) : w(w_), h(h_), rgb(w_ * h_ * 3, 255), depth(w_ * h_, 1e9f) {}
  void Splat(int x, int y, float z, std::array<uint8_t, 3> c, int r) {
    for (int dy = -r; dy <= r; ++dy) {
      for (int dx = -r; dx <= r; ++dx) {
        const int px = x + dx, py = y + dy;
        if (px < 0 || py < 0 || px >= w || py >= h) continue;
        const int i = py * w + px;
        if (z < depth[i]) {
          depth[i] = z;
          for (int k = 0; k < 3; ++k) rgb[3 * i + k] = c[k];
        }
      }
    }
  }
};

}  // namespace

int main(int argc, char** argv) {
  using namespace negrasp;
  absl::SetProgramUsageMessage(
      "renders grasps of a dataset to a PNG:\n"
      "  negrasp-render-grasps --dataset=DIR --out=OUT.png [--first=0] [--count=4]");
  const std::vector<char*> positional = absl::ParseCommandLine(argc, argv);
  if (absl::Status s = CheckFlags(positional); !s.ok()) {
    std::cerr << "negrasp-render-grasps: " << s << "\n";
    return 2;
  }
  absl::StatusOr<dataset::Dataset> ds = dataset::Dataset::Load(absl::GetFlag(FLAGS_dataset));
  if (!ds.ok()) {
    std::cerr << "negrasp-render-grasps: " << ds.status() << "\n";
    return 1;
  }
  const int first = absl::GetFlag(FLAGS_first);
  if (first >= static_cast<int>(ds->grasps.size())) {
    std::cerr << "negrasp-render-grasps: "
              << absl::InvalidArgumentError(absl::StrCat("--first must be below the dataset's ",
                                                         ds->grasps.size(), " grasps, got ", first))
              << "\n";
    return 2;
  }
  // Rows past the last grasp are not drawn, so the image holds only real grasps.
  const int count =
      std::min(absl::GetFlag(FLAGS_count), static_cast<int>(ds->grasps.size()) - first);
  constexpr int kCell = 260;
  Image img(3 * kCell, count * kCell);
  const hand::ShadowHandModel& model = hand::ShadowHandModel::Default();
  static const std::array<std::array<uint8_t, 3>, 5> kPart = {
      {{120, 120, 120}, {60, 110, 220}, {40, 170, 80}, {170, 90, 200}, {200, 150, 60}}};
  for (int row = 0; row < count; ++row) {
    const int gi = first + row;
    const dataset::GraspRecord& g = ds->grasps[gi];
    const dataset::ObjectRecord& o = ds->objects[ds->ObjectIndex(g.object_id)];
    double pose[dataset::kPoseDim];
    for (int k = 0; k < dataset::kPoseDim; ++k) pose[k] = g.pose[k];
    const std::vector<Eigen::Vector3d> hp = model.SurfacePointsEigen(pose);
    const std::vector<int>& links = model.surface_point_links();
    // Frame all points of this grasp.
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = -lo;
    for (const auto& p : o.points) {
      const Eigen::Vector3d v(p[0], p[1], p[2]);
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
    for (const auto& v : hp) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
    const Eigen::Vector3d c = 0.5 * (lo + hi);
    const double scale = 0.9 * kCell / std::max(1e-6, (hi - lo).maxCoeff());
    for (int view = 0; view < 3; ++view) {
      // Views: look along -z (x right, y up), along +y (x right, z up), along -x (y right, z up).
      auto project = [&](const Eigen::Vector3d& p, int* px, int* py, float* depth) {
        const Eigen::Vector3d q = p - c;
        double u, v, d;
        if (view == 0) {
          u = q.x();
          v = q.y();
          d = -q.z();
        } else if (view == 1) {
          u = q.x();
          v = q.z();
          d = q.y();
        } else {
          u = q.y();
          v = q.z();
          d = -q.x();
        }
        *px = view * kCell + kCell / 2 + static_cast<int>(u * scale);
        *py = row * kCell + kCell / 2 - static_cast<int>(v * scale);
        *depth = static_cast<float>(d);
      };
      for (size_t i = 0; i < o.points.size(); ++i) {
        int px, py;
        float d;
        project({o.points[i][0], o.points[i][1], o.points[i][2]}, &px, &py, &d);
        img.Splat(px, py, d, kPart[o.labels[i] % kPart.size()], 2);
      }
      for (size_t i = 0; i < hp.size(); ++i) {
        int px, py;
        float d;
        project(hp[i], &px, &py, &d);
        const bool touching = g.link_contact_part[links[i]] >= 0;
        img.Splat(
            px, py, d,
            touching ? std::array<uint8_t, 3>{230, 200, 0} : std::array<uint8_t, 3>{220, 40, 40},
            1);
      }
    }
    std::printf("row %d: grasp %d object %s target %s touched", row, gi, o.id.c_str(),
                g.target_part >= 0 ? o.part_names[g.target_part].c_str() : "-");
    for (int p : g.touched_parts) std::printf(" %s", o.part_names[p].c_str());
    std::printf(" pen %.1f mm\n", g.penetration_m * 1000);
  }
  if (absl::Status s = image::WriteRgbPng(absl::GetFlag(FLAGS_out), img.w, img.h, img.rgb);
      !s.ok()) {
    std::cerr << "negrasp-render-grasps: " << s << "\n";
    return 1;
  }
  return 0;
}
