#include "common/grounding/training.h"

#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>
#include <random>

#include "absl/strings/str_cat.h"
#include "common/grounding/names.h"
#include "common/model/encoders.h"
#include "common/model/modules.h"
#include "common/ontology/ontology.h"
#include "common/random/random.h"
#include "common/status/status_macros.h"

namespace negrasp::grounding {
namespace {

struct PreparedCloud {
  const LabelledCloud* cloud = nullptr;
  const ontology::CategorySpec* spec = nullptr;
  std::vector<int> part_of_label;  // label -> ontology part index (-1 unknown)
  // Frozen encoder: the features of every point [P, F] and the cloud's context [1, 2F].
  torch::Tensor features, context;
  // Fine-tuned encoder: the resampled cloud the encoder sees [N, 3], the index of each of its
  // points in `cloud` and its patch groups (batch of one), all fixed over training.
  torch::Tensor sampled_points;
  std::vector<int64_t> sampled;
  model::PatchGroups groups;
};

// The groups of several clouds as one batch (each field concatenated along the batch).
model::PatchGroups BatchGroups(const std::vector<const model::PatchGroups*>& groups) {
  std::vector<torch::Tensor> centers, neighbours, interp_idx, interp_w;
  for (const model::PatchGroups* g : groups) {
    centers.push_back(g->centers);
    neighbours.push_back(g->neighbours);
    interp_idx.push_back(g->interp_idx);
    interp_w.push_back(g->interp_w);
  }
  return {torch::cat(centers, 0), torch::cat(neighbours, 0), torch::cat(interp_idx, 0),
          torch::cat(interp_w, 0)};
}

}  // namespace

absl::StatusOr<TrainReport> TrainHead(PointFeatureExtractor& extractor,
                                      const std::vector<LabelledCloud>& train,
                                      const TrainOptions& options, GroundingHead* head) {
  if (train.empty()) return absl::InvalidArgumentError("no training objects");
  if (options.steps <= 0 || options.objects_per_step <= 0 || options.points_per_object <= 0) {
    return absl::InvalidArgumentError("steps, objects_per_step and points_per_object must be > 0");
  }
  model::PatchPointEncoderImpl* encoder =
      options.finetune_encoder ? extractor.trainable_encoder() : nullptr;
  if (options.finetune_encoder && encoder == nullptr) {
    return absl::InvalidArgumentError("only the builtin point encoder can be fine-tuned");
  }
  const bool global_context = (*head)->config().context == kHeadContextGlobal;
  const auto start = std::chrono::steady_clock::now();
  // A frozen encoder's features are computed once per object; a fine-tuned one's patch groups.
  std::vector<PreparedCloud> clouds;
  for (const LabelledCloud& c : train) {
    PreparedCloud p;
    p.cloud = &c;
    p.spec = ontology::FindCategory(c.category);
    if (p.spec == nullptr || c.points.empty()) continue;
    for (const std::string& name : c.part_names) {
      p.part_of_label.push_back(ontology::PartIndex(*p.spec, name));
    }
    if (encoder == nullptr) {
      ASSIGN_OR_RETURN(p.features, extractor.Features(c.points));
      if (global_context) p.context = GroundingHeadImpl::CloudContext(p.features);
    } else {
      p.sampled =
          model::ResampleIndices(static_cast<int64_t>(c.points.size()), extractor.num_points());
      p.sampled_points = torch::empty({static_cast<int64_t>(p.sampled.size()), 3});
      auto acc = p.sampled_points.accessor<float, 2>();
      for (size_t i = 0; i < p.sampled.size(); ++i) {
        for (int d = 0; d < 3; ++d) acc[i][d] = c.points[p.sampled[i]][d];
      }
      p.groups = model::GroupPatches(p.sampled_points.unsqueeze(0), encoder->config().num_patches,
                                     encoder->config().patch_k);
    }
    clouds.push_back(std::move(p));
  }
  if (clouds.empty()) return absl::InvalidArgumentError("no training object of a known category");
  // Name variants per (category, part), computed once.
  std::map<std::pair<const ontology::CategorySpec*, int>, std::vector<std::string>> variants;
  for (const PreparedCloud& p : clouds) {
    for (int part : p.part_of_label) {
      if (part >= 0 && !variants.count({p.spec, part})) {
        variants[{p.spec, part}] = TrainingNames(p.spec->name, part);
      }
    }
  }
  // Every part of every category, for distractor names.
  std::vector<std::pair<int, int>> all_parts;
  const auto& categories = ontology::Categories();
  for (size_t c = 0; c < categories.size(); ++c) {
    for (size_t p = 0; p < categories[c].parts.size(); ++p) all_parts.emplace_back(c, p);
  }

  try {
    (*head)->train();
    std::vector<torch::optim::OptimizerParamGroup> groups;
    groups.emplace_back(
        (*head)->parameters(),
        std::make_unique<torch::optim::AdamWOptions>(
            torch::optim::AdamWOptions(options.lr).weight_decay(options.weight_decay)));
    if (encoder != nullptr) {
      encoder->train();
      groups.emplace_back(
          encoder->parameters(),
          std::make_unique<torch::optim::AdamWOptions>(
              torch::optim::AdamWOptions(options.encoder_lr).weight_decay(options.weight_decay)));
    }
    torch::optim::AdamW optimizer(std::move(groups));
    TrainReport report;
    std::vector<double> recent;
    for (int step = 0; step < options.steps; ++step) {
      std::mt19937_64 rng(options.seed * random::kSplitMixGamma + static_cast<uint64_t>(step) + 1);
      std::uniform_real_distribution<double> u01(0.0, 1.0);
      std::vector<torch::Tensor> feats, contexts, targets, weights;
      std::vector<std::vector<std::string>> vocabularies;
      std::vector<std::string> call_categories;
      // A fine-tuned encoder encodes the step's clouds with gradients, as one batch, so they are
      // drawn first (a frozen one draws each in turn, the draws of the head shipped before).
      std::vector<const PreparedCloud*> chosen;
      torch::Tensor encoded;  // [objects, N, F]
      if (encoder != nullptr) {
        for (int o = 0; o < options.objects_per_step; ++o) {
          chosen.push_back(&clouds[rng() % clouds.size()]);
        }
        std::vector<torch::Tensor> points;
        std::vector<const model::PatchGroups*> patch_groups;
        for (const PreparedCloud* pc : chosen) {
          points.push_back(pc->sampled_points);
          patch_groups.push_back(&pc->groups);
        }
        encoded =
            encoder->Forward(torch::stack(points, 0), BatchGroups(patch_groups)).point_features;
      }
      for (int o = 0; o < options.objects_per_step; ++o) {
        const PreparedCloud& pc = encoder != nullptr ? *chosen[o] : clouds[rng() % clouds.size()];
        const LabelledCloud& cloud = *pc.cloud;
        const int num_labels = static_cast<int>(cloud.part_names.size());
        // Candidates: every part of the object under a random name, plus distractors.
        std::vector<std::string> vocab;
        std::vector<int> position_of_label(num_labels);
        std::vector<int> order(num_labels);
        std::iota(order.begin(), order.end(), 0);
        std::shuffle(order.begin(), order.end(), rng);
        for (int label : order) {
          const int part = pc.part_of_label[label];
          std::string name = cloud.part_names[label];
          if (part >= 0 && u01(rng) >= options.parser_name_prob) {
            const std::vector<std::string>& names = variants[{pc.spec, part}];
            if (!names.empty()) name = names[rng() % names.size()];
          }
          position_of_label[label] = static_cast<int>(vocab.size());
          vocab.push_back(name);
        }
        if (u01(rng) < options.distractor_prob) {
          const int extra = 1 + static_cast<int>(rng() % 2);
          for (int e = 0; e < extra; ++e) {
            const auto [c, p] = all_parts[rng() % all_parts.size()];
            if (&categories[c] == pc.spec) continue;
            vocab.push_back(categories[c].parts[p].name);
          }
        }
        // Points (of the resampled cloud when the encoder is fine-tuned), with class-balancing
        // weights count^-power (small parts such as handles weigh as the mIoU counts them).
        const int64_t n = encoder != nullptr ? static_cast<int64_t>(pc.sampled.size())
                                             : static_cast<int64_t>(cloud.points.size());
        const int k = std::min<int64_t>(options.points_per_object, n);
        std::vector<int64_t> idx(k);
        for (int i = 0; i < k; ++i) idx[i] = static_cast<int64_t>(rng() % n);
        auto label_of = [&](int i) {
          return cloud.labels[encoder != nullptr ? pc.sampled[idx[i]] : idx[i]];
        };
        std::vector<int64_t> target(k);
        std::vector<int> count(num_labels, 0);
        for (int i = 0; i < k; ++i) count[label_of(i)]++;
        std::vector<float> w(k);
        for (int i = 0; i < k; ++i) {
          const int label = label_of(i);
          target[i] = position_of_label[label];
          const float c = static_cast<float>(count[label]);
          // sqrt for 0.5: bit for bit the weights of the head shipped before the option.
          w[i] = 1.f / (options.class_balance_power == 0.5
                            ? std::sqrt(c)
                            : std::pow(c, static_cast<float>(options.class_balance_power)));
        }
        const torch::Tensor index = torch::tensor(idx, torch::kLong);
        if (encoder != nullptr) {
          feats.push_back(encoded[o].index_select(0, index));
          if (global_context) contexts.push_back(GroundingHeadImpl::CloudContext(encoded[o]));
        } else {
          feats.push_back(pc.features.index_select(0, index));
          if (global_context) contexts.push_back(pc.context);
        }
        if (global_context) contexts.back() = contexts.back().expand({k, -1});
        targets.push_back(torch::tensor(target, torch::kLong));
        weights.push_back(torch::tensor(w, torch::kFloat));
        vocabularies.push_back(std::move(vocab));
        call_categories.push_back(u01(rng) < options.drop_category_prob ? "" : pc.spec->name);
      }
      // One projection for every point of the step, then each object's own candidate set.
      auto point_emb = (*head)->EmbedPoints(
          torch::cat(feats, 0), global_context ? torch::cat(contexts, 0) : torch::Tensor());
      torch::Tensor loss = torch::zeros({}, torch::kFloat);
      int64_t offset = 0;
      for (size_t o = 0; o < feats.size(); ++o) {
        const int64_t k = feats[o].size(0);
        // Whole-word features dropped for some names: the trigrams alone must name the part,
        // which is what an unseen word ("handles", "earcup") shares with the trained ones.
        std::vector<bool> trigrams_only(vocabularies[o].size());
        for (size_t n = 0; n < trigrams_only.size(); ++n) {
          trigrams_only[n] = u01(rng) < options.word_dropout_prob;
        }
        auto names =
            (*head)->EmbedNames(vocabularies[o], call_categories[o], [&](int n, FeatureKind kind) {
              return kind == FeatureKind::kTrigram || !trigrams_only[n];
            });
        auto scores = (*head)->Scores(point_emb.narrow(0, offset, k), names);
        offset += k;
        auto ce = torch::nn::functional::cross_entropy(
            scores, targets[o],
            torch::nn::functional::CrossEntropyFuncOptions().reduction(torch::kNone));
        loss = loss + (ce * weights[o]).sum() / weights[o].sum();
      }
      loss = loss / static_cast<double>(feats.size());
      optimizer.zero_grad();
      loss.backward();
      optimizer.step();
      const double value = loss.item<double>();
      if (step == 0) report.first_loss = value;
      recent.push_back(value);
      if (recent.size() > 50) recent.erase(recent.begin());
      if (options.log_every > 0 && ((step + 1) % options.log_every == 0 || step == 0)) {
        std::fprintf(stderr, "[grounding %d/%d] loss %.4f scale %.2f\n", step + 1, options.steps,
                     value, (*head)->scale());
      }
    }
    (*head)->eval();
    if (encoder != nullptr) {
      encoder->eval();
      extractor.UpdateFingerprint();
    }
    report.steps = options.steps;
    report.final_loss = std::accumulate(recent.begin(), recent.end(), 0.0) / recent.size();
    report.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return report;
  } catch (const c10::Error& e) {
    return absl::InternalError(absl::StrCat("grounding training: ", e.what_without_backtrace()));
  }
}

}  // namespace negrasp::grounding
