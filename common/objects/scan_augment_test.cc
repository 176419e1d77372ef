#include "common/objects/scan_augment.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "common/geometry/point_kdtree.h"
#include "common/geometry/primitives.h"

namespace negrasp::objects {
namespace {

using ::testing::HasSubstr;

constexpr int kPoints = 1024;

ObjectInstance Object(const std::string& category, int index = 0) {
  absl::StatusOr<ObjectInstance> o = MakeInstance(category, index);
  EXPECT_TRUE(o.ok()) << o.status();
  return *o;
}

ScanCloud Scan(const ObjectInstance& o, const std::string& names, uint64_t seed) {
  absl::StatusOr<std::vector<ScanAugmentation>> augs = ParseAugmentations(names);
  EXPECT_TRUE(augs.ok()) << augs.status();
  absl::StatusOr<ScanCloud> scan = ScanLikeCloud(o, kPoints, *augs, seed);
  EXPECT_TRUE(scan.ok()) << names << ": " << scan.status();
  return *scan;
}

void ExpectWellFormed(const ObjectInstance& o, const geometry::PointCloud& c) {
  ASSERT_EQ(c.points.size(), static_cast<size_t>(kPoints));
  ASSERT_EQ(c.normals.size(), c.points.size());
  ASSERT_EQ(c.labels.size(), c.points.size());
  EXPECT_EQ(c.part_names, o.part_names);
  for (size_t i = 0; i < c.size(); ++i) {
    EXPECT_GE(c.labels[i], 0);
    EXPECT_LT(c.labels[i], static_cast<int>(o.part_names.size()));
    EXPECT_NEAR(c.normals[i].norm(), 1.f, 1e-4f);
  }
}

// Share of points whose label is that of the nearest point of a dense clean sample of `o`.
double LabelAgreement(const ObjectInstance& o, const geometry::PointCloud& c) {
  const geometry::PointCloud dense = SampleObjectPoints(o, 20000, 99);
  const geometry::PointKdTree tree(dense.points);
  int agree = 0;
  for (size_t i = 0; i < c.size(); ++i) {
    float d = 0;
    agree += dense.labels[tree.Nearest(c.points[i], &d)] == c.labels[i];
  }
  return static_cast<double>(agree) / c.size();
}

TEST(ScanAugmentTest, NamesParseAndRoundTrip) {
  for (ScanAugmentation a : AllAugmentations()) {
    auto parsed = ParseAugmentations(AugmentationName(a));
    ASSERT_TRUE(parsed.ok()) << parsed.status();
    EXPECT_EQ(*parsed, std::vector<ScanAugmentation>{a});
  }
  auto two = ParseAugmentations("noise,stretch");
  ASSERT_TRUE(two.ok());
  EXPECT_EQ(AugmentationLabel(*two), "stretch+noise");  // application order
  EXPECT_TRUE(ParseAugmentations("clean")->empty());
  EXPECT_TRUE(ParseAugmentations("")->empty());
  EXPECT_EQ(AugmentationLabel({}), "clean");
  auto unknown = ParseAugmentations("noise,blur");
  EXPECT_EQ(unknown.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(unknown.status().message(), HasSubstr("'blur'"));
  EXPECT_EQ(ParseAugmentations("noise,noise").status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(ParseAugmentations("single_view,few_view").status().code(),
            absl::StatusCode::kInvalidArgument);
}

TEST(ScanAugmentTest, RefusesBadArguments) {
  const ObjectInstance mug = Object("mug");
  EXPECT_EQ(ScanLikeCloud(mug, 0, {}, 1).status().code(), absl::StatusCode::kInvalidArgument);
  ScanAugmentBounds bad;
  bad.noise_min_m = 0.003f;  // above noise_max_m
  EXPECT_EQ(ScanLikeCloud(mug, 64, {ScanAugmentation::kNoise}, 1, bad).status().code(),
            absl::StatusCode::kInvalidArgument);
}

TEST(ScanAugmentTest, DeterministicForASeedAndWellFormed) {
  const ObjectInstance mug = Object("mug", 3);
  std::vector<std::string> cases;
  for (ScanAugmentation a : AllAugmentations()) cases.emplace_back(AugmentationName(a));
  cases.push_back("stretch,density,holes,single_view,deform,noise");
  for (const std::string& names : cases) {
    SCOPED_TRACE(names);
    const ScanCloud a = Scan(mug, names, 5), b = Scan(mug, names, 5), c = Scan(mug, names, 6);
    ExpectWellFormed(mug, a.cloud);
    EXPECT_EQ(a.cloud.points, b.cloud.points);
    EXPECT_EQ(a.cloud.normals, b.cloud.normals);
    EXPECT_EQ(a.cloud.labels, b.cloud.labels);
    EXPECT_NE(a.cloud.points, c.cloud.points);
    // Labels follow the points: a point keeps the label of the surface it came from.
    if (names.find("stretch") == std::string::npos) {
      EXPECT_GE(LabelAgreement(mug, a.cloud), 0.97);
    }
  }
}

TEST(ScanAugmentTest, NoiseMovesAlongNormalsWithinItsAmplitude) {
  const ObjectInstance knife = Object("knife", 1);
  for (uint64_t seed = 0; seed < 6; ++seed) {
    const ScanCloud clean = Scan(knife, "clean", seed), noisy = Scan(knife, "noise", seed);
    const float amp = noisy.trace.noise_amplitude_m;
    EXPECT_GE(amp, 0.0005f);
    EXPECT_LE(amp, 0.002f);
    EXPECT_EQ(noisy.cloud.labels, clean.cloud.labels);
    float largest = 0;
    for (size_t i = 0; i < clean.cloud.size(); ++i) {
      const Eigen::Vector3f d = noisy.cloud.points[i] - clean.cloud.points[i];
      EXPECT_LE(d.norm(), amp * 1.0001f);
      EXPECT_LE(d.cross(clean.cloud.normals[i]).norm(), 1e-6f);  // along the normal
      largest = std::max(largest, d.norm());
    }
    EXPECT_GT(largest, 0.5f * amp);
  }
}

TEST(ScanAugmentTest, DeformIsSmoothAndBounded) {
  const ObjectInstance drill = Object("power_drill", 2);
  const float size_m = geometry::BoundingBox(drill.mesh).extent().maxCoeff();
  for (uint64_t seed = 0; seed < 4; ++seed) {
    const ScanCloud clean = Scan(drill, "clean", seed), warped = Scan(drill, "deform", seed);
    const DeformField& f = warped.trace.deform;
    EXPECT_GT(f.bound_m, 0.f);
    EXPECT_LE(f.bound_m, 0.04f * size_m * 1.0001f);
    EXPECT_EQ(warped.cloud.labels, clean.cloud.labels);
    float largest = 0;
    for (size_t i = 0; i < clean.cloud.size(); ++i) {
      const float d = (warped.cloud.points[i] - clean.cloud.points[i]).norm();
      EXPECT_LE(d, f.bound_m * 1.0001f);
      largest = std::max(largest, d);
    }
    EXPECT_GT(largest, 0.2f * f.bound_m);
    // Low frequency: the displacement changes by at most bound * 2 pi / (size) per metre.
    const Eigen::Vector3f p = clean.cloud.points[0], q = p + Eigen::Vector3f(0.01f, 0, 0);
    EXPECT_LE((f.Displacement(p) - f.Displacement(q)).norm(),
              f.bound_m * 6.2832f / size_m * 0.01f * 1.001f);
  }
}

TEST(ScanAugmentTest, StretchStaysInItsRange) {
  const ObjectInstance bottle = Object("bottle", 4);
  const Eigen::Vector3f extent = geometry::BoundingBox(bottle.mesh).extent();
  bool beyond = false;
  for (uint64_t seed = 0; seed < 8; ++seed) {
    const ScanCloud s = Scan(bottle, "stretch", seed);
    for (int a = 0; a < 3; ++a) {
      EXPECT_GE(s.trace.stretch[a], 0.7f);
      EXPECT_LE(s.trace.stretch[a], 1.4f);
      beyond = beyond || std::abs(s.trace.stretch[a] - 1.f) > 0.15f;
    }
    const Eigen::Vector3f got = geometry::BoundingBox(s.cloud).extent();
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(got[a], extent[a] * s.trace.stretch[a], 0.05 * got[a]);
    ObjectInstance stretched = bottle;
    geometry::Scale(&stretched.mesh, s.trace.stretch);
    EXPECT_GE(LabelAgreement(stretched, s.cloud), 0.97);
  }
  EXPECT_TRUE(beyond);
}

TEST(ScanAugmentTest, HolesAreEmptyAndBounded) {
  const ObjectInstance pan = Object("frying_pan", 0);
  for (uint64_t seed = 0; seed < 6; ++seed) {
    const ScanCloud s = Scan(pan, "holes", seed);
    ASSERT_GE(s.trace.holes.size(), 1u);
    ASSERT_LE(s.trace.holes.size(), 4u);
    for (const Hole& h : s.trace.holes) {
      EXPECT_GE(h.radius_m, 0.004f);
      EXPECT_LE(h.radius_m, 0.012f);
      for (const Eigen::Vector3f& p : s.cloud.points)
        EXPECT_GE((p - h.centre_m).norm(), h.radius_m);
    }
  }
}

TEST(ScanAugmentTest, DensityFollowsItsField) {
  const ObjectInstance kettle = Object("kettle", 0);
  for (uint64_t seed = 0; seed < 4; ++seed) {
    const ScanCloud clean = Scan(kettle, "clean", seed), thin = Scan(kettle, "density", seed);
    const DensityField& f = thin.trace.density;
    EXPECT_FLOAT_EQ(f.min_ratio, 0.15f);
    double at_clean = 0, at_thin = 0;
    for (size_t i = 0; i < clean.cloud.size(); ++i) {
      const float a = f.Acceptance(clean.cloud.points[i]);
      EXPECT_GE(a, 0.15f - 1e-5f);
      EXPECT_LE(a, 1.f + 1e-5f);
      at_clean += a;
      at_thin += f.Acceptance(thin.cloud.points[i]);
    }
    // Thinned points crowd where the field accepts more (about +0.08 for these bounds).
    EXPECT_GT(at_thin / kPoints, at_clean / kPoints + 0.03);
  }
}

TEST(ScanAugmentTest, BoxSeenFromAboveKeepsOnlyItsTop) {
  const geometry::TriangleMesh box = geometry::MakeBox({0.03f, 0.02f, 0.01f});
  auto collider = geometry::MeshCollider::Create(box);
  ASSERT_TRUE(collider.ok());
  const geometry::PointCloud all = geometry::SampleSurface(box, 3000, 1);
  const Eigen::Vector3f camera(0.f, 0.f, 0.6f);
  const geometry::PointCloud seen = VisibleFrom(all, **collider, {&camera, 1});
  int top = 0;
  for (const Eigen::Vector3f& n : all.normals) top += n.z() > 0.5f;
  EXPECT_EQ(seen.size(), static_cast<size_t>(top));
  for (const Eigen::Vector3f& n : seen.normals) EXPECT_GT(n.z(), 0.5f);
}

TEST(ScanAugmentTest, OccludedPointsAreDropped) {
  // A small box hovering over a large one: seen from above, the large box's top under the small
  // one faces the camera but is hidden. A normal-only test would keep it.
  geometry::TriangleMesh base = geometry::MakeBox({0.05f, 0.05f, 0.01f});
  geometry::SetAllFaceLabels(&base, 0, "base");
  geometry::TriangleMesh lid = geometry::MakeBox({0.02f, 0.02f, 0.01f});
  geometry::Translate(&lid, {0.f, 0.f, 0.05f});
  geometry::SetAllFaceLabels(&lid, 1, "lid");
  const geometry::TriangleMesh both = geometry::MergeMeshes({base, lid});
  auto collider = geometry::MeshCollider::Create(both);
  ASSERT_TRUE(collider.ok());
  const geometry::PointCloud all = geometry::SampleSurface(both, 20000, 2);
  const Eigen::Vector3f camera(0.f, 0.f, 0.8f);
  const geometry::PointCloud seen = VisibleFrom(all, **collider, {&camera, 1});
  int hidden_kept = 0, open_kept = 0, open = 0, lid_top = 0;
  for (size_t i = 0; i < seen.size(); ++i) {
    const Eigen::Vector3f& p = seen.points[i];
    if (seen.labels[i] == 1) lid_top += seen.normals[i].z() > 0.5f;
    if (seen.labels[i] != 0) continue;
    EXPECT_GT(seen.normals[i].z(), 0.5f);  // the base's sides face away from the camera
    hidden_kept += std::abs(p.x()) < 0.015f && std::abs(p.y()) < 0.015f;
  }
  for (size_t i = 0; i < all.size(); ++i) {
    const Eigen::Vector3f& p = all.points[i];
    if (all.labels[i] != 0 || all.normals[i].z() < 0.5f) continue;  // the base's top only
    if (std::abs(p.x()) > 0.03f || std::abs(p.y()) > 0.03f) ++open;
  }
  for (size_t i = 0; i < seen.size(); ++i) {
    const Eigen::Vector3f& p = seen.points[i];
    if (seen.labels[i] == 0 && (std::abs(p.x()) > 0.03f || std::abs(p.y()) > 0.03f)) ++open_kept;
  }
  EXPECT_EQ(hidden_kept, 0);
  EXPECT_GT(open, 100);
  EXPECT_EQ(open_kept, open);
  EXPECT_GT(lid_top, 100);
}

TEST(ScanAugmentTest, ViewsKeepOnlyPointsFacingACamera) {
  for (const char* category : {"mug", "scissors", "teapot"}) {
    const ObjectInstance o = Object(category, 1);
    for (const char* names : {"single_view", "few_view"}) {
      SCOPED_TRACE(std::string(category) + " " + names);
      const ScanCloud s = Scan(o, names, 7);
      ExpectWellFormed(o, s.cloud);
      const size_t views = s.trace.viewpoints_m.size();
      if (std::string(names) == "single_view") {
        EXPECT_EQ(views, 1u);
      } else {
        EXPECT_GE(views, 2u);
        EXPECT_LE(views, 3u);
      }
      for (const Eigen::Vector3f& c : s.trace.viewpoints_m) {
        EXPECT_GE(c.norm(), 0.4f - 1e-5f);
        EXPECT_LE(c.norm(), 1.0f + 1e-5f);
      }
      for (size_t i = 0; i < s.cloud.size(); ++i) {
        bool facing = false;
        for (const Eigen::Vector3f& c : s.trace.viewpoints_m) {
          facing = facing || s.cloud.normals[i].dot(c - s.cloud.points[i]) > 0.f;
        }
        EXPECT_TRUE(facing) << i;
      }
      // Self-occlusion: one camera sees well under the whole surface (about half of it).
      if (views == 1) {
        auto collider = geometry::MeshCollider::Create(o.mesh);
        ASSERT_TRUE(collider.ok());
        const geometry::PointCloud all = SampleObjectPoints(o, 2000, 3);
        const size_t seen = VisibleFrom(all, **collider, s.trace.viewpoints_m).size();
        EXPECT_GT(seen, 0.2 * all.size());
        EXPECT_LT(seen, 0.6 * all.size());
      }
    }
  }
}

TEST(ScanAugmentTest, ThinAndManyShelledObjectsTakeEveryAugmentation) {
  for (const char* category : {"eyeglasses", "headphones", "pen", "wine_glass", "hammer"}) {
    const ObjectInstance o = Object(category, 0);
    const ScanCloud s = Scan(o, "stretch,density,holes,single_view,deform,noise", 11);
    ExpectWellFormed(o, s.cloud);
  }
}

}  // namespace
}  // namespace negrasp::objects
