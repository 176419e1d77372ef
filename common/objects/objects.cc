#include "common/objects/objects.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "absl/strings/str_cat.h"
#include "common/objects/internal/rng.h"
#include "common/objects/internal/shapes.h"
#include "common/ontology/ontology.h"
#include "common/status/status_macros.h"

namespace negrasp::objects {
namespace {

constexpr double kFourPi = 4.0 * 3.14159265358979323846;

// Offset (m) along the normal at which a sample is tested for lying inside another shell: far
// above float rounding at object scale (~1e-8 m), far below the thinnest wall (~1.5 mm).
constexpr float kBuriedTestOffsetM = 2e-5f;

struct ShellBounds {
  int first = 0, last = 0;  // face range [first, last)
  Eigen::Vector3f min, max;
};

std::vector<ShellBounds> Shells(const ObjectInstance& instance) {
  std::vector<ShellBounds> out;
  const auto& mesh = instance.mesh;
  const int num_faces = static_cast<int>(mesh.triangles.size());
  for (size_t c = 0; c < instance.component_first_face.size(); ++c) {
    ShellBounds s;
    s.first = instance.component_first_face[c];
    s.last = c + 1 < instance.component_first_face.size() ? instance.component_first_face[c + 1]
                                                          : num_faces;
    s.min = Eigen::Vector3f::Constant(std::numeric_limits<float>::max());
    s.max = Eigen::Vector3f::Constant(std::numeric_limits<float>::lowest());
    for (int f = s.first; f < s.last; ++f) {
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3f& v = mesh.vertices[mesh.triangles[f][k]];
        s.min = s.min.cwiseMin(v);
        s.max = s.max.cwiseMax(v);
      }
    }
    out.push_back(s);
  }
  if (out.empty() && num_faces > 0) {  // treat an instance without shell table as one shell
    ShellBounds s;
    s.first = 0;
    s.last = num_faces;
    s.min = Eigen::Vector3f::Constant(-1e30f);
    s.max = Eigen::Vector3f::Constant(1e30f);
    out.push_back(s);
  }
  return out;
}

// Winding number of faces [first, last) at q: the sum of signed solid angles over 4 pi
// (Van Oosterom and Strackee's formula for the solid angle of a triangle).
double ShellWinding(const geometry::TriangleMesh& mesh, int first, int last,
                    const Eigen::Vector3d& q) {
  double total = 0.0;
  for (int f = first; f < last; ++f) {
    const Eigen::Vector3i& t = mesh.triangles[f];
    const Eigen::Vector3d a = mesh.vertices[t[0]].cast<double>() - q;
    const Eigen::Vector3d b = mesh.vertices[t[1]].cast<double>() - q;
    const Eigen::Vector3d c = mesh.vertices[t[2]].cast<double>() - q;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double det = a.dot(b.cross(c));
    const double den = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
    total += 2.0 * std::atan2(det, den);
  }
  return total / kFourPi;
}

bool InBox(const ShellBounds& s, const Eigen::Vector3f& p, float pad) {
  return (p.array() >= s.min.array() - pad).all() && (p.array() <= s.max.array() + pad).all();
}

double Winding(const geometry::TriangleMesh& mesh, const std::vector<ShellBounds>& shells,
               const Eigen::Vector3f& q) {
  double w = 0.0;
  const Eigen::Vector3d qd = q.cast<double>();
  for (const ShellBounds& s : shells) {
    // Outside a shell's box its winding number is 0 (the shell is closed).
    if (InBox(s, q, 1e-6f)) w += ShellWinding(mesh, s.first, s.last, qd);
  }
  return w;
}

// Faces [first, last) of `mesh` as a labelled mesh of their own.
geometry::TriangleMesh ShellMesh(const geometry::TriangleMesh& mesh, int first, int last) {
  geometry::TriangleMesh out;
  out.part_names = mesh.part_names;
  std::vector<int> remap(mesh.vertices.size(), -1);
  for (int f = first; f < last; ++f) {
    Eigen::Vector3i t;
    for (int k = 0; k < 3; ++k) {
      int& v = remap[mesh.triangles[f][k]];
      if (v < 0) {
        v = static_cast<int>(out.vertices.size());
        out.vertices.push_back(mesh.vertices[mesh.triangles[f][k]]);
      }
      t[k] = v;
    }
    out.triangles.push_back(t);
    out.face_labels.push_back(mesh.face_labels.empty() ? -1 : mesh.face_labels[f]);
  }
  return out;
}

// Builds `spec` from `seed`, drawing the settings in `held_out` (may be null) from their family
// ranges.
absl::StatusOr<ObjectInstance> Build(const ontology::CategorySpec& spec, uint64_t seed,
                                     const std::vector<HeldOutSetting>* held_out,
                                     std::vector<SettingDraw>* draws) {
  const internal::BuildFn build = internal::FindBuilder(spec.name);
  if (build == nullptr) {
    return absl::UnimplementedError(
        absl::StrCat("no procedural builder for category '", spec.name, "'"));
  }
  internal::ShapeRng rng(internal::MixSeed(seed, internal::HashName(spec.name)), held_out);
  internal::Assembly assembly(spec);
  build(rng, &assembly);
  if (!assembly.status().ok()) return assembly.status();
  if (draws != nullptr) *draws = rng.draws();

  ObjectInstance out;
  out.id = absl::StrCat(spec.name, "_s", seed);
  out.category = ontology::CategoryIndex(spec.name);
  out.category_name = spec.name;
  out.seed = seed;
  for (const auto& part : spec.parts) out.part_names.push_back(part.name);
  // Concatenated by hand rather than with geometry::MergeMeshes: labels must stay the ontology's
  // part indices, whatever order the builder added the shells in.
  geometry::TriangleMesh& mesh = out.mesh;
  for (size_t i = 0; i < assembly.shells().size(); ++i) {
    const geometry::TriangleMesh& shell = assembly.shells()[i];
    const int base = static_cast<int>(mesh.vertices.size());
    out.component_first_face.push_back(static_cast<int>(mesh.triangles.size()));
    mesh.vertices.insert(mesh.vertices.end(), shell.vertices.begin(), shell.vertices.end());
    for (const Eigen::Vector3i& t : shell.triangles) {
      mesh.triangles.push_back(t + Eigen::Vector3i::Constant(base));
      mesh.face_labels.push_back(assembly.labels()[i]);
    }
  }
  mesh.part_names = out.part_names;
  // DexGYSNet convention: the bounding-box centre is the origin (docs/reference.md, Real data
  // formats).
  geometry::Translate(&mesh, -geometry::BoundingBox(mesh).center());
  return out;
}

absl::Status UnknownCategory(std::string_view category) {
  return absl::NotFoundError(absl::StrCat("unknown object category '", std::string(category), "'"));
}

}  // namespace

