#!/usr/bin/env bash
# Submits a tactex campaign to Slurm: a job array of SHARDS tasks (campaign.sbatch, one shard
# each) and a merge job that runs when every task has succeeded (merge.sbatch), and prints the
# two job IDs. OUT must be a folder every node sees; shards need nothing else but the tactex
# program and the trees.
#
#   scripts/slurm/submit_campaign.sh OUT SHARDS [tactex campaign options...]
#   e.g. scripts/slurm/submit_campaign.sh /shared/c1 16 --sim kinematic --jobs-per-task 2
#
# --jobs-per-task N gives each task N CPUs and N workers (default 1). Other sbatch options go
# in SBATCH_* environment variables (SBATCH_PARTITION, SBATCH_TIMELIMIT, ...). TACTEX names
# the tactex program (default: the one on the PATH, else this checkout's build/bin/tactex).
set -euo pipefail
if (( $# < 2 )); then
  echo "usage: submit_campaign.sh OUT SHARDS [tactex campaign options...]" >&2
  exit 64
fi
here=$(cd "$(dirname "$0")" && pwd)
out=$(mkdir -p "$1" && cd "$1" && pwd)
shards=$2
shift 2
[[ $shards =~ ^[1-9][0-9]*$ ]] || { echo "submit_campaign.sh: SHARDS '$shards' is not a count" >&2; exit 64; }
cpus=1
options=()
while (( $# > 0 )); do
  if [[ $1 == --jobs-per-task ]]; then
    cpus=$2
    shift 2
  else
    options+=("$1")
    shift
  fi
done
if [[ -z ${TACTEX:-} ]]; then
  TACTEX=$(command -v tactex || echo "$here/../../build/bin/tactex")
fi
TACTEX=$(cd "$(dirname "$TACTEX")" && pwd)/$(basename "$TACTEX")
[[ -x $TACTEX ]] || { echo "submit_campaign.sh: no tactex program at $TACTEX (set TACTEX)" >&2; exit 1; }
mkdir -p "$out/logs"
array=$(sbatch --parsable --array="1-$shards" --cpus-per-task="$cpus" \
  --export=ALL,TACTEX="$TACTEX" --output="$out/logs/shard-%A_%a.out" \
  "$here/campaign.sbatch" "$out" "${options[@]}")
array=${array%%;*}
merge=$(sbatch --parsable --dependency="afterok:$array" --export=ALL,TACTEX="$TACTEX" \
  --output="$out/logs/merge-%j.out" "$here/merge.sbatch" "$out")
merge=${merge%%;*}
echo "array $array merge $merge"
