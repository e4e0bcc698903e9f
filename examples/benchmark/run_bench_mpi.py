#!/usr/bin/python3
"""Parallel scaling and neighbour settings of a flow-curve point's whole step (the campaign's production,
examples/flow_curves/in.flow_point with every fix and compute a point uses), timed with LAMMPS's breakdown.

  --study mpi    1 and 2 (--ranks) MPI ranks at N = 4000, 8000 and 32000, dry and wet (P* = 2): loop time,
                 parallel efficiency t1/(np t_np), communication share, memory per grain
  --study skin   one rank, N = 4000, dry and wet: whole step, neighbour-list builds and pairs per atom against
                 the neighbour skin (the pair's cutoff is the contact, or contact + rupture distance for
                 bridged pairs, plus the skin)

The N = 4000 scenes are the prepared steady states of run_bench_step.py (made once, cached in OUT/prep).
Larger scenes replicate them (LAMMPS replicate, in x and z, then y): the packing is the same steady state,
but bridges between grains that no longer touch are not carried over by write_data, so a replicated wet scene
starts with the bridges of touching grains only (about 3/4 of the steady state's); each timed run therefore
follows a warm-up of the same length, which is not timed.

    /usr/bin/python3 examples/benchmark/run_bench_mpi.py --study mpi [--ranks 1 2] [--reps 3]
        [--atom-steps 6e7] [--out runs/bench_mpi] [--save results.txt]
(after `source build/env.sh`)."""
import argparse
import os
import re
import shutil
import statistics
import sys
import time

import run_bench_step as rbs

SCALE = {4000: (1, 1, 1), 8000: (2, 1, 1), 32000: (2, 2, 2)}
TO_DATA = """plugin load {plugin}
read_restart {restart}
write_data base.data
"""
REPLICATE = """plugin load {plugin}
atom_style sphere
atom_modify map array
comm_modify vel yes
pair_style wet/hertz/mindlin
read_data {data}
replicate {nx} {ny} {nz}
write_restart point.restart
"""


def base_restart(a, plugin, variant):
    """The N = 4000 steady state of a variant (run_bench_step's preparation)."""
    b = argparse.Namespace(N=4000, np=1, I=a.I, out=a.prep_out)
    return rbs.prepare(b, plugin, variant)


def scene(a, plugin, variant, n):
    """point.restart of the scene with n grains, made once in OUT/scenes/<variant>-<n>."""
    d = os.path.join(a.out, "scenes", "%s-%d" % (variant, n))
    restart = os.path.join(d, "point.restart")
    if os.path.exists(restart):
        return restart
    base = base_restart(a, plugin, variant)
    os.makedirs(d, exist_ok=True)
    if n == 4000:
        shutil.copyfile(base, restart + ".tmp")
    else:
        with open(os.path.join(d, "in.data"), "w") as f:
            f.write(TO_DATA.format(plugin=plugin, restart=base))
        rbs.launch(["lmp", "-in", "in.data", "-log", "log.data"], 1, d, "log.data")
        nx, ny, nz = SCALE[n]
        with open(os.path.join(d, "in.replicate"), "w") as f:
            f.write(REPLICATE.format(plugin=plugin, data="base.data", nx=nx, ny=ny, nz=nz))
        rbs.launch(["lmp", "-in", "in.replicate", "-log", "log.replicate"], 1, d, "log.replicate")
        os.replace(os.path.join(d, "point.restart"), restart + ".tmp")
    os.replace(restart + ".tmp", restart)
    return restart


def memory_mb(log):
    """Average memory per rank (MB) of the last run in a log."""
    m = re.findall(r"Per MPI rank memory allocation \(min/avg/max\) = \S+ \| (\S+) \|", log)
    return float(m[-1]) if m else float("nan")


def timed(a, plugin, variant, restart, n, np_, rep, extra=()):
    d = os.path.join(a.out, "rep%d" % rep, "%s-%d-np%d%s" % (variant, n, np_, "".join(extra[1::2])))
    shutil.rmtree(d, ignore_errors=True)
    os.makedirs(d)
    shutil.copyfile(restart, os.path.join(d, "point.restart"))
    nsteps = max(200, int(round(a.atom_steps / n)))
    cmd = ["lmp", "-in", rbs.POINT, "-log", "log.lammps", "-var", "plugin", plugin, "-var", "N", str(n),
           "-var", "I", str(a.I), "-var", "bench", str(nsteps), "-var", "bench_warm", str(nsteps)]
    cmd += rbs.VARIANTS[variant] + list(extra)
    r = rbs.parse_timing(rbs.launch(cmd, np_, d, "log.lammps"))
    with open(os.path.join(d, "log.lammps")) as f:
        r["mem"] = memory_mb(f.read())
    return r


def per_atom_step(r, key):
    return r[key] / (r["steps"] * r["atoms"]) * 1e6


