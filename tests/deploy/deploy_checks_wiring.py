"""Checks of flags, ports and service wiring in compose, the Dockerfile and Prometheus.

Part of deploy_config_test.py's Checker (each check appends problems with self.error).
"""

import json
import os
import re
import shlex

from deploy_files import (SERVICES, WORKERS, HEALTHCHECK_SCRIPT, HEALTHCHECK_SOURCE,
                          cli_subcommands, eval_subcommands, Invocation, split_command, port_of,
                          host_of, healthcheck_argv)


class WiringChecks:
    """Every invocation's flags, the services' ports, compose and Prometheus."""

    # -- invocations ------------------------------------------------------------------------

    def collect_invocations(self):
        for name, svc in (self.d.compose.get("services") or {}).items():
            argv = split_command(svc.get("command"))
            if argv and argv[0].startswith("negrasp-"):
                self.invocations.append(Invocation(f"compose {name} command", argv))
            test = (svc.get("healthcheck") or {}).get("test")
            if isinstance(test, list) and test and test[0] in ("CMD", "CMD-SHELL"):
                hc = test[1:] if test[0] == "CMD" else shlex.split(test[1].split("||")[0])
                if hc and hc[0].startswith("negrasp-"):
                    self.invocations.append(Invocation(f"compose {name} healthcheck", hc))
        for f, dep in self.d.docs("Deployment"):
            spec = dep["spec"]["template"]["spec"]
            mounts_by_volume = {}
            for v in spec.get("volumes", []):
                if "configMap" in v:
                    mounts_by_volume[v["name"]] = v["configMap"]["name"]
            for c in spec.get("containers", []):
                argv = split_command(c.get("command")) or []
                argv = argv + [str(a) for a in c.get("args", [])]
                if not argv or not argv[0].startswith("negrasp-"):
                    continue
                inv = Invocation(f"{f} {dep['metadata']['name']}/{c['name']}", argv)
                inv.args += self._flagfile_flags(inv, c, mounts_by_volume)
                self.invocations.append(inv)
        for f, job in self.d.eval_docs:
            if job.get("kind") != "Job":
                continue
            for c in job["spec"]["template"]["spec"].get("containers", []):
                argv = (split_command(c.get("command")) or []) + [str(a) for a in c.get("args", [])]
                if argv and argv[0].startswith("negrasp-"):
                    self.invocations.append(
                        Invocation(f"{f} {job['metadata']['name']}/{c['name']}", argv))
        for stage in self.d.dockerfile[-1:]:
            for word, rest in stage["lines"]:
                if word == "CMD" and rest.startswith("["):
                    argv = json.loads(rest)
                    if argv and argv[0].startswith("negrasp-"):
                        self.invocations.append(Invocation("Dockerfile CMD", argv))
                if word == "HEALTHCHECK":
                    argv = healthcheck_argv(rest)
                    if argv and argv[0] == HEALTHCHECK_SCRIPT:
                        argv = self._healthcheck_script_argv()
                    if argv:
                        self.invocations.append(Invocation("Dockerfile HEALTHCHECK", argv))
        for i, (name, argv) in enumerate(self.d.readme_docker_runs()):
            if argv and argv[0].startswith("negrasp-"):
                inv = Invocation(f"deploy/README.md docker run #{i + 1}", argv)
                inv.container_name = name
                self.invocations.append(inv)

    def _healthcheck_script_argv(self):
        """The negrasp-cli command deploy/docker/healthcheck.sh execs."""
        if not os.path.exists(self.d.healthcheck_path):
            self.error(f"Dockerfile: HEALTHCHECK runs {HEALTHCHECK_SCRIPT}, but "
                       f"{HEALTHCHECK_SOURCE} does not exist")
            return None
        with open(self.d.healthcheck_path) as f:
            m = re.search(r"^exec (negrasp-cli .*)$", f.read(), flags=re.M)
        if not m:
            self.error(f"{HEALTHCHECK_SOURCE}: no `exec negrasp-cli ...` line")
            return None
        return shlex.split(m.group(1))

    def _flagfile_flags(self, inv, container, cm_by_volume):
        """Flags from --flagfile=... files that come from a mounted ConfigMap."""
        value = inv.flag("flagfile")
        if not value:
            return []
        flags = []
        for path in value.split(","):
            found = False
            for m in container.get("volumeMounts", []):
                mount = m["mountPath"].rstrip("/") + "/"
                if path.startswith(mount) and m["name"] in cm_by_volume:
                    data = self.d.configmap_data(cm_by_volume[m["name"]])
                    key = path[len(mount):]
                    if data is None:
                        self.error(f"{inv.origin}: ConfigMap {cm_by_volume[m['name']]} not found")
                    elif key not in data:
                        self.error(f"{inv.origin}: --flagfile {path}: no key '{key}' in "
                                   f"ConfigMap {cm_by_volume[m['name']]}")
                    else:
                        for line in data[key].splitlines():
                            line = line.strip()
                            if line and not line.startswith("#"):
                                flags.append(line)
                    found = True
            if not found:
                self.error(f"{inv.origin}: --flagfile {path} is not on a mounted ConfigMap")
        return flags

    # -- flags ------------------------------------------------------------------------------

    def check_flags(self):
        subcommands = cli_subcommands(self.source_root)
        eval_commands = eval_subcommands(self.source_root)
        for inv in self.invocations:
            accepted = self.bins.flags(inv.binary)
            if accepted is None:
                self.error(f"{inv.origin}: runs {inv.binary}, which is not in {self.bins.bin_dir}")
                continue
            positional = [a for a in inv.args if not a.startswith("-")]
            if inv.binary == "negrasp-cli":
                if not positional or positional[0] not in subcommands:
                    self.error(f"{inv.origin}: negrasp-cli needs a subcommand of "
                               f"{sorted(subcommands)}, got {positional[:1]}")
            elif inv.binary == "negrasp-eval":
                if not positional or positional[0] not in eval_commands:
                    self.error(f"{inv.origin}: negrasp-eval needs a subcommand of "
                               f"{sorted(eval_commands)}, got {positional[:1]}")
                elif positional[1:]:
                    self.error(f"{inv.origin}: unexpected positional arguments {positional[1:]}")
            elif positional:
                self.error(f"{inv.origin}: unexpected positional arguments {positional}")
            for a in inv.args:
                if not a.startswith("-"):
                    continue
                if not a.startswith("--"):
                    self.error(f"{inv.origin}: '{a}': absl flags take two dashes")
                    continue
                name = a[2:].partition("=")[0]
                if name in accepted:
                    continue
                if name.startswith("no") and name[2:] in accepted and "=" not in a:
                    continue
                self.error(f"{inv.origin}: {inv.binary} has no flag --{name}")

    # -- ports ------------------------------------------------------------------------------

    def check_service_ports(self):
        for inv in self.invocations:
            svc = inv.service
            if svc is None:
                continue
            listen = inv.flag("listen")
            metrics = inv.flag("metrics_listen")
            if listen is None or metrics is None:
                self.error(f"{inv.origin}: needs both --listen and --metrics_listen")
                continue
            if port_of(listen) != self.ports[svc]:
                self.error(f"{inv.origin}: --listen={listen}, expected port {self.ports[svc]} "
                           f"(deploy/local.conf)")
            if port_of(metrics) != self.metrics_ports[svc]:
                self.error(f"{inv.origin}: --metrics_listen={metrics}, expected port "
                           f"{self.metrics_ports[svc]} (port + METRICS_OFFSET)")
            for flag, value in (("listen", listen), ("metrics_listen", metrics)):
                if host_of(value) not in ("0.0.0.0", "[::]"):
                    self.error(f"{inv.origin}: --{flag}={value} is unreachable from other "
                               f"containers; listen on 0.0.0.0")

    def _compose_services(self):
        """compose name -> (Invocation of its command, compose dict) for negrasp services."""
        out = {}
        for inv in self.invocations:
            m = re.match(r"compose (\S+) command$", inv.origin)
            if m:
                out[m.group(1)] = (inv, self.d.compose["services"][m.group(1)])
        return out

    def _check_worker_targets(self, gateway, resolve):
        """gateway: Invocation; resolve(host, port) -> binary there or an error string."""
        for w in WORKERS:
            target = gateway.flag(w)
            if target is None:
                self.error(f"{gateway.origin}: no --{w} target (the default is loopback)")
                continue
            m = re.match(r"^dns:///([^:/]+):(\d+)$", target)
            if not m:
                self.error(f"{gateway.origin}: --{w}={target}: expected dns:///NAME:PORT so "
                           f"every replica is balanced")
                continue
            host, port = m.group(1), int(m.group(2))
            if port != self.ports[w]:
                self.error(f"{gateway.origin}: --{w}={target}: port {port}, the {w} listens "
                           f"on {self.ports[w]}")
            where = resolve(w, host, port)
            if where != f"negrasp-{w}":
                self.error(f"{gateway.origin}: --{w}={target}: {where}")

    def check_compose(self):
        services = self._compose_services()
        running = {inv.service for inv, _ in services.values()}
        for s in SERVICES:
            if s not in running:
                self.error(f"compose: no service runs negrasp-{s}")
        for name, (inv, svc) in services.items():
            if inv.service is None:
                continue
            listen = self.ports[inv.service]
            metrics = self.metrics_ports[inv.service]
            if svc.get("read_only") is not True:
                self.error(f"compose {name}: read_only must be true")
            user = str(svc.get("user", ""))
            if not user or user.split(":")[0] in ("0", "root"):
                self.error(f"compose {name}: user must be a non-root uid, got '{user}'")
            if "ALL" not in (svc.get("cap_drop") or []):
                self.error(f"compose {name}: cap_drop must include ALL")
            if not any(str(t).startswith("/tmp") for t in (svc.get("tmpfs") or [])):
                self.error(f"compose {name}: read-only root needs a tmpfs on /tmp")
            for e in svc.get("expose", []) or []:
                if int(str(e).split("/")[0]) not in (listen, metrics):
                    self.error(f"compose {name}: exposes {e}, serves {listen} and {metrics}")
            for p in svc.get("ports", []) or []:
                container_port = int(str(p).split("/")[0].rsplit(":", 1)[-1])
                if container_port not in (listen, metrics):
                    self.error(f"compose {name}: publishes container port {container_port}, "
                               f"serves {listen} and {metrics}")
            hc = [i for i in self.invocations if i.origin == f"compose {name} healthcheck"]
            if not hc:
                self.error(f"compose {name}: no negrasp-cli healthcheck")
            for h in hc:
                if port_of(h.flag("target")) != listen:
                    self.error(f"compose {name}: healthcheck --target={h.flag('target')}, the "
                               f"service listens on {listen}")

        def resolve(worker, host, port):
            if host not in services:
                return f"no compose service named '{host}'"
            inv = services[host][0]
            if port_of(inv.flag("listen")) != port:
                return f"compose service {host} listens on {inv.flag('listen')}"
            return inv.binary

        for name, (inv, _) in services.items():
            if inv.service == "gateway":
                self._check_worker_targets(inv, resolve)
        # The image's default command and the README's gateway runs find the workers by the
        # compose names too.
        for inv in self.invocations:
            if inv.service == "gateway" and (inv.origin == "Dockerfile CMD" or
                                             inv.origin.startswith("deploy/README.md")):
                self._check_worker_targets(inv, resolve)
        depends = (self.d.compose["services"].get(
            next((n for n, (i, _) in services.items() if i.service == "gateway"), ""), {})
            .get("depends_on") or {})
        for n, (i, _) in services.items():
            if i.service in WORKERS and n not in depends:
                self.error(f"compose gateway: depends_on lacks {n}")

    def check_prometheus(self):
        services = self._compose_services()
        scraped = {}
        for job in self.d.prometheus.get("scrape_configs", []):
            targets = []
            for sd in job.get("dns_sd_configs", []) or []:
                for n in sd.get("names", []):
                    targets.append((n, int(sd.get("port", 0))))
            for sc in job.get("static_configs", []) or []:
                for t in sc.get("targets", []):
                    targets.append((host_of(t), port_of(t)))
            for host, port in targets:
                if host in ("localhost", "127.0.0.1") and job["job_name"] == "prometheus":
                    continue
                if host not in services:
                    self.error(f"prometheus job {job['job_name']}: target {host}:{port} is not a "
                               f"compose service")
                    continue
                inv = services[host][0]
                want = self.metrics_ports.get(inv.service)
                if port != want or port_of(inv.flag("metrics_listen")) != port:
                    self.error(f"prometheus job {job['job_name']}: scrapes {host}:{port}, "
                               f"{host} serves metrics on {inv.flag('metrics_listen')}")
                if job.get("metrics_path", "/metrics") != "/metrics":
                    self.error(f"prometheus job {job['job_name']}: metrics_path must be /metrics")
                scraped[host] = True
        for name, (inv, _) in services.items():
            if inv.service and name not in scraped:
                self.error(f"prometheus: compose service {name} is not scraped")
