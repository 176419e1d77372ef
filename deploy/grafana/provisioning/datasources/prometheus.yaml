# Grafana datasource for deploy/compose.yaml: the Prometheus service on the compose network.
apiVersion: 1
datasources:
  - name: Prometheus
    uid: negrasp-prometheus
    type: prometheus
    access: proxy
    url: http://prometheus:9090
    isDefault: true
    editable: false
