// Fuzz target: any bytes parsed as a GraspRequest must pass or fail the gateway's validation
// with a Status, and a request that passes must be safe to convert for the stages and inside
// the contract's geometry bounds (every coordinate within kMaxObjectCoordinate_m, each bounding
// box within [kMinObjectExtent_m, kMaxObjectExtent_m]). The same bytes read as a GraspResponse
// exercise the output checks: they pass only when every pose and contact number is finite.
#include <google/protobuf/stubs/logging.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>

#include "common/convert/convert.h"
#include "common/convert/message_checks.h"
#include "negrasp/v1/gateway.pb.h"
#include "services/gateway/request_validation.h"

namespace {

using FloatField = google::protobuf::RepeatedField<float>;

// Aborts (a crash the fuzzer reports) when validated geometry breaks the contract's bounds.
void RequireInBounds(const FloatField& xyz) {
  for (float v : xyz) {
    if (!(std::fabs(v) <= negrasp::v1::kMaxObjectCoordinate_m)) std::abort();
  }
  if (xyz.size() < 3) return;
  const double extent_m = negrasp::convert::BoundingBoxExtent_m(xyz);
  constexpr double kSlack = negrasp::convert::kExtentFloatSlack;
  if (extent_m < negrasp::v1::kMinObjectExtent_m * (1 - kSlack) ||
      extent_m > negrasp::v1::kMaxObjectExtent_m * (1 + kSlack)) {
    std::abort();
  }
}

void RequireFinite(const FloatField& values) {
  for (float v : values) {
    if (!std::isfinite(v)) std::abort();
  }
}

void CheckResponse(const negrasp::v1::GraspResponse& response) {
  if (negrasp::convert::CheckFinite(response.pose(), "pose").ok()) {
    RequireFinite(response.pose().translation());
    RequireFinite(response.pose().axis_angle());
    RequireFinite(response.pose().joints());
  }
  for (const auto& c : response.contacts()) {
    if (negrasp::convert::CheckFinite(c, "contact").ok()) {
      RequireFinite(c.xyz());
      if (!std::isfinite(c.occupancy())) std::abort();
    }
  }
  if (negrasp::convert::CheckFinite(response.physics().result(), "result").ok() &&
      !std::isfinite(response.physics().result().max_penetration_m())) {
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  // Invalid UTF-8 in string fields is an expected parse failure; keep protobuf's log quiet.
  static google::protobuf::LogSilencer* const silence = new google::protobuf::LogSilencer();
  (void)silence;
  negrasp::v1::GraspRequest request;
  if (request.ParseFromArray(data, static_cast<int>(size)) &&
      negrasp::gateway::ValidateGraspRequest(request).ok()) {
    (void)negrasp::convert::MeshFromProto(request.object().mesh());
    (void)negrasp::convert::CloudFromProto(request.object().points());
    RequireInBounds(request.object().mesh().vertices());
    RequireInBounds(request.object().points().xyz());
  }
  negrasp::v1::GraspResponse response;
  if (response.ParseFromArray(data, static_cast<int>(size))) CheckResponse(response);
  return 0;
}
