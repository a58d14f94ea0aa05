#!/usr/bin/env bash
# The merge job of a tactex campaign run as a job array: joins OUT/shards/*/campaign.sqlite
# into OUT/merged/campaign.sqlite (refusing duplicates and mismatched configurations) and
# writes the report there. Submit it to depend on the array:
#
#   sbatch --dependency=afterok:ARRAY_JOB_ID scripts/slurm/merge.sbatch OUT [--reference NAME]
#
# TACTEX names the tactex program (default: tactex on the PATH).
#SBATCH --job-name=tactex-campaign-merge
#SBATCH --cpus-per-task=1
set -euo pipefail
if (( $# < 1 )); then
  echo "usage: sbatch merge.sbatch OUT [--reference NAME]" >&2
  exit 64
fi
out=$1
shift
tactex=${TACTEX:-tactex}
shards=("$out"/shards/*)
[[ -e ${shards[0]} ]] || { echo "merge.sbatch: no shard folder in $out/shards" >&2; exit 1; }
"$tactex" campaign merge "$out/merged" "${shards[@]}"
"$tactex" campaign report "$out/merged" "$@"
