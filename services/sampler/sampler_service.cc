#include "services/sampler/sampler_service.h"

#include <grpcpp/grpcpp.h>
#include <prometheus/counter.h>
#include <prometheus/registry.h>
#include <torch/torch.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <random>

#include "absl/strings/str_cat.h"
#include "absl/time/clock.h"
#include "common/convert/convert.h"
#include "common/convert/message_checks.h"
#include "common/geometry/point_kdtree.h"
#include "common/hand/hand_object.h"
#include "common/hand/shadow_hand.h"
#include "common/model/cpu_runtime.h"
#include "common/model/grasp_generator.h"
#include "common/model/velocity_field.h"
#include "common/refine/refine.h"
#include "common/rpc/server.h"
#include "common/rpc/status_convert.h"
#include "common/status/field_error.h"
#include "common/status/status_macros.h"
#include "common/steering/steering.h"
#include "services/sampler/selection_geometry.h"
#include "services/sampler/velocity_batcher.h"

namespace negrasp::sampler {
namespace {

absl::Status Invalid(const std::string& field, const std::string& what) {
  return status::InvalidField(field, what);
}

// INVALID_ARGUMENT naming `field`[i] for the first index outside [0, n).
absl::Status CheckIndices(const google::protobuf::RepeatedField<int32_t>& indices, int n,
                          const std::string& field) {
  for (int i = 0; i < indices.size(); ++i) {
    if (indices[i] < 0 || indices[i] >= n) {
      return Invalid(absl::StrCat(field, "[", i, "]"),
                     absl::StrCat(indices[i], " outside [0, ", n, ")"));
    }
  }
  return absl::OkStatus();
}

absl::Status ValidateRequest(const v1::SampleRequest& r) {
  const auto& xyz = r.points().xyz();
  if (xyz.size() % 3 != 0) {
    return Invalid("points.xyz", absl::StrCat("length ", xyz.size(), " is not a multiple of 3"));
  }
  const int n = xyz.size() / 3;
  if (n == 0) return Invalid("points", "empty point cloud");
  if (n > kMaxPoints) {
    return Invalid("points", absl::StrCat(n, " points exceed the limit of ", kMaxPoints));
  }
  RETURN_IF_ERROR(convert::CheckObjectCoordinates(xyz, "points.xyz"));
  const auto& normals = r.points().normals();
  if (!normals.empty() && normals.size() != xyz.size()) {
    return Invalid("points.normals", absl::StrCat("length ", normals.size(),
                                                  " differs from points.xyz (", xyz.size(), ")"));
  }
  for (int i = 0; i < normals.size(); i += 3) {
    const Eigen::Vector3f v(normals[i], normals[i + 1], normals[i + 2]);
    if (!v.allFinite() || v.norm() < 1e-6f) {
      return Invalid(absl::StrCat("points.normals[", i / 3, "]"), "not a finite, non-zero vector");
    }
  }
  for (const auto* prompt : {&r.prompt_a(), &r.prompt_b()}) {
    if (static_cast<int>(prompt->size()) > kMaxPromptChars) {
      return Invalid(prompt == &r.prompt_a() ? "prompt_a" : "prompt_b",
                     absl::StrCat("longer than ", kMaxPromptChars, " bytes"));
    }
  }
  RETURN_IF_ERROR(CheckIndices(r.forbidden_indices(), n, "forbidden_indices"));
  // One prompt B and region per part, or the single-part fields: never both.
  if (r.forbidden_parts_size() > 0) {
    if (!r.prompt_b().empty()) {
      return Invalid("prompt_b", "set alongside forbidden_parts (give each part its prompt_b)");
    }
    if (r.forbidden_indices_size() > 0) {
      return Invalid("forbidden_indices",
                     "set alongside forbidden_parts (give each part its forbidden_indices)");
    }
  }
  if (r.forbidden_parts_size() > v1::kMaxForbiddenParts) {
    return Invalid("forbidden_parts",
                   absl::StrCat(r.forbidden_parts_size(), " parts exceed the limit of ",
                                v1::kMaxForbiddenParts));
  }
  for (int k = 0; k < r.forbidden_parts_size(); ++k) {
    const v1::ForbiddenPart& part = r.forbidden_parts(k);
    const std::string at = absl::StrCat("forbidden_parts[", k, "]");
    if (part.prompt_b().empty()) return Invalid(at + ".prompt_b", "empty");
    if (static_cast<int>(part.prompt_b().size()) > kMaxPromptChars) {
      return Invalid(at + ".prompt_b", absl::StrCat("longer than ", kMaxPromptChars, " bytes"));
    }
    if (part.forbidden_indices_size() == 0) return Invalid(at + ".forbidden_indices", "empty");
    RETURN_IF_ERROR(CheckIndices(part.forbidden_indices(), n, at + ".forbidden_indices"));
  }
  return absl::OkStatus();
}

// A failed output check as the INTERNAL status the gateway counts; OK stays OK.
absl::Status NonFinite(const absl::Status& s) {
  if (s.ok()) return s;
  return absl::InternalError(
      absl::StrCat("sampler: ", convert::kNonFiniteResult, " (", s.message(), ")"));
}

// INTERNAL naming the first NaN or infinity in a particle's pose or contacts or in the recorded
// look-ahead: none leaves the sampler.
absl::Status CheckOutputFinite(const v1::SampleResponse& response) {
  for (int k = 0; k < response.particles_size(); ++k) {
    const v1::Particle& p = response.particles(k);
    absl::Status s = convert::CheckFinite(p.pose(), absl::StrCat("particles[", k, "].pose"));
    for (int c = 0; s.ok() && c < p.contacts_size(); ++c) {
      s = convert::CheckFinite(p.contacts(c), absl::StrCat("particles[", k, "].contacts[", c, "]"));
    }
    if (!s.ok()) return NonFinite(s);
  }
  const v1::LookaheadTrajectories& lookahead = response.lookahead();
  RETURN_IF_ERROR(NonFinite(convert::CheckFinite(lookahead.contacts(), "lookahead.contacts")));
  RETURN_IF_ERROR(NonFinite(convert::CheckFinite(lookahead.potential(), "lookahead.potential")));
  return NonFinite(
      convert::CheckFinite(lookahead.forbidden_distance_m(), "lookahead.forbidden_distance_m"));
}

// The look-ahead of every step (SampleRequest.record_lookahead) in the response's layout.
void LookaheadToProto(const steering::SteeringDiagnostics& diag, int num_particles,
                      v1::LookaheadTrajectories* out) {
  const int num_steps = static_cast<int>(diag.lookahead_contacts.size());
  out->set_num_steps(num_steps);
  out->set_num_particles(num_particles);
  out->mutable_contacts()->Reserve(num_steps * num_particles * steering::kContactDim);
  for (const at::Tensor& step : diag.lookahead_contacts) {
    const float* c = step.data_ptr<float>();
    out->mutable_contacts()->Add(c, c + step.numel());
  }
  for (int i = 0; i < num_steps; ++i) {
    for (int k = 0; k < num_particles; ++k) {
      out->add_potential(diag.phi[i][k]);
      const float d = diag.forbidden_distance_m[i][k];
      out->add_forbidden_distance_m(std::isinf(d) ? 1e9f : d);
    }
  }
}

// Millimetres for the response; +inf (an empty F) as 1e9 like Particle.clearance_m.
float FiniteMm(float metres) { return std::isfinite(metres) ? 1000.f * metres : 1e9f; }

void MeasuresToProto(const refine::GraspMeasures& m, v1::GraspMeasures* out) {
  out->set_max_penetration_mm(FiniteMm(m.max_penetration_m));
  out->set_forbidden_distance_mm(FiniteMm(m.forbidden_clearance_m));
  out->set_contact_links(m.contact_links);
}

}  // namespace

absl::StatusOr<refine::RefineConfig> RefineConfigFromProto(const v1::SteeringConfig& steering) {
  const v1::RefineConfig& p = steering.refine();
  refine::RefineConfig c;
  if (p.steps() < 0) return Invalid("steering.refine.steps", "negative");
  if (p.top_k() < 0) return Invalid("steering.refine.top_k", "negative");
  if (p.penetration_tolerance_m() < 0 || std::isnan(p.penetration_tolerance_m())) {
    return Invalid("steering.refine.penetration_tolerance_m", "negative or NaN");
  }
  switch (p.mode()) {
    case v1::REFINE_MODE_ON:
      c.enabled = true;
      break;
    case v1::REFINE_MODE_OFF:
      c.enabled = false;
      break;
    default:
      c.enabled = steering.mode() != v1::STEERING_MODE_SINGLE;
      break;
  }
  if (p.steps() > 0) c.steps = p.steps();
  if (p.top_k() > 0) c.top_k = p.top_k();
  if (p.penetration_tolerance_m() > 0) c.penetration_tolerance_m = p.penetration_tolerance_m();
  absl::Status valid = refine::ValidateRefineConfig(c);
  if (!valid.ok()) {
    return status::InvalidFieldError(absl::StrCat("steering.", status::ViolatedField(valid)),
                                     absl::StrCat("steering.", valid.message()));
  }
  return c;
}

absl::StatusOr<steering::SteeringConfig> SteeringConfigFromProto(const v1::SteeringConfig& p) {
  steering::SteeringConfig c;
  if (p.num_particles() < 0) return Invalid("steering.num_particles", "negative");
  if (p.num_steps() < 0) return Invalid("steering.num_steps", "negative");
  if (p.num_particles() > 0) c.num_particles = p.num_particles();
  if (p.num_steps() > 0) {
    c.num_steps = p.num_steps();
    // The paper's window and schedule are stated for S = 25: keep their relative placement.
    c.window_lo = 0;
    c.window_hi = c.num_steps - 1;
    c.resample_steps.clear();
    for (int r : {10, 20}) {
      const int step = static_cast<int>(std::lround(r * c.num_steps / 25.0));
      if (step >= 1 && step < c.num_steps &&
          (c.resample_steps.empty() || step > c.resample_steps.back())) {
        c.resample_steps.push_back(step);
      }
    }
  }
  if (p.guidance_weight_set() || p.guidance_weight() != 0) c.guidance_weight = p.guidance_weight();
  if (p.gate_m() != 0) c.gate_m = p.gate_m();
  if (p.window_set()) {
    c.window_lo = p.window_lo();
    c.window_hi = p.window_hi();
  }
  if (p.resample_set())
    c.resample_steps.assign(p.resample_steps().begin(), p.resample_steps().end());
  if (p.lambda() != 0) c.lambda = p.lambda();
  switch (p.resampling()) {
    case v1::RESAMPLING_SCHEME_MULTINOMIAL:
      c.resampling = steering::ResamplingScheme::kMultinomial;
      break;
    case v1::RESAMPLING_SCHEME_SYSTEMATIC:
      c.resampling = steering::ResamplingScheme::kSystematic;
      break;
    case v1::RESAMPLING_SCHEME_UNSPECIFIED:
      break;
    default:
      return Invalid("steering.resampling", absl::StrCat("unknown scheme ", p.resampling()));
  }
  if (p.tau_m() != 0) c.tau_m = p.tau_m();
  if (p.delta_m() != 0) c.delta_m = p.delta_m();
  if (p.margin_set() || p.margin_m() != 0) c.margin_m = p.margin_m();
  c.seed = p.seed();
  steering::SteeringMode mode = steering::SteeringMode::kFull;
  switch (p.mode()) {
    case v1::STEERING_MODE_BON:
      mode = steering::SteeringMode::kBestOfN;
      break;
    case v1::STEERING_MODE_CFG:
      mode = steering::SteeringMode::kCfg;
      break;
    case v1::STEERING_MODE_SMC:
      mode = steering::SteeringMode::kSmc;
      break;
    case v1::STEERING_MODE_SINGLE:
      mode = steering::SteeringMode::kSingle;
      break;
    default:
      break;
  }
  c = steering::ConfigForMode(mode, c);
  // An explicit η overrides the mode's 0: bon with churn is the protocol of the paper's churn
  // equivalence check (guidance and resampling off, Appendix "Churn strength").
  if (p.churn_eta_set() || p.churn_eta() != 0) c.churn_eta = p.churn_eta();
  absl::Status valid = steering::ValidateSteeringConfig(c);
  if (!valid.ok()) return valid;
  return c;
}

SamplerService::SamplerService(rpc::ServiceHost* host, prometheus::Registry* registry)
    : host_(host), registry_(registry) {
  if (registry_ != nullptr) {
    nonfinite_outputs_ = &prometheus::BuildCounter()
                              .Name("negrasp_sampler_nonfinite_outputs_total")
                              .Help(
                                  "Results with a NaN or infinity in a pose or contact, "
                                  "answered INTERNAL")
                              .Register(*registry_)
                              .Add({});
  }
}

SamplerService::~SamplerService() = default;

void SamplerService::SetModel(std::unique_ptr<model::GraspGenerator> generator,
                              std::string model_name, const BatcherOptions& batcher,
                              bool prompt_b_with_a) {
  prompt_b_with_a_ = prompt_b_with_a;
  generator_ = std::move(generator);
  model_name_ = std::move(model_name);
  batcher_ = std::make_unique<VelocityBatcher>(*generator_, batcher, registry_);
}

grpc::Status SamplerService::Sample(grpc::ServerContext* context, const v1::SampleRequest* request,
                                    v1::SampleResponse* response) {
  rpc::ServiceHost::Ticket ticket;
  if (host_ != nullptr) {
    absl::Status admitted = host_->Admit(context, &ticket);
    if (!admitted.ok()) return rpc::ToGrpcStatus(admitted);
  }
  auto cancelled = [context] {
    return context->IsCancelled() || context->deadline() < std::chrono::system_clock::now();
  };
  absl::Status status = Run(*request, cancelled, response);
  if (status.ok()) status = CheckOutputFinite(*response);
  if (status.code() == absl::StatusCode::kInternal) {
    if (nonfinite_outputs_ != nullptr) nonfinite_outputs_->Increment();
    response->Clear();
  }
  if (!status.ok() && cancelled()) {
    return grpc::Status(
        context->IsCancelled() ? grpc::StatusCode::CANCELLED : grpc::StatusCode::DEADLINE_EXCEEDED,
        absl::StrCat("sampler: stopped: ", status.message()));
  }
  return rpc::ToGrpcStatus(status);
}

absl::Status SamplerService::Run(const v1::SampleRequest& request,
                                 const std::function<bool()>& cancelled,
                                 v1::SampleResponse* response) {
  const absl::Time start = absl::Now();
  model::UseConfiguredThreads();  // gRPC's threads start with OpenMP's default team.
  if (!generator_) return absl::UnavailableError("sampler: no model loaded");
  RETURN_IF_ERROR(ValidateRequest(request));
  ASSIGN_OR_RETURN(steering::SteeringConfig config, SteeringConfigFromProto(request.steering()));
  ASSIGN_OR_RETURN(refine::RefineConfig refine_config, RefineConfigFromProto(request.steering()));
  if (request.record_lookahead()) {
    RETURN_IF_ERROR(
        convert::CheckLookaheadSize(config.num_particles, config.num_steps, "record_lookahead"));
  }
  if (config.seed == 0) config.seed = std::random_device{}() | 1ull;
  // The negative prompts B_k and their regions F_k: the single-part fields, or one per
  // forbidden part; F is their union.
  std::vector<std::string> prompts_b;
  std::vector<std::vector<int>> part_indices;
  if (request.forbidden_parts_size() > 0) {
    for (const v1::ForbiddenPart& part : request.forbidden_parts()) {
      prompts_b.push_back(part.prompt_b());
      part_indices.emplace_back(part.forbidden_indices().begin(), part.forbidden_indices().end());
    }
  } else if (!request.prompt_b().empty() && request.forbidden_indices_size() > 0) {
    prompts_b.push_back(request.prompt_b());
  }
  std::vector<int> forbidden_indices(request.forbidden_indices().begin(),
                                     request.forbidden_indices().end());
  if (part_indices.size() == 1) {
    forbidden_indices = part_indices[0];
  } else if (part_indices.size() > 1) {
    for (const std::vector<int>& indices : part_indices) {
      forbidden_indices.insert(forbidden_indices.end(), indices.begin(), indices.end());
    }
    std::sort(forbidden_indices.begin(), forbidden_indices.end());
    forbidden_indices.erase(std::unique(forbidden_indices.begin(), forbidden_indices.end()),
                            forbidden_indices.end());
  }
  if (prompts_b.empty()) config.enable_guidance = false;

  const int n = request.points().xyz_size() / 3;
  std::vector<Eigen::Vector3f> object_points(n), forbidden_points, object_normals;
  for (int i = 0; i < n; ++i) {
    object_points[i] = Eigen::Vector3f(request.points().xyz(3 * i), request.points().xyz(3 * i + 1),
                                       request.points().xyz(3 * i + 2));
  }
  if (request.points().normals_size() > 0) {
    object_normals.resize(n);
    const auto& nv = request.points().normals();
    for (int i = 0; i < n; ++i) {
      object_normals[i] = Eigen::Vector3f(nv[3 * i], nv[3 * i + 1], nv[3 * i + 2]).normalized();
    }
  }
  forbidden_points.reserve(forbidden_indices.size());
  for (int idx : forbidden_indices) forbidden_points.push_back(object_points[idx]);
  const geometry::PointKdTree object_tree(object_points);
  const geometry::PointKdTree forbidden_tree(forbidden_points);
  // Each part's own region gates its term of Eq. 3 (several parts only: one part's is F).
  std::vector<geometry::PointKdTree> part_trees;
  part_trees.reserve(part_indices.size());
  if (part_indices.size() > 1) {
    for (const std::vector<int>& indices : part_indices) {
      std::vector<Eigen::Vector3f> region;
      region.reserve(indices.size());
      for (int idx : indices) region.push_back(object_points[idx]);
      part_trees.emplace_back(std::move(region));
    }
  }

  // Conditioning once per request: geometry tokens and every block's K/V (docs/design.md,
  // Sampler speed).
  const absl::Time encode_start = absl::Now();
  torch::Tensor points =
      torch::from_blob(const_cast<float*>(request.points().xyz().data()), {n, 3}, torch::kFloat)
          .clone();
  std::vector<std::string> prompts = {request.prompt_a()};
  prompts.insert(prompts.end(), prompts_b.begin(), prompts_b.end());
  ASSIGN_OR_RETURN(std::shared_ptr<const model::CachedMemory> memory,
                   generator_->PrepareMemory(points, prompts));
  const double encode_s = absl::ToDoubleSeconds(absl::Now() - encode_start);
  ASSIGN_OR_RETURN(steering::StateCodec codec, model::MakeStateCodec(*generator_));

  // Final selection by forward kinematics of the hand surface (paper Sec. 3.4 "Final selection").
  // The generator's joints may overshoot their limits slightly; the returned grasp (and the FK
  // check that selects it) uses the clamped joints a robot can execute.
  auto final_geometry =
      [&](const at::Tensor& states) -> absl::StatusOr<std::vector<steering::ParticleGeometry>> {
    at::Tensor s = states.to(torch::kDouble).contiguous();
    std::vector<steering::ParticleGeometry> out(s.size(0));
    for (int64_t k = 0; k < s.size(0); ++k) {
      double* pose = s.data_ptr<double>() + k * s.size(1);
      hand::ShadowHandModel::ClampJointsInPlace(pose);
      out[k] = SelectionGeometry(forbidden_tree, object_tree, pose);
    }
    return out;
  };

  BatchedField field(batcher_.get(), memory, cancelled);
  steering::SamplerOptions options;
  options.b_pass = prompt_b_with_a_ ? steering::SamplerOptions::BPass::kWithA
                                    : steering::SamplerOptions::BPass::kGatedRowsOnly;
  options.record_lookahead = request.record_lookahead();
  for (const geometry::PointKdTree& tree : part_trees) options.negative_regions.push_back(&tree);
  options.before_step = [&](int step) -> absl::Status {
    if (cancelled && cancelled()) {
      return absl::DeadlineExceededError(absl::StrCat("cancelled or past deadline at step ", step));
    }
    return absl::OkStatus();
  };
  ASSIGN_OR_RETURN(steering::SteeringResult result,
                   steering::RunSteeredSampler(field, config, codec, forbidden_tree, object_tree,
                                               final_geometry, options));

  // Link predictions of the final particles (one extra forward under prompt A).
  std::vector<int> prompt_a_rows(result.states.size(0), 0);
  const float t_last = 1.f - 1.f / static_cast<float>(config.num_steps);
  ASSIGN_OR_RETURN(model::VelocityOutput last,
                   generator_->Velocity(result.states, t_last, *memory, prompt_a_rows));
  at::Tensor links = last.link_logits.argmax(-1).to(torch::kLong).contiguous();  // [N, 8]

  at::Tensor clamped = result.states_denormalised.to(torch::kDouble).contiguous();
  for (int64_t k = 0; k < clamped.size(0); ++k) {
    hand::ShadowHandModel::ClampJointsInPlace(clamped.data_ptr<double>() + k * clamped.size(1));
  }
  const int N = static_cast<int>(clamped.size(0));
  const auto& diag = result.diagnostics;

  // Test-time refinement (common/refine): the first top_k candidates of the final selection's
  // order, refined, then the same selection among the refined ones.
  std::vector<steering::ParticleGeometry> geometry = diag.final_geometry;
  std::vector<int> candidate_order;
  std::vector<std::optional<refine::RefinedGrasp>> report_of(N);  // per particle, if refined
  int selected = result.selected;
  float selection_margin_m = result.selection.margin_used_m;
  const absl::Time refine_start = absl::Now();
  if (refine_config.enabled) {
    ASSIGN_OR_RETURN(std::vector<steering::Selection> ranked,
                     steering::RankCandidates(geometry, config.margin_m, config.margin_relaxations,
                                              std::min(refine_config.top_k, N)));
    std::vector<int> top;
    for (const steering::Selection& s : ranked) top.push_back(s.index);
    std::vector<refine::Pose> poses(top.size());
    std::vector<std::vector<int>> named(top.size());
    for (size_t j = 0; j < top.size(); ++j) {
      const double* s = clamped.data_ptr<double>() + top[j] * clamped.size(1);
      std::copy(s, s + hand::kPoseDim, poses[j].begin());
      for (int slot = 0; slot < 8; ++slot) {
        const int link = static_cast<int>(links[top[j]][slot].item<int64_t>());
        // Occupied slots only (de-normalised occupancy > 0.5, steering.h), each link once.
        if (s[hand::kPoseDim + 4 * slot + 3] > 0.5 && link < hand::kNumLinks &&
            std::find(named[j].begin(), named[j].end(), link) == named[j].end()) {
          named[j].push_back(link);
        }
      }
    }
    const refine::RefineScene scene{&object_tree, &object_normals, &forbidden_tree,
                                    config.margin_m};
    ASSIGN_OR_RETURN(std::vector<refine::RefinedGrasp> refined,
                     refine::RefineGrasps(scene, poses, named, refine_config));
    std::vector<steering::ParticleGeometry> refined_geometry(top.size());
    for (size_t j = 0; j < top.size(); ++j) {
      refined_geometry[j] = SelectionGeometry(forbidden_tree, object_tree, refined[j].pose.data());
      refined_geometry[j].executable =
          refined[j].after.max_penetration_m <= refine_config.penetration_tolerance_m;
      refined_geometry[j].contact_links = refined[j].after.contact_links;
      double* s = clamped.data_ptr<double>() + top[j] * clamped.size(1);
      std::copy(refined[j].pose.begin(), refined[j].pose.end(), s);
      geometry[top[j]] = refined_geometry[j];
    }
    // The same selection among the refined ones; its first pick is the returned grasp.
    ASSIGN_OR_RETURN(
        std::vector<steering::Selection> order,
        steering::RankCandidates(refined_geometry, config.margin_m, config.margin_relaxations,
                                 static_cast<int>(top.size())));
    for (const steering::Selection& s : order) candidate_order.push_back(top[s.index]);
    selected = candidate_order[0];
    selection_margin_m = order[0].margin_used_m;
    for (size_t j = 0; j < top.size(); ++j) report_of[top[j]] = std::move(refined[j]);
  }
  const double refine_s = absl::ToDoubleSeconds(absl::Now() - refine_start);
  at::Tensor states = clamped.to(torch::kFloat).contiguous();
  at::Tensor unrefined = result.states_denormalised.to(torch::kDouble).contiguous();
  for (int k = 0; k < N; ++k) {
    const float* s = states.data_ptr<float>() + k * states.size(1);
    v1::Particle* particle = response->add_particles();
    convert::PoseToProto(s, particle->mutable_pose());
    for (int slot = 0; slot < steering::kNumContactSlots; ++slot) {
      const float* c = s + steering::kContactOffset + steering::kContactSlotDim * slot;
      v1::ContactSlot* contact = particle->add_contacts();
      for (int d = 0; d < 3; ++d) contact->add_xyz(c[d]);
      contact->set_occupancy(c[3]);
      const int link = static_cast<int>(links[k][slot].item<int64_t>());
      contact->set_link(link);
      contact->set_link_name(std::string(hand::LinkName(link)));
    }
    particle->set_max_potential(result.phi_max[k]);
    const auto& g = geometry[k];
    particle->set_clearance_m(std::isfinite(g.clearance_m) ? g.clearance_m : 1e9f);
    particle->set_object_distance_m(std::isfinite(g.object_distance_m) ? g.object_distance_m
                                                                       : 1e9f);
    if (report_of[k].has_value()) {
      const refine::RefinedGrasp& r = *report_of[k];
      v1::RefinementReport* report = particle->mutable_refinement();
      report->set_accepted(r.accepted);
      report->set_rejected_reason(r.rejected_reason);
      MeasuresToProto(r.before, report->mutable_before());
      MeasuresToProto(r.after, report->mutable_after());
      report->set_steps(r.steps_run);
      double* u = unrefined.data_ptr<double>() + k * unrefined.size(1);
      hand::ShadowHandModel::ClampJointsInPlace(u);
      std::array<float, hand::kPoseDim> pose_f;
      std::copy(u, u + hand::kPoseDim, pose_f.begin());
      convert::PoseToProto(pose_f.data(), report->mutable_unrefined_pose());
    }
  }
  response->set_selected(selected);
  response->set_model(model_name_);

  v1::SamplerDiagnostics* d = response->mutable_diagnostics();
  for (int u : diag.unique_particles) d->add_unique_particles(u);
  for (float r : diag.guidance_fire_rate) d->add_guidance_firing_rate(r);
  for (const auto& ev : diag.resampling) {
    v1::ResamplingEvent* e = d->add_resampling();
    e->set_step(ev.step);
    e->set_effective_sample_size(static_cast<float>(ev.ess));
    for (int64_t a : ev.ancestors) e->add_ancestors(static_cast<int>(a));
  }
  if (!diag.phi.empty()) {
    for (float p : diag.phi.back()) d->add_potential(p);
  }
  d->set_selection_margin_m(std::isfinite(selection_margin_m) ? selection_margin_m : 0.f);
  d->set_refined(refine_config.enabled);
  for (int k : candidate_order) d->add_candidate_order(k);
  d->set_seed(config.seed);
  d->set_forward_passes(diag.model_calls);
  d->set_prompt_b_rows(static_cast<int>(diag.model_rows_b));
  if (request.record_lookahead()) LookaheadToProto(diag, N, response->mutable_lookahead());
  v1::StageTimings* t = d->mutable_timings();
  t->set_encode_s(encode_s);
  t->set_model_s(diag.timings.model_s);
  t->set_guidance_s(diag.timings.guidance_s);
  t->set_distance_s(diag.timings.distances_s);
  t->set_resample_s(diag.timings.resampling_s);
  t->set_selection_s(diag.timings.selection_s);
  t->set_refine_s(refine_s);
  t->set_total_s(absl::ToDoubleSeconds(absl::Now() - start));
  return absl::OkStatus();
}

}  // namespace negrasp::sampler
