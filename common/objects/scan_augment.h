#pragma once
// Scan-like point clouds of the procedural objects (issue 22, item 1): the ways a scanned mesh or
// a depth sensor's cloud differs from SampleObjectPoints' clean, area-uniform sample, each one
// named, seeded, reproducible and bounded (ScanAugmentBounds), with every output point keeping
// its part label.
//
//   ASSIGN_OR_RETURN(auto augs, ParseAugmentations("noise,holes,single_view"));
//   ASSIGN_OR_RETURN(ScanCloud scan, ScanLikeCloud(mug, 2048, augs, /*seed=*/3));
//   // scan.cloud.labels[i] indexes mug.part_names; scan.trace holds what was drawn.
//
// The augmentations, applied in this order whatever order they are named in:
//   stretch      anisotropic scaling of the mesh, per axis in [stretch_min, stretch_max]
//                (proportions beyond the generators' ranges); the cloud stays centred.
//   density      spatially varying density: an area-uniform oversample thinned with an
//                acceptance in [density_min_ratio, 1] from a smooth random field.
//   holes        1..holes_max balls of radius [hole_min_m, hole_max_m] around surface points,
//                their points removed.
//   single_view  what a depth sensor at one viewpoint sees: points facing the camera whose
//   few_view     segment to it does not meet the mesh (self-occlusion by ray cast against the
//                mesh, MeshCollider); few_view is the union of 2..few_views_max viewpoints.
//   deform       a smooth low-frequency displacement field (a sum of sine waves, wavelength at
//                least the object's size), |displacement| <= deform_max_fraction x largest side;
//                normals follow the field's Jacobian. Visibility was decided before it, on the
//                undeformed mesh: a bounded, near-identity warp.
//   noise        each point moves along its normal by at most an amplitude drawn per cloud in
//                [noise_min_m, noise_max_m] (scanner scale, 0.5-2 mm).
// Filters (density, holes, views) draw more points until num_points survive, so the output has
// exactly num_points points (FailedPrecondition if a view sees too little of the object).
//
// Determinism: every draw comes from common/random streams of (seed, augmentation), so the same
// (instance, num_points, augmentations, seed, bounds) gives the same cloud on any toolchain, and
// adding an augmentation leaves the others' draws unchanged (with only noise or deform, point i
// is clean point i moved).
//
// Library: negrasp_scan_augment (links FCL through negrasp_mesh_collision).
// Thread safety: pure functions.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/types/span.h"
#include "common/geometry/mesh_collision.h"
#include "common/geometry/triangle_mesh.h"
#include "common/objects/objects.h"

namespace negrasp::objects {

enum class ScanAugmentation { kStretch, kDensity, kHoles, kSingleView, kFewView, kDeform, kNoise };

// "stretch", "density", "holes", "single_view", "few_view", "deform", "noise".
std::string_view AugmentationName(ScanAugmentation augmentation);
// Every augmentation, in application order.
const std::vector<ScanAugmentation>& AllAugmentations();
// A comma-separated list of names ("" or "clean": none). InvalidArgument naming an unknown or
// repeated name, or single_view with few_view.
absl::StatusOr<std::vector<ScanAugmentation>> ParseAugmentations(std::string_view names);
// "clean" for none, else the names in application order joined by '+'.
std::string AugmentationLabel(absl::Span<const ScanAugmentation> augmentations);

// The bounds of every draw (one place for them).
struct ScanAugmentBounds {
  float stretch_min = 0.7f;  // per-axis scale factor, drawn log-uniformly
  float stretch_max = 1.4f;
  float density_min_ratio = 0.15f;      // sparsest / densest local density
  float density_wavelength_min = 0.3f;  // field wavelength / largest side
  float density_wavelength_max = 1.0f;
  int holes_max = 4;  // 1..holes_max holes
  float hole_min_m = 0.004f;
  float hole_max_m = 0.012f;
  float view_distance_min_m = 0.4f;  // camera to object centre (a tabletop depth sensor)
  float view_distance_max_m = 1.0f;
  int few_views_max = 3;               // few_view: 2..few_views_max viewpoints
  float deform_max_fraction = 0.04f;   // |displacement| / largest side of the object
  float deform_wavelength_min = 1.0f;  // wavelength / largest side (low frequency)
  float deform_wavelength_max = 2.0f;
  float noise_min_m = 0.0005f;  // per-cloud amplitude
  float noise_max_m = 0.002f;
};

// The density field: acceptance in [min_ratio, 1].
struct DensityField {
  float min_ratio = 1.f;
  Eigen::Vector3f wave[2] = {Eigen::Vector3f::Zero(), Eigen::Vector3f::Zero()};  // rad/m
  float phase[2] = {0.f, 0.f};
  float Acceptance(const Eigen::Vector3f& p) const;
};

struct Hole {
  Eigen::Vector3f centre_m = Eigen::Vector3f::Zero();
  float radius_m = 0.f;
};

// A smooth displacement field: sum_k amplitude[k] * sin(wave[k] . p + phase[k]).
struct DeformField {
  std::vector<Eigen::Vector3f> amplitude_m, wave;  // wave in rad/m
  std::vector<float> phase;
  float bound_m = 0.f;  // sum of |amplitude_m|: no displacement exceeds it
  Eigen::Vector3f Displacement(const Eigen::Vector3f& p) const;
  Eigen::Matrix3f Jacobian(const Eigen::Vector3f& p) const;
};

// What was drawn, for tests and reports (frames: the stretched object, before deformation).
struct ScanTrace {
  Eigen::Vector3f stretch = Eigen::Vector3f::Ones();
  DensityField density;  // min_ratio 1: off
  std::vector<Hole> holes;
  std::vector<Eigen::Vector3f> viewpoints_m;
  DeformField deform;
  float noise_amplitude_m = 0.f;
  int sampled_points = 0;  // size of the oversample the filters kept num_points of
};

struct ScanCloud {
  geometry::PointCloud cloud;  // num_points points, normals, labels, part_names
  ScanTrace trace;
};

// InvalidArgument for num_points < 1 or bounds out of order; FailedPrecondition when the
// filters keep fewer than num_points of the largest oversample.
absl::StatusOr<ScanCloud> ScanLikeCloud(const ObjectInstance& instance, int num_points,
                                        absl::Span<const ScanAugmentation> augmentations,
                                        uint64_t seed, const ScanAugmentBounds& bounds = {});

// The points of `cloud` (with normals) a camera at any of `viewpoints_m` sees on `mesh`: facing
// it, and with the segment from the point (lifted kViewLiftM along its normal) to the camera
// meeting no triangle. Labels and normals follow the points.
inline constexpr float kViewLiftM = 0.0003f;
geometry::PointCloud VisibleFrom(const geometry::PointCloud& cloud,
                                 const geometry::MeshCollider& mesh,
                                 absl::Span<const Eigen::Vector3f> viewpoints_m);

}  // namespace negrasp::objects
