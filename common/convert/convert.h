#pragma once
// Conversions between the negrasp.v1 messages and the geometry library's types, in one place
// for every service. Shapes are checked by the gateway's validation (services/gateway) and by
// each service before converting; these functions assume well-formed input but never read out
// of bounds (a trailing partial triple is dropped).

#include <array>

#include "common/geometry/triangle_mesh.h"
#include "common/hand/pose_layout.h"
#include "negrasp/v1/common.pb.h"

namespace negrasp::convert {

geometry::TriangleMesh MeshFromProto(const v1::Mesh& mesh);
void MeshToProto(const geometry::TriangleMesh& mesh, v1::Mesh* out);

// Points and (when present) normals; labels come from ObjectModel.point_labels.
geometry::PointCloud CloudFromProto(const v1::PointCloud& cloud);
void CloudToProto(const geometry::PointCloud& cloud, v1::PointCloud* out);

// HandPose <-> the 28-float grasp vector (translation 3, axis-angle 3, joints 22).
std::array<float, hand::kPoseDim> PoseFromProto(const v1::HandPose& pose);
void PoseToProto(const float* pose28, v1::HandPose* out);

}  // namespace negrasp::convert
