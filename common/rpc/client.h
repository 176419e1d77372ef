#pragma once
// Channels to negrasp services: one channel per downstream service, a list of replicas behind
// round_robin, a retry policy for UNAVAILABLE, explicit max message size, optional (m)TLS.
//
//   absl::StatusOr<std::shared_ptr<grpc::Channel>> channel =
//       MakeChannel("127.0.0.1:7101,127.0.0.1:7102", ChannelOptions{});
//
// A target with commas becomes "ipv4:a,b" (docs/reference.md, Serving); a "dns:" or other scheme
// is passed through.

#include <memory>
#include <string>

#include "absl/status/statusor.h"

namespace grpc {
class Channel;
}

namespace negrasp::rpc {

struct ChannelOptions {
  int max_message_bytes = 64 << 20;
  // Retry policy for UNAVAILABLE (idempotent calls only). 1 disables retries.
  int max_attempts = 3;
  double initial_backoff_s = 0.05;
  double max_backoff_s = 0.5;
  // TLS: CA to verify the server; client cert/key for mutual TLS. Empty = plaintext.
  std::string ca_file;
  std::string cert_file;
  std::string key_file;
  // Expected server name in its certificate (override for tests; empty = from target).
  std::string server_name_override;
};

// INVALID_ARGUMENT naming the option and path when ca_file, cert_file or key_file cannot be
// read or holds no PEM block; FAILED_PRECONDITION when a client certificate comes without its
// key (or the key without it), or either without ca_file (mutual TLS over plaintext cannot be
// honoured). Never falls back to plaintext or to the system roots.
absl::StatusOr<std::shared_ptr<grpc::Channel>> MakeChannel(const std::string& target,
                                                           const ChannelOptions& options);

// The target string gRPC sees for a comma-separated replica list.
std::string NormalizeTarget(const std::string& target);

}  // namespace negrasp::rpc
