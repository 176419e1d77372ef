#pragma once
// Procedural, part-labelled, watertight objects for every category of common/ontology: the
// project's stand-in for the OakInk meshes behind DexGYSNet and NegGrasp (paper Appendix
// "Datasets"; docs/design.md, Data protocol).
//
// Each category has a builder that assembles the object from closed primitives (solids of
// revolution, swept handles, extruded blades, boxes) with real-world sizes in metres and
// proportions drawn from a seed. Every face carries its part label, the index of the part in
// ontology::CategorySpec::parts, so sampled points carry per-point labels. The object is shifted
// so that its bounding-box centre is the origin (the DexGYSNet convention,
// docs/reference.md, Real data formats).
//
//   ASSIGN_OR_RETURN(ObjectInstance mug, MakeObject("mug", /*seed=*/7));
//   geometry::PointCloud cloud = SampleObjectPoints(mug, 2048, /*seed=*/1);
//   // cloud.labels[i] indexes mug.part_names: 0 "mug_body", 1 "mug_handle".
//
// Watertightness: an object is a union of overlapping closed shells (a mug handle's ends sit
// inside the wall). Each shell ("component") is closed and outward-wound on its own; the mesh as
// a whole is therefore not a 2-manifold, but inside/outside is well defined by the winding
// number. SampleObjectPoints drops samples that lie inside another shell, so points are on the
// visible outer surface only.
//
// Object frames (before centring): containers and vessels stand upright along +z (mug, teapot,
// bottle, frying pan, kettle, lotion pump, spray bottle, wine glass, bowl, cup) with any handle
// on +x and spout on -x; long tools lie along +x with the working end at +x (knife blade, hammer
// head, power drill chuck, hair dryer nozzle, scissors blades, screwdriver shaft, flashlight
// head, pen cap, toothbrush head) and z up; headphones and eyeglasses face +x with the wearer's
// left on +y (so "left" parts have y > 0).
//
// What it is not: a loader for real meshes (common/geometry/mesh_io.h and the dataset converters
// do that) nor a grasp synthesiser.
//
// Thread safety: all functions are pure and may be called concurrently.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"
#include "common/geometry/triangle_mesh.h"

