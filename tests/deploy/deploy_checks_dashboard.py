"""Checks of the Grafana dashboard and its ConfigMap, and the ConfigMap's writer.

Part of deploy_config_test.py's Checker (each check appends problems with self.error).
"""

import json
import os
import re

from deploy_files import (DASHBOARD_CONFIGMAP, registered_metric_names)


class DashboardChecks:
    """The Grafana dashboard's queries and the ConfigMap that ships it."""

    # -- Grafana ----------------------------------------------------------------------------

    def check_dashboard(self):
        registered = registered_metric_names(self.source_root)
        uids = {ds.get("uid") for ds in self.d.grafana_datasources.get("datasources", [])}
        exprs = []

        def walk(panels):
            for p in panels:
                yield p
                yield from walk(p.get("panels", []))

        for p in walk(self.d.dashboard.get("panels", [])):
            ds = (p.get("datasource") or {}).get("uid")
            if ds and ds not in uids:
                self.error(f"dashboard panel '{p.get('title')}': datasource uid {ds} is not "
                           f"provisioned ({sorted(uids)})")
            for t in p.get("targets", []):
                if "expr" in t:
                    exprs.append((p.get("title"), t["expr"]))
        for v in self.d.dashboard.get("templating", {}).get("list", []):
            q = v.get("query")
            exprs.append((f"variable {v.get('name')}", q.get("query") if isinstance(q, dict)
                          else q or ""))
        if not exprs:
            self.error("dashboard: no queries")
        for title, expr in exprs:
            for name in set(re.findall(r"\b(negrasp_[a-z0-9_]+)", expr)):
                base = re.sub(r"_(bucket|sum|count)$", "", name)
                if name not in registered and base not in registered:
                    self.error(f"dashboard '{title}': metric {name} is registered nowhere in "
                               f"the sources")
            if "histogram_quantile" in expr:
                if "_bucket" not in expr or not re.search(r"by \([^)]*\ble\b", expr):
                    self.error(f"dashboard '{title}': histogram_quantile needs rate(..._bucket) "
                               f"summed by le")
        wanted = {"negrasp_rpc_requests_total", "negrasp_rpc_duration_seconds_bucket",
                  "negrasp_sampler_queue_depth"}
        used = set(re.findall(r"\b(negrasp_[a-z0-9_]+)", " ".join(e for _, e in exprs)))
        for w in sorted(wanted - used):
            self.error(f"dashboard: no panel queries {w}")
        # The provider's path must be where compose mounts the dashboards.
        paths = {p.get("options", {}).get("path")
                 for p in self.d.grafana_providers.get("providers", [])}
        mounts = {str(v).split(":")[1] for v in self.d.compose["services"]
                  .get("grafana", {}).get("volumes", []) if "grafana/dashboards" in str(v)}
        if not paths & mounts:
            self.error(f"grafana: dashboards provider reads {sorted(paths)}, compose mounts the "
                       f"dashboards at {sorted(mounts)}")


    def check_dashboard_configmap(self):
        """deploy/k8s/grafana-dashboard.yaml carries the same dashboard as the JSON file."""
        data = self.d.configmap_data(DASHBOARD_CONFIGMAP)
        if data is None:
            self.error(f"deploy/k8s: no ConfigMap {DASHBOARD_CONFIGMAP} (the Grafana dashboard)")
            return
        try:
            same = json.loads(data.get("negrasp.json", "")) == self.d.dashboard
        except ValueError:
            same = False
        if not same:
            self.error(f"ConfigMap {DASHBOARD_CONFIGMAP}: negrasp.json differs from "
                       f"deploy/grafana/dashboards/negrasp.json (rewrite it with "
                       f"--write_dashboard_configmap)")


def write_dashboard_configmap(root):
    """Rewrites deploy/k8s/grafana-dashboard.yaml from the dashboard JSON."""
    path = os.path.join(root, "deploy", "k8s", "grafana-dashboard.yaml")
    with open(path) as f:
        header = [l for l in f.read().splitlines() if l.startswith("#")]
    with open(os.path.join(root, "deploy", "grafana", "dashboards", "negrasp.json")) as f:
        body = f.read().rstrip("\n").split("\n")
    lines = header + ["apiVersion: v1", "kind: ConfigMap", "metadata:",
                      f"  name: {DASHBOARD_CONFIGMAP}", "  labels:", '    grafana_dashboard: "1"',
                      "data:", "  negrasp.json: |"] + [("    " + l) if l else "" for l in body]
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
