#pragma once
// RETURN_IF_ERROR and ASSIGN_OR_RETURN for absl::Status / absl::StatusOr.
//
// Debian's Abseil (20220623) ships no status_macros.h, so negrasp keeps its own here, in one
// place. Usage:
//   RETURN_IF_ERROR(ValidatePoints(points));
//   ASSIGN_OR_RETURN(Mesh mesh, ReadObj(path));

#include "absl/status/status.h"
#include "absl/status/statusor.h"

#define NEGRASP_STATUS_CONCAT_INNER(a, b) a##b
#define NEGRASP_STATUS_CONCAT(a, b) NEGRASP_STATUS_CONCAT_INNER(a, b)

#define RETURN_IF_ERROR(expr)                          \
  do {                                                 \
    ::absl::Status negrasp_status_ = (expr);           \
    if (!negrasp_status_.ok()) return negrasp_status_; \
  } while (0)

#define NEGRASP_ASSIGN_OR_RETURN_IMPL(tmp, lhs, expr)                               \
  auto tmp = (expr); /* NOLINT(bugprone-macro-parentheses): tmp names a variable */ \
  if (!tmp.ok()) return tmp.status(); /* NOLINT(bugprone-macro-parentheses) */      \
  lhs = std::move(tmp).value()        /* NOLINT(bugprone-macro-parentheses): lhs declares */

#define ASSIGN_OR_RETURN(lhs, expr) \
  NEGRASP_ASSIGN_OR_RETURN_IMPL(NEGRASP_STATUS_CONCAT(negrasp_statusor_, __LINE__), lhs, expr)
