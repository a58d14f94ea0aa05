#!/usr/bin/env bash
# Fuzzes the XML loader and the script parser with libFuzzer (clang, ASan + UBSan).
#
#   scripts/fuzz.sh [SECONDS]                 each target for SECONDS (default 60)
#   scripts/fuzz.sh --runs N [SECONDS]        stop a target after N executions (or SECONDS)
#   scripts/fuzz.sh --merge [SECONDS]         afterwards, add what found new coverage to the
#                                             corpus in fuzz/corpus/ (commit the new files)
#   scripts/fuzz.sh --target fuzz_xml_loader  one target only (may be repeated)
#
# Each target starts from its corpus in fuzz/corpus/<target>/ plus seeds taken from the XML
# files under trees/ and examples/ (whichever exist). New inputs go to a scratch folder unless
# --merge is given. A crash, leak or sanitizer report keeps its input in build-fuzz/artifacts/,
# prints the report and makes the script exit 1. Each target's final statistics (executions,
# coverage, features, time) are printed; the whole log is in build-fuzz/logs/<target>.log.
set -euo pipefail
root_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${TACTEX_FUZZ_BUILD_DIR:-$root_dir/build-fuzz}

seconds=60
runs=0
merge=false
targets=()
while (($#)); do
  case $1 in
    --merge) merge=true ;;
    --runs) runs=$2; shift ;;
    --target) targets+=("$2"); shift ;;
    -h|--help) sed -n '2,15p' "${BASH_SOURCE[0]}"; exit 0 ;;
    *) seconds=$1 ;;
  esac
  shift
done
((${#targets[@]})) || targets=(fuzz_xml_loader fuzz_script_parser)

# shellcheck source=scripts/lib/build.sh
source "$root_dir/scripts/lib/build.sh"
"$root_dir/scripts/setup.sh" --no-build
CC=clang CXX=clang++ tactex_configure "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DTACTEX_FUZZ=ON -DTACTEX_EXECUTIVE_ONLY=ON -DTACTEX_BUILD_TESTS=OFF -DTACTEX_BUILD_BENCHMARKS=OFF
tactex_build "$build_dir" "${targets[@]}"

scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT

# Seeds from the trees shipped in this checkout; a folder that does not exist adds none.
seed_dirs=()
for dir in "$root_dir/trees" "$root_dir/examples"; do
  [[ -d $dir ]] && seed_dirs+=("$dir")
done
mkdir -p "$scratch/seeds/fuzz_xml_loader" "$scratch/seeds/fuzz_script_parser"
xml_files=()
if ((${#seed_dirs[@]})); then
  mapfile -t xml_files < <(find "${seed_dirs[@]}" -name '*.xml' -type f)
fi
index=0
for file in "${xml_files[@]}"; do
  cp "$file" "$scratch/seeds/fuzz_xml_loader/tree$((index++))"
done
# Every script attribute of those trees, with the XML escapes undone, is a script seed.
if ((${#xml_files[@]})); then
  { grep -ohE '(code|if|_skipIf|_successIf|_failureIf|_while|_onSuccess|_onFailure|_onHalted|_post)="[^"]*"' \
      "${xml_files[@]}" || true; } |
    sed -E 's/^[^=]*="//; s/"$//; s/&lt;/</g; s/&gt;/>/g; s/&quot;/"/g; s/&apos;/'"'"'/g; s/&amp;/\&/g' |
    awk '{ f = sprintf("%s/script%04d", dir, NR); print > f; close(f) }' \
      dir="$scratch/seeds/fuzz_script_parser"
fi

status=0
for target in "${targets[@]}"; do
  corpus=$root_dir/fuzz/corpus/$target
  found=$scratch/found/$target
  artifacts=$build_dir/artifacts/$target/
  log=$build_dir/logs/$target.log
  mkdir -p "$corpus" "$found" "$artifacts" "$(dirname "$log")"
  echo "== $target: ${seconds}s$( ((runs > 0)) && echo " or $runs executions"), corpus of $(find "$corpus" -type f | wc -l) inputs"
  start=$SECONDS
  # The first folder receives the new inputs; the others are only read.
  if "$build_dir/bin/$target" -max_total_time="$seconds" -runs="$((runs > 0 ? runs : -1))" \
      -print_final_stats=1 -rss_limit_mb=2048 -timeout=10 -artifact_prefix="$artifacts" \
      "$found" "$corpus" "$scratch/seeds/$target" >"$log" 2>&1; then
    outcome="no crash"
  else
    status=1
    outcome="FAILED, input kept in $artifacts"
    grep -E 'ERROR|SUMMARY|Test unit written' "$log" | head -20 || true
    tail -40 "$log"
  fi
  # The last status line has the coverage (cov) and features (ft); -print_final_stats the rest.
  awk -v target="$target" -v seconds="$((SECONDS - start))" -v outcome="$outcome" '
    /^#[0-9]+[[:space:]]/ { for (i = 1; i < NF; ++i) { if ($i == "cov:") cov = $(i + 1); if ($i == "ft:") ft = $(i + 1) } }
    /^stat::number_of_executed_units:/ { runs = $2 }
    /^stat::peak_rss_mb:/ { rss = $2 }
    END { printf "%s: %s executions in %s s, cov: %s ft: %s, peak RSS %s MB, %s\n", target, runs, seconds, cov, ft, rss, outcome }
  ' "$log"
  if $merge; then
    # -merge=1 keeps every input already in the corpus and adds those that bring new coverage.
    "$build_dir/bin/$target" -merge=1 -rss_limit_mb=2048 -timeout=10 "$corpus" "$found" \
      "$scratch/seeds/$target" >"$log.merge" 2>&1
    echo "merged: corpus of $(find "$corpus" -type f | wc -l) inputs ($(grep -oE 'MERGE-OUTER: [0-9]+ new files' "$log.merge" || echo 'see '"$log.merge"))"
  fi
done
exit "$status"
