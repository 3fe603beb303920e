#!/usr/bin/env bash
# Drives a distributed glim bake on Kubernetes: for each step, an Indexed Job of shards, then a
# merge Job, waiting for each to complete. The work directory lives on a ReadWriteMany volume
# mounted at /bake in every pod, and here at LOCAL_MOUNT (to read the next step).
#   IMAGE=registry/glim:tag CLAIM=glim-work LOCAL_MOUNT=/mnt/bake \
#     scripts/k8s/bake.sh SHARDS /bake/scene/level.gltf /bake/out/level.glim /bake/work [bake options]
# The init step runs as a pod too (glimcook shard init in a one-off Job would do); here it is
# run where this script runs, against LOCAL_MOUNT, with the paths as the pods see them.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
shards=$1 scene=$2 out=$3 dir=$4
shift 4
: "${IMAGE:?the container image with glimcook}" "${CLAIM:?the ReadWriteMany claim}" "${LOCAL_MOUNT:?where /bake is mounted here}"
local_dir="$LOCAL_MOUNT${dir#/bake}"
kubectl run glim-init --rm -i --restart=Never --image="$IMAGE" \
  --overrides="{\"spec\":{\"volumes\":[{\"name\":\"work\",\"persistentVolumeClaim\":{\"claimName\":\"$CLAIM\"}}],\"containers\":[{\"name\":\"glim-init\",\"image\":\"$IMAGE\",\"command\":[\"glimcook\",\"shard\",\"init\",\"$dir\",\"$scene\",\"-o\",\"$out\",\"--shards\",\"$shards\"$(printf ',"%s"' "$@")],\"volumeMounts\":[{\"name\":\"work\",\"mountPath\":\"/bake\"}]}]}}"
export IMAGE CLAIM WORK_DIR="$dir"
while :; do
  read -r STEP WIDTH label <<<"$(glimcook shard next "$local_dir")"
  [ "$STEP" = done ] && break
  export STEP WIDTH
  echo "glim-bake: step $STEP ($label), $WIDTH pod(s)"
  envsubst <"$here/shard-step-job.yaml" | kubectl apply -f -
  kubectl wait --for=condition=complete --timeout=24h "job/glim-shard-$STEP"
  envsubst <"$here/merge-step-job.yaml" | kubectl apply -f -
  kubectl wait --for=condition=complete --timeout=1h "job/glim-merge-$STEP"
done
echo "glim-bake: done: $out"
