#pragma once
// What the PLY and OBJ readers and writers of mesh_io.h share (internal to common/geometry):
// whole-file reads and writes, the error for malformed input, and the "part <label> <name>"
// comments that carry part names in both formats.

#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"

namespace negrasp::geometry::internal {

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__,
              "binary PLY I/O assumes a little-endian host");

// InvalidArgument "<name>: <what>".
absl::Status Invalid(const std::string& name, const std::string& what);

absl::StatusOr<std::string> ReadFileBytes(const std::string& path);
absl::Status WriteFileBytes(const std::string& path, const std::string& bytes);

// `name` with whitespace replaced by '_', or "part_<label>" when it is empty.
std::string SafeName(const std::string& name, int label);

// "part <label> <name>" (the text after "comment" in PLY, after "#" in OBJ).
bool ParsePartComment(absl::string_view text, int* label, std::string* name);

// Appends `v` with 9 significant digits (a float's round trip).
void AppendFloat(std::string* out, double v);

}  // namespace negrasp::geometry::internal
