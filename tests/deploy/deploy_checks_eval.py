"""Checks of the batch evaluation (deploy/k8s/eval): the shards Job, the merge Job, the volume.

Part of deploy_config_test.py's Checker (each check appends problems with self.error).
"""

import os
import posixpath
import re
import shutil
import subprocess

import yaml

from deploy_files import (EVAL_KUSTOMIZATIONS, COMPLETION_INDEX_FIELD, YAML_LOADER, RENDERS,
                          tree_digest, Invocation, split_command)


class EvalChecks:
    """deploy/k8s/eval."""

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
            key = tree_digest(self.d.root, [rel])
            if key not in RENDERS:
                out = subprocess.run([kubectl, "kustomize", os.path.join(self.d.root, rel)],
                                     stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=120)
                RENDERS[key] = ([d for d in yaml.load_all(out.stdout.decode(),
                                                           Loader=YAML_LOADER) if d]
                                 if out.returncode == 0 else None, out.stderr.decode())
            rendered, stderr = RENDERS[key]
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
