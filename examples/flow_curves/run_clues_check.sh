#!/usr/bin/env bash
# The check of the clue 2 and 4 options (examples/flow_curves/clues_check.json): a short point of each,
# one at a time, niced. The sweep is stopped (SIGTERM) once the migration point has its first
# checkpoint, then run again: that point resumes from it, the others start. Then:
#   /usr/bin/python3 -m granular_wet.hypotheses report    (doc/hypotheses_cost.inc: the options' CPU factors)
set -euo pipefail
HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
OUT=$HERE/results/clues_check
bash "$HERE/../../tools/run_sweep.sh" "$HERE/clues_check.json" "$HERE/in.flow_point" "$OUT" 1 "${1:-3h}" 1 &
pid=$!
until [ -f "$OUT/I0.1_P2_mig/point.restart" ] || ! kill -0 $pid 2>/dev/null; do sleep 2; done
kill -TERM $pid 2>/dev/null || true
wait $pid || true
exec bash "$HERE/../../tools/run_sweep.sh" "$HERE/clues_check.json" "$HERE/in.flow_point" "$OUT" 1 "${1:-3h}" 1
