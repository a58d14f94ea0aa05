#!/usr/bin/env bash
# Sets up if needed, builds, and runs tactex. Without arguments it runs the main job: one
# insertion mission (`tactex run`, the shipped tree, object 0, Simbody world). With arguments
# they go to tactex unchanged.
set -euo pipefail
root_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root_dir/scripts/setup.sh"
if [[ $# -eq 0 ]]; then
  set -- run --out "$root_dir/build/tactex_run"
fi
exec "$root_dir/build/bin/tactex" "$@"
