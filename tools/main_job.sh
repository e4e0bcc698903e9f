#!/usr/bin/env bash
# The main job: set-up (idempotent), then one stress-controlled wet shear point (N = 1000, P* = 1,
# I = 0.1) on 2 MPI ranks, printing mu* and Phi. Output in runs/main_job/.
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$ROOT/tools/setup.sh"
. "$ROOT/build/env.sh"
out=$ROOT/runs/main_job
mkdir -p "$out"
cd "$out"
NP=${GRANULAR_WET_NP:-2}
mpirun -np "$NP" lmp -in "$ROOT/examples/shear_point/in.shear_point" -var plugin "$ROOT/build/granularwetplugin.so" \
  -log log.lammps | grep -E "RESULT|ERROR|WARNING|^ +[0-9]+ " 
