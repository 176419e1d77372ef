# The merge of the evaluation's shards into one report, once the shards Job has completed:
#   kubectl -n negrasp wait --for=condition=complete --timeout=24h job/negrasp-eval-shards
#   kubectl apply -k deploy/k8s/eval/merge
apiVersion: kustomize.config.k8s.io/v1beta1
kind: Kustomization
namespace: negrasp
labels:
  - pairs:
      app.kubernetes.io/part-of: negrasp
resources:
  - merge-job.yaml
images:
  - name: negrasp
    newTag: latest
