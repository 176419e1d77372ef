# Production: the base with
#   * mutual TLS on every hop: each service serves the certificate cert-manager writes into the
#     Secret negrasp-<service>-tls (certificates.yaml); workers require a client certificate from
#     the same CA (--tls_client_ca), which the gateway presents (--upstream_*); the gateway's own
#     port serves TLS to clients, who authenticate with bearer tokens (its HTTP port then answers
#     POST /v1/grasp with 501: it has no TLS). Kubernetes' grpc probes speak no TLS, so the
#     probes become `negrasp-cli health` with the pod's own certificate;
#   * the image from a registry by version tag (or pin a digest: `digest: sha256:...` in place
#     of newTag);
#   * sizing: 4-CPU samplers (3..16 pods), 3 gateways;
#   * a ServiceMonitor for the Prometheus Operator.
# Needs cert-manager and the Prometheus Operator CRDs, and a CA key pair in the Secret negrasp-ca
# (`kubectl -n negrasp create secret tls negrasp-ca --cert=ca.crt --key=ca.key`;
# scripts/make-test-certs.sh makes a throwaway one).
#   kubectl apply -k deploy/k8s-overlays/prod
apiVersion: kustomize.config.k8s.io/v1beta1
kind: Kustomization
namespace: negrasp
resources:
- ../../k8s
- certificates.yaml
- servicemonitor.yaml
images:
- name: negrasp
  newName: registry.example.com/negrasp
  newTag: 1.0.0
patches:
- target:
    kind: Deployment
    name: negrasp-gateway
  patch: "- op: add\n  path: /spec/template/spec/containers/0/args/-\n  value: --tls_cert=/etc/negrasp-tls/tls.crt\n\
    - op: add\n  path: /spec/template/spec/containers/0/args/-\n  value: --tls_key=/etc/negrasp-tls/tls.key\n\
    - op: add\n  path: /spec/template/spec/containers/0/args/-\n  value: --upstream_ca=/etc/negrasp-tls/ca.crt\n\
    - op: add\n  path: /spec/template/spec/containers/0/args/-\n  value: --upstream_cert=/etc/negrasp-tls/tls.crt\n\
    - op: add\n  path: /spec/template/spec/containers/0/args/-\n  value: --upstream_key=/etc/negrasp-tls/tls.key\n\
    - op: add\n  path: /spec/template/spec/volumes/-\n  value:\n    name: tls\n    secret:\n      secretName:\
    \ negrasp-gateway-tls\n- op: add\n  path: /spec/template/spec/containers/0/volumeMounts/-\n  value:\n\
    \    name: tls\n    mountPath: /etc/negrasp-tls\n    readOnly: true\n- op: remove\n  path: /spec/template/spec/containers/0/readinessProbe/grpc\n\
    - op: add\n  path: /spec/template/spec/containers/0/readinessProbe/exec\n  value:\n    command: &id001\n\
    \    - negrasp-cli\n    - health\n    - --target=127.0.0.1:7000\n    - --timeout_s=3\n    - --ca=/etc/negrasp-tls/ca.crt\n\
    \    - --cert=/etc/negrasp-tls/tls.crt\n    - --key=/etc/negrasp-tls/tls.key\n- op: add\n  path: /spec/template/spec/containers/0/readinessProbe/timeoutSeconds\n\
    \  value: 5\n- op: remove\n  path: /spec/template/spec/containers/0/livenessProbe/grpc\n- op: add\n\
    \  path: /spec/template/spec/containers/0/livenessProbe/exec\n  value:\n    command: *id001\n- op:\
    \ add\n  path: /spec/template/spec/containers/0/livenessProbe/timeoutSeconds\n  value: 5\n"
