#!/usr/bin/env bash
# Builds the libFuzzer targets with clang and runs each for SECONDS (default 60), seeded with
# the shipped trees. Prints libFuzzer's final statistics (executions, coverage) per target.
set -euo pipefail
root_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
seconds=${1:-60}
build_dir=$root_dir/build-fuzz
"$root_dir/scripts/setup.sh" --no-build
if [[ ! -f $build_dir/build.ninja ]]; then
  CC=clang CXX=clang++ cmake -S "$root_dir" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DTACTEX_FUZZ=ON -DTACTEX_EXECUTIVE_ONLY=ON -DTACTEX_BUILD_TESTS=OFF \
    -DTACTEX_BUILD_BENCHMARKS=OFF >/dev/null
fi
cmake --build "$build_dir" --target fuzz_xml_loader fuzz_script_parser -- -j"$(nproc)" >/dev/null

corpus=$(mktemp -d)
trap 'rm -rf "$corpus"' EXIT
mkdir -p "$corpus/xml" "$corpus/script"
find "$root_dir/trees" "$root_dir/examples" -name '*.xml' -exec cp {} "$corpus/xml/" \;
{ grep -rhoE 'code="[^"]*"' "$root_dir/trees" "$root_dir/examples" 2>/dev/null || true; } | sed 's/^code="//; s/"$//' |
  awk '{ f = sprintf("%s/script/seed%04d", dir, NR); print > f; close(f) }' dir="$corpus"
for target in fuzz_xml_loader fuzz_script_parser; do
  seeds=$corpus/xml
  [[ $target == fuzz_script_parser ]] && seeds=$corpus/script
  echo "== $target for ${seconds}s"
  "$build_dir/bin/$target" -max_total_time="$seconds" -print_final_stats=1 -rss_limit_mb=2048 \
    "$seeds" 2>&1 | grep -E '^(stat::number_of_executed_units|stat::peak_rss_mb|#[0-9]+ *DONE)|ERROR|SUMMARY' || true
done
