// Integration tests of issue 17 over the real binaries: a negation the parser cannot tie to a
// part, or a forbidden part grounding finds no point for, never reaches the sampler unless the
// caller opted in (GraspRequest.accept_unresolved_negation); with the opt-in the grasp comes back
// with a warning naming what was not enforced. A forbidden part whose points all have a
// grounding confidence below the gateway's --min_forbidden_confidence counts as one with no
// point (issue 22, item 3). With several forbidden parts every one is avoided unless the caller
// asks for the paper's first-part rule, which names the parts it leaves out, and a part dropped
// for low confidence leaves the others enforced (issue 16, item 4).
#include <grpcpp/grpcpp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <set>
#include <string>
#include <utility>

#include "absl/strings/str_format.h"
#include "common/convert/convert.h"
#include "common/objects/objects.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "negrasp/v1/gateway.grpc.pb.h"
#include "tests/integration/cluster_suite.h"

namespace negrasp {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::IsEmpty;

constexpr char kSampleMethod[] = "GraspSampler/Sample";

// The points a return_grounding response labels `part` (a parse.parts name): how many, and the
// highest grounding confidence among them.
struct PartConfidence {
  int points = 0;
  float highest = 0;
};
PartConfidence ConfidenceOf(const v1::GraspResponse& response, const std::string& part) {
  int label = -1;
  for (int k = 0; k < response.parse().parts_size(); ++k) {
    if (response.parse().parts(k).name() == part) label = k;
  }
  PartConfidence out;
  const v1::GroundResponse& ground = response.grounding();
  for (int i = 0; i < ground.labels_size(); ++i) {
    if (ground.labels(i) != label) continue;
    ++out.points;
    out.highest = std::max(out.highest, ground.confidence(i));
  }
  return out;
}

class NegationSafetyTest : public testing::ClusterSuite {
 protected:
  static void SetUpTestSuite() {
    testing::ClusterOptions options;
    options.start_physics = false;
    StartCluster(options);
  }

  static grpc::Status GraspOn(const testing::ServiceProcess& gateway,
                              const v1::GraspRequest& request, v1::GraspResponse* response) {
    auto stub = v1::GraspGateway::NewStub(testing::ChannelTo(gateway));
    grpc::ClientContext ctx;
    ctx.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(120));
    return stub->Grasp(&ctx, request, response);
  }
  grpc::Status Grasp(const v1::GraspRequest& request, v1::GraspResponse* response) {
    return GraspOn(cluster_->gateway(), request, response);
  }
  // A gateway on the cluster's workers that drops a forbidden part whose points all have a
  // grounding confidence below `threshold` (--min_forbidden_confidence).
  static absl::StatusOr<std::unique_ptr<testing::ServiceProcess>> StrictGateway(double threshold) {
    auto gateway = testing::ServiceProcess::Start(
        "negrasp-gateway", {"--parser=" + cluster_->parser().address(),
                            "--grounding=" + cluster_->grounding().address(),
                            "--sampler=" + cluster_->sampler().address(), "--physics=127.0.0.1:1",
                            absl::StrFormat("--min_forbidden_confidence=%.9g", threshold)});
    if (!gateway.ok()) return gateway.status();
    if (absl::Status serving = (*gateway)->WaitServing(); !serving.ok()) return serving;
    return gateway;
  }
  static int SamplerCalls() {
    const std::string log = cluster_->sampler().ReadLog();
    int n = 0;
    for (size_t at = log.find(kSampleMethod); at != std::string::npos;
         at = log.find(kSampleMethod, at + 1)) {
      ++n;
    }
    return n;
  }

  // On a gateway with --min_forbidden_confidence=`threshold`, `request` is refused before the
  // sampler for `part` (whose points' confidences are `c`) and, with accept_unresolved_negation,
  // grasped with that as its one warning: the answer is `accepted`.
  void ExpectDroppedForLowConfidence(v1::GraspRequest request, double threshold,
                                     const std::string& part, const PartConfidence& c,
                                     v1::GraspResponse* accepted) {
    const std::string dropped = absl::StrFormat(
        "ground: the region of %s was dropped for low confidence (its %d points all below "
        "min_forbidden_confidence %g, highest %g)",
        part, c.points, threshold, c.highest);
    auto strict = StrictGateway(threshold);
    ASSERT_TRUE(strict.ok()) << strict.status();
    request.set_accept_unresolved_negation(false);
    const int before = SamplerCalls();
    v1::GraspResponse refused;
    grpc::Status s = GraspOn(**strict, request, &refused);
    EXPECT_EQ(s.error_code(), grpc::StatusCode::FAILED_PRECONDITION) << s.error_message();
    EXPECT_EQ(s.error_message(),
              dropped + "; set accept_unresolved_negation to grasp without this constraint");
    EXPECT_EQ(SamplerCalls(), before);

    request.set_accept_unresolved_negation(true);
    s = GraspOn(**strict, request, accepted);
    ASSERT_TRUE(s.ok()) << s.error_message();
    EXPECT_THAT(accepted->warnings(), ElementsAre(dropped));
    EXPECT_EQ(accepted->pose().joints_size(), 22);
  }

