#!/usr/bin/python3
"""Pair-time benchmark (pair CPU seconds from `timer full`): runs in.bench_pair (all styles in one LAMMPS process, one script) and prints
pair time per atom-step and the ratios asked for: dry <= 0.5 x granular, dry <= 0.8 x gran/hertz/history,
wet <= 1.25 x dry.

    /usr/bin/python3 examples/benchmark/run_bench.py [--np 1] [--nsteps 1000] [--out DIR]
(after `source build/env.sh`). Exit status 1 when a target is missed."""
import argparse
import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def parse(log):
    """{style: (pair seconds, atoms, steps)} from the second (timed) run of each BENCH section."""
    out, style, runs = {}, None, []
    for line in log.splitlines():
        m = re.match(r"BENCH begin (\S+)", line)
        if m:
            style, runs = m.group(1), []
            continue
        m = re.match(r"Loop time of \S+ on \d+ procs for (\d+) steps with (\d+) atoms", line)
        if m and style:
            runs.append([int(m.group(1)), int(m.group(2)), None])
            continue
        # timer full: "Pair | min | avg | max | %varavg | %CPU | %total": CPU seconds = avg * %CPU,
        # which other load on the machine does not inflate (wall time does)
        m = re.match(r"Pair\s+\|\s*\S+\s*\|\s*(\S+)\s*\|\s*\S+\s*\|\s*\S+\s*\|\s*(\S+)\s*\|", line)
        if m and style and runs and runs[-1][2] is None:
            runs[-1][2] = float(m.group(1)) * float(m.group(2)) / 100.0
            continue
        if line.startswith("BENCH end") and style:
            steps, atoms, pair = runs[-1]
            out[style] = (pair, atoms, steps)
            style = None
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--nsteps", type=int, default=1000)
    ap.add_argument("--out", default="runs/benchmark")
    ap.add_argument("--plugin", default=None)
    ap.add_argument("--reps", type=int, default=3, help="processes; each runs every style once (default 3)")
    a = ap.parse_args()
    build = os.environ.get("GRANULAR_WET_BUILD", os.path.join(HERE, "..", "..", "build"))
    plugin = a.plugin or os.path.join(build, "granularwetplugin.so")
    os.makedirs(a.out, exist_ok=True)
    base = ["lmp", "-in", os.path.join(HERE, "in.bench_pair"), "-var", "plugin", os.path.abspath(plugin),
            "-var", "nsteps", str(a.nsteps), "-screen", "none"]
    if a.np > 1:
        base = ["mpirun", "-np", str(a.np)] + base
    runs, gamma = [], None
    for rep in range(a.reps):
        cmd = base + ["-log", f"log.{rep}.lammps"]
        if rep > 0:
            cmd += ["-var", "prep", "no", "-var", "gamma", repr(gamma)]
        print(f"[{rep + 1}/{a.reps}]", " ".join(cmd), f"(in {a.out})", flush=True)
        subprocess.run(cmd, cwd=a.out, check=True)
        with open(os.path.join(a.out, f"log.{rep}.lammps")) as f:
            text = f.read()
        if rep == 0:
            gamma = float(re.search(r"^BENCH sigma22 = \S+ gamma\(P\*=1\) = (\S+)", text, re.M).group(1))
        runs.append(parse(text))
    names = {"wetdry": "wet/hertz/mindlin, dry", "wetwet": "wet/hertz/mindlin, wet P*=1",
             "granular": "granular hertz/material+mindlin_rescale+tsuji", "granhertz": "gran/hertz/history"}
    # per style the fastest of the repetitions (least disturbed by other load), per atom-step
    per = {}
    print(f"\n{'style':50s} {'pair cpu s':>12s} {'us/atom-step':>13s}")
    for k in ("wetdry", "wetwet", "granular", "granhertz"):
        best = min(runs, key=lambda r: r[k][0])[k]
        pair, atoms, steps = best
        per[k] = pair / (atoms * steps) * 1e6
        print(f"{names[k]:50s} {pair:12.3f} {per[k]:13.4f}")
    print("per repetition, dry/granular dry/granhertz wet/dry:")
    for r in runs:
        d = r["wetdry"][0]
        print(f"   {d / r['granular'][0]:.3f} {d / r['granhertz'][0]:.3f} {r['wetwet'][0] / d:.3f}")
    ratios = [("dry / granular", per["wetdry"] / per["granular"], 0.5),
              ("dry / gran/hertz/history", per["wetdry"] / per["granhertz"], 0.8),
              ("wet / dry", per["wetwet"] / per["wetdry"], 1.25)]
    ok = True
    print()
    for name, r, target in ratios:
        good = r <= target
        ok &= good
        print(f"{name:28s} {r:6.3f}   target <= {target}   {'met' if good else 'MISSED'}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
