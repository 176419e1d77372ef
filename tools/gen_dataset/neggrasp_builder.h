#pragma once
// NegGrasp construction on a dataset of objects and measured grasps (paper Appendix "Datasets",
// steps 1-4) plus the DexGYS-style positive instructions:
//   1. contested-part mining: parts some grasp of the object touches (clearance < 4 mm) while
//      another grasp clearly avoids them (> 10 mm);
//   2. pairing: every avoiding grasp × each contested part it avoids is one case, the grasp
//      being the reference compliant grasp;
//   3-4. a negated instruction per case (common/instructions: directives, filter, 4-gram dedup
//      per (category, part) group, 25 % expression cap), generated once per split.
//
//   std::vector<ContestedPart> parts = MineContestedParts(ds);
//   BuildReport report = BuildInstructions(&ds, BuildOptions{.seed = 7});
//
// Works on dataset records only (no hand or object geometry), so real data converted to the
// dataset format goes through the same code.

#include <cstdint>
#include <string>
#include <vector>

#include "common/dataset/dataset.h"
#include "common/instructions/instructions.h"

namespace negrasp::gen_dataset {

struct ContestedPart {
  int object_index = -1;      // into Dataset::objects.
  int part = -1;              // index into that object's part_names.
  std::vector<int> touching;  // grasp indices with clearance < touch threshold.
  std::vector<int> avoiding;  // grasp indices with clearance > avoid threshold.
};

// Contested parts of every object, ordered by (object, part).
std::vector<ContestedPart> MineContestedParts(const dataset::Dataset& ds,
                                              float touch_m = dataset::kTouchThresholdM,
                                              float avoid_m = dataset::kAvoidThresholdM);

// The contact facts an instruction writer may state about grasp `grasp_index`.
instructions::GraspFacts FactsOf(const dataset::Dataset& ds, int grasp_index);

struct BuildOptions {
  uint64_t seed = 0;
  int positives_per_grasp = 1;
  instructions::NegGraspOptions negated;  // its seed is derived from `seed` per split.
  // The test split's sentence writer, e.g. instructions::MakeWriter(WriterKind::kFamilies) for
  // phrasings the parser was not written against (issue 16); empty = negated.writer, the
  // training split's.
  instructions::SentenceWriter test_writer;
};

struct BuildReport {
  int contested_parts = 0;
  int cases = 0;  // (avoiding grasp, contested part) pairs.
  instructions::NegGraspStats train;
  instructions::NegGraspStats test;
};

// Replaces ds->positives and ds->neggrasp. Deterministic for (ds, options).
BuildReport BuildInstructions(dataset::Dataset* ds, const BuildOptions& options);

}  // namespace negrasp::gen_dataset