  // FAILED_PRECONDITION with exactly `message`, and the sampler was never called.
  void ExpectRefusedBeforeTheSampler(const v1::GraspRequest& request, const std::string& message) {
    const int before = SamplerCalls();
    v1::GraspResponse response;
    const grpc::Status s = Grasp(request, &response);
    EXPECT_EQ(s.error_code(), grpc::StatusCode::FAILED_PRECONDITION) << s.error_message();
    EXPECT_EQ(s.error_message(), message);
    EXPECT_EQ(SamplerCalls(), before);
  }

  // The example mug with `instruction`, small and seeded.
  static v1::GraspRequest MugRequest(const std::string& instruction) {
    v1::GraspRequest r = testing::LocalCluster::MugRequest(/*particles=*/4, /*steps=*/5);
    r.set_instruction(instruction);
    return r;
  }

  // A mug given as 200 points on a 4 cm sphere, every point labelled mug_body: grounding's
  // `labels` backend then finds no point for the handle.
  static v1::GraspRequest BodyOnlyMugRequest(const std::string& instruction) {
    v1::GraspRequest r = MugRequest(instruction);
    r.set_example_seed(0);
    v1::ObjectModel* object = r.mutable_object();
    constexpr int kPoints = 200;
    constexpr double kRadiusM = 0.04;
    const double golden = M_PI * (3.0 - std::sqrt(5.0));
    for (int i = 0; i < kPoints; ++i) {
      const double z = 1.0 - 2.0 * (i + 0.5) / kPoints;
      const double ring = std::sqrt(1.0 - z * z);
      const double n[3] = {ring * std::cos(golden * i), ring * std::sin(golden * i), z};
      for (double c : n) {
        object->mutable_points()->add_xyz(static_cast<float>(kRadiusM * c));
        object->mutable_points()->add_normals(static_cast<float>(c));
      }
      object->add_point_labels(0);
    }
    object->add_part_names("mug_body");
    object->add_part_names("mug_handle");
    return r;
  }
};

TEST_F(NegationSafetyTest, UnknownPartFailsBeforeTheSampler) {
  ExpectRefusedBeforeTheSampler(
      MugRequest("Hold the mug by its body and do not press the trigger."),
      "parse: the negation \"do not press the trigger\" names \"trigger\", which is not a part "
      "of mug (parts: mug_body, mug_handle); set accept_unresolved_negation to grasp without "
      "this constraint");
}

TEST_F(NegationSafetyTest, NegationWithNoPartFailsBeforeTheSampler) {
  ExpectRefusedBeforeTheSampler(
      MugRequest("Pick up the mug by its handle and never point it at anyone."),
      "parse: the negation \"never point it at anyone\" names no part of mug; set "
      "accept_unresolved_negation to grasp without this constraint");
}

TEST_F(NegationSafetyTest, AcceptedUnknownPartGraspsWithAWarning) {
  v1::GraspRequest request = MugRequest("Hold the mug by its body and do not press the trigger.");
  request.set_accept_unresolved_negation(true);
  const int before = SamplerCalls();
  v1::GraspResponse response;
  const grpc::Status s = Grasp(request, &response);
  ASSERT_TRUE(s.ok()) << s.error_message();
  ASSERT_EQ(response.parse().unresolved_size(), 1);
  EXPECT_EQ(response.parse().unresolved(0).reason(), "unknown_part");
  EXPECT_EQ(response.parse().unresolved(0).part(), "trigger");
  ASSERT_EQ(response.warnings_size(), 1);
  EXPECT_THAT(response.warnings(0), HasSubstr("names \"trigger\", which is not a part of mug"));
  EXPECT_EQ(response.parse().positive_instruction(), "Hold the mug by its body.");
  EXPECT_EQ(response.pose().joints_size(), 22);
  EXPECT_EQ(SamplerCalls(), before + 1);
}

TEST_F(NegationSafetyTest, ForbiddenPartWithNoPointFailsBeforeTheSampler) {
  ExpectRefusedBeforeTheSampler(
      BodyOnlyMugRequest("Grasp the mug by the body but never touch the handle"),
      "ground: no point of the object was labelled mug_handle (no point received a forbidden "
      "name); set accept_unresolved_negation to grasp without this constraint");
}

