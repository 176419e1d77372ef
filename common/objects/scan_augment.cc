#include "common/objects/scan_augment.h"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <utility>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "common/random/random.h"
#include "common/status/status_macros.h"

namespace negrasp::objects {
namespace {

constexpr float kTwoPi = 6.2831853f;
// The sight line is a capsule this thin (m): a ray for the mesh's purposes.
constexpr double kRayRadiusM = 1e-6;
// Deformation modes summed; more would raise the frequency content, not the bound.
constexpr int kDeformModes = 3;
// Oversampling rounds (each doubles the draw) before a view is declared too small.
constexpr int kSampleRounds = 6;

constexpr std::array<std::pair<ScanAugmentation, std::string_view>, 7> kNames = {{
    {ScanAugmentation::kStretch, "stretch"},
    {ScanAugmentation::kDensity, "density"},
    {ScanAugmentation::kHoles, "holes"},
    {ScanAugmentation::kSingleView, "single_view"},
    {ScanAugmentation::kFewView, "few_view"},
    {ScanAugmentation::kDeform, "deform"},
    {ScanAugmentation::kNoise, "noise"},
}};

// The stream of one augmentation: its draws do not depend on which others are on.
random::Rng Stream(uint64_t seed, std::string_view name) {
  return random::Rng(random::MixSeed(seed, random::HashName(name)));
}

Eigen::Vector3f RandomUnit(random::Rng& rng) {
  const float z = static_cast<float>(rng.Uniform(-1.0, 1.0));
  const float phi = static_cast<float>(rng.Uniform(0.0, kTwoPi));
  const float r = std::sqrt(std::max(0.f, 1.f - z * z));
  return {r * std::cos(phi), r * std::sin(phi), z};
}

// Standard normal truncated to [-limit, limit] (Box-Muller, redrawn outside).
float TruncatedGaussian(random::Rng& rng, float limit) {
  for (;;) {
    const double u1 = 1.0 - rng.Unit(), u2 = rng.Unit();
    const float g = static_cast<float>(std::sqrt(-2.0 * std::log(u1)) * std::cos(kTwoPi * u2));
    if (std::abs(g) <= limit) return g;
  }
}

bool SeenFrom(const Eigen::Vector3f& p, const Eigen::Vector3f& n,
              const geometry::MeshCollider& mesh, const Eigen::Vector3f& camera_m) {
  if (n.dot(camera_m - p) <= 0.f) return false;
  geometry::Capsule sight;
  sight.a = (p + kViewLiftM * n).cast<double>();
  sight.b = camera_m.cast<double>();
  sight.radius_m = kRayRadiusM;
  return mesh.Distance(sight) > 0.0;
}

bool SeenFromAny(const Eigen::Vector3f& p, const Eigen::Vector3f& n,
                 const geometry::MeshCollider& mesh, absl::Span<const Eigen::Vector3f> cams) {
  for (const Eigen::Vector3f& c : cams) {
    if (SeenFrom(p, n, mesh, c)) return true;
  }
  return false;
}

absl::Status CheckBounds(const ScanAugmentBounds& b) {
  auto ordered = [](float lo, float hi, bool positive) {
    return lo <= hi && (!positive || lo > 0);
  };
  if (!ordered(b.stretch_min, b.stretch_max, true))
    return absl::InvalidArgumentError("stretch_min/stretch_max: need 0 < min <= max");
  if (!(b.density_min_ratio > 0 && b.density_min_ratio <= 1))
    return absl::InvalidArgumentError("density_min_ratio: need (0, 1]");
  if (!ordered(b.density_wavelength_min, b.density_wavelength_max, true) ||
      !ordered(b.deform_wavelength_min, b.deform_wavelength_max, true))
    return absl::InvalidArgumentError("wavelengths: need 0 < min <= max");
  if (b.holes_max < 1 || !ordered(b.hole_min_m, b.hole_max_m, true))
    return absl::InvalidArgumentError("holes_max >= 1 and 0 < hole_min_m <= hole_max_m");
  if (!ordered(b.view_distance_min_m, b.view_distance_max_m, true) || b.few_views_max < 2)
    return absl::InvalidArgumentError("view distances 0 < min <= max and few_views_max >= 2");
  if (b.deform_max_fraction < 0 || !ordered(b.noise_min_m, b.noise_max_m, false) ||
      b.noise_min_m < 0)
    return absl::InvalidArgumentError("deform_max_fraction >= 0 and 0 <= noise_min_m <= max");
  return absl::OkStatus();
}

}  // namespace

std::string_view AugmentationName(ScanAugmentation augmentation) {
  for (const auto& [a, name] : kNames) {
    if (a == augmentation) return name;
  }
  return "unknown";
}

const std::vector<ScanAugmentation>& AllAugmentations() {
  static const auto* all = [] {
    auto* v = new std::vector<ScanAugmentation>;
    for (const auto& entry : kNames) v->push_back(entry.first);
    return v;
  }();
  return *all;
}

absl::StatusOr<std::vector<ScanAugmentation>> ParseAugmentations(std::string_view names) {
  std::vector<ScanAugmentation> out;
  if (names.empty() || names == "clean") return out;
  // This Abseil's string_view is its own type, not std::string_view.
  for (absl::string_view piece :
       absl::StrSplit(absl::string_view(names.data(), names.size()), ',')) {
    const std::string token(piece);
    bool found = false;
    for (const auto& [a, name] : kNames) {
      if (name != token) continue;
      if (std::find(out.begin(), out.end(), a) != out.end())
        return absl::InvalidArgumentError(absl::StrCat("augmentation '", token, "' named twice"));
      out.push_back(a);
      found = true;
    }
    if (!found) {
      std::vector<std::string> known;
      for (const auto& entry : kNames) known.emplace_back(entry.second);
      return absl::InvalidArgumentError(absl::StrCat("unknown augmentation '", token,
                                                     "' (known: ", absl::StrJoin(known, ","), ")"));
    }
  }
  auto has = [&](ScanAugmentation a) { return std::find(out.begin(), out.end(), a) != out.end(); };
  if (has(ScanAugmentation::kSingleView) && has(ScanAugmentation::kFewView))
    return absl::InvalidArgumentError("single_view and few_view exclude each other");
  std::sort(out.begin(), out.end());
  return out;
}

std::string AugmentationLabel(absl::Span<const ScanAugmentation> augmentations) {
  if (augmentations.empty()) return "clean";
  std::vector<ScanAugmentation> sorted(augmentations.begin(), augmentations.end());
  std::sort(sorted.begin(), sorted.end());
  std::vector<std::string> names;
  for (ScanAugmentation a : sorted) names.emplace_back(AugmentationName(a));
  return absl::StrJoin(names, "+");
}

float DensityField::Acceptance(const Eigen::Vector3f& p) const {
  // Two waves averaged: s in [0, 1], blobs rather than stripes.
  const float s =
      0.5f + 0.25f * (std::sin(wave[0].dot(p) + phase[0]) + std::sin(wave[1].dot(p) + phase[1]));
  return min_ratio + (1.f - min_ratio) * s;
}

Eigen::Vector3f DeformField::Displacement(const Eigen::Vector3f& p) const {
  Eigen::Vector3f d = Eigen::Vector3f::Zero();
  for (size_t k = 0; k < wave.size(); ++k)
    d += amplitude_m[k] * std::sin(wave[k].dot(p) + phase[k]);
  return d;
}

Eigen::Matrix3f DeformField::Jacobian(const Eigen::Vector3f& p) const {
  Eigen::Matrix3f j = Eigen::Matrix3f::Zero();
  for (size_t k = 0; k < wave.size(); ++k) {
    j += amplitude_m[k] * wave[k].transpose() * std::cos(wave[k].dot(p) + phase[k]);
  }
  return j;
}

geometry::PointCloud VisibleFrom(const geometry::PointCloud& cloud,
                                 const geometry::MeshCollider& mesh,
                                 absl::Span<const Eigen::Vector3f> viewpoints_m) {
  geometry::PointCloud out;
  out.part_names = cloud.part_names;
  for (size_t i = 0; i < cloud.points.size() && cloud.has_normals(); ++i) {
    if (!SeenFromAny(cloud.points[i], cloud.normals[i], mesh, viewpoints_m)) continue;
    out.points.push_back(cloud.points[i]);
    out.normals.push_back(cloud.normals[i]);
    if (cloud.has_labels()) out.labels.push_back(cloud.labels[i]);
  }
  return out;
}

absl::StatusOr<ScanCloud> ScanLikeCloud(const ObjectInstance& instance, int num_points,
                                        absl::Span<const ScanAugmentation> augmentations,
                                        uint64_t seed, const ScanAugmentBounds& bounds) {
  if (num_points < 1) return absl::InvalidArgumentError("num_points must be >= 1");
  RETURN_IF_ERROR(CheckBounds(bounds));
  auto has = [&](ScanAugmentation a) {
    return std::find(augmentations.begin(), augmentations.end(), a) != augmentations.end();
  };
  if (has(ScanAugmentation::kSingleView) && has(ScanAugmentation::kFewView))
    return absl::InvalidArgumentError("single_view and few_view exclude each other");
  ScanCloud result;
  ScanTrace& trace = result.trace;
  ObjectInstance object = instance;

  if (has(ScanAugmentation::kStretch)) {
    random::Rng rng = Stream(seed, "stretch");
    const double lo = std::log(bounds.stretch_min), hi = std::log(bounds.stretch_max);
    for (int a = 0; a < 3; ++a)
      trace.stretch[a] = static_cast<float>(std::exp(rng.Uniform(lo, hi)));
    geometry::Scale(&object.mesh, trace.stretch);  // about the origin: stays centred
  }
  const float size_m = geometry::BoundingBox(object.mesh).extent().maxCoeff();

  if (has(ScanAugmentation::kDensity)) {
    random::Rng rng = Stream(seed, "density");
    trace.density.min_ratio = bounds.density_min_ratio;
    for (int k = 0; k < 2; ++k) {
      const double wavelength_m =
          size_m * rng.Uniform(bounds.density_wavelength_min, bounds.density_wavelength_max);
      trace.density.wave[k] = RandomUnit(rng) * static_cast<float>(kTwoPi / wavelength_m);
      trace.density.phase[k] = static_cast<float>(rng.Uniform(0.0, kTwoPi));
    }
  }
  if (has(ScanAugmentation::kHoles)) {
    random::Rng rng = Stream(seed, "holes");
    const int count = rng.UniformInt(1, bounds.holes_max);
    const geometry::PointCloud centres = SampleObjectPoints(object, count, rng.Next());
    for (const Eigen::Vector3f& c : centres.points) {
      trace.holes.push_back(
          {c, static_cast<float>(rng.Uniform(bounds.hole_min_m, bounds.hole_max_m))});
    }
  }
  const bool view = has(ScanAugmentation::kSingleView) || has(ScanAugmentation::kFewView);
  std::unique_ptr<geometry::MeshCollider> collider;
  if (view) {
    random::Rng rng = Stream(seed, has(ScanAugmentation::kSingleView) ? "single_view" : "few_view");
    const int views =
        has(ScanAugmentation::kSingleView) ? 1 : rng.UniformInt(2, bounds.few_views_max);
    for (int v = 0; v < views; ++v) {
      const Eigen::Vector3f direction = RandomUnit(rng);
      trace.viewpoints_m.push_back(
          direction *
          static_cast<float>(rng.Uniform(bounds.view_distance_min_m, bounds.view_distance_max_m)));
    }
    ASSIGN_OR_RETURN(collider, geometry::MeshCollider::Create(object.mesh));
  }

  // Expected share of an oversample the filters keep, so the first draw usually suffices.
  double keep = 1.0;
  if (has(ScanAugmentation::kDensity)) keep *= 0.5 * (1.0 + bounds.density_min_ratio);
  if (has(ScanAugmentation::kHoles)) keep *= 0.8;
  if (view) keep *= has(ScanAugmentation::kSingleView) ? 0.35 : 0.55;
  const bool filtered = keep < 1.0;
  int draw = filtered ? static_cast<int>(std::ceil(num_points / keep * 1.1)) + 16 : num_points;
  const uint64_t sample_seed = random::MixSeed(seed, random::HashName("sample"));
  const uint64_t thin_seed = random::MixSeed(seed, random::HashName("density_thinning"));
  geometry::PointCloud& out = result.cloud;
  for (int round = 0; round < kSampleRounds; ++round, draw *= 2) {
    const geometry::PointCloud sample = SampleObjectPoints(object, draw, sample_seed);
    out = geometry::PointCloud();
    out.part_names = object.part_names;
    trace.sampled_points = static_cast<int>(sample.size());
    for (size_t i = 0; i < sample.size() && static_cast<int>(out.size()) < num_points; ++i) {
      const Eigen::Vector3f& p = sample.points[i];
      if (has(ScanAugmentation::kDensity)) {
        random::Rng u(random::MixSeed(thin_seed, i));
        if (u.Unit() >= trace.density.Acceptance(p)) continue;
      }
      bool in_hole = false;
      for (const Hole& h : trace.holes) in_hole = in_hole || (p - h.centre_m).norm() < h.radius_m;
      if (in_hole) continue;
      if (view && !SeenFromAny(p, sample.normals[i], *collider, trace.viewpoints_m)) continue;
      out.points.push_back(p);
      out.normals.push_back(sample.normals[i]);
      out.labels.push_back(sample.labels[i]);
    }
    if (static_cast<int>(out.size()) >= num_points || !filtered) break;
  }
  if (static_cast<int>(out.size()) < num_points) {
    return absl::FailedPreconditionError(absl::StrCat(
        instance.id, ": ", AugmentationLabel(augmentations), " kept ", out.size(), " of ",
        trace.sampled_points, " sampled points, fewer than the ", num_points, " asked for"));
  }

  if (has(ScanAugmentation::kDeform)) {
    random::Rng rng = Stream(seed, "deform");
    DeformField& field = trace.deform;
    field.bound_m = static_cast<float>(size_m * bounds.deform_max_fraction * rng.Uniform(0.5, 1.0));
    std::vector<float> weights;
    float total = 0.f;
    for (int k = 0; k < kDeformModes; ++k) {
      const double wavelength_m =
          size_m * rng.Uniform(bounds.deform_wavelength_min, bounds.deform_wavelength_max);
      field.wave.push_back(RandomUnit(rng) * static_cast<float>(kTwoPi / wavelength_m));
      field.phase.push_back(static_cast<float>(rng.Uniform(0.0, kTwoPi)));
      field.amplitude_m.push_back(RandomUnit(rng));
      weights.push_back(static_cast<float>(rng.Uniform(0.5, 1.0)));
      total += weights.back();
    }
    // |d| <= sum_k |a_k| = bound_m.
    for (int k = 0; k < kDeformModes; ++k)
      field.amplitude_m[k] *= field.bound_m * weights[k] / total;
    for (size_t i = 0; i < out.size(); ++i) {
      const Eigen::Vector3f p = out.points[i];
      // Normals of a mapped surface transform by the inverse transpose of the map's Jacobian.
      const Eigen::Matrix3f map = Eigen::Matrix3f::Identity() + field.Jacobian(p);
      out.points[i] = p + field.Displacement(p);
      out.normals[i] = (map.inverse().transpose() * out.normals[i]).normalized();
    }
  }
  if (has(ScanAugmentation::kNoise)) {
    random::Rng rng = Stream(seed, "noise");
    trace.noise_amplitude_m =
        static_cast<float>(rng.Uniform(bounds.noise_min_m, bounds.noise_max_m));
    // A Gaussian of sigma amplitude/2, cut at the amplitude: a scanner's range noise, bounded.
    for (size_t i = 0; i < out.size(); ++i) {
      out.points[i] +=
          0.5f * trace.noise_amplitude_m * TruncatedGaussian(rng, 2.f) * out.normals[i];
    }
  }
  return result;
}

}  // namespace negrasp::objects
