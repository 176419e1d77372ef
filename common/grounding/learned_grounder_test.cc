// The learned and TorchScript backends on a tiny point-encoder checkpoint written by the test
// (an untrained encoder of the `tiny` preset: the head must still learn from its features),
// trained on data/tiny; plus the shipped models/small head on data/small when present.
#include "common/grounding/learned_grounder.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <torch/script.h>
#include <torch/torch.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "common/dataset/dataset.h"
#include "common/grounding/evaluation.h"
#include "common/grounding/names.h"
#include "common/grounding/training.h"
#include "common/model/encoders.h"
#include "common/model/model_config.h"
#include "common/testing/source_dir.h"

namespace negrasp::grounding {
namespace {

using ::testing::HasSubstr;

using ::negrasp::testing::SourceDir;

// Floors for the shipped head on data/small's test split (measured values in the README).
// Measured 0.908 / 0.873 (stored test clouds) with the head shipped on 2026-12-24 (own
// fine-tuned encoder, seed 0, 1500 steps; docs/results/grounding-heldout).
constexpr double kShippedMinMiou = 0.80;
constexpr double kShippedMinForbiddenIou = 0.70;
constexpr double kShippedMinHeldOutMiou = 0.60;

// Writes an encoder-only checkpoint (config.json "model" + point_encoder.pt) of the tiny preset.
std::string WriteTinyEncoder(const std::string& dir, uint64_t seed) {
  std::filesystem::create_directories(dir);
  torch::manual_seed(seed);
  auto config = model::ModelConfig::Preset("tiny");
  EXPECT_TRUE(config.ok());
  auto encoder = model::MakePointEncoder(config->point);
  EXPECT_TRUE(encoder.ok());
  EXPECT_TRUE((*encoder)->Save(dir + "/point_encoder.pt").ok());
  nlohmann::json j = {{"format", "negrasp-generator-v1"}, {"model", config->ToJson()}};
  std::ofstream(dir + "/config.json") << j.dump();
  return dir;
}

class LearnedGrounderTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    torch::set_num_threads(1);
    root_ = new std::string(std::filesystem::temp_directory_path() /
                            ("grounding_test_" + std::to_string(::getpid())));
    WriteTinyEncoder(*root_ + "/model", 1);
    auto data = dataset::Dataset::Load(SourceDir() + "/data/tiny");
    ASSERT_TRUE(data.ok()) << data.status();
    data_ = new dataset::Dataset(std::move(*data));
    auto extractor = PointFeatureExtractor::Load(*root_ + "/model");
    ASSERT_TRUE(extractor.ok()) << extractor.status();
    extractor_ = extractor->release();
    HeadConfig config;
    config.feature_dim = extractor_->feature_dim();
    config.num_buckets = 2048;
    torch::manual_seed(0);
    head_ = new GroundingHead(config);
    TrainOptions options;
    options.steps = 300;
    options.objects_per_step = 8;
    options.points_per_object = 128;
    options.seed = 3;
    auto report =
        TrainHead(*extractor_, CloudsOfSplit(*data_, dataset::Split::kTrain), options, head_);
    ASSERT_TRUE(report.ok()) << report.status();
    report_ = new TrainReport(*report);
    ASSERT_TRUE(
        SaveHead(*head_, extractor_->fingerprint(), {{"note", "test"}}, *root_ + "/model/grounding")
            .ok());
  }
  static void TearDownTestSuite() { std::filesystem::remove_all(*root_); }

  static GroundingInput MugInput(const dataset::ObjectRecord& o) {
    LabelledCloud c = CloudFromRecord(o);
    GroundingInput in;
    in.points = c.points;
    in.vocabulary = o.part_names;
    in.forbidden = {o.part_names.back()};
    in.category = o.category;
    return in;
  }

