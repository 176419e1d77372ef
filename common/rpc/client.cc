#include "common/rpc/client.h"

#include <grpcpp/grpcpp.h>
#include <grpcpp/security/credentials.h>


#include "absl/strings/str_cat.h"
#include "common/rpc/files.h"

namespace negrasp::rpc {

std::string NormalizeTarget(const std::string& target) {
  if (target.find("://") != std::string::npos || target.rfind("dns:", 0) == 0 ||
      target.rfind("ipv4:", 0) == 0 || target.rfind("ipv6:", 0) == 0 ||
      target.rfind("unix:", 0) == 0) {
    return target;
  }
  if (target.find(',') != std::string::npos) return "ipv4:" + target;
  return target;
}

std::shared_ptr<grpc::Channel> MakeChannel(const std::string& target,
                                           const ChannelOptions& options) {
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
  std::shared_ptr<grpc::ChannelCredentials> creds;
  if (!options.ca_file.empty()) {
    grpc::SslCredentialsOptions ssl;
    ssl.pem_root_certs = ReadTextFile(options.ca_file);
    if (!options.cert_file.empty()) {
      ssl.pem_cert_chain = ReadTextFile(options.cert_file);
      ssl.pem_private_key = ReadTextFile(options.key_file);
    }
    creds = grpc::SslCredentials(ssl);
  } else {
    creds = grpc::InsecureChannelCredentials();
  }
  return grpc::CreateCustomChannel(NormalizeTarget(target), creds, args);
}

}  // namespace negrasp::rpc
