// negrasp-train-grounding: trains the learned grounding head (common/grounding) on the per-point
// part labels of a dataset's training objects, with the checkpoint's point encoder frozen, saves
// it next to the checkpoint (<model_dir>/grounding) and prints the evaluation on the test
// objects (unseen instances): per-category mIoU with the parser's names, with held-out name
// variants, the forbidden-region IoU of the NegGrasp test cases and how many come back empty,
// and the labels backend on the same clouds.
//
//   negrasp-train-grounding --data=data/small --model_dir=models/small
//   negrasp-train-grounding --data=data/small --model_dir=models/small --eval_only
//   negrasp-train-grounding --data=data/small --model_dir=models/small --augment=noise,holes
//
// --augment=COND;COND;... adds --augment_copies scan-like clouds of every training object per
// condition (scan_eval.h, AugmentedTrainingClouds) to the stored ones (--augment_stretch_min/max:
// the stretch range).
//
// Head and loss (issue 22): --context=global gives every point the cloud's descriptor,
// --hidden its MLP width, --class_balance_power=1 weighs every part of an object equally, and
// --finetune_encoder trains the head's own copy of the encoder (saved as --out/point_encoder.pt;
// <model_dir>/point_encoder.pt, the generator's, is never written).
//
// --val_every=N leaves every N-th training object out of training (its augmented copies too) and
// scores the trained head on them and on the families' objects from --val_family_first (the
// reported family figures use 0..--family_instances-1): the set for choosing these settings.
//
// --family_eval instead scores the head in --out on the held-out shape families
// (objects::ShapeFamilies; family_eval.h) beside the test objects, full and single-view, with the
// reliability of its per-point confidence (--reliability_csv writes the bins for
// plot_reliability.py): no training.
//
// --scan_eval=COND;COND;... instead scores the head in --out on the test objects regenerated as
// scan-like clouds (scan_eval.h; each COND a comma list of objects::ParseAugmentations names, or
// "clean") and prints the Markdown report (issue 22): no training.
#include <torch/torch.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <set>

#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "absl/flags/usage.h"
#include "absl/strings/str_split.h"
#include "common/dataset/dataset.h"
#include "common/grounding/evaluation.h"
#include "common/grounding/grounder.h"
#include "common/grounding/learned_grounder.h"
#include "common/grounding/training.h"
#include "common/model/cpu_runtime.h"
#include "common/objects/scan_augment.h"
#include "tools/train_grounding/family_eval.h"
#include "tools/train_grounding/scan_eval.h"

ABSL_FLAG(std::string, data, "data/small", "Dataset directory");
ABSL_FLAG(std::string, model_dir, "models/small", "Generator checkpoint (its point encoder)");
ABSL_FLAG(std::string, out, "", "Head output directory (default <model_dir>/grounding)");
ABSL_FLAG(int, steps, 1500, "Training steps");
ABSL_FLAG(int, objects_per_step, 16, "Objects per step");
ABSL_FLAG(int, points_per_object, 256, "Points per object and step");
ABSL_FLAG(double, lr, 3e-3, "AdamW learning rate");
ABSL_FLAG(uint64_t, seed, 0, "Seed");
ABSL_FLAG(int, threads, 2, "libtorch intra-op threads");
ABSL_FLAG(bool, eval_only, false, "Only evaluate the head in --out");
ABSL_FLAG(std::string, report, "", "Also write the evaluation tables (Markdown) here");
ABSL_FLAG(std::string, scan_eval, "",
          "Only score the head on scan-like test clouds: ';'-separated conditions, each a comma "
          "list of augmentations (stretch,density,holes,single_view,few_view,deform,noise) or "
          "clean");
ABSL_FLAG(int, scan_points, negrasp::dataset::kDefaultPointsPerObject,
          "--scan_eval: points per cloud");
ABSL_FLAG(int, scan_repeats, 3, "--scan_eval: augmented clouds per test object and condition");
ABSL_FLAG(uint64_t, scan_seed, 0, "--scan_eval: seed of the augmentations");
ABSL_FLAG(bool, family_eval, false,
          "Only score the head on the held-out shape families beside the test objects (full and "
          "single-view clouds) and report the confidence's reliability; uses --scan_points, "
          "--scan_repeats (test objects) and --scan_seed");
