// The ODE implementation of PhysicsValidator (physics_validator.h, protocol in protocol.h).
//
// One request: the object's trimesh data and mass are built once and shared by every world;
// each pool worker builds one ODE world (object body, hand geoms, contact group) per request
// and reuses it for every (pose, direction) run it executes. Phase 1 (per pose, in parallel):
// forward kinematics, FCL penetration, squeeze. Phase 2 (per pose x direction, in parallel):
// the 1.67 s run under one gravity direction.
//
// ODE keeps two things in process globals that matter here: the random generator QuickStep
// uses to reorder constraints (dRand), and, in builds without ODE_EXT_mt_collisions (Debian's
// 0.16.2), the OPCODE collider cache of every trimesh collision. Both are therefore used under
// process-wide mutexes, one for steps and one for collisions (so one worker's collision overlaps
// another's step), and the generator is reseeded from (substep, direction) before every step,
// which makes each run's result independent of how threads interleave (deterministic output).
// Everything else (FK, FCL penetration, contact joints, bookkeeping) runs unlocked. Within one
// process at most two workers make progress at once; throughput scales with service replicas.

#include <ode/ode.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "absl/synchronization/mutex.h"
#include "common/geometry/mesh_collision.h"
#include "common/hand/shadow_hand.h"
#include "common/physics/internal/thread_pool.h"
#include "common/physics/physics_validator.h"
#include "common/status/status_macros.h"

namespace negrasp::physics {
namespace {

// ---- Process-wide ODE state ----
struct OdeProcess {
  // Serialises QuickStep (its dRand reseeding and the world's default threading object).
  absl::Mutex step;
  // Serialises trimesh collisions (one global OPCODE cache) unless ODE_EXT_mt_collisions.
  // Separate from `step`, so one worker's collision overlaps another's step; taken first when
  // both are needed (OdeExclusiveLock).
  absl::Mutex collision ABSL_ACQUIRED_BEFORE(step);
  bool mt_collisions = false;
};

OdeProcess& Ode() {
  static OdeProcess* const ode = [] {
    dInitODE2(0);
    auto* p = new OdeProcess;
    p->mt_collisions = dCheckConfiguration("ODE_EXT_mt_collisions") != 0;
    return p;
  }();
  return *ode;
}

// For absl::MutexLockMaybe: the collision mutex, or nullptr when ODE collides thread-safely.
absl::Mutex* CollisionMutex() {
  OdeProcess& ode = Ode();
  return ode.mt_collisions ? nullptr : &ode.collision;
}

// Both ODE locks, collision then step (members lock in declaration order), for creating and
// destroying ODE objects.
struct OdeExclusiveLock {
  absl::MutexLock collision{&Ode().collision};
  absl::MutexLock step{&Ode().step};
};

void OdeThreadStart() {
  Ode();
  dAllocateODEDataForThread(dAllocateMaskAll);
}
void OdeThreadExit() { dCleanupODEAllDataForThread(); }

const char* DirectionName(int d) {
  static const char* const kNames[kNumDirections] = {"+x", "-x", "+y", "-y", "+z", "-z"};
  return kNames[d];
}

// ---- The object: trimesh data with the body origin at the centre of mass ----
class OdeObject {
 public:
  static absl::StatusOr<std::unique_ptr<OdeObject>> Create(const geometry::TriangleMesh& mesh,
                                                           double density_kg_m3) {
    auto object = std::unique_ptr<OdeObject>(new OdeObject);
    // Volume and centre of mass by the divergence theorem (signed tetrahedra to
    // the origin).
    double volume = 0.0;
    Eigen::Vector3d moment = Eigen::Vector3d::Zero();
    double area = 0.0;
    Eigen::Vector3d area_centroid = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3i& t : mesh.triangles) {
      const Eigen::Vector3d a = mesh.vertices[t[0]].cast<double>();
      const Eigen::Vector3d b = mesh.vertices[t[1]].cast<double>();
      const Eigen::Vector3d c = mesh.vertices[t[2]].cast<double>();
      const double v = a.dot(b.cross(c)) / 6.0;
      volume += v;
      moment += v * (a + b + c) / 4.0;
      const double ar = 0.5 * (b - a).cross(c - a).norm();
      area += ar;
      area_centroid += ar * (a + b + c) / 3.0;
    }
    const bool flip = volume < 0;  // inside-out mesh: wind it outwards for ODE's normals
    Eigen::Vector3d com;
    const bool solid = std::abs(volume) > 1e-9;  // 1 mm^3
    if (solid) {
      com = moment / volume;
    } else {
      com = area_centroid / area;  // open or flat mesh: fall back to the surface centroid
    }
    object->com_ = com;

