# Voluntary disruptions (node drains, cluster upgrades) take at most one pod of each service at
# a time; the HPAs' minReplicas 2 and the Deployments' replicas 2 keep one serving meanwhile.
apiVersion: policy/v1
kind: PodDisruptionBudget
metadata:
  name: negrasp-gateway
spec:
  maxUnavailable: 1
  selector:
    matchLabels:
      app.kubernetes.io/name: negrasp-gateway
---
apiVersion: policy/v1
kind: PodDisruptionBudget
metadata:
  name: negrasp-parser
spec:
  maxUnavailable: 1
  selector:
    matchLabels:
      app.kubernetes.io/name: negrasp-parser
---
apiVersion: policy/v1
kind: PodDisruptionBudget
metadata:
  name: negrasp-grounding
spec:
  maxUnavailable: 1
  selector:
    matchLabels:
      app.kubernetes.io/name: negrasp-grounding
---
apiVersion: policy/v1
kind: PodDisruptionBudget
metadata:
  name: negrasp-sampler
spec:
  maxUnavailable: 1
  selector:
    matchLabels:
      app.kubernetes.io/name: negrasp-sampler
---
apiVersion: policy/v1
kind: PodDisruptionBudget
metadata:
  name: negrasp-physics
spec:
  maxUnavailable: 1
  selector:
    matchLabels:
      app.kubernetes.io/name: negrasp-physics
