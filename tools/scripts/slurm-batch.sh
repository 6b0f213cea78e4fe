#!/usr/bin/env bash
# A Slurm job array over a glossa job file: array task I of N runs `glossa batch --shard I/N`,
# so the N tasks together run every job exactly once; --resume makes a resubmitted array
# (after a node failure, a time limit) skip what is complete. The job file and its outputs
# must be on a file system every node sees.
#   sbatch --array=1-8 --cpus-per-task=4 tools/scripts/slurm-batch.sh sweep.jsonl
# GLOSSA: the glossa program (default: glossa on PATH). Other arguments go to glossa batch.
#SBATCH --job-name=glossa-batch
#SBATCH --cpus-per-task=2
#SBATCH --output=glossa-batch-%A_%a.log
set -euo pipefail
jobs_file=${1:?usage: sbatch --array=1-N tools/scripts/slurm-batch.sh JOBS.jsonl [glossa batch options]}
shift
: "${SLURM_ARRAY_TASK_ID:?not in a Slurm job array (sbatch --array=1-N)}"
: "${SLURM_ARRAY_TASK_COUNT:?not in a Slurm job array (sbatch --array=1-N)}"
# Arrays may start at 0 or 1 (--array=0-7 or 1-8): the shard counts from the array's first index.
shard=$(( SLURM_ARRAY_TASK_ID - ${SLURM_ARRAY_TASK_MIN:-1} + 1 ))
exec "${GLOSSA:-glossa}" batch "$jobs_file" --shard "$shard/$SLURM_ARRAY_TASK_COUNT" \
  --jobs "${SLURM_CPUS_PER_TASK:-1}" --resume "$@"
