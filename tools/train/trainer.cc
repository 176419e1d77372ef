#include "tools/train/trainer.h"

#include <ATen/CPUGeneratorImpl.h>
#include <torch/torch.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "common/hand/shadow_hand.h"
#include "common/model/modules.h"
#include "common/ontology/ontology.h"
#include "common/random/random.h"
#include "common/status/status_macros.h"

namespace negrasp::train {
namespace {

using model::kGraspDim;
using model::kNumSlots;
using model::kSlotDim;
using model::kStateDim;
namespace F = torch::nn::functional;

absl::Status TorchError(const char* what, const c10::Error& e) {
  return absl::InternalError(absl::StrCat(what, ": ", e.what_without_backtrace()));
}

// Seeds of step s are derived from (seed, s, stream) so any step can be replayed alone.
uint64_t Mix(uint64_t seed, uint64_t step, uint64_t stream) {
  return random::SplitMixFinalize(seed * random::kSplitMixGamma + step * random::kSplitMixMul1 +
                                  stream + 1);
}

std::string FormatDuration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const int s = static_cast<int>(seconds + 0.5);
  if (s >= 3600) return absl::StrFormat("%dh%02dm", s / 3600, (s / 60) % 60);
  return absl::StrFormat("%dm%02ds", s / 60, s % 60);
}

}  // namespace

struct Trainer::Optim {
  std::unique_ptr<torch::optim::AdamW> adamw;
};

Trainer::Trainer(const dataset::Dataset& data) : data_(data) {}
Trainer::~Trainer() = default;

model::StateStats ComputeStateStats(const dataset::Dataset& data,
                                    const std::vector<int>& grasp_indices) {
  std::array<double, kStateDim> sum{}, sq{}, count{};
  for (int gi : grasp_indices) {
    const auto& g = data.grasps[gi];
    for (int d = 0; d < kGraspDim; ++d) {
      sum[d] += g.pose[d];
      sq[d] += double(g.pose[d]) * g.pose[d];
      count[d] += 1;
    }
    for (int s = 0; s < kNumSlots; ++s) {
      const auto& c = g.contacts[s];
      const int occ = model::OccupancyDim(s);
      sum[occ] += c.occupied;
      sq[occ] += double(c.occupied) * c.occupied;
      count[occ] += 1;
      if (c.occupied > 0.5f) {
        for (int a = 0; a < 3; ++a) {
          const int d = model::CoordinateDim(s, a);
          sum[d] += c.xyz[a];
          sq[d] += double(c.xyz[a]) * c.xyz[a];
          count[d] += 1;
        }
      }
    }
  }
  model::StateStats stats;
  for (int d = 0; d < kStateDim; ++d) {
    const double n = std::max(1.0, count[d]);
    const double mean = sum[d] / n;
    const double var = std::max(0.0, sq[d] / n - mean * mean);
    stats.mean[d] = static_cast<float>(mean);
    stats.std[d] = static_cast<float>(std::max(1e-3, std::sqrt(var)));
  }
  return stats;
}

std::vector<float> GraspState(const dataset::GraspRecord& grasp, const model::StateStats& stats) {
  std::vector<float> x(kStateDim);
  for (int d = 0; d < kGraspDim; ++d) x[d] = grasp.pose[d];
  for (int s = 0; s < kNumSlots; ++s) {
    const auto& c = grasp.contacts[s];
    const bool occ = c.occupied > 0.5f;
    for (int a = 0; a < 3; ++a) {
      const int d = model::CoordinateDim(s, a);
      x[d] = occ ? c.xyz[a] : stats.mean[d];
    }
    x[model::OccupancyDim(s)] = occ ? 1.f : 0.f;
  }
  return x;
}

