# `negrasp-eval merge`: checks that /eval/shards holds every shard of one evaluation (same
# methods, seeds, dataset and model, no shard missing or twice), reassembles their records and
# writes results.json and report.md to /eval/report, exactly as one run over every case would;
# the report is also the pod's log. Methods, seeds, split and limit come from the shards.
apiVersion: batch/v1
kind: Job
metadata:
  name: negrasp-eval-merge
  labels:
    app.kubernetes.io/name: negrasp-eval-merge
spec:
  completions: 1
  backoffLimit: 1
  template:
    metadata:
      labels:
        app.kubernetes.io/name: negrasp-eval-merge
    spec:
      restartPolicy: Never
      automountServiceAccountToken: false
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        fsGroup: 10001
        seccompProfile:
          type: RuntimeDefault
      containers:
        - name: merge
          image: negrasp:latest
          imagePullPolicy: IfNotPresent
          command: ["negrasp-eval"]
          args:
            - merge
            - --dataset=/eval/data/small
            - --inputs=/eval/shards
            - --out=/eval/report
          resources:
            requests:
              cpu: 500m
              memory: 1Gi
            limits:
              cpu: "2"
              memory: 2Gi
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities:
              drop: ["ALL"]
          volumeMounts:
            - name: eval
              mountPath: /eval
            - name: tmp
              mountPath: /tmp
      volumes:
        - name: eval
          persistentVolumeClaim:
            claimName: negrasp-eval
        - name: tmp
          emptyDir:
            sizeLimit: 64Mi
