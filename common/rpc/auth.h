#pragma once
// TokenAuthenticator: bearer-token / API-key authentication for the gateway.
//
// Tokens come from a file (one per line, '#' comments), never from a flag. A call passes when its
// metadata carries "authorization: Bearer <token>" or "x-api-key: <token>" for a known token;
// tokens are compared in constant time so the time taken reveals nothing about a near miss.
// Otherwise UNAUTHENTICATED, whose message never echoes what the caller sent.
//
//   ASSIGN_OR_RETURN(auto auth, TokenAuthenticator::FromFile(path));
//   RETURN_IF_ERROR(auth.Check(context));
//
// An authenticator built with no tokens admits everyone (authentication off).

#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"

namespace grpc {
class ServerContext;
}

namespace negrasp::rpc {

class TokenAuthenticator {
 public:
  TokenAuthenticator() = default;  // off
  explicit TokenAuthenticator(std::vector<std::string> tokens) : tokens_(std::move(tokens)) {}
  static absl::StatusOr<TokenAuthenticator> FromFile(const std::string& path);

  bool enabled() const { return !tokens_.empty(); }
  absl::Status Check(const grpc::ServerContext& context) const;
  // The comparison itself, for tests: true when `presented` equals one of the tokens.
  bool Accepts(absl::string_view presented) const;

 private:
  std::vector<std::string> tokens_;
};

// Constant-time equality of two strings (time depends only on the lengths).
bool ConstantTimeEquals(absl::string_view a, absl::string_view b);

}  // namespace negrasp::rpc
