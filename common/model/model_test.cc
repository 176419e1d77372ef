#include <torch/script.h>
#include <torch/torch.h>

#include <filesystem>

#include "common/model/grasp_generator.h"
#include "common/model/modules.h"
#include "common/model/velocity_field.h"
#include "gtest/gtest.h"

namespace negrasp::model {
namespace {

const char kPromptA[] = "grasp the mug by the handle";
const char kPromptB[] = "hold the mug";

torch::Tensor Cloud(int n, uint64_t seed) {
  auto gen = at::make_generator<at::CPUGeneratorImpl>(seed);
  auto p = torch::randn({n, 3}, gen, torch::kFloat);
  return p / p.norm(2, 1, true) * 0.05;  // a 5 cm sphere
}

std::unique_ptr<GraspGenerator> TinyGenerator() {
  auto config = ModelConfig::Preset("tiny");
  EXPECT_TRUE(config.ok());
  config->point.num_part_classes = 5;
  auto gen = GraspGenerator::Create(*config, Tokenizer::Build({kPromptA, kPromptB}),
                                    StateStats::Identity());
  EXPECT_TRUE(gen.ok()) << gen.status();
  return std::move(gen).value();
}

// Gives every DiT parameter a random offset, so the untrained zero velocity becomes non-trivial.
void Perturb(GraspGenerator& gen, uint64_t seed) {
  torch::NoGradGuard no_grad;
  torch::manual_seed(seed);
  for (auto& p : gen.dit().parameters()) p.add_(torch::randn_like(p) * 0.1);
}

TEST(ModelConfigTest, PresetsValidateAndRoundTrip) {
  for (const char* name : {"tiny", "small", "paper"}) {
    auto c = ModelConfig::Preset(name);
    ASSERT_TRUE(c.ok()) << name;
    auto back = ModelConfig::FromJson(c->ToJson());
    ASSERT_TRUE(back.ok());
    EXPECT_EQ(back->ToJson(), c->ToJson());
  }
  EXPECT_EQ(ModelConfig::Preset("huge").status().code(), absl::StatusCode::kInvalidArgument);
  auto c = *ModelConfig::Preset("tiny");
  c.heads = 3;
  EXPECT_EQ(c.Validate().code(), absl::StatusCode::kInvalidArgument);
}

TEST(TokenizerTest, EncodesKnownAndUnknownWords) {
  Tokenizer tok = Tokenizer::Build({"Grasp the MUG, by its handle!"});
  auto ids = tok.Encode("grasp the zebra", 10);
  ASSERT_EQ(ids.size(), 4u);
  EXPECT_EQ(ids[0], Tokenizer::kBos);
  EXPECT_NE(ids[1], Tokenizer::kUnk);
  EXPECT_EQ(ids[3], Tokenizer::kUnk);
  EXPECT_EQ(tok.Encode("a b c d e f", 3).size(), 3u);
  // Ontology words are always known (prompt B is built from them).
  EXPECT_NE(tok.Encode("spout", 4)[1], Tokenizer::kUnk);
  auto back = Tokenizer::FromJson(tok.ToJson());
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back->words(), tok.words());
  EXPECT_FALSE(Tokenizer::FromJson(nlohmann::json{{"words", {"a"}}}).ok());
}

TEST(GraspGeneratorTest, ShapesAndExactZeroVelocityAtInit) {
  auto gen = TinyGenerator();
  auto memory = gen->PrepareMemory(Cloud(300, 1), {kPromptA, kPromptB, ""});
  ASSERT_TRUE(memory.ok()) << memory.status();
  ASSERT_EQ((*memory)->prompts.size(), 3u);
  const auto& cfg = gen->config();
  const auto& pm = (*memory)->prompts[0];
  ASSERT_EQ(pm.keys_t.size(), static_cast<size_t>(cfg.depth));
  const int64_t dh = cfg.width / cfg.heads;
  const int64_t l = cfg.point.num_patches + 7;  // <bos> + 6 words + geometry tokens
  EXPECT_EQ(pm.keys_t[0].sizes(), (std::vector<int64_t>{cfg.heads, dh, l}));
  EXPECT_EQ(pm.values[0].sizes(), (std::vector<int64_t>{cfg.heads, l, dh}));
  EXPECT_TRUE(pm.keys_t[0].is_contiguous());
  EXPECT_TRUE(pm.values[0].is_contiguous());
  EXPECT_EQ((*memory)->prompts[2].length, cfg.point.num_patches + 1);  // null token

  auto x = torch::randn({5, kStateDim});
  auto out = gen->Velocity(x, 0.3f, **memory, {0, 1, 2, 0, 1});
  ASSERT_TRUE(out.ok()) << out.status();
  EXPECT_EQ(out->velocity.sizes(), (std::vector<int64_t>{5, kStateDim}));
  EXPECT_EQ(out->link_logits.sizes(), (std::vector<int64_t>{5, kNumSlots, kNumLinkClasses}));
  // adaLN-zero + zero regression heads: exactly zero, not merely small.
  EXPECT_TRUE(torch::equal(out->velocity, torch::zeros_like(out->velocity)));
  EXPECT_GT(out->link_logits.abs().sum().item<float>(), 0.f);  // link head keeps default init

  EXPECT_EQ(gen->Velocity(x, 0.3f, **memory, {0, 1}).status().code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(gen->Velocity(x, 0.3f, **memory, {0, 1, 3, 0, 0}).status().code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(gen->PrepareMemory(torch::zeros({4, 2}), {kPromptA}).status().code(),
            absl::StatusCode::kInvalidArgument);
}

// The training path (batched, padded text with a mask, per-row memories) and the inference path
// (cached contiguous K/V, particles folded into queries, mixed prompts) compute the same field.
TEST(GraspGeneratorTest, CachedPathMatchesBatchedPathWithPaddingMask) {
  auto gen = TinyGenerator();
  Perturb(*gen, 3);
  torch::NoGradGuard no_grad;
  auto geo = gen->GeometryTokens(Cloud(300, 2));
  ASSERT_TRUE(geo.ok());
  torch::Tensor valid;
  auto text = gen->EncodeTexts({kPromptA, kPromptB}, &valid);  // B is shorter: padded
  ASSERT_TRUE(text.ok());
  ASSERT_FALSE(valid[1].all().item<bool>());
  auto x = torch::randn({4, kStateDim});
  auto rows = torch::tensor({0, 1, 1, 0}, torch::kLong);
  auto drop = torch::tensor({false, false, false, true});  // row 3: null token
  auto batched = gen->dit().forward(x, torch::full({4}, 0.3f), text->index_select(0, rows),
                                    valid.index_select(0, rows), drop, geo->unsqueeze(0),
                                    torch::zeros({4}, torch::kLong));
  auto memory = gen->PrepareMemoryFromTokens(*geo, {kPromptA, kPromptB, ""});
  ASSERT_TRUE(memory.ok());
  auto cached = gen->Velocity(x, 0.3f, **memory, {0, 1, 1, 2});
  ASSERT_TRUE(cached.ok());
  EXPECT_GT(batched.velocity.abs().max().item<float>(), 1e-3f);
  EXPECT_TRUE(torch::allclose(batched.velocity, cached->velocity, 1e-4, 1e-5));
  EXPECT_TRUE(torch::allclose(batched.link_logits, cached->link_logits, 1e-4, 1e-5));

  // Padded positions are masked: changing the padded text features changes nothing.
  auto junk = text->index_select(0, rows).clone();
  junk.masked_fill_(valid.index_select(0, rows).logical_not().unsqueeze(-1), 7.0);
  auto again = gen->dit().forward(x, torch::full({4}, 0.3f), junk, valid.index_select(0, rows),
                                  drop, geo->unsqueeze(0), torch::zeros({4}, torch::kLong));
  EXPECT_TRUE(torch::allclose(again.velocity, batched.velocity, 1e-5, 1e-6));
  // The prompt matters (otherwise the comparison above proves little).
  auto only_a = gen->Velocity(x, 0.3f, **memory, {0, 0, 0, 0});
  ASSERT_TRUE(only_a.ok());
  EXPECT_FALSE(torch::allclose(only_a->velocity[1], cached->velocity[1], 1e-4, 1e-5));
  // Rows are independent: a row's velocity does not depend on which other rows share the call.
  EXPECT_TRUE(torch::allclose(only_a->velocity[0], cached->velocity[0], 1e-5, 1e-6));
}

TEST(GraspGeneratorTest, SaveLoadGivesIdenticalOutputs) {
  auto gen = TinyGenerator();
  Perturb(*gen, 4);
  StateStats stats = StateStats::Identity();
  stats.mean[3] = 0.5f;
  stats.std[30] = 0.02f;
  gen->set_stats(stats);
  const std::string dir = ::testing::TempDir() + "/model_test_ckpt";
  std::filesystem::remove_all(dir);
  ASSERT_TRUE(gen->Save(dir, {{"note", "test"}}).ok());
  auto loaded = GraspGenerator::Load(dir);
  ASSERT_TRUE(loaded.ok()) << loaded.status();
  EXPECT_EQ((*loaded)->stats().mean[3], 0.5f);
  EXPECT_EQ((*loaded)->stats().std[30], 0.02f);
  EXPECT_EQ((*loaded)->tokenizer().words(), gen->tokenizer().words());
  auto points = Cloud(250, 5);
  auto m1 = gen->PrepareMemory(points, {kPromptA});
  auto m2 = (*loaded)->PrepareMemory(points, {kPromptA});
  ASSERT_TRUE(m1.ok() && m2.ok());
  auto s1 = gen->SampleEuler(**m1, 0, 3, 5, 11);
  auto s2 = (*loaded)->SampleEuler(**m2, 0, 3, 5, 11);
  ASSERT_TRUE(s1.ok() && s2.ok());
  EXPECT_TRUE(torch::equal(*s1, *s2));
  auto f1 = gen->PointFeatures(points);
  auto f2 = (*loaded)->PointFeatures(points);
  ASSERT_TRUE(f1.ok() && f2.ok());
  EXPECT_EQ(f1->sizes(), (std::vector<int64_t>{250, gen->config().point.point_feature_dim}));
  EXPECT_TRUE(torch::equal(*f1, *f2));

  EXPECT_EQ(GraspGenerator::Load(dir + "/missing").status().code(), absl::StatusCode::kNotFound);
  std::filesystem::remove(dir + "/dit.pt");
  EXPECT_FALSE(GraspGenerator::Load(dir).ok());
}

TEST(GraspGeneratorTest, NormalizeRoundTrip) {
  auto gen = TinyGenerator();
  StateStats stats = StateStats::Identity();
  for (int i = 0; i < kStateDim; ++i) {
    stats.mean[i] = 0.01f * i;
    stats.std[i] = 0.5f + 0.01f * i;
  }
  gen->set_stats(stats);
  auto x = torch::randn({3, kStateDim});
  EXPECT_TRUE(torch::allclose(gen->Denormalize(gen->Normalize(x)), x, 1e-5, 1e-6));
  EXPECT_NEAR(gen->Normalize(torch::full({1, kStateDim}, 0.1f))[0][10].item<float>(),
              (0.1f - 0.1f) / 0.6f, 1e-6);
}

// The TorchScript switch: a module scripted and saved from C++ replaces the point encoder.
TEST(EncoderTest, TorchScriptPointEncoderPlugsIn) {
  const std::string path = ::testing::TempDir() + "/point_encoder_script.pt";
  {
    torch::jit::Module m("PointStub");
    m.register_parameter("proj", torch::randn({3, 24}), false);
    m.define(R"(
def forward(self, points):
    feats = torch.matmul(points, self.proj)
    tokens = feats[:, 0:10, :]
    return (tokens, feats)
)");
    m.save(path);
  }
  auto config = *ModelConfig::Preset("tiny");
  config.point.source = {"torchscript", path};
  config.point.width = 24;
  auto gen = GraspGenerator::Create(config, Tokenizer::Build({kPromptA}), StateStats::Identity());
  ASSERT_TRUE(gen.ok()) << gen.status();
  auto tokens = (*gen)->GeometryTokens(Cloud(100, 6));
  ASSERT_TRUE(tokens.ok()) << tokens.status();
  EXPECT_EQ(tokens->sizes(), (std::vector<int64_t>{10, 24 + 3}));  // tokens ; centres
  auto memory = (*gen)->PrepareMemoryFromTokens(*tokens, {kPromptA});
  ASSERT_TRUE(memory.ok());
  EXPECT_EQ((*memory)->prompts[0].length, 10 + 7);

  config.point.width = 32;  // mismatched width is reported, not crashed on
  auto bad = GraspGenerator::Create(config, Tokenizer::Build({kPromptA}), StateStats::Identity());
  ASSERT_TRUE(bad.ok());
  EXPECT_EQ((*bad)->GeometryTokens(Cloud(100, 6)).status().code(),
            absl::StatusCode::kInvalidArgument);
  config.point.source.torchscript_path = path + ".missing";
  EXPECT_EQ(GraspGenerator::Create(config, Tokenizer::Build({kPromptA}), StateStats::Identity())
                .status()
                .code(),
            absl::StatusCode::kNotFound);
}

TEST(VelocityFieldTest, StacksPromptsInOneCallAndMatchesGenerator) {
  auto gen = TinyGenerator();
  Perturb(*gen, 8);
  auto points = Cloud(200, 9);
  auto field = DitVelocityField::Create(*gen, points, kPromptA, kPromptB);
  ASSERT_TRUE(field.ok()) << field.status();
  auto x = torch::randn({6, kStateDim});
  auto rows_a = torch::arange(6, torch::kLong);
  auto rows_b = torch::tensor({1, 4}, torch::kLong);
  auto v = (*field)->Velocity(x, 0.5f, rows_a, {rows_b});
  ASSERT_TRUE(v.ok()) << v.status();
  EXPECT_EQ((*field)->calls(), 1);
  EXPECT_EQ((*field)->rows_evaluated(), 8);
  ASSERT_EQ(v->a.sizes(), (std::vector<int64_t>{6, kStateDim}));
  ASSERT_EQ(v->b.size(), 1u);
  ASSERT_EQ(v->b[0].sizes(), (std::vector<int64_t>{2, kStateDim}));
  auto memory = gen->PrepareMemory(points, {kPromptA, kPromptB});
  ASSERT_TRUE(memory.ok());
  auto ref_b = gen->Velocity(x.index_select(0, rows_b), 0.5f, **memory, {1, 1});
  ASSERT_TRUE(ref_b.ok());
  EXPECT_TRUE(torch::allclose(v->b[0], ref_b->velocity, 1e-5, 1e-6));
  auto empty_b = (*field)->Velocity(x, 0.5f, rows_a, {torch::empty({0}, torch::kLong)});
  ASSERT_TRUE(empty_b.ok());
  EXPECT_FALSE(empty_b->b[0].defined());
  EXPECT_TRUE(torch::allclose(empty_b->a, v->a, 1e-5, 1e-6));

  StateStats stats = StateStats::Identity();
  stats.std[28] = 0.03f;
  gen->set_stats(stats);
  auto codec = MakeStateCodec(*gen);
  ASSERT_TRUE(codec.ok());
  EXPECT_EQ(codec->std()[28], 0.03f);
}

TEST(ModelTest, PaperConfigurationRunsOneForward) {
  auto config = *ModelConfig::Preset("paper");
  auto gen = GraspGenerator::Create(config, Tokenizer::Build({kPromptA}), StateStats::Identity());
  ASSERT_TRUE(gen.ok());
  // Appendix "Model": 12 blocks of width 768; the count is reported by the benchmark.
  EXPECT_GT((*gen)->NumParameters(), 100'000'000);
  auto geo = torch::randn({config.point.num_patches, config.point.width + 3});
  auto memory = (*gen)->PrepareMemoryFromTokens(geo, {kPromptA, ""});
  ASSERT_TRUE(memory.ok());
  auto out = (*gen)->Velocity(torch::randn({2, kStateDim}), 0.5f, **memory, {0, 1});
  ASSERT_TRUE(out.ok()) << out.status();
  EXPECT_EQ(out->velocity.sizes(), (std::vector<int64_t>{2, kStateDim}));
}

}  // namespace
}  // namespace negrasp::model
