"""The deployment files and what the binaries and sources accept, read once for every check.

Shared by deploy_config_test.py and its deploy_checks_*.py modules.
"""

import glob
import json
import os
import re
import shlex
import subprocess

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
HEALTHCHECK_RUNS = {}  # (script, argv) -> output of the image health check
RENDERS = {}  # digest of the kustomization's files -> (documents or None, stderr)



def tree_digest(root, folders):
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