absl::StatusOr<std::unique_ptr<Trainer>> Trainer::Create(const dataset::Dataset& data,
                                                         model::ModelConfig model,
                                                         model::TrainConfig train,
                                                         std::string out_dir, bool resume) {
  std::unique_ptr<Trainer> t(new Trainer(data));
  t->config_ = train;
  t->out_dir_ = std::move(out_dir);
  RETURN_IF_ERROR(t->Init(std::move(model), resume));
  return t;
}

absl::StatusOr<std::unique_ptr<Trainer>> Trainer::ForEvaluation(
    const dataset::Dataset& data, std::unique_ptr<model::GraspGenerator> generator) {
  std::unique_ptr<Trainer> t(new Trainer(data));
  t->generator_ = std::move(generator);
  RETURN_IF_ERROR(t->Init(t->generator_->config(), /*resume=*/false));
  RETURN_IF_ERROR(t->CacheGeometry());
  return t;
}

absl::Status Trainer::Init(model::ModelConfig model, bool resume) {
  if (data_.objects.empty()) return absl::FailedPreconditionError("dataset has no objects");
  // Global part vocabulary: the ontology's parts, then any unknown part the data names.
  std::map<std::string, int> part_id;
  for (const auto& cat : ontology::Categories()) {
    for (const auto& p : cat.parts) {
      if (part_id.emplace(p.name, static_cast<int>(part_vocab_.size())).second) {
        part_vocab_.push_back(p.name);
      }
    }
  }
  for (const auto& o : data_.objects) {
    for (const auto& p : o.part_names) {
      if (part_id.emplace(p, static_cast<int>(part_vocab_.size())).second) {
        part_vocab_.push_back(p);
      }
    }
  }
  // Positive instructions only: the generator never sees a negation (paper Sec. 3).
  std::vector<std::string> texts;
  train_by_object_.assign(data_.objects.size(), {});
  test_by_object_.assign(data_.objects.size(), {});
  std::vector<int> train_grasps;
  for (const auto& rec : data_.positives) {
    if (rec.kind != dataset::InstructionKind::kPositive) continue;
    if (rec.grasp_index < 0 || rec.grasp_index >= static_cast<int>(data_.grasps.size())) continue;
    const int obj = data_.ObjectIndex(data_.grasps[rec.grasp_index].object_id);
    if (obj < 0) continue;
    Example ex{obj, rec.grasp_index, rec.text};
    texts.push_back(rec.text);
    if (data_.objects[obj].split == dataset::Split::kTrain) {
      train_by_object_[obj].push_back(static_cast<int>(train_.size()));
      train_.push_back(std::move(ex));
      train_grasps.push_back(rec.grasp_index);
    } else {
      test_by_object_[obj].push_back(static_cast<int>(test_.size()));
      test_.push_back(std::move(ex));
    }
  }
  for (size_t o = 0; o < data_.objects.size(); ++o) {
    if (!train_by_object_[o].empty()) train_objects_.push_back(static_cast<int>(o));
    if (!test_by_object_[o].empty()) test_objects_.push_back(static_cast<int>(o));
  }
  if (train_.empty()) return absl::FailedPreconditionError("dataset has no training positives");

  try {
    const int n = model.point.num_points;
    const int64_t num_objects = static_cast<int64_t>(data_.objects.size());
    points_ = torch::zeros({num_objects, n, 3});
    part_labels_ = torch::zeros({num_objects, n}, torch::kLong);
    auto pa = points_.accessor<float, 3>();
    auto la = part_labels_.accessor<int64_t, 2>();
    for (int64_t o = 0; o < num_objects; ++o) {
      const auto& obj = data_.objects[o];
      if (obj.points.empty()) return absl::DataLossError("object " + obj.id + " has no points");
      auto idx = model::ResampleIndices(obj.points.size(), n);
      for (int i = 0; i < n; ++i) {
        for (int a = 0; a < 3; ++a) pa[o][i][a] = obj.points[idx[i]][a];
        const int label = obj.labels.empty() ? -1 : obj.labels[idx[i]];
        la[o][i] = label >= 0 && label < static_cast<int>(obj.part_names.size())
                       ? part_id[obj.part_names[label]]
                       : 0;
      }
    }
  } catch (const c10::Error& e) {
    return TorchError("preparing object points", e);
  }

  if (generator_) return absl::OkStatus();  // evaluation
  const bool have_checkpoint = resume && std::filesystem::exists(out_dir_ + "/config.json") &&
                               std::filesystem::exists(out_dir_ + "/trainer_state.json");
  if (have_checkpoint) {
    ASSIGN_OR_RETURN(generator_, model::GraspGenerator::Load(out_dir_));
    std::ifstream in(out_dir_ + "/trainer_state.json");
    nlohmann::json st;
    try {
      in >> st;
      step_ = st.at("step").get<int>();
      seg_accuracy_ = st.value("seg_accuracy", -1.0);
      train_seconds_ = st.value("train_seconds", 0.0);
    } catch (const nlohmann::json::exception& e) {
      return absl::DataLossError(absl::StrCat("trainer_state.json: ", e.what()));
    }
  } else {
    model.point.num_part_classes = static_cast<int>(part_vocab_.size());
    ASSIGN_OR_RETURN(generator_,
                     model::GraspGenerator::Create(model, model::Tokenizer::Build(texts),
                                                   ComputeStateStats(data_, train_grasps)));
  }
  optim_ = std::make_unique<Optim>();
  try {
    optim_->adamw = std::make_unique<torch::optim::AdamW>(
        generator_->TrainableParameters(),
        torch::optim::AdamWOptions(config_.lr).weight_decay(config_.weight_decay));
    if (have_checkpoint && std::filesystem::exists(out_dir_ + "/optimizer.pt")) {
      torch::load(*optim_->adamw, out_dir_ + "/optimizer.pt");
    }
  } catch (const c10::Error& e) {
    return TorchError("building the optimiser", e);
  }
  if (have_checkpoint) RETURN_IF_ERROR(CacheGeometry());
  return absl::OkStatus();
}

