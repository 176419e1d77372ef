# Generates C++ (and, when the plugin exists, Python) code for the negrasp.v1 contracts at build
# time. Library: negrasp_proto.
set(NEGRASP_PROTOS common parser grounding sampler physics gateway)
set(_gen ${CMAKE_CURRENT_BINARY_DIR})
set(_srcs)
set(_py_out ${PROJECT_BINARY_DIR}/python/negrasp_client/v1)
file(MAKE_DIRECTORY ${_py_out})

function(_negrasp_protoc rel_path)
  get_filename_component(_dir ${rel_path} DIRECTORY)
  get_filename_component(_name ${rel_path} NAME_WE)
  if(_dir)
    set(_base ${_gen}/${_dir}/${_name})
  else()
    set(_base ${_gen}/${_name})
  endif()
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

foreach(p ${NEGRASP_PROTOS})
  _negrasp_protoc(${p}.proto)
endforeach()
_negrasp_protoc(grpc/health/v1/health.proto)

add_library(negrasp_proto STATIC ${_srcs})
# Generated code includes "common.pb.h" etc. relative to the proto root.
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

# Python stubs for clients/python (python3-grpc-tools, docs/reference.md, Toolchain).
find_program(NEGRASP_PY3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NEGRASP_PY3)
  execute_process(COMMAND ${NEGRASP_PY3} -c "import grpc_tools.protoc"
                  RESULT_VARIABLE _has_grpc_tools OUTPUT_QUIET ERROR_QUIET)
  if(_has_grpc_tools EQUAL 0)
    set(_py_files)
    foreach(p ${NEGRASP_PROTOS} health)
      list(APPEND _py_files ${_py_out}/${p}_pb2.py ${_py_out}/${p}_pb2_grpc.py)
    endforeach()
    set(_proto_files)
    foreach(p ${NEGRASP_PROTOS})
      list(APPEND _proto_files ${CMAKE_CURRENT_SOURCE_DIR}/${p}.proto)
    endforeach()
    add_custom_command(
      OUTPUT ${_py_files}
      COMMAND ${NEGRASP_PY3} -m grpc_tools.protoc --proto_path=${CMAKE_CURRENT_SOURCE_DIR}
              --python_out=${_py_out} --grpc_python_out=${_py_out} ${_proto_files}
      # grpc.health.v1 from its own folder: health_pb2 inside the package, not a grpc/ that
      # would shadow grpcio (clients/python/setup.py does the same).
      COMMAND ${NEGRASP_PY3} -m grpc_tools.protoc
              --proto_path=${CMAKE_CURRENT_SOURCE_DIR}/grpc/health/v1
              --python_out=${_py_out} --grpc_python_out=${_py_out}
              ${CMAKE_CURRENT_SOURCE_DIR}/grpc/health/v1/health.proto
      COMMAND ${NEGRASP_PY3} ${PROJECT_SOURCE_DIR}/clients/python/fix_imports.py ${_py_out}
      DEPENDS ${_proto_files} ${CMAKE_CURRENT_SOURCE_DIR}/grpc/health/v1/health.proto
              ${PROJECT_SOURCE_DIR}/clients/python/fix_imports.py
      COMMENT "python stubs")
    add_custom_target(negrasp_python_stubs ALL DEPENDS ${_py_files})
  endif()
endif()
