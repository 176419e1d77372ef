negrasp_library(NAME negrasp_geometry
  SOURCES point_kdtree.cc triangle_mesh.cc primitives.cc mesh_io.cc mesh_io_ply_read.cc
          mesh_io_ply_write.cc mesh_io_obj.cc internal/mesh_io_common.cc
  DEPS Eigen3::Eigen negrasp_status absl::status absl::statusor absl::strings absl::span
       absl::flat_hash_map)

# FCL-backed queries live in their own library so that users of plain geometry do not link FCL.
negrasp_library(NAME negrasp_mesh_collision
  SOURCES mesh_collision.cc
  DEPS negrasp_geometry fcl)

negrasp_test(NAME geometry_test
  SOURCES triangle_mesh_test.cc primitives_test.cc mesh_io_test.cc point_kdtree_test.cc
  DEPS negrasp_geometry)

negrasp_test(NAME mesh_collision_test
  SOURCES mesh_collision_test.cc
  DEPS negrasp_mesh_collision)