    object->vertices_.reserve(3 * mesh.vertices.size());
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e30), hi = -lo;
    for (const Eigen::Vector3f& v : mesh.vertices) {
      const Eigen::Vector3d p = v.cast<double>() - com;
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
      for (int k = 0; k < 3; ++k) object->vertices_.push_back(p[k]);
    }
    object->indices_.reserve(3 * mesh.triangles.size());
    for (const Eigen::Vector3i& t : mesh.triangles) {
      object->indices_.push_back(static_cast<dTriIndex>(t[0]));
      object->indices_.push_back(static_cast<dTriIndex>(flip ? t[2] : t[1]));
      object->indices_.push_back(static_cast<dTriIndex>(flip ? t[1] : t[2]));
    }
    object->data_ = dGeomTriMeshDataCreate();
    dGeomTriMeshDataBuildDouble(object->data_, object->vertices_.data(), 3 * sizeof(double),
                                static_cast<int>(mesh.vertices.size()), object->indices_.data(),
                                static_cast<int>(object->indices_.size()), 3 * sizeof(dTriIndex));
    dGeomTriMeshDataPreprocess2(object->data_, 1U << dTRIDATAPREPROCESS_BUILD_CONCAVE_EDGES,
                                nullptr);

    // Mass and inertia from the mesh (dMassSetTrimesh); the vertices are
    // already relative to the centre of mass, so only a rounding-level
    // translation remains.
    dMass m;
    dMassSetZero(&m);
    if (solid) {
      dGeomID probe = dCreateTriMesh(nullptr, object->data_, nullptr, nullptr, nullptr);
      dMassSetTrimesh(&m, density_kg_m3, probe);
      dGeomDestroy(probe);
      dMassTranslate(&m, -m.c[0], -m.c[1], -m.c[2]);
    }
    if (!solid || !(m.mass > 0) || !std::isfinite(m.mass) || !dMassCheck(&m)) {
      // Not a closed solid: a box of the bounding extents, with the mesh volume
      // when there is one, else half the box (a thin shell still has to weigh
      // something).
      const Eigen::Vector3d ext = (hi - lo).cwiseMax(1e-3);
      const double box_volume = ext.prod();
      const double v = solid ? std::min(std::abs(volume), box_volume) : 0.5 * box_volume;
      dMassSetBoxTotal(&m, density_kg_m3 * v, ext.x(), ext.y(), ext.z());
      object->mass_fallback_ = true;
    }
    m.c[0] = m.c[1] = m.c[2] = 0;
    object->mass_ = m;
    object->local_min_ = lo;
    object->local_max_ = hi;
    return object;
  }

  ~OdeObject() {
    if (data_ != nullptr) dGeomTriMeshDataDestroy(data_);
  }

  dTriMeshDataID data() const { return data_; }
  const dMass& mass() const { return mass_; }
  const Eigen::Vector3d& com() const { return com_; }  // object frame, metres
  double radius() const { return std::max(local_min_.norm(), local_max_.norm()); }
  bool mass_fallback() const { return mass_fallback_; }

 private:
  OdeObject() = default;
  std::vector<double> vertices_;
  std::vector<dTriIndex> indices_;
  dTriMeshDataID data_ = nullptr;
  dMass mass_;
  Eigen::Vector3d com_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d local_min_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d local_max_ = Eigen::Vector3d::Zero();
  bool mass_fallback_ = false;
};

// A hand posed for the runs: one frame per collision shape (geom centre and
// rotation, object frame), squeezed. Shared read-only by the six runs of the
// pose.
struct PosedHand {
  std::vector<Eigen::Vector3d> position;
  std::vector<Eigen::Matrix3d> rotation;
  int squeezed_shapes = 0;
  double max_penetration_m = 0.0;
  int deepest_link = -1;
  double prepare_s = 0.0;
};

struct ContactPoint {
  dContactGeom geom;
  int shape = 0;
};

void ToOdeRotation(const Eigen::Matrix3d& r, dMatrix3 out) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) out[4 * i + j] = r(i, j);
    out[4 * i + 3] = 0;
  }
}

