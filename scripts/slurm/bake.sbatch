#!/usr/bin/env bash
# A distributed glim bake in one Slurm allocation (docs/distributed.md "Slurm"): one srun step
# per protocol step, as many tasks as the step has shards, each task's shard its SLURM_PROCID.
#   sbatch --ntasks=N scripts/slurm/bake.sbatch SCENE.gltf LEVEL.glim|OUTDIR WORK_DIR [bake options]
# SCENE, the outputs and WORK_DIR must be on a file system every node sees. GLIMCOOK names the
# glimcook binary (default: glimcook on PATH). Requeued (--requeue, or scontrol requeue) it goes
# on from the work directory: every step already merged there is taken as it is.
#SBATCH --job-name=glim-bake
#SBATCH --ntasks=2
#SBATCH --requeue
#SBATCH --open-mode=append
set -euo pipefail
if [ $# -lt 3 ]; then
  echo "usage: sbatch [--ntasks N] bake.sbatch SCENE.gltf LEVEL.glim|OUTDIR WORK_DIR [bake options]" >&2
  exit 1
fi
scene=$1 out=$2 dir=$3
shift 3
glimcook=${GLIMCOOK:-glimcook}
shards=${SLURM_NTASKS:-1}
threads=${SLURM_CPUS_PER_TASK:-0}

# The manifest, and the first step that needs work (the same on a requeue: init is idempotent).
"$glimcook" shard init "$dir" "$scene" -o "$out" --shards "$shards" "$@"
while :; do
  next=$("$glimcook" shard next "$dir")
  read -r step width label <<<"$next"
  [ "$step" = done ] && break
  echo "glim-bake: step $step ($label), $width task(s)"
  # A task that dies fails the step (and the job: requeue it, or rerun the shard by hand).
  srun --ntasks="$width" --kill-on-bad-exit=1 \
    bash -c 'exec "$0" shard run "$1" --step "$2" --index "$SLURM_PROCID" --threads "$3"' \
    "$glimcook" "$dir" "$step" "$threads"
  srun --ntasks=1 "$glimcook" shard merge "$dir" --step "$step" --threads "$threads" >/dev/null
done
echo "glim-bake: done: $out"