- target:
    kind: Deployment
    name: negrasp-parser
  patch: "- op: add\n  path: /spec/template/spec/containers/0/args/-\n  value: --tls_cert=/etc/negrasp-tls/tls.crt\n\
    - op: add\n  path: /spec/template/spec/containers/0/args/-\n  value: --tls_key=/etc/negrasp-tls/tls.key\n\
    - op: add\n  path: /spec/template/spec/containers/0/args/-\n  value: --tls_client_ca=/etc/negrasp-tls/ca.crt\n\
    - op: add\n  path: /spec/template/spec/volumes/-\n  value:\n    name: tls\n    secret:\n      secretName:\
    \ negrasp-parser-tls\n- op: add\n  path: /spec/template/spec/containers/0/volumeMounts/-\n  value:\n\
    \    name: tls\n    mountPath: /etc/negrasp-tls\n    readOnly: true\n- op: remove\n  path: /spec/template/spec/containers/0/startupProbe/grpc\n\
    - op: add\n  path: /spec/template/spec/containers/0/startupProbe/exec\n  value:\n    command: &id001\n\
    \    - negrasp-cli\n    - health\n    - --target=127.0.0.1:7101\n    - --timeout_s=3\n    - --ca=/etc/negrasp-tls/ca.crt\n\
    \    - --cert=/etc/negrasp-tls/tls.crt\n    - --key=/etc/negrasp-tls/tls.key\n- op: add\n  path: /spec/template/spec/containers/0/startupProbe/timeoutSeconds\n\
    \  value: 5\n- op: remove\n  path: /spec/template/spec/containers/0/readinessProbe/grpc\n- op: add\n\
    \  path: /spec/template/spec/containers/0/readinessProbe/exec\n  value:\n    command: *id001\n- op:\
    \ add\n  path: /spec/template/spec/containers/0/readinessProbe/timeoutSeconds\n  value: 5\n- op: remove\n\
    \  path: /spec/template/spec/containers/0/livenessProbe/grpc\n- op: add\n  path: /spec/template/spec/containers/0/livenessProbe/exec\n\
    \  value:\n    command: *id001\n- op: add\n  path: /spec/template/spec/containers/0/livenessProbe/timeoutSeconds\n\
    \  value: 5\n"
- target:
    kind: Deployment
    name: negrasp-grounding
  patch: "- op: add\n  path: /spec/template/spec/containers/0/args/-\n  value: --tls_cert=/etc/negrasp-tls/tls.crt\n\
    - op: add\n  path: /spec/template/spec/containers/0/args/-\n  value: --tls_key=/etc/negrasp-tls/tls.key\n\
    - op: add\n  path: /spec/template/spec/containers/0/args/-\n  value: --tls_client_ca=/etc/negrasp-tls/ca.crt\n\
    - op: add\n  path: /spec/template/spec/volumes/-\n  value:\n    name: tls\n    secret:\n      secretName:\
    \ negrasp-grounding-tls\n- op: add\n  path: /spec/template/spec/containers/0/volumeMounts/-\n  value:\n\
    \    name: tls\n    mountPath: /etc/negrasp-tls\n    readOnly: true\n- op: remove\n  path: /spec/template/spec/containers/0/startupProbe/grpc\n\
    - op: add\n  path: /spec/template/spec/containers/0/startupProbe/exec\n  value:\n    command: &id001\n\
    \    - negrasp-cli\n    - health\n    - --target=127.0.0.1:7201\n    - --timeout_s=3\n    - --ca=/etc/negrasp-tls/ca.crt\n\
    \    - --cert=/etc/negrasp-tls/tls.crt\n    - --key=/etc/negrasp-tls/tls.key\n- op: add\n  path: /spec/template/spec/containers/0/startupProbe/timeoutSeconds\n\
    \  value: 5\n- op: remove\n  path: /spec/template/spec/containers/0/readinessProbe/grpc\n- op: add\n\
    \  path: /spec/template/spec/containers/0/readinessProbe/exec\n  value:\n    command: *id001\n- op:\
    \ add\n  path: /spec/template/spec/containers/0/readinessProbe/timeoutSeconds\n  value: 5\n- op: remove\n\
    \  path: /spec/template/spec/containers/0/livenessProbe/grpc\n- op: add\n  path: /spec/template/spec/containers/0/livenessProbe/exec\n\
    \  value:\n    command: *id001\n- op: add\n  path: /spec/template/spec/containers/0/livenessProbe/timeoutSeconds\n\
    \  value: 5\n"
- target:
    kind: Deployment
    name: negrasp-sampler
  patch: "- op: add\n  path: /spec/template/spec/containers/0/args/-\n  value: --tls_cert=/etc/negrasp-tls/tls.crt\n\
    - op: add\n  path: /spec/template/spec/containers/0/args/-\n  value: --tls_key=/etc/negrasp-tls/tls.key\n\
    - op: add\n  path: /spec/template/spec/containers/0/args/-\n  value: --tls_client_ca=/etc/negrasp-tls/ca.crt\n\
    - op: add\n  path: /spec/template/spec/volumes/-\n  value:\n    name: tls\n    secret:\n      secretName:\
    \ negrasp-sampler-tls\n- op: add\n  path: /spec/template/spec/containers/0/volumeMounts/-\n  value:\n\
    \    name: tls\n    mountPath: /etc/negrasp-tls\n    readOnly: true\n- op: remove\n  path: /spec/template/spec/containers/0/startupProbe/grpc\n\
    - op: add\n  path: /spec/template/spec/containers/0/startupProbe/exec\n  value:\n    command: &id001\n\
    \    - negrasp-cli\n    - health\n    - --target=127.0.0.1:7301\n    - --timeout_s=3\n    - --ca=/etc/negrasp-tls/ca.crt\n\
    \    - --cert=/etc/negrasp-tls/tls.crt\n    - --key=/etc/negrasp-tls/tls.key\n- op: add\n  path: /spec/template/spec/containers/0/startupProbe/timeoutSeconds\n\
    \  value: 5\n- op: remove\n  path: /spec/template/spec/containers/0/readinessProbe/grpc\n- op: add\n\
    \  path: /spec/template/spec/containers/0/readinessProbe/exec\n  value:\n    command: *id001\n- op:\
    \ add\n  path: /spec/template/spec/containers/0/readinessProbe/timeoutSeconds\n  value: 5\n- op: remove\n\
    \  path: /spec/template/spec/containers/0/livenessProbe/grpc\n- op: add\n  path: /spec/template/spec/containers/0/livenessProbe/exec\n\
    \  value:\n    command: *id001\n- op: add\n  path: /spec/template/spec/containers/0/livenessProbe/timeoutSeconds\n\
    \  value: 5\n"
