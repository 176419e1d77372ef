// Fuzz target: any bytes parsed as a GraspRequest must pass or fail the gateway's validation
// with a Status, and a request that passes must be safe to convert for the stages.
#include <google/protobuf/stubs/logging.h>

#include <cstdint>

#include "common/convert/convert.h"
#include "gateway.pb.h"
#include "services/gateway/request_validation.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  // Invalid UTF-8 in string fields is an expected parse failure; keep protobuf's log quiet.
  static google::protobuf::LogSilencer* const silence = new google::protobuf::LogSilencer();
  (void)silence;
  negrasp::v1::GraspRequest request;
  if (!request.ParseFromArray(data, static_cast<int>(size))) return 0;
  if (negrasp::gateway::ValidateGraspRequest(request).ok()) {
    (void)negrasp::convert::MeshFromProto(request.object().mesh());
    (void)negrasp::convert::CloudFromProto(request.object().points());
  }
  return 0;
}
