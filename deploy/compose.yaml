# negrasp on one host: the five services from the one image (Dockerfile), Prometheus scraping
# every metrics port, and Grafana with the negrasp dashboard provisioned.
#
#   docker compose -f deploy/compose.yaml up --build -d --wait
#   docker compose -f deploy/compose.yaml exec gateway negrasp-cli grasp --validate
#   docker compose -f deploy/compose.yaml up -d --wait --scale sampler=2 --scale physics=2
#   Grafana http://127.0.0.1:3000 (dashboard "negrasp"), Prometheus http://127.0.0.1:9090
#
# Ports follow deploy/local.conf: gRPC gateway 7000, parser 7101, grounding 7201, sampler 7301,
# physics 7401; metrics on gRPC port + 2000. Only the gateway, Prometheus and Grafana are
# published on the host (loopback); the workers are reachable on the compose network only.
# The gateway names the workers as dns:/// targets, so scaled replicas are balanced round robin
# (Docker's DNS answers every replica's address).
# tests/deploy/deploy_config_test.py checks every command, flag and port here against the binaries.

name: negrasp

x-negrasp-service: &negrasp-service
  image: negrasp:latest
  build:
    context: ..
    dockerfile: Dockerfile
  user: "10001:10001"
  read_only: true
  # The services write nothing but may need a scratch directory (libtorch, port files).
  tmpfs:
    - /tmp:size=64m,mode=1777
  cap_drop:
    - ALL
  security_opt:
    - no-new-privileges:true
  restart: unless-stopped
  # SIGTERM drains in-flight calls for up to --drain_timeout_ms (10 s) before the kill.
  stop_signal: SIGTERM
  stop_grace_period: 15s

services:
  parser:
    <<: *negrasp-service
    # Rules by default. For an OpenAI-compatible LLM add --llm_base_url=http://HOST:8000/v1,
    # --llm_model=... and --llm_flavor=vllm|llamacpp|ollama, and set NEGRASP_LLM_API_KEY in
    # `environment` (never as a flag).
    command:
      - negrasp-parser
      - --listen=0.0.0.0:7101
      - --metrics_listen=0.0.0.0:9101
    expose:
      - "7101"
      - "9101"
    healthcheck:
      test: ["CMD", "negrasp-cli", "health", "--target=127.0.0.1:7101", "--timeout_s=3"]
      interval: 10s
      timeout: 5s
      retries: 3
      start_period: 30s

  grounding:
    <<: *negrasp-service
    command:
      - negrasp-grounding
      - --listen=0.0.0.0:7201
      - --metrics_listen=0.0.0.0:9201
      - --intra_op_threads=2
    expose:
      - "7201"
      - "9201"
    healthcheck:
      test: ["CMD", "negrasp-cli", "health", "--target=127.0.0.1:7201", "--timeout_s=3"]
      interval: 10s
      timeout: 5s
      retries: 3
      start_period: 60s

  sampler:
    <<: *negrasp-service
    command:
      - negrasp-sampler
      - --listen=0.0.0.0:7301
      - --metrics_listen=0.0.0.0:9301
      # One intra-op thread per request: concurrent requests use the CPUs of the limit below
      # (sampler_bench: 3.2 req/s at concurrency 1, 6.1 at 2 on 2 cores). The checkpoint is the
      # image's /opt/negrasp/models/small.
      - --intra_op_threads=1
    expose:
      - "7301"
      - "9301"
    healthcheck:
      test: ["CMD", "negrasp-cli", "health", "--target=127.0.0.1:7301", "--timeout_s=3"]
      interval: 10s
      timeout: 5s
      retries: 3
      start_period: 120s
    deploy:
      resources:
        limits:
          cpus: "2"
          memory: 4g

  physics:
    <<: *negrasp-service
    command:
      - negrasp-physics
      - --listen=0.0.0.0:7401
      - --metrics_listen=0.0.0.0:9401
      - --threads=2
    expose:
      - "7401"
      - "9401"
    healthcheck:
      test: ["CMD", "negrasp-cli", "health", "--target=127.0.0.1:7401", "--timeout_s=3"]
      interval: 10s
      timeout: 5s
      retries: 3
      start_period: 30s
    deploy:
      resources:
        limits:
          cpus: "2"
          memory: 1g

  gateway:
    <<: *negrasp-service
    command:
      - negrasp-gateway
      - --listen=0.0.0.0:7000
      - --metrics_listen=0.0.0.0:9000
      - --parser=dns:///parser:7101
      - --grounding=dns:///grounding:7201
      - --sampler=dns:///sampler:7301
      - --physics=dns:///physics:7401
    ports:
      - "127.0.0.1:7000:7000"
      - "127.0.0.1:9000:9000"
    healthcheck:
      test: ["CMD", "negrasp-cli", "health", "--target=127.0.0.1:7000", "--timeout_s=3"]
      interval: 10s
      timeout: 5s
      retries: 3
      start_period: 10s
    depends_on:
      parser:
        condition: service_healthy
      grounding:
        condition: service_healthy
      sampler:
        condition: service_healthy
      physics:
        condition: service_healthy

  prometheus:
    image: prom/prometheus:v2.47.2
    user: "65534:65534"
    read_only: true
    cap_drop:
      - ALL
    security_opt:
      - no-new-privileges:true
    command:
      - --config.file=/etc/prometheus/prometheus.yml
      - --storage.tsdb.path=/prometheus
      - --storage.tsdb.retention.time=7d
    volumes:
      - ./prometheus/prometheus.yml:/etc/prometheus/prometheus.yml:ro
      - prometheus-data:/prometheus
    ports:
      - "127.0.0.1:9090:9090"
    restart: unless-stopped

  grafana:
    image: grafana/grafana-oss:10.2.2
    user: "472:0"
    read_only: true
    cap_drop:
      - ALL
    security_opt:
      - no-new-privileges:true
    environment:
      GF_PATHS_PROVISIONING: /etc/grafana/provisioning
      GF_DASHBOARDS_DEFAULT_HOME_DASHBOARD_PATH: /etc/grafana/dashboards/negrasp.json
      GF_USERS_ALLOW_SIGN_UP: "false"
      # The root filesystem is read-only: log to stdout only.
      GF_LOG_MODE: console
    volumes:
      - ./grafana/provisioning:/etc/grafana/provisioning:ro
      - ./grafana/dashboards:/etc/grafana/dashboards:ro
      - grafana-data:/var/lib/grafana
    tmpfs:
      - /tmp:size=16m
    ports:
      - "127.0.0.1:3000:3000"
    depends_on:
      - prometheus
    restart: unless-stopped

volumes:
  prometheus-data:
  grafana-data:
