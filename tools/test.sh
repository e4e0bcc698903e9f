#!/usr/bin/env bash
# The whole test suite, from a fresh clone on a fresh Debian 12 machine:
#   set-up (idempotent: Debian packages, LAMMPS 4 Feb 2025 cached, the plugin), ctest (unit, LAMMPS, MPI,
#   python), then the build check against LAMMPS 4 Jul 2026 (skipped, and said so, when its source
#   cannot be had here).
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
start=$(date +%s)

bash "$ROOT/tools/setup.sh"
. "$ROOT/build/env.sh"
(cd "$ROOT/build" && cmake --build . -j "$(nproc)" >/dev/null)

echo "[test] ctest (LAMMPS 4 Feb 2025)"
rc=0
(cd "$ROOT/build" && ctest --output-on-failure --timeout 1800 -j 2) || rc=$?

echo "[test] plugin build against LAMMPS 4 Jul 2026"
set +e
LAMMPS_VERSION=20260704 GRANULAR_WET_TESTS=OFF bash "$ROOT/tools/setup.sh"
rc26=$?
set -e
case $rc26 in
  0) echo "[test] LAMMPS 4 Jul 2026: plugin builds; smoke run:"
     smoke=$( . "$ROOT/build-20260704/env.sh" && cd "$(mktemp -d)" &&
              lmp -in "$ROOT/tests/smoke/in.two_grains" -var plugin "$ROOT/build-20260704/granularwetplugin.so" \
                  -echo none 2>&1 | grep -E "^SMOKE|ERROR" ) || true
     echo "$smoke"
     case "$smoke" in
       *"SMOKE F/F0 = 0.1860"*) ;;
       *) echo "[test] FAILED: smoke run against LAMMPS 4 Jul 2026 (expected F/F0 = 0.1860)"; rc=1 ;;
     esac ;;
  3) echo "[test] LAMMPS 4 Jul 2026: its Debian source package cannot be had on this machine: build check skipped" ;;
  *) echo "[test] FAILED: the plugin does not build against LAMMPS 4 Jul 2026 (setup exit $rc26)"; rc=1 ;;
esac

echo "[test] done in $(( $(date +%s) - start )) s"
exit $rc
