#!/bin/bash
# The wet_pour campaign (doc/examples_scenes.rst): one dry pour, then the collapse of the same column dry and
# wet at two Bond numbers, each in results/<case>/ (a case with its final.dump is kept); then the table and
# the figures.
#   bash examples/wet_pour/run.sh [Bo ...]        (after `source build/env.sh`; default Bo: 1 4)
set -euo pipefail
HERE="$(cd "$(dirname "$0")" && pwd)"
ROOT="$(dirname "$(dirname "$HERE")")"
RES="$HERE/results"
mkdir -p "$RES/dry"
run() {  # run CASE [lmp -var ...]: the log without this machine's paths; a finished case is kept
  local dir="$RES/$1"; shift
  [ -s "$dir/final.dump" ] && return 0
  (cd "$dir" && nice -n 19 lmp -in "$HERE/in.wet_pour" -var plugin granularwetplugin.so -echo none -screen none \
     -log log.lammps "$@")
  sed -i "s#$ROOT/##g; s#$HOME#~#g" "$dir/log.lammps"
}
run dry
for bo in ${@:-1 4}; do
  mkdir -p "$RES/Bo$bo"
  [ -s "$RES/Bo$bo/final.dump" ] || cp "$RES/dry/column.restart" "$RES/Bo$bo/"
  run "Bo$bo" -var Bo "$bo"
done
rm -f "$RES"/*/column.restart
/usr/bin/python3 -m granular_wet.scenes pour "$RES" --doc "$ROOT/doc" --W0 8