double Trainer::LearningRate(int step) const {
  // Linear warmup then cosine decay to 0 (paper Sec. 4.2: 1k warmup, cosine).
  const int warm = std::max(1, config_.warmup_steps);
  if (step < warm) return config_.lr * (step + 1) / warm;
  const double progress = std::min(1.0, double(step - warm) / std::max(1, config_.steps - warm));
  return config_.lr * 0.5 * (1.0 + std::cos(M_PI * progress));
}

absl::StatusOr<double> Trainer::PretrainPointEncoder() {
  model::PatchPointEncoderImpl* enc = generator_->point_encoder().builtin();
  if (enc == nullptr) return -1.0;  // TorchScript encoder: already trained elsewhere
  if (enc->config().num_part_classes <= 0) return -1.0;
  try {
    std::vector<int> train_objs, test_objs;
    for (size_t o = 0; o < data_.objects.size(); ++o) {
      (data_.objects[o].split == dataset::Split::kTrain ? train_objs : test_objs)
          .push_back(static_cast<int>(o));
    }
    enc->train(true);
    torch::optim::Adam adam(enc->parameters(), torch::optim::AdamOptions(config_.seg_lr));
    std::mt19937_64 rng(Mix(config_.seed, 0, 7));
    const auto start = std::chrono::steady_clock::now();
    for (int s = 0; s < config_.seg_steps; ++s) {
      std::vector<int64_t> pick;
      for (int i = 0; i < config_.seg_batch_objects; ++i) {
        pick.push_back(train_objs[rng() % train_objs.size()]);
      }
      auto idx = torch::tensor(pick, torch::kLong);
      auto pts = points_.index_select(0, idx);
      auto out = enc->forward(pts);
      auto logits = enc->SegmentationLogits(out.point_features);
      auto loss = F::cross_entropy(logits.reshape({-1, logits.size(-1)}),
                                   part_labels_.index_select(0, idx).reshape({-1}));
      adam.zero_grad();
      loss.backward();
      adam.step();
      if (config_.log_every > 0 &&
          ((s + 1) % config_.log_every == 0 || s + 1 == config_.seg_steps)) {
        const double el =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        std::fprintf(stderr, "[seg %d/%d] loss %.4f  %.1f steps/s\n", s + 1, config_.seg_steps,
                     loss.item<double>(), (s + 1) / std::max(1e-9, el));
      }
    }
    enc->train(false);
    // Point accuracy on the held-out objects.
    torch::NoGradGuard no_grad;
    int64_t correct = 0, total = 0;
    const auto& eval_objs = test_objs.empty() ? train_objs : test_objs;
    for (size_t i = 0; i < eval_objs.size(); i += 8) {
      std::vector<int64_t> pick;
      for (size_t j = i; j < std::min(eval_objs.size(), i + 8); ++j) pick.push_back(eval_objs[j]);
      auto idx = torch::tensor(pick, torch::kLong);
      auto out = enc->forward(points_.index_select(0, idx));
      auto pred = enc->SegmentationLogits(out.point_features).argmax(-1);
      correct += (pred == part_labels_.index_select(0, idx)).sum().item<int64_t>();
      total += pred.numel();
    }
    seg_accuracy_ = total ? double(correct) / total : 0.0;
    return seg_accuracy_;
  } catch (const c10::Error& e) {
    return TorchError("point encoder pretraining", e);
  }
}

