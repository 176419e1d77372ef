# The evaluation's shared volume: the dataset (/eval/data/small, copied in once through the
# loader Pod), each shard's records (/eval/shards/shard-<i>) and the merged report
# (/eval/report). Every shard pod writes to it at once, from any node: ReadWriteMany (NFS,
# CephFS, EFS, Filestore, ...). On a one-node cluster (kind, minikube) ReadWriteOnce also works.
apiVersion: v1
kind: PersistentVolumeClaim
metadata:
  name: negrasp-eval
  namespace: negrasp
  labels:
    app.kubernetes.io/name: negrasp-eval
spec:
  accessModes: ["ReadWriteMany"]
  resources:
    requests:
      storage: 2Gi
