# A Pod that only holds the evaluation volume open, to copy the dataset in and the report out
# with `kubectl cp` (deploy/README.md). Delete it when done; it is not in any kustomization.
#   kubectl apply -f deploy/k8s/eval/volume.yaml -f deploy/k8s/eval/loader.yaml
apiVersion: v1
kind: Pod
metadata:
  name: negrasp-eval-loader
  namespace: negrasp
  labels:
    app.kubernetes.io/name: negrasp-eval-loader
    app.kubernetes.io/part-of: negrasp
spec:
  automountServiceAccountToken: false
  securityContext:
    runAsNonRoot: true
    runAsUser: 10001
    runAsGroup: 10001
    fsGroup: 10001
    seccompProfile:
      type: RuntimeDefault
  containers:
    - name: loader
      image: negrasp:latest
      command: ["sleep", "86400"]
      resources:
        requests:
          cpu: 10m
          memory: 16Mi
        limits:
          cpu: 100m
          memory: 64Mi
      securityContext:
        allowPrivilegeEscalation: false
        readOnlyRootFilesystem: true
        capabilities:
          drop: ["ALL"]
      volumeMounts:
        - name: eval
          mountPath: /eval
  volumes:
    - name: eval
      persistentVolumeClaim:
        claimName: negrasp-eval
