#include "services/gateway/gateway_service.h"

#include <grpcpp/grpcpp.h>
#include <prometheus/counter.h>
#include <prometheus/histogram.h>
#include <prometheus/registry.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <deque>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/synchronization/mutex.h"
#include "absl/time/clock.h"
#include "absl/time/time.h"
#include "common/convert/message_checks.h"
#include "common/rpc/server.h"
#include "common/rpc/status_convert.h"
#include "common/status/field_error.h"
#include "common/status/status_macros.h"
#include "proto/enum_names.h"
#include "services/gateway/example_object.h"
#include "services/gateway/forbidden_parts.h"
#include "services/gateway/request_validation.h"

namespace negrasp::gateway {
namespace {

double Seconds(absl::Time since) { return absl::ToDoubleSeconds(absl::Now() - since); }

// One sentence for a negation the parser could not tie to a part.
std::string DescribeUnresolved(const v1::UnresolvedNegation& u, const v1::ParseResponse& parse,
                               const std::string& category) {
  if (u.reason() == "unknown_part") {
    std::vector<std::string> names;
    for (const auto& p : parse.parts()) names.push_back(p.name());
    return absl::StrCat("parse: the negation \"", u.phrase(), "\" names \"", u.part(),
                        "\", which is not a part of ", category,
                        " (parts: ", absl::StrJoin(names, ", "), ")");
  }
  if (u.reason() == "no_part") {
    return absl::StrCat("parse: the negation \"", u.phrase(), "\" names no part of ", category);
  }
  return absl::StrCat("parse: the negation \"", u.phrase(), "\" could not be tied to a part (",
                      u.reason(), ")");
}

// The forbidden names of `request` that no point of `ground` carries (all of them when F is
// empty; by label count when the backend labelled every point).
std::vector<std::string> UngroundedForbidden(const v1::GroundRequest& request,
                                             const v1::GroundResponse& ground) {
  std::vector<std::string> missing;
  const bool labelled =
      ground.labels_size() > 0 && ground.labels_size() * 3 == request.points().xyz_size();
  std::vector<int> points_per_name(request.vocabulary_size(), 0);
  if (labelled) {
    for (int label : ground.labels()) {
      if (label >= 0 && label < request.vocabulary_size()) ++points_per_name[label];
    }
  }
  for (const std::string& name : request.forbidden()) {
    const auto it = std::find(request.vocabulary().begin(), request.vocabulary().end(), name);
    const int v = static_cast<int>(it - request.vocabulary().begin());
    const bool none = ground.forbidden_indices_size() == 0 ||
                      (labelled && v < request.vocabulary_size() && points_per_name[v] == 0);
    if (none) missing.push_back(name);
  }
  return missing;
}

// A forbidden name whose points all have a confidence below the gateway's threshold.
struct LowConfidencePart {
  std::string name;
  int label = -1;  // its index in the vocabulary
  int points = 0;
  float highest = 0;  // the highest confidence among its points
};

// The forbidden names of `request` that label at least one point of `ground`, every one of them
// with a confidence below `min_confidence`. None when the backend returned no label or
// confidence per point.
std::vector<LowConfidencePart> LowConfidenceForbidden(const v1::GroundRequest& request,
                                                      const v1::GroundResponse& ground,
                                                      double min_confidence) {
  const int n = request.points().xyz_size() / 3;
  if (ground.labels_size() != n || ground.confidence_size() != n) return {};
  std::vector<LowConfidencePart> parts(request.vocabulary_size());
  for (int i = 0; i < n; ++i) {
    const int label = ground.labels(i);
    if (label < 0 || label >= request.vocabulary_size()) continue;
    ++parts[label].points;
    parts[label].highest = std::max(parts[label].highest, ground.confidence(i));
  }
  std::vector<LowConfidencePart> low;
  for (const std::string& name : request.forbidden()) {
    const auto it = std::find(request.vocabulary().begin(), request.vocabulary().end(), name);
    if (it == request.vocabulary().end()) continue;
    LowConfidencePart part = parts[it - request.vocabulary().begin()];
    if (part.points == 0 || part.highest >= min_confidence) continue;
    part.name = name;
    part.label = static_cast<int>(it - request.vocabulary().begin());
    low.push_back(part);
  }
  return low;
}

// The caller's choice for a constraint that cannot be enforced: fail naming it, or go on
// without it and say so in the response (GraspRequest.accept_unresolved_negation).
// Counted by stage ("parse", "ground") and outcome ("refused", "accepted").
absl::Status Unenforced(const v1::GraspRequest& request, const char* stage, const std::string& what,
                        prometheus::Family<prometheus::Counter>* counter,
                        v1::GraspResponse* response) {
  const bool accepted = request.accept_unresolved_negation();
  counter->Add({{"stage", stage}, {"outcome", accepted ? "accepted" : "refused"}}).Increment();
  if (!accepted) {
    return absl::FailedPreconditionError(
        absl::StrCat(what, "; set accept_unresolved_negation to grasp without this constraint"));
  }
  response->add_warnings(what);
  return absl::OkStatus();
}

// The first non-finite number in what the sampler returned (every particle's pose and contacts:
// any of them may be returned or physics-checked), or OK.
absl::Status CheckSampleFinite(const v1::SampleResponse& sample) {
  for (int k = 0; k < sample.particles_size(); ++k) {
    const v1::Particle& p = sample.particles(k);
    const std::string at = absl::StrCat("particles[", k, "]");
    RETURN_IF_ERROR(convert::CheckFinite(p.pose(), absl::StrCat(at, ".pose")));
    for (int c = 0; c < p.contacts_size(); ++c) {
      RETURN_IF_ERROR(convert::CheckFinite(p.contacts(c), absl::StrCat(at, ".contacts[", c, "]")));
    }
  }
  const v1::LookaheadTrajectories& lookahead = sample.lookahead();
  RETURN_IF_ERROR(convert::CheckFinite(lookahead.contacts(), "lookahead.contacts"));
  RETURN_IF_ERROR(convert::CheckFinite(lookahead.potential(), "lookahead.potential"));
  return convert::CheckFinite(lookahead.forbidden_distance_m(), "lookahead.forbidden_distance_m");
}

// The caller's request id, or the x-request-id header the scaffold logs.
std::string RequestIdOf(const grpc::ServerContext* context, const v1::GraspRequest& request) {
  if (!request.request_id().empty() || context == nullptr) return request.request_id();
  const auto& md = context->client_metadata();
  const auto it = md.find("x-request-id");
  return it == md.end() ? "" : std::string(it->second.data(), it->second.size());
}

// One JSON log line on stderr for `event` of `request`, with `fields` added.
void LogEvent(const grpc::ServerContext* context, const v1::GraspRequest& request,
              const char* event, const nlohmann::json& fields) {
  nlohmann::json line = {{"ts", absl::FormatTime(absl::Now(), absl::UTCTimeZone())},
                         {"service", "gateway"},
                         {"event", event},
                         {"request_id", RequestIdOf(context, request)}};
  line.update(fields);
  const std::string text = line.dump() + "\n";
  std::fwrite(text.data(), 1, text.size(), stderr);
}

}  // namespace

struct GatewayService::Metrics {
  prometheus::Family<prometheus::Histogram>* stage_seconds;
  prometheus::Family<prometheus::Counter>* stage_results;
  prometheus::Family<prometheus::Counter>* no_region;
  prometheus::Family<prometheus::Counter>* unenforced;
  prometheus::Family<prometheus::Counter>* stream_requests;
  prometheus::Family<prometheus::Counter>* nonfinite;
};

GatewayService::GatewayService(GatewayOptions options, rpc::ServiceHost* host,
                               std::unique_ptr<v1::InstructionParser::StubInterface> parser,
                               std::unique_ptr<v1::PartGrounding::StubInterface> grounding,
                               std::unique_ptr<v1::GraspSampler::StubInterface> sampler,
                               std::unique_ptr<v1::PhysicsValidator::StubInterface> physics,
                               prometheus::Registry* registry)
    : options_(std::move(options)),
      host_(host),
      parser_(std::move(parser)),
      grounding_(std::move(grounding)),
      sampler_(std::move(sampler)),
      physics_(std::move(physics)),
      metrics_(std::make_unique<Metrics>()) {
  metrics_->stage_seconds = &prometheus::BuildHistogram()
                                 .Name("negrasp_gateway_stage_duration_seconds")
                                 .Help("Time spent in each pipeline stage, retries included")
                                 .Register(*registry);
  metrics_->stage_results = &prometheus::BuildCounter()
                                 .Name("negrasp_gateway_stage_results_total")
                                 .Help("Stage outcomes by status code")
                                 .Register(*registry);
  metrics_->no_region = &prometheus::BuildCounter()
                             .Name("negrasp_gateway_no_region_total")
                             .Help("Requests whose forbidden part grounded to no point")
                             .Register(*registry);
  metrics_->unenforced =
      &prometheus::BuildCounter()
           .Name("negrasp_gateway_unenforced_constraints_total")
           .Help(
               "Stated constraints that could not be enforced (an unresolved negation, a "
               "forbidden part with no point, a part left out by forbidden_region FIRST_PART), "
               "by stage and outcome (refused or accepted)")
           .Register(*registry);
  metrics_->stream_requests = &prometheus::BuildCounter()
                                   .Name("negrasp_gateway_stream_requests_total")
                                   .Help("Requests received on GraspStream")
                                   .Register(*registry);
  metrics_->nonfinite = &prometheus::BuildCounter()
                             .Name("negrasp_gateway_nonfinite_results_total")
                             .Help(
                                 "Stage results with a NaN or infinity, answered INTERNAL, "
                                 "by stage")
                             .Register(*registry);
}

void GatewayService::CountNonFinite(grpc::ServerContext* context, const v1::GraspRequest& request,
                                    const char* stage, absl::string_view detail) {
  metrics_->nonfinite->Add({{"stage", stage}}).Increment();
  LogEvent(context, request, "nonfinite_result",
           {{"stage", stage}, {"detail", std::string(detail)}});
}

void GatewayService::LogUnenforcedParts(grpc::ServerContext* context,
                                        const v1::GraspRequest& request,
                                        const std::vector<std::string>& parts) {
  metrics_->unenforced->Add({{"stage", "forbidden_region"}, {"outcome", "accepted"}})
      .Increment(static_cast<double>(parts.size()));
  LogEvent(context, request, "unenforced_forbidden_parts",
           {{"forbidden_region", "first_part"}, {"parts", parts}});
}

absl::Status GatewayService::NonFinite(grpc::ServerContext* context,
                                       const v1::GraspRequest& request, const char* stage,
                                       const absl::Status& found, v1::GraspResponse* response) {
  CountNonFinite(context, request, stage, found.message());
  // GraspStream writes the response of a failed request too: nothing non-finite goes with it.
  response->clear_pose();
  response->clear_contacts();
  response->mutable_sample()->clear_particles();
  response->mutable_sample()->clear_lookahead();
  response->mutable_physics()->clear_result();
  if (found.code() == absl::StatusCode::kInternal) return rpc::Annotate(found, stage);
  return absl::InternalError(absl::StrCat(stage, ": ", convert::kNonFiniteResult, " (",
                                          found.message(), "); no grasp is returned"));
}

GatewayService::~GatewayService() = default;

namespace {

// Calls one stage with the caller's deadline and cancellation propagated, retrying UNAVAILABLE
// on another replica (round_robin moves on) with backoff, never past the caller's deadline.
template <typename Call>
absl::Status CallStage(grpc::ServerContext* server_context, v1::Stage stage, int max_attempts,
                       double backoff_s, v1::StageReport* report, Call call) {
  const absl::Time start = absl::Now();
  grpc::Status status;
  int attempt = 0;
  for (attempt = 1; attempt <= max_attempts; ++attempt) {
    std::unique_ptr<grpc::ClientContext> ctx =
        server_context != nullptr ? grpc::ClientContext::FromServerContext(*server_context)
                                  : std::make_unique<grpc::ClientContext>();
    if (server_context == nullptr) {
      ctx->set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(600));
    }
    status = call(ctx.get());
    if (status.error_code() != grpc::StatusCode::UNAVAILABLE || attempt == max_attempts) break;
    const auto wake =
        std::chrono::system_clock::now() +
        std::chrono::microseconds(static_cast<int64_t>(backoff_s * 1e6 * (1 << (attempt - 1))));
    if (server_context != nullptr &&
        (server_context->IsCancelled() || wake >= server_context->deadline())) {
      break;
    }
    std::this_thread::sleep_until(wake);
  }
  report->set_stage(stage);
  report->set_attempts(std::min(attempt, max_attempts));
  report->set_duration_s(Seconds(start));
  report->set_code(v1::StageCodeOf(static_cast<absl::StatusCode>(status.error_code())));
  report->set_message(status.error_message());
  // A stage's BadRequest names a field of the request the gateway built (SampleRequest.points),
  // not of the caller's: the caller's details name only what the gateway's own checks found.
  absl::Status result = rpc::FromGrpcStatus(status);
  result.ErasePayload(status::kFieldPayloadUrl);
  return rpc::Annotate(result, v1::StageName(stage));
}

}  // namespace

