#!/usr/bin/env python3
"""Checks the deployment files against the binaries they run.

No Docker engine or Kubernetes cluster runs here, so instead of starting containers this test
reads every deployment file and cross-checks it against the built binaries and the sources:

* flags: every `--flag` in a compose command or healthcheck, a Kubernetes container's
  command/args, a ConfigMap flagfile a container loads, and the Dockerfile's CMD/HEALTHCHECK is
  a flag the binary lists in `--helpfull` (absl prints every flag it accepts);
* ports: each service listens on 0.0.0.0 at its port from deploy/local.conf and serves metrics
  on port + METRICS_OFFSET; healthchecks, `expose`, published ports, container ports, gRPC
  probes, Service ports, Prometheus annotations and Prometheus scrape targets name those ports;
* wiring: the gateway's --parser/--grounding/--sampler/--physics targets resolve to the compose
  service or Kubernetes Service (headless for sampler and physics) that runs that binary on that
  port; kustomization lists every manifest; every HPA targets a Deployment;
* image: the Dockerfile builds (ninja targets) and copies every binary a manifest runs, runs as
  a non-root user, and its runtime stage installs the Debian package of every shared library
  the built binaries link directly (readelf + dpkg, when present);
* hardening: read-only root filesystem, non-root user, all capabilities dropped;
* dashboard: every metric name the Grafana dashboard queries is registered in the sources
  (`.Name("negrasp_...")`), quantiles come from `_bucket` series by `le`, the datasource uid
  matches the provisioned one;
* batch evaluation (deploy/k8s/eval): the shards Job is Indexed with completions equal to
  negrasp-eval's --num_shards, takes --shard from JOB_COMPLETION_INDEX, targets the gateway
  Service on its gRPC port and writes under the shared volume where the merge Job's --inputs
  reads, on the same --dataset; both render with `kubectl kustomize`.

The test must be able to fail: `MutationTest` copies the deployment files, breaks one thing in
each copy (a wrong port, an unknown flag, a binary left out of the image, ...) and asserts that
the checker reports exactly that problem.

The checks live in deploy_checks_*.py by topic (wiring: flags, ports, compose and Prometheus;
k8s; image; dashboard; eval), mixed into `Checker` here, over deploy_files.py's readers.

  deploy_config_test.py --bin build/bin --root . [--allow_missing negrasp-physics,...]
"""

import argparse
import os
import shutil
import sys
import tempfile
import unittest

from deploy_checks_dashboard import DashboardChecks, write_dashboard_configmap
from deploy_checks_eval import EvalChecks
from deploy_checks_image import ImageChecks
from deploy_checks_k8s import KubernetesChecks
from deploy_checks_wiring import WiringChecks
from deploy_files import SERVICES, Binaries, Deployment, read_local_conf

ARGS = None  # set in main()


# ----------------------------------------------------------------------------------------------
# The checks. Each appends human-readable problems to `errors`.

class Checker(WiringChecks, KubernetesChecks, ImageChecks, DashboardChecks, EvalChecks):
    def __init__(self, config_root, source_root, binaries):
        self.d = Deployment(config_root)
        self.source_root = source_root
        self.bins = binaries
        self.ports, self.metrics_ports = read_local_conf(source_root)
        self.errors = []
        self.invocations = []

    def error(self, msg):
        self.errors.append(msg)

    def run(self):
        self.collect_invocations()
        self.check_flags()
        self.check_service_ports()
        self.check_compose()
        self.check_prometheus()
        self.check_k8s()
        self.check_dockerfile()
        self.check_runtime_packages()
        self.check_readme_runs()
        self.check_dashboard()
        self.check_dashboard_configmap()
        self.check_rendered()
        self.check_eval()
        return self.errors


# ----------------------------------------------------------------------------------------------
# Tests.

def check(config_root):
    binaries = Binaries(ARGS.bin, ARGS.root, ARGS.allow_missing)
    checker = Checker(config_root, ARGS.root, binaries)
    return checker.run(), binaries.notes


class ShippedConfigTest(unittest.TestCase):
    def test_binaries_list_their_flags(self):
        binaries = Binaries(ARGS.bin, ARGS.root, ARGS.allow_missing)
        for s in SERVICES:
            flags = binaries.flags(f"negrasp-{s}")
            if flags is None:
                self.fail(f"negrasp-{s} is not in {ARGS.bin}")
            # The common scaffold's flags, which every manifest uses.
            self.assertTrue({"listen", "metrics_listen", "max_inflight"} <= flags, s)

    def test_deployment_files_match_the_binaries(self):
        errors, notes = check(ARGS.root)
        for n in notes:
            print(f"note: {n}", file=sys.stderr)
        if errors:
            self.fail(f"{len(errors)} problems:\n" + "\n".join(errors))