ABSL_FLAG(int, family_instances, 5, "--family_eval: objects per held-out family");
ABSL_FLAG(int, reliability_bins, 10, "--family_eval: confidence bins");
ABSL_FLAG(std::string, reliability_csv, "", "--family_eval: also write the bins (CSV) here");
ABSL_FLAG(std::string, augment, "",
          "Train also on scan-like copies of the training objects: ';'-separated conditions, each "
          "a comma list of augmentations as in --scan_eval (e.g. noise,holes;single_view)");
ABSL_FLAG(int, augment_copies, 2, "--augment: copies per training object and condition");
ABSL_FLAG(double, augment_stretch_min, negrasp::objects::ScanAugmentBounds{}.stretch_min,
          "--augment: smallest per-axis stretch");
ABSL_FLAG(double, augment_stretch_max, negrasp::objects::ScanAugmentBounds{}.stretch_max,
          "--augment: largest per-axis stretch");
ABSL_FLAG(std::string, context, negrasp::grounding::kHeadContextNone,
          "Head context: none, or global (the cloud's mean and max feature beside each point's)");
ABSL_FLAG(int, hidden, negrasp::grounding::HeadConfig{}.hidden, "Head MLP width");
ABSL_FLAG(double, class_balance_power, negrasp::grounding::TrainOptions{}.class_balance_power,
          "Point weight count^-power of its part in the object's sample (1: parts equal)");
ABSL_FLAG(bool, finetune_encoder, false,
          "Fine-tune the head's own copy of the point encoder (saved with the head)");
ABSL_FLAG(double, encoder_lr, negrasp::grounding::TrainOptions{}.encoder_lr,
          "--finetune_encoder: the encoder's learning rate");
ABSL_FLAG(int, val_every, 0,
          "Leave every N-th training object out of training and report the validation set (0: "
          "none)");
ABSL_FLAG(int, val_family_first, 5, "--val_every: first family instance of the validation set");

