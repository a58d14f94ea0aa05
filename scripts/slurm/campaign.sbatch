#!/usr/bin/env bash
# One shard of a tactex campaign, as one task of a Slurm job array: task K of N runs
# `tactex campaign ... --shard K/N --out OUT/shards/K`, on the CPUs the task was given.
# Rerunning a task (or the whole array) continues its shard where it stopped.
#
#   sbatch --array=1-N scripts/slurm/campaign.sbatch OUT [tactex campaign options...]
#
# scripts/slurm/submit_campaign.sh submits this array and the merge job after it.
# TACTEX names the tactex program (default: tactex on the PATH).
#SBATCH --job-name=tactex-campaign
#SBATCH --cpus-per-task=1
set -euo pipefail
if (( $# < 1 )); then
  echo "usage: sbatch --array=1-N campaign.sbatch OUT [tactex campaign options...]" >&2
  exit 64
fi
out=$1
shift
: "${SLURM_ARRAY_TASK_ID:?not a job array task (submit with sbatch --array=1-N)}"
: "${SLURM_ARRAY_TASK_COUNT:?not a job array task}"
# Shards are 1..N whatever the array's first index (--array=0-3 or 1-4).
shard=$((SLURM_ARRAY_TASK_ID - ${SLURM_ARRAY_TASK_MIN:-1} + 1))
count=$SLURM_ARRAY_TASK_COUNT
echo "tactex campaign shard $shard/$count of job $SLURM_ARRAY_JOB_ID on $(hostname)" >&2
exec "${TACTEX:-tactex}" campaign "$@" --jobs "${SLURM_CPUS_PER_TASK:-1}" \
  --shard "$shard/$count" --out "$out/shards/$shard"