absl::StatusOr<ObjectInstance> MakeObject(std::string_view category, uint64_t seed,
                                          std::vector<SettingDraw>* draws) {
  const ontology::CategorySpec* spec = ontology::FindCategory(category);
  if (spec == nullptr) return UnknownCategory(category);
  return Build(*spec, seed, /*held_out=*/nullptr, draws);
}

std::string InstanceId(std::string_view category, int instance_index) {
  char digits[16];
  std::snprintf(digits, sizeof(digits), "%04d", instance_index);
  return absl::StrCat(std::string(category), "_", digits);
}

uint64_t InstanceSeed(std::string_view category, int instance_index, uint64_t dataset_seed) {
  return internal::MixSeed(internal::MixSeed(dataset_seed, internal::HashName(category)),
                           static_cast<uint64_t>(instance_index));
}

absl::StatusOr<ObjectInstance> MakeInstance(std::string_view category, int instance_index,
                                            uint64_t dataset_seed) {
  const ontology::CategorySpec* spec = ontology::FindCategory(category);
  if (spec == nullptr) return UnknownCategory(category);
  auto object = MakeObject(spec->name, InstanceSeed(spec->name, instance_index, dataset_seed));
  if (!object.ok()) return object.status();
  object->id = InstanceId(spec->name, instance_index);
  return object;
}

