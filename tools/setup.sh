#!/usr/bin/env bash
# Idempotent set-up of GRANULAR_WET on a Debian 12 machine:
#   Debian packages -> LAMMPS from Debian's source package (cached outside the clone) -> the plugin -> build/env.sh
# Usage: tools/setup.sh            (LAMMPS 4 Feb 2025, build dir ./build)
#        LAMMPS_VERSION=20260704 tools/setup.sh   (LAMMPS 4 Jul 2026, build dir ./build-20260704)
#        GRANULAR_WET_COMPILER=clang GRANULAR_WET_TESTS=OFF tools/setup.sh   (the plugin built with clang,
#                                                     build dir ./build-clang)
# Environment: GRANULAR_WET_CACHE (default ~/.cache/granular_wet), GRANULAR_WET_BUILD (plugin build dir),
#              GRANULAR_WET_JOBS (parallel build jobs, default nproc).
#              GRANULAR_WET_TESTS (ON/OFF: build the tests too, default ON).
#              GRANULAR_WET_COMPILER (gcc or clang: the compiler of the plugin, default gcc; LAMMPS itself
#              is always built with gcc).
# Exit codes: 0 ok, 2 bad usage, 3 something this machine cannot provide (a package, the LAMMPS source),
#             4 a build failed (message says which, and where the log is).
set -euo pipefail

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
export LAMMPS_VERSION=${LAMMPS_VERSION:-20250204}
. "$ROOT/tools/lammps_versions.sh"

CACHE=${GRANULAR_WET_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/granular_wet}
LMP_HOME=$CACHE/lammps-$LAMMPS_VERSION
COMPILER=${GRANULAR_WET_COMPILER:-gcc}
case $COMPILER in
  gcc) COMPILER_OPTS=(); SUFFIX= ;;
  clang) COMPILER_OPTS=(-D CMAKE_C_COMPILER=clang -D CMAKE_CXX_COMPILER=clang++); SUFFIX=-clang ;;
  *) printf '[setup] ERROR: GRANULAR_WET_COMPILER must be gcc or clang, got %s\n' "$COMPILER" >&2; exit 2 ;;
esac
if [ "$LAMMPS_VERSION" = 20250204 ]; then DEFAULT_BUILD=$ROOT/build$SUFFIX; else DEFAULT_BUILD=$ROOT/build$SUFFIX-$LAMMPS_VERSION; fi
BUILD=${GRANULAR_WET_BUILD:-$DEFAULT_BUILD}
JOBS=${GRANULAR_WET_JOBS:-$(nproc)}

say() { printf '[setup] %s\n' "$*"; }
die() { printf '[setup] ERROR: %s\n' "$*" >&2; exit "${2:-3}"; }

as_root() { if [ "$(id -u)" = 0 ]; then "$@"; elif command -v sudo >/dev/null; then sudo "$@"; else
  die "need root (or sudo) to run: $*"; fi; }

# ---------------------------------------------------------------- 1. Debian packages
PKGS=(build-essential cmake pkg-config xz-utils ca-certificates
      libopenmpi-dev openmpi-bin libfftw3-dev libgtest-dev libgmock-dev clang-format
      python3 python3-numpy python3-scipy python3-matplotlib python3-pytest
      python3-venv python3-pip python3-setuptools)
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  say "installing Debian packages: ${missing[*]}"
  as_root apt-get update -qq || die "apt-get update failed"
  DEBIAN_FRONTEND=noninteractive as_root apt-get install -y -qq --no-install-recommends "${missing[@]}" \
    || die "cannot install Debian packages: ${missing[*]}"
fi
# clang, for the check that the plugin also builds with it (tools/test.sh): wanted, not needed
if ! command -v clang++ >/dev/null; then
  say "installing Debian package: clang"
  { as_root apt-get update -qq && DEBIAN_FRONTEND=noninteractive as_root apt-get install -y -qq \
      --no-install-recommends clang; } || say "clang is not installable here: the clang build check is skipped"
fi
if [ "$COMPILER" = clang ] && ! command -v clang++ >/dev/null; then
  die "GRANULAR_WET_COMPILER=clang, but clang++ is not installed and cannot be installed"
fi

