# The gateway: the one service robot software calls. Stateless; it reaches parser and grounding
# through their ClusterIP Services and balances across every sampler and physics pod itself
# (round_robin over the headless Services' pod addresses).
apiVersion: apps/v1
kind: Deployment
metadata:
  name: negrasp-gateway
  labels:
    app.kubernetes.io/name: negrasp-gateway
    app.kubernetes.io/part-of: negrasp
spec:
  replicas: 2
  selector:
    matchLabels:
      app.kubernetes.io/name: negrasp-gateway
  template:
    metadata:
      labels:
        app.kubernetes.io/name: negrasp-gateway
        app.kubernetes.io/part-of: negrasp
      annotations:
        prometheus.io/scrape: "true"
        prometheus.io/port: "9000"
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
              app.kubernetes.io/name: negrasp-gateway
        - maxSkew: 1
          topologyKey: kubernetes.io/hostname
          whenUnsatisfiable: ScheduleAnyway
          labelSelector:
            matchLabels:
              app.kubernetes.io/name: negrasp-gateway
      containers:
        - name: gateway
          image: negrasp:latest
          imagePullPolicy: IfNotPresent
          command: ["negrasp-gateway"]
          args:
            - --listen=0.0.0.0:7000
            - --metrics_listen=0.0.0.0:9000
            - --flagfile=/etc/negrasp/common.flags,/etc/negrasp/gateway.flags
            - --parser=dns:///negrasp-parser.negrasp.svc.cluster.local:7101
            - --grounding=dns:///negrasp-grounding.negrasp.svc.cluster.local:7201
            - --sampler=dns:///negrasp-sampler-headless.negrasp.svc.cluster.local:7301
            - --physics=dns:///negrasp-physics-headless.negrasp.svc.cluster.local:7401
          ports:
            - name: grpc
              containerPort: 7000
            - name: metrics
              containerPort: 9000
          readinessProbe:
            grpc:
              port: 7000
            periodSeconds: 5
            failureThreshold: 2
          livenessProbe:
            grpc:
              port: 7000
            initialDelaySeconds: 5
            periodSeconds: 10
            failureThreshold: 3
          resources:
            requests:
              cpu: 250m
              memory: 256Mi
            limits:
              cpu: "1"
              memory: 512Mi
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
  name: negrasp-gateway
  labels:
    app.kubernetes.io/name: negrasp-gateway
    app.kubernetes.io/part-of: negrasp
spec:
  selector:
    app.kubernetes.io/name: negrasp-gateway
  ports:
    - name: grpc
      port: 7000
      targetPort: 7000
      appProtocol: grpc
    - name: metrics
      port: 9000
      targetPort: 9000
