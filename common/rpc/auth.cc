#include "common/rpc/auth.h"

#include <grpcpp/server_context.h>

#include <fstream>

#include "absl/strings/ascii.h"
#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"

namespace negrasp::rpc {

bool ConstantTimeEquals(absl::string_view a, absl::string_view b) {
  // Fold every byte of the longer string so the loop length does not depend on where they differ.
  const size_t n = std::max(a.size(), b.size());
  unsigned char diff = static_cast<unsigned char>(a.size() != b.size());
  for (size_t i = 0; i < n; ++i) {
    const unsigned char x = i < a.size() ? static_cast<unsigned char>(a[i]) : 0;
    const unsigned char y = i < b.size() ? static_cast<unsigned char>(b[i]) : 0;
    diff |= static_cast<unsigned char>(x ^ y);
  }
  return diff == 0;
}

absl::StatusOr<TokenAuthenticator> TokenAuthenticator::FromFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) return absl::NotFoundError(absl::StrCat("auth: cannot read token file ", path));
  std::vector<std::string> tokens;
  std::string line;
  while (std::getline(in, line)) {
    absl::string_view token = absl::StripAsciiWhitespace(line);
    if (token.empty() || token[0] == '#') continue;
    tokens.emplace_back(token);
  }
  if (tokens.empty()) {
    return absl::InvalidArgumentError(absl::StrCat("auth: token file ", path, " holds no token"));
  }
  return TokenAuthenticator(std::move(tokens));
}

bool TokenAuthenticator::Accepts(absl::string_view presented) const {
  bool ok = false;
  // Compare against every token (no early exit): timing does not reveal which one matched.
  for (const std::string& token : tokens_) ok |= ConstantTimeEquals(presented, token);
  return ok;
}

absl::Status TokenAuthenticator::Check(const grpc::ServerContext& context) const {
  if (!enabled()) return absl::OkStatus();
  const auto& md = context.client_metadata();
  for (const auto& [key, value] : md) {
    absl::string_view k(key.data(), key.size());
    absl::string_view v(value.data(), value.size());
    if (k == "authorization" && absl::StartsWithIgnoreCase(v, "bearer ")) {
      if (Accepts(absl::StripAsciiWhitespace(v.substr(7)))) return absl::OkStatus();
    } else if (k == "x-api-key") {
      if (Accepts(absl::StripAsciiWhitespace(v))) return absl::OkStatus();
    }
  }
  return absl::UnauthenticatedError(
      "gateway: missing or unknown credentials (send 'authorization: Bearer <token>')");
}

}  // namespace negrasp::rpc
