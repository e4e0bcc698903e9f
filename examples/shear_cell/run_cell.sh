#!/usr/bin/env bash
# Continue the virtual-rheometer points (in.shear_cell) for a wall-time budget (default 2h):
#   bash examples/shear_cell/run_cell.sh [budget] [jobs]      e.g. 1:30:00 1
# The points of cell.json (GRID=... for another grid) run one rank each, one at a time by default,
# niced, each checkpointing itself into examples/shear_cell/results/<tag>/ (OUT=... elsewhere) and
# resuming there on the next invocation. ONLY='I0.1_*' runs just the matching tags. Then:
#   /usr/bin/python3 -m granular_wet.hypotheses report      (tables and figures of doc/hypotheses.rst)
set -euo pipefail
HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
exec bash "$HERE/../../tools/run_sweep.sh" "${GRID:-$HERE/cell.json}" "$HERE/in.shear_cell" "${OUT:-$HERE/results}" 1 "$@"