def study_mpi(a, plugin):
    lines = ["MPI scaling of the whole step: I = %g, one warm-up then one timed run of %.1e atom-steps each, "
             "%d repetitions (median)" % (a.I, a.atom_steps, a.reps),
             "command: /usr/bin/python3 examples/benchmark/run_bench_mpi.py --study mpi --ranks %s --reps %d "
             "--atom-steps %g" % (" ".join(map(str, a.ranks)), a.reps, a.atom_steps), "",
             "%-9s %6s %3s | %9s %7s %7s %7s | %6s %6s | %8s" % ("variant", "N", "np", "us/at-st", "Pair", "Comm",
                                                             "Modify", "effic", "comm%", "kB/grain")]
    effs = {}
    for variant in ("ours_dry", "ours_wet"):
        for n in sorted(SCALE):
            restart = scene(a, plugin, variant, n)
            runs = {np_: [] for np_ in a.ranks}
            for rep in range(a.reps):
                for np_ in a.ranks:
                    runs[np_].append(timed(a, plugin, variant, restart, n, np_, rep))
                    sys.stderr.write("\r[bench] %s N = %d repetition %d/%d np %d done   " % (variant, n, rep + 1,
                                                                                        a.reps, np_))
            t1 = statistics.median(r["loop"] for r in runs[a.ranks[0]])
            for np_ in a.ranks:
                rs = runs[np_]
                t = statistics.median(r["loop"] for r in rs)
                eff = t1 * a.ranks[0] / (np_ * t)
                effs[(variant, n, np_)] = eff
                comm = statistics.median(r["Comm"] / r["loop"] for r in rs)
                mem = statistics.median(r["mem"] for r in rs) * np_ * 1024.0 / n
                med = lambda k: statistics.median(per_atom_step(r, k) for r in rs) * np_  # core-us per atom-step
                lines.append("%-9s %6d %3d | %9.4f %7.4f %7.4f %7.4f | %6.3f %6.1f | %8.2f"
                             % (variant, n, np_, med("loop"), med("Pair"), med("Comm"), med("Modify"), eff,
                                100 * comm, mem))
    sys.stderr.write("\n")
    lines += ["", "(core-us per atom-step = loop time x ranks / atom-steps; effic = t(1 rank) / (np t(np));",
              " comm% = Comm share of the loop; kB/grain = LAMMPS's memory per rank x ranks / N)"]
    big = [e for (v, n, np_), e in effs.items() if n >= 8000 and np_ > 1]
    ok = bool(big) and min(big) >= 0.85
    lines.append("parallel efficiency at N >= 8000: min %.3f (target >= 0.85: %s)"
                 % (min(big) if big else float("nan"), "met" if ok else "MISSED"))
    return lines, ok


def study_skin(a, plugin):
    lines = ["Neighbour skin: N = 4000, I = %g, one rank, one warm-up then one timed run of %.1e atom-steps, "
             "%d repetitions (median)" % (a.I, a.atom_steps, a.reps),
             "command: /usr/bin/python3 examples/benchmark/run_bench_mpi.py --study skin --skins %s --reps %d "
             "--atom-steps %g" % (" ".join(map(str, a.skins)), a.reps, a.atom_steps), "",
             "%-9s %5s | %9s %7s %7s | %7s %7s" % ("variant", "skin", "us/at-st", "Pair", "Neigh", "neighs",
                                                 "builds")]
    for variant in ("ours_dry", "ours_wet"):
        restart = scene(a, plugin, variant, 4000)
        runs = {s: [] for s in a.skins}
        for rep in range(a.reps):
            for s in a.skins:
                runs[s].append(timed(a, plugin, variant, restart, 4000, 1, rep, ("-var", "skin", str(s))))
                sys.stderr.write("\r[bench] %s repetition %d/%d skin %g done   " % (variant, rep + 1, a.reps, s))
        for s in a.skins:
            rs = runs[s]
            med = lambda k: statistics.median(per_atom_step(r, k) for r in rs)
            lines.append("%-9s %5g | %9.4f %7.4f %7.4f | %7.2f %7d"
                         % (variant, s, med("loop"), med("Pair"), med("Neigh"),
                            statistics.median(r.get("neighs", 0) for r in rs),
                            int(statistics.median(r.get("builds", 0) for r in rs))))
        best = min(a.skins, key=lambda s: statistics.median(r["loop"] for r in runs[s]))
        lines.append("%-9s fastest skin: %g" % (variant, best))
    sys.stderr.write("\n")
    lines += ["", "(us per atom-step; neighs = pairs per atom in the list; builds = list builds in the timed run)"]
    return lines, True


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--study", choices=("mpi", "skin"), required=True)
    ap.add_argument("--I", type=float, default=0.01)
    ap.add_argument("--ranks", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--skins", type=float, nargs="+", default=[0.05, 0.1, 0.2, 0.3, 0.5])
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--atom-steps", type=float, default=6e7, help="atom-steps of each timed run")
    ap.add_argument("--out", default="runs/bench_mpi")
    ap.add_argument("--prep-out", default="runs/bench_step", help="run_bench_step.py's --out (its prep/ is reused)")
    ap.add_argument("--plugin", default=None)
    ap.add_argument("--save", default=None, help="also write the report to this file")
    a = ap.parse_args()
    a.out, a.prep_out = os.path.abspath(a.out), os.path.abspath(a.prep_out)
    build = os.environ.get("GRANULAR_WET_BUILD", os.path.join(rbs.ROOT, "build"))
    plugin = os.path.abspath(a.plugin or os.path.join(build, "granularwetplugin.so"))
    t0 = time.time()
    lines, ok = (study_mpi if a.study == "mpi" else study_skin)(a, plugin)
    lines.append("(%.0f s)" % (time.time() - t0))
    rbs.report(lines, a.save)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
