#!/usr/bin/env bash
# The one sweep call of the example campaigns (examples/*/run_*.sh):
#   bash tools/run_sweep.sh GRID INPUT OUT DEFAULT_JOBS [budget] [jobs]
# Points run one rank each (--np 0), niced (NICE, default 19), from a frozen copy of the plugin; each
# checkpoints itself into OUT/<tag>/ and resumes there on the next call. ONLY='pattern,...' runs just the
# matching tags; progress every PROGRESS seconds (default 60).
set -euo pipefail
[ $# -ge 4 ] || { echo "usage: bash tools/run_sweep.sh GRID INPUT OUT DEFAULT_JOBS [budget] [jobs]" >&2; exit 2; }
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
[ -f "$ROOT/build/env.sh" ] || bash "$ROOT/tools/setup.sh"
. "$ROOT/build/env.sh"
exec /usr/bin/python3 -m granular_wet.sweep --grid "$1" --input "$2" --out "$3" --np 0 --jobs "${6:-$4}" \
  --nice "${NICE:-19}" --plugin "$ROOT/build/granularwetplugin.so" --budget "${5:-2h}" \
  --progress-interval "${PROGRESS:-60}" ${ONLY:+--only "$ONLY"}
