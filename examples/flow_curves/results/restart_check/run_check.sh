#!/usr/bin/env bash
# Checkpoints of a committed campaign point with and without the lost bridges: continue the point from its
# committed point.restart for 5 more checkpoints, one per Nfreq = 41600 steps (0.2 strain at I = 0.03;
# at I = 0.003 with samples every 2e-4 strain instead of 1e-3, 0.02 strain), with the plugin given (and only that
# one: LAMMPS_PLUGIN_PATH, which build/env.sh sets, would load the build's plugin first).
#   bash run_check.sh TAG PLUGIN OUT      e.g. I0.003_P2 build/granularwetplugin.so I0.003_P2_fixed
# TAG I0.003_P2 or I0.03_P2. Run from the repository root; OUT is made beside this script.
set -euo pipefail
HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
ROOT=$(cd "$HERE/../../../.." && pwd)
tag=$1; plugin=$(realpath "$2"); out=$HERE/$3
# I0.003_P2 as it was first run (its rerun replaced it in results/campaign)
src=$ROOT/examples/flow_curves/results/campaign
case $tag in
  I0.003_P2) src=$src"_fixed/before"; args=(-var I 0.003 -var max_strain 5.1 -var discard 0.5 -var sample 2e-4 -var ckpt 4.16e7) ;;
  I0.03_P2) args=(-var I 0.03 -var max_strain 21.2 -var sample 0.002 -var ckpt 4.16e7) ;;
  *) echo "unknown tag $tag" >&2; exit 2 ;;
esac
mkdir -p "$out"
cp "$src/$tag/point.restart" "$out/"
cd "$out"
LAMMPS_PLUGIN_PATH= lmp -in "$ROOT/examples/flow_curves/in.flow_point" -log log.1.lammps -screen none -var Pstar 2.0 "${args[@]}" \
  -var plugin "$plugin"
rm -f point.restart    # 1 MB each; the committed one is the start
