// Torch half of the ShadowHand model: batched, differentiable forward kinematics and surface
// points. The kinematic tables come from shadow_hand_internal.h (one source of truth).

#include <torch/torch.h>

#include <mutex>

#include "common/hand/shadow_hand.h"
#include "common/hand/shadow_hand_internal.h"

namespace negrasp::hand {
namespace {

torch::Tensor Matrix3(const Eigen::Matrix3d& m) {
  torch::Tensor t = torch::empty({3, 3}, torch::kFloat64);
  auto a = t.accessor<double, 2>();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) a[r][c] = m(r, c);
  }
  return t;
}

Eigen::Matrix3d Skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d k;
  k << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return k;
}

// [..., 3] axis-angle -> [..., 3, 3] rotation (Rodrigues), finite gradients at zero angle.
torch::Tensor AxisAngleToMatrix(const torch::Tensor& aa) {
  const torch::Tensor theta2 = (aa * aa).sum(-1, /*keepdim=*/true).unsqueeze(-1);  // [...,1,1]
  const torch::Tensor small = theta2 < 1e-8;
  const torch::Tensor theta2_safe = torch::where(small, torch::ones_like(theta2), theta2);
  const torch::Tensor theta = theta2_safe.sqrt();
  // sin(t)/t and (1 - cos t)/t^2 with their Taylor series near zero.
  const torch::Tensor a = torch::where(small, 1.0 - theta2 / 6.0, theta.sin() / theta);
  const torch::Tensor b =
      torch::where(small, 0.5 - theta2 / 24.0, (1.0 - theta.cos()) / theta2_safe);
  const torch::Tensor x = aa.select(-1, 0), y = aa.select(-1, 1), z = aa.select(-1, 2);
  const torch::Tensor zero = torch::zeros_like(x);
  const torch::Tensor k =
      torch::stack({zero, -z, y, z, zero, -x, -y, x, zero}, -1).unflatten(-1, {3, 3});
  const torch::Tensor eye = torch::eye(3, aa.options());
  return eye + a * k + b * torch::matmul(k, k);
}

// One depth of the body tree, so that forward kinematics runs one batched step per level (five
// for the ShadowHand) instead of one per body: fewer, larger ops, which is what libtorch's per-op
// and autograd overhead rewards at these sizes.
struct TreeLevel {
  torch::Tensor bodies;        // [n] int64 body indices (>= 1)
  torch::Tensor parent_slots;  // [n] int64 index of each parent within the previous level
};

}  // namespace

struct ShadowHandModel::TorchData {
  // Float64 CPU constants; converted to the pose's dtype/device per call (small).
  torch::Tensor fixed_rot;         // [22, 3, 3] Rot(quat) of each body
  torch::Tensor fixed_pos;         // [22, 3]
  torch::Tensor axis_k;            // [22, 3, 3] skew(axis)
  torch::Tensor axis_k2;           // [22, 3, 3] skew(axis)^2
  torch::Tensor lower, upper;      // [22]
  torch::Tensor points_local_f32;  // [P, 3] float32
  torch::Tensor points_local;      // [P, 3] float64
  torch::Tensor point_links;       // [P] int64
  std::vector<TreeLevel> levels;   // levels 1.. of the body tree (level 0 is the palm alone)
  torch::Tensor link_slots;        // [17] int64: position of each link's body in the levels' concat
};

const ShadowHandModel::TorchData& ShadowHandModel::torch_data() const {
  std::call_once(torch_once_, [this] { torch_ = BuildTorchData(); });
  return *torch_;
}

