# The instruction parser: rules by default, an OpenAI-compatible LLM when configured.
apiVersion: apps/v1
kind: Deployment
metadata:
  name: negrasp-parser
  labels:
    app.kubernetes.io/name: negrasp-parser
    app.kubernetes.io/part-of: negrasp
spec:
  replicas: 2
  selector:
    matchLabels:
      app.kubernetes.io/name: negrasp-parser
  template:
    metadata:
      labels:
        app.kubernetes.io/name: negrasp-parser
        app.kubernetes.io/part-of: negrasp
      annotations:
        prometheus.io/scrape: "true"
        prometheus.io/port: "9101"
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
              app.kubernetes.io/name: negrasp-parser
        - maxSkew: 1
          topologyKey: kubernetes.io/hostname
          whenUnsatisfiable: ScheduleAnyway
          labelSelector:
            matchLabels:
              app.kubernetes.io/name: negrasp-parser
      containers:
        - name: parser
          image: negrasp:latest
          imagePullPolicy: IfNotPresent
          command: ["negrasp-parser"]
          args:
            - --listen=0.0.0.0:7101
            - --metrics_listen=0.0.0.0:9101
            - --flagfile=/etc/negrasp/common.flags,/etc/negrasp/parser.flags
          env:
            - name: NEGRASP_LLM_API_KEY
              valueFrom:
                secretKeyRef:
                  name: negrasp-llm
                  key: api-key
                  optional: true
          ports:
            - name: grpc
              containerPort: 7101
            - name: metrics
              containerPort: 9101
          # Health is NOT_SERVING until the service has loaded what it needs: the startup probe
          # gives it 60 s before liveness takes over.
          startupProbe:
            grpc:
              port: 7101
            periodSeconds: 2
            failureThreshold: 30
          readinessProbe:
            grpc:
              port: 7101
            periodSeconds: 5
            failureThreshold: 2
          livenessProbe:
            grpc:
              port: 7101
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
              cpu: "100m"
              memory: 128Mi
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
  name: negrasp-parser
  labels:
    app.kubernetes.io/name: negrasp-parser
    app.kubernetes.io/part-of: negrasp
spec:
  selector:
    app.kubernetes.io/name: negrasp-parser
  ports:
    - name: grpc
      port: 7101
      targetPort: 7101
      appProtocol: grpc
    - name: metrics
      port: 9101
      targetPort: 9101