absl::Status GatewayService::RunPipeline(grpc::ServerContext* context,
                                         const v1::GraspRequest& request,
                                         v1::GraspResponse* response) {
  const absl::Time start = absl::Now();
  response->set_request_id(request.request_id());
  RETURN_IF_ERROR(ValidateGraspRequest(request));

  auto record = [&](const v1::StageReport& report) {
    metrics_->stage_seconds
        ->Add({{"stage", v1::StageName(report.stage())}},
              prometheus::Histogram::BucketBoundaries{0.001, 0.005, 0.01, 0.05, 0.1, 0.25, 0.5, 1,
                                                      2.5, 5, 10, 30})
        .Observe(report.duration_s());
    metrics_->stage_results
        ->Add(
            {{"stage", v1::StageName(report.stage())}, {"code", v1::StageCodeName(report.code())}})
        .Increment();
  };

  // The object the stages see: the caller's, or the built-in example of its category.
  v1::ObjectModel object = request.object();
  RETURN_IF_ERROR(CompleteObject(request.example_seed(), options_.mesh_sample_points, &object));
  if (request.return_grounding()) {
    *response->mutable_object_points()->mutable_xyz() = object.points().xyz();
  }

  // 1. Parse.
  v1::ParseRequest parse_request;
  parse_request.set_category(object.category());
  parse_request.set_instruction(request.instruction());
  parse_request.set_backend(request.parser_backend());
  v1::ParseResponse* parse = response->mutable_parse();
  {
    v1::StageReport* report = response->add_stages();
    absl::Status s = CallStage(
        context, v1::STAGE_PARSE, options_.max_stage_attempts, options_.retry_backoff_s, report,
        [&](grpc::ClientContext* ctx) { return parser_->Parse(ctx, parse_request, parse); });
    record(*report);
    RETURN_IF_ERROR(s);
  }
  // A negation with no part to forbid never reaches the sampler unless the caller opted in.
  for (const v1::UnresolvedNegation& u : parse->unresolved()) {
    RETURN_IF_ERROR(Unenforced(request, "parse", DescribeUnresolved(u, *parse, object.category()),
                               metrics_->unenforced, response));
  }

  // 2. Ground the enforced forbidden parts: every flagged part (forbidden_region UNION) or the
  // first named only (FIRST_PART, the paper's Sec. 3.2); F is their union.
  std::vector<std::string> unenforced_parts;
  const std::vector<std::string> enforced_parts =
      EnforcedForbiddenParts(*parse, request.forbidden_region(), &unenforced_parts);
  if (!unenforced_parts.empty()) {
    LogUnenforcedParts(context, request, unenforced_parts);
    for (const std::string& name : unenforced_parts) response->add_unenforced_forbidden_parts(name);
  }
  std::vector<int> forbidden_indices;
  std::vector<ForbiddenPart> forbidden_parts;
  if (!enforced_parts.empty()) {
    v1::GroundRequest ground_request;
    *ground_request.mutable_points() = object.points();
    ground_request.set_category(object.category());
    ground_request.set_backend(request.grounding_backend());
    for (const auto& part : parse->parts()) ground_request.add_vocabulary(part.name());
    for (const std::string& name : enforced_parts) ground_request.add_forbidden(name);
    if (object.point_labels_size() > 0) {
      *ground_request.mutable_object_point_labels() = object.point_labels();
      *ground_request.mutable_object_part_names() = object.part_names();
    }
    v1::GroundResponse ground;
    v1::StageReport* report = response->add_stages();
    absl::Status s = CallStage(
        context, v1::STAGE_GROUND, options_.max_stage_attempts, options_.retry_backoff_s, report,
        [&](grpc::ClientContext* ctx) { return grounding_->Ground(ctx, ground_request, &ground); });
    record(*report);
    RETURN_IF_ERROR(s);
    forbidden_indices.assign(ground.forbidden_indices().begin(), ground.forbidden_indices().end());
    if (request.return_grounding()) *response->mutable_grounding() = ground;
    // A part grounding is unsure of everywhere is no better than an empty region: its points
    // leave F and the caller decides, as for a part with no point (issue 22, item 3).
    for (const LowConfidencePart& low :
         LowConfidenceForbidden(ground_request, ground, options_.min_forbidden_confidence)) {
      forbidden_indices.erase(std::remove_if(forbidden_indices.begin(), forbidden_indices.end(),
                                             [&](int idx) {
                                               return idx >= 0 && idx < ground.labels_size() &&
                                                      ground.labels(idx) == low.label;
                                             }),
                              forbidden_indices.end());
      RETURN_IF_ERROR(Unenforced(
          request, "ground",
          absl::StrCat("ground: the region of ", low.name, " was dropped for low confidence (its ",
                       low.points, " points all below min_forbidden_confidence ",
                       options_.min_forbidden_confidence, ", highest ", low.highest, ")"),
          metrics_->unenforced, response));
    }
    if (forbidden_indices.empty()) {
      // Counted like the paper's ungrounded cases (Appendix "Metrics").
      response->set_no_region(true);
      metrics_->no_region->Add({}).Increment();
    }
    // Every forbidden part needs points: one that grounds to none would be dropped silently.
    const std::vector<std::string> missing = UngroundedForbidden(ground_request, ground);
    if (!missing.empty()) {
      RETURN_IF_ERROR(Unenforced(
          request, "ground",
          absl::StrCat("ground: no point of the object was labelled ", absl::StrJoin(missing, ", "),
                       ground.empty_reason().empty() ? "" : " (" + ground.empty_reason() + ")"),
          metrics_->unenforced, response));
    }
    // One prompt B and region per part left with points (a part dropped above has none).
    ASSIGN_OR_RETURN(forbidden_parts,
                     SplitForbiddenRegion(enforced_parts, object.category(), ground_request, ground,
                                          forbidden_indices));
  } else {
    v1::StageReport* report = response->add_stages();
    report->set_stage(v1::STAGE_GROUND);
    report->set_code(v1::STAGE_CODE_SKIPPED);
    report->set_message("instruction forbids no part");
  }
  response->set_forbidden_points(static_cast<int>(forbidden_indices.size()));

  // 3. Sample.
  v1::SampleRequest sample_request;
  *sample_request.mutable_points() = object.points();
  sample_request.set_prompt_a(parse->prompt_a());
  SetSamplerForbiddenParts(forbidden_parts, forbidden_indices, &sample_request);
  *sample_request.mutable_steering() = request.steering();
  sample_request.set_record_lookahead(request.return_lookahead());
  if (request.steering().mode() == v1::STEERING_MODE_SINGLE) {
    // The baseline row conditions on the raw (mixed) instruction, unsteered; F stays for the
    // selection and the clearances.
    sample_request.set_prompt_a(request.instruction());
    SetSamplerForbiddenParts({}, forbidden_indices, &sample_request);
  }
  v1::SampleResponse* sample = response->mutable_sample();
  {
    v1::StageReport* report = response->add_stages();
    absl::Status s = CallStage(
        context, v1::STAGE_SAMPLE, options_.max_stage_attempts, options_.retry_backoff_s, report,
        [&](grpc::ClientContext* ctx) { return sampler_->Sample(ctx, sample_request, sample); });
    record(*report);
    // The sampler's own refusal of a non-finite result counts like the gateway's.
    if (s.code() == absl::StatusCode::kInternal &&
        absl::StrContains(s.message(), convert::kNonFiniteResult)) {
      CountNonFinite(context, request, "sample", s.message());
    }
    RETURN_IF_ERROR(s);
  }
  if (sample->particles_size() == 0 || sample->selected() < 0 ||
      sample->selected() >= sample->particles_size()) {
    return absl::InternalError("sample: sampler returned no selected particle");
  }
  if (absl::Status finite = CheckSampleFinite(*sample); !finite.ok()) {
    return NonFinite(context, request, "sample", finite, response);
  }
  // 4. Validate (optional). With physics_checked_selection the sampler's refined candidates are
  // validated in its selection order and the first stable one is returned; otherwise (or when
  // none is stable) the sampler's choice.
  int chosen_index = sample->selected();
  v1::PhysicsStatus* physics = response->mutable_physics();
  if (!request.validate()) {
    physics->set_state(v1::PHYSICS_STATE_SKIPPED);
  } else if (object.mesh().triangles_size() == 0) {
    if (request.physics_required()) {
      return status::InvalidFieldError("object.mesh",
                                       "validate: object.mesh is required for physics");
    }
    physics->set_state(v1::PHYSICS_STATE_UNAVAILABLE);
  } else {
    std::vector<int> candidates = {chosen_index};
    if (request.physics_checked_selection()) {
      for (int k : sample->diagnostics().candidate_order()) {
        if (k >= 0 && k < sample->particles_size() && k != chosen_index) candidates.push_back(k);
      }
    }
    int tried = 0;
    for (int k : candidates) {
      v1::ValidateRequest validate_request;
      *validate_request.mutable_object() = object;
      *validate_request.add_poses() = sample->particles(k).pose();
      *validate_request.mutable_config() = request.sim();
      v1::ValidateResponse validated;
      v1::StageReport* report = response->add_stages();
      absl::Status s = CallStage(context, v1::STAGE_VALIDATE, options_.max_stage_attempts,
                                 options_.retry_backoff_s, report, [&](grpc::ClientContext* ctx) {
                                   return physics_->Validate(ctx, validate_request, &validated);
                                 });
      record(*report);
      if (s.ok() && validated.results_size() == 1 && validated.results(0).code() != 0) {
        // The pose's own status (physics.proto PoseResult.code): joints outside limits, or a
        // simulation that gave a non-finite number (INTERNAL).
        const absl::Status pose_status(static_cast<absl::StatusCode>(validated.results(0).code()),
                                       validated.results(0).error());
        if (pose_status.code() == absl::StatusCode::kInternal) {
          return NonFinite(context, request, "validate", pose_status, response);
        }
        return rpc::Annotate(pose_status, "validate");
      }
      if (s.ok() && validated.results_size() == 1) {
        if (absl::Status finite = convert::CheckFinite(validated.results(0), "physics.result");
            !finite.ok()) {
          return NonFinite(context, request, "validate", finite, response);
        }
        ++tried;
        // The first candidate's verdict stands unless a later one is stable.
        if (tried == 1 || validated.results(0).stable()) {
          physics->set_state(v1::PHYSICS_STATE_VALIDATED);
          *physics->mutable_result() = validated.results(0);
          chosen_index = k;
        }
        if (validated.results(0).stable()) break;
      } else if (request.physics_required() || s.code() == absl::StatusCode::kInvalidArgument ||
                 s.code() == absl::StatusCode::kDeadlineExceeded ||
                 s.code() == absl::StatusCode::kCancelled) {
        return s.ok() ? absl::InternalError("validate: wrong result count") : s;
      } else {
        if (tried == 0) physics->set_state(v1::PHYSICS_STATE_UNAVAILABLE);
        break;
      }
    }
    response->set_physics_candidates_tried(tried);
  }

  // A copy: trimming the particle list below would invalidate a reference into it.
  const v1::Particle chosen = sample->particles(chosen_index);
  sample->set_selected(chosen_index);
  *response->mutable_pose() = chosen.pose();
  *response->mutable_contacts() = chosen.contacts();
  if (!request.return_all_particles()) {
    sample->clear_particles();
    *sample->add_particles() = chosen;
    sample->set_selected(0);
  }
  response->set_total_s(Seconds(start));
  return absl::OkStatus();
}

