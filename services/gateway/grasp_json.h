#pragma once
// POST /v1/grasp on the gateway's HTTP port, for robot stacks without gRPC: the proto3 JSON
// mapping of GraspRequest in and of GraspResponse out, as gRPC-JSON transcoding does
// (lowerCamelCase names out, proto names also accepted in, int64 as strings, enums by name).
//
//   host.AddHttpHandler("POST", "/v1/grasp", MakeGraspJsonHandler(self_channel, 300));
//
// The handler calls the gateway's own gRPC port, so message limits, validation, admission,
// bearer tokens (the Authorization header is passed on as metadata), x-request-id and the
// deadline are those of a gRPC call. An error is a google.rpc.Status in JSON,
// {"code": 3, "status": "INVALID_ARGUMENT", "message": "..."}, with the HTTP status of its code
// (docs/reference.md, Serving). Not TLS: the HTTP port is plaintext, so a gateway whose gRPC
// port uses TLS answers 501 here rather than accept tokens in the clear.

#include <grpcpp/grpcpp.h>

#include <functional>
#include <memory>

#include "common/rpc/metrics_http.h"
#include "common/rpc/server.h"

namespace negrasp::gateway {

// INVALID_ARGUMENT and FAILED_PRECONDITION -> 400, UNAUTHENTICATED -> 401, PERMISSION_DENIED
// -> 403, NOT_FOUND -> 404, RESOURCE_EXHAUSTED -> 429, UNIMPLEMENTED -> 501, UNAVAILABLE -> 503,
// DEADLINE_EXCEEDED -> 504, CANCELLED -> 499, anything else -> 500.
int HttpStatusOf(grpc::StatusCode code);

// A channel to `host`'s own gRPC port (loopback when it listens on every address), made on the
// first call, when the port is known; null when the gRPC port uses TLS. REQUIRES: `host`
// outlives the returned function.
std::function<std::shared_ptr<grpc::Channel>()> SelfChannel(const rpc::ServerOptions& options,
                                                            const rpc::ServiceHost* host);

// `channel` is called on each request (after the server started) and returns a channel to the
// gateway's own gRPC port, or null when there is none to use (TLS). `timeout_s` is the deadline
// of each call.
rpc::HttpHandler MakeGraspJsonHandler(std::function<std::shared_ptr<grpc::Channel>()> channel,
                                      double timeout_s);

}  // namespace negrasp::gateway
