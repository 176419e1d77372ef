"""Checks of the image: the Dockerfile's stages, health check, packages and the README's runs.

Part of deploy_config_test.py's Checker (each check appends problems with self.error).
"""

import os
import re
import shutil
import subprocess
import tempfile

from deploy_files import (SERVICES, WORKERS, BASE_PACKAGES, HEALTHCHECK_SCRIPT, HEALTHCHECK_SOURCE,
                          RUNTIME_NOT_LINKED, OCI_LABELS, HEALTHCHECK_RUNS, dependency_closure,
                          library_packages, healthcheck_argv)


class ImageChecks:
    """The Dockerfile and the image it builds."""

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
                if key not in HEALTHCHECK_RUNS:  # the mutation test repeats most runs
                    HEALTHCHECK_RUNS[key] = subprocess.run(
                        ["sh", self.d.healthcheck_path], env=env, timeout=30,
                        stdout=subprocess.PIPE, stderr=subprocess.STDOUT).stdout
                out = HEALTHCHECK_RUNS[key]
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