absl::Status Trainer::UsePointEncoderFrom(const std::string& dir) {
  if (generator_->point_encoder().builtin() == nullptr) {
    return absl::FailedPreconditionError("the point encoder is not the builtin one");
  }
  RETURN_IF_ERROR(generator_->point_encoder().Load(dir + "/point_encoder.pt"));
  std::ifstream in(dir + "/trainer_state.json");
  nlohmann::json st = nlohmann::json::parse(in, nullptr, false);
  if (st.is_object()) seg_accuracy_ = st.value("seg_accuracy", -1.0);
  return CacheGeometry();
}

absl::Status Trainer::CacheGeometry() {
  std::vector<torch::Tensor> tokens;
  for (int64_t o = 0; o < points_.size(0); o += 16) {
    const int64_t n = std::min<int64_t>(16, points_.size(0) - o);
    ASSIGN_OR_RETURN(model::PointEncoding enc,
                     generator_->point_encoder().Encode(points_.narrow(0, o, n)));
    tokens.push_back(torch::cat({enc.tokens, enc.centers}, -1));  // DiT geometry rows
  }
  try {
    geometry_ = torch::cat(tokens, 0).contiguous();
  } catch (const c10::Error& e) {
    return TorchError("caching geometry", e);
  }
  return absl::OkStatus();
}

