# Development: the base (plaintext, the locally built negrasp:latest) with one replica of every
# service and the autoscalers pinned to one pod, for kind/minikube on a laptop.
#   docker build -t negrasp:latest . && kind load docker-image negrasp:latest
#   kubectl apply -k deploy/k8s-overlays/dev
apiVersion: kustomize.config.k8s.io/v1beta1
kind: Kustomization
resources:
  - ../../k8s
patches:
  - target:
      kind: Deployment
      name: negrasp-(gateway|parser|grounding)
    patch: |-
      - op: replace
        path: /spec/replicas
        value: 1
  - target:
      kind: HorizontalPodAutoscaler
    patch: |-
      - op: replace
        path: /spec/minReplicas
        value: 1
      - op: replace
        path: /spec/maxReplicas
        value: 1