// One ODE world owned by one pool worker for one request.
class WorkerSim {
 public:
  WorkerSim(const OdeObject& object, const std::vector<hand::CollisionShape>& shapes)
      : object_(object), shapes_(shapes), per_shape_(shapes.size(), 0) {
    world_ = dWorldCreate();
    hand_space_ = dSimpleSpaceCreate(nullptr);
    contact_group_ = dJointGroupCreate(0);
    body_ = dBodyCreate(world_);
    dBodySetMass(body_, &object.mass());
    object_geom_ = dCreateTriMesh(nullptr, object.data(), nullptr, nullptr, nullptr);
    dGeomSetBody(object_geom_, body_);
    dWorldSetAutoDisableFlag(world_, 0);
    dWorldSetQuickStepNumIterations(world_, kSolverIterations);
    for (size_t i = 0; i < shapes_.size(); ++i) {
      const hand::CollisionShape& s = shapes_[i];
      dGeomID g, probe;
      if (s.type == hand::CollisionShape::Type::kCapsule) {
        // ODE's capsule: axis z, centred, `length` = the segment between the
        // cap centres.
        g = dCreateCapsule(hand_space_, s.radius_m, s.length_m);
        probe = dCreateCapsule(nullptr, s.radius_m, s.length_m);
      } else {
        const Eigen::Vector3d full = 2 * s.half_extents_m;
        g = dCreateBox(hand_space_, full.x(), full.y(), full.z());
        probe = dCreateBox(nullptr, full.x(), full.y(), full.z());
      }
      dGeomSetData(g, reinterpret_cast<void*>(static_cast<intptr_t>(i + 1)));
      hand_geoms_.push_back(g);
      probes_.push_back(probe);
    }
  }

  ~WorkerSim() {
    OdeExclusiveLock lock;
    for (dGeomID p : probes_) dGeomDestroy(p);
    dGeomDestroy(object_geom_);
    dSpaceDestroy(hand_space_);  // destroys the hand geoms it holds (cleanup mode on)
    dJointGroupDestroy(contact_group_);
    dBodyDestroy(body_);
    dWorldDestroy(world_);
  }

  WorkerSim(const WorkerSim&) = delete;
  WorkerSim& operator=(const WorkerSim&) = delete;

  // Phase 1: frames of every shape from FK, then the squeeze (protocol.h): each
  // shape within reach is moved along its contact normal until it overlaps the
  // object by squeeze_depth_m.
  void PrepareHand(const GraspPose& pose, const geometry::MeshCollider& collider,
                   const SimConfig& config, PosedHand* out) {
    GraspPose clamped = pose;
    hand::ShadowHandModel::ClampJointsInPlace(clamped.data());
    const auto frames = hand::ShadowHandModel::Default().LinkTransformsEigen(clamped.data());
    const size_t n = shapes_.size();
    out->position.resize(n);
    out->rotation.resize(n);
    for (size_t i = 0; i < n; ++i) {
      const hand::CollisionShape& s = shapes_[i];
      const Eigen::Isometry3d& t = frames[s.link];
      const Eigen::Vector3d local = s.type == hand::CollisionShape::Type::kCapsule
                                        ? Eigen::Vector3d(0, 0, 0.5 * s.length_m)
                                        : s.center_m;
      out->position[i] = t * local;
      out->rotation[i] = t.linear();
      // Penetration of the unsqueezed shape into the object mesh (FCL).
      double depth_m;
      if (s.type == hand::CollisionShape::Type::kCapsule) {
        geometry::Capsule capsule;
        capsule.a = t * Eigen::Vector3d::Zero();
        capsule.b = t * Eigen::Vector3d(0, 0, s.length_m);
        capsule.radius_m = s.radius_m;
        depth_m = collider.PenetrationDepth(capsule);
      } else {
        geometry::OrientedBox box;
        box.pose = t * Eigen::Translation3d(s.center_m);
        box.half_extents_m = s.half_extents_m;
        depth_m = collider.PenetrationDepth(box);
      }
      if (std::isfinite(depth_m) && depth_m > out->max_penetration_m) {
        out->max_penetration_m = depth_m;
        out->deepest_link = s.link;
      }
    }
    ResetObject();
    const double reach = config.squeeze_reach_m;
    const double squeeze = config.squeeze_depth_m;
    out->squeezed_shapes = 0;
    if (squeeze <= 0) return;
    absl::MutexLockMaybe lock(CollisionMutex());
    for (size_t i = 0; i < n; ++i) {
      const hand::CollisionShape& s = shapes_[i];
      dGeomID probe = probes_[i];
      if (s.type == hand::CollisionShape::Type::kCapsule) {
        dGeomCapsuleSetParams(probe, s.radius_m + reach, s.length_m);
      } else {
        const Eigen::Vector3d full = 2 * (s.half_extents_m.array() + reach).matrix();
        dGeomBoxSetLengths(probe, full.x(), full.y(), full.z());
      }
      dMatrix3 r;
      ToOdeRotation(out->rotation[i], r);
      dGeomSetPosition(probe, out->position[i].x(), out->position[i].y(), out->position[i].z());
      dGeomSetRotation(probe, r);
      dContactGeom contacts[kMaxContactsPerShape];
      const int count =
          dCollide(probe, object_geom_, kMaxContactsPerShape, contacts, sizeof(dContactGeom));
      int deepest = -1;
      for (int c = 0; c < count; ++c) {
        if (!std::isfinite(contacts[c].depth)) continue;
        if (deepest < 0 || contacts[c].depth > contacts[deepest].depth) deepest = c;
      }
      if (deepest < 0) continue;
      const double gap_m = reach - contacts[deepest].depth;  // < 0 when already overlapping
      const double shift_m = gap_m + squeeze;
      if (shift_m <= 0) continue;
      // The normal points into the first geom (the shape): moving the shape
      // along -normal presses it into the object.
      const Eigen::Vector3d normal(contacts[deepest].normal[0], contacts[deepest].normal[1],
                                   contacts[deepest].normal[2]);
      if (!normal.allFinite() || normal.norm() < 0.5) continue;
      out->position[i] -= shift_m * normal.normalized();
      ++out->squeezed_shapes;
    }
  }