  static std::string* root_;
  static dataset::Dataset* data_;
  static PointFeatureExtractor* extractor_;
  static GroundingHead* head_;
  static TrainReport* report_;
};
std::string* LearnedGrounderTest::root_ = nullptr;
dataset::Dataset* LearnedGrounderTest::data_ = nullptr;
PointFeatureExtractor* LearnedGrounderTest::extractor_ = nullptr;
GroundingHead* LearnedGrounderTest::head_ = nullptr;
TrainReport* LearnedGrounderTest::report_ = nullptr;

TEST_F(LearnedGrounderTest, FeaturesCoverEveryPointOfAnyCloudSize) {
  const auto& o = data_->objects.front();
  LabelledCloud c = CloudFromRecord(o);
  for (size_t n : {size_t{10}, size_t{256}, c.points.size()}) {
    std::vector<Eigen::Vector3f> pts(c.points.begin(), c.points.begin() + n);
    auto f = extractor_->Features(pts);
    ASSERT_TRUE(f.ok()) << f.status();
    EXPECT_EQ(f->size(0), static_cast<int64_t>(n));
    EXPECT_EQ(f->size(1), extractor_->feature_dim());
    EXPECT_TRUE(torch::isfinite(*f).all().item<bool>());
  }
  // A resampled point keeps its own feature; its neighbours differ from it.
  auto f = extractor_->Features(c.points);
  ASSERT_TRUE(f.ok());
  EXPECT_GT((*f)[0].sub((*f)[c.points.size() / 2]).abs().sum().item<float>(), 0.f);
}

TEST_F(LearnedGrounderTest, TrainingLowersTheLossAndBeatsTheMajorityPart) {
  EXPECT_LT(report_->final_loss, 0.7 * report_->first_loss)
      << report_->first_loss << " -> " << report_->final_loss;
  auto grounder = LoadLearnedGrounder(*root_ + "/model");
  ASSERT_TRUE(grounder.ok()) << grounder.status();
  const auto test = CloudsOfSplit(*data_, dataset::Split::kTest);
  auto rows = EvaluateCategories(**grounder, test, data_->neggrasp, NameStyle::kParser);
  ASSERT_TRUE(rows.ok()) << rows.status();
  // Baseline: every point gets the object's most frequent part.
  double baseline = 0;
  for (const LabelledCloud& c : test) {
    std::vector<int> count(c.part_names.size(), 0);
    for (int32_t l : c.labels) count[l]++;
    const int32_t major = std::max_element(count.begin(), count.end()) - count.begin();
    std::vector<int32_t> pred(c.labels.size(), major);
    double sum = 0;
    for (size_t v = 0; v < c.part_names.size(); ++v) sum += SetIoU(pred, v, c.labels, v);
    baseline += sum / c.part_names.size();
  }
  baseline /= test.size();
  std::cout << FormatTable(*rows) << "majority-part baseline mIoU " << baseline << "\n";
  EXPECT_GT(rows->back().miou, baseline + 0.1);
}

TEST_F(LearnedGrounderTest, SameRequestSameLabelsAndConfidenceInRange) {
  auto grounder = LoadLearnedGrounder(*root_ + "/model");
  ASSERT_TRUE(grounder.ok()) << grounder.status();
  const GroundingInput in = MugInput(data_->objects.front());
  auto a = (*grounder)->Ground(in);
  auto b = (*grounder)->Ground(in);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a->labels, b->labels);
  EXPECT_EQ(a->confidence, b->confidence);
  EXPECT_EQ(a->backend, "learned");
  ASSERT_EQ(a->labels.size(), in.points.size());
  for (size_t i = 0; i < a->labels.size(); ++i) {
    ASSERT_GE(a->labels[i], 0);
    ASSERT_LT(a->labels[i], static_cast<int>(in.vocabulary.size()));
    ASSERT_GE(a->confidence[i], 1.f / in.vocabulary.size() - 1e-5f);
    ASSERT_LE(a->confidence[i], 1.f + 1e-6f);
  }
  // F is exactly the points labelled with the forbidden name.
  const int32_t f = static_cast<int32_t>(in.vocabulary.size()) - 1;
  size_t expected = std::count(a->labels.begin(), a->labels.end(), f);
  EXPECT_EQ(a->forbidden_indices.size(), expected);
  EXPECT_EQ(a->empty_reason.empty(), expected > 0);
}

