# The merge of one step: a single pod, run once the step's Indexed Job is complete.
apiVersion: batch/v1
kind: Job
metadata:
  name: glim-merge-${STEP}
  labels: {app: glim-bake}
spec:
  completions: 1
  backoffLimit: 3
  template:
    metadata:
      labels: {app: glim-bake}
    spec:
      restartPolicy: Never
      containers:
        - name: merge
          image: ${IMAGE}
          command: ["glimcook", "shard", "merge", "${WORK_DIR}", "--step", "${STEP}"]
          volumeMounts:
            - {name: work, mountPath: /bake}
      volumes:
        - name: work
          persistentVolumeClaim: {claimName: ${CLAIM}}
