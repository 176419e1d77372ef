#include "clients/cli/object_file.h"

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "common/convert/convert.h"
#include "common/geometry/mesh_io.h"
#include "common/status/status_macros.h"
#include "proto/request_limits.h"

namespace negrasp::cli {
namespace {

// Every element labelled with a named part. `what` is "face", "vertex" or "point".
absl::Status CheckLabels(const std::string& path, const char* what, const std::vector<int>& labels,
                         const std::vector<std::string>& part_names) {
  const bool ply = absl::EndsWithIgnoreCase(path, ".ply");
  for (size_t i = 0; i < labels.size(); ++i) {
    const int label = labels[i];
    if (label < 0) {
      return absl::InvalidArgumentError(absl::StrCat(
          path, ": ", what, " ", i, " has no part while others have one (",
          ply ? "label -1" : "outside every g group", "); label every ", what, " or none"));
    }
    if (label >= static_cast<int>(part_names.size()) || part_names[label].empty()) {
      return absl::InvalidArgumentError(absl::StrCat(path, ": ", what, " ", i, " has label ", label,
                                                     ", which has no name; add the header line "
                                                     "'comment part ",
                                                     label, " <name>'"));
    }
  }
  return absl::OkStatus();
}

// A face takes the label two or three of its corners share, else its first corner's.
std::vector<int> FaceLabelsByVote(const geometry::TriangleMesh& mesh,
                                  const std::vector<int>& vertex_labels) {
  std::vector<int> face_labels;
  face_labels.reserve(mesh.num_triangles());
  for (const Eigen::Vector3i& t : mesh.triangles) {
    const int a = vertex_labels[t[0]], b = vertex_labels[t[1]], c = vertex_labels[t[2]];
    face_labels.push_back(b == c && a != b ? b : a);
  }
  return face_labels;
}

}  // namespace

absl::StatusOr<ObjectFile> ReadObjectFile(const std::string& path) {
  ObjectFile file;
  file.path = path;
  absl::StatusOr<geometry::TriangleMesh> mesh = geometry::ReadMesh(path);
  if (mesh.ok() && mesh->num_triangles() > 0) {
    file.mesh = *std::move(mesh);
    if (file.mesh.has_labels()) {
      RETURN_IF_ERROR(CheckLabels(path, "face", file.mesh.face_labels, file.mesh.part_names));
    } else if (absl::EndsWithIgnoreCase(path, ".ply")) {
      // Labels on the vertex element: the same file read as points carries them.
      ASSIGN_OR_RETURN(geometry::PointCloud vertices, geometry::ReadPointCloud(path));
      if (vertices.has_labels()) {
        RETURN_IF_ERROR(CheckLabels(path, "vertex", vertices.labels, vertices.part_names));
        file.mesh.face_labels = FaceLabelsByVote(file.mesh, vertices.labels);
        file.mesh.part_names = std::move(vertices.part_names);
      }
    }
    return file;
  }
  absl::StatusOr<geometry::PointCloud> cloud = geometry::ReadPointCloud(path);
  if (!cloud.ok()) {
    // The mesh reader's complaint when the file has faces it refused.
    const absl::Status& why = mesh.ok() ? cloud.status() : mesh.status();
    return absl::InvalidArgumentError(absl::StrCat("cannot read ", path, ": ", why.message()));
  }
  file.cloud = *std::move(cloud);
  RETURN_IF_ERROR(CheckLabels(path, "point", file.cloud.labels, file.cloud.part_names));
  return file;
}

void ObjectFileToProto(const ObjectFile& file, uint64_t sample_seed, v1::ObjectModel* object) {
  const geometry::PointCloud* labelled = nullptr;
  geometry::PointCloud sampled;
  if (file.is_mesh()) {
    convert::MeshToProto(file.mesh, object->mutable_mesh());
    if (file.mesh.has_labels()) {
      sampled = geometry::SampleSurface(file.mesh, v1::kMeshSamplePoints, sample_seed);
      convert::CloudToProto(sampled, object->mutable_points());
      labelled = &sampled;
    }
  } else {
    convert::CloudToProto(file.cloud, object->mutable_points());
    if (file.cloud.has_labels()) labelled = &file.cloud;
  }
  if (labelled == nullptr) return;
  object->mutable_point_labels()->Assign(labelled->labels.begin(), labelled->labels.end());
  for (const std::string& name : labelled->part_names) object->add_part_names(name);
}

}  // namespace negrasp::cli
