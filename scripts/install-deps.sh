#!/usr/bin/env bash
# Installs every Debian bookworm package negrasp needs to build, test and run.
# Idempotent: packages already present are skipped by apt-get.
set -euo pipefail

PACKAGES=(
  build-essential cmake ninja-build pkg-config git ca-certificates
  libgrpc++-dev protobuf-compiler-grpc libprotobuf-dev protobuf-compiler
  libabsl-dev libeigen3-dev
  libtorch-dev libopenblas0-openmp
  libfcl-dev libccd-dev libode-dev
  prometheus-cpp-dev  # pulls civetweb, which no negrasp target uses (common/rpc/metrics_http.h)
  libcpp-httplib-dev  # the services' HTTP port (common/rpc/metrics_http.h)
  libcurl4-openssl-dev nlohmann-json3-dev libnanoflann-dev libstemmer-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  python3-grpcio python3-protobuf python3-grpc-tools python3-yaml
  python3-matplotlib libstb-dev libtinygltf-dev
  zlib1g-dev openssl curl ccache
  clang-format  # scripts/check-format.sh
  clang-tidy  # scripts/tidy.sh
  chromium  # headless, for the viewer's test (tests/integration/viewer_test.cc)
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${#missing[@]} packages: ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
