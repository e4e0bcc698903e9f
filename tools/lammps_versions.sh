# Known LAMMPS source releases, as shipped by Debian (sourced by tools/setup.sh).
# LAMMPS_VERSION selects one; each entry: Debian suite, orig tarball, its sha256, and the LAMMPS version date in version.h.
case "${LAMMPS_VERSION:-20250204}" in
  20250204)
    LMP_SUITE=trixie
    LMP_TARBALL=lammps_20250204+dfsg.1.orig.tar.xz
    LMP_SHA256=3671165bd52fad36734e0a9136c5bc5ecb225e03988f8c89aa13366a8b53b1c7
    LMP_DATE="4 Feb 2025" ;;
  20260704)
    LMP_SUITE=sid
    LMP_TARBALL=lammps_20260704+dfsg.orig.tar.gz
    LMP_SHA256=cddbc45a047416bd48a4a0b87f24a5b61b3446982b74d18cafe619c22b17eb62
    LMP_DATE="4 Jul 2026" ;;
  *)
    echo "setup: unknown LAMMPS_VERSION='${LAMMPS_VERSION}' (known: 20250204, 20260704)" >&2
    return 2 2>/dev/null || exit 2 ;;
esac
