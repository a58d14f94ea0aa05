#!/usr/bin/env bash
# Prints the link graph of the project's libraries and the tactex program as a mermaid
# flowchart (the README's Layout section shows it), from `cmake --graphviz` on a configured
# build tree. Fails when the graph has a cycle, or when estimation/, control/ or nodes/ includes a
# sim/ header (they are robot-side: they see the world only through robot/).
# Usage: scripts/dependency_graph.sh [BUILD_DIR]   (default: build)
set -euo pipefail

root_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${1:-$root_dir/build}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

(cd "$work" && cmake --graphviz="$work/graph.dot" "$build_dir" >/dev/null 2>&1)

# Edges "from to" between the project's libraries and the tactex program, by target name
# (tactex_x -> x); tests, benchmarks and examples are left out.
sed -n 's|.*// \(tactex[a-z_]*\) -> \(tactex[a-z_]*\).*|\1 \2|p' "$work/graph.dot" |
  sed 's/tactex_//g' |
  awk '$1 != $2 && $1 !~ /(_tests|_bench)$|^example_/' |
  sort -u >"$work/edges"

if ! tsort "$work/edges" >/dev/null 2>"$work/tsort.err"; then
  echo "dependency_graph.sh: the target graph has a cycle:" >&2
  cat "$work/tsort.err" >&2
  exit 1
fi
if grep -rn '#include "tactex/sim/' "$root_dir/estimation" "$root_dir/control" "$root_dir/nodes" >&2; then
  echo "dependency_graph.sh: estimation/, control/ or nodes/ includes sim/ (above)" >&2
  exit 1
fi

echo "flowchart TD"
while read -r from to; do
  echo "  $from --> $to"
done <"$work/edges"
