// Torch-free parts of grounding: name handling, validation, the labels backend, backend choice.
#include "common/grounding/grounder.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/dataset/dataset.h"
#include "common/grounding/evaluation.h"
#include "common/grounding/names.h"
#include "common/ontology/ontology.h"
#include "common/testing/source_dir.h"

namespace negrasp::grounding {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

TEST(NamesTest, PartWordsStripsTheObjectNounAndStopWords) {
  EXPECT_THAT(PartWords("mug_handle", "mug"), ElementsAre("handle"));
  EXPECT_THAT(PartWords("the handle of the coffee mug", "mug"), ElementsAre("handle"));
  EXPECT_THAT(PartWords("Mug-Handle", "mug"), ElementsAre("handle"));
  EXPECT_THAT(PartWords("headphones_left_ear_cup", "headphones"),
              ElementsAre("left", "ear", "cup"));
  // Nothing but object words: the last word stays.
  EXPECT_THAT(PartWords("lotion_pump", "lotion_pump"), ElementsAre("pump"));
  EXPECT_THAT(PartWords("glass_bowl", "wine_glass"), ElementsAre("bowl"));
  // Unknown category: nothing stripped.
  EXPECT_THAT(PartWords("mug_handle", ""), ElementsAre("mug", "handle"));
}

TEST(NamesTest, ResolveCategoryFromNameOrVocabularyPrefix) {
  EXPECT_EQ(ResolveCategory("Frying Pan", {}), "frying_pan");
  EXPECT_EQ(ResolveCategory("", {"pan_body", "pan_handle"}), "frying_pan");
  EXPECT_EQ(ResolveCategory("", {"glasses_frame", "glasses_left_temple"}), "eyeglasses");
  EXPECT_EQ(ResolveCategory("spaceship", {"hull", "wing"}), "");
}

TEST(NamesTest, OntologyPartIndexAcceptsSynonymsWithOrWithoutNoun) {
  EXPECT_EQ(OntologyPartIndex("mug_handle", "mug"), 1);
  EXPECT_EQ(OntologyPartIndex("grip", "mug"), 1);
  EXPECT_EQ(OntologyPartIndex("coffee mug body", "mug"), 0);
  EXPECT_EQ(OntologyPartIndex("right earpiece", "headphones"), 2);
  EXPECT_EQ(OntologyPartIndex("propeller", "mug"), -1);
  EXPECT_TRUE(SameName("handle", "mug_handle", "mug"));
  EXPECT_FALSE(SameName("handle", "mug_body", "mug"));
}

TEST(NamesTest, HeldOutNamesAreNeverTrainingNames) {
  EXPECT_EQ(HeldOutName("mug", 1), "coffee mug handles");
  EXPECT_EQ(HeldOutName("bowl", 0), "dish bodies");
  EXPECT_EQ(HeldOutName("scissors", 0), "scissor blade");
  for (const ontology::CategorySpec& c : ontology::Categories()) {
    for (size_t p = 0; p < c.parts.size(); ++p) {
      const std::vector<std::string> held = PartWords(HeldOutName(c.name, p), c.name);
      const std::vector<std::string> names = TrainingNames(c.name, p);
      ASSERT_FALSE(names.empty()) << c.parts[p].name;
      EXPECT_EQ(names.front(), c.parts[p].name) << "the parser's name is always trained";
      for (const std::string& n : names) {
        EXPECT_NE(PartWords(n, c.name), held) << c.parts[p].name << ": " << n;
      }
    }
  }
}

TEST(NamesTest, FeatureBucketsAreDeterministicAndInRange) {
  const auto a = NameFeatureBuckets("mug_handle", "mug", 8192);
  EXPECT_EQ(a, NameFeatureBuckets("the handle of the mug", "mug", 8192));
  EXPECT_NE(a, NameFeatureBuckets("mug_body", "mug", 8192));
  for (int64_t b : a) {
    EXPECT_GE(b, 0);
    EXPECT_LT(b, 8192);
  }
}

using ::negrasp::testing::SourceDir;

GroundingInput SmallInput() {
  GroundingInput in;
  in.points = {{0, 0, 0}, {0.05f, 0, 0}, {0.1f, 0, 0}};
  in.vocabulary = {"mug_body", "mug_handle"};
  in.forbidden = {"mug_handle"};
  in.category = "mug";
  return in;
}

void ExpectInvalid(const GroundingInput& in, const std::string& field) {
  absl::Status s = ValidateInput(in);
  EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument) << field << ": " << s;
  EXPECT_THAT(std::string(s.message()), HasSubstr(field));
}

TEST(ValidateTest, RejectsEachMalformedField) {
  EXPECT_TRUE(ValidateInput(SmallInput()).ok());
  GroundingInput in = SmallInput();
  in.points.clear();
  ExpectInvalid(in, "points");
  in = SmallInput();
  in.points.assign(kMaxPoints + 1, Eigen::Vector3f::Zero());
  ExpectInvalid(in, "points");
  in = SmallInput();
  in.points[1].y() = std::numeric_limits<float>::quiet_NaN();
  ExpectInvalid(in, "points");
  in = SmallInput();
  in.points[2].z() = std::numeric_limits<float>::infinity();
  ExpectInvalid(in, "points");
  in = SmallInput();
  in.vocabulary.clear();
  in.forbidden.clear();
  ExpectInvalid(in, "vocabulary");
  in = SmallInput();
  for (int i = 0; i < kMaxVocabulary; ++i) in.vocabulary.push_back("part" + std::to_string(i));
  ExpectInvalid(in, "vocabulary");
  in = SmallInput();
  in.vocabulary.push_back(std::string(kMaxNameChars + 1, 'x'));
  ExpectInvalid(in, "vocabulary[2]");
  in = SmallInput();
  in.vocabulary.push_back("");
  ExpectInvalid(in, "vocabulary[2]");
  in = SmallInput();
  in.forbidden = {"mug_handle", "knife_blade"};
  ExpectInvalid(in, "forbidden[1]");
  in = SmallInput();
  in.object_point_labels = {0, 1};
  in.object_part_names = {"body", "handle"};
  ExpectInvalid(in, "object_point_labels");
  in.object_point_labels = {0, 1, 2};
  ExpectInvalid(in, "object_point_labels");
  in.object_point_labels = {0, 1, 1};
  in.object_part_names.clear();
  ExpectInvalid(in, "object_part_names");
  // Exactly at the limits is fine.
  in = SmallInput();
  in.vocabulary.resize(kMaxVocabulary);
  for (int i = 2; i < kMaxVocabulary; ++i)
    in.vocabulary[i] = std::string(kMaxNameChars, 'a' + i % 26);
  EXPECT_TRUE(ValidateInput(in).ok());
}