std::shared_ptr<const ShadowHandModel::TorchData> ShadowHandModel::BuildTorchData() const {
  auto data = std::make_shared<TorchData>();
  const auto& bodies = internal::Bodies();
  std::vector<torch::Tensor> rot, pos, k, k2;
  for (int b = 1; b < internal::kNumBodies; ++b) {
    rot.push_back(Matrix3(bodies[b].rot.toRotationMatrix()));
    pos.push_back(
        torch::tensor({bodies[b].pos.x(), bodies[b].pos.y(), bodies[b].pos.z()}, torch::kFloat64));
    const Eigen::Matrix3d s = Skew(bodies[b].axis);
    k.push_back(Matrix3(s));
    k2.push_back(Matrix3(s * s));
  }
  std::array<int, internal::kNumBodies> depth{}, slot{};
  std::vector<std::vector<int64_t>> level_bodies = {{0}}, level_parents = {{}};
  for (int b = 1; b < internal::kNumBodies; ++b) {
    // Bodies are listed parents first (checked): a body's depth is its parent's plus one.
    TORCH_CHECK(bodies[b].parent >= 0 && bodies[b].parent < b, "ShadowHand body order");
    depth[b] = depth[bodies[b].parent] + 1;
    if (depth[b] >= static_cast<int>(level_bodies.size())) {
      level_bodies.emplace_back();
      level_parents.emplace_back();
    }
    slot[b] = static_cast<int>(level_bodies[depth[b]].size());
    level_bodies[depth[b]].push_back(b);
    level_parents[depth[b]].push_back(slot[bodies[b].parent]);
  }
  std::array<int, internal::kNumBodies> offset_of_level{};
  int offset = 0;
  for (size_t l = 0; l < level_bodies.size(); ++l) {
    offset_of_level[l] = offset;
    offset += static_cast<int>(level_bodies[l].size());
    if (l > 0) {
      data->levels.push_back({torch::tensor(level_bodies[l], torch::kInt64),
                              torch::tensor(level_parents[l], torch::kInt64)});
    }
  }
  std::vector<int64_t> link_slots;
  for (int body : internal::LinkBodies()) {
    link_slots.push_back(offset_of_level[depth[body]] + slot[body]);
  }
  data->link_slots = torch::tensor(link_slots, torch::kInt64);
  data->fixed_rot = torch::stack(rot);
  data->fixed_pos = torch::stack(pos);
  data->axis_k = torch::stack(k);
  data->axis_k2 = torch::stack(k2);
  std::vector<double> lo(JointLowerLimits().begin(), JointLowerLimits().end());
  std::vector<double> hi(JointUpperLimits().begin(), JointUpperLimits().end());
  data->lower = torch::tensor(lo, torch::kFloat64);
  data->upper = torch::tensor(hi, torch::kFloat64);
  const int64_t p = static_cast<int64_t>(points_local_.size());
  data->points_local = torch::empty({p, 3}, torch::kFloat64);
  data->point_links = torch::empty({p}, torch::kInt64);
  auto pa = data->points_local.accessor<double, 2>();
  auto la = data->point_links.accessor<int64_t, 1>();
  for (int64_t i = 0; i < p; ++i) {
    for (int c = 0; c < 3; ++c) pa[i][c] = points_local_[i][c];
    la[i] = point_links_[i];
  }
  data->points_local_f32 = data->points_local.to(torch::kFloat32);
  return data;
}

namespace {

// Link rotations [B, 17, 3, 3] and origins [B, 17, 3] in the object frame, one level of the body
// tree at a time (TreeLevel).
std::pair<torch::Tensor, torch::Tensor> LinkFrames(
    const torch::Tensor& pose, const torch::Tensor& fixed_rot, const torch::Tensor& fixed_pos,
    const torch::Tensor& axis_k, const torch::Tensor& axis_k2, const std::vector<TreeLevel>& levels,
    const torch::Tensor& link_slots) {
  TORCH_CHECK(pose.dim() == 2 && pose.size(1) == kPoseDim, "ShadowHandModel: pose must be [B, ",
              kPoseDim, "], got ", pose.sizes());
  TORCH_CHECK(pose.is_floating_point(), "ShadowHandModel: pose must be floating point");
  const auto opts = pose.options();
  const torch::Tensor rot = fixed_rot.to(opts), pos = fixed_pos.to(opts);
  const torch::Tensor k = axis_k.to(opts), k2 = axis_k2.to(opts);
  const torch::Tensor q = pose.slice(1, kJointOffset, kPoseDim).unsqueeze(-1).unsqueeze(-1);
  // Rot(axis, q) = I + sin q K + (1 - cos q) K^2 for all 22 joints at once: [B, 22, 3, 3].
  const torch::Tensor joint_rot = torch::eye(3, opts) + q.sin() * k + (1.0 - q.cos()) * k2;
  const torch::Tensor local_rot = torch::matmul(rot, joint_rot);  // body b at b - 1
  std::vector<torch::Tensor> level_rot = {
      AxisAngleToMatrix(pose.slice(1, kRotationOffset, kRotationOffset + 3)).unsqueeze(1)};
  std::vector<torch::Tensor> level_pos = {
      pose.slice(1, kTranslationOffset, kTranslationOffset + 3).unsqueeze(1)};
  for (const TreeLevel& level : levels) {
    const torch::Tensor joint = level.bodies - 1;
    const torch::Tensor parent_rot = level_rot.back().index_select(1, level.parent_slots);
    const torch::Tensor parent_pos = level_pos.back().index_select(1, level.parent_slots);
    level_pos.push_back(
        parent_pos +
        torch::matmul(parent_rot, pos.index_select(0, joint).unsqueeze(-1)).squeeze(-1));
    level_rot.push_back(torch::matmul(parent_rot, local_rot.index_select(1, joint)));
  }
  return {torch::cat(level_rot, 1).index_select(1, link_slots),
          torch::cat(level_pos, 1).index_select(1, link_slots)};
}

}  // namespace