namespace negrasp::objects {

struct ObjectInstance {
  std::string id;             // e.g. "mug_0007" (MakeInstance) or "mug_s7" (MakeObject).
  int category = -1;          // index into ontology::Categories().
  std::string category_name;  // e.g. "mug".
  // Faces labelled by part (mesh.face_labels[f] indexes part_names, never -1);
  // mesh.part_names == part_names.
  geometry::TriangleMesh mesh;
  std::vector<std::string> part_names;  // == the ontology's part names, in ontology order.
  uint64_t seed = 0;                    // the seed the shape was drawn from.
  // Closed shells: shell c owns faces [component_first_face[c], component_first_face[c + 1])
  // (the last runs to the end). Each shell is watertight and outward-wound.
  std::vector<int> component_first_face;
};

// One named shape setting drawn by a build (a drill's "grip_rake_deg"): its value and the range
// the category's builder draws it from for the train and test splits.
struct SettingDraw {
  std::string setting;
  double value = 0, train_lo = 0, train_hi = 0;
  bool held_out = false;  // drawn from a held-out family's range instead
};

// Builds `category` (ontology name, display name or alias) from `seed`; the same seed always
// gives the same mesh. NotFound for an unknown category. `draws` (optional) receives the named
// settings drawn, none of them held out.
absl::StatusOr<ObjectInstance> MakeObject(std::string_view category, uint64_t seed,
                                          std::vector<SettingDraw>* draws = nullptr);

// ---- Instances and the object-level split ----

// "mug_0007".
std::string InstanceId(std::string_view category, int instance_index);
// Seed of instance `instance_index` of `category` in the dataset drawn with `dataset_seed`.
uint64_t InstanceSeed(std::string_view category, int instance_index, uint64_t dataset_seed);
// MakeObject(category, InstanceSeed(...)) with id InstanceId(...).
absl::StatusOr<ObjectInstance> MakeInstance(std::string_view category, int instance_index,
                                            uint64_t dataset_seed = 0);

// Object-level train/test split (paper §4.1: test objects are unseen in training). Instances
// come in blocks of kSplitBlock consecutive indices; kTestPerBlock of each block, chosen by a
// hash of (category, block), are test: 2/9 = 22.2 % test, spread evenly, independent of the
// dataset seed.
inline constexpr int kSplitBlock = 9;
inline constexpr int kTestPerBlock = 2;
bool IsTestInstance(std::string_view category, int instance_index);

enum class ObjectSplit { kTrain, kTest, kAll };
// The instances among indices [0, num_instances) of `category` that belong to `split`, in index
// order. NotFound for an unknown category, InvalidArgument for num_instances < 0.
absl::StatusOr<std::vector<ObjectInstance>> MakeSplit(std::string_view category, int num_instances,
                                                      ObjectSplit split, uint64_t dataset_seed = 0);

// ---- Held-out shape families (issue 22, item 2) ----
//
// Whole shape variants never seen in training: a family draws some named settings of its
// category's builder from a range disjoint from the builder's own (a power drill's grip raked
// 28-38 degrees where training draws 10-20), every other draw as in training. MakeInstance and
// MakeSplit never use a family, so the datasets are unchanged.
//
//   ASSIGN_OR_RETURN(ObjectInstance drill, MakeFamilyInstance("steep_grip", 3));
//   // drill.id == "power_drill.steep_grip_0003"

// A setting a family draws from [lo, hi) instead of the training range.
struct HeldOutSetting {
  std::string setting;
  double lo = 0, hi = 0;
};

struct ShapeFamily {
  std::string name;      // unique over all categories, e.g. "steep_grip"
  std::string category;  // ontology name
  std::string what;      // one line for reports
  std::vector<HeldOutSetting> settings;
};

// Every family, in ontology category order: one per category with more than one part (bowl and
// cup have a single part, so grounding cannot fail on them).
const std::vector<ShapeFamily>& ShapeFamilies();
// The family named `name`, or nullptr.
const ShapeFamily* FindShapeFamily(std::string_view name);

// Instance `index` (>= 0) of family `family`, id "<category>.<family>_<4 digits>", its seed from
// (dataset_seed, family, index). Deterministic. NotFound for an unknown family, InvalidArgument
// for index < 0; Internal if the family names a setting its builder never draws or a range that
// overlaps the training range (a table bug). `draws` (optional) receives every named draw.
absl::StatusOr<ObjectInstance> MakeFamilyInstance(std::string_view family, int index,
                                                  uint64_t dataset_seed = 0,
                                                  std::vector<SettingDraw>* draws = nullptr);

// ---- Surface points ----

// `num_points` points on the visible surface, area-uniform, with outward unit normals and part
// labels (cloud.part_names == instance.part_names). Samples lying inside another shell are
// rejected and redrawn. Deterministic for (instance, num_points, seed).
geometry::PointCloud SampleObjectPoints(const ObjectInstance& instance, int num_points,
                                        uint64_t seed);

// Generalized winding number of the whole object at `query` (m): about 1 inside (more where
// shells overlap), about 0 outside. Used for the sampling filter and for tests.
double WindingNumber(const ObjectInstance& instance, const Eigen::Vector3f& query);

// ---- Graspable regions ----

// Where a grasp synthesiser can aim the palm at a part: the principal axes of the part's visible
// surface points.
struct PartRegion {
  int label = -1;
  std::string name;
  Eigen::Vector3f centre_m = Eigen::Vector3f::Zero();  // mean of the part's surface points.
  // Columns: principal directions, major first (unit vectors, right-handed).
  Eigen::Matrix3f axes = Eigen::Matrix3f::Identity();
  // Full extent (m) of the part's points along each principal direction.
  Eigen::Vector3f extent_m = Eigen::Vector3f::Zero();
  // Suggested approach: unit direction from the object's centre (origin) towards the part's
  // centre, or the least principal direction when the part surrounds the centre.
  Eigen::Vector3f outward_hint = Eigen::Vector3f::UnitZ();
  int num_points = 0;         // points of the part in the cloud used.
  float area_fraction = 0.f;  // share of the cloud's points on this part.
};

// One region per part of cloud.part_names (num_points 0 for a part without points).
std::vector<PartRegion> PartRegions(const geometry::PointCloud& cloud);
// Same, from 4096 points sampled with a fixed seed.
std::vector<PartRegion> PartRegions(const ObjectInstance& instance);

}  // namespace negrasp::objects
