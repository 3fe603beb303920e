#!/usr/bin/env bash
# The job-array form of a distributed glim bake (docs/distributed.md "Slurm job arrays"): each
# step is a job array with one task per shard (the shard is SLURM_ARRAY_TASK_ID), its merge a
# job that runs --dependency=afterok on the array and, once merged, submits the next step's
# array and merge. No job waits on another's node; a failed shard task can be requeued alone.
#   scripts/slurm/array/submit.sh SHARDS SCENE.gltf LEVEL.glim|OUTDIR WORK_DIR [bake options]
# GLIMCOOK names the glimcook binary; extra sbatch options in GLIM_SBATCH_OPTIONS.
set -euo pipefail
if [ $# -lt 4 ]; then
  echo "usage: submit.sh SHARDS SCENE.gltf LEVEL.glim|OUTDIR WORK_DIR [bake options]" >&2
  exit 1
fi
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
shards=$1 scene=$2 out=$3 dir=$4
shift 4
glimcook=${GLIMCOOK:-glimcook}
"$glimcook" shard init "$dir" "$scene" -o "$out" --shards "$shards" "$@" >/dev/null
export GLIM_SLURM_ARRAY_DIR="$here"
exec bash "$here/submit_step.sh" "$dir"
