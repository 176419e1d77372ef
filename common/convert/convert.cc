#include "common/convert/convert.h"

namespace negrasp::convert {

geometry::TriangleMesh MeshFromProto(const v1::Mesh& mesh) {
  geometry::TriangleMesh out;
  const int nv = mesh.vertices_size() / 3;
  out.vertices.reserve(nv);
  for (int i = 0; i < nv; ++i) {
    out.vertices.emplace_back(mesh.vertices(3 * i), mesh.vertices(3 * i + 1),
                              mesh.vertices(3 * i + 2));
  }
  const int nt = mesh.triangles_size() / 3;
  out.triangles.reserve(nt);
  for (int i = 0; i < nt; ++i) {
    out.triangles.emplace_back(static_cast<int>(mesh.triangles(3 * i)),
                               static_cast<int>(mesh.triangles(3 * i + 1)),
                               static_cast<int>(mesh.triangles(3 * i + 2)));
  }
  return out;
}

void MeshToProto(const geometry::TriangleMesh& mesh, v1::Mesh* out) {
  out->Clear();
  out->mutable_vertices()->Reserve(3 * static_cast<int>(mesh.vertices.size()));
  for (const auto& v : mesh.vertices) {
    for (int k = 0; k < 3; ++k) out->add_vertices(v[k]);
  }
  out->mutable_triangles()->Reserve(3 * static_cast<int>(mesh.triangles.size()));
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) out->add_triangles(static_cast<uint32_t>(t[k]));
  }
}

geometry::PointCloud CloudFromProto(const v1::PointCloud& cloud) {
  geometry::PointCloud out;
  const int n = cloud.xyz_size() / 3;
  out.points.reserve(n);
  for (int i = 0; i < n; ++i) {
    out.points.emplace_back(cloud.xyz(3 * i), cloud.xyz(3 * i + 1), cloud.xyz(3 * i + 2));
  }
  if (cloud.normals_size() == cloud.xyz_size()) {
    out.normals.reserve(n);
    for (int i = 0; i < n; ++i) {
      out.normals.emplace_back(cloud.normals(3 * i), cloud.normals(3 * i + 1),
                               cloud.normals(3 * i + 2));
    }
  }
  return out;
}

void CloudToProto(const geometry::PointCloud& cloud, v1::PointCloud* out) {
  out->Clear();
  out->mutable_xyz()->Reserve(3 * static_cast<int>(cloud.points.size()));
  for (const auto& p : cloud.points) {
    for (int k = 0; k < 3; ++k) out->add_xyz(p[k]);
  }
  if (cloud.has_normals()) {
    for (const auto& n : cloud.normals) {
      for (int k = 0; k < 3; ++k) out->add_normals(n[k]);
    }
  }
}

std::array<float, hand::kPoseDim> PoseFromProto(const v1::HandPose& pose) {
  using hand::kJointOffset, hand::kNumJoints, hand::kRotationOffset, hand::kTranslationOffset;
  std::array<float, hand::kPoseDim> out{};
  for (int i = 0; i < 3 && i < pose.translation_size(); ++i) {
    out[kTranslationOffset + i] = pose.translation(i);
  }
  for (int i = 0; i < 3 && i < pose.axis_angle_size(); ++i) {
    out[kRotationOffset + i] = pose.axis_angle(i);
  }
  for (int i = 0; i < kNumJoints && i < pose.joints_size(); ++i) {
    out[kJointOffset + i] = pose.joints(i);
  }
  return out;
}

void PoseToProto(const float* pose28, v1::HandPose* out) {
  using hand::kJointOffset, hand::kNumJoints, hand::kRotationOffset, hand::kTranslationOffset;
  out->Clear();
  for (int i = 0; i < 3; ++i) out->add_translation(pose28[kTranslationOffset + i]);
  for (int i = 0; i < 3; ++i) out->add_axis_angle(pose28[kRotationOffset + i]);
  for (int i = 0; i < kNumJoints; ++i) out->add_joints(pose28[kJointOffset + i]);
}

}  // namespace negrasp::convert
