#!/usr/bin/python3
"""Whole-step benchmark of a flow-curve point: the campaign's production (examples/flow_curves/in.flow_point,
every fix and compute a point uses) timed with LAMMPS's breakdown (pair, neigh, comm, modify, output,
other) on one stress-controlled shear scene (N = 4000, I = 0.01 by default):

  ours_dry   pair wet/hertz/mindlin dry + fix sigma22/ly + fix flow/stats + compute flow/stress ...
  stock_dry  stock pair granular (hertz/material, mindlin_rescale, tsuji) + stock fix deform/pressure,
             measured by the same fix flow/stats
  ours_wet   as ours_dry, wet at P* = 2
  bare_dry   our pair alone with fix nve/sphere and fix deform xy erate (no control, no measurement):
             ours_dry - bare_dry is what the control and the measurement cost

Each variant starts from its own prepared steady state (made once, cached in OUT/prep). Prints, per
variant, the seconds per atom-step of each part (median over the repetitions), and the target ratios:
ours_dry/stock_dry (target <= 0.6), ours_wet/ours_dry (<= 1.3), (ours_dry - bare_dry)/ours_dry (<= 0.05).

    /usr/bin/python3 examples/benchmark/run_bench_step.py [--N 4000] [--I 0.01] [--nsteps 5000] [--reps 3]
        [--np 1] [--s22-extra 'every 10'] [--out runs/bench_step] [--save results.txt]
(after `source build/env.sh`). Exit status 1 when a target is missed."""
import argparse
import os
import re
import shutil
import statistics
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
POINT = os.path.join(ROOT, "examples", "flow_curves", "in.flow_point")
PARTS = ("Pair", "Neigh", "Comm", "Output", "Modify", "Other")
VARIANTS = {"ours_dry": ["-var", "Pstar", "dry"], "stock_dry": ["-var", "Pstar", "dry", "-var", "model", "stock"],
            "ours_wet": ["-var", "Pstar", "2.0"]}
# (IDs other than the restart's: a fix deform of the same ID would be checked against its restart state)
BARE = """plugin load {plugin}
read_restart {restart}
comm_modify vel yes
neighbor 0.2 bin
fix bnve all nve/sphere
fix bdef all deform 1 xy erate {I} remap v flip yes
thermo {nsteps}
timer full
run {nsteps}
print 'BENCH end'
"""


def parse_timing(log):
    """{part: avg seconds, 'loop': seconds, 'steps', 'atoms', 'neighs'} of the last run in a log."""
    out = {}
    for line in log.splitlines():
        m = re.match(r"Loop time of (\S+) on \d+ procs for (\d+) steps with (\d+) atoms", line)
        if m:
            out = {"loop": float(m.group(1)), "steps": int(m.group(2)), "atoms": int(m.group(3))}
            continue
        cells = [c.strip() for c in line.split("|")]
        if len(cells) >= 3 and cells[0] in PARTS and "loop" in out:
            # "Pair | min | avg | max | ..."; "Other |  | avg | ..." has no min and max
            out[cells[0]] = float(cells[2])
            continue
        m = re.match(r"Ave neighs/atom = (\S+)", line)
        if m and "loop" in out:
            out["neighs"] = float(m.group(1))
        m = re.match(r"Neighbor list builds = (\d+)", line)
        if m and "loop" in out:
            out["builds"] = int(m.group(1))
    if "loop" not in out or "Pair" not in out:
        raise RuntimeError("no timing breakdown in the log")
    return out


def launch(cmd, np_, cwd, log):
    if np_ > 1:
        cmd = ["mpirun", "-np", str(np_)] + cmd
    with open(os.path.join(cwd, "stdout.txt"), "w") as f:
        r = subprocess.run(cmd, cwd=cwd, stdout=f, stderr=subprocess.STDOUT)
    if r.returncode != 0:
        raise RuntimeError("%s failed (exit %d): see %s" % (" ".join(cmd[:4]), r.returncode, cwd))
    with open(os.path.join(cwd, log)) as f:
        return f.read()


def prepare(a, plugin, name):
    d = os.path.join(a.out, "prep", name)
    restart = os.path.join(d, "point.restart")
    if os.path.exists(os.path.join(d, "done.txt")):
        return restart
    os.makedirs(d, exist_ok=True)
    for f in os.listdir(d):
        os.unlink(os.path.join(d, f))
    sys.stderr.write("[bench] preparing %s (N = %d, I = %g): a few minutes, once\n" % (name, a.N, a.I))
    launch(["lmp", "-in", POINT, "-log", "log.lammps", "-var", "plugin", plugin, "-var", "N", str(a.N),
            "-var", "I", str(a.I), "-var", "prep_strain", "0.3", "-var", "discard", "0", "-var", "min_strain", "0.05",
            "-var", "max_strain", "0.05"] + VARIANTS.get(name, VARIANTS["ours_dry"]), a.np, d, "log.lammps")
    return restart


