#pragma once
// Per-category shape builders (internal to common/objects): each draws its proportions from an
// Rng and adds closed shells, each tagged with an ontology part name, to an Assembly.

#include <string>
#include <string_view>
#include <vector>

#include "absl/status/status.h"
#include "common/geometry/triangle_mesh.h"
#include "common/objects/internal/rng.h"
#include "common/ontology/ontology.h"

namespace negrasp::objects::internal {

// Collects the shells of one object. Add() resolves the part name against the category's
// ontology parts; an unknown name (a builder bug) turns status() into an Internal error.
class Assembly {
 public:
  explicit Assembly(const ontology::CategorySpec& spec) : spec_(spec) {}

  void Add(std::string_view part_name, geometry::TriangleMesh shell);

  absl::Status status() const { return status_; }
  const std::vector<geometry::TriangleMesh>& shells() const { return shells_; }
  const std::vector<int>& labels() const { return labels_; }

 private:
  const ontology::CategorySpec& spec_;
  std::vector<geometry::TriangleMesh> shells_;
  std::vector<int> labels_;
  absl::Status status_;
};

using BuildFn = void (*)(Rng& rng, Assembly* out);

// The builder for an ontology category name (e.g. "frying_pan"), or nullptr.
BuildFn FindBuilder(std::string_view category_name);

}  // namespace negrasp::objects::internal
