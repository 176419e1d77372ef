# Loads every dashboard JSON under /etc/grafana/dashboards (deploy/grafana/dashboards).
apiVersion: 1
providers:
  - name: negrasp
    folder: negrasp
    type: file
    disableDeletion: true
    allowUiUpdates: false
    options:
      path: /etc/grafana/dashboards