grpc::Status GatewayService::Grasp(grpc::ServerContext* context, const v1::GraspRequest* request,
                                   v1::GraspResponse* response) {
  if (absl::Status auth = options_.auth.Check(*context); !auth.ok()) {
    return rpc::ToGrpcStatus(auth);
  }
  rpc::ServiceHost::Ticket ticket;
  if (host_ != nullptr) {
    absl::Status admitted = host_->Admit(context, &ticket);
    if (!admitted.ok()) return rpc::ToGrpcStatus(admitted);
  }
  absl::Status status = RunPipeline(context, *request, response);
  response->set_code(static_cast<int>(status.code()));
  if (!status.ok()) response->set_error(std::string(status.message()));
  return rpc::ToGrpcStatus(status);
}

grpc::Status GatewayService::GraspStream(
    grpc::ServerContext* context,
    grpc::ServerReaderWriter<v1::GraspResponse, v1::GraspRequest>* stream) {
  if (absl::Status auth = options_.auth.Check(*context); !auth.ok()) {
    return rpc::ToGrpcStatus(auth);
  }
  // Reader on this thread, a bounded pool of workers; every request read gets exactly one
  // response written (errors included), so a batch client can account for each.
  // mu guards queue and done_reading; a waiter in Await wakes when a change under mu makes its
  // condition true.
  absl::Mutex mu;
  std::deque<v1::GraspRequest> queue;
  bool done_reading = false;
  absl::Mutex write_mu;  // one Write at a time
  std::atomic<int64_t> counter{0};
  const int workers = std::max(1, options_.stream_concurrency);
  const auto has_work = [&] { return !queue.empty() || done_reading; };
  // Back-pressure: hold reading while the queue is deep.
  const auto has_room = [&] { return queue.size() < 2 * static_cast<size_t>(workers); };

  auto worker = [&] {
    for (;;) {
      v1::GraspRequest request;
      {
        absl::MutexLock lock(&mu);
        mu.Await(absl::Condition(&has_work));
        if (queue.empty()) return;
        request = std::move(queue.front());
        queue.pop_front();
      }
      v1::GraspResponse response;
      absl::Status status;
      rpc::ServiceHost::Ticket ticket;
      if (host_ != nullptr) status = host_->Admit(context, &ticket);
      if (status.ok()) status = RunPipeline(context, request, &response);
      response.set_request_id(request.request_id());
      response.set_code(static_cast<int>(status.code()));
      if (!status.ok()) response.set_error(std::string(status.message()));
      absl::MutexLock lock(&write_mu);
      stream->Write(response);
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(workers);
  for (int i = 0; i < workers; ++i) pool.emplace_back(worker);

  v1::GraspRequest request;
  while (stream->Read(&request)) {
    metrics_->stream_requests->Add({}).Increment();
    if (request.request_id().empty()) {
      request.set_request_id(absl::StrCat("stream-", counter.fetch_add(1)));
    }
    absl::MutexLock lock(&mu);
    mu.Await(absl::Condition(&has_room));
    queue.push_back(std::move(request));
  }
  {
    absl::MutexLock lock(&mu);
    done_reading = true;
  }
  for (auto& t : pool) t.join();
  if (context->IsCancelled()) return grpc::Status(grpc::StatusCode::CANCELLED, "stream cancelled");
  return grpc::Status::OK;
}

}  // namespace negrasp::gateway
