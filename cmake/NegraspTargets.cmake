# Helpers so each folder's CMakeLists.txt stays a few lines.
#
#   negrasp_library(NAME negrasp_geometry SOURCES a.cc b.cc DEPS Eigen3::Eigen)
#   negrasp_executable(NAME negrasp-parser SOURCES main.cc DEPS negrasp_parser)
#   negrasp_test(NAME geometry_test SOURCES geometry_test.cc DEPS negrasp_geometry)
#   negrasp_benchmark(NAME sampler_bench SOURCES sampler_bench.cc DEPS ...)

# A target naming a source that does not exist is a configure error. -DNEGRASP_STRICT=OFF skips
# such a target with a warning instead, for a tree that is mid-edit; nothing ships that way.
option(NEGRASP_STRICT "Fail on targets whose sources are missing" ON)

# Sets ${out} to TRUE when every source in ${ARGN} exists (relative to the current folder).
function(_negrasp_sources_exist out name)
  foreach(src ${ARGN})
    if(NOT IS_ABSOLUTE ${src})
      set(src ${CMAKE_CURRENT_SOURCE_DIR}/${src})
    endif()
    if(NOT EXISTS ${src})
      if(NEGRASP_STRICT)
        message(FATAL_ERROR "${name}: missing source ${src}")
      endif()
      message(WARNING "skipping ${name}: missing source ${src}")
      set(${out} FALSE PARENT_SCOPE)
      return()
    endif()
  endforeach()
  set(${out} TRUE PARENT_SCOPE)
endfunction()

set(NEGRASP_WARNINGS -Wall -Wextra -Wno-unused-parameter)
if(NEGRASP_WERROR)
  list(APPEND NEGRASP_WARNINGS -Werror)
endif()

function(_negrasp_common target)
  target_compile_options(${target} PRIVATE ${NEGRASP_WARNINGS})
  target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
endfunction()

function(negrasp_library)
  cmake_parse_arguments(A "" "NAME" "SOURCES;DEPS" ${ARGN})
  _negrasp_sources_exist(_ok ${A_NAME} ${A_SOURCES})
  if(NOT _ok)
    return()
  endif()
  add_library(${A_NAME} STATIC ${A_SOURCES})
  _negrasp_common(${A_NAME})
  target_link_libraries(${A_NAME} PUBLIC ${A_DEPS})
endfunction()

# The executable ${name} from the list ${sources}, linked to the list ${deps}, written to
# ${PROJECT_BINARY_DIR}/${subdir}. Sets ${out} to FALSE when it was skipped for a missing source.
function(_negrasp_add_executable out name subdir sources deps)
  _negrasp_sources_exist(_ok ${name} ${sources})
  set(${out} ${_ok} PARENT_SCOPE)
  if(NOT _ok)
    return()
  endif()
  add_executable(${name} ${sources})
  _negrasp_common(${name})
  target_link_libraries(${name} PRIVATE ${deps})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${subdir})
endfunction()

function(negrasp_executable)
  cmake_parse_arguments(A "" "NAME" "SOURCES;DEPS" ${ARGN})
  _negrasp_add_executable(_ok ${A_NAME} bin "${A_SOURCES}" "${A_DEPS}")
endfunction()

# LABELS: unit (default) or integration. TIMEOUT in seconds (default 300).
function(negrasp_test)
  cmake_parse_arguments(A "" "NAME;TIMEOUT;LABELS" "SOURCES;DEPS" ${ARGN})
  _negrasp_add_executable(_ok ${A_NAME} tests "${A_SOURCES}"
    "${A_DEPS};GTest::gtest;GTest::gmock;GTest::gtest_main")
  if(NOT _ok)
    return()
  endif()
  if(NOT A_TIMEOUT)
    set(A_TIMEOUT 300)
  endif()
  if(NOT A_LABELS)
    set(A_LABELS unit)
  endif()
  add_test(NAME ${A_NAME} COMMAND ${A_NAME})
  set_tests_properties(${A_NAME} PROPERTIES TIMEOUT ${A_TIMEOUT} LABELS "${A_LABELS}"
    ENVIRONMENT "NEGRASP_BIN_DIR=${PROJECT_BINARY_DIR}/bin;NEGRASP_SOURCE_DIR=${PROJECT_SOURCE_DIR};OMP_NUM_THREADS=1")
endfunction()

function(negrasp_benchmark)
  cmake_parse_arguments(A "" "NAME" "SOURCES;DEPS" ${ARGN})
  _negrasp_add_executable(_ok ${A_NAME} bench "${A_SOURCES}" "${A_DEPS};benchmark::benchmark")
endfunction()
