"""Checks of the Kubernetes manifests: containers, kustomizations and their rendered output.

Part of deploy_config_test.py's Checker (each check appends problems with self.error).
"""

import os
import re
import shutil
import subprocess

import yaml

from deploy_files import (SERVICES, WORKERS, HEADLESS, KUSTOMIZATIONS, YAML_LOADER, RENDERS,
                          tree_digest, Invocation, split_command)


class KubernetesChecks:
    """deploy/k8s and its overlays."""

    # -- Kubernetes -------------------------------------------------------------------------

    def check_k8s(self):
        kust_path = os.path.join(self.d.k8s_dir, "kustomization.yaml")
        if not os.path.exists(kust_path):
            self.error("deploy/k8s: no kustomization.yaml")
            return
        with open(kust_path) as f:
            kust = yaml.safe_load(f)
        listed = set(kust.get("resources", []))
        present = {os.path.basename(p) for p in self.d.k8s_files} - {"kustomization.yaml"}
        for r in sorted(listed - present):
            self.error(f"kustomization: resource {r} does not exist")
        for r in sorted(present - listed):
            self.error(f"kustomization: {r} is not listed in resources")
        namespace = kust.get("namespace")

        deployments = {}  # name -> (labels, Invocation, container, pod spec)
        by_origin = {inv.origin: inv for inv in self.invocations}
        for f, dep in self.d.docs("Deployment"):
            name = dep["metadata"]["name"]
            tpl = dep["spec"]["template"]
            labels = tpl["metadata"].get("labels", {})
            for k, v in dep["spec"]["selector"]["matchLabels"].items():
                if labels.get(k) != v:
                    self.error(f"{f} {name}: selector {k}={v} does not match the pod labels")
            pod = tpl["spec"]
            psc = pod.get("securityContext", {})
            if psc.get("runAsNonRoot") is not True:
                self.error(f"{f} {name}: pod securityContext.runAsNonRoot must be true")
            if int(psc.get("runAsUser", 0)) == 0:
                self.error(f"{f} {name}: runAsUser must be a non-zero uid")
            for c in pod.get("containers", []):
                inv = by_origin.get(f"{f} {name}/{c['name']}")
                if inv is None or inv.service is None:
                    continue
                deployments[name] = (labels, inv, c, pod)
                self._check_container(f, name, inv, c, tpl)
        running = {inv.service for _, inv, _, _ in deployments.values()}
        for s in SERVICES:
            if s not in running:
                self.error(f"deploy/k8s: no Deployment runs negrasp-{s}")

        services = {}  # name -> (doc, binary it selects, set of ports)
        for f, svc in self.d.docs("Service"):
            name = svc["metadata"]["name"]
            sel = svc["spec"].get("selector", {})
            match = [d for d, (labels, _, _, _) in deployments.items()
                     if sel and all(labels.get(k) == v for k, v in sel.items())]
            if not match:
                self.error(f"{f} Service {name}: selector {sel} matches no Deployment")
                continue
            labels, inv, c, _ = deployments[match[0]]
            cports = {p["containerPort"] for p in c.get("ports", [])}
            named = {p["name"]: p["containerPort"] for p in c.get("ports", []) if "name" in p}
            ports = set()
            for p in svc["spec"].get("ports", []):
                tp = p.get("targetPort", p["port"])
                tp = named.get(tp, tp)
                if tp not in cports:
                    self.error(f"{f} Service {name}: port {p.get('name')} targets {tp}, the "
                               f"container serves {sorted(cports)}")
                if p.get("name") == "grpc" and tp != self.ports[inv.service]:
                    self.error(f"{f} Service {name}: grpc targets {tp}, the {inv.service} "
                               f"listens on {self.ports[inv.service]}")
                if p.get("name") == "metrics" and tp != self.metrics_ports[inv.service]:
                    self.error(f"{f} Service {name}: metrics targets {tp}, the "
                               f"{inv.service} serves metrics on "
                               f"{self.metrics_ports[inv.service]}")
                ports.add(p["port"])
            services[name] = (svc, inv.binary, ports)

        def resolve(worker, host, port):
            m = re.match(r"^([a-z0-9-]+)\.([a-z0-9-]+)\.svc(\.cluster\.local)?$", host)
            if not m:
                return (f"'{host}' is not a Service DNS name NAME.NAMESPACE.svc.cluster.local")
            name, ns = m.group(1), m.group(2)
            if namespace and ns != namespace:
                return f"namespace {ns}, kustomization deploys into {namespace}"
            if name not in services:
                return f"no Service named {name}"
            svc, binary, ports = services[name]
            if port not in ports:
                return f"Service {name} has no port {port}"
            if worker in HEADLESS and svc["spec"].get("clusterIP") != "None":
                return (f"Service {name} is not headless (clusterIP: None): one connection "
                        f"would pin one pod")
            return binary

        for _, inv, _, _ in deployments.values():
            if inv.service == "gateway":
                self._check_worker_targets(inv, resolve)

        hpa_targets = set()
        for f, hpa in self.d.docs("HorizontalPodAutoscaler"):
            ref = hpa["spec"]["scaleTargetRef"]
            if ref.get("kind") != "Deployment" or ref.get("name") not in deployments:
                self.error(f"{f} HPA {hpa['metadata']['name']}: targets {ref}, not a Deployment "
                           f"here")
                continue
            hpa_targets.add(deployments[ref["name"]][1].service)
            if hpa["spec"].get("minReplicas", 1) > hpa["spec"]["maxReplicas"]:
                self.error(f"{f} HPA {hpa['metadata']['name']}: minReplicas > maxReplicas")
        for s in HEADLESS:
            if s not in hpa_targets:
                self.error(f"deploy/k8s: no HorizontalPodAutoscaler for the {s}")

    def _check_container(self, f, name, inv, c, tpl):
        where = f"{f} {name}/{c['name']}"
        listen, metrics = self.ports[inv.service], self.metrics_ports[inv.service]
        cports = {p["containerPort"] for p in c.get("ports", [])}
        if cports != {listen, metrics}:
            self.error(f"{where}: containerPorts {sorted(cports)}, the service serves "
                       f"{listen} and {metrics}")
        for probe in ("readinessProbe", "livenessProbe"):
            if probe not in c:
                self.error(f"{where}: no {probe}")
        for probe in ("readinessProbe", "livenessProbe", "startupProbe"):
            p = c.get(probe)
            if p is None:
                continue
            if "grpc" not in p:
                self.error(f"{where}: {probe} must be a gRPC health probe")
            elif p["grpc"].get("port") != listen:
                self.error(f"{where}: {probe} asks port {p['grpc'].get('port')}, the service "
                           f"listens on {listen}")
        ann = tpl["metadata"].get("annotations", {})
        if str(ann.get("prometheus.io/port")) != str(metrics):
            self.error(f"{where}: prometheus.io/port annotation {ann.get('prometheus.io/port')}, "
                       f"metrics are on {metrics}")
        res = c.get("resources", {})
        for part in ("requests", "limits"):
            for r in ("cpu", "memory"):
                if r not in res.get(part, {}):
                    self.error(f"{where}: resources.{part}.{r} missing")
        sc = c.get("securityContext", {})
        if sc.get("readOnlyRootFilesystem") is not True:
            self.error(f"{where}: readOnlyRootFilesystem must be true")
        if sc.get("allowPrivilegeEscalation") is not False:
            self.error(f"{where}: allowPrivilegeEscalation must be false")
        if "ALL" not in (sc.get("capabilities", {}).get("drop") or []):
            self.error(f"{where}: capabilities.drop must include ALL")
        image = c.get("image", "")
        compose_images = {s.get("image") for s in self.d.compose["services"].values()
                          if str(s.get("image", "")).startswith("negrasp")}
        if image not in compose_images:
            self.error(f"{where}: image {image}, compose builds {sorted(compose_images)}")

    # -- rendered kustomizations ------------------------------------------------------------

    def check_rendered(self):
        """The base and both overlays rendered by `kubectl kustomize`, checked as applied."""
        kubectl = shutil.which("kubectl")
        todo = {}  # name -> (rel, cache key)
        for name, rel in KUSTOMIZATIONS.items():
            if not os.path.exists(os.path.join(self.d.root, rel, "kustomization.yaml")):
                self.error(f"{rel}: no kustomization.yaml")
            elif kubectl is None:
                self._check_kustomization_files(rel)
            else:
                todo[name] = (rel, tree_digest(self.d.root, [KUSTOMIZATIONS["base"], rel]))
        if kubectl is None:
            self.bins.notes.append("kubectl missing: overlays checked as YAML files, not rendered")
            return
        # Renders not cached yet run side by side (the mutation test changes one file a time).
        running = {key: subprocess.Popen([kubectl, "kustomize", os.path.join(self.d.root, rel)],
                                         stdout=subprocess.PIPE, stderr=subprocess.PIPE)
                   for rel, key in todo.values() if key not in RENDERS}
        for key, proc in running.items():
            stdout, stderr = proc.communicate(timeout=120)
            docs = [d for d in yaml.load_all(stdout.decode(), Loader=YAML_LOADER) if d] \
                if proc.returncode == 0 else None
            RENDERS[key] = (docs, stderr.decode())
        for name, (rel, key) in todo.items():
            docs, stderr = RENDERS[key]
            if docs is None:
                self.error(f"kubectl kustomize {rel}: {stderr[-500:]}")
            else:
                self._check_render(name, rel, docs)

    def _check_kustomization_files(self, rel):
        with open(os.path.join(self.d.root, rel, "kustomization.yaml")) as f:
            kust = yaml.safe_load(f)
        for r in kust.get("resources", []):
            if not os.path.exists(os.path.join(self.d.root, rel, r)):
                self.error(f"{rel}: resource {r} does not exist")

    def _check_render(self, name, rel, docs):
        where = f"kubectl kustomize {rel}"
        deps = [d for d in docs if d["kind"] == "Deployment"]
        pods = {d["metadata"]["name"]: d["spec"]["template"] for d in deps}

        def selects(selector, labels):
            ml = (selector or {}).get("matchLabels", {})
            return bool(ml) and all(labels.get(k) == v for k, v in ml.items())

        pdbs = [d for d in docs if d["kind"] == "PodDisruptionBudget"]
        for dep, tpl in pods.items():
            labels = tpl["metadata"].get("labels", {})
            if not any(selects(p["spec"].get("selector"), labels) for p in pdbs):
                self.error(f"{where}: no PodDisruptionBudget selects {dep}")
            spread = tpl["spec"].get("topologySpreadConstraints", [])
            if not any(selects(t.get("labelSelector"), labels) for t in spread):
                self.error(f"{where}: {dep} has no topologySpreadConstraints over its own pods")
        self._check_network_policies(where, docs, pods)

        containers = {}  # deployment -> (Invocation, container, pod spec)
        for dep in deps:
            spec = dep["spec"]["template"]["spec"]
            c = spec["containers"][0]
            argv = (split_command(c.get("command")) or []) + [str(a) for a in c.get("args", [])]
            inv = Invocation(f"{where} {dep['metadata']['name']}", argv)
            containers[dep["metadata"]["name"]] = (inv, c, spec)
            probes = [inv]
            for probe in ("startupProbe", "readinessProbe", "livenessProbe"):
                cmd = (c.get(probe) or {}).get("exec", {}).get("command")
                if cmd:
                    probes.append(Invocation(f"{where} {dep['metadata']['name']} {probe}", cmd))
            for p in probes:
                accepted = self.bins.flags(p.binary)
                for a in p.args:
                    flag = a[2:].partition("=")[0] if a.startswith("--") else None
                    if flag and accepted is not None and flag not in accepted:
                        self.error(f"{p.origin}: {p.binary} has no flag --{flag}")
        tls_args = {n: [a for a in inv.args if a.startswith(("--tls_", "--upstream_"))]
                    for n, (inv, _, _) in containers.items()}
        hpas = [d for d in docs if d["kind"] == "HorizontalPodAutoscaler"]
        if name == "dev":
            for dep in deps:
                if dep["spec"].get("replicas", 1) > 1:
                    self.error(f"{where}: {dep['metadata']['name']} has "
                               f"{dep['spec']['replicas']} replicas; dev runs one")
            for h in hpas:
                if h["spec"]["maxReplicas"] > 1:
                    self.error(f"{where}: HPA {h['metadata']['name']} maxReplicas "
                               f"{h['spec']['maxReplicas']}; dev runs one")
            for n, args in tls_args.items():
                if args:
                    self.error(f"{where}: {n} has TLS flags {args}; dev is plaintext")
        if name == "prod":
            self._check_prod(where, docs, containers)

    def _check_network_policies(self, where, docs, pods):
        policies = [d for d in docs if d["kind"] == "NetworkPolicy"]
        if not any(p["spec"].get("podSelector") == {} and "Ingress" in
                   p["spec"].get("policyTypes", []) and not p["spec"].get("ingress")
                   for p in policies):
            self.error(f"{where}: no default-deny ingress NetworkPolicy")
        gateway_labels = pods.get("negrasp-gateway", {}).get("metadata", {}).get("labels", {})
        for dep, tpl in pods.items():
            svc = dep[len("negrasp-"):]
            if svc not in WORKERS:
                continue
            labels = tpl["metadata"].get("labels", {})
            rules = [r for p in policies
                     if all(labels.get(k) == v for k, v in
                            p["spec"].get("podSelector", {}).get("matchLabels", {}).items())
                     and p["spec"].get("podSelector", {}).get("matchLabels")
                     for r in p["spec"].get("ingress", [])]
            for port, who in ((self.ports[svc], "gateway"),
                              (self.metrics_ports[svc], "prometheus")):
                admitting = [r for r in rules
                             if not r.get("ports") or any(p.get("port") == port
                                                          for p in r["ports"])]
                if not admitting:
                    self.error(f"{where}: no NetworkPolicy admits the {who} to {dep}'s port {port}")
                for r in admitting:
                    peers = r.get("from") or [{}]
                    for peer in peers:
                        ml = peer.get("podSelector", {}).get("matchLabels", {})
                        ok = (ml and all(gateway_labels.get(k) == v for k, v in ml.items())
                              and "namespaceSelector" not in peer) if who == "gateway" else \
                            ml.get("app.kubernetes.io/name") == "prometheus"
                        if not ok:
                            self.error(f"{where}: {dep}'s port {port} admits {peer or 'anyone'}, "
                                       f"not only the {who}")

    def _check_prod(self, where, docs, containers):
        writes = {d["spec"]["secretName"] for d in docs if d["kind"] == "Certificate"}
        for n, (inv, c, spec) in containers.items():
            image = c.get("image", "")
            if image.endswith(":latest") or not re.search(r"(:[\w.-]+|@sha256:[0-9a-f]{64})$",
                                                          image.split("/")[-1]):
                self.error(f"{where}: {n} runs image {image}; prod pins a version tag or digest")
            want = ["tls_cert", "tls_key"] + (["upstream_ca", "upstream_cert", "upstream_key"]
                                              if n == "negrasp-gateway" else ["tls_client_ca"])
            secrets = {v["name"]: v["secret"]["secretName"] for v in spec.get("volumes", [])
                       if "secret" in v}
            mounts = {m["mountPath"].rstrip("/") + "/": m["name"]
                      for m in c.get("volumeMounts", [])}
            for flag in want:
                value = inv.flag(flag)
                if not value:
                    self.error(f"{where}: {n} lacks --{flag}; prod is mutual TLS")
                    continue
                mount = next((m for m in mounts if value.startswith(m)), None)
                if mount is None or mounts[mount] not in secrets:
                    self.error(f"{where}: {n} --{flag}={value} is not on a mounted Secret")
                elif secrets[mounts[mount]] not in writes:
                    self.error(f"{where}: {n} mounts Secret {secrets[mounts[mount]]}, which no "
                               f"Certificate writes")
            for probe in ("readinessProbe", "livenessProbe"):
                if "grpc" in (c.get(probe) or {}):
                    self.error(f"{where}: {n} {probe} is a grpc probe, which speaks no TLS")
        monitors = [d for d in docs if d["kind"] == "ServiceMonitor"]
        services = [d for d in docs if d["kind"] == "Service" and
                    any(p.get("name") == "metrics" for p in d["spec"].get("ports", []))]
        for svc in services:
            labels = svc["metadata"].get("labels", {})
            if not any(all(labels.get(k) == v for k, v in
                           m["spec"]["selector"].get("matchLabels", {}).items()) and
                       any(e.get("port") == "metrics" for e in m["spec"].get("endpoints", []))
                       for m in monitors):
                self.error(f"{where}: no ServiceMonitor scrapes Service "
                           f"{svc['metadata']['name']}'s metrics port")
