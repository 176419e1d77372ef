# The batch evaluation on the cluster (issue 20): the Indexed Job of negrasp-eval shards against
# the gateway Service, writing to one shared volume. Not part of the base: apply it once the stack
# (deploy/k8s or an overlay) is up and the dataset is on the volume (deploy/README.md, "Batch
# evaluation on a cluster"); then the merge Job in merge/ once every shard has completed.
#   kubectl apply -k deploy/k8s/eval
apiVersion: kustomize.config.k8s.io/v1beta1
kind: Kustomization
namespace: negrasp
labels:
  - pairs:
      app.kubernetes.io/part-of: negrasp
resources:
  - volume.yaml
  - shards-job.yaml
images:
  - name: negrasp
    newTag: latest