TEST_F(NegationSafetyTest, AcceptedNoRegionGraspsWithAWarning) {
  v1::GraspRequest request =
      BodyOnlyMugRequest("Grasp the mug by the body but never touch the handle");
  request.set_accept_unresolved_negation(true);
  v1::GraspResponse response;
  const grpc::Status s = Grasp(request, &response);
  ASSERT_TRUE(s.ok()) << s.error_message();
  EXPECT_TRUE(response.no_region());
  EXPECT_EQ(response.forbidden_points(), 0);
  ASSERT_EQ(response.warnings_size(), 1);
  EXPECT_THAT(response.warnings(0), HasSubstr("no point of the object was labelled mug_handle"));
  EXPECT_EQ(response.pose().joints_size(), 22);
}

TEST_F(NegationSafetyTest, RefusalsAndAcceptancesAreCounted) {
  const auto count = [](const char* stage, const char* outcome) {
    return testing::ScrapeSample(cluster_->gateway(),
                                 std::string("negrasp_gateway_unenforced_constraints_total{") +
                                     "outcome=\"" + outcome + "\",stage=\"" + stage + "\"}");
  };
  const double refused = count("parse", "refused");
  const double accepted = count("ground", "accepted");
  v1::GraspResponse response;
  Grasp(MugRequest("Hold the mug by its body and do not press the trigger."), &response);
  v1::GraspRequest opted_in =
      BodyOnlyMugRequest("Grasp the mug by the body but never touch the handle");
  opted_in.set_accept_unresolved_negation(true);
  ASSERT_TRUE(Grasp(opted_in, &response).ok());
  EXPECT_EQ(count("parse", "refused"), refused + 1);
  EXPECT_EQ(count("ground", "accepted"), accepted + 1);
}

// The example mug's handle under a second gateway whose threshold lies just above the highest
// confidence the learned grounding gives any handle point: the region is dropped for low
// confidence, refused before the sampler, or with the opt-in grasped unconstrained with a warning.
TEST_F(NegationSafetyTest, LowConfidenceForbiddenPartCountsAsNoRegion) {
  v1::GraspRequest request = MugRequest("Grasp the mug by the body but never touch the handle");
  request.set_return_grounding(true);
  v1::GraspResponse measured;
  ASSERT_TRUE(Grasp(request, &measured).ok());
  ASSERT_EQ(measured.grounding().backend(), "learned");
  const PartConfidence handle = ConfidenceOf(measured, "mug_handle");
  ASSERT_GT(handle.points, 0);
  ASSERT_LT(handle.highest, 1.f) << "no threshold can lie above the handle's confidence";
  EXPECT_GE(handle.highest, 0.5f) << "the default threshold would drop the example's handle";
  const double threshold = (handle.highest + 1.0) / 2;

  v1::GraspResponse response;
  ASSERT_NO_FATAL_FAILURE(
      ExpectDroppedForLowConfidence(request, threshold, "mug_handle", handle, &response));
  EXPECT_TRUE(response.no_region());
  EXPECT_EQ(response.forbidden_points(), 0);
}

TEST_F(NegationSafetyTest, ResolvedNegationHasNoWarning) {
  v1::GraspResponse response;
  const grpc::Status s =
      Grasp(MugRequest("Grasp the mug by the body but never touch the handle"), &response);
  ASSERT_TRUE(s.ok()) << s.error_message();
  EXPECT_EQ(response.parse().forbidden_part(), "mug_handle");
  EXPECT_EQ(response.parse().unresolved_size(), 0);
  EXPECT_EQ(response.warnings_size(), 0);
  EXPECT_GT(response.forbidden_points(), 0);
}

// ---------------------------------------------------------------------------------------------
// GraspRequest.forbidden_region (issue 16, item 4): an instruction that forbids two parts of a
// teapot is steered away from both (UNION, the default: one prompt B per part, F their union) or,
// with FIRST_PART (the paper's rule), from the first one named only, the other reported in
// unenforced_forbidden_parts and logged. With one forbidden part both give the same grasp.

constexpr char kTeapotInstruction[] =
    "Grasp the teapot by the body but do not touch the handle or the spout";

