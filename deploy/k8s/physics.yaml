# Physics validation in ODE (six gravity directions). CPU-bound; the HPA adds pods.
apiVersion: apps/v1
kind: Deployment
metadata:
  name: negrasp-physics
  labels:
    app.kubernetes.io/name: negrasp-physics
    app.kubernetes.io/part-of: negrasp
spec:
  # No replicas: the HorizontalPodAutoscaler below owns the count (minReplicas 2), and a
  # re-apply must not reset it.
  selector:
    matchLabels:
      app.kubernetes.io/name: negrasp-physics
  template:
    metadata:
      labels:
        app.kubernetes.io/name: negrasp-physics
        app.kubernetes.io/part-of: negrasp
      annotations:
        prometheus.io/scrape: "true"
        prometheus.io/port: "9401"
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
              app.kubernetes.io/name: negrasp-physics
        - maxSkew: 1
          topologyKey: kubernetes.io/hostname
          whenUnsatisfiable: ScheduleAnyway
          labelSelector:
            matchLabels:
              app.kubernetes.io/name: negrasp-physics
      containers:
        - name: physics
          image: negrasp:latest
          imagePullPolicy: IfNotPresent
          command: ["negrasp-physics"]
          args:
            - --listen=0.0.0.0:7401
            - --metrics_listen=0.0.0.0:9401
            - --flagfile=/etc/negrasp/common.flags
            # one simulation thread per direction, capped at the CPU limit
            - --threads=2
          ports:
            - name: grpc
              containerPort: 7401
            - name: metrics
              containerPort: 9401
          # Health is NOT_SERVING until the service has loaded what it needs: the startup probe
          # gives it 60 s before liveness takes over.
          startupProbe:
            grpc:
              port: 7401
            periodSeconds: 2
            failureThreshold: 30
          readinessProbe:
            grpc:
              port: 7401
            periodSeconds: 5
            failureThreshold: 2
          livenessProbe:
            grpc:
              port: 7401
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
              cpu: "500m"
              memory: 256Mi
            limits:
              cpu: "2"
              memory: 1Gi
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
  name: negrasp-physics
  labels:
    app.kubernetes.io/name: negrasp-physics
    app.kubernetes.io/part-of: negrasp
spec:
  selector:
    app.kubernetes.io/name: negrasp-physics
  ports:
    - name: grpc
      port: 7401
      targetPort: 7401
      appProtocol: grpc
    - name: metrics
      port: 9401
      targetPort: 9401
---
# Headless: DNS answers every ready pod's address, so the gateway's dns:/// channel balances
# round robin across pods instead of pinning one connection to a ClusterIP.
apiVersion: v1
kind: Service
metadata:
  name: negrasp-physics-headless
  labels:
    app.kubernetes.io/name: negrasp-physics
    app.kubernetes.io/part-of: negrasp
spec:
  clusterIP: None
  selector:
    app.kubernetes.io/name: negrasp-physics
  ports:
    - name: grpc
      port: 7401
      targetPort: 7401
      appProtocol: grpc
---
apiVersion: autoscaling/v2
kind: HorizontalPodAutoscaler
metadata:
  name: negrasp-physics
  labels:
    app.kubernetes.io/name: negrasp-physics
    app.kubernetes.io/part-of: negrasp
spec:
  scaleTargetRef:
    apiVersion: apps/v1
    kind: Deployment
    name: negrasp-physics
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
