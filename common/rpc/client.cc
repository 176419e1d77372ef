#include "common/rpc/client.h"

#include <grpcpp/grpcpp.h>
#include <grpcpp/security/credentials.h>

#include "absl/strings/str_cat.h"
#include "common/rpc/files.h"

namespace negrasp::rpc {
namespace {

absl::StatusOr<std::shared_ptr<grpc::ChannelCredentials>> Credentials(
    const ChannelOptions& options) {
  const bool has_cert = !options.cert_file.empty(), has_key = !options.key_file.empty();
  if (has_cert != has_key) {
    return absl::FailedPreconditionError(absl::StrCat("cert_file '", options.cert_file,
                                                      "' and key_file '", options.key_file,
                                                      "': a client certificate needs both"));
  }
  if (options.ca_file.empty()) {
    if (has_cert) {
      return absl::FailedPreconditionError(absl::StrCat(
          "cert_file '", options.cert_file, "' without ca_file: mutual TLS needs a CA"));
    }
    return grpc::InsecureChannelCredentials();
  }
  grpc::SslCredentialsOptions ssl;
  absl::StatusOr<std::string> ca = ReadPemFile("ca_file", options.ca_file);
  if (!ca.ok()) return ca.status();
  ssl.pem_root_certs = *std::move(ca);
  if (has_cert) {
    absl::StatusOr<std::string> cert = ReadPemFile("cert_file", options.cert_file);
    if (!cert.ok()) return cert.status();
    absl::StatusOr<std::string> key = ReadPemFile("key_file", options.key_file);
    if (!key.ok()) return key.status();
    ssl.pem_cert_chain = *std::move(cert);
    ssl.pem_private_key = *std::move(key);
  }
  return grpc::SslCredentials(ssl);
}

}  // namespace

std::string NormalizeTarget(const std::string& target) {
  if (target.find("://") != std::string::npos || target.rfind("dns:", 0) == 0 ||
      target.rfind("ipv4:", 0) == 0 || target.rfind("ipv6:", 0) == 0 ||
      target.rfind("unix:", 0) == 0) {
    return target;
  }
  if (target.find(',') != std::string::npos) return "ipv4:" + target;
  return target;
}

absl::StatusOr<std::shared_ptr<grpc::Channel>> MakeChannel(const std::string& target,
                                                           const ChannelOptions& options) {
  absl::StatusOr<std::shared_ptr<grpc::ChannelCredentials>> creds = Credentials(options);
  if (!creds.ok()) return creds.status();
  grpc::ChannelArguments args;
  args.SetMaxReceiveMessageSize(options.max_message_bytes);
  args.SetMaxSendMessageSize(options.max_message_bytes);
  args.SetInt(GRPC_ARG_KEEPALIVE_TIME_MS, 30000);
  args.SetInt(GRPC_ARG_KEEPALIVE_TIMEOUT_MS, 10000);
  // Fail over quickly between replicas when one dies.
  args.SetInt(GRPC_ARG_INITIAL_RECONNECT_BACKOFF_MS, 100);
  args.SetInt(GRPC_ARG_MAX_RECONNECT_BACKOFF_MS, 1000);
  args.SetInt(GRPC_ARG_ENABLE_RETRIES, options.max_attempts > 1 ? 1 : 0);
  std::string config = R"({"loadBalancingConfig": [{"round_robin": {}}]})";
  if (options.max_attempts > 1) {
    config = absl::StrCat(
        R"({"loadBalancingConfig": [{"round_robin": {}}], "methodConfig": [{"name": [{}],)",
        R"("retryPolicy": {"maxAttempts": )", options.max_attempts, R"(, "initialBackoff": ")",
        options.initial_backoff_s, R"(s", "maxBackoff": ")", options.max_backoff_s,
        R"(s", "backoffMultiplier": 2, "retryableStatusCodes": ["UNAVAILABLE"]}}]})");
  }
  args.SetServiceConfigJSON(config);
  if (!options.server_name_override.empty()) {
    args.SetSslTargetNameOverride(options.server_name_override);
  }
  return grpc::CreateCustomChannel(NormalizeTarget(target), *creds, args);
}

}  // namespace negrasp::rpc
