apiVersion: v1
kind: Namespace
metadata:
  name: negrasp
  labels:
    app.kubernetes.io/part-of: negrasp
    # Every pod here runs as non-root with a read-only root filesystem and no capabilities.
    pod-security.kubernetes.io/enforce: restricted
