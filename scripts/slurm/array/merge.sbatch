#!/usr/bin/env bash
# The merge of one step, after its shard array (afterok); then the next step is submitted.
# Slurm copies a batch script before it runs, so GLIM_SLURM_ARRAY_DIR (set by submit_step.sh's
# --export=ALL environment, or here from SLURM_SUBMIT_DIR) locates submit_step.sh.
#SBATCH --ntasks=1
#SBATCH --open-mode=append
set -euo pipefail
"${GLIMCOOK:-glimcook}" shard merge "$1" --step "$2" >/dev/null
exec bash "${GLIM_SLURM_ARRAY_DIR:?set by submit.sh}/submit_step.sh" "$1"