absl::StatusOr<Batch> Trainer::MakeBatch(bool test_split, int size, uint64_t seed) const {
  const auto& objs = test_split ? test_objects_ : train_objects_;
  const auto& by_obj = test_split ? test_by_object_ : train_by_object_;
  const auto& examples = test_split ? test_ : train_;
  if (objs.empty()) return absl::FailedPreconditionError("no examples in this split");
  std::mt19937_64 rng(seed);
  Batch b;
  const int per = std::max(1, config_.grasps_per_object);
  std::map<int, int> slot_of_object;
  std::vector<int64_t> obj_of_row;
  while (static_cast<int>(b.examples.size()) < size) {
    const int o = objs[rng() % objs.size()];
    for (int k = 0; k < per && static_cast<int>(b.examples.size()) < size; ++k) {
      const auto& ids = by_obj[o];
      b.examples.push_back(ids[rng() % ids.size()]);
    }
  }
  const int64_t n = static_cast<int64_t>(b.examples.size());
  std::vector<float> x(n * kStateDim), occ(n * kNumSlots);
  std::vector<int64_t> links(n * kNumSlots);
  for (int64_t i = 0; i < n; ++i) {
    const Example& ex = examples[b.examples[i]];
    const auto& g = data_.grasps[ex.grasp];
    auto state = GraspState(g, generator_->stats());
    for (int d = 0; d < kStateDim; ++d) {
      x[i * kStateDim + d] = (state[d] - generator_->stats().mean[d]) / generator_->stats().std[d];
    }
    for (int s = 0; s < kNumSlots; ++s) {
      const bool o = g.contacts[s].occupied > 0.5f;
      occ[i * kNumSlots + s] = o ? 1.f : 0.f;
      const int link = g.contacts[s].link;
      links[i * kNumSlots + s] =
          (o && link >= 0 && link < model::kNoLinkClass) ? link : model::kNoLinkClass;
    }
    auto [it, inserted] = slot_of_object.emplace(ex.object, static_cast<int>(b.objects.size()));
    if (inserted) b.objects.push_back(ex.object);
    obj_of_row.push_back(it->second);
    b.texts.push_back(ex.text);
  }
  try {
    b.x1 = torch::from_blob(x.data(), {n, kStateDim}, torch::kFloat).clone();
    b.occupied = torch::from_blob(occ.data(), {n, kNumSlots}, torch::kFloat).clone();
    b.links = torch::from_blob(links.data(), {n, kNumSlots}, torch::kLong).clone();
    b.object_of_row = torch::tensor(obj_of_row, torch::kLong);
  } catch (const c10::Error& e) {
    return TorchError("making a batch", e);
  }
  return b;
}

Trainer::PhysicsTerms Trainer::PhysicsLosses(const Batch& batch, const torch::Tensor& x1_hat,
                                             const torch::Tensor& t) const {
  constexpr double kMmPerM = 1000.0;
  const hand::ShadowHandModel& hand = hand::ShadowHandModel::Default();
  const model::StateStats& stats = generator_->stats();
  const torch::Tensor mean =
      torch::from_blob(const_cast<float*>(stats.mean.data()), {kStateDim}, torch::kFloat);
  const torch::Tensor std =
      torch::from_blob(const_cast<float*>(stats.std.data()), {kStateDim}, torch::kFloat);
  const torch::Tensor x = x1_hat * std + mean;  // metres / radians
  const int64_t b = x.size(0);
  const torch::Tensor pose = x.narrow(1, 0, kGraspDim);
  const torch::Tensor slots = x.narrow(1, kGraspDim, kNumSlots * kSlotDim)
                                  .reshape({b, kNumSlots, kSlotDim})
                                  .narrow(2, 0, 3);
  const torch::Tensor frames = hand.LinkTransforms(pose);

  // Each row's object points, strided down to physics_points.
  const torch::Tensor objects =
      torch::tensor(std::vector<int64_t>(batch.objects.begin(), batch.objects.end()), torch::kLong);
  const int64_t n = points_.size(1);
  const int64_t stride = std::max<int64_t>(1, n / std::max(1, config_.physics_points));
  const torch::Tensor cloud =
      points_.index_select(0, objects).index_select(0, batch.object_of_row).slice(1, 0, n, stride);
  const torch::Tensor row_weight = t / t.sum().clamp_min(1e-6);

  PhysicsTerms out;
  const torch::Tensor depth =
      torch::relu(-std::get<0>(hand.ShapeSignedDistances(frames, cloud).min(-1)));
  out.penetration_mm = kMmPerM * (depth.mean(-1) * row_weight).sum();

  // Slots: distance to the named link's shapes (min over that link's shapes) and to the object.
  const auto& shapes = hand.CollisionShapes();
  std::vector<int64_t> shape_link(shapes.size());
  for (size_t k = 0; k < shapes.size(); ++k) shape_link[k] = shapes[k].link;
  const torch::Tensor shape_links = torch::tensor(shape_link, torch::kLong);  // [K]
  const torch::Tensor slot_sd = hand.ShapeSignedDistances(frames, slots);     // [B, 8, K]
  const torch::Tensor named = batch.links.unsqueeze(-1) == shape_links.view({1, 1, -1});
  constexpr double kFar_m = 1.0;  // shapes of other links never win the min
  const torch::Tensor link_distance =
      std::get<0>(torch::where(named, slot_sd.abs(), torch::full_like(slot_sd, kFar_m)).min(-1));
  const torch::Tensor object_distance = std::get<0>(torch::cdist(slots, cloud).min(-1));  // [B, 8]
  const torch::Tensor occupied = batch.occupied * row_weight.unsqueeze(1);
  const torch::Tensor norm = occupied.sum().clamp_min(1e-6);
  out.slot_link_mm = kMmPerM * (link_distance * occupied).sum() / norm;
  out.slot_object_mm = kMmPerM * (object_distance * occupied).sum() / norm;
  return out;
}

