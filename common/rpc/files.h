#pragma once
// Whole-file reads for certificates, keys and token files: the one place the rpc helpers read
// a small file. ReadTextFile returns "" when the file cannot be read (callers report which path
// failed); ReadPemFile says so itself.

#include <fstream>
#include <sstream>
#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/ascii.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/string_view.h"

namespace negrasp::rpc {

inline std::string ReadTextFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A PEM file (a CA, certificate or key) named by the option `field`: INVALID_ARGUMENT naming
// the field and the path when it cannot be read or holds no PEM block. gRPC takes an empty CA
// as "use the system roots", so an unreadable file must never get as far as gRPC.
inline absl::StatusOr<std::string> ReadPemFile(absl::string_view field, const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    return absl::InvalidArgumentError(absl::StrCat(field, ": cannot read '", path, "'"));
  }
  std::stringstream ss;
  ss << in.rdbuf();
  if (ss.str().find("-----BEGIN ") == std::string::npos) {
    return absl::InvalidArgumentError(absl::StrCat(field, ": '", path, "' holds no PEM block"));
  }
  return ss.str();
}

// A bearer-token file (the clients' --token_file): its first line without surrounding
// whitespace. InvalidArgument naming the path when the file cannot be read or holds no token.
inline absl::StatusOr<std::string> ReadBearerToken(const std::string& path) {
  const std::string text = ReadTextFile(path);
  std::string token(absl::StripAsciiWhitespace(text.substr(0, text.find('\n'))));
  if (token.empty()) {
    return absl::InvalidArgumentError(absl::StrCat("--token_file: no token in '", path, "'"));
  }
  return token;
}

}  // namespace negrasp::rpc
