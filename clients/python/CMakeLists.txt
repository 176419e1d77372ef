# negrasp_client: the Python client package. The generated stubs come from proto/
# (negrasp_python_stubs, into build/python: negrasp/v1, google/rpc, negrasp_client/health_pb2.py);
# this folder's sources are copied beside them so PYTHONPATH=build/python holds the whole package.
if(TARGET negrasp_python_stubs)
  set(_py_pkg ${PROJECT_BINARY_DIR}/python/negrasp_client)
  set(_py_sources __init__.py client.py mesh_io.py)
  set(_py_outputs)
  foreach(f ${_py_sources})
    add_custom_command(
      OUTPUT ${_py_pkg}/${f}
      COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/negrasp_client/${f}
              ${_py_pkg}/${f}
      DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/negrasp_client/${f}
      COMMENT "python client ${f}")
    list(APPEND _py_outputs ${_py_pkg}/${f})
  endforeach()
  add_custom_target(negrasp_python_client ALL DEPENDS ${_py_outputs})
  add_dependencies(negrasp_python_client negrasp_python_stubs)

  set(_py_test ${CMAKE_CURRENT_SOURCE_DIR}/client_test.py)
  set(_py_args --bin ${PROJECT_BINARY_DIR}/bin --python_dir ${PROJECT_BINARY_DIR}/python)
  # No server: stubs import, requests build and serialize, health wire format, mesh labels.
  add_test(NAME python_client_unit_test COMMAND /usr/bin/python3 ${_py_test} ${_py_args}
           RequestTest MeshLabelsTest SceneTest)
  set_tests_properties(python_client_unit_test PROPERTIES LABELS unit TIMEOUT 60)
  # The real gateway on loopback (plaintext, TLS, tokens), and the full pipeline when built.
  add_test(NAME python_client_integration_test COMMAND /usr/bin/python3 ${_py_test} ${_py_args}
           GatewayTest SecureGatewayTest EndToEndTest)
  set_tests_properties(python_client_integration_test PROPERTIES LABELS integration TIMEOUT 600)
  if(TARGET negrasp-gateway)
    set_tests_properties(python_client_integration_test PROPERTIES
      REQUIRED_FILES ${PROJECT_BINARY_DIR}/bin/negrasp-gateway)
  endif()
  # `pip install` of this folder into a fresh venv (offline: Debian's packages through
  # --system-site-packages), then read_mesh and health() from the installed package (~11 s).
  add_test(NAME python_package_test
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/package_test.py
                   --bin ${PROJECT_BINARY_DIR}/bin --venv ${PROJECT_BINARY_DIR}/python-venv)
  set_tests_properties(python_package_test PROPERTIES LABELS unit TIMEOUT 300
    REQUIRED_FILES ${PROJECT_BINARY_DIR}/bin/negrasp-gateway)
else()
  message(STATUS "negrasp_client: python3-grpc-tools missing, no Python stubs and no tests")
endif()
