#!/bin/bash
# Analyse a folder of scans as a Slurm job array: each of the N array tasks
# runs `toporoot batch --shard i/N` (a deterministic share of the samples, in
# name order) into its own folder; a last job merges the shards' tables.
#
#   sbatch --array=1-16 Examples/Slurm/toporoot-array.sh /data/scans /data/results
#   # when all tasks are done (or: sbatch --dependency=afterok:<array job id> ...):
#   toporoot batch --merge /data/results/shard-*/ --out /data/results/all
#
# A task that is killed (time limit, preemption) is resumed by resubmitting
# the same array: finished samples are skipped. Each task uses -j ${SLURM_CPUS_PER_TASK}
# parallel analyses; memory is about 1.2 GB per analysis of a 400^3 scan.
#SBATCH --job-name=toporoot
#SBATCH --cpus-per-task=2
#SBATCH --mem=4G
#SBATCH --time=02:00:00
#SBATCH --output=toporoot-%A_%a.log
set -euo pipefail
samples=${1:?usage: sbatch --array=1-N toporoot-array.sh SAMPLES RESULTS [analyze options]}
results=${2:?usage: sbatch --array=1-N toporoot-array.sh SAMPLES RESULTS [analyze options]}
shift 2
mkdir -p "$results"
: "${SLURM_ARRAY_TASK_ID:?run this script with sbatch --array=1-N}"
: "${SLURM_ARRAY_TASK_COUNT:?run this script with sbatch --array=1-N}"
exec toporoot batch "$samples" --out "$results/shard-$SLURM_ARRAY_TASK_ID" \
  --shard "$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT" -j "${SLURM_CPUS_PER_TASK:-1}" --no-progress "$@"
