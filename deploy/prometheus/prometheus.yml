# Prometheus for deploy/compose.yaml: scrapes every negrasp service's metrics port
# (gRPC port + 2000, deploy/local.conf). DNS service discovery finds every replica of a scaled
# service (`docker compose up --scale sampler=3`), since Docker's DNS answers each container.
# Every negrasp series already carries a `service` label; `instance` tells replicas apart.
global:
  scrape_interval: 15s
  evaluation_interval: 15s

scrape_configs:
  - job_name: negrasp-gateway
    metrics_path: /metrics
    dns_sd_configs:
      - names: [gateway]
        type: A
        port: 9000
  - job_name: negrasp-parser
    metrics_path: /metrics
    dns_sd_configs:
      - names: [parser]
        type: A
        port: 9101
  - job_name: negrasp-grounding
    metrics_path: /metrics
    dns_sd_configs:
      - names: [grounding]
        type: A
        port: 9201
  - job_name: negrasp-sampler
    metrics_path: /metrics
    dns_sd_configs:
      - names: [sampler]
        type: A
        port: 9301
  - job_name: negrasp-physics
    metrics_path: /metrics
    dns_sd_configs:
      - names: [physics]
        type: A
        port: 9401
  - job_name: prometheus
    static_configs:
      - targets: ["localhost:9090"]
