# One step of a distributed glim bake as a Kubernetes Indexed Job (docs/distributed.md
# "Kubernetes"): completions = parallelism = the step's shards; each pod's shard is its
# JOB_COMPLETION_INDEX, which glimcook shard run reads when --index is not given. A pod that
# fails is retried (backoffLimit) and recomputes its shard's part with the same bytes.
# ${STEP}, ${WIDTH}, ${WORK_DIR}, ${IMAGE} and ${CLAIM} are filled in by bake.sh (envsubst).
apiVersion: batch/v1
kind: Job
metadata:
  name: glim-shard-${STEP}
  labels: {app: glim-bake}
spec:
  completionMode: Indexed
  completions: ${WIDTH}
  parallelism: ${WIDTH}
  backoffLimit: 6
  template:
    metadata:
      labels: {app: glim-bake}
    spec:
      restartPolicy: Never
      containers:
        - name: shard
          image: ${IMAGE}
          command: ["glimcook", "shard", "run", "${WORK_DIR}", "--step", "${STEP}"]
          volumeMounts:
            - {name: work, mountPath: /bake}
      volumes:
        - name: work
          persistentVolumeClaim: {claimName: ${CLAIM}}   # ReadWriteMany: every pod sees the work directory
