# Prometheus Operator: scrape every negrasp Service's `metrics` port (the headless Services have
# none, so each pod is scraped once). Add the label your Prometheus selects ServiceMonitors by
# (kube-prometheus-stack: release: <its release name>).
apiVersion: monitoring.coreos.com/v1
kind: ServiceMonitor
metadata:
  name: negrasp
spec:
  selector:
    matchLabels:
      app.kubernetes.io/part-of: negrasp
  endpoints:
    - port: metrics
      path: /metrics
      interval: 15s
