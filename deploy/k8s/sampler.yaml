# The steered sampler (Algorithm 1). CPU-bound libtorch; the HPA adds pods, the gateway balances over them.
apiVersion: apps/v1
kind: Deployment
metadata:
  name: negrasp-sampler
  labels:
    app.kubernetes.io/name: negrasp-sampler
    app.kubernetes.io/part-of: negrasp
spec:
  # No replicas: the HorizontalPodAutoscaler below owns the count (minReplicas 2), and a
  # re-apply must not reset it.
  selector:
    matchLabels:
      app.kubernetes.io/name: negrasp-sampler
  template:
    metadata:
      labels:
        app.kubernetes.io/name: negrasp-sampler
        app.kubernetes.io/part-of: negrasp
      annotations:
        prometheus.io/scrape: "true"
        prometheus.io/port: "9301"
        prometheus.io/path: /metrics
    spec:
      automountServiceAccountToken: false
      terminationGracePeriodSeconds: 20
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        seccompProfile:
          type: RuntimeDefault
      # Replicas spread over zones and nodes (best effort: a small cluster still schedules).
      topologySpreadConstraints:
        - maxSkew: 1
          topologyKey: topology.kubernetes.io/zone
          whenUnsatisfiable: ScheduleAnyway
          labelSelector:
            matchLabels:
              app.kubernetes.io/name: negrasp-sampler
        - maxSkew: 1
          topologyKey: kubernetes.io/hostname
          whenUnsatisfiable: ScheduleAnyway
          labelSelector:
            matchLabels:
              app.kubernetes.io/name: negrasp-sampler
      containers:
        - name: sampler
          image: negrasp:latest
          imagePullPolicy: IfNotPresent
          command: ["negrasp-sampler"]
          args:
            - --listen=0.0.0.0:7301
            - --metrics_listen=0.0.0.0:9301
            - --flagfile=/etc/negrasp/common.flags
            # libtorch threads = the CPU limit; the checkpoint is the image's /opt/negrasp/models/small
            # (the sampler's default --model_dir).
            - --intra_op_threads=1
          ports:
            - name: grpc
              containerPort: 7301
            - name: metrics
              containerPort: 9301
          # Health is NOT_SERVING until the service has loaded what it needs: the startup probe
          # gives it 180 s before liveness takes over.
          startupProbe:
            grpc:
              port: 7301
            periodSeconds: 2
            failureThreshold: 90
          readinessProbe:
            grpc:
              port: 7301
            periodSeconds: 5
            failureThreshold: 2
          livenessProbe:
            grpc:
              port: 7301
            periodSeconds: 10
            timeoutSeconds: 3
            failureThreshold: 3
          lifecycle:
            # Let endpoint removal reach the gateways before SIGTERM starts the drain.
            preStop:
              exec:
                command: ["sleep", "3"]
          resources:
            requests:
              cpu: "2"
              memory: 2Gi
            limits:
              cpu: "2"
              memory: 4Gi
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities:
              drop: ["ALL"]
          volumeMounts:
            - name: flags
              mountPath: /etc/negrasp
              readOnly: true
            - name: tmp
              mountPath: /tmp
      volumes:
        - name: flags
          configMap:
            name: negrasp-flags
        - name: tmp
          emptyDir:
            medium: Memory
            sizeLimit: 64Mi
---
apiVersion: v1
kind: Service
metadata:
  name: negrasp-sampler
  labels:
    app.kubernetes.io/name: negrasp-sampler
    app.kubernetes.io/part-of: negrasp
spec:
  selector:
    app.kubernetes.io/name: negrasp-sampler
  ports:
    - name: grpc
      port: 7301
      targetPort: 7301
      appProtocol: grpc
    - name: metrics
      port: 9301
      targetPort: 9301
---
# Headless: DNS answers every ready pod's address, so the gateway's dns:/// channel balances
# round robin across pods instead of pinning one connection to a ClusterIP.
apiVersion: v1
kind: Service
metadata:
  name: negrasp-sampler-headless
  labels:
    app.kubernetes.io/name: negrasp-sampler
    app.kubernetes.io/part-of: negrasp
spec:
  clusterIP: None
  selector:
    app.kubernetes.io/name: negrasp-sampler
  ports:
    - name: grpc
      port: 7301
      targetPort: 7301
      appProtocol: grpc
---
apiVersion: autoscaling/v2
kind: HorizontalPodAutoscaler
metadata:
  name: negrasp-sampler
  labels:
    app.kubernetes.io/name: negrasp-sampler
    app.kubernetes.io/part-of: negrasp
spec:
  scaleTargetRef:
    apiVersion: apps/v1
    kind: Deployment
    name: negrasp-sampler
  minReplicas: 2
  maxReplicas: 8
  metrics:
    - type: Resource
      resource:
        name: cpu
        target:
          type: Utilization
          averageUtilization: 70
  behavior:
    scaleDown:
      stabilizationWindowSeconds: 300
