// negrasp-train: trains the grasp generator (paper Sec. 3.1) on a dataset directory's positive
// instructions and writes a checkpoint directory GraspGenerator::Load() reads.
//
//   negrasp-train --data=data/small --out=models/small --preset=small --threads=2
//   negrasp-train ... --resume          # continue from out/'s last checkpoint
//
// Prints a progress line (step, loss, steps/s, ETA) and periodic held-out validation.

#include <torch/torch.h>

#include <chrono>
#include <cstdio>

#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "common/dataset/dataset.h"
#include "common/model/cpu_runtime.h"
#include "common/model/model_config.h"
#include "tools/train/trainer.h"

ABSL_FLAG(std::string, data, "data/small", "dataset directory (common/dataset format)");
ABSL_FLAG(std::string, out, "models/small", "checkpoint directory to write");
ABSL_FLAG(std::string, preset, "small", "model and training preset: tiny, small or paper");
ABSL_FLAG(int, steps, 0, "override the preset's number of training steps (0: preset)");
ABSL_FLAG(int, batch_size, 0, "override the preset's batch size (0: preset)");
ABSL_FLAG(int, seg_steps, -1, "override point-encoder pretraining steps (-1: preset)");
ABSL_FLAG(double, lr, 0, "override the preset's peak learning rate (0: preset)");
ABSL_FLAG(int, warmup, -1, "override warmup steps (-1: preset)");
ABSL_FLAG(int, threads, 2, "intra-op threads");
ABSL_FLAG(uint64_t, seed, 0, "seed of every random draw");
ABSL_FLAG(double, time_budget_min, 0,
          "wall-clock budget of the flow training in minutes; lowers --steps to fit (0: none)");
ABSL_FLAG(bool, resume, false, "continue from --out's checkpoint when present");
ABSL_FLAG(std::string, point_encoder_torchscript, "",
          "use this TorchScript point encoder instead of the builtin one");
ABSL_FLAG(double, w_penetration, 0,
          "physics-aware loss: weight of the object's depth (mm) in the predicted hand (0: off)");
ABSL_FLAG(double, w_slot_link, 0,
          "physics-aware loss: weight of the slot-to-named-link distance (mm) (0: off)");
ABSL_FLAG(double, w_slot_object, 0,
          "physics-aware loss: weight of the slot-to-object distance (mm) (0: off)");
ABSL_FLAG(int, physics_warmup, -1, "steps over which the physics-aware weights ramp up (-1: 1000)");
ABSL_FLAG(std::string, point_encoder_from, "",
          "take the pretrained point encoder of this checkpoint directory instead of pretraining "
          "one (keeps a grounding head trained on its features valid)");
ABSL_FLAG(std::string, text_encoder_torchscript, "",
          "use this TorchScript text encoder instead of the builtin one");

namespace {

int Fail(const absl::Status& s) {
  std::fprintf(stderr, "negrasp-train: %s\n", s.ToString().c_str());
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  absl::ParseCommandLine(argc, argv);
  negrasp::model::ConfigureCpuRuntime(absl::GetFlag(FLAGS_threads));
  const std::string preset = absl::GetFlag(FLAGS_preset);
  auto model = negrasp::model::ModelConfig::Preset(preset);
  if (!model.ok()) return Fail(model.status());
  auto train = negrasp::model::TrainConfig::Preset(preset);
  if (!train.ok()) return Fail(train.status());
  if (absl::GetFlag(FLAGS_steps) > 0) train->steps = absl::GetFlag(FLAGS_steps);
  if (absl::GetFlag(FLAGS_batch_size) > 0) train->batch_size = absl::GetFlag(FLAGS_batch_size);
  if (absl::GetFlag(FLAGS_seg_steps) >= 0) train->seg_steps = absl::GetFlag(FLAGS_seg_steps);
  if (absl::GetFlag(FLAGS_lr) > 0) train->lr = absl::GetFlag(FLAGS_lr);
  if (absl::GetFlag(FLAGS_warmup) >= 0) train->warmup_steps = absl::GetFlag(FLAGS_warmup);
  train->seed = absl::GetFlag(FLAGS_seed);
  train->w_penetration = absl::GetFlag(FLAGS_w_penetration);
  train->w_slot_link = absl::GetFlag(FLAGS_w_slot_link);
  train->w_slot_object = absl::GetFlag(FLAGS_w_slot_object);
  if (absl::GetFlag(FLAGS_physics_warmup) >= 0) {
    train->physics_warmup_steps = absl::GetFlag(FLAGS_physics_warmup);
  }
  if (!absl::GetFlag(FLAGS_point_encoder_torchscript).empty()) {
    model->point.source = {"torchscript", absl::GetFlag(FLAGS_point_encoder_torchscript)};
  }
  if (!absl::GetFlag(FLAGS_text_encoder_torchscript).empty()) {
    model->text.source = {"torchscript", absl::GetFlag(FLAGS_text_encoder_torchscript)};
  }
  torch::manual_seed(train->seed);

  const auto t0 = std::chrono::steady_clock::now();
  auto data = negrasp::dataset::Dataset::Load(absl::GetFlag(FLAGS_data));
  if (!data.ok()) return Fail(data.status());
  std::fprintf(stderr, "loaded %s: %zu objects, %zu grasps, %zu positives\n",
               absl::GetFlag(FLAGS_data).c_str(), data->objects.size(), data->grasps.size(),
               data->positives.size());
  auto trainer = negrasp::train::Trainer::Create(*data, *model, *train, absl::GetFlag(FLAGS_out),
                                                 absl::GetFlag(FLAGS_resume));
  if (!trainer.ok()) return Fail(trainer.status());
  (*trainer)->set_time_budget_s(60.0 * absl::GetFlag(FLAGS_time_budget_min));
  if (!absl::GetFlag(FLAGS_point_encoder_from).empty() && (*trainer)->step() == 0) {
    if (auto s = (*trainer)->UsePointEncoderFrom(absl::GetFlag(FLAGS_point_encoder_from));
        !s.ok()) {
      return Fail(s);
    }
  }
  if (auto s = (*trainer)->Run(); !s.ok()) return Fail(s);
  auto v = (*trainer)->Validate(train->val_batches);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (v.ok()) {
    std::fprintf(stderr,
                 "done in %.1f s: final held-out loss %.4f (grasp %.4f coord %.4f occ %.4f "
                 "link %.4f), link accuracy %.3f; checkpoint in %s\n",
                 secs, v->total, v->grasp, v->coord, v->occ, v->link, v->link_accuracy,
                 absl::GetFlag(FLAGS_out).c_str());
  }
  return 0;
}
