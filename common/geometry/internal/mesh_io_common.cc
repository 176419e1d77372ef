#include "common/geometry/internal/mesh_io_common.h"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <vector>

#include "absl/strings/ascii.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"

namespace negrasp::geometry::internal {

absl::Status Invalid(const std::string& name, const std::string& what) {
  return absl::InvalidArgumentError(absl::StrCat(name, ": ", what));
}

absl::StatusOr<std::string> ReadFileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return absl::NotFoundError(absl::StrCat("cannot open ", path));
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) return absl::DataLossError(absl::StrCat("error reading ", path));
  return ss.str();
}

absl::Status WriteFileBytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) return absl::PermissionDeniedError(absl::StrCat("cannot write ", path));
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) return absl::DataLossError(absl::StrCat("error writing ", path));
  return absl::OkStatus();
}

std::string SafeName(const std::string& name, int label) {
  std::string out = name.empty() ? absl::StrCat("part_", label) : name;
  for (char& c : out) {
    if (absl::ascii_isspace(static_cast<unsigned char>(c))) c = '_';
  }
  return out;
}

bool ParsePartComment(absl::string_view text, int* label, std::string* name) {
  std::vector<absl::string_view> parts = absl::StrSplit(text, ' ', absl::SkipWhitespace());
  if (parts.size() != 3 || parts[0] != "part") return false;
  if (!absl::SimpleAtoi(parts[1], label) || *label < 0 || *label > 1'000'000) return false;
  *name = std::string(parts[2]);
  return true;
}

void AppendFloat(std::string* out, double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.9g", v);
  out->append(buf);
}

}  // namespace negrasp::geometry::internal
