#!/bin/bash
# The wet_drum campaign (doc/examples_scenes.rst): the drum dry and wet, each in results/<case>/, at the
# Froude numbers of in.wet_drum (a case whose log says it is done is kept); then the table and the figures.
#   bash examples/wet_drum/run.sh [Bo ...]        (after `source build/env.sh`; default Bo: 1 4)
set -euo pipefail
HERE="$(cd "$(dirname "$0")" && pwd)"
ROOT="$(dirname "$(dirname "$HERE")")"
RES="$HERE/results"
run() {  # run CASE [lmp -var ...]: the log without this machine's paths; a finished case is kept
  local dir="$RES/$1"; shift
  grep -qs "^drum: done" "$dir/log.lammps" && return 0
  mkdir -p "$dir"
  (cd "$dir" && nice -n 19 lmp -in "$HERE/in.wet_drum" -var plugin granularwetplugin.so -echo none -screen none \
     -log log.lammps "$@")
  sed -i "s#$ROOT/##g; s#$HOME#~#g" "$dir/log.lammps"
  gzip -f "$dir"/drum_*.dump
}
run dry
for bo in ${@:-1 4}; do run "Bo$bo" -var Bo "$bo"; done
/usr/bin/python3 -m granular_wet.scenes drum "$RES" --doc "$ROOT/doc" --R 7.5