namespace {

int Fail(const absl::Status& s) {
  std::cerr << "negrasp-train-grounding: " << s << std::endl;
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  absl::SetProgramUsageMessage(
      "negrasp-train-grounding --data=DIR --model_dir=DIR [--out=DIR] [--steps=N] "
      "[--augment=A,B;C] [--eval_only | --scan_eval=COND;COND | --family_eval]");
  absl::ParseCommandLine(argc, argv);
  using namespace negrasp;
  negrasp::model::ConfigureCpuRuntime(absl::GetFlag(FLAGS_threads));
  const std::string model_dir = absl::GetFlag(FLAGS_model_dir);
  std::string out = absl::GetFlag(FLAGS_out);
  if (out.empty()) out = model_dir + "/grounding";

  absl::StatusOr<dataset::Dataset> data = dataset::Dataset::Load(absl::GetFlag(FLAGS_data));
  if (!data.ok()) return Fail(data.status());
  auto extractor = grounding::PointFeatureExtractor::Load(model_dir);
  if (!extractor.ok()) return Fail(extractor.status());
  objects::ScanAugmentBounds stretch_bounds;
  stretch_bounds.stretch_min = static_cast<float>(absl::GetFlag(FLAGS_augment_stretch_min));
  stretch_bounds.stretch_max = static_cast<float>(absl::GetFlag(FLAGS_augment_stretch_max));
  // The stored training clouds, then --augment's scan-like copies (seeded by --seed).
  absl::StatusOr<std::vector<grounding::LabelledCloud>> augmented =
      grounding_tools::AugmentedTrainingClouds(
          *data,
          absl::GetFlag(FLAGS_eval_only) || !absl::GetFlag(FLAGS_scan_eval).empty() ||
                  absl::GetFlag(FLAGS_family_eval)
              ? ""
              : absl::GetFlag(FLAGS_augment),
          absl::GetFlag(FLAGS_augment_copies), dataset::kDefaultPointsPerObject,
          absl::GetFlag(FLAGS_seed), stretch_bounds);
  if (!augmented.ok()) return Fail(augmented.status());
  // --val_every: every N-th training object (and its copies) goes to the validation set.
  std::vector<grounding::LabelledCloud> train, held_out;
  {
    std::set<std::string> validation_ids;
    const int every = absl::GetFlag(FLAGS_val_every);
    int index = 0;
    for (const dataset::ObjectRecord& r : data->objects) {
      if (r.split != dataset::Split::kTrain) continue;
      if (every > 0 && index++ % every == 0) validation_ids.insert(r.id);
    }
    for (grounding::LabelledCloud& c : *augmented) {
      const bool validation = validation_ids.count(grounding_tools::BaseObjectId(c.id)) > 0;
      const bool stored = c.id == grounding_tools::BaseObjectId(c.id);
      if (!validation) {
        train.push_back(std::move(c));
      } else if (stored) {
        held_out.push_back(std::move(c));
      }
    }
  }
  const std::vector<grounding::LabelledCloud> test =
      grounding::CloudsOfSplit(*data, dataset::Split::kTest);
  std::fprintf(
      stderr, "%zu training clouds and %zu test objects; encoder %s, %d features per point\n",
      train.size(), test.size(), (*extractor)->fingerprint().c_str(), (*extractor)->feature_dim());

  // --family_eval and --scan_eval score the head in --out without training.
  if (absl::GetFlag(FLAGS_family_eval) || !absl::GetFlag(FLAGS_scan_eval).empty()) {
    auto learned = grounding::LoadLearnedGrounder(model_dir, out);
    if (!learned.ok()) return Fail(learned.status());
    std::string md;
    if (absl::GetFlag(FLAGS_family_eval)) {
      grounding_tools::FamilyEvalOptions options;
      options.instances = absl::GetFlag(FLAGS_family_instances);
      options.test_repeats = absl::GetFlag(FLAGS_scan_repeats);
      options.num_points = absl::GetFlag(FLAGS_scan_points);
      options.bins = absl::GetFlag(FLAGS_reliability_bins);
      options.seed = absl::GetFlag(FLAGS_scan_seed);
      auto eval = grounding_tools::EvaluateFamilies(**learned, *data, options);
      if (!eval.ok()) return Fail(eval.status());
      md = grounding_tools::FormatFamilyReport(*eval);
      if (!absl::GetFlag(FLAGS_reliability_csv).empty()) {
        std::ofstream(absl::GetFlag(FLAGS_reliability_csv))
            << grounding_tools::ReliabilityCsv(*eval);
      }
    } else {
      grounding_tools::ScanEvalOptions options;
      options.conditions = absl::StrSplit(absl::GetFlag(FLAGS_scan_eval), ';', absl::SkipEmpty());
      options.num_points = absl::GetFlag(FLAGS_scan_points);
      options.repeats = absl::GetFlag(FLAGS_scan_repeats);
      options.seed = absl::GetFlag(FLAGS_scan_seed);
      auto scores = grounding_tools::EvaluateScanConditions(**learned, *data, options);
      if (!scores.ok()) return Fail(scores.status());
      md = grounding_tools::FormatScanReport(*scores);
    }
    std::cout << md;
    if (!absl::GetFlag(FLAGS_report).empty()) std::ofstream(absl::GetFlag(FLAGS_report)) << md;
    return 0;
  }

  nlohmann::json metadata;
  // The generator encoder the head starts from, and the head's own fine-tuned copy if any.
  const std::string base_fingerprint = (*extractor)->fingerprint();
  const grounding::PointFeatureExtractor* own_encoder = nullptr;
  if (!absl::GetFlag(FLAGS_eval_only)) {
    grounding::HeadConfig config;
    config.feature_dim = (*extractor)->feature_dim();
    config.hidden = absl::GetFlag(FLAGS_hidden);
    config.context = absl::GetFlag(FLAGS_context);
    if (absl::Status s = grounding::HeadConfig::FromJson(config.ToJson()).status(); !s.ok()) {
      return Fail(absl::InvalidArgumentError(s.message()));
    }
    torch::manual_seed(absl::GetFlag(FLAGS_seed));
    grounding::GroundingHead head(config);
    grounding::TrainOptions options;
    options.steps = absl::GetFlag(FLAGS_steps);
    options.objects_per_step = absl::GetFlag(FLAGS_objects_per_step);
    options.points_per_object = absl::GetFlag(FLAGS_points_per_object);
    options.lr = absl::GetFlag(FLAGS_lr);
    options.seed = absl::GetFlag(FLAGS_seed);
    options.class_balance_power = absl::GetFlag(FLAGS_class_balance_power);
    options.finetune_encoder = absl::GetFlag(FLAGS_finetune_encoder);
    options.encoder_lr = absl::GetFlag(FLAGS_encoder_lr);
    options.log_every = 100;
    auto report = grounding::TrainHead(**extractor, train, options, &head);
    if (!report.ok()) return Fail(report.status());
    if (options.finetune_encoder) own_encoder = extractor->get();
    std::fprintf(stderr, "trained %d steps in %.1f s: loss %.4f -> %.4f, scale %.2f\n",
                 report->steps, report->seconds, report->first_loss, report->final_loss,
                 head->scale());
    metadata = {{"data", absl::GetFlag(FLAGS_data)},
                {"train_objects", train.size()},
                {"augment", absl::GetFlag(FLAGS_augment)},
                {"augment_copies", absl::GetFlag(FLAGS_augment_copies)},
                {"augment_stretch", {stretch_bounds.stretch_min, stretch_bounds.stretch_max}},
                {"class_balance_power", options.class_balance_power},
                {"finetune_encoder", options.finetune_encoder},
                {"encoder_lr", options.encoder_lr},
                {"val_every", absl::GetFlag(FLAGS_val_every)},
                {"steps", report->steps},
                {"objects_per_step", options.objects_per_step},
                {"points_per_object", options.points_per_object},
                {"lr", options.lr},
                {"seed", options.seed},
                {"seconds", report->seconds},
                {"threads", absl::GetFlag(FLAGS_threads)},
                {"first_loss", report->first_loss},
                {"final_loss", report->final_loss}};
    if (absl::Status s = grounding::SaveHead(head, base_fingerprint, metadata, out, own_encoder);
        !s.ok()) {
      return Fail(s);
    }
  }

  auto learned = grounding::LoadLearnedGrounder(model_dir, out);
  if (!learned.ok()) return Fail(learned.status());
  std::string tables;
  auto evaluate = [&](const grounding::Grounder& g, grounding::NameStyle style,
                      const std::string& title, const std::string& key) -> absl::Status {
    auto rows = grounding::EvaluateCategories(g, test, data->neggrasp, style);
    if (!rows.ok()) return rows.status();
    tables += "### " + title + "\n\n" + grounding::FormatTable(*rows) + "\n";
    metadata["eval"][key] = {{"miou", rows->back().miou},
                             {"forbidden_iou", rows->back().forbidden_iou},
                             {"neggrasp_cases", rows->back().neggrasp_cases},
                             {"empty_regions", rows->back().empty_regions}};
    return absl::OkStatus();
  };
  if (auto s = evaluate(**learned, grounding::NameStyle::kParser,
                        "learned, parser names ({noun}_{part}), test objects", "parser_names");
      !s.ok()) {
    return Fail(s);
  }
  if (auto s = evaluate(**learned, grounding::NameStyle::kHeldOut,
                        "learned, held-out name variants (never seen in training)", "held_out");
      !s.ok()) {
    return Fail(s);
  }
  if (!held_out.empty()) {
    grounding_tools::FamilyEvalOptions options;
    options.instances = absl::GetFlag(FLAGS_family_instances);
    options.num_points = absl::GetFlag(FLAGS_scan_points);
    options.seed = absl::GetFlag(FLAGS_scan_seed);
    auto validation = grounding_tools::EvaluateValidation(
        **learned, held_out, options, absl::GetFlag(FLAGS_val_family_first), data->manifest.seed);
    if (!validation.ok()) return Fail(validation.status());
    tables += "### Validation (choosing settings)\n\n" +
              grounding_tools::FormatScanReport(*validation) + "\n";
    for (const grounding_tools::ConditionScore& v : *validation) {
      metadata["validation"][v.condition] = v.rows.back().miou;
    }
  }
  std::cout << tables;
  if (!absl::GetFlag(FLAGS_report).empty()) {
    std::ofstream(absl::GetFlag(FLAGS_report)) << tables;
  }
  if (!absl::GetFlag(FLAGS_eval_only)) {
    // Re-save with the evaluation in the metadata (same weights).
    std::string fingerprint;
    auto head = grounding::LoadHead(out, &fingerprint);
    if (!head.ok()) return Fail(head.status());
    if (auto s = grounding::SaveHead(*head, fingerprint, metadata, out, own_encoder); !s.ok()) {
      return Fail(s);
    }
  }
  return 0;
}
