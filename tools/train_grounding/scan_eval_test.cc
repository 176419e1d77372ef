#include "tools/train_grounding/scan_eval.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "common/grounding/learned_grounder.h"
#include "common/objects/objects.h"
#include "common/testing/source_dir.h"
#include "tools/train_grounding/family_eval.h"

namespace negrasp::grounding_tools {
namespace {

using ::negrasp::testing::SourceDir;
using ::testing::HasSubstr;

// The first test instance of `category`, stored as generate.cc stores it.
dataset::ObjectRecord TestRecord(const std::string& category) {
  int index = 0;
  while (!objects::IsTestInstance(category, index)) ++index;
  absl::StatusOr<objects::ObjectInstance> o = objects::MakeInstance(category, index, 0);
  EXPECT_TRUE(o.ok()) << o.status();
  const geometry::PointCloud cloud = objects::SampleObjectPoints(*o, 2048, 1);
  dataset::ObjectRecord r;
  r.id = o->id;
  r.category = category;
  r.part_names = o->part_names;
  r.split = dataset::Split::kTest;
  for (size_t i = 0; i < cloud.size(); ++i) {
    r.points.push_back({cloud.points[i].x(), cloud.points[i].y(), cloud.points[i].z()});
    r.normals.push_back({cloud.normals[i].x(), cloud.normals[i].y(), cloud.normals[i].z()});
    r.labels.push_back(cloud.labels[i]);
  }
  return r;
}

TEST(ScanEvalTest, RegeneratesTestObjectsUnderAnAugmentation) {
  dataset::Dataset data;
  data.objects = {TestRecord("mug"), TestRecord("knife")};
  data.objects.push_back(TestRecord("cup"));
  data.objects.back().split = dataset::Split::kTrain;  // not a test object: left out
  auto clouds =
      ScanClouds(data, dataset::Split::kTest, {objects::ScanAugmentation::kSingleView}, 256, 2, 0);
  ASSERT_TRUE(clouds.ok()) << clouds.status();
  ASSERT_EQ(clouds->size(), 4u);
  EXPECT_EQ((*clouds)[0].id, data.objects[0].id + "#0");
  EXPECT_EQ((*clouds)[1].id, data.objects[0].id + "#1");
  EXPECT_NE((*clouds)[0].points, (*clouds)[1].points);
  for (const grounding::LabelledCloud& c : *clouds) {
    EXPECT_EQ(c.points.size(), 256u);
    EXPECT_EQ(c.labels.size(), 256u);
    for (int32_t l : c.labels) EXPECT_LT(l, static_cast<int32_t>(c.part_names.size()));
  }
}

TEST(ScanEvalTest, RefusesObjectsItCannotRegenerate) {
  dataset::Dataset data;
  data.objects = {TestRecord("mug")};
  data.objects[0].id = "mug_7";
  auto bad_id = ScanClouds(data, dataset::Split::kTest, {}, 64, 1, 0);
  EXPECT_EQ(bad_id.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(bad_id.status().message(), HasSubstr("'mug_7'"));
  data.objects = {TestRecord("mug")};
  data.objects[0].part_names = {"mug_body", "mug_lid"};
  EXPECT_EQ(ScanClouds(data, dataset::Split::kTest, {}, 64, 1, 0).status().code(),
            absl::StatusCode::kFailedPrecondition);
}

TEST(ScanEvalTest, AugmentedTrainingCloudsFollowTheStoredOnes) {
  dataset::Dataset data;
  data.objects = {TestRecord("mug"), TestRecord("knife")};
  for (dataset::ObjectRecord& r : data.objects) r.split = dataset::Split::kTrain;
  auto stored = AugmentedTrainingClouds(data, "", 2, 128, 0);
  ASSERT_TRUE(stored.ok()) << stored.status();
  ASSERT_EQ(stored->size(), 2u);
  EXPECT_EQ((*stored)[0].points.size(), 2048u);
  auto clouds = AugmentedTrainingClouds(data, "noise,holes;single_view", 2, 128, 0);
  ASSERT_TRUE(clouds.ok()) << clouds.status();
  ASSERT_EQ(clouds->size(), 2u + 2 * 2 * 2);
  EXPECT_EQ((*clouds)[0].id, data.objects[0].id);
  EXPECT_EQ((*clouds)[2].id, data.objects[0].id + "#0@holes+noise");
  EXPECT_EQ((*clouds)[9].id, data.objects[1].id + "#1@single_view");
  EXPECT_EQ((*clouds)[9].points.size(), 128u);
  // Not the draws ScanClouds makes for evaluation with the same seed.
  auto test_draw =
      ScanClouds(data, dataset::Split::kTrain, {objects::ScanAugmentation::kSingleView}, 128, 2, 0);
  ASSERT_TRUE(test_draw.ok());
  EXPECT_NE((*test_draw)[3].points, (*clouds)[9].points);
  EXPECT_EQ(AugmentedTrainingClouds(data, "noise,blur", 1, 64, 0).status().code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(AugmentedTrainingClouds(data, "noise", 0, 64, 0).status().code(),
            absl::StatusCode::kInvalidArgument);
}

TEST(ScanEvalTest, AugmentedTrainingCloudsStretchWithinTheGivenBounds) {
  dataset::Dataset data;
  data.objects = {TestRecord("knife")};
  data.objects[0].split = dataset::Split::kTrain;
  objects::ScanAugmentBounds bounds;
  bounds.stretch_min = 1.5f;  // beyond the default 0.7-1.4 on every axis
  bounds.stretch_max = 1.6f;
  auto clouds = AugmentedTrainingClouds(data, "stretch", 2, 2048, 0, bounds);
  ASSERT_TRUE(clouds.ok()) << clouds.status();
  ASSERT_EQ(clouds->size(), 3u);
  auto extent = [](const grounding::LabelledCloud& c) {
    Eigen::Vector3f lo = c.points[0], hi = c.points[0];
    for (const Eigen::Vector3f& p : c.points) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    return Eigen::Vector3f(hi - lo);
  };
  const Eigen::Vector3f clean = extent((*clouds)[0]);
  for (size_t c = 1; c < clouds->size(); ++c) {
    const Eigen::Vector3f stretched = extent((*clouds)[c]);
    for (int axis = 0; axis < 3; ++axis) {
      // Both extents are of finite samples of the same surface: a few % of slack.
      EXPECT_GT(stretched[axis] / clean[axis], 1.5f * 0.95f) << c << " axis " << axis;
      EXPECT_LT(stretched[axis] / clean[axis], 1.6f * 1.05f) << c << " axis " << axis;
    }
  }
  bounds.stretch_max = 1.0f;  // out of order
  EXPECT_EQ(AugmentedTrainingClouds(data, "stretch", 1, 64, 0, bounds).status().code(),
            absl::StatusCode::kInvalidArgument);
}

TEST(ScanEvalTest, BaseObjectIdStripsCopyAndCondition) {
  EXPECT_EQ(BaseObjectId("mug_0007"), "mug_0007");
  EXPECT_EQ(BaseObjectId("mug_0007#1"), "mug_0007");
  EXPECT_EQ(BaseObjectId("mug_0007#1@holes+noise"), "mug_0007");
}

TEST(ScanEvalTest, ShippedHeadScoresRegeneratedCloudsLikeStoredOnes) {
  auto grounder = grounding::LoadLearnedGrounder(SourceDir() + "/models/small");
  ASSERT_TRUE(grounder.ok()) << grounder.status();
  dataset::Dataset data;
  data.objects = {TestRecord("mug"), TestRecord("hammer")};
  dataset::InstructionRecord r;
  r.object_id = data.objects[0].id;
  r.forbidden_part = "mug_handle";
  data.neggrasp = {r};
  ScanEvalOptions options;
  options.conditions = {"clean", "single_view"};
  options.repeats = 2;
  auto scores = EvaluateScanConditions(**grounder, data, options);
  ASSERT_TRUE(scores.ok()) << scores.status();
  ASSERT_EQ(scores->size(), 3u);
  EXPECT_EQ((*scores)[0].condition, "dataset");
  EXPECT_EQ((*scores)[1].condition, "clean");
  EXPECT_EQ((*scores)[2].condition, "single_view");
  const grounding::CategoryScore& stored = (*scores)[0].rows.back();
  const grounding::CategoryScore& clean = (*scores)[1].rows.back();
  EXPECT_EQ(stored.objects, 2);
  EXPECT_EQ(clean.objects, 4);
  EXPECT_EQ(clean.neggrasp_cases, 2);  // the mug's case, once per repeat
  // The same objects, resampled: the head sees the same surfaces.
  EXPECT_NEAR(clean.miou, stored.miou, 0.05);
  ASSERT_EQ((*scores)[1].rows[0].category, "mug");
  ASSERT_EQ((*scores)[1].rows[0].parts.size(), 2u);
  EXPECT_EQ((*scores)[1].rows[0].parts[1].part, "mug_handle");
  const std::string md = FormatScanReport(*scores);
  EXPECT_THAT(md, HasSubstr("| single_view | 4 |"));
  EXPECT_THAT(md, HasSubstr("| mug | mug_handle |"));
}

// ---- Held-out shape families (family_eval.h) ----

TEST(FamilyEvalTest, FamilyCloudsCoverEveryFamilyDeterministically) {
  auto full = FamilyClouds({}, 2, 128, 0, 0);
  ASSERT_TRUE(full.ok()) << full.status();
  ASSERT_EQ(full->size(), 2 * objects::ShapeFamilies().size());
  std::set<std::string> categories;
  for (const grounding::LabelledCloud& c : *full) {
    categories.insert(c.category);
    EXPECT_EQ(c.points.size(), 128u);
    EXPECT_EQ(c.labels.size(), 128u);
    for (int32_t l : c.labels) EXPECT_LT(l, static_cast<int32_t>(c.part_names.size()));
  }
  EXPECT_EQ(categories.size(), objects::ShapeFamilies().size());
  EXPECT_EQ((*full)[0].id, objects::ShapeFamilies()[0].category + "." +
                               objects::InstanceId(objects::ShapeFamilies()[0].name, 0));
  auto again = FamilyClouds({}, 2, 128, 0, 0);
  ASSERT_TRUE(again.ok());
  EXPECT_EQ((*again)[3].points, (*full)[3].points);
  auto view = FamilyClouds({objects::ScanAugmentation::kSingleView}, 2, 128, 0, 0);
  ASSERT_TRUE(view.ok());
  EXPECT_NE((*view)[3].points, (*full)[3].points);
  EXPECT_EQ(FamilyClouds({}, 0, 128, 0, 0).status().code(), absl::StatusCode::kInvalidArgument);
  // Later instances (the validation set) are other objects of the same families.
  auto later = FamilyClouds({}, 2, 128, 0, 0, /*first_instance=*/2);
  ASSERT_TRUE(later.ok());
  ASSERT_EQ(later->size(), full->size());
  EXPECT_EQ((*later)[0].id, objects::ShapeFamilies()[0].category + "." +
                                objects::InstanceId(objects::ShapeFamilies()[0].name, 2));
  EXPECT_EQ((*later)[0].category, (*full)[0].category);
}

TEST(FamilyEvalTest, ValidationNeverOverlapsTheReportedFamilies) {
  auto grounder = grounding::LoadLearnedGrounder(SourceDir() + "/models/small");
  ASSERT_TRUE(grounder.ok()) << grounder.status();
  dataset::Dataset data;
  data.objects = {TestRecord("mug")};
  const std::vector<grounding::LabelledCloud> held_out =
      grounding::CloudsOfSplit(data, dataset::Split::kTest);
  FamilyEvalOptions options;
  options.instances = 1;
  options.num_points = 256;
  EXPECT_EQ(EvaluateValidation(**grounder, held_out, options, 0, 0).status().code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(EvaluateValidation(**grounder, {}, options, 1, 0).status().code(),
            absl::StatusCode::kInvalidArgument);
  auto scores = EvaluateValidation(**grounder, held_out, options, 1, 0);
  ASSERT_TRUE(scores.ok()) << scores.status();
  ASSERT_EQ(scores->size(), 3u);
  EXPECT_EQ((*scores)[0].condition, "validation objects");
  EXPECT_EQ((*scores)[0].rows.back().objects, 1);
  EXPECT_EQ((*scores)[1].condition, "validation families clean");
  EXPECT_EQ((*scores)[2].rows.back().objects, static_cast<int>(objects::ShapeFamilies().size()));
}

TEST(FamilyEvalTest, ReliabilityBinsAddUpAndBoundTheOverallGap) {
  auto grounder = grounding::LoadLearnedGrounder(SourceDir() + "/models/small");
  ASSERT_TRUE(grounder.ok()) << grounder.status();
  auto clouds = FamilyClouds({}, 1, 256, 0, 0);
  ASSERT_TRUE(clouds.ok());
  clouds->resize(4);
  auto r = MeasureReliability(**grounder, *clouds, 10, "families clean");
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_EQ(r->condition, "families clean");
  EXPECT_EQ(r->points, 4 * 256);
  ASSERT_EQ(r->bins.size(), 10u);
  int64_t points = 0;
  double right = 0, confidence = 0;
  for (const ReliabilityBin& b : r->bins) {
    points += b.points;
    right += b.accuracy * b.points;
    confidence += b.mean_confidence * b.points;
    if (b.points == 0) continue;
    EXPECT_GE(b.mean_confidence, b.lo - 1e-9);
    EXPECT_LE(b.mean_confidence, b.hi + 1e-9);
    EXPECT_GE(b.accuracy, 0.0);
    EXPECT_LE(b.accuracy, 1.0);
  }
  EXPECT_EQ(points, r->points);
  EXPECT_NEAR(right / points, r->accuracy, 1e-9);
  EXPECT_NEAR(confidence / points, r->mean_confidence, 1e-9);
  // The binned gap can only exceed the overall one (triangle inequality), and never the worst bin.
  EXPECT_GE(r->ece + 1e-9, std::abs(r->accuracy - r->mean_confidence));
  EXPECT_LE(r->ece, r->mce + 1e-9);
  // The head is right on most points of these objects (it reaches about 0.9 mIoU on them).
  EXPECT_GT(r->accuracy, 0.6);
  EXPECT_EQ(MeasureReliability(**grounder, *clouds, 0, "x").status().code(),
            absl::StatusCode::kInvalidArgument);
}

TEST(FamilyEvalTest, ReportPutsFamiliesBesideTheTestObjects) {
  auto grounder = grounding::LoadLearnedGrounder(SourceDir() + "/models/small");
  ASSERT_TRUE(grounder.ok()) << grounder.status();
  // One stored test object stands for the dataset.
  dataset::Dataset data;
  data.objects = {TestRecord("mug")};
  FamilyEvalOptions options;
  options.instances = 1;
  options.test_repeats = 1;
  options.num_points = 256;
  auto eval = EvaluateFamilies(**grounder, data, options);
  ASSERT_TRUE(eval.ok()) << eval.status();
  ASSERT_EQ(eval->scores.size(), 5u);
  EXPECT_EQ(eval->scores[0].condition, "test (stored)");
  EXPECT_EQ(eval->scores[2].condition, "test single_view");
  EXPECT_EQ(eval->scores[3].condition, "families clean");
  EXPECT_EQ(eval->scores[3].rows.back().objects, static_cast<int>(objects::ShapeFamilies().size()));
  ASSERT_EQ(eval->reliability.size(), 3u);
  EXPECT_EQ(eval->reliability[2].condition, "families single_view");
  const std::string md = FormatFamilyReport(*eval);
  EXPECT_THAT(md, HasSubstr("| power_drill | steep_grip |"));
  EXPECT_THAT(md, HasSubstr("| grip_rake_deg | 28-38 | 10-20 |"));
  EXPECT_THAT(md, HasSubstr("Target on families clean"));
  EXPECT_THAT(md, HasSubstr("| families single_view | 19 |"));
  const std::string csv = ReliabilityCsv(*eval);
  EXPECT_THAT(csv, HasSubstr("families clean,0.900,1.000,"));
}

}  // namespace
}  // namespace negrasp::grounding_tools
