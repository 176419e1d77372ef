# absl flagfiles shared by the services (--flagfile=/etc/negrasp/<file>): the tuning knobs an
# operator changes without editing a Deployment. The addresses stay in each Deployment's args.
# tests/deploy/deploy_config_test.py checks every flag here against the binaries that read it.
apiVersion: v1
kind: ConfigMap
metadata:
  name: negrasp-flags
  labels:
    app.kubernetes.io/part-of: negrasp
data:
  common.flags: |
    --max_message_bytes=67108864
    --drain_timeout_ms=10000
    --max_inflight=64
    --log_requests=true
  gateway.flags: |
    --stage_attempts=3
    --stream_concurrency=8
