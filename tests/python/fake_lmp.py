#!/usr/bin/python3
# GRANULAR_WET test helper (GPL-2.0): stands in for `lmp` in the sweep tests.
# Reads -in/-log/-var like LAMMPS, writes a log.lammps-like file with one thermo block whose
# v_mu/v_phi depend on the -var values (a transient, then noise), sleeps, and only at the end
# appends "tag I Pstar" to $FAKE_LMP_COUNTER: one line per completed run.
import os
import random
import sys
import time

args = sys.argv[1:]
lvars, log, inp = {}, "log.lammps", None
i = 0
while i < len(args):
    if args[i] == "-var":
        lvars[args[i + 1]] = args[i + 2]
        i += 3
    elif args[i] in ("-in", "-log", "-screen"):
        if args[i] == "-in":
            inp = args[i + 1]
        if args[i] == "-log":
            log = args[i + 1]
        i += 2
    else:
        i += 1
if inp is None or not os.path.exists(inp):
    sys.stderr.write("ERROR: Cannot open input script %s\n" % inp)
    sys.exit(1)
tag, I, P = lvars["tag"], float(lvars["I"]), float(lvars["Pstar"])
if tag in os.environ.get("FAKE_LMP_FAIL", "").split(","):
    sys.stderr.write("ERROR: fake failure for %s\n" % tag)
    sys.exit(1)
rng = random.Random(tag)
mu0, phi0 = 0.25 + 0.1 / P + 0.5 * I, 0.6 - 0.1 * I
nrows = 600
sleep = float(os.environ.get("FAKE_LMP_SLEEP", "0.3"))
with open(log, "w") as f:
    f.write("LAMMPS (fake)\nvariable I equal %s\nPer MPI rank memory allocation (min/avg/max) = 1 | 1 | 1 Mbytes\n" % I)
    # as LAMMPS echoes a command with its variables expanded, e.g. plugin load ${plugin}
    f.write("include %s\n" % os.path.abspath(inp))
    f.write("   Step          v_mu          v_phi    \n")
    for k in range(nrows):
        tr = 0.5 * 2.718281828 ** (-k / 20.0)
        f.write("%10d   %.8g   %.8g\n" % (100 * k, mu0 + tr + rng.gauss(0, 0.01), phi0 - 0.1 * tr + rng.gauss(0, 0.002)))
        if k == nrows // 2:
            f.flush()
            time.sleep(sleep)
    if tag in os.environ.get("FAKE_LMP_PARTIAL", "").split(","):
        sys.exit(0)  # exits "successfully" with a log cut mid-run (as some MPI aborts do)
    f.write("Loop time of 1.0 on 1 procs for %d steps with 100 atoms\n\nTotal wall time: 0:00:01\n" % (100 * (nrows - 1)))
counter = os.environ.get("FAKE_LMP_COUNTER")
if counter:
    with open(counter, "a") as c:
        c.write("%s %s %s\n" % (tag, lvars["I"], lvars["Pstar"]))