TEST(LabelsBackendTest, ExactOnLabelledObjectsWithForeignPartNames) {
  absl::StatusOr<dataset::Dataset> data = dataset::Dataset::Load(SourceDir() + "/data/tiny");
  ASSERT_TRUE(data.ok()) << data.status();
  std::unique_ptr<Grounder> labels = MakeLabelsGrounder();
  int checked = 0;
  for (const dataset::ObjectRecord& o : data->objects) {
    const ontology::CategorySpec* spec = ontology::FindCategory(o.category);
    ASSERT_NE(spec, nullptr);
    LabelledCloud cloud = CloudFromRecord(o);
    GroundingInput in;
    in.points = cloud.points;
    in.category = o.category;
    // The object names its parts the OakInk way (display words); the vocabulary is the parser's,
    // in reverse order, so matching must go through names, not positions.
    for (const std::string& n : o.part_names) {
      in.object_part_names.push_back(spec->parts[ontology::PartIndex(*spec, n)].display);
    }
    in.object_point_labels = o.labels;
    in.vocabulary.assign(o.part_names.rbegin(), o.part_names.rend());
    in.forbidden = {in.vocabulary.front()};
    ASSERT_TRUE(ValidateInput(in).ok());
    absl::StatusOr<GroundingResult> r = labels->Ground(in);
    ASSERT_TRUE(r.ok()) << r.status();
    EXPECT_EQ(r->backend, "labels");
    const int k = static_cast<int>(o.part_names.size());
    for (size_t i = 0; i < o.labels.size(); ++i) {
      ASSERT_EQ(r->labels[i], k - 1 - o.labels[i]) << o.id << " point " << i;
      ASSERT_EQ(r->confidence[i], 1.f);
    }
    std::vector<int32_t> expected_f;
    for (size_t i = 0; i < o.labels.size(); ++i) {
      if (o.labels[i] == k - 1) expected_f.push_back(static_cast<int32_t>(i));
    }
    EXPECT_EQ(r->forbidden_indices, expected_f);
    EXPECT_EQ(SetIoU(r->labels, 0, o.labels, k - 1), 1.0);
    ++checked;
  }
  EXPECT_GT(checked, 0);
}

TEST(LabelsBackendTest, UnmatchedPartsGetNoLabelAndEmptyRegionHasReason) {
  GroundingInput in = SmallInput();
  in.object_part_names = {"body", "propeller"};
  in.object_point_labels = {0, 1, 1};
  absl::StatusOr<GroundingResult> r = MakeLabelsGrounder()->Ground(in);
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_THAT(r->labels, ElementsAre(0, -1, -1));
  EXPECT_THAT(r->confidence, ElementsAre(1.f, 0.f, 0.f));
  EXPECT_TRUE(r->forbidden_indices.empty());
  EXPECT_EQ(r->empty_reason, kEmptyRegionReason);
  // Without labels the backend refuses.
  EXPECT_EQ(MakeLabelsGrounder()->Ground(SmallInput()).status().code(),
            absl::StatusCode::kFailedPrecondition);
}

TEST(GrounderSetTest, PicksLabelsWhenPresentAndReportsUnavailableBackends) {
  GrounderSet set("learned");
  set.Add(MakeLabelsGrounder());
  set.MarkUnavailable("learned", "no grounding head at /x");
  GroundingInput in = SmallInput();
  // No labels, default backend unavailable: FAILED_PRECONDITION with the reason.
  absl::StatusOr<GroundingResult> r = set.Ground(in, "");
  EXPECT_EQ(r.status().code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_THAT(std::string(r.status().message()), HasSubstr("no grounding head at /x"));
  // Labels present and backend "": labels.
  in.object_part_names = {"mug_body", "mug_handle"};
  in.object_point_labels = {0, 0, 1};
  r = set.Ground(in, "");
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_EQ(r->backend, "labels");
  EXPECT_THAT(r->forbidden_indices, ElementsAre(2));
  EXPECT_EQ(r->empty_reason, "");
  // Asking for learned explicitly still fails; an unknown backend names the field.
  EXPECT_EQ(set.Ground(in, "learned").status().code(), absl::StatusCode::kFailedPrecondition);
  r = set.Ground(in, "find3d");
  EXPECT_EQ(r.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(r.status().message()), HasSubstr("backend"));
  EXPECT_EQ(set.Ground(in, "torchscript").status().code(), absl::StatusCode::kFailedPrecondition);
  // Validation comes first.
  in.forbidden = {"lid"};
  EXPECT_EQ(set.Ground(in, "").status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(set.Available(), ElementsAre("labels"));
  EXPECT_THAT(set.Unavailable(), ElementsAre("learned: no grounding head at /x"));
}

}  // namespace
}  // namespace negrasp::grounding