torch::Tensor ShadowHandModel::LinkTransforms(const torch::Tensor& pose) const {
  const TorchData& d = torch_data();
  auto [rot, pos] =
      LinkFrames(pose, d.fixed_rot, d.fixed_pos, d.axis_k, d.axis_k2, d.levels, d.link_slots);
  const int64_t batch = pose.size(0);
  const torch::Tensor top = torch::cat({rot, pos.unsqueeze(-1)}, -1);  // [B, 17, 3, 4]
  torch::Tensor bottom = torch::zeros({1, 1, 1, 4}, pose.options());
  bottom.index_put_({0, 0, 0, 3}, 1.0);
  return torch::cat({top, bottom.expand({batch, kNumLinks, 1, 4})}, 2);
}

torch::Tensor ShadowHandModel::SurfacePoints(const torch::Tensor& pose) const {
  const TorchData& d = torch_data();
  auto [rot, pos] =
      LinkFrames(pose, d.fixed_rot, d.fixed_pos, d.axis_k, d.axis_k2, d.levels, d.link_slots);
  // Gathering each point's link frame, then one batched matmul, measured fastest forward +
  // backward here: the point mapping alone takes 6.6 ms CPU at B = 256, padded per-link layouts
  // 13.5-36 ms (one-off comparison on the 2-core machine under load).
  const torch::Tensor links = d.point_links.to(pose.device());
  const torch::Tensor local =
      (pose.scalar_type() == torch::kFloat32 ? d.points_local_f32 : d.points_local)
          .to(pose.options());
  const torch::Tensor r = rot.index_select(1, links);  // [B, P, 3, 3]
  const torch::Tensor t = pos.index_select(1, links);  // [B, P, 3]
  return torch::matmul(r, local.unsqueeze(-1)).squeeze(-1) + t;
}

const torch::Tensor& ShadowHandModel::SurfacePointLinks() const { return torch_data().point_links; }
const torch::Tensor& ShadowHandModel::SurfacePointsLocal() const {
  return torch_data().points_local_f32;
}

