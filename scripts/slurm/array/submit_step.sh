#!/usr/bin/env bash
# Submits the work directory's next step: an array of shard tasks, and its merge after them
# (afterok). The merge job runs this script again for the step after it. Prints the job ids.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
dir=$1
glimcook=${GLIMCOOK:-glimcook}
# shellcheck disable=SC2086
opts=(${GLIM_SBATCH_OPTIONS:-})
next=$("$glimcook" shard next "$dir")
read -r step width label <<<"$next"
if [ "$step" = done ]; then
  echo "glim-bake: done"
  exit 0
fi
export GLIMCOOK="$glimcook" GLIM_SLURM_ARRAY_DIR="$here"
array=$(sbatch --parsable "${opts[@]}" --job-name="glim-shard-$step" --requeue --array="0-$((width - 1))" \
  --export=ALL "$here/run_shard.sbatch" "$dir" "$step")
merge=$(sbatch --parsable "${opts[@]}" --job-name="glim-merge-$step" --dependency="afterok:${array%%;*}" \
  --export=ALL "$here/merge.sbatch" "$dir" "$step")
echo "glim-bake: step $step ($label): shards job ${array%%;*}, merge job $merge"
