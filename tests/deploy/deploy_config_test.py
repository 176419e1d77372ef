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

  deploy_config_test.py --bin build/bin --root . [--allow_missing negrasp-physics,...]
"""
import argparse
import glob
import json
import os
import posixpath
import re
import shlex
import shutil
import subprocess
import sys
import tempfile
import unittest

import yaml

SERVICES = ("gateway", "parser", "grounding", "sampler", "physics")
WORKERS = ("parser", "grounding", "sampler", "physics")
# Workers the gateway must reach through a headless Service (client-side balancing).
HEADLESS = ("sampler", "physics")
ABSL_BUILTIN_FLAGS = {"flagfile", "fromenv", "tryfromenv", "undefok", "help", "helpfull",
                      "helpshort", "helppackage", "version", "only_check_args"}
# Libraries every Debian image has (bookworm-slim included): no need to list their packages.
BASE_PACKAGES = {"libc6", "libstdc++6", "libgcc-s1", "zlib1g"}
K8S_FLAGFILE_DIR_KEY = "flagfile"
# The image's HEALTHCHECK command: deploy/docker/healthcheck.sh, copied to this name.
HEALTHCHECK_SCRIPT = "negrasp-healthcheck"
HEALTHCHECK_SOURCE = os.path.join("deploy", "docker", "healthcheck.sh")
# Runtime packages no shipped binary links directly, each with the reason it is installed.
RUNTIME_NOT_LINKED = {
    "ca-certificates": "TLS roots for an LLM endpoint or workers",
    "libopenblas0-openmp": "libtorch's BLAS (libblas.so.3/liblapack.so.3 alternatives)",
}
# The batch evaluation's kustomizations (rendered and checked apart from the stack's) and the
# annotation the Job controller sets to a pod's completion index.
EVAL_KUSTOMIZATIONS = {"eval": os.path.join("deploy", "k8s", "eval"),
                       "eval-merge": os.path.join("deploy", "k8s", "eval", "merge")}
COMPLETION_INDEX_FIELD = "metadata.annotations['batch.kubernetes.io/job-completion-index']"
# Kustomizations rendered and checked: the base and the two overlays.
KUSTOMIZATIONS = {"base": os.path.join("deploy", "k8s"),
                  "dev": os.path.join("deploy", "k8s-overlays", "dev"),
                  "prod": os.path.join("deploy", "k8s-overlays", "prod")}
DASHBOARD_CONFIGMAP = "negrasp-grafana-dashboard"
OCI_LABELS = ("org.opencontainers.image.title", "org.opencontainers.image.version",
              "org.opencontainers.image.revision", "org.opencontainers.image.description")

ARGS = None  # set in main()
# libyaml's parser when PyYAML has it (Debian's python3-yaml does): the mutation test parses
# every file and render dozens of times.
YAML_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
_HELP_FLAGS = {}  # binary name -> flags from --helpfull, shared by every check


# ----------------------------------------------------------------------------------------------
# What the binaries and sources accept.

class Binaries:
    """Flags of each binary: parsed from `--helpfull`, or from the sources when not built."""

    def __init__(self, bin_dir, source_root, allow_missing=()):
        self.bin_dir = bin_dir
        self.source_root = source_root
        self.allow_missing = set(allow_missing)
        self._flags = {}
        self.notes = []

    def exists(self, name):
        return os.access(os.path.join(self.bin_dir, name), os.X_OK)

    def flags(self, name):
        """Set of flag names `name` accepts, or None when it is unknown (not built, not allowed)."""
        if name in self._flags:
            return self._flags[name]
        if name in _HELP_FLAGS:
            self._flags[name] = _HELP_FLAGS[name]
            return _HELP_FLAGS[name]
        path = os.path.join(self.bin_dir, name)
        flags = None
        if os.access(path, os.X_OK):
            out = subprocess.run([path, "--helpfull"], stdout=subprocess.PIPE,
                                 stderr=subprocess.STDOUT, timeout=60).stdout.decode(errors="replace")
            flags = set(re.findall(r"^\s+--([A-Za-z0-9_]+) \(", out, flags=re.M))
            if not flags:
                raise AssertionError(f"{name} --helpfull listed no flags:\n{out[:2000]}")
            flags |= ABSL_BUILTIN_FLAGS
            _HELP_FLAGS[name] = flags
        elif name in self.allow_missing:
            flags = self._flags_from_sources(name)
            self.notes.append(f"{name} is not built: its flags were read from the sources")
        self._flags[name] = flags
        return flags

    def _flags_from_sources(self, name):
        short = name[len("negrasp-"):]
        folders = [os.path.join(self.source_root, "services", short),
                   os.path.join(self.source_root, "clients", short),
                   os.path.join(self.source_root, "tools", short),
                   os.path.join(self.source_root, "common", "rpc")]
        flags = set(ABSL_BUILTIN_FLAGS)
        for folder in folders:
            for path in glob.glob(os.path.join(folder, "*.cc")):
                with open(path, errors="replace") as f:
                    flags |= set(re.findall(r"ABSL_FLAG\(\s*[\w:<>]+\s*,\s*(\w+)\s*,", f.read()))
        return flags


def registered_metric_names(source_root):
    """Every `negrasp_*` metric name registered in the C++ sources (`.Name("...")`)."""
    names = set()
    for top in ("common", "services", "clients", "tools"):
        for path in glob.glob(os.path.join(source_root, top, "**", "*.cc"), recursive=True):
            with open(path, errors="replace") as f:
                names |= set(re.findall(r'\.Name\(\s*"(negrasp_[a-z0-9_]+)"', f.read()))
    return names


def cli_subcommands(source_root):
    with open(os.path.join(source_root, "clients", "cli", "main.cc"), errors="replace") as f:
        return set(re.findall(r"^//\s+negrasp-cli (\w+)", f.read(), flags=re.M))


def eval_subcommands(source_root):
    with open(os.path.join(source_root, "tools", "eval", "eval_main.cc"), errors="replace") as f:
        return set(re.findall(r"^//\s+negrasp-eval (\w+)", f.read(), flags=re.M))


def read_local_conf(root):
    conf = {}
    with open(os.path.join(root, "deploy", "local.conf")) as f:
        for line in f:
            m = re.match(r"^\s*([A-Z_]+)=\"?([^\"#]*)\"?", line)
            if m:
                conf[m.group(1)] = m.group(2).strip()
    ports = {s: int(conf[f"{s.upper()}_PORT"]) for s in SERVICES}
    offset = int(conf["METRICS_OFFSET"])
    return ports, {s: p + offset for s, p in ports.items()}


_LIBRARY_PACKAGES = {}
_INSTALLED_DEPENDS = None
_HEALTHCHECK_RUNS = {}  # (script, argv) -> output of the image health check
_RENDERS = {}  # digest of the kustomization's files -> (documents or None, stderr)



def _tree_digest(root, folders):
    """A key for a render: the contents of every file under `folders` (relative to root)."""
    import hashlib
    h = hashlib.sha256()
    for folder in folders:
        h.update(folder.encode())
        top = os.path.join(root, folder)
        # The batch evaluation renders apart from the stack: its files do not key the base's.
        skip = os.path.join(root, EVAL_KUSTOMIZATIONS["eval"]) + os.sep
        if folder.startswith(EVAL_KUSTOMIZATIONS["eval"]):
            skip = None
        for path in sorted(glob.glob(os.path.join(top, "**", "*"), recursive=True)):
            if skip and path.startswith(skip):
                continue
            if os.path.isfile(path):
                h.update(os.path.relpath(path, top).encode())
                with open(path, "rb") as f:
                    h.update(f.read())
    return h.hexdigest()


def dependency_closure(packages):
    """`packages` plus everything they depend on (Depends, Pre-Depends; every alternative),
    from the local dpkg database: apt installs these with them in the image."""
    global _INSTALLED_DEPENDS
    if _INSTALLED_DEPENDS is None:
        out = subprocess.run(["dpkg-query", "-W", "-f=${Package}\t${Depends}, ${Pre-Depends}\n"],
                             stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
                             timeout=60).stdout.decode()
        _INSTALLED_DEPENDS = {}
        for line in out.splitlines():
            name, _, deps = line.partition("\t")
            names = set()
            for alt in re.split(r"[,|]", deps):
                alt = re.sub(r"\(.*?\)|:\w+", "", alt).strip()
                if alt:
                    names.add(alt)
            _INSTALLED_DEPENDS.setdefault(name, set()).update(names)
    seen, todo = set(), list(packages)
    while todo:
        p = todo.pop()
        if p in seen:
            continue
        seen.add(p)
        todo.extend(_INSTALLED_DEPENDS.get(p, ()))
    return seen



def library_packages(binary):
    """{NEEDED library of `binary`: set of Debian packages shipping it} (cached per binary)."""
    if binary in _LIBRARY_PACKAGES:
        return _LIBRARY_PACKAGES[binary]
    result = {}
    if os.access(binary, os.X_OK):
        out = subprocess.run(["readelf", "-d", binary], stdout=subprocess.PIPE,
                             timeout=60).stdout.decode()
        needed = re.findall(r"\(NEEDED\)\s+Shared library: \[([^\]]+)\]", out)
        resolved = {}
        out = subprocess.run(["ldd", binary], stdout=subprocess.PIPE, timeout=60).stdout.decode()
        for lib, path in re.findall(r"^\s*(\S+) => (/\S+)", out, flags=re.M):
            # Debian registers files under /usr (merged /usr): ask for both spellings.
            real = os.path.join(os.path.realpath(os.path.dirname(path)), lib)
            resolved[lib] = {path, real}
        paths = sorted({p for lib in needed for p in resolved.get(lib, ())})
        owners = {}
        if paths:
            out = subprocess.run(["dpkg", "-S"] + paths, stdout=subprocess.PIPE,
                                 stderr=subprocess.DEVNULL, timeout=120).stdout.decode()
            for line in out.splitlines():
                m = re.match(r"^(.+): (/\S+)$", line)
                if m:
                    for p in m.group(1).split(", "):
                        owners.setdefault(m.group(2), set()).add(p.split(":")[0])
        for lib in needed:
            found = set()
            for p in resolved.get(lib, ()):
                found |= owners.get(p, set())
            result[lib] = {o for o in found if not o.endswith("-dev") and o != "libc6-i386"}
    _LIBRARY_PACKAGES[binary] = result
    return result


# ----------------------------------------------------------------------------------------------
# Reading the deployment files.

class Invocation:
    """One command line a deployment file runs: origin (for messages), binary, arguments."""

    def __init__(self, origin, argv):
        self.origin = origin
        self.binary = os.path.basename(argv[0])
        self.args = list(argv[1:])

    def flag(self, name):
        for a in self.args:
            if a.startswith("--"):
                key, _, value = a[2:].partition("=")
                if key == name:
                    return value
        return None

    @property
    def service(self):
        short = self.binary[len("negrasp-"):]
        return short if short in SERVICES else None


def split_command(cmd):
    if cmd is None:
        return None
    if isinstance(cmd, str):
        return shlex.split(cmd)
    return [str(c) for c in cmd]


def port_of(address):
    m = re.search(r":(\d+)$", address or "")
    return int(m.group(1)) if m else None


def host_of(address):
    return (address or "").rsplit(":", 1)[0]


def parse_dockerfile(path):
    """Stages: list of {'from', 'name', 'lines'} with continuation lines joined."""
    with open(path) as f:
        text = f.read()
    text = re.sub(r"\\\n", " ", text)
    stages = []
    for line in text.splitlines():
        line = line.strip()
        if not line or line.startswith("#"):
            continue
        word, _, rest = line.partition(" ")
        word = word.upper()
        if word == "FROM":
            m = re.match(r"(\S+)(?:\s+AS\s+(\S+))?", rest, flags=re.I)
            stages.append({"from": m.group(1), "name": m.group(2), "lines": []})
        elif stages:
            stages[-1]["lines"].append((word, rest.strip()))
    return stages


def healthcheck_argv(rest):
    """HEALTHCHECK [options] CMD ... -> argv of the command (shell form, `|| exit 1` dropped)."""
    m = re.search(r"\bCMD\s+(.*)$", rest)
    if not m:
        return None
    cmd = m.group(1).strip()
    if cmd.startswith("["):
        return json.loads(cmd)
    cmd = cmd.split("||")[0]
    return shlex.split(cmd)


class Deployment:
    """Everything the checks need, read from a root holding Dockerfile and deploy/."""

    def __init__(self, root):
        self.root = root
        self.compose = self._yaml(os.path.join("deploy", "compose.yaml"))
        self.prometheus = self._yaml(os.path.join("deploy", "prometheus", "prometheus.yml"))
        self.k8s_dir = os.path.join(root, "deploy", "k8s")
        self.k8s_files = sorted(glob.glob(os.path.join(self.k8s_dir, "*.yaml")))
        self.k8s = []  # (file, document)
        for path in self.k8s_files:
            with open(path) as f:
                for doc in yaml.load_all(f, Loader=YAML_LOADER):
                    if doc:
                        self.k8s.append((os.path.basename(path), doc))
        self.eval_docs = []  # (path under deploy/k8s, document) of the batch evaluation
        for path in sorted(glob.glob(os.path.join(self.k8s_dir, "eval", "**", "*.yaml"),
                                     recursive=True)):
            if os.path.basename(path) == "kustomization.yaml":
                continue
            with open(path) as f:
                for doc in yaml.load_all(f, Loader=YAML_LOADER):
                    if doc:
                        self.eval_docs.append((os.path.relpath(path, self.k8s_dir), doc))
        with open(os.path.join(root, "deploy", "grafana", "dashboards", "negrasp.json")) as f:
            self.dashboard = json.load(f)
        self.grafana_datasources = self._yaml(
            os.path.join("deploy", "grafana", "provisioning", "datasources", "prometheus.yaml"))
        self.grafana_providers = self._yaml(
            os.path.join("deploy", "grafana", "provisioning", "dashboards", "negrasp.yaml"))
        self.dockerfile = parse_dockerfile(os.path.join(root, "Dockerfile"))
        self.healthcheck_path = os.path.join(root, HEALTHCHECK_SOURCE)
        with open(os.path.join(root, "deploy", "README.md")) as f:
            self.readme = f.read()

    def readme_docker_runs(self):
        """argv after the image of every `docker run ... negrasp:TAG [argv]` in the README's
        code blocks (continuation lines joined), with the --name given; [] = default CMD."""
        runs = []
        for block in re.findall(r"```(?:bash|sh)?\n(.*?)```", self.readme, flags=re.S):
            text = re.sub(r"\\\n", " ", block)
            for line in text.splitlines():
                line = line.split(" #")[0].strip()
                if not line.startswith("docker run"):
                    continue
                words = shlex.split(line)
                image = next((i for i, w in enumerate(words) if w.startswith("negrasp:")), None)
                if image is None:
                    continue
                name = None
                for i, w in enumerate(words[:image]):
                    if w == "--name" and i + 1 < image:
                        name = words[i + 1]
                    elif w.startswith("--name="):
                        name = w.split("=", 1)[1]
                runs.append((name, words[image + 1:]))
        return runs

    def _yaml(self, rel):
        with open(os.path.join(self.root, rel)) as f:
            return yaml.load(f, Loader=YAML_LOADER)

    def docs(self, kind):
        return [(f, d) for f, d in self.k8s if d.get("kind") == kind]

    def configmap_data(self, name):
        for _, d in self.docs("ConfigMap"):
            if d["metadata"]["name"] == name:
                return d.get("data", {})
        return None


# ----------------------------------------------------------------------------------------------
# The checks. Each appends human-readable problems to `errors`.

class Checker:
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

    # -- Dockerfile -------------------------------------------------------------------------

    def check_dockerfile(self):
        stages = self.d.dockerfile
        if len(stages) < 2:
            self.error("Dockerfile: expected a multi-stage build (build + runtime)")
            return
        build, runtime = stages[0], stages[-1]
        for s in stages:
            if not s["from"].startswith("debian:bookworm"):
                self.error(f"Dockerfile: stage FROM {s['from']}: expected Debian bookworm")
        build_runs = " ".join(rest for word, rest in build["lines"] if word == "RUN")
        if "install-deps.sh" not in build_runs:
            self.error("Dockerfile: the build stage must run scripts/install-deps.sh")
        built = set(re.findall(r"\b(negrasp-[a-z]+)\b", " ".join(
            re.findall(r"ninja[^&]*", build_runs))))
        copied = set()
        for word, rest in runtime["lines"]:
            if word == "COPY" and "--from=" in rest:
                parts = rest.split()
                dst = parts[-1]
                for src in parts[1:-1]:
                    if src.startswith("--"):
                        continue
                    b = os.path.basename(src)
                    if os.path.basename(dst) == b or dst.endswith("/"):
                        copied.add(b)
        run = {inv.binary for inv in self.invocations}
        run |= {f"negrasp-{s}" for s in SERVICES} | {"negrasp-cli"}
        for b in sorted(run):
            if b not in built:
                self.error(f"Dockerfile: the build stage does not build {b}")
            if b not in copied:
                self.error(f"Dockerfile: the runtime stage does not copy {b}")
        users = [rest for word, rest in runtime["lines"] if word == "USER"]
        if not users or users[-1].split(":")[0] in ("0", "root"):
            self.error(f"Dockerfile: the runtime stage must end as a non-root USER, got {users}")
        compose_users = {str(s.get("user")) for s in self.d.compose["services"].values()
                         if str(s.get("image", "")).startswith("negrasp")}
        if users and compose_users and compose_users != {users[-1]}:
            self.error(f"Dockerfile USER {users[-1]} differs from compose user {compose_users}")
        if not any(w == "HEALTHCHECK" for w, _ in runtime["lines"]):
            self.error("Dockerfile: no HEALTHCHECK")
        env = dict(re.findall(r"(\w+)=(\S+)", " ".join(r for w, r in runtime["lines"]
                                                      if w == "ENV")))
        if "NEGRASP_GRPC_PORT" in env:
            self.error("Dockerfile: ENV NEGRASP_GRPC_PORT pins the health check to one port for "
                       "every service; set it per container, if at all")
        labels = " ".join(r for w, r in runtime["lines"] if w == "LABEL")
        for label in OCI_LABELS:
            if f"{label}=" not in labels:
                self.error(f"Dockerfile: the runtime stage has no LABEL {label}")
        self.check_image_healthcheck(runtime, copied)
        for word, rest in runtime["lines"]:
            if word == "COPY" and "--from=" not in rest:
                src = rest.split()[-2]
                if os.path.exists(os.path.join(self.source_root, src)):
                    continue
                if src.rstrip("/") == "models":
                    # The shipped checkpoint is another folder's deliverable: say so loudly,
                    # but do not fail every deployment check while it is being trained.
                    self.bins.notes.append("models/ is not in the repository: `docker build` "
                                           "would fail at COPY models/")
                else:
                    self.error(f"Dockerfile: COPY {src}: not in the repository")
        # Flags naming files inside the image must name files the image has.
        for inv in self.invocations:
            for a in inv.args:
                value = a.partition("=")[2]
                if value.startswith("/opt/negrasp/models/"):
                    rel = value[len("/opt/negrasp/"):]
                    if not os.path.exists(os.path.join(self.source_root, rel)):
                        self.error(f"{inv.origin}: {a}: {rel} is not in the repository, so "
                                   f"not in the image")

    def check_image_healthcheck(self, runtime, copied):
        """The image's HEALTHCHECK asks the port each container's command listens on: the
        script runs here with each command as its /proc/1/cmdline and a stand-in negrasp-cli."""
        hc = [healthcheck_argv(r) for w, r in runtime["lines"] if w == "HEALTHCHECK"]
        if not hc or not hc[-1] or hc[-1][0] != HEALTHCHECK_SCRIPT:
            return
        installed = any(w == "COPY" and HEALTHCHECK_SOURCE in r and
                        r.split()[-1] == f"/usr/local/bin/{HEALTHCHECK_SCRIPT}"
                        for w, r in runtime["lines"])
        if not installed:
            self.error(f"Dockerfile: the runtime stage does not copy {HEALTHCHECK_SOURCE} to "
                       f"/usr/local/bin/{HEALTHCHECK_SCRIPT}")
        if not os.path.exists(self.d.healthcheck_path) or not shutil.which("sh"):
            return
        with tempfile.TemporaryDirectory() as tmp:
            fake = os.path.join(tmp, "negrasp-cli")
            with open(fake, "w") as f:
                f.write('#!/bin/sh\necho "$@"\n')
            os.chmod(fake, 0o755)
            for inv in self.invocations:
                if inv.service is None or "healthcheck" in inv.origin:
                    continue
                cmdline = os.path.join(tmp, "cmdline")
                with open(cmdline, "wb") as f:
                    f.write(b"\0".join(a.encode() for a in [inv.binary] + inv.args) + b"\0")
                env = {"PATH": tmp + os.pathsep + os.environ.get("PATH", ""),
                       "NEGRASP_CMDLINE": cmdline}
                with open(self.d.healthcheck_path, "rb") as f:
                    key = (f.read(), tuple([inv.binary] + inv.args))
                if key not in _HEALTHCHECK_RUNS:  # the mutation test repeats most runs
                    _HEALTHCHECK_RUNS[key] = subprocess.run(
                        ["sh", self.d.healthcheck_path], env=env, timeout=30,
                        stdout=subprocess.PIPE, stderr=subprocess.STDOUT).stdout
                out = _HEALTHCHECK_RUNS[key]
                asked = re.search(r"--target=\S*:(\d+)", out.decode())
                want = self.ports[inv.service]
                if not asked or int(asked.group(1)) != want:
                    said = asked.group(0) if asked else repr(out.decode())
                    self.error(f"image HEALTHCHECK for {inv.origin}: asks {said}, the service "
                               f"listens on {want}")

    def check_readme_runs(self):
        """`docker run` examples: each worker runs under its compose name (where the image's
        default gateway looks for it), and together they start every service."""
        services = self._compose_services()
        runs = self.d.readme_docker_runs()
        started = {"gateway" for _, argv in runs if not argv}  # the image's default command
        for inv in self.invocations:
            if not inv.origin.startswith("deploy/README.md") or inv.service is None:
                continue
            started.add(inv.service)
            name = getattr(inv, "container_name", None)
            if inv.service in WORKERS:
                want = [n for n, (i, _) in services.items() if i.service == inv.service]
                if name not in want:
                    self.error(f"{inv.origin}: runs negrasp-{inv.service} as --name {name}, the "
                               f"gateway's default target names {want}")
        if runs:
            for s in SERVICES:
                if s not in started:
                    self.error(f"deploy/README.md: the docker run examples never start "
                               f"negrasp-{s}")

    def runtime_packages(self):
        pkgs = set()
        for word, rest in self.d.dockerfile[-1]["lines"]:
            if word == "RUN" and "apt-get install" in rest:
                after = rest.split("apt-get install", 1)[1].split("&&")[0]
                pkgs |= {p for p in after.split() if not p.startswith("-")}
        return pkgs

    def check_runtime_packages(self):
        """Each shared library a built binary NEEDs comes from a package the image installs."""
        if not (shutil.which("readelf") and shutil.which("dpkg-query") and shutil.which("ldd")):
            self.bins.notes.append("readelf/dpkg/ldd missing: runtime packages not checked")
            return
        pkgs = dependency_closure(self.runtime_packages() | BASE_PACKAGES)
        for b in sorted({inv.binary for inv in self.invocations}):
            for lib, owners in library_packages(os.path.join(self.bins.bin_dir, b)).items():
                if lib.startswith("ld-linux"):
                    continue  # the dynamic loader, part of libc6
                if not owners:
                    self.bins.notes.append(f"{b}: {lib}: no Debian package owns it; not checked")
                elif not (owners & pkgs):
                    self.error(f"Dockerfile: runtime stage lacks {sorted(owners)} for {lib} "
                               f"(needed by {b})")
        # The other way round: every package installed is one a shipped binary links (or a
        # listed exception), so nothing unused rides in the image.
        shipped = {f"negrasp-{s}" for s in SERVICES} | {"negrasp-cli"}
        if not all(self.bins.exists(b) for b in shipped):
            self.bins.notes.append("not every shipped binary is built: unused runtime packages "
                                   "not checked")
            return
        linked = set()
        for b in shipped:
            for owners in library_packages(os.path.join(self.bins.bin_dir, b)).values():
                linked |= owners
        for p in sorted(self.runtime_packages()):
            if p not in linked and p not in RUNTIME_NOT_LINKED:
                self.error(f"Dockerfile: the runtime stage installs {p}, which no shipped "
                           f"binary links")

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
                todo[name] = (rel, _tree_digest(self.d.root, [KUSTOMIZATIONS["base"], rel]))
        if kubectl is None:
            self.bins.notes.append("kubectl missing: overlays checked as YAML files, not rendered")
            return
        # Renders not cached yet run side by side (the mutation test changes one file a time).
        running = {key: subprocess.Popen([kubectl, "kustomize", os.path.join(self.d.root, rel)],
                                         stdout=subprocess.PIPE, stderr=subprocess.PIPE)
                   for rel, key in todo.values() if key not in _RENDERS}
        for key, proc in running.items():
            stdout, stderr = proc.communicate(timeout=120)
            docs = [d for d in yaml.load_all(stdout.decode(), Loader=YAML_LOADER) if d] \
                if proc.returncode == 0 else None
            _RENDERS[key] = (docs, stderr.decode())
        for name, (rel, key) in todo.items():
            docs, stderr = _RENDERS[key]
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

    # -- batch evaluation -------------------------------------------------------------------

    def check_eval(self):
        """deploy/k8s/eval: the shards Job, the merge Job and their volume, as rendered."""
        kubectl = shutil.which("kubectl")
        docs = []
        for rel in EVAL_KUSTOMIZATIONS.values():
            if not os.path.exists(os.path.join(self.d.root, rel, "kustomization.yaml")):
                self.error(f"{rel}: no kustomization.yaml")
                return
            if kubectl is None:
                self._check_kustomization_files(rel)
                continue
            key = _tree_digest(self.d.root, [rel])
            if key not in _RENDERS:
                out = subprocess.run([kubectl, "kustomize", os.path.join(self.d.root, rel)],
                                     stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=120)
                _RENDERS[key] = ([d for d in yaml.load_all(out.stdout.decode(),
                                                           Loader=YAML_LOADER) if d]
                                 if out.returncode == 0 else None, out.stderr.decode())
            rendered, stderr = _RENDERS[key]
            if rendered is None:
                self.error(f"kubectl kustomize {rel}: {stderr[-500:]}")
                return
            docs += rendered
        if kubectl is None:
            self.bins.notes.append("kubectl missing: deploy/k8s/eval checked as YAML files")
            docs = [d for f, d in self.d.eval_docs if not f.endswith("loader.yaml")]
        where = "deploy/k8s/eval"
        jobs = {}  # negrasp-eval subcommand -> (Job, container, Invocation)
        for job in docs:
            if job.get("kind") != "Job":
                continue
            pod = job["spec"]["template"]["spec"]
            self._check_job_pod(where, job["metadata"]["name"], pod)
            for c in pod.get("containers", []):
                argv = (split_command(c.get("command")) or []) + [str(a) for a in c.get("args", [])]
                if len(argv) > 1 and argv[0] == "negrasp-eval":
                    jobs[argv[1]] = (job, c, Invocation(f"{where} {job['metadata']['name']}", argv))
        for command in ("run", "merge"):
            if command not in jobs:
                self.error(f"{where}: no Job runs negrasp-eval {command}")
        if "run" not in jobs or "merge" not in jobs:
            return
        job, c, inv = jobs["run"]
        name, spec = job["metadata"]["name"], job["spec"]
        if spec.get("completionMode") != "Indexed":
            self.error(f"{where}: Job {name} is not an Indexed Job (completionMode: Indexed)")
        if str(spec.get("completions")) != str(inv.flag("num_shards")):
            self.error(f"{where}: Job {name} has completions {spec.get('completions')}, "
                       f"--num_shards={inv.flag('num_shards')}")
        if int(spec.get("parallelism", 1)) > int(spec.get("completions") or 1):
            self.error(f"{where}: Job {name}: parallelism above completions")
        if inv.flag("shard") != "$(JOB_COMPLETION_INDEX)":
            self.error(f"{where}: Job {name} does not take --shard from JOB_COMPLETION_INDEX "
                       f"(--shard={inv.flag('shard')})")
        env = {e["name"]: e for e in c.get("env", [])}
        field = (env.get("JOB_COMPLETION_INDEX", {}).get("valueFrom", {})
                 .get("fieldRef", {}).get("fieldPath"))
        if field != COMPLETION_INDEX_FIELD:
            self.error(f"{where}: Job {name}: $(JOB_COMPLETION_INDEX) expands only from an env "
                       f"entry JOB_COMPLETION_INDEX with fieldRef {COMPLETION_INDEX_FIELD}")
        out = inv.flag("out") or ""
        if "$(JOB_COMPLETION_INDEX)" not in out:
            self.error(f"{where}: Job {name} --out={out}: every shard would write the same folder")
        pvcs = {d["metadata"]["name"]: d for d in docs if d.get("kind") == "PersistentVolumeClaim"}
        shard_out = self._on_claim(where, name, "out", out, c, job, pvcs)
        merge_job, merge_c, merge_inv = jobs["merge"]
        merge_name = merge_job["metadata"]["name"]
        inputs = merge_inv.flag("inputs") or ""
        merge_in = self._on_claim(where, merge_name, "inputs", inputs, merge_c, merge_job, pvcs)
        if shard_out and merge_in and (shard_out[0], posixpath.dirname(shard_out[1])) != merge_in:
            self.error(f"{where}: Job {merge_name} --inputs={inputs} is not where the shards "
                       f"write (--out={out})")
        datasets = [self._on_claim(where, j["metadata"]["name"], "dataset", i.flag("dataset"),
                                   ct, j, pvcs) for j, ct, i in (jobs["run"], jobs["merge"])]
        if None not in datasets and datasets[0] != datasets[1]:
            self.error(f"{where}: Job {merge_name} --dataset={merge_inv.flag('dataset')} is not "
                       f"the shards' --dataset={inv.flag('dataset')}")
        problem = self._gateway_target_problem(inv.flag("target") or "",
                                               job["metadata"].get("namespace"))
        if problem:
            self.error(f"{where}: Job {name} --target={inv.flag('target')}: {problem}")

    def _check_job_pod(self, where, name, pod):
        if pod.get("restartPolicy") not in ("Never", "OnFailure"):
            self.error(f"{where}: Job {name}: restartPolicy must be Never or OnFailure")
        if pod.get("securityContext", {}).get("runAsNonRoot") is not True:
            self.error(f"{where}: Job {name}: pod securityContext.runAsNonRoot must be true")
        for c in pod.get("containers", []):
            sc = c.get("securityContext", {})
            if sc.get("readOnlyRootFilesystem") is not True:
                self.error(f"{where}: Job {name}: readOnlyRootFilesystem must be true")
            if "ALL" not in (sc.get("capabilities", {}).get("drop") or []):
                self.error(f"{where}: Job {name}: capabilities.drop must include ALL")
            for part in ("requests", "limits"):
                for r in ("cpu", "memory"):
                    if r not in c.get("resources", {}).get(part, {}):
                        self.error(f"{where}: Job {name}: resources.{part}.{r} missing")

    def _on_claim(self, where, name, flag, path, container, job, pvcs):
        """(claim, path inside it) of a flag's path on a mounted PersistentVolumeClaim."""
        volumes = {v["name"]: v for v in job["spec"]["template"]["spec"].get("volumes", [])}
        for m in container.get("volumeMounts", []):
            mount = m["mountPath"].rstrip("/") + "/"
            if not (path or "").startswith(mount):
                continue
            claim = volumes.get(m["name"], {}).get("persistentVolumeClaim", {}).get("claimName")
            if claim is None:
                break
            if claim not in pvcs:
                self.error(f"{where}: Job {name} --{flag}: claim {claim}, which {where} does not "
                           f"create")
            elif "ReadWriteMany" not in pvcs[claim]["spec"].get("accessModes", []):
                self.error(f"{where}: PersistentVolumeClaim {claim} is not ReadWriteMany: shard "
                           f"pods on several nodes write to it at once")
            return claim, path[len(mount):]
        self.error(f"{where}: Job {name} --{flag}={path} is not on a PersistentVolumeClaim")
        return None

    def _gateway_target_problem(self, target, namespace):
        """Why `target` does not reach the base's gateway Service on its gRPC port, or None."""
        m = re.match(r"^(?:dns:///)?([a-z0-9-]+)\.([a-z0-9-]+)\.svc(?:\.cluster\.local)?:(\d+)$",
                     target)
        if not m:
            return "not a Service DNS name NAME.NAMESPACE.svc.cluster.local:PORT"
        name, ns, port = m.group(1), m.group(2), int(m.group(3))
        if namespace and ns != namespace:
            return f"namespace {ns}, the Job runs in {namespace}"
        gateway_labels = [dep["spec"]["template"]["metadata"].get("labels", {})
                          for _, dep in self.d.docs("Deployment")
                          if (split_command(dep["spec"]["template"]["spec"]["containers"][0]
                                            .get("command")) or [""])[0] == "negrasp-gateway"]
        for _, svc in self.d.docs("Service"):
            if svc["metadata"]["name"] != name:
                continue
            sel = svc["spec"].get("selector", {})
            if not any(sel and all(l.get(k) == v for k, v in sel.items())
                       for l in gateway_labels):
                return f"Service {name} does not select the gateway"
            for p in svc["spec"].get("ports", []):
                if p["port"] == port:
                    if p.get("targetPort", port) != self.ports["gateway"]:
                        return (f"Service {name} port {port} targets {p.get('targetPort')}, the "
                                f"gateway listens on {self.ports['gateway']}")
                    return None
            return f"Service {name} has no port {port}"
        return f"no Service named {name}"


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
