#pragma once
// Training of the learned grounding head (learned_grounder.h) on the per-point part labels of
// training objects, with the point encoder frozen (its features are computed once per object),
// or fine-tuned with the head (TrainOptions::finetune_encoder: the extractor's own copy of the
// generator's encoder, which the caller saves with the head, never over the generator's).
//
// Each step draws objects and points; every part of an object is named by a random variant
// (TrainingNames: the parser's "{noun}_{part}" half the time, else a display name, synonym, with
// or without the object noun or an alias, sides included), sometimes with distractor names of
// other categories' parts that own no point, sometimes without the category; the loss is the
// class-balanced cross-entropy of the scores over that object's candidates (the closed set of
// one call, paper Sec. 3.2), each point weighted by count^-class_balance_power of its part in
// the object's sample (1: every part of an object counts equally, the way mIoU counts it). Half the
// names keep only their character trigrams (feature dropout), so a word never seen in training
// still lands by its spelling. AdamW; every draw of step s comes from (seed, s), so a run is
// reproducible.
//
//   ASSIGN_OR_RETURN(auto ex, PointFeatureExtractor::Load("models/small"));
//   HeadConfig config;  config.feature_dim = ex->feature_dim();
//   GroundingHead head(config);
//   ASSIGN_OR_RETURN(TrainReport rep, TrainHead(*ex, CloudsOfSplit(data, Split::kTrain), {},
//   &head));
//
// Not thread-safe (trains `head`, and with finetune_encoder the extractor's encoder, in place).

#include <cstdint>
#include <vector>

#include "absl/status/statusor.h"
#include "common/grounding/evaluation.h"
#include "common/grounding/learned_grounder.h"

namespace negrasp::grounding {

struct TrainOptions {
  int steps = 1500;
  int objects_per_step = 16;
  int points_per_object = 256;
  double lr = 3e-3;
  double weight_decay = 1e-4;
  double parser_name_prob = 0.5;  // name a part "{noun}_{part}" (else a random variant)
  double distractor_prob = 0.3;   // add 1-2 names of other categories' parts
  double drop_category_prob = 0.1;
  double word_dropout_prob = 0.5;  // per name: keep only its character trigrams
  // Point weight count^-power within an object's sample: 0.5 weighs parts by sqrt of their size
  // (the head shipped before issue 22), 1 gives every part the same total weight.
  double class_balance_power = 0.5;
  // Train the extractor's (builtin) encoder too, from its current weights, at encoder_lr; each
  // step then encodes its objects' clouds (resampled as inference does) with gradients.
  bool finetune_encoder = false;
  double encoder_lr = 3e-4;
  uint64_t seed = 0;
  int log_every = 0;  // 0: silent; else a line on stderr every log_every steps
};

struct TrainReport {
  int steps = 0;
  double first_loss = 0;
  double final_loss = 0;  // mean over the last 50 steps
  double seconds = 0;
};

absl::StatusOr<TrainReport> TrainHead(PointFeatureExtractor& extractor,
                                      const std::vector<LabelledCloud>& train,
                                      const TrainOptions& options, GroundingHead* head);

}  // namespace negrasp::grounding