  // Phase 2: one run under gravity direction `direction`.
  DirectionResult Run(const PosedHand& posed, int direction, const SimConfig& config) {
    DirectionResult result;
    const Eigen::Vector3d dir(kDirections[direction][0], kDirections[direction][1],
                              kDirections[direction][2]);
    result.gravity = dir;
    const Eigen::Vector3d g = kGravity_m_s2 * dir;
    const int axis = direction / 2;
    const double sign = dir[axis];

    // Hand geoms at their squeezed frames; the hand's extent along the gravity
    // axis.
    double hand_lo = 1e30, hand_hi = -1e30;
    for (size_t i = 0; i < hand_geoms_.size(); ++i) {
      dMatrix3 r;
      ToOdeRotation(posed.rotation[i], r);
      dGeomSetPosition(hand_geoms_[i], posed.position[i].x(), posed.position[i].y(),
                       posed.position[i].z());
      dGeomSetRotation(hand_geoms_[i], r);
      dReal aabb[6];
      dGeomGetAABB(hand_geoms_[i], aabb);
      hand_lo = std::min(hand_lo, aabb[2 * axis]);
      hand_hi = std::max(hand_hi, aabb[2 * axis + 1]);
    }
    ResetObject();
    dWorldSetGravity(world_, g.x(), g.y(), g.z());

    const double h = config.time_step_s / config.substeps;
    const double k = config.contact_stiffness_N_m;
    const double c = config.contact_damping_N_s_m;
    dSurfaceParameters surface{};
    surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
    surface.mu = config.friction;
    surface.soft_erp = h * k / (h * k + c);
    surface.soft_cfm = 1.0 / (h * k + c);

    const Eigen::Vector3d start = object_.com();
    const int total = config.steps * config.substeps;
    bool at_rest = false;
    int simulated = 0;
    bool diverged = false;
    std::string divergence;
    Eigen::Vector3d p = start, v = Eigen::Vector3d::Zero(), w = Eigen::Vector3d::Zero();
    Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
    Eigen::Vector3d window_p = p;
    Eigen::Quaterniond window_q = q;

    for (int s = 0; s < total; ++s) {
      {
        absl::MutexLockMaybe lock(CollisionMutex());
        Collide(&contacts_);
      }
      const int contact_count = static_cast<int>(contacts_.size());
      // Each hand shape acts as one spring however many points ODE reports for it: the
      // per-point stiffness and damping are divided by the shape's point count (same ERP, CFM
      // times the count), so the force does not jump as triangles come and go.
      std::fill(per_shape_.begin(), per_shape_.end(), 0);
      for (const ContactPoint& cp : contacts_) ++per_shape_[cp.shape];
      for (const ContactPoint& cp : contacts_) {
        dContact contact{};
        contact.surface = surface;
        contact.surface.soft_cfm = surface.soft_cfm * per_shape_[cp.shape];
        contact.geom = cp.geom;
        dJointID j = dJointCreateContact(world_, contact_group_, &contact);
        dJointAttach(j, body_, nullptr);
      }
      {
        // Seeded per (substep, direction) so QuickStep's constraint order, and so the result,
        // does not depend on other threads' use of ODE's global generator.
        absl::MutexLock lock(&Ode().step);
        dRandSetSeed(static_cast<unsigned long>(s) * 7919UL +
                     static_cast<unsigned long>(direction));
        dWorldQuickStep(world_, h);
      }
      dJointGroupEmpty(contact_group_);
      ++simulated;
      ReadState(&p, &q, &v, &w);
      const double t = (s + 1) * h;
      if (!p.allFinite() || !v.allFinite() || !w.allFinite() || !q.coeffs().allFinite()) {
        diverged = true;
        divergence = "simulation diverged (non-finite state)";
        break;
      }
      if ((p - start).norm() > kDivergedDistance_m) {
        diverged = true;
        divergence = "simulation diverged (object left the scene)";
        break;
      }
      if (v.norm() > kGravity_m_s2 * t + kEjectSpeedMargin_m_s) {
        diverged = true;
        divergence = absl::StrFormat("object ejected at %.1f m/s", v.norm());
        break;
      }
      if (config.early_exit && contact_count == 0 && v.dot(dir) >= 0) {
        // Falling clear: wholly beyond the hand along gravity and moving along
        // it.
        dReal aabb[6];
        dGeomGetAABB(object_geom_, aabb);
        const bool beyond = sign > 0 ? aabb[2 * axis] > hand_hi : aabb[2 * axis + 1] < hand_lo;
        if (beyond) {
          // Remaining n substeps of semi-implicit Euler: v += g h; p += v h.
          const double n = total - (s + 1);
          p += n * h * v + h * h * g * n * (n + 1) / 2;
          break;
        }
      }
      // Quasi-static: still touching and, over the last window, moved and
      // turned less than the rest tolerances (protocol.h; opt-in, not exact).
      if (config.early_exit && config.rest_exit && (s + 1) % kRestWindowSubsteps == 0) {
        const double moved = (p - window_p).norm();
        const double turned = q.angularDistance(window_q);
        if (contact_count > 0 && s + 1 >= 2 * kRestWindowSubsteps && moved < kRestDisplacement_m &&
            turned < kRestRotation_rad) {
          at_rest = true;
          break;
        }
        window_p = p;
        window_q = q;
      }
    }

    result.substeps_simulated = simulated;
    result.displacement_m = (p - start).norm();
    const double qv = q.vec().norm();
    result.rotation_rad = 2.0 * std::atan2(qv, std::abs(q.w()));
    if (diverged) {
      result.held = false;
      result.failure = divergence;
      return result;
    }
    // Links touching the object in the final state.
    if (simulated == total || at_rest) {
      absl::MutexLockMaybe lock(CollisionMutex());
      Collide(&contacts_);
    } else {
      contacts_.clear();  // fell clear
    }
    bool touching[hand::kNumLinks] = {};
    for (const ContactPoint& cp : contacts_) touching[shapes_[cp.shape].link] = true;
    result.contact_count = static_cast<int>(std::count(touching, touching + hand::kNumLinks, true));

    if (config.criterion == StabilityCriterion::kContact) {
      result.held = result.contact_count > 0;
      if (!result.held) result.failure = "lost contact";
    } else {
      result.held = result.displacement_m < config.displacement_threshold_m;
      if (!result.held) {
        result.failure = absl::StrFormat("moved %.1f cm", 100 * result.displacement_m);
      }
    }
    return result;
  }

