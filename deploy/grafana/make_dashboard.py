#!/usr/bin/env python3
"""Writes dashboards/negrasp.json (the Grafana dashboard) beside this file. Edit the panels here
and rerun: /usr/bin/python3 deploy/grafana/make_dashboard.py"""
import os
import json
DS = {"type": "prometheus", "uid": "negrasp-prometheus"}
USER = 'method!~"/grpc\\\\..*"'  # health and reflection calls are counted too; leave them out
SEL = 'service=~"$service",' + USER
panels = []
def panel(title, targets, unit, x, y, w=12, h=8, kind="timeseries", desc=""):
    panels.append({
        "id": len(panels) + 1, "type": kind, "title": title, "description": desc,
        "datasource": DS, "gridPos": {"x": x, "y": y, "w": w, "h": h},
        "fieldConfig": {"defaults": {"unit": unit}, "overrides": []},
        "options": {"legend": {"displayMode": "table", "placement": "bottom", "calcs": ["mean", "max"]}}
                   if kind == "timeseries" else {},
        "targets": [{"refId": chr(65 + i), "datasource": DS, "expr": e, "legendFormat": l}
                    for i, (e, l) in enumerate(targets)]})
panel("Request rate by service",
      [(f'sum by (service) (rate(negrasp_rpc_requests_total{{{SEL}}}[$__rate_interval]))', "{{service}}")],
      "reqps", 0, 0, desc="Calls per second, health checks and reflection excluded")
panel("Error ratio by service",
      [(f'sum by (service) (rate(negrasp_rpc_requests_total{{{SEL},code!="OK"}}[$__rate_interval])) / '
        f'sum by (service) (rate(negrasp_rpc_requests_total{{{SEL}}}[$__rate_interval]))', "{{service}}")],
      "percentunit", 12, 0, desc="Share of calls that ended with a non-OK gRPC code")
panel("Latency quantiles by service",
      [(f'histogram_quantile({q}, sum by (service, le) (rate(negrasp_rpc_duration_seconds_bucket{{{SEL}}}[$__rate_interval])))',
        f"p{int(q * 100)} {{{{service}}}}") for q in (0.5, 0.9, 0.99)],
      "s", 0, 8, desc="p50 / p90 / p99 of negrasp_rpc_duration_seconds")
panel("Gateway stage latency (p90)",
      [('histogram_quantile(0.9, sum by (stage, le) (rate(negrasp_gateway_stage_duration_seconds_bucket[$__rate_interval])))',
        "{{stage}}")],
      "s", 12, 8, desc="parse, ground, sample, validate; retries included")
panel("Errors by code",
      [(f'sum by (service, code) (rate(negrasp_rpc_requests_total{{{SEL},code!="OK"}}[$__rate_interval]))',
        "{{service}} {{code}}")],
      "reqps", 0, 16)
panel("Rejected by admission control",
      [('sum by (service, reason) (rate(negrasp_rpc_rejected_total{service=~"$service"}[$__rate_interval]))',
        "{{service}} {{reason}}")],
      "reqps", 12, 16, desc="overload (past --max_inflight) and deadline_expired")
panel("Sampler queue depth",
      [('sum by (instance) (negrasp_sampler_queue_depth)', "{{instance}}")],
      "short", 0, 24, desc="Velocity jobs waiting for the cross-request batcher, per replica")
panel("Sampler batch size",
      [(f'histogram_quantile({q}, sum by (le) (rate(negrasp_sampler_batch_size_bucket[$__rate_interval])))',
        f"p{int(q * 100)}") for q in (0.5, 0.9)],
      "short", 12, 24, desc="Rows per forward pass of the batched model")
panel("In-flight calls",
      [('sum by (service) (negrasp_rpc_in_flight{service=~"$service"})', "{{service}}")],
      "short", 0, 32)
panel("Builds running",
      [('count by (service, version) (negrasp_build_info)', "{{service}} {{version}}")],
      "short", 12, 32, kind="timeseries", desc="Replicas per service and version")
panel("Parser fallbacks to the rules",
      [('sum by (reason) (rate(negrasp_parser_fallbacks_total[$__rate_interval]))', "{{reason}}")],
      "reqps", 0, 40, desc="Parses that wanted the LLM but were answered by the rule parser")
panel("Gateway stage outcomes",
      [('sum by (stage, code) (rate(negrasp_gateway_stage_results_total[$__rate_interval]))',
        "{{stage}} {{code}}")],
      "reqps", 12, 40)
panel("Physics: share of stable poses",
      [('avg by (instance) (negrasp_physics_stable_share)', "{{instance}}")],
      "percentunit", 0, 48, desc="Validated poses found stable since each replica started")
panel("Physics: simulation time per pose",
      [(f'histogram_quantile({q}, sum by (le) (rate(negrasp_physics_simulation_seconds_bucket[$__rate_interval])))',
        f"p{int(q * 100)}") for q in (0.5, 0.9, 0.99)],
      "s", 12, 48, desc="Six gravity directions per pose (target: 20 ms)")
dash = {
    "uid": "negrasp", "title": "negrasp", "tags": ["negrasp"], "editable": False,
    "schemaVersion": 38, "version": 1, "refresh": "10s", "timezone": "utc",
    "time": {"from": "now-1h", "to": "now"},
    "templating": {"list": [{
        "name": "service", "label": "service", "type": "query", "datasource": DS,
        "query": {"query": "label_values(negrasp_build_info, service)", "refId": "service"},
        "definition": "label_values(negrasp_build_info, service)",
        "includeAll": True, "multi": True, "allValue": ".*",
        "current": {"text": "All", "value": "$__all"}, "refresh": 2}]},
    "annotations": {"list": []},
    "panels": panels,
}
with open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "dashboards", "negrasp.json"), "w") as f:
    json.dump(dash, f, indent=2)
    f.write("\n")