bool IsTestInstance(std::string_view category, int instance_index) {
  if (instance_index < 0) return false;
  const int block = instance_index / kSplitBlock, slot = instance_index % kSplitBlock;
  const uint64_t h = internal::MixSeed(internal::HashName(category), static_cast<uint64_t>(block));
  // kTestPerBlock (2) distinct slots of the block.
  const int first = static_cast<int>(h % kSplitBlock);
  const int second = (first + 1 + static_cast<int>((h >> 32) % (kSplitBlock - 1))) % kSplitBlock;
  static_assert(kTestPerBlock == 2, "IsTestInstance picks exactly two slots per block");
  return slot == first || slot == second;
}

absl::StatusOr<std::vector<ObjectInstance>> MakeSplit(std::string_view category, int num_instances,
                                                      ObjectSplit split, uint64_t dataset_seed) {
  if (num_instances < 0) {
    return absl::InvalidArgumentError(
        absl::StrCat("num_instances must be >= 0, got ", num_instances));
  }
  const ontology::CategorySpec* spec = ontology::FindCategory(category);
  if (spec == nullptr) return UnknownCategory(category);
  std::vector<ObjectInstance> out;
  for (int i = 0; i < num_instances; ++i) {
    const bool test = IsTestInstance(spec->name, i);
    if (split == ObjectSplit::kTrain && test) continue;
    if (split == ObjectSplit::kTest && !test) continue;
    auto object = MakeInstance(spec->name, i, dataset_seed);
    if (!object.ok()) return object.status();
    out.push_back(*std::move(object));
  }
  return out;
}

// Each family moves one or two settings beyond the training range (internal/shapes_*.cc) by a
// margin of at least a tenth of that range, to sizes real objects have (a cleaver's 6 cm blade, a
// stubby screwdriver's 4 cm shaft); geometry that depends on them follows.
const std::vector<ShapeFamily>& ShapeFamilies() {
  static const auto* families = new std::vector<ShapeFamily>{
      {"tall_narrow",
       "mug",
       "narrow tall mug (radius 28-33 mm, height 125-145 mm)",
       {{"body_radius_m", 0.028, 0.033}, {"height_m", 0.125, 0.145}}},
      {"cleaver", "knife", "cleaver-height blade (55-70 mm)", {{"blade_height_m", 0.055, 0.07}}},
      {"long_spout",
       "teapot",
       "spout reaching 85-105 mm past the body",
       {{"spout_reach_m", 0.085, 0.105}}},
      {"big_head",
       "hammer",
       "long head (claw 70-85 mm, face 75-90 mm)",
       {{"claw_length_m", 0.07, 0.085}, {"face_length_m", 0.075, 0.09}}},
      {"long_neck",
       "bottle",
       "shoulder at 42-52 % of the height",
       {{"shoulder_height_frac", 0.42, 0.52}}},
      {"steep_handle",
       "frying_pan",
       "handle raised 26-36 degrees",
       {{"handle_elevation_deg", 26.0, 36.0}}},
      {"steep_grip",
       "power_drill",
       "pistol grip raked back 28-38 degrees",
       {{"grip_rake_deg", 28.0, 38.0}}},
      {"raked_handle",
       "hair_dryer",
       "handle raked back 30-40 degrees",
       {{"handle_rake_deg", 30.0, 40.0}}},
      {"blade_heavy",
       "scissors",
       "long wide blades (125-145 mm by 19-23 mm)",
       {{"blade_length_m", 0.125, 0.145}, {"blade_width_m", 0.019, 0.023}}},
      {"long_kettle_spout", "kettle", "spout 60-75 mm long", {{"spout_length_m", 0.06, 0.075}}},
      {"tall_pump", "lotion_pump", "pump stem 45-60 mm", {{"stem_length_m", 0.045, 0.06}}},
      {"long_trigger", "spray_bottle", "trigger 62-72 mm", {{"trigger_length_m", 0.062, 0.072}}},
      {"tall_band", "headphones", "headband rising 160-190 mm", {{"band_rise_m", 0.16, 0.19}}},
      {"wide_lens", "eyeglasses", "lenses 62-72 mm wide", {{"lens_half_width_m", 0.031, 0.036}}},
      {"stubby", "screwdriver", "stubby shaft (35-50 mm)", {{"shaft_length_m", 0.035, 0.05}}},
      {"tall_stem", "wine_glass", "stem 110-130 mm", {{"stem_length_m", 0.11, 0.13}}},
      {"wide_head",
       "flashlight",
       "head 1.95-2.3 times the barrel's radius",
       {{"head_radius_ratio", 1.95, 2.3}}},
      {"thick_barrel", "pen", "barrel radius 5.8-6.8 mm", {{"barrel_radius_m", 0.0058, 0.0068}}},
      {"long_head", "toothbrush", "head 36-42 mm long", {{"head_length_m", 0.036, 0.042}}},
  };
  return *families;
}