def time_variant(a, plugin, name, restart, rep):
    d = os.path.join(a.out, "rep%d" % rep, name)
    shutil.rmtree(d, ignore_errors=True)
    os.makedirs(d)
    if name == "bare_dry":
        with open(os.path.join(d, "in.bare"), "w") as f:
            f.write(BARE.format(plugin=plugin, restart=restart, I=a.I, nsteps=a.nsteps))
        log = launch(["lmp", "-in", "in.bare", "-log", "log.lammps"], a.np, d, "log.lammps")
    else:
        shutil.copyfile(restart, os.path.join(d, "point.restart"))
        log = launch(["lmp", "-in", POINT, "-log", "log.lammps", "-var", "plugin", plugin, "-var", "N", str(a.N),
                      "-var", "I", str(a.I), "-var", "bench", str(a.nsteps)] + VARIANTS[name]
                     + (["-var", "s22_extra", a.s22_extra] if a.s22_extra else []), a.np, d, "log.lammps")
    return parse_timing(log)


def report(lines, save=None):
    """Print the report, and write it to save (atomically: a killed run leaves no half file)."""
    text = "\n".join(lines) + "\n"
    sys.stdout.write(text)
    if save:
        with open(save + ".tmp", "w") as f:
            f.write(text)
        os.replace(save + ".tmp", save)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--N", type=int, default=4000)
    ap.add_argument("--I", type=float, default=0.01)
    ap.add_argument("--nsteps", type=int, default=5000)
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--out", default="runs/bench_step")
    ap.add_argument("--s22-extra", default="", help="fix sigma22/ly keywords of the timed runs, e.g. 'every 10'")
    ap.add_argument("--plugin", default=None)
    ap.add_argument("--save", default=None, help="also write the report to this file")
    a = ap.parse_args()
    a.out = os.path.abspath(a.out)
    build = os.environ.get("GRANULAR_WET_BUILD", os.path.join(ROOT, "build"))
    plugin = os.path.abspath(a.plugin or os.path.join(build, "granularwetplugin.so"))
    prepared = {n: prepare(a, plugin, n) for n in VARIANTS}
    prepared["bare_dry"] = prepared["ours_dry"]
    names = ["ours_dry", "stock_dry", "ours_wet", "bare_dry"]
    runs = {n: [] for n in names}
    t0 = time.time()
    for rep in range(a.reps):
        for n in names:  # interleaved, so that a change of the machine's load hits every variant alike
            runs[n].append(time_variant(a, plugin, n, prepared[n], rep))
            sys.stderr.write("\r[bench] repetition %d/%d, %s done (%.0f s)   " % (rep + 1, a.reps, n, time.time() - t0))
    sys.stderr.write("\n")
    lines = ["whole-step benchmark: N = %d, I = %g, %d steps per run, %d MPI rank(s), %d repetitions (median)"
             % (a.N, a.I, a.nsteps, a.np, a.reps),
             "command: /usr/bin/python3 examples/benchmark/run_bench_step.py --N %d --I %g --nsteps %d --reps %d --np %d%s"
             % (a.N, a.I, a.nsteps, a.reps, a.np, " --s22-extra '%s'" % a.s22_extra if a.s22_extra else ""), "",
             "%-10s %9s | %s | %7s %7s" % ("variant", "us/at-st", " ".join("%7s" % p for p in PARTS), "neighs", "builds")]
    med = {}
    for n in names:
        per = lambda key: statistics.median(r[key] / (r["steps"] * r["atoms"]) * 1e6 for r in runs[n])
        med[n] = {"total": per("loop")}
        for p in PARTS:
            med[n][p] = per(p)
        lines.append("%-10s %9.4f | %s | %7.2f %7d" % (n, med[n]["total"], " ".join("%7.4f" % med[n][p] for p in PARTS),
                                                       statistics.median(r.get("neighs", 0) for r in runs[n]),
                                                       int(statistics.median(r.get("builds", 0) for r in runs[n]))))
    ratio = lambda x, y: statistics.median(rx["loop"] / ry["loop"] for rx, ry in zip(runs[x], runs[y]))
    r1 = ratio("ours_dry", "stock_dry")
    r2 = ratio("ours_wet", "ours_dry")
    r3 = statistics.median((rx["loop"] - ry["loop"]) / rx["loop"] for rx, ry in zip(runs["ours_dry"], runs["bare_dry"]))
    ok = [r1 <= 0.6, r2 <= 1.3, r3 <= 0.05]
    lines += ["", "(us per atom-step; parts are LAMMPS's averages over ranks; neighs = pairs per atom in the list)", "",
              "ours_dry / stock_dry whole step   %.3f   (target <= 0.6: %s)" % (r1, "met" if ok[0] else "MISSED"),
              "ours_wet / ours_dry whole step    %.3f   (target <= 1.3: %s)" % (r2, "met" if ok[1] else "MISSED"),
              "control + measurement share       %.3f   (ours_dry - bare_dry)/ours_dry (target <= 0.05: %s)"
              % (r3, "met" if ok[2] else "MISSED")]
    report(lines, a.save)
    return 0 if all(ok) else 1


if __name__ == "__main__":
    sys.exit(main())