- target:
    kind: Deployment
    name: negrasp-physics
  patch: "- op: add\n  path: /spec/template/spec/containers/0/args/-\n  value: --tls_cert=/etc/negrasp-tls/tls.crt\n\
    - op: add\n  path: /spec/template/spec/containers/0/args/-\n  value: --tls_key=/etc/negrasp-tls/tls.key\n\
    - op: add\n  path: /spec/template/spec/containers/0/args/-\n  value: --tls_client_ca=/etc/negrasp-tls/ca.crt\n\
    - op: add\n  path: /spec/template/spec/volumes/-\n  value:\n    name: tls\n    secret:\n      secretName:\
    \ negrasp-physics-tls\n- op: add\n  path: /spec/template/spec/containers/0/volumeMounts/-\n  value:\n\
    \    name: tls\n    mountPath: /etc/negrasp-tls\n    readOnly: true\n- op: remove\n  path: /spec/template/spec/containers/0/startupProbe/grpc\n\
    - op: add\n  path: /spec/template/spec/containers/0/startupProbe/exec\n  value:\n    command: &id001\n\
    \    - negrasp-cli\n    - health\n    - --target=127.0.0.1:7401\n    - --timeout_s=3\n    - --ca=/etc/negrasp-tls/ca.crt\n\
    \    - --cert=/etc/negrasp-tls/tls.crt\n    - --key=/etc/negrasp-tls/tls.key\n- op: add\n  path: /spec/template/spec/containers/0/startupProbe/timeoutSeconds\n\
    \  value: 5\n- op: remove\n  path: /spec/template/spec/containers/0/readinessProbe/grpc\n- op: add\n\
    \  path: /spec/template/spec/containers/0/readinessProbe/exec\n  value:\n    command: *id001\n- op:\
    \ add\n  path: /spec/template/spec/containers/0/readinessProbe/timeoutSeconds\n  value: 5\n- op: remove\n\
    \  path: /spec/template/spec/containers/0/livenessProbe/grpc\n- op: add\n  path: /spec/template/spec/containers/0/livenessProbe/exec\n\
    \  value:\n    command: *id001\n- op: add\n  path: /spec/template/spec/containers/0/livenessProbe/timeoutSeconds\n\
    \  value: 5\n"
- target:
    kind: Deployment
    name: negrasp-sampler
  patch: "- op: replace\n  path: /spec/template/spec/containers/0/resources\n  value:\n    requests:\n\
    \      cpu: '4'\n      memory: 4Gi\n    limits:\n      cpu: '4'\n      memory: 6Gi\n"
- target:
    kind: Deployment
    name: negrasp-physics
  patch: "- op: replace\n  path: /spec/template/spec/containers/0/resources\n  value:\n    requests:\n\
    \      cpu: '2'\n      memory: 1Gi\n    limits:\n      cpu: '2'\n      memory: 2Gi\n"
- target:
    kind: Deployment
    name: negrasp-gateway
  patch: "- op: replace\n  path: /spec/template/spec/containers/0/resources\n  value:\n    requests:\n\
    \      cpu: 500m\n      memory: 512Mi\n    limits:\n      cpu: '2'\n      memory: 1Gi\n"
- target:
    kind: Deployment
    name: negrasp-gateway
  patch: "- op: replace\n  path: /spec/replicas\n  value: 3\n"
- target:
    kind: HorizontalPodAutoscaler
    name: negrasp-sampler
  patch: "- op: replace\n  path: /spec/minReplicas\n  value: 3\n- op: replace\n  path: /spec/maxReplicas\n\
    \  value: 16\n"
