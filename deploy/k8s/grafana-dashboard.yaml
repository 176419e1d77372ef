# The Grafana dashboard of deploy/grafana/dashboards/negrasp.json as a ConfigMap, for Grafana's
# dashboard sidecar (label grafana_dashboard: "1", e.g. kube-prometheus-stack). A copy, not a
# reference: kustomize loads no file outside deploy/k8s. tests/deploy/deploy_config_test.py fails
# when the two differ; `deploy_config_test.py --write_dashboard_configmap --root .` rewrites this.
apiVersion: v1
kind: ConfigMap
metadata:
  name: negrasp-grafana-dashboard
  labels:
    grafana_dashboard: "1"
data:
  negrasp.json: |
    {
      "uid": "negrasp",
      "title": "negrasp",
      "tags": [
        "negrasp"
      ],
      "editable": false,
      "schemaVersion": 38,
      "version": 1,
      "refresh": "10s",
      "timezone": "utc",
      "time": {
        "from": "now-1h",
        "to": "now"
      },
      "templating": {
        "list": [
          {
            "name": "service",
            "label": "service",
            "type": "query",
            "datasource": {
              "type": "prometheus",
              "uid": "negrasp-prometheus"
            },
            "query": {
              "query": "label_values(negrasp_build_info, service)",
              "refId": "service"
            },
            "definition": "label_values(negrasp_build_info, service)",
            "includeAll": true,
            "multi": true,
            "allValue": ".*",
            "current": {
              "text": "All",
              "value": "$__all"
            },
            "refresh": 2
          }
        ]
      },
      "annotations": {
        "list": []
      },
      "panels": [
        {
          "id": 1,
          "type": "timeseries",
          "title": "Request rate by service",
          "description": "Calls per second, health checks and reflection excluded",
          "datasource": {
            "type": "prometheus",
            "uid": "negrasp-prometheus"
          },
          "gridPos": {
            "x": 0,
            "y": 0,
            "w": 12,
            "h": 8
          },
          "fieldConfig": {
            "defaults": {
              "unit": "reqps"
            },
            "overrides": []
          },
          "options": {
            "legend": {
              "displayMode": "table",
              "placement": "bottom",
              "calcs": [
                "mean",
                "max"
              ]
            }
          },
          "targets": [
            {
              "refId": "A",
              "datasource": {
                "type": "prometheus",
                "uid": "negrasp-prometheus"
              },
              "expr": "sum by (service) (rate(negrasp_rpc_requests_total{service=~\"$service\",method!~\"/grpc\\\\..*\"}[$__rate_interval]))",
              "legendFormat": "{{service}}"
            }
          ]
        },
        {
          "id": 2,
          "type": "timeseries",
          "title": "Error ratio by service",
          "description": "Share of calls that ended with a non-OK gRPC code",
          "datasource": {
            "type": "prometheus",
            "uid": "negrasp-prometheus"
          },
          "gridPos": {
            "x": 12,
            "y": 0,
            "w": 12,
            "h": 8
          },
          "fieldConfig": {
            "defaults": {
              "unit": "percentunit"
            },
            "overrides": []
          },
          "options": {
            "legend": {
              "displayMode": "table",
              "placement": "bottom",
              "calcs": [
                "mean",
                "max"
              ]
            }
          },
          "targets": [
            {
              "refId": "A",
              "datasource": {
                "type": "prometheus",
                "uid": "negrasp-prometheus"
              },
              "expr": "sum by (service) (rate(negrasp_rpc_requests_total{service=~\"$service\",method!~\"/grpc\\\\..*\",code!=\"OK\"}[$__rate_interval])) / sum by (service) (rate(negrasp_rpc_requests_total{service=~\"$service\",method!~\"/grpc\\\\..*\"}[$__rate_interval]))",
              "legendFormat": "{{service}}"
            }
          ]
        },
        {
          "id": 3,
          "type": "timeseries",
          "title": "Latency quantiles by service",
          "description": "p50 / p90 / p99 of negrasp_rpc_duration_seconds",
          "datasource": {
            "type": "prometheus",
            "uid": "negrasp-prometheus"
          },
          "gridPos": {
            "x": 0,
            "y": 8,
            "w": 12,
            "h": 8
          },
          "fieldConfig": {
            "defaults": {
              "unit": "s"
            },
            "overrides": []
          },
          "options": {
            "legend": {
              "displayMode": "table",
              "placement": "bottom",
              "calcs": [
                "mean",
                "max"
              ]
            }
          },
          "targets": [
            {
              "refId": "A",
              "datasource": {
                "type": "prometheus",
                "uid": "negrasp-prometheus"
              },
              "expr": "histogram_quantile(0.5, sum by (service, le) (rate(negrasp_rpc_duration_seconds_bucket{service=~\"$service\",method!~\"/grpc\\\\..*\"}[$__rate_interval])))",
              "legendFormat": "p50 {{service}}"
            },
            {
              "refId": "B",
              "datasource": {
                "type": "prometheus",
                "uid": "negrasp-prometheus"
              },
              "expr": "histogram_quantile(0.9, sum by (service, le) (rate(negrasp_rpc_duration_seconds_bucket{service=~\"$service\",method!~\"/grpc\\\\..*\"}[$__rate_interval])))",
              "legendFormat": "p90 {{service}}"
            },
            {
              "refId": "C",
              "datasource": {
                "type": "prometheus",
                "uid": "negrasp-prometheus"
              },
              "expr": "histogram_quantile(0.99, sum by (service, le) (rate(negrasp_rpc_duration_seconds_bucket{service=~\"$service\",method!~\"/grpc\\\\..*\"}[$__rate_interval])))",
              "legendFormat": "p99 {{service}}"
            }
          ]
        },
        {
          "id": 4,
          "type": "timeseries",
          "title": "Gateway stage latency (p90)",
          "description": "parse, ground, sample, validate; retries included",
          "datasource": {
            "type": "prometheus",
            "uid": "negrasp-prometheus"
          },
          "gridPos": {
            "x": 12,
            "y": 8,
            "w": 12,
            "h": 8
          },
          "fieldConfig": {
            "defaults": {
              "unit": "s"
            },
            "overrides": []
          },
          "options": {
            "legend": {
              "displayMode": "table",
              "placement": "bottom",
              "calcs": [
                "mean",
                "max"
              ]
            }
          },
          "targets": [
            {
              "refId": "A",
              "datasource": {
                "type": "prometheus",
                "uid": "negrasp-prometheus"
              },
              "expr": "histogram_quantile(0.9, sum by (stage, le) (rate(negrasp_gateway_stage_duration_seconds_bucket[$__rate_interval])))",
              "legendFormat": "{{stage}}"
            }
          ]
        },
        {
          "id": 5,
          "type": "timeseries",
          "title": "Errors by code",
          "description": "",
          "datasource": {
            "type": "prometheus",
            "uid": "negrasp-prometheus"
          },
          "gridPos": {
            "x": 0,
            "y": 16,
            "w": 12,
            "h": 8
          },
          "fieldConfig": {
            "defaults": {
              "unit": "reqps"
            },
            "overrides": []
          },
          "options": {
            "legend": {
              "displayMode": "table",
              "placement": "bottom",
              "calcs": [
                "mean",
                "max"
              ]
            }
          },
          "targets": [
            {
              "refId": "A",
              "datasource": {
                "type": "prometheus",
                "uid": "negrasp-prometheus"
              },
              "expr": "sum by (service, code) (rate(negrasp_rpc_requests_total{service=~\"$service\",method!~\"/grpc\\\\..*\",code!=\"OK\"}[$__rate_interval]))",
              "legendFormat": "{{service}} {{code}}"
            }
          ]
        },
        {
          "id": 6,
          "type": "timeseries",
          "title": "Rejected by admission control",
          "description": "overload (past --max_inflight) and deadline_expired",
          "datasource": {
            "type": "prometheus",
            "uid": "negrasp-prometheus"
          },
          "gridPos": {
            "x": 12,
            "y": 16,
            "w": 12,
            "h": 8
          },
          "fieldConfig": {
            "defaults": {
              "unit": "reqps"
            },
            "overrides": []
          },
          "options": {
            "legend": {
              "displayMode": "table",
              "placement": "bottom",
              "calcs": [
                "mean",
                "max"
              ]
            }
          },
          "targets": [
            {
              "refId": "A",
              "datasource": {
                "type": "prometheus",
                "uid": "negrasp-prometheus"
              },
              "expr": "sum by (service, reason) (rate(negrasp_rpc_rejected_total{service=~\"$service\"}[$__rate_interval]))",
              "legendFormat": "{{service}} {{reason}}"
            }
          ]
        },
        {
          "id": 7,
          "type": "timeseries",
          "title": "Sampler queue depth",
          "description": "Velocity jobs waiting for the cross-request batcher, per replica",
          "datasource": {
            "type": "prometheus",
            "uid": "negrasp-prometheus"
          },
          "gridPos": {
            "x": 0,
            "y": 24,
            "w": 12,
            "h": 8
          },
          "fieldConfig": {
            "defaults": {
              "unit": "short"
            },
            "overrides": []
          },
          "options": {
            "legend": {
              "displayMode": "table",
              "placement": "bottom",
              "calcs": [
                "mean",
                "max"
              ]
            }
          },
          "targets": [
            {
              "refId": "A",
              "datasource": {
                "type": "prometheus",
                "uid": "negrasp-prometheus"
              },
              "expr": "sum by (instance) (negrasp_sampler_queue_depth)",
              "legendFormat": "{{instance}}"
            }
          ]
        },
        {
          "id": 8,
          "type": "timeseries",
          "title": "Sampler batch size",
          "description": "Rows per forward pass of the batched model",
          "datasource": {
            "type": "prometheus",
            "uid": "negrasp-prometheus"
          },
          "gridPos": {
            "x": 12,
            "y": 24,
            "w": 12,
            "h": 8
          },
          "fieldConfig": {
            "defaults": {
              "unit": "short"
            },
            "overrides": []
          },
          "options": {
            "legend": {
              "displayMode": "table",
              "placement": "bottom",
              "calcs": [
                "mean",
                "max"
              ]
            }
          },
          "targets": [
            {
              "refId": "A",
              "datasource": {
                "type": "prometheus",
                "uid": "negrasp-prometheus"
              },
              "expr": "histogram_quantile(0.5, sum by (le) (rate(negrasp_sampler_batch_size_bucket[$__rate_interval])))",
              "legendFormat": "p50"
            },
            {
              "refId": "B",
              "datasource": {
                "type": "prometheus",
                "uid": "negrasp-prometheus"
              },
              "expr": "histogram_quantile(0.9, sum by (le) (rate(negrasp_sampler_batch_size_bucket[$__rate_interval])))",
              "legendFormat": "p90"
            }
          ]
        },
        {
          "id": 9,
          "type": "timeseries",
          "title": "In-flight calls",
          "description": "",
          "datasource": {
            "type": "prometheus",
            "uid": "negrasp-prometheus"
          },
          "gridPos": {
            "x": 0,
            "y": 32,
            "w": 12,
            "h": 8
          },
          "fieldConfig": {
            "defaults": {
              "unit": "short"
            },
            "overrides": []
          },
          "options": {
            "legend": {
              "displayMode": "table",
              "placement": "bottom",
              "calcs": [
                "mean",
                "max"
              ]
            }
          },
          "targets": [
            {
              "refId": "A",
              "datasource": {
                "type": "prometheus",
                "uid": "negrasp-prometheus"
              },
              "expr": "sum by (service) (negrasp_rpc_in_flight{service=~\"$service\"})",
              "legendFormat": "{{service}}"
            }
          ]
        },
        {
          "id": 10,
          "type": "timeseries",
          "title": "Builds running",
          "description": "Replicas per service and version",
          "datasource": {
            "type": "prometheus",
            "uid": "negrasp-prometheus"
          },
          "gridPos": {
            "x": 12,
            "y": 32,
            "w": 12,
            "h": 8
          },
          "fieldConfig": {
            "defaults": {
              "unit": "short"
            },
            "overrides": []
          },
          "options": {
            "legend": {
              "displayMode": "table",
              "placement": "bottom",
              "calcs": [
                "mean",
                "max"
              ]
            }
          },
          "targets": [
            {
              "refId": "A",
              "datasource": {
                "type": "prometheus",
                "uid": "negrasp-prometheus"
              },
              "expr": "count by (service, version) (negrasp_build_info)",
              "legendFormat": "{{service}} {{version}}"
            }
          ]
        },
        {
          "id": 11,
          "type": "timeseries",
          "title": "Parser fallbacks to the rules",
          "description": "Parses that wanted the LLM but were answered by the rule parser",
          "datasource": {
            "type": "prometheus",
            "uid": "negrasp-prometheus"
          },
          "gridPos": {
            "x": 0,
            "y": 40,
            "w": 12,
            "h": 8
          },
          "fieldConfig": {
            "defaults": {
              "unit": "reqps"
            },
            "overrides": []
          },
          "options": {
            "legend": {
              "displayMode": "table",
              "placement": "bottom",
              "calcs": [
                "mean",
                "max"
              ]
            }
          },
          "targets": [
            {
              "refId": "A",
              "datasource": {
                "type": "prometheus",
                "uid": "negrasp-prometheus"
              },
              "expr": "sum by (reason) (rate(negrasp_parser_fallbacks_total[$__rate_interval]))",
              "legendFormat": "{{reason}}"
            }
          ]
        },
        {
          "id": 12,
          "type": "timeseries",
          "title": "Gateway stage outcomes",
          "description": "",
          "datasource": {
            "type": "prometheus",
            "uid": "negrasp-prometheus"
          },
          "gridPos": {
            "x": 12,
            "y": 40,
            "w": 12,
            "h": 8
          },
          "fieldConfig": {
            "defaults": {
              "unit": "reqps"
            },
            "overrides": []
          },
          "options": {
            "legend": {
              "displayMode": "table",
              "placement": "bottom",
              "calcs": [
                "mean",
                "max"
              ]
            }
          },
          "targets": [
            {
              "refId": "A",
              "datasource": {
                "type": "prometheus",
                "uid": "negrasp-prometheus"
              },
              "expr": "sum by (stage, code) (rate(negrasp_gateway_stage_results_total[$__rate_interval]))",
              "legendFormat": "{{stage}} {{code}}"
            }
          ]
        },
        {
          "id": 13,
          "type": "timeseries",
          "title": "Physics: share of stable poses",
          "description": "Validated poses found stable since each replica started",
          "datasource": {
            "type": "prometheus",
            "uid": "negrasp-prometheus"
          },
          "gridPos": {
            "x": 0,
            "y": 48,
            "w": 12,
            "h": 8
          },
          "fieldConfig": {
            "defaults": {
              "unit": "percentunit"
            },
            "overrides": []
          },
          "options": {
            "legend": {
              "displayMode": "table",
              "placement": "bottom",
              "calcs": [
                "mean",
                "max"
              ]
            }
          },
          "targets": [
            {
              "refId": "A",
              "datasource": {
                "type": "prometheus",
                "uid": "negrasp-prometheus"
              },
              "expr": "avg by (instance) (negrasp_physics_stable_share)",
              "legendFormat": "{{instance}}"
            }
          ]
        },
        {
          "id": 14,
          "type": "timeseries",
          "title": "Physics: simulation time per pose",
          "description": "Six gravity directions per pose (target: 20 ms)",
          "datasource": {
            "type": "prometheus",
            "uid": "negrasp-prometheus"
          },
          "gridPos": {
            "x": 12,
            "y": 48,
            "w": 12,
            "h": 8
          },
          "fieldConfig": {
            "defaults": {
              "unit": "s"
            },
            "overrides": []
          },
          "options": {
            "legend": {
              "displayMode": "table",
              "placement": "bottom",
              "calcs": [
                "mean",
                "max"
              ]
            }
          },
          "targets": [
            {
              "refId": "A",
              "datasource": {
                "type": "prometheus",
                "uid": "negrasp-prometheus"
              },
              "expr": "histogram_quantile(0.5, sum by (le) (rate(negrasp_physics_simulation_seconds_bucket[$__rate_interval])))",
              "legendFormat": "p50"
            },
            {
              "refId": "B",
              "datasource": {
                "type": "prometheus",
                "uid": "negrasp-prometheus"
              },
              "expr": "histogram_quantile(0.9, sum by (le) (rate(negrasp_physics_simulation_seconds_bucket[$__rate_interval])))",
              "legendFormat": "p90"
            },
            {
              "refId": "C",
              "datasource": {
                "type": "prometheus",
                "uid": "negrasp-prometheus"
              },
              "expr": "histogram_quantile(0.99, sum by (le) (rate(negrasp_physics_simulation_seconds_bucket[$__rate_interval])))",
              "legendFormat": "p99"
            }
          ]
        },
        {
          "id": 15,
          "type": "timeseries",
          "title": "Non-finite results refused (INTERNAL)",
          "datasource": {
            "type": "prometheus",
            "uid": "negrasp-prometheus"
          },
          "gridPos": {
            "x": 0,
            "y": 56,
            "w": 12,
            "h": 8
          },
          "targets": [
            {
              "refId": "A",
              "datasource": {
                "type": "prometheus",
                "uid": "negrasp-prometheus"
              },
              "expr": "sum by (stage) (rate(negrasp_gateway_nonfinite_results_total[$__rate_interval]))",
              "legendFormat": "gateway {{stage}}"
            },
            {
              "refId": "B",
              "datasource": {
                "type": "prometheus",
                "uid": "negrasp-prometheus"
              },
              "expr": "sum(rate(negrasp_physics_nonfinite_results_total[$__rate_interval]))",
              "legendFormat": "physics poses"
            }
          ]
        }
      ]
    }
