#pragma once
// Per-category shape builders (internal to common/objects): each draws its proportions from a
// ShapeRng and adds closed shells, each tagged with an ontology part name, to an Assembly.

#include <string>
#include <string_view>
#include <vector>

#include "absl/status/status.h"
#include "common/geometry/triangle_mesh.h"
#include "common/objects/internal/rng.h"
#include "common/objects/objects.h"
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

// The builders' random source. Unnamed draws are Rng's. A named draw (a shape setting such as a
// drill's grip rake) takes its range from the builder, which is the training range, unless a
// held-out family (objects.h, ShapeFamily) overrides that setting: then it is drawn from the
// family's range instead, with the same single Rng step, so every other draw of the object keeps
// its training distribution. Every named draw is recorded.
class ShapeRng {
 public:
  // `held_out` (may be null) must outlive the ShapeRng.
  ShapeRng(uint64_t seed, const std::vector<HeldOutSetting>* held_out)
      : rng_(seed), held_out_(held_out) {}

  double Uniform(double lo, double hi) { return rng_.Uniform(lo, hi); }
  bool Bernoulli(double p) { return rng_.Bernoulli(p); }
  // `setting` uniform in [lo, hi), the training range, or in the family's range.
  double Uniform(const char* setting, double lo, double hi);

  const std::vector<SettingDraw>& draws() const { return draws_; }

 private:
  Rng rng_;
  const std::vector<HeldOutSetting>* held_out_;
  std::vector<SettingDraw> draws_;
};

using BuildFn = void (*)(ShapeRng& rng, Assembly* out);

// The builder for an ontology category name (e.g. "frying_pan"), or nullptr.
BuildFn FindBuilder(std::string_view category_name);

}  // namespace negrasp::objects::internal
