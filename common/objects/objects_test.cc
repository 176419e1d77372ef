#include "common/objects/objects.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <unordered_map>

#include "common/geometry/triangle_mesh.h"
#include "common/ontology/ontology.h"

namespace negrasp::objects {
namespace {

using ::testing::HasSubstr;

// Faces [first, last) of `mesh` as a mesh of their own.
geometry::TriangleMesh SubMesh(const geometry::TriangleMesh& mesh, int first, int last) {
  geometry::TriangleMesh out;
  std::unordered_map<int, int> remap;
  for (int f = first; f < last; ++f) {
    Eigen::Vector3i t;
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.triangles[f][k];
      auto it = remap.find(v);
      if (it == remap.end()) {
        it = remap.emplace(v, static_cast<int>(out.vertices.size())).first;
        out.vertices.push_back(mesh.vertices[v]);
      }
      t[k] = it->second;
    }
    out.triangles.push_back(t);
  }
  return out;
}

std::vector<geometry::TriangleMesh> Shells(const ObjectInstance& o) {
  std::vector<geometry::TriangleMesh> out;
  const auto& first = o.component_first_face;
  for (size_t c = 0; c < first.size(); ++c) {
    const int last =
        c + 1 < first.size() ? first[c + 1] : static_cast<int>(o.mesh.triangles.size());
    out.push_back(SubMesh(o.mesh, first[c], last));
  }
  return out;
}

std::vector<std::string> AllCategories() {
  std::vector<std::string> names;
  for (const auto& c : ontology::Categories()) names.push_back(c.name);
  return names;
}

ObjectInstance Make(const std::string& category, uint64_t seed) {
  auto o = MakeObject(category, seed);
  EXPECT_TRUE(o.ok()) << category << ": " << o.status();
  return o.ok() ? *std::move(o) : ObjectInstance{};
}

class CategoryTest : public ::testing::TestWithParam<std::string> {};

TEST_P(CategoryTest, BuildsWithOntologyLabelsForSeveralSeeds) {
  const ontology::CategorySpec* spec = ontology::FindCategory(GetParam());
  ASSERT_NE(spec, nullptr);
  for (uint64_t seed : {0u, 1u, 2u, 3u}) {
    const ObjectInstance o = Make(GetParam(), seed);
    ASSERT_FALSE(o.mesh.triangles.empty()) << GetParam();
    EXPECT_EQ(o.category, ontology::CategoryIndex(spec->name));
    EXPECT_EQ(o.category_name, spec->name);
    ASSERT_EQ(o.part_names.size(), spec->parts.size());
    for (size_t i = 0; i < spec->parts.size(); ++i) EXPECT_EQ(o.part_names[i], spec->parts[i].name);
    EXPECT_EQ(o.mesh.part_names, o.part_names);
    ASSERT_EQ(o.mesh.face_labels.size(), o.mesh.triangles.size());
    std::set<int> labels(o.mesh.face_labels.begin(), o.mesh.face_labels.end());
    EXPECT_EQ(labels.size(), spec->parts.size()) << GetParam() << " seed " << seed;
    EXPECT_GE(*labels.begin(), 0);
    EXPECT_LT(*labels.rbegin(), static_cast<int>(spec->parts.size()));
    EXPECT_TRUE(geometry::ValidateMesh(o.mesh).ok()) << geometry::ValidateMesh(o.mesh);
    EXPECT_EQ(o.seed, seed);
  }
}

TEST_P(CategoryTest, EveryShellIsClosedOutwardAndOfOnePart) {
  for (uint64_t seed : {5u, 6u}) {
    const ObjectInstance o = Make(GetParam(), seed);
    ASSERT_FALSE(o.component_first_face.empty());
    EXPECT_EQ(o.component_first_face.front(), 0);
    const auto shells = Shells(o);
    for (size_t c = 0; c < shells.size(); ++c) {
      const geometry::EdgeReport report = geometry::AnalyzeEdges(shells[c]);
      EXPECT_TRUE(report.watertight())
          << GetParam() << " shell " << c << ": " << report.boundary_edges << " boundary, "
          << report.nonmanifold_edges << " non-manifold edges";
      EXPECT_TRUE(report.consistently_oriented) << GetParam() << " shell " << c;
      EXPECT_GT(geometry::SignedVolume(shells[c]), 1e-9) << GetParam() << " shell " << c;
      const int first = o.component_first_face[c];
      const int last = first + static_cast<int>(shells[c].triangles.size());
      for (int f = first; f < last; ++f) {
        ASSERT_EQ(o.mesh.face_labels[f], o.mesh.face_labels[first]) << "shell mixes parts";
      }
    }
  }
}

TEST_P(CategoryTest, CentredOnBoundingBox) {
  const ObjectInstance o = Make(GetParam(), 11);
  const geometry::Aabb box = geometry::BoundingBox(o.mesh);
  EXPECT_LT(box.center().norm(), 1e-6f) << GetParam();
}

TEST_P(CategoryTest, SampledPointsCoverEveryPartOnTheOutside) {
  const ObjectInstance o = Make(GetParam(), 3);
  const geometry::PointCloud cloud = SampleObjectPoints(o, 2048, 17);
  ASSERT_EQ(cloud.size(), 2048u);
  ASSERT_EQ(cloud.normals.size(), 2048u);
  ASSERT_EQ(cloud.labels.size(), 2048u);
  EXPECT_EQ(cloud.part_names, o.part_names);
  std::map<int, int> counts;
  for (int l : cloud.labels) ++counts[l];
  for (size_t part = 0; part < o.part_names.size(); ++part) {
    EXPECT_GE(counts[static_cast<int>(part)], 8) << GetParam() << " part " << o.part_names[part];
  }
  // Normals are unit and point outwards: a small step along the normal leaves the solid, a step
  // against it enters. 0.3 mm is below the thinnest feature (a 1 mm pen clip).
  int outward = 0;
  const int checked = 400;
  for (int i = 0; i < checked; ++i) {
    EXPECT_NEAR(cloud.normals[i].norm(), 1.f, 1e-4f);
    const Eigen::Vector3f p = cloud.points[i], n = cloud.normals[i];
    if (WindingNumber(o, p + 3e-4f * n) < 0.5 && WindingNumber(o, p - 3e-4f * n) > 0.5) ++outward;
  }
  // A few samples sit within 0.3 mm of a junction between parts.
  EXPECT_GE(outward, checked * 97 / 100) << GetParam();
}

TEST_P(CategoryTest, DeterministicForASeedAndVariesAcrossSeeds) {
  const ObjectInstance a = Make(GetParam(), 42), b = Make(GetParam(), 42), c = Make(GetParam(), 43);
  ASSERT_EQ(a.mesh.vertices.size(), b.mesh.vertices.size());
  for (size_t i = 0; i < a.mesh.vertices.size(); ++i) {
    ASSERT_EQ(a.mesh.vertices[i], b.mesh.vertices[i]) << GetParam();
  }
  EXPECT_EQ(a.mesh.triangles, b.mesh.triangles);
  const Eigen::Vector3f ea = geometry::BoundingBox(a.mesh).extent();
  const Eigen::Vector3f ec = geometry::BoundingBox(c.mesh).extent();
  EXPECT_GT((ea - ec).cwiseAbs().maxCoeff(), 1e-4f) << GetParam() << " seeds 42, 43 look alike";
  const geometry::PointCloud pa = SampleObjectPoints(a, 256, 9), pb = SampleObjectPoints(b, 256, 9);
  EXPECT_EQ(pa.points, pb.points);
  EXPECT_EQ(pa.labels, pb.labels);
}

INSTANTIATE_TEST_SUITE_P(AllCategories, CategoryTest, ::testing::ValuesIn(AllCategories()),
                         [](const auto& info) { return info.param; });

// Real-world size ranges (m) of the largest bounding-box side, over many seeds.
TEST(ObjectsTest, SizesAreRealWorld) {
  const std::map<std::string, std::pair<float, float>> kLargest = {
      {"mug", {0.085f, 0.14f}},        {"knife", {0.2f, 0.34f}},
      {"teapot", {0.2f, 0.32f}},       {"hammer", {0.25f, 0.35f}},
      {"bottle", {0.17f, 0.26f}},      {"frying_pan", {0.38f, 0.52f}},
      {"power_drill", {0.2f, 0.32f}},  {"hair_dryer", {0.15f, 0.25f}},
      {"scissors", {0.13f, 0.2f}},     {"kettle", {0.18f, 0.3f}},
      {"lotion_pump", {0.15f, 0.23f}}, {"spray_bottle", {0.17f, 0.26f}},
      {"headphones", {0.15f, 0.22f}},  {"eyeglasses", {0.12f, 0.16f}},
      {"screwdriver", {0.14f, 0.27f}}, {"wine_glass", {0.13f, 0.21f}},
      {"flashlight", {0.12f, 0.21f}},  {"pen", {0.12f, 0.15f}},
      {"toothbrush", {0.145f, 0.18f}}, {"bowl", {0.13f, 0.18f}},
      {"cup", {0.085f, 0.13f}},
  };
  ASSERT_EQ(kLargest.size(), ontology::Categories().size());
  for (const auto& [name, range] : kLargest) {
    for (uint64_t seed = 0; seed < 16; ++seed) {
      const ObjectInstance o = Make(name, seed * 7919);
      const float largest = geometry::BoundingBox(o.mesh).extent().maxCoeff();
      EXPECT_GE(largest, range.first) << name << " seed " << seed * 7919;
      EXPECT_LE(largest, range.second) << name << " seed " << seed * 7919;
    }
  }
}

TEST(ObjectsTest, MugMatchesAMug) {
  for (uint64_t seed = 0; seed < 10; ++seed) {
    const ObjectInstance mug = Make("mug", seed);
    const Eigen::Vector3f e = geometry::BoundingBox(mug.mesh).extent();
    EXPECT_GE(e.y(), 0.07f);  // diameter (the handle sticks out along x)
    EXPECT_LE(e.y(), 0.1f);
    EXPECT_GE(e.z(), 0.08f);  // height
    EXPECT_LE(e.z(), 0.115f);
    EXPECT_GT(e.x(), e.y() + 0.015f);  // handle reach
  }
}

TEST(ObjectsTest, HandlesAndSidesAreWhereTheHeaderSays) {
  const auto regions = [](const std::string& category) { return PartRegions(Make(category, 4)); };
  const auto mug = regions("mug");  // body, handle
  EXPECT_GT(mug[1].centre_m.x(), mug[0].centre_m.x() + 0.03f);
  EXPECT_GT(mug[1].outward_hint.x(), 0.9f);
  const auto knife = regions("knife");  // blade, handle
  EXPECT_GT(knife[0].centre_m.x(), knife[1].centre_m.x());
  EXPECT_GT(std::abs(knife[1].axes.col(0).x()), 0.95f);  // handle's major axis along x
  const auto phones = regions("headphones");             // headband, left, right
  EXPECT_GT(phones[1].centre_m.y(), 0.05f);
  EXPECT_LT(phones[2].centre_m.y(), -0.05f);
  EXPECT_GT(phones[0].centre_m.z(), phones[1].centre_m.z());
  const auto glasses = regions("eyeglasses");  // frame, left temple, right temple
  EXPECT_GT(glasses[1].centre_m.y(), 0.04f);
  EXPECT_LT(glasses[2].centre_m.y(), -0.04f);
  EXPECT_GT(glasses[0].centre_m.x(), glasses[1].centre_m.x() + 0.04f);
  const auto glass = regions("wine_glass");  // bowl, stem, base
  EXPECT_GT(glass[0].centre_m.z(), glass[1].centre_m.z());
  EXPECT_GT(glass[1].centre_m.z(), glass[2].centre_m.z());
  for (const auto& r : mug) {
    EXPECT_NEAR(r.axes.determinant(), 1.f, 1e-4f);
    EXPECT_GT(r.num_points, 0);
  }
}

TEST(ObjectsTest, UnknownCategoryIsNotFoundAndAliasesWork) {
  const auto missing = MakeObject("spaceship", 1);
  EXPECT_EQ(missing.status().code(), absl::StatusCode::kNotFound);
  EXPECT_THAT(std::string(missing.status().message()), HasSubstr("spaceship"));
  const auto pan = MakeObject("skillet", 1);
  ASSERT_TRUE(pan.ok());
  EXPECT_EQ(pan->category_name, "frying_pan");
  EXPECT_EQ(MakeSplit("spaceship", 3, ObjectSplit::kAll).status().code(),
            absl::StatusCode::kNotFound);
  EXPECT_EQ(MakeSplit("mug", -1, ObjectSplit::kAll).status().code(),
            absl::StatusCode::kInvalidArgument);
}

TEST(ObjectsTest, SplitIsObjectLevelAndAboutTwentyTwoPercent) {
  for (const auto& category : AllCategories()) {
    int test = 0;
    for (int block = 0; block < 100; ++block) {
      int in_block = 0;
      for (int k = 0; k < kSplitBlock; ++k)
        in_block += IsTestInstance(category, block * kSplitBlock + k);
      EXPECT_EQ(in_block, kTestPerBlock);
      test += in_block;
    }
    EXPECT_EQ(test, 200);
  }
  // Not the same slots for every category.
  int differ = 0;
  for (int i = 0; i < 90; ++i) differ += IsTestInstance("mug", i) != IsTestInstance("knife", i);
  EXPECT_GT(differ, 0);
  EXPECT_FALSE(IsTestInstance("mug", -1));
}

TEST(ObjectsTest, MakeSplitPartitionsInstances) {
  auto train = MakeSplit("cup", 12, ObjectSplit::kTrain, 3);
  auto test = MakeSplit("cup", 12, ObjectSplit::kTest, 3);
  auto all = MakeSplit("cup", 12, ObjectSplit::kAll, 3);
  ASSERT_TRUE(train.ok() && test.ok() && all.ok());
  EXPECT_EQ(train->size() + test->size(), 12u);
  EXPECT_EQ(all->size(), 12u);
  EXPECT_GE(test->size(), 2u);
  std::set<std::string> ids;
  for (const auto& o : *train) ids.insert(o.id);
  for (const auto& o : *test) {
    EXPECT_EQ(ids.count(o.id), 0u);
    ids.insert(o.id);
  }
  EXPECT_EQ(ids.size(), 12u);
  EXPECT_EQ((*all)[7].id, "cup_0007");
  EXPECT_EQ(InstanceId("mug", 7), "mug_0007");
  // An instance is the same object whichever split call made it.
  for (const auto& o : *test) {
    const int index = std::stoi(o.id.substr(4));
    EXPECT_TRUE(IsTestInstance("cup", index));
    EXPECT_EQ(o.mesh.vertices, (*all)[index].mesh.vertices);
  }
  // The dataset seed changes shapes, not the split.
  auto other = MakeInstance("cup", 7, 4);
  ASSERT_TRUE(other.ok());
  EXPECT_EQ(other->id, "cup_0007");
  EXPECT_NE(other->seed, (*all)[7].seed);
  EXPECT_EQ(InstanceSeed("cup", 7, 3), (*all)[7].seed);
}

// ---- Held-out shape families (issue 22, item 2) ----

std::vector<std::string> AllFamilies() {
  std::vector<std::string> names;
  for (const ShapeFamily& f : ShapeFamilies()) names.push_back(f.name);
  return names;
}

TEST(ShapeFamiliesTest, OnePerMultiPartCategoryWithUniqueNames) {
  std::set<std::string> names, categories;
  for (const ShapeFamily& f : ShapeFamilies()) {
    EXPECT_TRUE(names.insert(f.name).second) << f.name;
    EXPECT_TRUE(categories.insert(f.category).second) << f.category;
    EXPECT_FALSE(f.settings.empty()) << f.name;
    EXPECT_EQ(FindShapeFamily(f.name), &f);
  }
  for (const auto& c : ontology::Categories()) {
    EXPECT_EQ(categories.count(c.name), c.parts.size() > 1 ? 1u : 0u) << c.name;
  }
  EXPECT_EQ(FindShapeFamily("no_such_family"), nullptr);
  EXPECT_EQ(MakeFamilyInstance("no_such_family", 0).status().code(), absl::StatusCode::kNotFound);
  EXPECT_EQ(MakeFamilyInstance("steep_grip", -1).status().code(),
            absl::StatusCode::kInvalidArgument);
}

class FamilyTest : public ::testing::TestWithParam<std::string> {};

// Every held-out setting of a family instance lies in the family's range and outside the
// training range; the train/test instances of the category draw every setting inside its
// training range and never from a family.
TEST_P(FamilyTest, HeldOutSettingsLieOutsideTheTrainingRanges) {
  const ShapeFamily* family = FindShapeFamily(GetParam());
  ASSERT_NE(family, nullptr);
  for (int index = 0; index < 6; ++index) {
    std::vector<SettingDraw> draws;
    auto o = MakeFamilyInstance(family->name, index, /*dataset_seed=*/0, &draws);
    ASSERT_TRUE(o.ok()) << o.status();
    EXPECT_EQ(o->id, family->category + "." + InstanceId(family->name, index));
    for (const HeldOutSetting& h : family->settings) {
      int seen = 0;
      for (const SettingDraw& d : draws) {
        if (d.setting != h.setting) continue;
        ++seen;
        EXPECT_TRUE(d.held_out);
        EXPECT_GE(d.value, h.lo) << h.setting;
        EXPECT_LT(d.value, h.hi) << h.setting;
        EXPECT_TRUE(d.value < d.train_lo || d.value >= d.train_hi)
            << family->name << " " << h.setting << " = " << d.value << " within training ["
            << d.train_lo << ", " << d.train_hi << ")";
        // Clear of the training range by at least a tenth of its width (objects.cc).
        const double margin = h.lo >= d.train_hi ? h.lo - d.train_hi : d.train_lo - h.hi;
        EXPECT_GE(margin, 0.1 * (d.train_hi - d.train_lo)) << family->name << " " << h.setting;
      }
      EXPECT_EQ(seen, 1) << h.setting;
    }
    for (const SettingDraw& d : draws) {
      bool listed = false;
      for (const HeldOutSetting& h : family->settings) listed |= h.setting == d.setting;
      EXPECT_EQ(d.held_out, listed) << d.setting;
    }
  }
  for (int index = 0; index < 2 * kSplitBlock; ++index) {
    auto o = MakeInstance(family->category, index);
    ASSERT_TRUE(o.ok());
    std::vector<SettingDraw> draws;
    ASSERT_TRUE(MakeObject(family->category, o->seed, &draws).ok());
    ASSERT_FALSE(draws.empty()) << family->category;
    for (const SettingDraw& d : draws) {
      EXPECT_FALSE(d.held_out);
      EXPECT_GE(d.value, d.train_lo) << d.setting;
      EXPECT_LT(d.value, d.train_hi) << d.setting;
    }
  }
}

TEST_P(FamilyTest, DeterministicValidAndCoveringEveryPart) {
  const ShapeFamily* family = FindShapeFamily(GetParam());
  ASSERT_NE(family, nullptr);
  auto a = MakeFamilyInstance(family->name, 2), b = MakeFamilyInstance(family->name, 2);
  auto c = MakeFamilyInstance(family->name, 3), d = MakeFamilyInstance(family->name, 2, 5);
  ASSERT_TRUE(a.ok() && b.ok() && c.ok() && d.ok()) << a.status();
  EXPECT_EQ(a->mesh.vertices, b->mesh.vertices);
  EXPECT_EQ(a->mesh.triangles, b->mesh.triangles);
  EXPECT_EQ(a->seed, b->seed);
  EXPECT_NE(a->mesh.vertices, c->mesh.vertices);
  EXPECT_NE(a->mesh.vertices, d->mesh.vertices);
  EXPECT_EQ(a->category_name, family->category);
  const ontology::CategorySpec* spec = ontology::FindCategory(family->category);
  ASSERT_NE(spec, nullptr);
  ASSERT_EQ(a->part_names.size(), spec->parts.size());
  EXPECT_TRUE(geometry::ValidateMesh(a->mesh).ok());
  for (const geometry::TriangleMesh& shell : Shells(*a)) {
    const geometry::EdgeReport report = geometry::AnalyzeEdges(shell);
    EXPECT_TRUE(report.watertight() && report.consistently_oriented) << family->name;
    EXPECT_GT(geometry::SignedVolume(shell), 1e-9) << family->name;
  }
  const geometry::PointCloud cloud = SampleObjectPoints(*a, 2048, 17);
  ASSERT_EQ(cloud.size(), 2048u);
  std::map<int, int> counts;
  for (int l : cloud.labels) ++counts[l];
  for (size_t p = 0; p < spec->parts.size(); ++p) {
    EXPECT_GE(counts[static_cast<int>(p)], 10) << family->name << " " << spec->parts[p].name;
  }
  EXPECT_LT(geometry::BoundingBox(a->mesh).center().norm(), 1e-6f);
}

INSTANTIATE_TEST_SUITE_P(AllFamilies, FamilyTest, ::testing::ValuesIn(AllFamilies()),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace negrasp::objects