torch::Tensor ShadowHandModel::ShapeSignedDistances(const torch::Tensor& frames,
                                                    const torch::Tensor& points) const {
  TORCH_CHECK(frames.dim() == 4 && frames.size(1) == kNumLinks && frames.size(2) == 4 &&
                  frames.size(3) == 4,
              "ShapeSignedDistances: frames must be [B, ", kNumLinks, ", 4, 4]");
  TORCH_CHECK(points.dim() == 3 && points.size(0) == frames.size(0) && points.size(2) == 3,
              "ShapeSignedDistances: points must be [B, P, 3] with the frames' B");
  // Keeps the norms differentiable where a point sits exactly on a capsule's axis (m²).
  constexpr double kNormEpsilon_m2 = 1e-18;
  std::vector<torch::Tensor> out;
  for (const CollisionShape& s : CollisionShapes()) {
    const torch::Tensor frame = frames.select(1, s.link);  // [B, 4, 4]
    const torch::Tensor rot = frame.narrow(1, 0, 3).narrow(2, 0, 3);
    const torch::Tensor pos = frame.narrow(1, 0, 3).select(2, 3);
    // Row vectors: (p − t)ᵀ R = (Rᵀ (p − t))ᵀ, the point in the link frame.
    const torch::Tensor local = torch::matmul(points - pos.unsqueeze(1), rot);  // [B, P, 3]
    if (s.type == CollisionShape::Type::kCapsule) {
      const torch::Tensor z = local.select(-1, 2);
      const torch::Tensor axis =
          torch::stack({torch::zeros_like(z), torch::zeros_like(z), z.clamp(0.0, s.length_m)}, -1);
      out.push_back((local - axis).pow(2).sum(-1).add(kNormEpsilon_m2).sqrt() - s.radius_m);
    } else {
      const torch::Tensor center =
          torch::tensor({s.center_m.x(), s.center_m.y(), s.center_m.z()}, local.options());
      const torch::Tensor half = torch::tensor(
          {s.half_extents_m.x(), s.half_extents_m.y(), s.half_extents_m.z()}, local.options());
      const torch::Tensor q = (local - center).abs() - half;
      const torch::Tensor outside = torch::relu(q).pow(2).sum(-1).add(kNormEpsilon_m2).sqrt();
      const torch::Tensor inside = std::get<0>(q.max(-1)).clamp_max(0.0);
      out.push_back(outside + inside);
    }
  }
  return torch::stack(out, -1);
}

torch::Tensor ShadowHandModel::ClampJoints(const torch::Tensor& pose) const {
  TORCH_CHECK(pose.size(-1) == kPoseDim, "ClampJoints: last dimension must be ", kPoseDim);
  const TorchData& d = torch_data();
  const torch::Tensor q = pose.slice(-1, kJointOffset, kPoseDim);
  const torch::Tensor clamped =
      torch::max(torch::min(q, d.upper.to(pose.options())), d.lower.to(pose.options()));
  return torch::cat({pose.slice(-1, 0, kJointOffset), clamped}, -1);
}

torch::Tensor ShadowHandModel::JointLimitViolation(const torch::Tensor& pose) const {
  TORCH_CHECK(pose.size(-1) == kPoseDim, "JointLimitViolation: last dimension must be ", kPoseDim);
  const TorchData& d = torch_data();
  const torch::Tensor q = pose.slice(-1, kJointOffset, kPoseDim);
  return (torch::relu(q - d.upper.to(pose.options())) + torch::relu(d.lower.to(pose.options()) - q))
      .sum(-1);
}

namespace {

// DexGYS normalisation constants (docs/reference.md, ShadowHand): x_norm = (x - offset) / scale.
const std::pair<torch::Tensor, torch::Tensor>& NormScaleOffset() {
  static const std::pair<torch::Tensor, torch::Tensor> so = [] {
    std::vector<double> scale(kPoseDim), offset(kPoseDim, 0.0);
    for (int i = 0; i < 3; ++i) {
      scale[kTranslationOffset + i] = kTranslationRange_m;
      scale[kRotationOffset + i] = kRotationRange_rad;
    }
    for (int j = 0; j < kNumJoints; ++j) {
      scale[kJointOffset + j] = 0.5 * (JointUpper(j) - JointLower(j));
      offset[kJointOffset + j] = 0.5 * (JointUpper(j) + JointLower(j));
    }
    return std::make_pair(torch::tensor(scale, torch::kFloat64),
                          torch::tensor(offset, torch::kFloat64));
  }();
  return so;
}

}  // namespace

torch::Tensor NormalizePose(const torch::Tensor& pose) {
  TORCH_CHECK(pose.size(-1) == kPoseDim, "NormalizePose: last dimension must be ", kPoseDim);
  const auto& [scale, offset] = NormScaleOffset();
  return (pose - offset.to(pose.options())) / scale.to(pose.options());
}

torch::Tensor DenormalizePose(const torch::Tensor& normalized) {
  TORCH_CHECK(normalized.size(-1) == kPoseDim, "DenormalizePose: last dimension must be ",
              kPoseDim);
  const auto& [scale, offset] = NormScaleOffset();
  return normalized * scale.to(normalized.options()) + offset.to(normalized.options());
}

}  // namespace negrasp::hand
