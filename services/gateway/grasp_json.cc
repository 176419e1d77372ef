#include "services/gateway/grasp_json.h"

#include <google/protobuf/util/json_util.h>

#include <chrono>

#include "absl/base/call_once.h"
#include "absl/strings/str_cat.h"
#include "common/rpc/client.h"
#include "google/rpc/status.pb.h"
#include "negrasp/v1/gateway.grpc.pb.h"
#include "nlohmann/json.hpp"

namespace negrasp::gateway {
namespace {

// The gRPC code names of google.rpc.Code, for the error body's "status".
const char* CodeName(grpc::StatusCode code) {
  static const char* kNames[] = {"OK",
                                 "CANCELLED",
                                 "UNKNOWN",
                                 "INVALID_ARGUMENT",
                                 "DEADLINE_EXCEEDED",
                                 "NOT_FOUND",
                                 "ALREADY_EXISTS",
                                 "PERMISSION_DENIED",
                                 "RESOURCE_EXHAUSTED",
                                 "FAILED_PRECONDITION",
                                 "ABORTED",
                                 "OUT_OF_RANGE",
                                 "UNIMPLEMENTED",
                                 "INTERNAL",
                                 "UNAVAILABLE",
                                 "DATA_LOSS",
                                 "UNAUTHENTICATED"};
  const int i = static_cast<int>(code);
  return i >= 0 && i < static_cast<int>(std::size(kNames)) ? kNames[i] : "UNKNOWN";
}

rpc::HttpResponse Error(grpc::StatusCode code, const std::string& message) {
  const nlohmann::json body = {
      {"code", static_cast<int>(code)}, {"status", CodeName(code)}, {"message", message}};
  return {HttpStatusOf(code), "application/json", body.dump() + "\n"};
}

// The gateway's error, with the typed details of its google.rpc.Status (a BadRequest naming the
// field of an INVALID_ARGUMENT) in their proto3 JSON form, "@type" and all.
rpc::HttpResponse Error(const grpc::Status& status) {
  rpc::HttpResponse http = Error(status.error_code(), status.error_message());
  google::rpc::Status details;
  std::string json;
  if (status.error_details().empty() || !details.ParseFromString(status.error_details()) ||
      details.details_size() == 0 ||
      !google::protobuf::util::MessageToJsonString(details, &json).ok()) {
    return http;
  }
  nlohmann::json body = nlohmann::json::parse(http.body);
  body["details"] = nlohmann::json::parse(json)["details"];
  http.body = body.dump() + "\n";
  return http;
}

}  // namespace

int HttpStatusOf(grpc::StatusCode code) {
  switch (code) {
    case grpc::StatusCode::OK:
      return 200;
    case grpc::StatusCode::INVALID_ARGUMENT:
    case grpc::StatusCode::FAILED_PRECONDITION:
    case grpc::StatusCode::OUT_OF_RANGE:
      return 400;
    case grpc::StatusCode::UNAUTHENTICATED:
      return 401;
    case grpc::StatusCode::PERMISSION_DENIED:
      return 403;
    case grpc::StatusCode::NOT_FOUND:
      return 404;
    case grpc::StatusCode::ALREADY_EXISTS:
    case grpc::StatusCode::ABORTED:
      return 409;
    case grpc::StatusCode::RESOURCE_EXHAUSTED:
      return 429;
    case grpc::StatusCode::CANCELLED:
      return 499;
    case grpc::StatusCode::UNIMPLEMENTED:
      return 501;
    case grpc::StatusCode::UNAVAILABLE:
      return 503;
    case grpc::StatusCode::DEADLINE_EXCEEDED:
      return 504;
    default:
      return 500;
  }
}

std::function<std::shared_ptr<grpc::Channel>()> SelfChannel(const rpc::ServerOptions& options,
                                                            const rpc::ServiceHost* host) {
  struct Self {
    absl::once_flag once;
    std::shared_ptr<grpc::Channel> channel;
  };
  auto self = std::make_shared<Self>();
  return [self, options, host]() -> std::shared_ptr<grpc::Channel> {
    if (!options.tls.cert_file.empty()) return nullptr;
    absl::call_once(self->once, [&] {
      std::string address = options.listen.substr(0, options.listen.rfind(':'));
      if (address.empty() || address == "0.0.0.0" || address == "[::]" || address == "*") {
        address = "127.0.0.1";
      }
      rpc::ChannelOptions loopback;
      loopback.max_message_bytes = options.max_message_bytes;
      loopback.max_attempts = 1;  // no retry of the whole call: the stages retry
      // Plaintext with no certificate files: MakeChannel has nothing to refuse; were it to, the
      // handler answers UNIMPLEMENTED as for a TLS gateway.
      absl::StatusOr<std::shared_ptr<grpc::Channel>> channel =
          rpc::MakeChannel(absl::StrCat(address, ":", host->grpc_port()), loopback);
      if (channel.ok()) self->channel = *std::move(channel);
    });
    return self->channel;
  };
}

rpc::HttpHandler MakeGraspJsonHandler(std::function<std::shared_ptr<grpc::Channel>()> channel,
                                      double timeout_s) {
  return [channel = std::move(channel), timeout_s](const rpc::HttpRequest& http) {
    const std::shared_ptr<grpc::Channel> self = channel();
    if (self == nullptr) {
      return Error(grpc::StatusCode::UNIMPLEMENTED,
                   "POST /v1/grasp is off: the gRPC port uses TLS and this HTTP port does not");
    }
    v1::GraspRequest request;
    if (auto parsed = google::protobuf::util::JsonStringToMessage(http.body, &request);
        !parsed.ok()) {
      return Error(grpc::StatusCode::INVALID_ARGUMENT,
                   absl::StrCat("body is not a GraspRequest in proto3 JSON: ",
                                std::string(parsed.message())));
    }
    grpc::ClientContext ctx;
    ctx.set_deadline(std::chrono::system_clock::now() +
                     std::chrono::milliseconds(static_cast<int64_t>(timeout_s * 1000)));
    for (const char* header : {"authorization", "x-request-id"}) {
      if (auto it = http.headers.find(header); it != http.headers.end()) {
        ctx.AddMetadata(header, it->second);
      }
    }
    v1::GraspResponse response;
    const grpc::Status status = v1::GraspGateway::NewStub(self)->Grasp(&ctx, request, &response);
    if (!status.ok()) return Error(status);
    std::string json;
    (void)google::protobuf::util::MessageToJsonString(response, &json);
    return rpc::HttpResponse{200, "application/json", json + "\n"};
  };
}

}  // namespace negrasp::gateway