TEST_F(LearnedGrounderTest, HeadTrainedOnAnotherEncoderIsRefused) {
  const std::string other = WriteTinyEncoder(*root_ + "/other", 2);
  auto grounder = LoadLearnedGrounder(other, *root_ + "/model/grounding");
  ASSERT_FALSE(grounder.ok());
  EXPECT_EQ(grounder.status().code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_THAT(std::string(grounder.status().message()), HasSubstr("negrasp-train-grounding"));
  // A missing head is NOT_FOUND; a corrupt one is an error too.
  EXPECT_EQ(LoadLearnedGrounder(other).status().code(), absl::StatusCode::kNotFound);
  std::filesystem::create_directories(other + "/grounding");
  std::ofstream(other + "/grounding/config.json") << "{not json";
  EXPECT_EQ(LoadLearnedGrounder(other).status().code(), absl::StatusCode::kDataLoss);
}

TEST_F(LearnedGrounderTest, SavedHeadScoresLikeTheTrainedOne) {
  std::string fingerprint;
  auto loaded = LoadHead(*root_ + "/model/grounding", &fingerprint);
  ASSERT_TRUE(loaded.ok()) << loaded.status();
  EXPECT_EQ(fingerprint, extractor_->fingerprint());
  torch::NoGradGuard no_grad;
  auto f = extractor_->Features(CloudFromRecord(data_->objects.front()).points);
  ASSERT_TRUE(f.ok());
  const std::vector<std::string> names = {"mug_body", "mug_handle", "coffee mug handles"};
  auto a = (*head_)->Scores((*head_)->EmbedPoints(*f), (*head_)->EmbedNames(names, "mug"));
  auto b = (*loaded)->Scores((*loaded)->EmbedPoints(*f), (*loaded)->EmbedNames(names, "mug"));
  EXPECT_TRUE(torch::allclose(a, b));
}

TEST(HeadConfigTest, ContextDefaultsToNoneAndUnknownOnesAreRefused) {
  // A config written before the context existed (the head shipped on 2026-12-12).
  auto old = HeadConfig::FromJson(
      {{"feature_dim", 64}, {"hidden", 128}, {"embed_dim", 64}, {"num_buckets", 8192}});
  ASSERT_TRUE(old.ok()) << old.status();
  EXPECT_EQ(old->context, kHeadContextNone);
  EXPECT_EQ(old->input_dim(), 64);
  HeadConfig global = *old;
  global.context = kHeadContextGlobal;
  auto back = HeadConfig::FromJson(global.ToJson());
  ASSERT_TRUE(back.ok()) << back.status();
  EXPECT_EQ(back->context, kHeadContextGlobal);
  EXPECT_EQ(back->input_dim(), 3 * 64);
  nlohmann::json bad = global.ToJson();
  bad["context"] = "patches";
  EXPECT_EQ(HeadConfig::FromJson(bad).status().code(), absl::StatusCode::kDataLoss);
}

TEST_F(LearnedGrounderTest, GlobalContextSeesTheWholeCloud) {
  HeadConfig config = (*head_)->config();
  config.context = kHeadContextGlobal;
  torch::manual_seed(4);
  GroundingHead head(config);
  torch::NoGradGuard no_grad;
  auto f = extractor_->Features(CloudFromRecord(data_->objects.front()).points);
  ASSERT_TRUE(f.ok());
  const torch::Tensor context = GroundingHeadImpl::CloudContext(*f);
  ASSERT_EQ(context.sizes(), (std::vector<int64_t>{1, 2 * f->size(1)}));
  EXPECT_TRUE(torch::allclose(context.narrow(1, 0, f->size(1))[0], f->mean(0)));
  // The same point in another cloud gets another embedding; EmbedCloud uses the cloud's own.
  const torch::Tensor first = f->narrow(0, 0, 8);
  auto own = head->EmbedCloud(*f).narrow(0, 0, 8);
  // (batch sizes change the matmul's summation order: float tolerance)
  EXPECT_TRUE(torch::allclose(own, head->EmbedPoints(first, context), 1e-4, 1e-5));
  EXPECT_FALSE(
      torch::allclose(own, head->EmbedPoints(first, GroundingHeadImpl::CloudContext(first))));
}

TEST_F(LearnedGrounderTest, FineTunedEncoderIsTheHeadsOwnAndTheGeneratorsStaysUnchanged) {
  const std::string model = *root_ + "/model";
  auto generator_file = FileFingerprint(model + "/point_encoder.pt");
  ASSERT_TRUE(generator_file.ok());
  auto extractor = PointFeatureExtractor::Load(model);
  ASSERT_TRUE(extractor.ok()) << extractor.status();
  const std::string base = (*extractor)->fingerprint();
  HeadConfig config = (*head_)->config();
  config.context = kHeadContextGlobal;
  torch::manual_seed(0);
  GroundingHead head(config);
  TrainOptions options;
  options.steps = 60;
  options.objects_per_step = 4;
  options.points_per_object = 64;
  options.class_balance_power = 1.0;
  options.finetune_encoder = true;
  options.encoder_lr = 1e-3;
  auto report =
      TrainHead(**extractor, CloudsOfSplit(*data_, dataset::Split::kTrain), options, &head);
  ASSERT_TRUE(report.ok()) << report.status();
  EXPECT_LT(report->final_loss, report->first_loss);
  EXPECT_NE((*extractor)->fingerprint(), base) << "the encoder was not trained";
  const std::string dir = *root_ + "/finetuned";
  ASSERT_TRUE(SaveHead(head, base, {}, dir, extractor->get()).ok());
  EXPECT_EQ(*FileFingerprint(model + "/point_encoder.pt"), *generator_file);
  ASSERT_TRUE(std::filesystem::exists(dir + "/" + kOwnEncoderFile));

  // Loaded, it answers what the trained pair answers.
  auto loaded = LoadLearnedGrounder(model, dir);
  ASSERT_TRUE(loaded.ok()) << loaded.status();
  const GroundingInput in = MugInput(data_->objects.front());
  auto a = (*loaded)->Ground(in);
  auto trained = MakeLearnedGrounder(
      std::shared_ptr<const PointFeatureExtractor>(std::move(*extractor)), head);
  auto b = trained->Ground(in);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a->labels, b->labels);
  for (size_t i = 0; i < a->confidence.size(); ++i) {
    ASSERT_NEAR(a->confidence[i], b->confidence[i], 1e-5f) << i;
  }
  // The generator's weights in the head's place are refused.
  std::filesystem::copy_file(model + "/point_encoder.pt", dir + "/" + kOwnEncoderFile,
                             std::filesystem::copy_options::overwrite_existing);
  auto swapped = LoadLearnedGrounder(model, dir);
  EXPECT_EQ(swapped.status().code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_THAT(std::string(swapped.status().message()), HasSubstr(kOwnEncoderFile));
}

// A scripted scorer standing in for an exported Find3D: scores = (points W) names^T.
std::string WriteScriptedScorer(const std::string& path, int embed_dim, bool wrong_shape) {
  torch::jit::Module m("TinyScorer");
  torch::manual_seed(5);
  m.register_parameter("w", torch::randn({3, embed_dim}), false);
  if (wrong_shape) {
    m.define(R"(
def forward(self, points, names):
    return torch.matmul(points, self.w)
)");
  } else {
    m.define(R"(
def forward(self, points, names):
    return torch.matmul(torch.matmul(points, self.w), names.t())
)");
  }
  m.save(path);
  return path;
}

TEST_F(LearnedGrounderTest, TorchScriptBackendUsesTheModuleScores) {
  const int e = (*head_)->config().embed_dim;
  const std::string path = WriteScriptedScorer(*root_ + "/scorer.pt", e, false);
  auto grounder = LoadTorchScriptGrounder(path, *head_);
  ASSERT_TRUE(grounder.ok()) << grounder.status();
  EXPECT_EQ((*grounder)->name(), "torchscript");
  const GroundingInput in = MugInput(data_->objects.front());
  auto r = (*grounder)->Ground(in);
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_EQ(r->backend, "torchscript");
  // The same arithmetic done here.
  torch::jit::Module m = torch::jit::load(path);
  torch::NoGradGuard no_grad;
  auto pts = torch::empty({static_cast<int64_t>(in.points.size()), 3});
  for (size_t i = 0; i < in.points.size(); ++i) {
    for (int k = 0; k < 3; ++k) pts[i][k] = in.points[i][k];
  }
  auto names = (*head_)->EmbedNames(in.vocabulary, "mug");
  auto expected = torch::matmul(torch::matmul(pts, m.attr("w").toTensor()), names.t()).argmax(1);
  for (size_t i = 0; i < in.points.size(); ++i) {
    ASSERT_EQ(r->labels[i], expected[i].item<int64_t>()) << i;
  }
}

TEST_F(LearnedGrounderTest, TorchScriptLoadingAndShapeErrors) {
  EXPECT_EQ(LoadTorchScriptGrounder(*root_ + "/missing.pt", *head_).status().code(),
            absl::StatusCode::kNotFound);
  std::ofstream(*root_ + "/garbage.pt") << "not a torchscript archive";
  auto garbage = LoadTorchScriptGrounder(*root_ + "/garbage.pt", *head_);
  EXPECT_EQ(garbage.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(garbage.status().message()), HasSubstr("cannot be loaded"));
  const std::string path =
      WriteScriptedScorer(*root_ + "/wrong.pt", (*head_)->config().embed_dim, true);
  auto wrong = LoadTorchScriptGrounder(path, *head_);
  ASSERT_TRUE(wrong.ok()) << wrong.status();
  auto r = (*wrong)->Ground(MugInput(data_->objects.front()));
  EXPECT_EQ(r.status().code(), absl::StatusCode::kInternal);
  EXPECT_THAT(std::string(r.status().message()), HasSubstr("shape"));
}

// The shipped head (models/small/grounding) on data/small's test objects: unseen instances,
// names as the parser emits them and held-out variants. Figures: tools/train_grounding.
TEST(ShippedGroundingTest, GroundsUnseenTestObjects) {
  const std::string model = SourceDir() + "/models/small";
  if (!std::filesystem::exists(model + "/config.json")) {
    GTEST_SKIP() << "no shipped checkpoint at " << model;
  }
  torch::set_num_threads(1);
  auto grounder = LoadLearnedGrounder(model);
  ASSERT_TRUE(grounder.ok()) << grounder.status()
                             << " (the shipped checkpoint needs its grounding head)";
  auto data = dataset::Dataset::Load(SourceDir() + "/data/small");
  ASSERT_TRUE(data.ok()) << data.status();
  const auto test = CloudsOfSplit(*data, dataset::Split::kTest);
  auto parser = EvaluateCategories(**grounder, test, data->neggrasp, NameStyle::kParser);
  ASSERT_TRUE(parser.ok()) << parser.status();
  auto held = EvaluateCategories(**grounder, test, data->neggrasp, NameStyle::kHeldOut);
  ASSERT_TRUE(held.ok()) << held.status();
  std::cout << FormatTable(*parser) << FormatTable(*held);
  EXPECT_GT(parser->back().miou, kShippedMinMiou);
  EXPECT_GT(parser->back().forbidden_iou, kShippedMinForbiddenIou);
  EXPECT_GT(held->back().miou, kShippedMinHeldOutMiou);
}

}  // namespace
}  // namespace negrasp::grounding
