# kubectl apply -k deploy/k8s
# The gateway's worker targets name the namespace (negrasp-*.negrasp.svc.cluster.local): change
# them in gateway.yaml together with `namespace` below.
apiVersion: kustomize.config.k8s.io/v1beta1
kind: Kustomization
namespace: negrasp
labels:
  - pairs:
      app.kubernetes.io/part-of: negrasp
resources:
  - namespace.yaml
  - configmap.yaml
  - parser.yaml
  - grounding.yaml
  - sampler.yaml
  - physics.yaml
  - gateway.yaml
images:
  - name: negrasp
    newTag: latest