def _replace(path, old, new, count=1):
    with open(path) as f:
        text = f.read()
    if old not in text:
        raise AssertionError(f"mutation target '{old}' not found in {path}")
    with open(path, "w") as f:
        f.write(text.replace(old, new, count))


class MutationTest(unittest.TestCase):
    """Each case breaks one thing in a copy of the files; the checker must name it."""

    CASES = [
        ("compose.yaml", "--metrics_listen=0.0.0.0:9301", "--metrics_listen=0.0.0.0:9999",
         "--metrics_listen=0.0.0.0:9999, expected port 9301"),
        ("compose.yaml", "      - --listen=0.0.0.0:7201\n",
         "      - --listen=0.0.0.0:7201\n      - --no_such_flag=1\n",
         "negrasp-grounding has no flag --no_such_flag"),
        ("compose.yaml", "--sampler=dns:///sampler:7301", "--sampler=dns:///samplr:7301",
         "no compose service named 'samplr'"),
        ("compose.yaml", '"--target=127.0.0.1:7401"', '"--target=127.0.0.1:7400"',
         "healthcheck --target=127.0.0.1:7400"),
        ("compose.yaml", "--listen=0.0.0.0:7101", "--listen=127.0.0.1:7101",
         "unreachable from other containers"),
        ("prometheus/prometheus.yml", "port: 9401", "port: 7401", "scrapes physics:7401"),
        ("k8s/sampler.yaml", "clusterIP: None", "type: ClusterIP", "is not headless"),
        ("k8s/physics.yaml", "            grpc:\n              port: 7401\n            "
         "periodSeconds: 5", "            grpc:\n              port: 7402\n            "
         "periodSeconds: 5", "readinessProbe asks port 7402"),
        ("k8s/gateway.yaml", "readOnlyRootFilesystem: true", "readOnlyRootFilesystem: false",
         "readOnlyRootFilesystem must be true"),
        ("k8s/configmap.yaml", "--stage_attempts=3", "--stage_atempts=3",
         "negrasp-gateway has no flag --stage_atempts"),
        ("k8s/kustomization.yaml", "  - physics.yaml\n", "",
         "physics.yaml is not listed in resources"),
        ("Dockerfile", "COPY --from=build /build/bin/negrasp-physics /usr/local/bin/negrasp-physics\n",
         "", "the runtime stage does not copy negrasp-physics"),
        ("Dockerfile", "        libgrpc++1.51 \\\n", "", "runtime stage lacks ['libgrpc++1.51']"),
        ("Dockerfile", "USER 10001:10001", "USER root", "must end as a non-root USER"),
        ("grafana/dashboards/negrasp.json", "negrasp_rpc_requests_total",
         "negrasp_rpc_request_total", "metric negrasp_rpc_request_total is registered nowhere"),
        ("docker/healthcheck.sh", "print a[n]", "print 7000",
         "image HEALTHCHECK for compose sampler command: asks --target=127.0.0.1:7000"),
        ("Dockerfile", "COPY deploy/docker/healthcheck.sh /usr/local/bin/negrasp-healthcheck\n",
         "", "does not copy deploy/docker/healthcheck.sh"),
        ("Dockerfile", "EXPOSE 7000 9000", "ENV NEGRASP_GRPC_PORT=7000\nEXPOSE 7000 9000",
         "ENV NEGRASP_GRPC_PORT pins the health check"),
        ("Dockerfile", "        libcurl4 \\\n", "        libcurl4 \\\n        libcivetweb1 \\\n",
         "installs libcivetweb1, which no shipped binary links"),
        ("Dockerfile", 'org.opencontainers.image.revision=', 'org.opencontainers.image.rev=',
         "no LABEL org.opencontainers.image.revision"),
        ("Dockerfile", '"--sampler=dns:///sampler:7301"', '"--sampler=dns:///samplers:7301"',
         "Dockerfile CMD: --sampler=dns:///samplers:7301: no compose service named 'samplers'"),
        ("k8s/networkpolicy.yaml", "        - port: 7301\n", "        - port: 7302\n",
         "no NetworkPolicy admits the gateway to negrasp-sampler's port 7301"),
        ("k8s/networkpolicy.yaml",
         "              app.kubernetes.io/name: prometheus\n      ports:\n        - port: 9401",
         "              app.kubernetes.io/name: prometheus\n    - ports:\n        - port: 9401",
         "negrasp-physics's port 9401 admits anyone"),
        ("k8s/pdb.yaml", "  name: negrasp-physics\nspec:\n  maxUnavailable: 1\n  selector:\n"
         "    matchLabels:\n      app.kubernetes.io/name: negrasp-physics",
         "  name: negrasp-physics\nspec:\n  maxUnavailable: 1\n  selector:\n"
         "    matchLabels:\n      app.kubernetes.io/name: negrasp-physic",
         "no PodDisruptionBudget selects negrasp-physics"),
        ("k8s/grafana-dashboard.yaml", "negrasp_rpc_requests_total", "negrasp_rpc_requests",
         "negrasp.json differs from deploy/grafana/dashboards/negrasp.json"),
        ("k8s-overlays/prod/certificates.yaml", "secretName: negrasp-physics-tls",
         "secretName: negrasp-physic-tls",
         "mounts Secret negrasp-physics-tls, which no Certificate"),
        ("k8s-overlays/prod/kustomization.yaml", "newTag: 1.0.0", "newTag: latest",
         "prod pins a version tag or digest"),
        ("k8s-overlays/dev/kustomization.yaml", "path: /spec/maxReplicas\n        value: 1",
         "path: /spec/maxReplicas\n        value: 2", "maxReplicas 2; dev runs one"),
        ("k8s/eval/shards-job.yaml", "- --num_shards=4", "- --num_shards=3",
         "has completions 4, --num_shards=3"),
        ("k8s/eval/shards-job.yaml", "completionMode: Indexed", "completionMode: NonIndexed",
         "is not an Indexed Job"),
        ("k8s/eval/shards-job.yaml", "--shard=$(JOB_COMPLETION_INDEX)", "--shard=0",
         "does not take --shard from JOB_COMPLETION_INDEX"),
        ("k8s/eval/shards-job.yaml", "- name: JOB_COMPLETION_INDEX", "- name: COMPLETION_INDEX",
         "expands only from an env entry JOB_COMPLETION_INDEX"),
        ("k8s/eval/shards-job.yaml", "negrasp-gateway.negrasp.svc", "negrasp-gatewy.negrasp.svc",
         "no Service named negrasp-gatewy"),
        ("k8s/eval/merge/merge-job.yaml", "--inputs=/eval/shards", "--inputs=/eval/shard",
         "--inputs=/eval/shard is not where the shards write"),
        ("k8s/eval/merge/merge-job.yaml", "            - merge\n", "            - marge\n",
         "negrasp-eval needs a subcommand"),
        ("k8s/eval/volume.yaml", 'accessModes: ["ReadWriteMany"]', 'accessModes: ["ReadWriteOnce"]',
         "is not ReadWriteMany"),
        ("Dockerfile", "COPY --from=build /build/bin/negrasp-eval /usr/local/bin/negrasp-eval\n",
         "", "the runtime stage does not copy negrasp-eval"),
        ("README.md", "--name physics", "--name phys",
         "runs negrasp-physics as --name phys"),
        ("README.md", "negrasp-sampler --listen=0.0.0.0:7301",
         "negrasp-sampler --listen=0.0.0.0:7302",
         "--listen=0.0.0.0:7302, expected port 7301"),
    ]

    def test_each_mutation_is_reported(self):
        for rel, old, new, expected in self.CASES:
            with self.subTest(file=rel, expected=expected), tempfile.TemporaryDirectory() as tmp:
                shutil.copytree(os.path.join(ARGS.root, "deploy"), os.path.join(tmp, "deploy"))
                shutil.copy(os.path.join(ARGS.root, "Dockerfile"), tmp)
                target = os.path.join(tmp, rel if rel == "Dockerfile" else
                                      os.path.join("deploy", rel))
                if ("runtime stage lacks" in expected or "no shipped binary links" in expected) \
                        and not shutil.which("dpkg"):
                    continue  # no Debian package database to check against
                if "no shipped binary links" in expected and not all(
                        os.access(os.path.join(ARGS.bin, b), os.X_OK)
                        for b in [f"negrasp-{s}" for s in SERVICES] + ["negrasp-cli"]):
                    continue  # needs every shipped binary built
                _replace(target, old, new)
                errors, _ = check(tmp)
                self.assertTrue(any(expected in e for e in errors),
                                f"expected an error containing '{expected}', got:\n" +
                                "\n".join(errors))


def main():
    global ARGS
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--bin", help="folder of the built binaries (required to test)")
    parser.add_argument("--root", required=True, help="repository root")
    parser.add_argument("--allow_missing", default="",
                        help="comma-separated binaries that may be unbuilt (flags from sources)")
    parser.add_argument("--write_dashboard_configmap", action="store_true",
                        help="rewrite deploy/k8s/grafana-dashboard.yaml from the JSON and exit")
    args, rest = parser.parse_known_args()
    if args.write_dashboard_configmap:
        write_dashboard_configmap(args.root)
        return
    if not args.bin:
        parser.error("--bin is required")
    args.allow_missing = [b for b in args.allow_missing.split(",") if b]
    ARGS = args
    unittest.main(argv=[sys.argv[0], "-v"] + rest)


if __name__ == "__main__":
    main()
