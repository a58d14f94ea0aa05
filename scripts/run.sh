#!/usr/bin/env bash
# Sets up if needed, builds, and runs tactex. Without arguments it runs the main job: today
# the example insertion-cell tree. With arguments they go to tactex unchanged.
set -euo pipefail
root_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root_dir/scripts/setup.sh"
if [[ $# -eq 0 ]]; then
  set -- exec "$root_dir/examples/trees/insertion_cell.xml"
fi
exec "$root_dir/build/bin/tactex" "$@"