 private:
  void ResetObject() {
    const Eigen::Vector3d& c = object_.com();
    dBodySetPosition(body_, c.x(), c.y(), c.z());
    const dQuaternion identity = {1, 0, 0, 0};
    dBodySetQuaternion(body_, identity);
    dBodySetLinearVel(body_, 0, 0, 0);
    dBodySetAngularVel(body_, 0, 0, 0);
    dBodySetForce(body_, 0, 0, 0);
    dBodySetTorque(body_, 0, 0, 0);
    dBodyEnable(body_);
  }

  void ReadState(Eigen::Vector3d* p, Eigen::Quaterniond* q, Eigen::Vector3d* v,
                 Eigen::Vector3d* w) const {
    const dReal* pp = dBodyGetPosition(body_);
    const dReal* qq = dBodyGetQuaternion(body_);
    const dReal* vv = dBodyGetLinearVel(body_);
    const dReal* ww = dBodyGetAngularVel(body_);
    *p = Eigen::Vector3d(pp[0], pp[1], pp[2]);
    *q = Eigen::Quaterniond(qq[0], qq[1], qq[2], qq[3]);
    *v = Eigen::Vector3d(vv[0], vv[1], vv[2]);
    *w = Eigen::Vector3d(ww[0], ww[1], ww[2]);
  }