absl::StatusOr<Losses> Trainer::Loss(const Batch& batch, uint64_t seed, torch::Tensor* total,
                                     bool drop_text, double physics_scale) const {
  if (!geometry_.defined()) return absl::FailedPreconditionError("geometry not cached");
  try {
    const int64_t b = batch.x1.size(0);
    auto gen = at::make_generator<at::CPUGeneratorImpl>(seed);
    auto x0 = torch::randn({b, kStateDim}, gen, torch::kFloat);
    auto t = torch::rand({b}, gen, torch::kFloat);
    auto drop = torch::rand({b}, gen, torch::kFloat) < (drop_text ? config_.text_dropout : 0.0);
    auto tt = t.unsqueeze(1);
    auto xt = (1 - tt) * x0 + tt * batch.x1;  // rectified path
    auto target = batch.x1 - x0;
    torch::Tensor valid;
    ASSIGN_OR_RETURN(torch::Tensor text, generator_->EncodeTexts(batch.texts, &valid));
    auto geo = geometry_.index_select(
        0, torch::tensor(std::vector<int64_t>(batch.objects.begin(), batch.objects.end()),
                         torch::kLong));
    auto out = generator_->dit().forward(xt, t, text, valid, drop, geo, batch.object_of_row);
    auto v = out.velocity;
    auto grasp = F::mse_loss(v.narrow(1, 0, kGraspDim), target.narrow(1, 0, kGraspDim));
    auto vc = v.narrow(1, kGraspDim, kNumSlots * kSlotDim).reshape({b, kNumSlots, kSlotDim});
    auto tc = target.narrow(1, kGraspDim, kNumSlots * kSlotDim).reshape({b, kNumSlots, kSlotDim});
    auto mask = batch.occupied.unsqueeze(-1);
    auto coord = ((vc.narrow(2, 0, 3) - tc.narrow(2, 0, 3)).pow(2) * mask).sum() /
                 (mask.sum() * 3).clamp_min(1.0);
    auto occ = F::mse_loss(vc.select(2, 3), tc.select(2, 3));
    auto logits = out.link_logits.reshape({-1, model::kNumLinkClasses});
    auto link = F::cross_entropy(logits, batch.links.reshape({-1}));
    auto loss = config_.w_grasp * grasp + config_.w_coord * coord + config_.w_occ * occ +
                config_.w_link * link;
    Losses l;
    if (config_.w_penetration > 0 || config_.w_slot_link > 0 || config_.w_slot_object > 0) {
      const PhysicsTerms p = PhysicsLosses(batch, xt + (1 - tt) * v, t);
      loss = loss + physics_scale * (config_.w_penetration * p.penetration_mm +
                                     config_.w_slot_link * p.slot_link_mm +
                                     config_.w_slot_object * p.slot_object_mm);
      l.penetration_mm = p.penetration_mm.item<double>();
      l.slot_link_mm = p.slot_link_mm.item<double>();
      l.slot_object_mm = p.slot_object_mm.item<double>();
    }
    l.total = loss.item<double>();
    l.grasp = grasp.item<double>();
    l.coord = coord.item<double>();
    l.occ = occ.item<double>();
    l.link = link.item<double>();
    auto correct = (logits.argmax(-1) == batch.links.reshape({-1})).to(torch::kFloat);
    l.link_accuracy = correct.mean().item<double>();
    auto occ_flat = batch.occupied.reshape({-1});
    const double n_occ = occ_flat.sum().item<double>();
    l.occupied_link_accuracy = n_occ > 0 ? (correct * occ_flat).sum().item<double>() / n_occ : 0;
    if (total) *total = loss;
    return l;
  } catch (const c10::Error& e) {
    return TorchError("loss", e);
  }
}

