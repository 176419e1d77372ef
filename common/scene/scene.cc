#include "common/scene/scene.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "absl/strings/ascii.h"
#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "common/geometry/mesh_io.h"
#include "common/status/status_macros.h"

namespace negrasp::scene {
namespace {

constexpr char kRootName[] = "negrasp object frame, z up";

absl::Status CheckScene(const Scene& scene) {
  if (scene.meshes.empty()) return absl::InvalidArgumentError("scene: no meshes");
  for (const SceneMesh& m : scene.meshes) {
    if (m.mesh.triangles.empty()) {
      return absl::InvalidArgumentError(absl::StrCat("scene mesh '", m.name, "': no triangles"));
    }
    if (absl::Status s = geometry::ValidateMesh(m.mesh); !s.ok()) {
      return absl::InvalidArgumentError(absl::StrCat("scene mesh '", m.name, "': ", s.message()));
    }
    for (float c : m.colour) {
      if (!(c >= 0.f && c <= 1.f)) {
        return absl::InvalidArgumentError(
            absl::StrCat("scene mesh '", m.name, "': colour component ", c, " outside [0, 1]"));
      }
    }
  }
  return absl::OkStatus();
}

// Appends `bytes` to the buffer at a 4-byte boundary (glTF accessor alignment) and returns the
// new buffer view's index.
int AddView(tinygltf::Model* model, const void* bytes, size_t size, int target) {
  std::vector<unsigned char>& data = model->buffers[0].data;
  data.resize((data.size() + 3) / 4 * 4, 0);
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = data.size();
  view.byteLength = size;
  view.target = target;
  const auto* p = static_cast<const unsigned char*>(bytes);
  data.insert(data.end(), p, p + size);
  model->bufferViews.push_back(view);
  return static_cast<int>(model->bufferViews.size()) - 1;
}

void AddMesh(const SceneMesh& m, tinygltf::Model* model) {
  std::vector<float> xyz;
  xyz.reserve(3 * m.mesh.vertices.size());
  std::vector<double> lo(3, INFINITY), hi(3, -INFINITY);
  for (const Eigen::Vector3f& v : m.mesh.vertices) {
    for (int k = 0; k < 3; ++k) {
      xyz.push_back(v[k]);
      lo[k] = std::min<double>(lo[k], v[k]);
      hi[k] = std::max<double>(hi[k], v[k]);
    }
  }
  std::vector<uint32_t> indices;
  indices.reserve(3 * m.mesh.triangles.size());
  for (const Eigen::Vector3i& t : m.mesh.triangles) {
    for (int k = 0; k < 3; ++k) indices.push_back(static_cast<uint32_t>(t[k]));
  }
  tinygltf::Accessor positions;
  positions.bufferView =
      AddView(model, xyz.data(), xyz.size() * sizeof(float), TINYGLTF_TARGET_ARRAY_BUFFER);
  positions.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
  positions.type = TINYGLTF_TYPE_VEC3;
  positions.count = m.mesh.vertices.size();
  positions.minValues = lo;  // required for POSITION by the spec
  positions.maxValues = hi;
  model->accessors.push_back(positions);
  tinygltf::Accessor faces;
  faces.bufferView = AddView(model, indices.data(), indices.size() * sizeof(uint32_t),
                             TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
  faces.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
  faces.type = TINYGLTF_TYPE_SCALAR;
  faces.count = indices.size();
  model->accessors.push_back(faces);

  tinygltf::Material material;
  material.name = m.name;
  material.pbrMetallicRoughness.baseColorFactor.assign(m.colour.begin(), m.colour.end());
  material.pbrMetallicRoughness.metallicFactor = 0.0;
  material.pbrMetallicRoughness.roughnessFactor = 0.8;
  material.alphaMode = m.colour[3] < 1.f ? "BLEND" : "OPAQUE";
  material.doubleSided = true;  // hand capsules and open part shells seen from inside too
  model->materials.push_back(material);

  tinygltf::Primitive primitive;
  primitive.attributes["POSITION"] = static_cast<int>(model->accessors.size()) - 2;
  primitive.indices = static_cast<int>(model->accessors.size()) - 1;
  primitive.material = static_cast<int>(model->materials.size()) - 1;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  tinygltf::Mesh mesh;
  mesh.name = m.name;
  mesh.primitives.push_back(primitive);
  model->meshes.push_back(mesh);
  tinygltf::Node node;
  node.name = m.name;
  node.mesh = static_cast<int>(model->meshes.size()) - 1;
  model->nodes.push_back(node);
}

// Reads accessor `index` as `count * width` values of type T (tightly packed or strided).
template <typename T>
absl::StatusOr<std::vector<T>> ReadAccessor(const tinygltf::Model& model, int index,
                                            int component_type, int type, int width) {
  if (index < 0 || index >= static_cast<int>(model.accessors.size())) {
    return absl::InvalidArgumentError(absl::StrCat("glb: accessor ", index, " missing"));
  }
  const tinygltf::Accessor& a = model.accessors[index];
  if (a.componentType != component_type || a.type != type || a.bufferView < 0) {
    return absl::InvalidArgumentError(absl::StrCat("glb: accessor ", index, " has component ",
                                                   a.componentType, " type ", a.type));
  }
  const tinygltf::BufferView& view = model.bufferViews[a.bufferView];
  const std::vector<unsigned char>& data = model.buffers[view.buffer].data;
  const size_t stride = view.byteStride > 0 ? view.byteStride : width * sizeof(T);
  const size_t start = view.byteOffset + a.byteOffset;
  if (a.count > 0 && start + (a.count - 1) * stride + width * sizeof(T) > data.size()) {
    return absl::InvalidArgumentError(
        absl::StrCat("glb: accessor ", index, " runs past its buffer"));
  }
  std::vector<T> out(a.count * width);
  for (size_t i = 0; i < a.count; ++i) {
    std::memcpy(&out[i * width], &data[start + i * stride], width * sizeof(T));
  }
  return out;
}

absl::StatusOr<std::vector<int>> ReadIndices(const tinygltf::Model& model, int index) {
  if (index >= 0 && index < static_cast<int>(model.accessors.size()) &&
      model.accessors[index].componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) {
    ASSIGN_OR_RETURN(std::vector<uint16_t> v,
                     ReadAccessor<uint16_t>(model, index, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                                            TINYGLTF_TYPE_SCALAR, 1));
    return std::vector<int>(v.begin(), v.end());
  }
  ASSIGN_OR_RETURN(std::vector<uint32_t> v,
                   ReadAccessor<uint32_t>(model, index, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT,
                                          TINYGLTF_TYPE_SCALAR, 1));
  return std::vector<int>(v.begin(), v.end());
}

}  // namespace

absl::StatusOr<std::string> EncodeGlb(const Scene& scene) {
  RETURN_IF_ERROR(CheckScene(scene));
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "negrasp common/scene";
  model.buffers.emplace_back();
  for (const SceneMesh& m : scene.meshes) AddMesh(m, &model);
  tinygltf::Node root;
  root.name = kRootName;
  root.rotation.assign(kZUpToYUp.begin(), kZUpToYUp.end());
  for (int i = 0; i < static_cast<int>(model.nodes.size()); ++i) root.children.push_back(i);
  model.nodes.push_back(root);
  tinygltf::Scene gltf_scene;
  gltf_scene.nodes.push_back(static_cast<int>(model.nodes.size()) - 1);
  model.scenes.push_back(gltf_scene);
  model.defaultScene = 0;
  std::ostringstream glb;
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToStream(&model, glb, /*prettyPrint=*/false, /*writeBinary=*/true)) {
    return absl::InternalError("tinygltf could not encode the scene");
  }
  return glb.str();
}

absl::Status WriteGlb(const Scene& scene, const std::string& path) {
  // To memory first: tinygltf 2.7's file writer reports success when the file cannot be opened.
  ASSIGN_OR_RETURN(const std::string bytes, EncodeGlb(scene));
  std::ofstream out(path, std::ios::binary);
  if (!out) return absl::NotFoundError(absl::StrCat("cannot open '", path, "' for writing"));
  if (!out.write(bytes.data(), static_cast<std::streamsize>(bytes.size())).flush()) {
    return absl::DataLossError(absl::StrCat("short write to '", path, "'"));
  }
  return absl::OkStatus();
}

absl::Status WritePly(const Scene& scene, const std::string& path) {
  RETURN_IF_ERROR(CheckScene(scene));
  geometry::ColoredMesh out;
  for (const SceneMesh& m : scene.meshes) {
    const int base = static_cast<int>(out.mesh.vertices.size());
    const Eigen::Matrix<uint8_t, 3, 1> rgb(static_cast<uint8_t>(std::lround(255 * m.colour[0])),
                                           static_cast<uint8_t>(std::lround(255 * m.colour[1])),
                                           static_cast<uint8_t>(std::lround(255 * m.colour[2])));
    out.mesh.vertices.insert(out.mesh.vertices.end(), m.mesh.vertices.begin(),
                             m.mesh.vertices.end());
    out.colors.insert(out.colors.end(), m.mesh.vertices.size(), rgb);
    for (const Eigen::Vector3i& t : m.mesh.triangles) {
      out.mesh.triangles.push_back(t + Eigen::Vector3i::Constant(base));
    }
  }
  return geometry::WriteColoredMeshPly(path, out);
}

absl::Status WriteSceneFile(const Scene& scene, const std::string& path) {
  const std::string lower = absl::AsciiStrToLower(path);
  if (absl::EndsWith(lower, ".glb")) return WriteGlb(scene, path);
  if (absl::EndsWith(lower, ".ply")) return WritePly(scene, path);
  return absl::InvalidArgumentError(
      absl::StrCat("scene file '", path, "': the name must end in .glb or .ply"));
}

absl::StatusOr<GlbContents> ReadGlb(const std::string& path) {
  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  std::string error, warning;
  if (!loader.LoadBinaryFromFile(&model, &error, &warning, path)) {
    return absl::InvalidArgumentError(absl::StrCat("glb '", path, "': ", error));
  }
  if (model.scenes.size() != 1 || model.scenes[0].nodes.size() != 1) {
    return absl::InvalidArgumentError(absl::StrCat("glb '", path, "': expected one root node"));
  }
  GlbContents out;
  const tinygltf::Node& root = model.nodes[model.scenes[0].nodes[0]];
  if (root.rotation.size() == 4)
    std::copy(root.rotation.begin(), root.rotation.end(), out.root_rotation.begin());
  for (int child : root.children) {
    const tinygltf::Node& node = model.nodes[child];
    if (node.mesh < 0) continue;
    SceneMesh m;
    m.name = node.name;
    std::array<float, 3> lo{}, hi{};
    for (const tinygltf::Primitive& p : model.meshes[node.mesh].primitives) {
      if (p.mode != TINYGLTF_MODE_TRIANGLES || !p.attributes.count("POSITION")) {
        return absl::InvalidArgumentError(
            absl::StrCat("glb: mesh '", m.name, "' has a non-triangle primitive"));
      }
      const int position_index = p.attributes.at("POSITION");
      ASSIGN_OR_RETURN(std::vector<float> xyz,
                       ReadAccessor<float>(model, position_index, TINYGLTF_COMPONENT_TYPE_FLOAT,
                                           TINYGLTF_TYPE_VEC3, 3));
      ASSIGN_OR_RETURN(std::vector<int> indices, ReadIndices(model, p.indices));
      const tinygltf::Accessor& a = model.accessors[position_index];
      for (int k = 0; k < 3 && a.minValues.size() == 3 && a.maxValues.size() == 3; ++k) {
        lo[k] = static_cast<float>(a.minValues[k]);
        hi[k] = static_cast<float>(a.maxValues[k]);
      }
      const int base = static_cast<int>(m.mesh.vertices.size());
      for (size_t i = 0; i + 2 < xyz.size(); i += 3) {
        m.mesh.vertices.emplace_back(xyz[i], xyz[i + 1], xyz[i + 2]);
      }
      for (size_t i = 0; i + 2 < indices.size(); i += 3) {
        m.mesh.triangles.emplace_back(base + indices[i], base + indices[i + 1],
                                      base + indices[i + 2]);
      }
      if (p.material >= 0) {
        const std::vector<double>& c =
            model.materials[p.material].pbrMetallicRoughness.baseColorFactor;
        for (int k = 0; k < 4 && c.size() == 4; ++k) m.colour[k] = static_cast<float>(c[k]);
      }
    }
    out.position_min.push_back(lo);
    out.position_max.push_back(hi);
    out.scene.meshes.push_back(std::move(m));
  }
  return out;
}

}  // namespace negrasp::scene
