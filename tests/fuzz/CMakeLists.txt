# Fuzz targets for hostile input: the mesh and point-cloud readers, the gateway's request
# validation and the instruction parser.
#  - Normal (GCC) build: each target links fuzz_driver.cc and runs as a CTest over its seed
#    corpus plus deterministic mutations (seconds).
#  - scripts/fuzz.sh: clang with -DNEGRASP_FUZZ=ON links libFuzzer (-fsanitize=fuzzer,address)
#    and fuzzes for a bounded time.
# NEGRASP_FUZZ is declared in the top-level CMakeLists.txt (it instruments every library).

function(negrasp_fuzz_target name corpus)
  cmake_parse_arguments(A "" "" "DEPS" ${ARGN})
  if(NEGRASP_FUZZ)
    add_executable(${name} ${name}.cc)
    target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer,address)
  else()
    add_executable(${name} ${name}.cc fuzz_driver.cc)
    add_test(NAME ${name} COMMAND ${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${corpus}
             --mutations=3000)
    set_tests_properties(${name} PROPERTIES TIMEOUT 120 LABELS unit)
  endif()
  target_compile_options(${name} PRIVATE ${NEGRASP_WARNINGS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
  target_link_libraries(${name} PRIVATE ${A_DEPS})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
endfunction()

negrasp_fuzz_target(fuzz_mesh_reader mesh DEPS negrasp_geometry)
negrasp_fuzz_target(fuzz_request_validation request DEPS negrasp_gateway_lib negrasp_convert)
negrasp_fuzz_target(fuzz_instruction_parser instruction DEPS negrasp_parser)
