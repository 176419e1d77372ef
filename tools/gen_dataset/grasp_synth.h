#pragma once
// Ground-truth ShadowHand grasp synthesis for the procedural objects, and the contact record
// measured on any grasp (paper Appendix "Datasets"; docs/design.md, Data protocol).
//
// Synthesis is approach-and-close-until-contact: pick a target part, put the palm (hand −y,
// fingers +z, docs/reference.md, ShadowHand) over a surface point of that part facing it, at a
// random roll (fingers wrapping the part's major axis most of the time), slide the open hand in
// along the surface normal until it touches, back off a random gap, then close each finger from
// an opened DexGraspNet canonical μ by greedy coordinate descent on its links' signed distances
// until they touch. A candidate is kept when its penetration is ≤ 5 mm, at least 3 links are
// within 4 mm of the object, and the optional physics filter accepts it.
//
//   ContactRecorder recorder(cloud);                 // object points, normals, labels
//   dataset::GraspRecord rec = recorder.Measure(pose28);
//   SynthResult r = SynthesizeGrasps(instance, cloud, SynthConfig{}, /*seed=*/3);
//
// With SynthConfig::anneal_steps > 0 the closed pose only initialises DexGraspNet's energy
// optimisation (refine::AnnealGrasp: force closure, contact distance, penetration, self
// penetration, joint limits; annealed, Metropolis acceptance, acceptance thresholds); without it
// grasps are plausible contact configurations and stability is left to the physics filter hook.
//
// Thread safety: ContactRecorder is immutable after construction; SynthesizeGrasps is pure.

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "common/dataset/dataset.h"
#include "common/geometry/point_kdtree.h"
#include "common/geometry/triangle_mesh.h"
#include "common/objects/objects.h"

namespace negrasp::gen_dataset {

// Measures a grasp's contact record against an object point cloud (with labels and normals),
// using the hand surface points of common/hand (the metrics' H_i).
class ContactRecorder {
 public:
  // REQUIRES: cloud.labels sized like cloud.points, labels index cloud.part_names.
  explicit ContactRecorder(const geometry::PointCloud& cloud,
                           float contact_threshold_m = dataset::kContactThresholdM);
  ~ContactRecorder();
  ContactRecorder(const ContactRecorder&) = delete;
  ContactRecorder& operator=(const ContactRecorder&) = delete;

  // Contact slots, per-part clearance, touched parts, per-link contact part and penetration
  // (max depth of object points inside the hand shapes). object_id is left empty.
  dataset::GraspRecord Measure(const double* pose28) const;
  // Number of links whose surface points come within the threshold.
  static int NumContactLinks(const dataset::GraspRecord& record);

  const geometry::PointKdTree& tree() const { return *tree_; }

 private:
  const geometry::PointCloud& cloud_;
  float threshold_m_;
  std::unique_ptr<geometry::PointKdTree> tree_;
  std::vector<std::unique_ptr<geometry::PointKdTree>> part_trees_;
};

// Largest opposition −min_{i,j} n_i · n_j over the grasp's occupied contact slots, with n the
// normal of the nearest cloud point (−1 when fewer than two contacts).
float ContactOpposition(const dataset::GraspRecord& record, const geometry::PointCloud& cloud,
                        const geometry::PointKdTree& tree);

// Optional physics check: returns 1 stable, 0 unstable (grasp rejected), -1 unknown (kept).
using PhysicsFilter =
    std::function<int(const objects::ObjectInstance& object, const double* pose28)>;

struct SynthConfig {
  int grasps_per_object = 24;
  // Candidates tried per wanted grasp before giving up on the object.
  int candidates_per_grasp = 8;
  float max_penetration_m = 0.005f;  // keep when penetration ≤ 5 mm
  int min_contact_links = 3;         // and ≥ 3 links within 4 mm
  float contact_threshold_m = dataset::kContactThresholdM;
  // Greedy finger closing: iterations per finger and initial joint step (rad).
  int close_iterations = 24;
  double close_step_rad = 0.12;
  // Optional opposition check (a cheap stand-in for DexGraspNet's force-closure term): when
  // > 0, keep only grasps with two contacts whose object normals satisfy n_i · n_j < −value,
  // i.e. the hand squeezes from opposite sides. 0 = off (the default filters of the brief).
  float min_opposition = 0.f;
  // Clearance (m) the approach and the finger closing aim for between the links and the object
  // (0 = touch, the original behaviour). The cloud SDF under-estimates FCL's penetration of the
  // hand shapes, so touching grasps sit 1-3 mm deep and all fail the physics protocol's 1 mm
  // gate (physics_check.h, README); the validator's squeeze (4 mm reach, protocol.h) closes a
  // small clearance, so with the physics filter on a clearance of ~1-2 mm is the useful setting.
  float clearance_m = 0.f;
  // Energy-based synthesis (refine::AnnealGrasp: DexGraspNet's energy with force closure,
  // annealed with Metropolis acceptance). 0 = off: approach and close alone (the original
  // pipeline, which data/tiny and data/small reproduce byte for byte with --physics off). > 0:
  // annealing steps from each closed approach pose; only annealed poses whose estimated
  // penetration is under the physics protocol's 1 mm gate go on to the filters below. Approach and
  // close is then the initialiser only.
  int anneal_steps = 0;
  PhysicsFilter physics;  // empty = no physics check (stable stays -1).
};

// How many candidates passed each filter (cumulative, in this order).
struct FilterCounts {
  int64_t candidates = 0;
  int64_t placed = 0;       // approach found the surface.
  int64_t pass_energy = 0;  // annealed pose under the 1 mm gate (all pass when it is off).
  // Of those, the ones that also meet DexGraspNet's E_fc and E_dis thresholds (counted only).
  int64_t pass_dexgraspnet_thresholds = 0;
  int64_t pass_penetration = 0;  // ≤ max_penetration_m.
  int64_t pass_contact = 0;      // ≥ min_contact_links.
  int64_t pass_opposition = 0;   // opposing contact normals (all pass when the check is off).
  int64_t pass_physics = 0;      // physics filter not 0.
  int64_t kept = 0;
  void Add(const FilterCounts& o);
};

struct SynthResult {
  std::vector<dataset::GraspRecord> grasps;  // object_id set; target_part set.
  FilterCounts counts;
};

// Synthesises up to config.grasps_per_object grasps for `object`, cycling target parts so the
// grasps touch different parts. `cloud` is the object's labelled point cloud (the one stored
// in the dataset); a denser internal cloud is used for approach and penetration.
// Deterministic for (object, cloud, config, seed).
SynthResult SynthesizeGrasps(const objects::ObjectInstance& object,
                             const geometry::PointCloud& cloud, const SynthConfig& config,
                             uint64_t seed);

}  // namespace negrasp::gen_dataset
