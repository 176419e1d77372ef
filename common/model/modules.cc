#include "common/model/modules.h"

#include <cmath>

namespace negrasp::model {
namespace {

namespace F = torch::nn::functional;
using torch::indexing::Slice;

constexpr float kMaskValue = -1e9f;  // finite, so a fully masked row cannot produce NaN

// Gathers rows of `table` [B, M, C] by per-batch indices `idx` [B, ...] -> [B, ..., C].
torch::Tensor BatchGather(const torch::Tensor& table, const torch::Tensor& idx) {
  const int64_t b = table.size(0), m = table.size(1), c = table.size(2);
  auto offsets = torch::arange(b, idx.options()).mul(m);
  std::vector<int64_t> view_shape(idx.dim(), 1);
  view_shape[0] = b;
  auto flat_idx = (idx + offsets.view(view_shape)).reshape({-1});
  auto out_shape = idx.sizes().vec();
  out_shape.push_back(c);
  return table.reshape({b * m, c}).index_select(0, flat_idx).view(out_shape);
}

void XavierInit(torch::nn::Module& module) {
  torch::NoGradGuard no_grad;
  for (auto& child : module.modules(/*include_self=*/false)) {
    if (auto* linear = child->as<torch::nn::Linear>()) {
      torch::nn::init::xavier_uniform_(linear->weight);
      if (linear->bias.defined()) linear->bias.zero_();
    }
  }
}

void ZeroLinear(torch::nn::Linear& linear) {
  torch::NoGradGuard no_grad;
  linear->weight.zero_();
  if (linear->bias.defined()) linear->bias.zero_();
}

torch::nn::LayerNorm PlainLayerNorm(int dim) {
  return torch::nn::LayerNorm(
      torch::nn::LayerNormOptions({dim}).elementwise_affine(false).eps(1e-6));
}

// x * (1 + scale) + shift, shift/scale [B or 1, W] broadcast over tokens (DiT's modulate).
torch::Tensor Modulate(const torch::Tensor& x, const torch::Tensor& shift,
                       const torch::Tensor& scale) {
  return torch::addcmul(shift.unsqueeze(1), x, scale.unsqueeze(1) + 1.0);
}

}  // namespace

// ---------------------------------------------------------------------------------------------
EncoderBlockImpl::EncoderBlockImpl(int dim, int heads) : dim_(dim), heads_(heads) {
  ln1_ = register_module("ln1", torch::nn::LayerNorm(torch::nn::LayerNormOptions({dim})));
  ln2_ = register_module("ln2", torch::nn::LayerNorm(torch::nn::LayerNormOptions({dim})));
  qkv_ = register_module("qkv", torch::nn::Linear(dim, 3 * dim));
  out_ = register_module("out", torch::nn::Linear(dim, dim));
  fc1_ = register_module("fc1", torch::nn::Linear(dim, 4 * dim));
  fc2_ = register_module("fc2", torch::nn::Linear(4 * dim, dim));
}

torch::Tensor EncoderBlockImpl::forward(const torch::Tensor& x, const torch::Tensor& valid) {
  const int64_t b = x.size(0), l = x.size(1), dh = dim_ / heads_;
  auto qkv = qkv_(ln1_(x)).view({b, l, 3, heads_, dh}).permute({2, 0, 3, 1, 4});
  auto q = qkv[0], k = qkv[1], v = qkv[2];
  auto scores = torch::matmul(q, k.transpose(-2, -1)) * (1.0 / std::sqrt(double(dh)));
  if (valid.defined()) {
    scores = scores.masked_fill(valid.logical_not().view({b, 1, 1, l}), kMaskValue);
  }
  auto o = torch::matmul(scores.softmax(-1), v).permute({0, 2, 1, 3}).reshape({b, l, dim_});
  auto h = x + out_(o);
  return h + fc2_(F::gelu(fc1_(ln2_(h))));
}

// ---------------------------------------------------------------------------------------------
PatchGroups GroupPatches(const torch::Tensor& points, int num_patches, int k) {
  torch::NoGradGuard no_grad;
  const int64_t b = points.size(0), p = points.size(1);
  const int64_t m = std::min<int64_t>(num_patches, p);
  const int64_t kk = std::min<int64_t>(k, p);
  auto centroid = points.mean(1, /*keepdim=*/true);
  auto current = (points - centroid).pow(2).sum(-1).argmax(1);  // [B]
  auto min_dist = torch::full({b, p}, std::numeric_limits<float>::infinity(), points.options());
  auto chosen = torch::empty({b, m}, current.options());
  for (int64_t i = 0; i < m; ++i) {
    chosen.select(1, i).copy_(current);
    auto c = points.gather(1, current.view({b, 1, 1}).expand({b, 1, 3}));
    min_dist = torch::minimum(min_dist, (points - c).pow(2).sum(-1));
    current = min_dist.argmax(1);
  }
  PatchGroups g;
  g.centers = points.gather(1, chosen.unsqueeze(-1).expand({b, m, 3}));
  auto d_cp = torch::cdist(g.centers, points);  // [B, M, P]
  g.neighbours = std::get<1>(d_cp.topk(kk, /*dim=*/-1, /*largest=*/false));
  const int64_t ni = std::min<int64_t>(3, m);
  auto top = d_cp.transpose(1, 2).topk(ni, -1, /*largest=*/false);  // [B, P, ni]
  auto w = 1.0 / (std::get<0>(top) + 1e-4);
  g.interp_w = w / w.sum(-1, /*keepdim=*/true);
  g.interp_idx = std::get<1>(top);
  return g;
}

PatchPointEncoderImpl::PatchPointEncoderImpl(const PointEncoderConfig& config) : config_(config) {
  const int w = config.width, half = std::max(8, w / 2);
  local_mlp_ = register_module("local_mlp",
                               torch::nn::Sequential(torch::nn::Linear(3, half), torch::nn::GELU(),
                                                     torch::nn::Linear(half, w)));
  center_mlp_ = register_module(
      "center_mlp",
      torch::nn::Sequential(torch::nn::Linear(3, w), torch::nn::GELU(), torch::nn::Linear(w, w)));
  for (int i = 0; i < config.layers; ++i) {
    blocks_.push_back(register_module("block" + std::to_string(i), EncoderBlock(w, config.heads)));
  }
  final_ln_ = register_module("final_ln", torch::nn::LayerNorm(torch::nn::LayerNormOptions({w})));
  point_mlp_ = register_module("point_mlp",
                               torch::nn::Sequential(torch::nn::Linear(3, half), torch::nn::GELU(),
                                                     torch::nn::Linear(half, half)));
  fuse_mlp_ = register_module(
      "fuse_mlp", torch::nn::Sequential(torch::nn::Linear(half + w, w), torch::nn::GELU(),
                                        torch::nn::Linear(w, config.point_feature_dim)));
  if (config.num_part_classes > 0) {
    seg_head_ = register_module(
        "seg_head", torch::nn::Linear(config.point_feature_dim, config.num_part_classes));
  }
}

PointEncoderOutput PatchPointEncoderImpl::forward(const torch::Tensor& points) {
  return Forward(points, GroupPatches(points, config_.num_patches, config_.patch_k));
}

PointEncoderOutput PatchPointEncoderImpl::Forward(const torch::Tensor& points,
                                                  const PatchGroups& groups) {
  // Mini-PointNet over each patch's offsets from its centre, max-pooled (local shape), plus an
  // embedding of the centre itself (where the patch is, needed to read contact coordinates).
  auto local = BatchGather(points, groups.neighbours) - groups.centers.unsqueeze(2);
  auto local_feat = std::get<0>(local_mlp_->forward(local * kLocalCoordinateScale).max(2));
  auto tokens = local_feat + center_mlp_->forward(groups.centers * kCoordinateScale);
  for (auto& block : blocks_) tokens = block(tokens, torch::Tensor());
  tokens = final_ln_(tokens);
  // Per-point features: the point's own embedding fused with its 3 nearest patch tokens.
  auto interp = (BatchGather(tokens, groups.interp_idx) * groups.interp_w.unsqueeze(-1)).sum(2);
  auto own = point_mlp_->forward(points * kCoordinateScale);
  PointEncoderOutput out;
  out.tokens = tokens;
  out.centers = groups.centers;
  out.point_features = fuse_mlp_->forward(torch::cat({own, interp}, -1));
  return out;
}

torch::Tensor PatchPointEncoderImpl::SegmentationLogits(const torch::Tensor& point_features) {
  TORCH_CHECK(!seg_head_.is_empty(), "point encoder has no segmentation head");
  return seg_head_(point_features);
}

// ---------------------------------------------------------------------------------------------
TextTransformerImpl::TextTransformerImpl(const TextEncoderConfig& config) : config_(config) {
  TORCH_CHECK(config.vocab_size > 0, "text encoder needs vocab_size > 0");
  embed_ = register_module("embed", torch::nn::Embedding(config.vocab_size, config.width));
  position_ = register_module("position", torch::nn::Embedding(config.max_tokens, config.width));
  for (int i = 0; i < config.layers; ++i) {
    blocks_.push_back(
        register_module("block" + std::to_string(i), EncoderBlock(config.width, config.heads)));
  }
  final_ln_ = register_module("final_ln",
                              torch::nn::LayerNorm(torch::nn::LayerNormOptions({config.width})));
  torch::NoGradGuard no_grad;
  embed_->weight.normal_(0, 0.02);
  position_->weight.normal_(0, 0.02);
}

torch::Tensor TextTransformerImpl::forward(const torch::Tensor& ids, const torch::Tensor& valid) {
  const int64_t t = ids.size(1);
  TORCH_CHECK(t <= config_.max_tokens, "text longer than max_tokens");
  auto h = embed_(ids) + position_(torch::arange(t, ids.options())).unsqueeze(0);
  for (auto& block : blocks_) h = block(h, valid);
  return final_ln_(h);
}

// ---------------------------------------------------------------------------------------------
DiTBlockImpl::DiTBlockImpl(int width, int heads, int mlp_ratio) : width_(width), heads_(heads) {
  ln1_ = register_module("ln1", PlainLayerNorm(width));
  ln2_ = register_module("ln2", PlainLayerNorm(width));
  ln3_ = register_module("ln3", PlainLayerNorm(width));
  ada_ = register_module("ada", torch::nn::Linear(width, 9 * width));
  qkv_ = register_module("qkv", torch::nn::Linear(width, 3 * width));
  self_out_ = register_module("self_out", torch::nn::Linear(width, width));
  q_ = register_module("q", torch::nn::Linear(width, width));
  kv_ = register_module("kv", torch::nn::Linear(width, 2 * width));
  cross_out_ = register_module("cross_out", torch::nn::Linear(width, width));
  fc1_ = register_module("fc1", torch::nn::Linear(width, mlp_ratio * width));
  fc2_ = register_module("fc2", torch::nn::Linear(mlp_ratio * width, width));
}

torch::Tensor DiTBlockImpl::Modulation(const torch::Tensor& c) {
  return ada_(F::silu(c)).view({c.size(0), 9, width_});
}

std::pair<torch::Tensor, torch::Tensor> DiTBlockImpl::MemoryKV(const torch::Tensor& memory) {
  const int64_t b = memory.size(0), l = memory.size(1), dh = width_ / heads_;
  auto kv = kv_(memory).view({b, l, 2, heads_, dh}).permute({2, 0, 3, 1, 4});
  return {kv[0].contiguous(), kv[1].contiguous()};
}

torch::Tensor DiTBlockImpl::SelfAttention(const torch::Tensor& h) {
  const int64_t b = h.size(0), l = h.size(1), dh = width_ / heads_;
  auto qkv = qkv_(h).view({b, l, 3, heads_, dh}).permute({2, 0, 3, 1, 4});
  auto scores = torch::matmul(qkv[0], qkv[1].transpose(-2, -1)) * (1.0 / std::sqrt(double(dh)));
  auto o = torch::matmul(scores.softmax(-1), qkv[2]).permute({0, 2, 1, 3}).reshape({b, l, width_});
  return self_out_(o);
}

torch::Tensor DiTBlockImpl::ForwardBatched(const torch::Tensor& x, const torch::Tensor& mod,
                                           const torch::Tensor& k, const torch::Tensor& v,
                                           const torch::Tensor& valid) {
  auto m = [&](int i) { return mod.select(1, i); };
  const int64_t b = x.size(0), l = x.size(1), dh = width_ / heads_;
  auto h = x + m(2).unsqueeze(1) * SelfAttention(Modulate(ln1_(x), m(0), m(1)));
  auto q = q_(Modulate(ln2_(h), m(3), m(4))).view({b, l, heads_, dh}).permute({0, 2, 1, 3});
  auto scores = torch::matmul(q, k.transpose(-2, -1)) * (1.0 / std::sqrt(double(dh)));
  scores = scores.masked_fill(valid.logical_not().view({b, 1, 1, -1}), kMaskValue);
  auto o = torch::matmul(scores.softmax(-1), v).permute({0, 2, 1, 3}).reshape({b, l, width_});
  h = h + m(5).unsqueeze(1) * cross_out_(o);
  return h + m(8).unsqueeze(1) * fc2_(F::gelu(fc1_(Modulate(ln3_(h), m(6), m(7)))));
}

torch::Tensor DiTBlockImpl::ForwardCached(
    const torch::Tensor& x, const torch::Tensor& mod, const CachedMemory& memory, int block,
    const std::vector<std::pair<int, torch::Tensor>>& groups) {
  auto m = [&](int i) { return mod.select(1, i); };
  const int64_t n = x.size(0), l = x.size(1), dh = width_ / heads_;
  auto h = x + m(2).unsqueeze(1) * SelfAttention(Modulate(ln1_(x), m(0), m(1)));
  // Queries pre-scaled; all particles of a prompt are folded into the query axis so they share
  // the prompt's one contiguous K/V (docs/design.md, Sampler speed).
  auto q = q_(Modulate(ln2_(h), m(3), m(4))) * (1.0 / std::sqrt(double(dh)));
  torch::Tensor o;
  for (const auto& [prompt, rows] : groups) {
    const PromptMemory& pm = memory.prompts[prompt];
    auto qp = rows.defined() ? q.index_select(0, rows) : q;
    const int64_t np = qp.size(0);
    auto qh = qp.reshape({np * l, heads_, dh}).transpose(0, 1).contiguous();  // [H, n·9, dh]
    auto attn = torch::bmm(qh, pm.keys_t[block]).softmax(-1);                 // [H, n·9, L]
    auto op = torch::bmm(attn, pm.values[block]).transpose(0, 1).reshape({np, l, width_});
    if (!rows.defined()) {
      o = op;
    } else {
      if (!o.defined()) o = torch::empty({n, l, width_}, q.options());
      o.index_copy_(0, rows, op);
    }
  }
  h = h + m(5).unsqueeze(1) * cross_out_(o);
  return h + m(8).unsqueeze(1) * fc2_(F::gelu(fc1_(Modulate(ln3_(h), m(6), m(7)))));
}

// ---------------------------------------------------------------------------------------------
FlowDiTImpl::FlowDiTImpl(const ModelConfig& config, int text_dim, int geometry_dim)
    : config_(config) {
  const int w = config.width;
  in_grasp_ = register_module("in_grasp", torch::nn::Linear(kGraspDim, w));
  in_slot_ = register_module("in_slot", torch::nn::Linear(kSlotDim, w));
  positions_ = register_parameter("positions", torch::zeros({kNumTokens, w}));
  time_mlp_ = register_module("time_mlp",
                              torch::nn::Sequential(torch::nn::Linear(config.time_frequency_dim, w),
                                                    torch::nn::SiLU(), torch::nn::Linear(w, w)));
  text_ln_ =
      register_module("text_ln", torch::nn::LayerNorm(torch::nn::LayerNormOptions({text_dim})));
  geo_ln_ =
      register_module("geo_ln", torch::nn::LayerNorm(torch::nn::LayerNormOptions({geometry_dim})));
  text_proj_ = register_module("text_proj", torch::nn::Linear(text_dim, w));
  geo_proj_ = register_module("geo_proj", torch::nn::Linear(geometry_dim, w));
  geo_pos_ = register_module(
      "geo_pos",
      torch::nn::Sequential(torch::nn::Linear(3, w), torch::nn::GELU(), torch::nn::Linear(w, w)));
  geometry_dim_ = geometry_dim;
  modality_ = register_parameter("modality", torch::zeros({2, w}));
  null_text_ = register_parameter("null_text", torch::zeros({1, w}));
  for (int i = 0; i < config.depth; ++i) {
    blocks_.push_back(
        register_module("block" + std::to_string(i), DiTBlock(w, config.heads, config.mlp_ratio)));
  }
  final_ln_ = register_module("final_ln", PlainLayerNorm(w));
  final_ada_ = register_module("final_ada", torch::nn::Linear(w, 2 * w));
  grasp_head_ = register_module("grasp_head", torch::nn::Linear(w, kGraspDim));
  contact_head_ = register_module("contact_head", torch::nn::Linear(w, kSlotDim));
  link_head_ = register_module("link_head", torch::nn::Linear(w, kNumLinkClasses));

  // DiT initialisation: Xavier linears; adaLN-zero (every modulation, hence every gate, starts
  // at zero so each block is the identity); zero regression heads so the untrained model outputs
  // exactly zero velocity. The link classifier keeps its default init (Appendix "Model").
  XavierInit(*this);
  torch::NoGradGuard no_grad;
  positions_.normal_(0, 0.02);
  modality_.normal_(0, 0.02);
  null_text_.normal_(0, 0.02);
  for (auto& child : time_mlp_->modules(false)) {
    if (auto* linear = child->as<torch::nn::Linear>()) linear->weight.normal_(0, 0.02);
  }
  for (auto& block : blocks_) ZeroLinear(block->ada_);
  ZeroLinear(final_ada_);
  ZeroLinear(grasp_head_);
  ZeroLinear(contact_head_);
  link_head_->reset_parameters();
}

torch::Tensor FlowDiTImpl::TimeEmbedding(const torch::Tensor& t) {
  // Sinusoidal features of 1000·t (DiT's timestep scale), then the 2-layer SiLU MLP.
  const int half = config_.time_frequency_dim / 2;
  auto freqs = torch::exp(torch::arange(half, t.options()) * (-std::log(10000.0) / half));
  auto args = (t * 1000.0).unsqueeze(1) * freqs.unsqueeze(0);
  return time_mlp_->forward(torch::cat({torch::cos(args), torch::sin(args)}, 1));
}

torch::Tensor FlowDiTImpl::GeometryMemory(const torch::Tensor& geometry) {
  TORCH_CHECK(geometry.size(-1) == geometry_dim_ + 3, "geometry rows must be token (",
              geometry_dim_, ") + centre (3), got ", geometry.size(-1));
  auto tokens = geometry.narrow(-1, 0, geometry_dim_);
  auto centers = geometry.narrow(-1, geometry_dim_, 3);
  return geo_proj_(geo_ln_(tokens)) + geo_pos_->forward(centers * kCoordinateScale) + modality_[1];
}

torch::Tensor FlowDiTImpl::EmbedState(const torch::Tensor& x) {
  const int64_t b = x.size(0);
  auto grasp = in_grasp_(x.index({Slice(), Slice(0, kGraspDim)})).unsqueeze(1);
  auto slots =
      in_slot_(x.index({Slice(), Slice(kGraspDim, kStateDim)}).reshape({b, kNumSlots, kSlotDim}));
  return torch::cat({grasp, slots}, 1) + positions_;
}

DiTOutput FlowDiTImpl::Heads(const torch::Tensor& h, const torch::Tensor& c) {
  auto fm = final_ada_(F::silu(c)).view({c.size(0), 2, config_.width});
  auto hn = Modulate(final_ln_(h), fm.select(1, 0), fm.select(1, 1));
  const int64_t b = h.size(0);
  auto slots = hn.index({Slice(), Slice(1, kNumTokens)});
  DiTOutput out;
  out.velocity = torch::cat(
      {grasp_head_(hn.select(1, 0)), contact_head_(slots).reshape({b, kNumSlots * kSlotDim})}, 1);
  out.link_logits = link_head_(slots);
  return out;
}

DiTOutput FlowDiTImpl::forward(const torch::Tensor& x, const torch::Tensor& t,
                               const torch::Tensor& text, const torch::Tensor& text_valid,
                               const torch::Tensor& drop_text, const torch::Tensor& geometry,
                               const torch::Tensor& object_of_row) {
  const int64_t b = x.size(0), tt = text.size(1);
  auto c = TimeEmbedding(t);
  auto h = EmbedState(x);
  // Text stream (LayerNorm + Linear + modality embedding); a dropped row's whole text stream is
  // replaced by the single null token (CFG training, p = 0.15).
  auto txt = text_proj_(text_ln_(text)) + modality_[0];
  auto first = (torch::arange(tt, text_valid.options().dtype(torch::kLong)) == 0).view({1, tt});
  auto drop = drop_text.view({b, 1});
  auto null_row = (null_text_ + modality_[0]).view({1, 1, -1});
  txt = torch::where((drop & first).unsqueeze(-1), null_row, txt);
  auto valid_text = torch::where(drop, first.expand({b, tt}), text_valid);
  auto geo = GeometryMemory(geometry);  // [U, M, W]
  auto valid =
      torch::cat({valid_text, torch::ones({b, geometry.size(1)}, valid_text.options())}, 1);
  for (auto& block : blocks_) {
    auto [kt, vt] = block->MemoryKV(txt);
    auto [kg, vg] = block->MemoryKV(geo);  // once per distinct object, then shared by rows
    auto k = torch::cat({kt, kg.index_select(0, object_of_row)}, 2);
    auto v = torch::cat({vt, vg.index_select(0, object_of_row)}, 2);
    h = block->ForwardBatched(h, block->Modulation(c), k, v, valid);
  }
  return Heads(h, c);
}

CachedMemory FlowDiTImpl::PrepareMemory(const torch::Tensor& geometry,
                                        const std::vector<torch::Tensor>& texts) {
  auto geo = GeometryMemory(geometry).unsqueeze(0);  // [1, M, W]
  std::vector<torch::Tensor> txts;
  for (const auto& text : texts) {
    txts.push_back(text.defined() ? (text_proj_(text_ln_(text)) + modality_[0]).unsqueeze(0)
                                  : (null_text_ + modality_[0]).unsqueeze(0));
  }
  CachedMemory memory;
  memory.prompts.resize(texts.size());
  for (auto& block : blocks_) {
    auto [kg, vg] = block->MemoryKV(geo);  // geometry K/V once per request
    for (size_t p = 0; p < txts.size(); ++p) {
      auto [kt, vt] = block->MemoryKV(txts[p]);
      auto k = torch::cat({kt, kg}, 2)[0];  // [H, L, dh]
      memory.prompts[p].keys_t.push_back(k.transpose(1, 2).contiguous());
      memory.prompts[p].values.push_back(torch::cat({vt, vg}, 2)[0].contiguous());
      memory.prompts[p].length = static_cast<int>(k.size(1));
    }
  }
  return memory;
}

std::vector<std::pair<int, torch::Tensor>> FlowDiTImpl::PromptGroups(
    int64_t n, const CachedMemory& memory, const std::vector<int>& prompt_of_row) {
  TORCH_CHECK(static_cast<int64_t>(prompt_of_row.size()) == n, "prompt_of_row has ",
              prompt_of_row.size(), " entries for ", n, " rows");
  std::vector<std::vector<int64_t>> rows(memory.prompts.size());
  for (int64_t i = 0; i < n; ++i) {
    const int p = prompt_of_row[i];
    TORCH_CHECK(p >= 0 && p < static_cast<int>(memory.prompts.size()), "prompt id ", p,
                " out of range");
    rows[p].push_back(i);
  }
  std::vector<std::pair<int, torch::Tensor>> groups;
  for (size_t p = 0; p < rows.size(); ++p) {
    if (rows[p].empty()) continue;
    if (static_cast<int64_t>(rows[p].size()) == n) {
      groups.emplace_back(static_cast<int>(p), torch::Tensor());
    } else {
      groups.emplace_back(static_cast<int>(p), torch::tensor(rows[p], torch::kLong));
    }
  }
  return groups;
}

DiTOutput FlowDiTImpl::Velocity(const torch::Tensor& x, float t, const CachedMemory& memory,
                                const std::vector<int>& prompt_of_row) {
  const auto groups = PromptGroups(x.size(0), memory, prompt_of_row);
  // adaLN depends only on t: one time embedding and one modulation per block for all rows.
  auto c = TimeEmbedding(torch::full({1}, t, x.options()));
  auto h = EmbedState(x);
  for (size_t i = 0; i < blocks_.size(); ++i) {
    h = blocks_[i]->ForwardCached(h, blocks_[i]->Modulation(c), memory, static_cast<int>(i),
                                  groups);
  }
  return Heads(h, c);
}

DiTOutput FlowDiTImpl::VelocityPerRowTime(const torch::Tensor& x,
                                          const std::vector<float>& t_of_row,
                                          const CachedMemory& memory,
                                          const std::vector<int>& prompt_of_row) {
  const int64_t n = x.size(0);
  TORCH_CHECK(static_cast<int64_t>(t_of_row.size()) == n, "t_of_row has ", t_of_row.size(),
              " entries for ", n, " rows");
  const auto groups = PromptGroups(n, memory, prompt_of_row);
  // One time embedding per distinct t, gathered to the rows.
  std::vector<float> times;
  std::vector<int64_t> time_of_row(n);
  for (int64_t i = 0; i < n; ++i) {
    auto it = std::find(times.begin(), times.end(), t_of_row[i]);
    time_of_row[i] = it - times.begin();
    if (it == times.end()) times.push_back(t_of_row[i]);
  }
  auto c_unique = TimeEmbedding(torch::tensor(times, x.options()));
  auto gather = torch::tensor(time_of_row, torch::kLong);
  auto c = c_unique.index_select(0, gather);
  auto h = EmbedState(x);
  for (size_t i = 0; i < blocks_.size(); ++i) {
    auto mod = blocks_[i]->Modulation(c_unique).index_select(0, gather);
    h = blocks_[i]->ForwardCached(h, mod, memory, static_cast<int>(i), groups);
  }
  return Heads(h, c);
}

}  // namespace negrasp::model
