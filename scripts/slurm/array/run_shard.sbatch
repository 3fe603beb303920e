#!/usr/bin/env bash
# One shard of one step: SLURM_ARRAY_TASK_ID is the shard. Submitted by submit_step.sh.
#SBATCH --ntasks=1
#SBATCH --open-mode=append
set -euo pipefail
exec "${GLIMCOOK:-glimcook}" shard run "$1" --step "$2" --index "${SLURM_ARRAY_TASK_ID:?not an array task}" \
  --threads "${SLURM_CPUS_PER_TASK:-0}"
