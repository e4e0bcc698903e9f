#!/usr/bin/env bash
# Continue the virtual-rheometer points (in.shear_cell) for a wall-time budget (default 2h):
#   bash examples/shear_cell/run_cell.sh [budget] [jobs]      e.g. 1:30:00 1
# The points of cell.json (GRID=... for another grid) run one rank each, one at a time by default,
# niced, each checkpointing itself into examples/shear_cell/results/<tag>/ (OUT=... elsewhere) and
# resuming there on the next invocation. ONLY='I0.1_*' runs just the matching tags. Then:
#   /usr/bin/python3 -m granular_wet.hypotheses report      (tables and figures of doc/hypotheses.rst)
set -euo pipefail
HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
ROOT=$(cd "$HERE/../.." && pwd)
[ -f "$ROOT/build/env.sh" ] || bash "$ROOT/tools/setup.sh"
. "$ROOT/build/env.sh"
exec /usr/bin/python3 -m granular_wet.sweep --grid "${GRID:-$HERE/cell.json}" --input "$HERE/in.shear_cell" \
  --out "${OUT:-$HERE/results}" --np 0 --jobs "${2:-1}" --nice "${NICE:-19}" \
  --plugin "$ROOT/build/granularwetplugin.so" --budget "${1:-2h}" --progress-interval "${PROGRESS:-60}" \
  ${ONLY:+--only "$ONLY"}