const ShapeFamily* FindShapeFamily(std::string_view name) {
  for (const ShapeFamily& f : ShapeFamilies()) {
    if (f.name == name) return &f;
  }
  return nullptr;
}

absl::StatusOr<ObjectInstance> MakeFamilyInstance(std::string_view family, int index,
                                                  uint64_t dataset_seed,
                                                  std::vector<SettingDraw>* draws) {
  const ShapeFamily* f = FindShapeFamily(family);
  if (f == nullptr) {
    return absl::NotFoundError(absl::StrCat("unknown shape family '", std::string(family), "'"));
  }
  if (index < 0) return absl::InvalidArgumentError(absl::StrCat("index must be >= 0, got ", index));
  const ontology::CategorySpec* spec = ontology::FindCategory(f->category);
  if (spec == nullptr) return UnknownCategory(f->category);
  // Salted with "family:" so a family name can never collide with a category's seed stream.
  const uint64_t seed = internal::MixSeed(
      internal::MixSeed(dataset_seed, internal::HashName(absl::StrCat("family:", f->name))),
      static_cast<uint64_t>(index));
  std::vector<SettingDraw> drawn;
  ASSIGN_OR_RETURN(ObjectInstance out, Build(*spec, seed, &f->settings, &drawn));
  for (const HeldOutSetting& h : f->settings) {
    bool used = false;
    for (const SettingDraw& d : drawn) {
      if (d.setting != h.setting || !d.held_out) continue;
      used = true;
      if (h.lo < d.train_hi && d.train_lo < h.hi) {
        return absl::InternalError(
            absl::StrCat("family '", f->name, "': ", h.setting, " overlaps its training range"));
      }
    }
    if (!used) {
      return absl::InternalError(absl::StrCat("family '", f->name, "' names setting '", h.setting,
                                              "', which the ", f->category,
                                              " builder never draws"));
    }
  }
  out.id = absl::StrCat(f->category, ".", InstanceId(f->name, index));
  if (draws != nullptr) *draws = std::move(drawn);
  return out;
}

double WindingNumber(const ObjectInstance& instance, const Eigen::Vector3f& query) {
  return Winding(instance.mesh, Shells(instance), query);
}

