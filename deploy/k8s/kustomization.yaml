# kubectl apply -k deploy/k8s                 (the base: plaintext, two replicas of each)
# kubectl apply -k deploy/k8s-overlays/dev    (plaintext, one replica of each)
# kubectl apply -k deploy/k8s-overlays/prod   (mTLS from cert-manager, a versioned image, sizing)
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
  - pdb.yaml
  - networkpolicy.yaml
  - grafana-dashboard.yaml
images:
  - name: negrasp
    newTag: latest
