#!/usr/bin/env bash
# The main job: set-up (idempotent), then a small wet flow curve: P* = 2 at I = 0.1, 0.03 and 0.01,
# N = 1000 grains, stress-controlled shear with the campaign's point script (examples/flow_curves/
# in.flow_point: 0.5 strain of transient, 1 to 1.5 strain of steady shear per point), two points at a
# time on one core each, progress every 20 s. Prints mu* and Phi with block-transform error bars and
# writes runs/main_job/flow_curves.png beside the paper's points. A rerun continues or reuses the points.
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$ROOT/tools/setup.sh"
. "$ROOT/build/env.sh"
out=$ROOT/runs/main_job
mkdir -p "$out"
rc=0
/usr/bin/python3 -m granular_wet.sweep --grid "$ROOT/examples/flow_curves/main_job.json" \
  --input "$ROOT/examples/flow_curves/in.flow_point" --out "$out" --np 0 --jobs "${GRANULAR_WET_NP:-2}" \
  --plugin "$ROOT/build/granularwetplugin.so" --progress-interval 20 || rc=$?
/usr/bin/python3 -m granular_wet.campaign report --grid "$ROOT/examples/flow_curves/main_job.json" \
  --points "$out" --csv "$out/flow_curves.csv" --doc "$out" --print
exit $rc
