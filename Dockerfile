# syntax=docker/dockerfile:1
# negrasp: one image for all five services (and negrasp-cli); the container's command picks the
# binary, e.g. `docker run negrasp negrasp-sampler --listen=0.0.0.0:7301 ...`.
#
# Stage 1 builds from Debian bookworm packages with the project's own installer; stage 2 carries
# only the runtime shared libraries, the binaries and models/, and runs as an unprivileged user.
# deploy/compose.yaml and deploy/k8s/ run this image; tests/deploy/deploy_config_test.py checks
# that every binary they run is built and copied here.

FROM debian:bookworm AS build
ARG NEGRASP_JOBS=2
ENV DEBIAN_FRONTEND=noninteractive
WORKDIR /src
# Dependencies first so this layer is cached across source edits.
COPY scripts/install-deps.sh scripts/install-deps.sh
RUN bash scripts/install-deps.sh && rm -rf /var/lib/apt/lists/*
COPY . .
# Only the shipped binaries: tests and benchmarks are CI's job, not the image's. The ccache
# directory is a BuildKit cache mount, so a rebuild after a source edit recompiles little.
ENV CCACHE_DIR=/ccache
RUN --mount=type=cache,target=/ccache \
    cmake -S . -B /build -G Ninja -DCMAKE_BUILD_TYPE=Release -DNEGRASP_STRICT=ON \
        -DNEGRASP_WERROR=OFF \
 && ninja -C /build -j "${NEGRASP_JOBS}" \
        negrasp-gateway negrasp-parser negrasp-grounding negrasp-sampler negrasp-physics \
        negrasp-cli negrasp-eval \
 && strip --strip-unneeded /build/bin/negrasp-*

FROM debian:bookworm-slim AS runtime
# OCI annotations (https://github.com/opencontainers/image-spec/blob/main/annotations.md):
# `docker build --build-arg NEGRASP_VERSION=1.2.0 --build-arg NEGRASP_REVISION=$(git rev-parse HEAD)`.
ARG NEGRASP_VERSION=dev
ARG NEGRASP_REVISION=unknown
LABEL org.opencontainers.image.title="negrasp" \
      org.opencontainers.image.description="ShadowHand grasps that obey negated instructions, over gRPC: gateway, parser, grounding, sampler and physics in one image" \
      org.opencontainers.image.version="${NEGRASP_VERSION}" \
      org.opencontainers.image.revision="${NEGRASP_REVISION}" \
      org.opencontainers.image.base.name="docker.io/library/debian:bookworm-slim" \
      org.opencontainers.image.documentation="deploy/README.md"
ENV DEBIAN_FRONTEND=noninteractive
# Runtime shared libraries only (the -dev packages of scripts/install-deps.sh without headers,
# compilers or Python), each linked by a shipped binary; apt adds their own dependencies
# (libccd2 for FCL, libgomp1 for libtorch and OpenBLAS). tests/deploy checks both directions. libopenblas0-openmp, not -pthread: its threads obey
# torch::set_num_threads (docs/reference.md, Toolchain), and it provides libblas.so.3/liblapack.so.3
# so libtorch does not fall back to the 20x slower reference BLAS.
RUN apt-get update \
 && apt-get install -y --no-install-recommends \
        ca-certificates \
        libabsl20220623 \
        libprotobuf32 \
        libgrpc29 \
        libgrpc++1.51 \
        libprometheus-cpp-core1.0 \
        libcpp-httplib0.11 \
        libcurl4 \
        libstemmer0d \
        libtinygltf2d \
        libtorch1.13 \
        libopenblas0-openmp \
        libode8 \
        libfcl0.7 \
 && rm -rf /var/lib/apt/lists/*

# A fixed numeric uid so Kubernetes' runAsNonRoot can verify it without /etc/passwd lookups.
RUN groupadd --system --gid 10001 negrasp \
 && useradd --system --uid 10001 --gid 10001 --home-dir /nonexistent --no-create-home \
        --shell /usr/sbin/nologin negrasp

COPY --from=build /build/bin/negrasp-gateway /usr/local/bin/negrasp-gateway
COPY --from=build /build/bin/negrasp-parser /usr/local/bin/negrasp-parser
COPY --from=build /build/bin/negrasp-grounding /usr/local/bin/negrasp-grounding
COPY --from=build /build/bin/negrasp-sampler /usr/local/bin/negrasp-sampler
COPY --from=build /build/bin/negrasp-physics /usr/local/bin/negrasp-physics
COPY --from=build /build/bin/negrasp-cli /usr/local/bin/negrasp-cli
COPY --from=build /build/bin/negrasp-eval /usr/local/bin/negrasp-eval
COPY deploy/docker/healthcheck.sh /usr/local/bin/negrasp-healthcheck
# The shipped checkpoint (models/small) and its config; owned by root, read-only for the user.
COPY models/ /opt/negrasp/models/

WORKDIR /opt/negrasp
USER 10001:10001
EXPOSE 7000 9000
# Asks grpc.health.v1 on the port the container's service listens on: its --listen (command line
# or --flagfile), or $NEGRASP_GRPC_PORT when set (deploy/docker/healthcheck.sh).
HEALTHCHECK --interval=10s --timeout=5s --start-period=60s --retries=3 \
    CMD ["negrasp-healthcheck"]
# No ENTRYPOINT: the command names the binary, so one image runs every service. The default is
# the gateway with its workers at the names compose and deploy/README.md's `docker run` examples
# give them (parser, grounding, sampler, physics on one network); alone it has no workers.
CMD ["negrasp-gateway", "--listen=0.0.0.0:7000", "--metrics_listen=0.0.0.0:9000", \
     "--parser=dns:///parser:7101", "--grounding=dns:///grounding:7201", \
     "--sampler=dns:///sampler:7301", "--physics=dns:///physics:7401"]
