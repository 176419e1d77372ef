# Who may connect to what. Everything in the namespace is denied ingress unless allowed here:
#   * the gateway's gRPC port (7000) and its HTTP port (9000: POST /v1/grasp and /metrics) take
#     clients from anywhere (authentication is the gateway's bearer tokens);
#   * each worker's gRPC port takes only the gateway's pods (plaintext workers must not be
#     reachable around the gateway's tokens);
#   * each worker's metrics port takes only Prometheus: pods labelled
#     app.kubernetes.io/name=prometheus in the namespace labelled
#     kubernetes.io/metadata.name=monitoring (the Prometheus Operator's usual home; change both
#     selectors to match yours).
# The kubelet's gRPC probes come from the node and are not subject to these policies.
apiVersion: networking.k8s.io/v1
kind: NetworkPolicy
metadata:
  name: negrasp-default-deny-ingress
spec:
  podSelector: {}
  policyTypes: ["Ingress"]
---
apiVersion: networking.k8s.io/v1
kind: NetworkPolicy
metadata:
  name: negrasp-gateway
spec:
  podSelector:
    matchLabels:
      app.kubernetes.io/name: negrasp-gateway
  policyTypes: ["Ingress"]
  ingress:
    - ports:
        - port: 7000
          protocol: TCP
        - port: 9000
          protocol: TCP
---
apiVersion: networking.k8s.io/v1
kind: NetworkPolicy
metadata:
  name: negrasp-parser
spec:
  podSelector:
    matchLabels:
      app.kubernetes.io/name: negrasp-parser
  policyTypes: ["Ingress"]
  ingress:
    - from:
        - podSelector:
            matchLabels:
              app.kubernetes.io/name: negrasp-gateway
      ports:
        - port: 7101
          protocol: TCP
    - from:
        - namespaceSelector:
            matchLabels:
              kubernetes.io/metadata.name: monitoring
          podSelector:
            matchLabels:
              app.kubernetes.io/name: prometheus
      ports:
        - port: 9101
          protocol: TCP
---
apiVersion: networking.k8s.io/v1
kind: NetworkPolicy
metadata:
  name: negrasp-grounding
spec:
  podSelector:
    matchLabels:
      app.kubernetes.io/name: negrasp-grounding
  policyTypes: ["Ingress"]
  ingress:
    - from:
        - podSelector:
            matchLabels:
              app.kubernetes.io/name: negrasp-gateway
      ports:
        - port: 7201
          protocol: TCP
    - from:
        - namespaceSelector:
            matchLabels:
              kubernetes.io/metadata.name: monitoring
          podSelector:
            matchLabels:
              app.kubernetes.io/name: prometheus
      ports:
        - port: 9201
          protocol: TCP
---
apiVersion: networking.k8s.io/v1
kind: NetworkPolicy
metadata:
  name: negrasp-sampler
spec:
  podSelector:
    matchLabels:
      app.kubernetes.io/name: negrasp-sampler
  policyTypes: ["Ingress"]
  ingress:
    - from:
        - podSelector:
            matchLabels:
              app.kubernetes.io/name: negrasp-gateway
      ports:
        - port: 7301
          protocol: TCP
    - from:
        - namespaceSelector:
            matchLabels:
              kubernetes.io/metadata.name: monitoring
          podSelector:
            matchLabels:
              app.kubernetes.io/name: prometheus
      ports:
        - port: 9301
          protocol: TCP
---
apiVersion: networking.k8s.io/v1
kind: NetworkPolicy
metadata:
  name: negrasp-physics
spec:
  podSelector:
    matchLabels:
      app.kubernetes.io/name: negrasp-physics
  policyTypes: ["Ingress"]
  ingress:
    - from:
        - podSelector:
            matchLabels:
              app.kubernetes.io/name: negrasp-gateway
      ports:
        - port: 7401
          protocol: TCP
    - from:
        - namespaceSelector:
            matchLabels:
              kubernetes.io/metadata.name: monitoring
          podSelector:
            matchLabels:
              app.kubernetes.io/name: prometheus
      ports:
        - port: 9401
          protocol: TCP
