#!/usr/bin/env bash
# Sets up if needed, builds the tactex program (and the libraries it links, not the tests or
# benchmarks), and runs it. Without arguments it runs the main job: one insertion mission
# (`tactex run`, the shipped tree, object 0, Simbody world). With arguments they go to tactex
# unchanged.
set -euo pipefail
root_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${TACTEX_BUILD_DIR:-$root_dir/build}
"$root_dir/scripts/setup.sh" --target tactex
if [[ $# -eq 0 ]]; then
  set -- run --out "$root_dir/build/tactex_run"
fi
exec "$build_dir/bin/tactex" "$@"
