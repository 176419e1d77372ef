#pragma once
// Trainer: rectified-flow training of the grasp generator (paper Sec. 3.1, Appendix "Model") on
// the positive instructions of a dataset — the generator never sees a negation.
//
//   x_t = (1 − t) x_0 + t x_1,   x_0 ~ N(0, I),  t ~ U(0, 1),   target u = x_1 − x_0
//   L = 1·MSE_grasp + 1·MSE_coord (occupied slots only) + 1·MSE_occupancy + 0.5·CE_link
//       + s(step)·(w_pen·L_pen + w_slot_link·L_slot_link + w_slot_object·L_slot_object)
//
// The physics-aware terms (TrainConfig, off by default) look at the predicted clean grasp
// x̂₁ = x_t + (1 − t)·v, de-normalised and posed by the torch FK (as DexGYS does):
//   L_pen          mean depth (mm) of the object's points inside the hand's collision shapes;
//   L_slot_link    mean distance (mm) of each ground-truth-occupied slot's predicted point to the
//                  surface of the link its ground-truth label names (the slots agree with the
//                  hand they imply);
//   L_slot_object  mean distance (mm) of those points to the nearest object point.
// Rows are weighted by t (x̂₁ of a nearly pure noise input says little), and s(step) ramps from 0
// to 1 over physics_warmup_steps.
//
// Text is dropped to the learned null token with p = 0.15; AdamW with linear warmup and cosine
// decay; gradient clipping; every random draw of step s comes from a generator seeded by
// (seed, s), so a resumed run repeats the uninterrupted one. Before the flow training the
// builtin point encoder is pretrained on part segmentation of the training objects and frozen;
// its geometry tokens are then computed once per object.
//
//   ASSIGN_OR_RETURN(auto trainer, Trainer::Create(dataset, model_config, train_config, out));
//   RETURN_IF_ERROR(trainer->Run());           // pretrain, train, validate, checkpoint
//
// Not thread-safe.

#include <torch/types.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "common/dataset/dataset.h"
#include "common/model/grasp_generator.h"
#include "common/model/model_config.h"

namespace negrasp::train {

struct Losses {
  double total = 0, grasp = 0, coord = 0, occ = 0, link = 0;
  // Physics-aware terms (mm, unweighted; computed when their weight is > 0).
  double penetration_mm = 0, slot_link_mm = 0, slot_object_mm = 0;
  double link_accuracy = 0;           // over all 8 slots (none included)
  double occupied_link_accuracy = 0;  // over GT-occupied slots
};

// One training example: a positive instruction and its grasp.
struct Example {
  int object = 0;  // index into dataset.objects
  int grasp = 0;   // index into dataset.grasps
  std::string text;
};

struct Batch {
  std::vector<int> examples;    // indices into the example list it was drawn from
  torch::Tensor x1;             // [B, 60] normalised data state
  torch::Tensor occupied;       // [B, 8] float, GT occupancy
  torch::Tensor links;          // [B, 8] int64, 0..17
  torch::Tensor object_of_row;  // [B] int64 into `objects`
  std::vector<int> objects;     // distinct dataset object indices
  std::vector<std::string> texts;
};

// Per-dimension statistics of the 60-d state over `grasps` (coordinates over occupied slots
// only; std floored at 1e-3).
model::StateStats ComputeStateStats(const dataset::Dataset& data,
                                    const std::vector<int>& grasp_indices);
// The 60-d state (metres / radians, occupancy 0/1) of a grasp; unoccupied slot coordinates are
// filled with `stats.mean` so they normalise to 0.
std::vector<float> GraspState(const dataset::GraspRecord& grasp, const model::StateStats& stats);

class Trainer {
 public:
  // Builds the tokenizer from all positive texts, the global part vocabulary from the ontology
  // and the data, the state statistics from the training grasps, and a fresh generator. With
  // resume, loads out_dir's checkpoint and optimiser instead when present.
  static absl::StatusOr<std::unique_ptr<Trainer>> Create(const dataset::Dataset& data,
                                                         model::ModelConfig model,
                                                         model::TrainConfig train,
                                                         std::string out_dir, bool resume);
  // For evaluation: wraps an already trained generator (no optimiser).
  static absl::StatusOr<std::unique_ptr<Trainer>> ForEvaluation(
      const dataset::Dataset& data, std::unique_ptr<model::GraspGenerator> generator);
  ~Trainer();