// A procedural teapot with its points' part labels (the `labels` grounding backend), so F is
// exactly the labelled points of the forbidden parts.
v1::GraspRequest TeapotRequest(v1::ForbiddenRegion region) {
  auto teapot = objects::MakeObject("teapot", 3);
  EXPECT_TRUE(teapot.ok()) << teapot.status();
  const geometry::PointCloud cloud = objects::SampleObjectPoints(*teapot, 2048, 4);
  v1::GraspRequest r;
  r.set_request_id("teapot");
  r.set_instruction(kTeapotInstruction);
  r.mutable_object()->set_category("teapot");
  convert::CloudToProto(cloud, r.mutable_object()->mutable_points());
  r.mutable_object()->mutable_point_labels()->Add(cloud.labels.begin(), cloud.labels.end());
  for (const std::string& name : teapot->part_names) r.mutable_object()->add_part_names(name);
  r.set_grounding_backend("labels");
  r.set_parser_backend("rules");
  r.set_return_grounding(true);
  r.set_return_all_particles(true);
  r.set_forbidden_region(region);
  r.mutable_steering()->set_seed(7);
  r.mutable_steering()->set_num_particles(8);
  r.mutable_steering()->set_num_steps(10);
  return r;
}

// The indices of the request's points labelled `part` (a name of object.part_names).
std::set<int> PointsOf(const v1::GraspRequest& request, const std::string& part) {
  const auto& names = request.object().part_names();
  const int label = static_cast<int>(std::find(names.begin(), names.end(), part) - names.begin());
  std::set<int> out;
  for (int i = 0; i < request.object().point_labels_size(); ++i) {
    if (request.object().point_labels(i) == label) out.insert(i);
  }
  return out;
}

// Nearest distance (m) from the occupied contact slots of `p` to the request's points `set`.
double ContactDistance(const v1::GraspRequest& request, const v1::Particle& p,
                       const std::set<int>& set) {
  const auto& xyz = request.object().points().xyz();
  double best = INFINITY;
  for (const v1::ContactSlot& c : p.contacts()) {
    if (!(c.occupancy() > 0.5f)) continue;
    for (int i : set) {
      best = std::min<double>(best, std::hypot(c.xyz(0) - xyz[3 * i], c.xyz(1) - xyz[3 * i + 1],
                                               c.xyz(2) - xyz[3 * i + 2]));
    }
  }
  return best;
}

TEST_F(NegationSafetyTest, UnionAvoidsBothPartsWithOnePromptBEach) {
  const v1::GraspRequest request = TeapotRequest(v1::FORBIDDEN_REGION_UNSPECIFIED);
  v1::GraspResponse r;
  const grpc::Status s = Grasp(request, &r);
  ASSERT_TRUE(s.ok()) << s.error_message();
  // The rule parser flags both parts; the handle is named first.
  std::vector<std::string> flagged;
  for (const auto& part : r.parse().parts()) {
    if (part.forbidden()) flagged.push_back(part.name());
  }
  ASSERT_THAT(flagged, ElementsAre("teapot_spout", "teapot_handle"));
  EXPECT_EQ(r.parse().forbidden_part(), "teapot_handle");
  EXPECT_THAT(r.unenforced_forbidden_parts(), IsEmpty());
  EXPECT_THAT(r.warnings(), IsEmpty());

  // F is the union of both parts' points.
  const std::set<int> handle = PointsOf(request, "teapot_handle");
  const std::set<int> spout = PointsOf(request, "teapot_spout");
  ASSERT_FALSE(handle.empty());
  ASSERT_FALSE(spout.empty());
  std::set<int> both = handle;
  both.insert(spout.begin(), spout.end());
  const std::set<int> f(r.grounding().forbidden_indices().begin(),
                        r.grounding().forbidden_indices().end());
  EXPECT_EQ(f, both);
  EXPECT_EQ(r.forbidden_points(), static_cast<int>(both.size()));

  // The returned grasp keeps clear of both parts: the hand surface's clearance from F (the
  // union) is positive, and no occupied contact lies on either part.
  ASSERT_EQ(r.sample().particles_size(), 8);
  const v1::Particle& chosen = r.sample().particles(r.sample().selected());
  EXPECT_GT(chosen.clearance_m(), 0.f);
  EXPECT_GT(ContactDistance(request, chosen, handle), 0.005);
  EXPECT_GT(ContactDistance(request, chosen, spout), 0.005);
  const auto& d = r.sample().diagnostics();
  std::printf(
      "union (2 prompts B): prompt_b_rows %d, forward passes %d, model %.3f s, total %.3f s\n",
      d.prompt_b_rows(), d.forward_passes(), d.timings().model_s(), d.timings().total_s());
}