# ---------------------------------------------------------------- 2. LAMMPS source tarball
# deb-src entries for the suite that carries the wanted LAMMPS, derived from this machine's own Debian mirror.
SRC_LIST=/etc/apt/sources.list.d/granular-wet-src.sources
ensure_deb_src() {
  [ -f "$SRC_LIST" ] && grep -qw "$LMP_SUITE" "$SRC_LIST" && return 0
  local uri
  uri=$(grep -hs -E '^\s*URIs:' /etc/apt/sources.list.d/*.sources | awk '{print $2}' | grep -v -- '-security' | grep -m1 debian || true)
  [ -n "$uri" ] || uri=$(grep -hs -E '^\s*deb\s' /etc/apt/sources.list | awk '{print $2}' | grep -v -- '-security' | grep -m1 debian || true)
  [ -n "$uri" ] || die "no Debian mirror found in /etc/apt/sources.list{,.d}: cannot add deb-src entries"
  say "adding deb-src entries (trixie, sid) for $uri"
  as_root tee "$SRC_LIST" >/dev/null <<EOF
# Added by GRANULAR_WET tools/setup.sh: source packages only (for LAMMPS)
Types: deb-src
URIs: $uri
Suites: trixie sid
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
EOF
  as_root apt-get update -qq || die "apt-get update failed after adding $SRC_LIST"
}

fetch_tarball() {
  local dl=$CACHE/downloads tb=$CACHE/downloads/$LMP_TARBALL
  mkdir -p "$dl"
  if [ -f "$tb" ] && { [ -z "$LMP_SHA256" ] || echo "$LMP_SHA256  $tb" | sha256sum -c --status; }; then
    return 0
  fi
  ensure_deb_src
  say "fetching $LMP_TARBALL (Debian $LMP_SUITE source package of lammps)"
  # apt-get checks the hash from the Sources index; the small .dsc/.debian files may 404: only the tarball matters.
  local ver
  ver=$(apt-cache showsrc lammps 2>/dev/null | awk -v tb="$LMP_TARBALL" '/^Version:/{v=$2} $3==tb{print v; exit}')
  [ -n "$ver" ] || die "no Debian source package of lammps lists $LMP_TARBALL (is $LMP_SUITE in the deb-src entries of $SRC_LIST?)"
  (cd "$dl" && apt-get source --download-only -qq "lammps=$ver" >"$dl/apt-source.log" 2>&1) || true
  [ -f "$tb" ] || { rm -f "$tb"; die "could not download $LMP_TARBALL from Debian $LMP_SUITE (see $dl/apt-source.log)"; }
  if [ -n "$LMP_SHA256" ] && ! echo "$LMP_SHA256  $tb" | sha256sum -c --status; then
    mv "$tb" "$tb.bad"; die "$LMP_TARBALL has the wrong sha256 (expected $LMP_SHA256); moved to $tb.bad"
  fi
}

# ---------------------------------------------------------------- 3. LAMMPS build (cached)
LMP_OPTS=(-D CMAKE_BUILD_TYPE=Release -D BUILD_MPI=on -D BUILD_OMP=off -D BUILD_SHARED_LIBS=on
          -D LAMMPS_EXCEPTIONS=on -D PKG_PLUGIN=on -D PKG_GRANULAR=on -D PKG_EXTRA-FIX=on
          -D WITH_JPEG=off -D WITH_PNG=off -D WITH_FFMPEG=off -D WITH_CURL=off -D FFT=FFTW3)
stamp_of() { printf '%s\n' "$LMP_TARBALL" "${LMP_OPTS[@]}" | sha256sum | cut -c1-16; }

build_lammps() {
  # one build of a version at a time (two set-ups started together wait for each other); the
  # lock is released on return, so the plugin builds that follow run in parallel
  mkdir -p "$CACHE"
  exec 9>"$CACHE/lammps-$LAMMPS_VERSION.lock"
  flock 9
  local stamp; stamp=$(stamp_of)
  if [ -f "$LMP_HOME/stamp" ] && [ "$(cat "$LMP_HOME/stamp")" = "$stamp" ] && [ -x "$LMP_HOME/install/bin/lmp" ]; then
    say "LAMMPS $LMP_DATE cached in $LMP_HOME"
    exec 9>&-
    return 0
  fi
  fetch_tarball
  say "building LAMMPS $LMP_DATE into $LMP_HOME (takes several minutes)"
  rm -rf "$LMP_HOME"; mkdir -p "$LMP_HOME/src"
  tar -xf "$CACHE/downloads/$LMP_TARBALL" -C "$LMP_HOME/src"
  # some orig tarballs have one top folder, others (4 Jul 2026) none
  local top; top=$(ls -A "$LMP_HOME/src")
  if [ "$(echo "$top" | wc -l)" = 1 ] && [ -d "$LMP_HOME/src/$top" ]; then
    mv "$LMP_HOME/src/$top" "$LMP_HOME/src.tmp" && rmdir "$LMP_HOME/src" && mv "$LMP_HOME/src.tmp" "$LMP_HOME/src"
  fi
  [ -f "$LMP_HOME/src/cmake/CMakeLists.txt" ] || die "unexpected layout of $LMP_TARBALL (no cmake/CMakeLists.txt)" 4
  cmake -S "$LMP_HOME/src/cmake" -B "$LMP_HOME/build" -D CMAKE_INSTALL_PREFIX="$LMP_HOME/install" "${LMP_OPTS[@]}" \
    >"$LMP_HOME/configure.log" 2>&1 || die "LAMMPS configure failed: see $LMP_HOME/configure.log" 4
  cmake --build "$LMP_HOME/build" -j "$JOBS" >"$LMP_HOME/build.log" 2>&1 || die "LAMMPS build failed: see $LMP_HOME/build.log" 4
  cmake --install "$LMP_HOME/build" >"$LMP_HOME/install.log" 2>&1 || die "LAMMPS install failed: see $LMP_HOME/install.log" 4
  echo "$stamp" >"$LMP_HOME/stamp"
  exec 9>&-
}

# ---------------------------------------------------------------- 4. the plugin and build/env.sh
build_plugin() {
  say "building the plugin in $BUILD ($COMPILER)"
  mkdir -p "$BUILD"
  cmake -S "$ROOT" -B "$BUILD" -D CMAKE_BUILD_TYPE=Release \
    -D LAMMPS_SOURCE_DIR="$LMP_HOME/src" -D CMAKE_PREFIX_PATH="$LMP_HOME/install" \
    -D GRANULAR_WET_LAMMPS_VERSION="$LAMMPS_VERSION" -D GRANULAR_WET_TESTS="${GRANULAR_WET_TESTS:-ON}" \
    -D GRANULAR_WET_PYTHON=/usr/bin/python3 "${COMPILER_OPTS[@]}" \
    >"$BUILD/configure.log" 2>&1 \
    || { cat "$BUILD/configure.log" >&2; die "plugin configure failed" 4; }
  if ! cmake --build "$BUILD" -j "$JOBS" >"$BUILD/build.log" 2>&1; then
    grep -E "error|Error" "$BUILD/build.log" | head -n 40 >&2
    die "plugin build failed (log: $BUILD/build.log)" 4
  fi
  cat >"$BUILD/env.sh" <<EOF
# Source this file to use GRANULAR_WET (LAMMPS $LMP_DATE) from any folder.
export PATH="$LMP_HOME/install/bin:\$PATH"
# the build folder too: \`plugin load granularwetplugin.so\` (a bare name) is resolved by dlopen
export LD_LIBRARY_PATH="$LMP_HOME/install/lib:$LMP_HOME/install/lib64:$BUILD\${LD_LIBRARY_PATH:+:\$LD_LIBRARY_PATH}"
export LAMMPS_PLUGIN_PATH="$BUILD\${LAMMPS_PLUGIN_PATH:+:\$LAMMPS_PLUGIN_PATH}"
export PYTHONPATH="$ROOT/python\${PYTHONPATH:+:\$PYTHONPATH}"
export GRANULAR_WET_ROOT="$ROOT"
export GRANULAR_WET_PYTHON=/usr/bin/python3
# Open MPI refuses root without these; more ranks than cores needs oversubscription.
# (yield when idle: oversubscribed ranks must not spin on the cores the busy ones need)
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1 OMPI_MCA_mpi_yield_when_idle=1
EOF
  say "ready: source $BUILD/env.sh"
}

build_lammps
[ "${1:-}" = "--lammps-only" ] || build_plugin