  // Pretrains the point encoder (unless resumed), caches geometry tokens, trains to
  // train.steps with validation and checkpoints, and saves the final checkpoint.
  absl::Status Run();

  // Segmentation pretraining of the builtin point encoder; returns test-split point accuracy.
  absl::StatusOr<double> PretrainPointEncoder();
  // Computes the frozen geometry tokens of every object (call after pretraining / loading).
  absl::Status CacheGeometry();
  // Takes the pretrained point encoder of checkpoint `dir` (same config) instead of pretraining
  // one, so that heads trained on its features (the grounding head) stay valid; caches geometry.
  absl::Status UsePointEncoderFrom(const std::string& dir);

  // A batch of `size` examples from the train (or test) split, drawn from `seed`.
  absl::StatusOr<Batch> MakeBatch(bool test_split, int size, uint64_t seed) const;
  // Loss of a batch with noise, t and text dropout drawn from `seed`. With grad when training.
  // physics_scale multiplies the physics-aware weights (the warm-up's s(step)).
  absl::StatusOr<Losses> Loss(const Batch& batch, uint64_t seed, torch::Tensor* total,
                              bool drop_text, double physics_scale = 1.0) const;
  // One optimiser step on `batch`; returns the loss before the step.
  absl::StatusOr<Losses> Step(const Batch& batch, uint64_t seed);
  // Mean losses over `batches` fixed test-split batches.
  absl::StatusOr<Losses> Validate(int batches) const;
  absl::Status SaveCheckpoint() const;
  // Wall-clock budget for Run()'s flow training (0: none). After 40 steps Run() measures its
  // rate and lowers train.steps so the run ends within the budget; the cosine schedule follows
  // the lowered count. The checkpoint records the steps actually run.
  void set_time_budget_s(double seconds) { time_budget_s_ = seconds; }

  model::GraspGenerator& generator() { return *generator_; }
  const std::vector<Example>& train_examples() const { return train_; }
  const std::vector<Example>& test_examples() const { return test_; }
  int step() const { return step_; }
  double LearningRate(int step) const;
  // Global part id of every point of object i (resampled order, ResampleIndices).
  const std::vector<std::string>& part_vocabulary() const { return part_vocab_; }
  double seg_accuracy() const { return seg_accuracy_; }

 private:
  struct PhysicsTerms {
    torch::Tensor penetration_mm, slot_link_mm, slot_object_mm;  // scalars, differentiable
  };
  // The physics-aware terms of the file comment for predicted clean states x1_hat [B, 60]
  // (normalised) at times t [B].
  PhysicsTerms PhysicsLosses(const Batch& batch, const torch::Tensor& x1_hat,
                             const torch::Tensor& t) const;

  explicit Trainer(const dataset::Dataset& data);
  absl::Status Init(model::ModelConfig model, bool resume);

  const dataset::Dataset& data_;
  model::TrainConfig config_;
  std::string out_dir_;
  std::vector<std::string> part_vocab_;
  std::vector<Example> train_, test_;
  std::vector<std::vector<int>> train_by_object_, test_by_object_;  // example ids per object
  std::vector<int> train_objects_, test_objects_;                   // objects with >= 1 example
  std::unique_ptr<model::GraspGenerator> generator_;
  torch::Tensor points_;       // [O, num_points, 3]
  torch::Tensor part_labels_;  // [O, num_points] int64 global part id
  torch::Tensor geometry_;     // [O, M, D + 3] frozen tokens ; patch centres
  struct Optim;
  std::unique_ptr<Optim> optim_;
  int step_ = 0;
  double seg_accuracy_ = -1;
  double train_seconds_ = 0;
  double time_budget_s_ = 0;
};

}  // namespace negrasp::train
