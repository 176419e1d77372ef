# Finds every system dependency once. Names follow docs/reference.md, Toolchain.
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(Protobuf REQUIRED)
find_package(gRPC CONFIG REQUIRED)
find_package(absl CONFIG REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Torch REQUIRED)
find_package(fcl CONFIG REQUIRED)
find_package(prometheus-cpp CONFIG REQUIRED)
find_package(CURL REQUIRED)
find_package(ZLIB REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
# The services' HTTP port (common/rpc/metrics_http.h); Debian's build is a shared library.
pkg_check_modules(CPPHTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

find_program(GRPC_CPP_PLUGIN grpc_cpp_plugin REQUIRED)
find_program(GRPC_PYTHON_PLUGIN grpc_python_plugin)

# Torch's exported flags carry -D_GLIBCXX_USE_CXX11_ABI=1 and warnings we do not own.
set(NEGRASP_TORCH_LIBS ${TORCH_LIBRARIES})