  // REQUIRES: CollisionLock() held. Object-vs-hand contacts of the current state.
  void Collide(std::vector<ContactPoint>* out) {
    out->clear();
    dSpaceCollide2(object_geom_, reinterpret_cast<dGeomID>(hand_space_), this, &NearCallback);
  }

  static void NearCallback(void* data, dGeomID o1, dGeomID o2) {
    auto* self = static_cast<WorkerSim*>(data);
    dGeomID shape_geom = o1 == self->object_geom_ ? o2 : o1;
    const int shape = static_cast<int>(reinterpret_cast<intptr_t>(dGeomGetData(shape_geom))) - 1;
    if (shape < 0) return;
    dContactGeom buf[kMaxContactsPerShape];
    // Object first: the normal points into the object body (body 1 of the
    // joint).
    const int n =
        dCollide(self->object_geom_, shape_geom, kMaxContactsPerShape, buf, sizeof(dContactGeom));
    for (int i = 0; i < n; ++i) {
      if (!std::isfinite(buf[i].depth) || !std::isfinite(buf[i].normal[0])) continue;
      self->contacts_.push_back(ContactPoint{buf[i], shape});
    }
  }

  const OdeObject& object_;
  const std::vector<hand::CollisionShape>& shapes_;
  dWorldID world_ = nullptr;
  dSpaceID hand_space_ = nullptr;
  dJointGroupID contact_group_ = nullptr;
  dBodyID body_ = nullptr;
  dGeomID object_geom_ = nullptr;
  std::vector<dGeomID> hand_geoms_;
  std::vector<dGeomID> probes_;
  std::vector<ContactPoint> contacts_;
  std::vector<int> per_shape_;  // contact points per shape in the current substep
};

std::string Reason(const PoseResult& r, const SimConfig& config) {
  std::vector<std::string> parts;
  if (r.max_penetration_m >= config.penetration_threshold_m) {
    parts.push_back(absl::StrFormat(
        "penetration %.1f mm >= %.1f mm (%s)", 1000 * r.max_penetration_m,
        1000 * config.penetration_threshold_m,
        r.deepest_link >= 0 ? std::string(hand::LinkName(r.deepest_link)) : "hand"));
  }
  // Group the failing directions by their failure text: "lost contact under +x,
  // -z".
  std::vector<std::pair<std::string, std::vector<std::string>>> groups;
  for (int d = 0; d < kNumDirections; ++d) {
    const DirectionResult& dr = r.directions[d];
    if (dr.held) continue;
    // "moved 3.1 cm" differs per direction; group on the first word pair only.
    std::string key = dr.failure;
    if (key.rfind("moved", 0) == 0) key = "moved";
    auto it =
        std::find_if(groups.begin(), groups.end(), [&](const auto& gr) { return gr.first == key; });
    if (it == groups.end()) {
      groups.push_back({key, {}});
      it = groups.end() - 1;
    }
    it->second.push_back(key == "moved"
                             ? absl::StrCat(DirectionName(d), " (", dr.failure.substr(6), ")")
                             : DirectionName(d));
  }
  for (const auto& [key, dirs] : groups) {
    if (key == "moved") {
      parts.push_back(absl::StrCat(
          "moved more than ", absl::StrFormat("%.1f cm", 100 * config.displacement_threshold_m),
          " under ", absl::StrJoin(dirs, ", ")));
    } else {
      parts.push_back(absl::StrCat(key, " under ", absl::StrJoin(dirs, ", ")));
    }
  }
  return absl::StrJoin(parts, "; ");
}

