#!/usr/bin/env bash
# Replace this machine's paths in a finished or paused point's logs and records by repository-relative
# names before they are committed (the sweep runs frozen copies of the input and the plugin from the
# user's cache):  bash examples/shear_cell/sanitize_paths.sh examples/shear_cell/results/<tag> ...
# Only for folders whose LAMMPS job has ended (sed -i replaces the files a running job writes to).
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
for d in "$@"; do
  for f in "$d"/log.*.lammps "$d"/stdout.txt "$d"/segments.json "$d"/result.json "$d"/failed.json; do
    [ -f "$f" ] || continue
    sed -i -E -e "s#[^ \"']*/granular_wet/inputs/[0-9a-f]+-(in\.[A-Za-z0-9_.]+)#examples/shear_cell/\1#g" \
      -e "s#[^ \"']*/granular_wet/plugins/granularwet-[0-9a-f]+-plugin\.so#granularwetplugin.so#g" \
      -e "s#${ROOT}/##g" -e "s#${ROOT}#.#g" "$f"
  done
done
