# The shards: an Indexed Job whose pod i runs `negrasp-eval run --shard=i --num_shards=4`
# against the gateway Service and writes its per-case records to /eval/shards/shard-i. Pod i
# evaluates the cases at positions i, i + 4, i + 8, ... of the split (tools/eval/eval_shards.h),
# so every (category, forbidden part) cell is spread over the pods. To change the shard count,
# change completions, parallelism and --num_shards together (the deploy test checks they agree).
# A failed pod is retried with the same index; its rerun overwrites the shard's files.
apiVersion: batch/v1
kind: Job
metadata:
  name: negrasp-eval-shards
  labels:
    app.kubernetes.io/name: negrasp-eval
spec:
  completionMode: Indexed
  completions: 4
  parallelism: 4
  backoffLimit: 8
  template:
    metadata:
      labels:
        app.kubernetes.io/name: negrasp-eval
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
        - name: eval
          image: negrasp:latest
          imagePullPolicy: IfNotPresent
          command: ["negrasp-eval"]
          args:
            - run
            - --dataset=/eval/data/small
            - --target=dns:///negrasp-gateway.negrasp.svc.cluster.local:7000
            - --shard=$(JOB_COMPLETION_INDEX)
            - --num_shards=4
            - --out=/eval/shards/shard-$(JOB_COMPLETION_INDEX)
            - --methods=single,bon,cfg,smc,full,full@refine=off
            - --seeds=1
            - --concurrency=4
          env:
            # Set by the Job controller on every Indexed Job pod; declared so that $(...) in the
            # args expands.
            - name: JOB_COMPLETION_INDEX
              valueFrom:
                fieldRef:
                  fieldPath: metadata.annotations['batch.kubernetes.io/job-completion-index']
          resources:
            requests:
              cpu: 250m
              memory: 512Mi
            limits:
              cpu: "1"
              memory: 1Gi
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