class OdePhysicsValidator final : public PhysicsValidator {
 public:
  explicit OdePhysicsValidator(OdeValidatorOptions options) {
    Ode();
    int threads = options.num_threads;
    if (threads <= 0) threads = static_cast<int>(std::thread::hardware_concurrency());
    threads = std::clamp(threads, 1, kNumDirections);
    pool_ = std::make_unique<internal::ThreadPool>(threads, &OdeThreadStart, &OdeThreadExit);
  }

  absl::StatusOr<std::vector<PoseResult>> Validate(const geometry::TriangleMesh& object,
                                                   absl::Span<const GraspPose> poses,
                                                   const SimConfig& config) const override {
    RETURN_IF_ERROR(CheckConfig(config));
    RETURN_IF_ERROR(CheckMesh(object));
    RETURN_IF_ERROR(CheckPoses(poses));
    std::vector<PoseResult> results(poses.size());
    if (poses.empty()) return results;

    ASSIGN_OR_RETURN(std::unique_ptr<geometry::MeshCollider> collider,
                     geometry::MeshCollider::Create(object));
    std::unique_ptr<OdeObject> ode_object;
    {
      OdeExclusiveLock lock;
      ASSIGN_OR_RETURN(ode_object, OdeObject::Create(object, config.object_density_kg_m3));
    }
    const std::vector<hand::CollisionShape>& shapes =
        hand::ShadowHandModel::Default().CollisionShapes();

    std::vector<std::unique_ptr<WorkerSim>> sims(pool_->size());
    auto sim_for = [&](int worker) -> WorkerSim& {
      if (!sims[worker]) {
        OdeExclusiveLock lock;
        sims[worker] = std::make_unique<WorkerSim>(*ode_object, shapes);
      }
      return *sims[worker];
    };

    using Clock = std::chrono::steady_clock;
    std::vector<PosedHand> posed(poses.size());
    pool_->ParallelFor(static_cast<int>(poses.size()), [&](int i, int worker) {
      const auto t0 = Clock::now();
      sim_for(worker).PrepareHand(poses[i], *collider, config, &posed[i]);
      posed[i].prepare_s = std::chrono::duration<double>(Clock::now() - t0).count();
    });

    std::vector<double> run_s(poses.size() * kNumDirections, 0.0);
    pool_->ParallelFor(static_cast<int>(poses.size()) * kNumDirections, [&](int task, int worker) {
      const int i = task / kNumDirections, d = task % kNumDirections;
      const auto t0 = Clock::now();
      results[i].directions[d] = sim_for(worker).Run(posed[i], d, config);
      run_s[task] = std::chrono::duration<double>(Clock::now() - t0).count();
    });
    sims.clear();

    for (size_t i = 0; i < poses.size(); ++i) {
      PoseResult& r = results[i];
      r.max_penetration_m = posed[i].max_penetration_m;
      r.deepest_link = posed[i].deepest_link;
      r.sim_time_s = posed[i].prepare_s;
      r.directions_held = 0;
      for (int d = 0; d < kNumDirections; ++d) {
        r.sim_time_s += run_s[i * kNumDirections + d];
        if (r.directions[d].held) ++r.directions_held;
      }
      r.stable = r.directions_held == kNumDirections &&
                 r.max_penetration_m < config.penetration_threshold_m;
      r.reason = r.stable ? "" : Reason(r, config);
    }
    return results;
  }

 private:
  std::unique_ptr<internal::ThreadPool> pool_;
};

}  // namespace

std::unique_ptr<PhysicsValidator> NewOdePhysicsValidator(OdeValidatorOptions options) {
  return std::make_unique<OdePhysicsValidator>(options);
}

absl::StatusOr<std::vector<PoseResult>> ValidateGrasps(const geometry::TriangleMesh& object,
                                                       absl::Span<const GraspPose> poses,
                                                       const SimConfig& config) {
  static PhysicsValidator* const validator = NewOdePhysicsValidator().release();
  return validator->Validate(object, poses, config);
}

}  // namespace negrasp::physics