TEST_F(NegationSafetyTest, FirstPartEnforcesTheFirstNamedAndReportsTheOther) {
  const v1::GraspRequest request = TeapotRequest(v1::FORBIDDEN_REGION_FIRST_PART);
  v1::GraspResponse r;
  const grpc::Status s = Grasp(request, &r);
  ASSERT_TRUE(s.ok()) << s.error_message();
  EXPECT_THAT(r.unenforced_forbidden_parts(), ElementsAre("teapot_spout"));
  // F and prompt B are the handle's alone.
  const std::set<int> f(r.grounding().forbidden_indices().begin(),
                        r.grounding().forbidden_indices().end());
  EXPECT_EQ(f, PointsOf(request, "teapot_handle"));
  EXPECT_EQ(r.forbidden_points(), static_cast<int>(f.size()));
  EXPECT_EQ(r.parse().prompt_b(), "Grasp the teapot by the handle");
  EXPECT_THAT(cluster_->gateway().ReadLog(), HasSubstr("\"event\":\"unenforced_forbidden_parts\""));
  const auto& d = r.sample().diagnostics();
  std::printf(
      "first_part (1 prompt B): prompt_b_rows %d, forward passes %d, model %.3f s, "
      "total %.3f s\n",
      d.prompt_b_rows(), d.forward_passes(), d.timings().model_s(), d.timings().total_s());
}

// The low-confidence rule applies to each part (UNION): with the threshold between the two
// parts' highest confidences, the less certain part is dropped (refused unless accepted, then
// one warning) while the other stays enforced: F is its points alone.
TEST_F(NegationSafetyTest, LowConfidencePartIsDroppedWhileTheOtherIsEnforced) {
  v1::GraspRequest request = TeapotRequest(v1::FORBIDDEN_REGION_UNION);
  request.mutable_object()->clear_point_labels();  // the learned backend's confidences
  request.mutable_object()->clear_part_names();
  request.set_grounding_backend("learned");
  request.set_accept_unresolved_negation(true);  // the default threshold may drop a part too
  v1::GraspResponse measured;
  ASSERT_TRUE(Grasp(request, &measured).ok());
  ASSERT_EQ(measured.grounding().backend(), "learned");
  std::string low = "teapot_spout", kept = "teapot_handle";
  if (ConfidenceOf(measured, low).highest > ConfidenceOf(measured, kept).highest) {
    std::swap(low, kept);
  }
  const PartConfidence low_c = ConfidenceOf(measured, low);
  const PartConfidence kept_c = ConfidenceOf(measured, kept);
  ASSERT_GT(low_c.points, 0);
  ASSERT_GT(kept_c.points, 0);
  ASSERT_LT(low_c.highest, kept_c.highest) << "no threshold separates the two parts";
  const double threshold = (low_c.highest + kept_c.highest) / 2;
  std::printf("dropped %s (highest %.3f), kept %s (highest %.3f), threshold %.3f\n", low.c_str(),
              low_c.highest, kept.c_str(), kept_c.highest, threshold);

  v1::GraspResponse response;
  ASSERT_NO_FATAL_FAILURE(ExpectDroppedForLowConfidence(request, threshold, low, low_c, &response));
  EXPECT_THAT(response.unenforced_forbidden_parts(), IsEmpty());
  EXPECT_FALSE(response.no_region());
  EXPECT_EQ(response.forbidden_points(), kept_c.points);
}

TEST_F(NegationSafetyTest, OneForbiddenPartGivesTheSameGraspInBothModes) {
  v1::GraspRequest request = TeapotRequest(v1::FORBIDDEN_REGION_UNION);
  request.set_instruction("Grasp the teapot by the body but do not touch the handle");
  v1::GraspResponse a, b;
  ASSERT_TRUE(Grasp(request, &a).ok());
  request.set_forbidden_region(v1::FORBIDDEN_REGION_FIRST_PART);
  ASSERT_TRUE(Grasp(request, &b).ok());
  EXPECT_THAT(a.unenforced_forbidden_parts(), IsEmpty());
  EXPECT_THAT(b.unenforced_forbidden_parts(), IsEmpty());
  EXPECT_EQ(a.forbidden_points(), b.forbidden_points());
  EXPECT_GT(a.forbidden_points(), 0);
  EXPECT_EQ(a.pose().SerializeAsString(), b.pose().SerializeAsString());
  ASSERT_EQ(a.sample().particles_size(), b.sample().particles_size());
  for (int k = 0; k < a.sample().particles_size(); ++k) {
    EXPECT_EQ(a.sample().particles(k).SerializeAsString(),
              b.sample().particles(k).SerializeAsString());
  }
  EXPECT_EQ(a.sample().diagnostics().prompt_b_rows(), b.sample().diagnostics().prompt_b_rows());
}

}  // namespace
}  // namespace negrasp
