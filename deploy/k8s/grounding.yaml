# Part grounding: labels object points with part names (the forbidden region F).
apiVersion: apps/v1
kind: Deployment
metadata:
  name: negrasp-grounding
  labels:
    app.kubernetes.io/name: negrasp-grounding
    app.kubernetes.io/part-of: negrasp
spec:
  replicas: 2
  selector:
    matchLabels:
      app.kubernetes.io/name: negrasp-grounding
  template:
    metadata:
      labels:
        app.kubernetes.io/name: negrasp-grounding
        app.kubernetes.io/part-of: negrasp
      annotations:
        prometheus.io/scrape: "true"
        prometheus.io/port: "9201"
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
              app.kubernetes.io/name: negrasp-grounding
        - maxSkew: 1
          topologyKey: kubernetes.io/hostname
          whenUnsatisfiable: ScheduleAnyway
          labelSelector:
            matchLabels:
              app.kubernetes.io/name: negrasp-grounding
      containers:
        - name: grounding
          image: negrasp:latest
          imagePullPolicy: IfNotPresent
          command: ["negrasp-grounding"]
          args:
            - --listen=0.0.0.0:7201
            - --metrics_listen=0.0.0.0:9201
            - --flagfile=/etc/negrasp/common.flags
            # libtorch threads = the CPU limit; the head is the image's
            # /opt/negrasp/models/small/grounding (the default --model_dir/--grounding_dir).
            - --intra_op_threads=2
          ports:
            - name: grpc
              containerPort: 7201
            - name: metrics
              containerPort: 9201
          # Health is NOT_SERVING until the service has loaded what it needs: the startup probe
          # gives it 120 s before liveness takes over.
          startupProbe:
            grpc:
              port: 7201
            periodSeconds: 2
            failureThreshold: 60
          readinessProbe:
            grpc:
              port: 7201
            periodSeconds: 5
            failureThreshold: 2
          livenessProbe:
            grpc:
              port: 7201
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
              memory: 512Mi
            limits:
              cpu: "2"
              memory: 2Gi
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
  name: negrasp-grounding
  labels:
    app.kubernetes.io/name: negrasp-grounding
    app.kubernetes.io/part-of: negrasp
spec:
  selector:
    app.kubernetes.io/name: negrasp-grounding
  ports:
    - name: grpc
      port: 7201
      targetPort: 7201
      appProtocol: grpc
    - name: metrics
      port: 9201
      targetPort: 9201
