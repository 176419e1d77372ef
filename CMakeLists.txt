cmake_minimum_required(VERSION 3.22)
project(negrasp VERSION 0.1.0 LANGUAGES CXX C)

# negrasp: dexterous grasps that obey negated instructions. Everything builds from Debian
# bookworm packages (scripts/install-deps.sh). Every library and service lives in its own folder
# with a CMakeLists.txt that this file picks up, so adding a folder never edits this file.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()
# -g makes torch-heavy objects huge and slow to link; keep line tables only.
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O2 -g1 -DNDEBUG")

option(NEGRASP_WERROR "Treat warnings in negrasp's own code as errors" ON)
option(NEGRASP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

if(NEGRASP_SANITIZE)
  # -O1 keeps the suite fast enough for CI and stack traces readable; asserts stay on.
  set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O1 -g1")
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  # GCC's -Wmaybe-uninitialized misfires on libtorch's optional<Tensor> headers under ASan.
  add_compile_options(-Wno-maybe-uninitialized)
  add_link_options(-fsanitize=address,undefined)
endif()

# libFuzzer builds (scripts/fuzz.sh, clang): every library gets coverage instrumentation so the
# fuzzer sees the code under test, not only the harness; tests/fuzz links the fuzzer's main.
option(NEGRASP_FUZZ "Build fuzz targets with libFuzzer (clang)" OFF)
if(NEGRASP_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(NegraspDeps)
include(NegraspTargets)

enable_testing()

add_subdirectory(proto)

# Libraries first (services depend on them), then services, clients and tools.
foreach(group common services clients tools tests)
  file(GLOB _dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/${group}/*)
  list(SORT _dirs)
  foreach(_dir ${_dirs})
    if(IS_DIRECTORY ${_dir} AND EXISTS ${_dir}/CMakeLists.txt)
      add_subdirectory(${_dir})
    endif()
  endforeach()
endforeach()
