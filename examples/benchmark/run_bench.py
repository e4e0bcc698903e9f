#!/usr/bin/python3
"""Pair-time benchmark (pair CPU seconds from `timer full`): runs in.bench_pair (all styles in one LAMMPS process, one script) and prints
pair time per atom-step and the target ratios: dry <= 0.5 x granular, dry <= 0.8 x gran/hertz/history,
wet <= 1.25 x dry (median over the repetitions of the ratio within each repetition), and the same for the
portable loop (pair_style ... simd no) for information.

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
    ap.add_argument("--styles", default=None,
                    help="only these styles of in.bench_pair, e.g. 'wetdry wetwet granular granhertz generic' "
                         "for a plugin without the viscosity keywords (default: all)")
    a = ap.parse_args()
    build = os.environ.get("GRANULAR_WET_BUILD", os.path.join(HERE, "..", "..", "build"))
    plugin = a.plugin or os.path.join(build, "granularwetplugin.so")
    os.makedirs(a.out, exist_ok=True)
    # paths relative to the folder the runs are in: the printed commands are kept with the results
    base = ["lmp", "-in", os.path.relpath(os.path.join(HERE, "in.bench_pair"), a.out),
            "-var", "plugin", os.path.relpath(plugin, a.out),
            "-var", "nsteps", str(a.nsteps), "-screen", "none"]
    if a.styles:
        base += ["-var", "style"] + a.styles.split()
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
             "granular": "granular hertz/material+mindlin_rescale+tsuji", "granhertz": "gran/hertz/history",
             "generic": "wet/hertz/mindlin, dry, simd no (SSE2 loop)",
             "wetvisc": "wet/hertz/mindlin, wet P*=1, viscosity 0.1",
             "wetvisct": "wet/hertz/mindlin, wet P*=1, viscosity 0.1 visc_t",
             "wetroll": "wet/hertz/mindlin, dry, rolling sds + twisting sds",
             "granroll": "granular, as above + rolling sds + twisting sds",
             "wetmaugisw": "wet/hertz/mindlin, wet P*=1, maugis rupture willett",
             "wetwillett": "wet/hertz/mindlin, wet P*=1, law willett",
             "wetrabinovich": "wet/hertz/mindlin, wet P*=1, law rabinovich",
             "wetsoulie": "wet/hertz/mindlin, wet P*=1, law soulie",
             "wetmig": "wet/hertz/mindlin, wet P*=1, liquid migration"}
    # per style the fastest of the repetitions (least disturbed by other load), per atom-step
    print(f"\n{'style':50s} {'pair cpu s':>12s} {'us/atom-step':>13s}")
    for k in [k for k in names if k in runs[0]]:
        pair, atoms, steps = min(runs, key=lambda r: r[k][0])[k]
        print(f"{names[k]:50s} {pair:12.3f} {pair / (atoms * steps) * 1e6:13.4f}")
    # the ratios are taken within each repetition (all styles in the same process, one after the
    # other) and summarised by their median over the repetitions
    ratios = [("dry / granular", "wetdry", "granular", 0.5),
              ("dry / gran/hertz/history", "wetdry", "granhertz", 0.8),
              ("wet / dry", "wetwet", "wetdry", 1.25),
              ("simd no: dry / granular", "generic", "granular", 0.5),
              ("simd no: dry / gran/hertz/history", "generic", "granhertz", 0.8),
              # for information (no target): against stock granular of the same process, so that before/after
              # comparisons across builds do not depend on the machine's load; and the cost of the viscosity
              ("wet / granular", "wetwet", "granular", None),
              ("wet+viscosity / wet", "wetvisc", "wetwet", None),
              ("wet+viscosity+visc_t / wet", "wetvisct", "wetwet", None),
              ("dry+rolling+twisting / dry", "wetroll", "wetdry", None),
              ("dry+rolling+twisting / granular+same", "wetroll", "granroll", None),
              # each capillary law's kernel against the default (Maugis from the type pair's constants)
              ("maugis rupture willett / maugis", "wetmaugisw", "wetwet", None),
              ("willett / maugis", "wetwillett", "wetwet", None),
              ("rabinovich / maugis", "wetrabinovich", "wetwet", None),
              ("soulie / maugis", "wetsoulie", "wetwet", None),
              # liquid migration against the same wet scene without it
              ("migration / wet", "wetmig", "wetwet", None)]
    ratios = [q for q in ratios if q[1] in runs[0] and q[2] in runs[0]]
    print("\nper repetition: " + ", ".join(name for name, *_ in ratios))
    for r in runs:
        print("   " + " ".join(f"{r[a][0] / r[b][0]:.3f}" for _, a, b, _ in ratios))
    ok = True
    print()
    for n, (name, a, b, target) in enumerate(ratios):
        vals = sorted(r[a][0] / r[b][0] for r in runs)
        med = vals[len(vals) // 2] if len(vals) % 2 else 0.5 * (vals[len(vals) // 2 - 1] + vals[len(vals) // 2])
        if target is None:
            print(f"{name:34s} median {med:6.3f} (range {vals[0]:.3f}-{vals[-1]:.3f})   (information)")
            continue
        good = med <= target
        if "simd no" not in name:    # the targets are for the default build; the simd-no rows are for information
            ok &= good
        print(f"{name:34s} median {med:6.3f} (range {vals[0]:.3f}-{vals[-1]:.3f})   target <= {target}   "
              f"{'met' if good else 'MISSED'}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