geometry::PointCloud SampleObjectPoints(const ObjectInstance& instance, int num_points,
                                        uint64_t seed) {
  geometry::PointCloud out;
  out.part_names = instance.part_names;
  if (num_points <= 0 || instance.mesh.triangles.empty()) return out;
  const std::vector<ShellBounds> shells = Shells(instance);
  // Each shell is sampled on its own, so a sample is only tested against the other shells: it
  // lies just outside its own one by construction.
  std::vector<geometry::TriangleMesh> parts;
  std::vector<double> areas;
  double total_area = 0.0;
  for (const ShellBounds& s : shells) {
    parts.push_back(ShellMesh(instance.mesh, s.first, s.last));
    areas.push_back(geometry::SurfaceArea(parts.back()));
    total_area += areas.back();
  }
  if (total_area <= 0.0) return out;
  std::vector<Eigen::Vector3f> points, normals;
  std::vector<int> labels;
  // Rounds, each drawing a little more than is missing (spread over the shells by area), until
  // enough samples survive; capped so a degenerate object cannot loop forever.
  for (int round = 0; round < 64 && static_cast<int>(points.size()) < num_points; ++round) {
    const int missing = num_points - static_cast<int>(points.size());
    const int draw = missing + missing / 3 + 16;
    for (size_t c = 0; c < parts.size(); ++c) {
      // Stochastic rounding keeps the expected count exactly area-proportional.
      const double want = draw * areas[c] / total_area;
      internal::Rng rng(internal::MixSeed(internal::MixSeed(seed, round), c));
      const int count = static_cast<int>(want) + (rng.Unit() < want - std::floor(want) ? 1 : 0);
      if (count == 0) continue;
      const geometry::PointCloud batch =
          geometry::SampleSurface(parts[c], count, internal::MixSeed(rng.Next(), round));
      for (size_t i = 0; i < batch.points.size(); ++i) {
        const Eigen::Vector3f q = batch.points[i] + kBuriedTestOffsetM * batch.normals[i];
        bool buried = false;
        for (size_t d = 0; d < shells.size() && !buried; ++d) {
          if (d == c || !InBox(shells[d], q, 1e-6f)) continue;
          buried =
              ShellWinding(instance.mesh, shells[d].first, shells[d].last, q.cast<double>()) > 0.5;
        }
        if (buried) continue;
        points.push_back(batch.points[i]);
        normals.push_back(batch.normals[i]);
        labels.push_back(batch.labels[i]);
      }
    }
  }
  // Shuffle (samples came shell by shell) and keep the first num_points: any prefix of the
  // cloud is then an unbiased subsample.
  internal::Rng shuffle(internal::MixSeed(seed, 0xC0FFEE));
  std::vector<int> order(points.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  for (size_t i = order.size(); i > 1; --i) {
    std::swap(order[i - 1], order[shuffle.Next() % i]);
  }
  const size_t keep = std::min(order.size(), static_cast<size_t>(num_points));
  for (size_t k = 0; k < keep; ++k) {
    out.points.push_back(points[order[k]]);
    out.normals.push_back(normals[order[k]]);
    out.labels.push_back(labels[order[k]]);
  }
  return out;
}

std::vector<PartRegion> PartRegions(const geometry::PointCloud& cloud) {
  const int num_parts = static_cast<int>(cloud.part_names.size());
  std::vector<PartRegion> out(num_parts);
  for (int part = 0; part < num_parts; ++part) {
    PartRegion& r = out[part];
    r.label = part;
    r.name = cloud.part_names[part];
    std::vector<Eigen::Vector3d> pts;
    for (size_t i = 0; i < cloud.points.size() && i < cloud.labels.size(); ++i) {
      if (cloud.labels[i] == part) pts.push_back(cloud.points[i].cast<double>());
    }
    r.num_points = static_cast<int>(pts.size());
    r.area_fraction =
        cloud.points.empty() ? 0.f : static_cast<float>(pts.size()) / cloud.points.size();
    if (pts.empty()) continue;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto& p : pts) mean += p;
    mean /= static_cast<double>(pts.size());
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (const auto& p : pts) cov += (p - mean) * (p - mean).transpose();
    cov /= static_cast<double>(pts.size());
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
    // Eigen sorts ascending; reorder major first and keep the frame right-handed.
    Eigen::Matrix3d axes;
    axes.col(0) = eig.eigenvectors().col(2);
    axes.col(1) = eig.eigenvectors().col(1);
    axes.col(2) = axes.col(0).cross(axes.col(1));
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e30), hi = Eigen::Vector3d::Constant(-1e30);
    for (const auto& p : pts) {
      const Eigen::Vector3d q = axes.transpose() * (p - mean);
      lo = lo.cwiseMin(q);
      hi = hi.cwiseMax(q);
    }
    r.centre_m = mean.cast<float>();
    r.axes = axes.cast<float>();
    r.extent_m = (hi - lo).cast<float>();
    // A part whose centre is near the object's centre (a bowl's body) gets its least principal
    // direction instead, pointing up where that is ambiguous.
    if (mean.norm() > 0.1 * (hi - lo).maxCoeff()) {
      r.outward_hint = mean.normalized().cast<float>();
    } else {
      Eigen::Vector3d minor = axes.col(2);
      if (minor.z() < 0) minor = -minor;
      r.outward_hint = minor.cast<float>();
    }
  }
  return out;
}

std::vector<PartRegion> PartRegions(const ObjectInstance& instance) {
  return PartRegions(SampleObjectPoints(instance, 4096, /*seed=*/0x5EED));
}

}  // namespace negrasp::objects