absl::StatusOr<Losses> Trainer::Step(const Batch& batch, uint64_t seed) {
  if (!optim_) return absl::FailedPreconditionError("trainer has no optimiser");
  try {
    generator_->SetTraining(true);
    for (auto& group : optim_->adamw->param_groups()) {
      static_cast<torch::optim::AdamWOptions&>(group.options()).lr(LearningRate(step_));
    }
    torch::Tensor total;
    const double physics_scale =
        std::min(1.0, static_cast<double>(step_) / std::max(1, config_.physics_warmup_steps));
    ASSIGN_OR_RETURN(Losses l, Loss(batch, seed, &total, /*drop_text=*/true, physics_scale));
    optim_->adamw->zero_grad();
    total.backward();
    torch::nn::utils::clip_grad_norm_(generator_->TrainableParameters(), config_.grad_clip);
    optim_->adamw->step();
    generator_->SetTraining(false);
    ++step_;
    return l;
  } catch (const c10::Error& e) {
    return TorchError("training step", e);
  }
}

absl::StatusOr<Losses> Trainer::Validate(int batches) const {
  torch::NoGradGuard no_grad;
  Losses sum;
  const bool has_test = !test_objects_.empty();
  for (int i = 0; i < batches; ++i) {
    ASSIGN_OR_RETURN(Batch b, MakeBatch(has_test, config_.batch_size, Mix(config_.seed, i, 99)));
    ASSIGN_OR_RETURN(Losses l, Loss(b, Mix(config_.seed, i, 98), nullptr, /*drop_text=*/false));
    sum.total += l.total / batches;
    sum.grasp += l.grasp / batches;
    sum.coord += l.coord / batches;
    sum.occ += l.occ / batches;
    sum.link += l.link / batches;
    sum.link_accuracy += l.link_accuracy / batches;
    sum.occupied_link_accuracy += l.occupied_link_accuracy / batches;
    sum.penetration_mm += l.penetration_mm / batches;
    sum.slot_link_mm += l.slot_link_mm / batches;
    sum.slot_object_mm += l.slot_object_mm / batches;
  }
  return sum;
}

absl::Status Trainer::SaveCheckpoint() const {
  nlohmann::json meta{{"step", step_},
                      {"train_config", config_.ToJson()},
                      {"seg_accuracy", seg_accuracy_},
                      {"train_seconds", train_seconds_},
                      {"part_vocabulary", part_vocab_},
                      {"train_examples", train_.size()},
                      {"test_examples", test_.size()}};
  RETURN_IF_ERROR(generator_->Save(out_dir_, meta));
  try {
    if (optim_) torch::save(*optim_->adamw, out_dir_ + "/optimizer.pt");
  } catch (const c10::Error& e) {
    return TorchError("saving the optimiser", e);
  }
  std::ofstream out(out_dir_ + "/trainer_state.json");
  out << nlohmann::json{{"step", step_},
                        {"seg_accuracy", seg_accuracy_},
                        {"train_seconds", train_seconds_}}
             .dump()
      << "\n";
  if (!out) return absl::DataLossError("cannot write trainer_state.json");
  return absl::OkStatus();
}

