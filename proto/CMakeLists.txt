# Generates C++ (and, when the plugin exists, Python) code for the contracts, laid out as buf
# lays them out: proto/<package path>/<file>.proto, imported by that full path, so the generated
# headers are "negrasp/v1/gateway.pb.h" and the Python modules negrasp.v1.gateway_pb2, with no
# renaming. Libraries: negrasp_proto (negrasp.v1, grpc.health.v1), negrasp_google_rpc_proto
# (google.rpc.Status and BadRequest, the error details of common/rpc/status_convert.h).
set(NEGRASP_PROTOS common parser grounding sampler physics gateway)
set(NEGRASP_GOOGLE_RPC_PROTOS status error_details)
set(_gen ${CMAKE_CURRENT_BINARY_DIR})
set(_srcs)

function(_negrasp_protoc rel_path)
  get_filename_component(_dir ${rel_path} DIRECTORY)
  get_filename_component(_name ${rel_path} NAME_WE)
  set(_base ${_gen}/${_dir}/${_name})
  set(_outs ${_base}.pb.cc ${_base}.pb.h ${_base}.grpc.pb.cc ${_base}.grpc.pb.h)
  add_custom_command(
    OUTPUT ${_outs}
    COMMAND protobuf::protoc
      --proto_path=${CMAKE_CURRENT_SOURCE_DIR}
      --cpp_out=${_gen}
      --grpc_out=${_gen}
      --plugin=protoc-gen-grpc=${GRPC_CPP_PLUGIN}
      ${CMAKE_CURRENT_SOURCE_DIR}/${rel_path}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${rel_path}
    COMMENT "protoc ${rel_path}")
  set(_srcs ${_srcs} ${_base}.pb.cc ${_base}.grpc.pb.cc PARENT_SCOPE)
endfunction()

foreach(p ${NEGRASP_GOOGLE_RPC_PROTOS})
  _negrasp_protoc(google/rpc/${p}.proto)
endforeach()
add_library(negrasp_google_rpc_proto STATIC ${_srcs})
target_include_directories(negrasp_google_rpc_proto PUBLIC ${_gen})
target_link_libraries(negrasp_google_rpc_proto PUBLIC protobuf::libprotobuf gRPC::grpc++)

set(_srcs)
foreach(p ${NEGRASP_PROTOS})
  _negrasp_protoc(negrasp/v1/${p}.proto)
endforeach()
_negrasp_protoc(grpc/health/v1/health.proto)
add_library(negrasp_proto STATIC ${_srcs})
# Generated code includes "negrasp/v1/common.pb.h" etc., relative to the proto root.
target_include_directories(negrasp_proto PUBLIC ${_gen})
target_link_libraries(negrasp_proto PUBLIC protobuf::libprotobuf gRPC::grpc++)

# Client stubs of server reflection, for tests and tools only. Kept out of negrasp_proto: the
# reflection plugin (gRPC::grpc++_reflection, linked by every server) registers the same proto
# symbols, and two registrations in one process abort at start-up.
set(_srcs)
_negrasp_protoc(grpc/reflection/v1alpha/reflection.proto)
add_library(negrasp_reflection_client_proto STATIC ${_srcs})
target_include_directories(negrasp_reflection_client_proto PUBLIC ${_gen})
target_link_libraries(negrasp_reflection_client_proto PUBLIC negrasp_proto)

# Python stubs for clients/python (python3-grpc-tools, docs/reference.md, Toolchain), into
# build/python: negrasp/v1/*_pb2*.py and google/rpc/*_pb2.py as protoc lays them out from this
# folder (namespace packages, so they import each other by their full names), and health_pb2
# inside negrasp_client: generated from its own folder, as a top-level grpc/ would shadow grpcio.
find_program(NEGRASP_PY3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NEGRASP_PY3)
  execute_process(COMMAND ${NEGRASP_PY3} -c "import grpc_tools.protoc"
                  RESULT_VARIABLE _has_grpc_tools OUTPUT_QUIET ERROR_QUIET)
  if(_has_grpc_tools EQUAL 0)
    set(_py_root ${PROJECT_BINARY_DIR}/python)
    file(MAKE_DIRECTORY ${_py_root}/negrasp_client)
    set(_py_files ${_py_root}/negrasp_client/health_pb2.py)
    set(_proto_files)
    foreach(p ${NEGRASP_PROTOS})
      list(APPEND _py_files ${_py_root}/negrasp/v1/${p}_pb2.py
                            ${_py_root}/negrasp/v1/${p}_pb2_grpc.py)
      list(APPEND _proto_files ${CMAKE_CURRENT_SOURCE_DIR}/negrasp/v1/${p}.proto)
    endforeach()
    set(_rpc_files)
    foreach(p ${NEGRASP_GOOGLE_RPC_PROTOS})
      list(APPEND _py_files ${_py_root}/google/rpc/${p}_pb2.py)
      list(APPEND _rpc_files ${CMAKE_CURRENT_SOURCE_DIR}/google/rpc/${p}.proto)
    endforeach()
    set(_health ${CMAKE_CURRENT_SOURCE_DIR}/grpc/health/v1/health.proto)
    add_custom_command(
      OUTPUT ${_py_files}
      COMMAND ${NEGRASP_PY3} -m grpc_tools.protoc --proto_path=${CMAKE_CURRENT_SOURCE_DIR}
              --python_out=${_py_root} --grpc_python_out=${_py_root} ${_proto_files}
      COMMAND ${NEGRASP_PY3} -m grpc_tools.protoc --proto_path=${CMAKE_CURRENT_SOURCE_DIR}
              --python_out=${_py_root} ${_rpc_files}
      COMMAND ${NEGRASP_PY3} -m grpc_tools.protoc
              --proto_path=${CMAKE_CURRENT_SOURCE_DIR}/grpc/health/v1
              --python_out=${_py_root}/negrasp_client ${_health}
      DEPENDS ${_proto_files} ${_rpc_files} ${_health}
      COMMENT "python stubs")
    add_custom_target(negrasp_python_stubs ALL DEPENDS ${_py_files})
  endif()
endif()