absl::Status Trainer::Run() {
  const bool tty = isatty(fileno(stderr));
  if (!geometry_.defined()) {
    ASSIGN_OR_RETURN(double acc, PretrainPointEncoder());
    std::fprintf(stderr, "point encoder: held-out part-segmentation accuracy %.3f\n", acc);
    RETURN_IF_ERROR(CacheGeometry());
  }
  std::fprintf(stderr,
               "training %s: %lld trainable parameters, %zu train / %zu test examples, "
               "from step %d to %d\n",
               generator_->config().name.c_str(),
               static_cast<long long>(generator_->NumParameters()), train_.size(), test_.size(),
               step_, config_.steps);
  auto start = std::chrono::steady_clock::now();
  const int first = step_;
  const double seconds_before = train_seconds_;
  Losses running;
  int running_n = 0;
  while (step_ < config_.steps) {
    ASSIGN_OR_RETURN(Batch b, MakeBatch(false, config_.batch_size, Mix(config_.seed, step_, 1)));
    ASSIGN_OR_RETURN(Losses l, Step(b, Mix(config_.seed, step_, 2)));
    running.total += l.total;
    running.grasp += l.grasp;
    running.coord += l.coord;
    running.occ += l.occ;
    running.link += l.link;
    ++running_n;
    const double el =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    train_seconds_ = seconds_before + el;
    if (time_budget_s_ > 0 && step_ - first == 40) {
      const int affordable = first + static_cast<int>(40.0 / el * (time_budget_s_ - el)) + 40;
      if (affordable < config_.steps) {
        std::fprintf(stderr, "time budget %.0f s at %.2f steps/s: training %d steps, not %d\n",
                     time_budget_s_, 40.0 / el, affordable, config_.steps);
        config_.steps = std::max(step_ + 1, affordable);
      }
    }
    const bool log =
        config_.log_every > 0 && (step_ % config_.log_every == 0 || step_ == config_.steps);
    if (log) {
      const double rate = (step_ - first) / std::max(1e-9, el);
      const double n = std::max(1, running_n);
      std::fprintf(stderr,
                   "%sstep %d/%d | loss %.4f (grasp %.4f coord %.4f occ %.4f link %.4f) | "
                   "lr %.2e | %.2f steps/s | ETA %s%s",
                   tty ? "\r" : "", step_, config_.steps, running.total / n, running.grasp / n,
                   running.coord / n, running.occ / n, running.link / n, LearningRate(step_ - 1),
                   rate, FormatDuration((config_.steps - step_) / std::max(1e-9, rate)).c_str(),
                   tty ? "   " : "\n");
      running = Losses{};
      running_n = 0;
    }
    if (config_.val_every > 0 && (step_ % config_.val_every == 0 || step_ == config_.steps)) {
      ASSIGN_OR_RETURN(Losses v, Validate(config_.val_batches));
      std::fprintf(stderr,
                   "%s[val step %d] loss %.4f (grasp %.4f coord %.4f occ %.4f link %.4f) "
                   "link acc %.3f (occupied %.3f) | x1_hat penetration %.2f mm, slot-link "
                   "%.2f mm, slot-object %.2f mm\n",
                   tty ? "\n" : "", step_, v.total, v.grasp, v.coord, v.occ, v.link,
                   v.link_accuracy, v.occupied_link_accuracy, v.penetration_mm, v.slot_link_mm,
                   v.slot_object_mm);
    }
    if (config_.checkpoint_every > 0 && step_ % config_.checkpoint_every == 0) {
      RETURN_IF_ERROR(SaveCheckpoint());
    }
  }
  if (tty) std::fprintf(stderr, "\n");
  return SaveCheckpoint();
}

}  // namespace negrasp::train
