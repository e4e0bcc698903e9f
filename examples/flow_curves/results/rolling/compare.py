#!/usr/bin/python3
"""The dry flow points with rolling resistance (this folder) against those without (the committed
campaign): mu* and Phi with their error bars, the difference and the difference over the two error bars
combined. A point that paused (no done.txt) is read from stats.txt: its strain column is then minus the
production strain (with the discarded part) at its last checkpoint.   python3 compare.py ../campaign ."""
import math
import os
import sys

PAIRS = [("I0.1_Pdry_roll", "I0.1_Pdry"), ("I0.01_Pdry_roll", "I0.01_Pdry"),
         ("I0.1_Pdry_roll_stock", "I0.1_Pdry_stock"), ("I0.01_Pdry_roll_stock", "I0.01_Pdry_stock"),
         ("I0.1_Pdry_roll", "I0.1_Pdry_roll_stock"), ("I0.01_Pdry_roll", "I0.01_Pdry_roll_stock")]


def done(folder):
    """{mu: (value, error), phi: ..., steady_strain: value} of a finished point, or None."""
    path = os.path.join(folder, "done.txt")
    if not os.path.exists(path):
        return from_stats(folder)
    d = {}
    with open(path) as f:
        for line in f:
            w = line.split()
            if w[0] in ("mu", "phi"):
                d[w[0]] = (float(w[1]), float(w[2]))
            elif w[0] == "steady_strain":
                d["strain"] = float(w[1])
    return d


def from_stats(folder):
    """The same from stats.txt (fix flow/stats: the estimates at the last checkpoint) of a point that
    paused, its strain marked as not finished (a negative steady strain); None without it."""
    path = os.path.join(folder, "stats.txt")
    if not os.path.exists(path):
        return None
    d = {}
    with open(path) as f:
        for line in f:
            w = line.split()
            if line.startswith("# step"):
                d["strain"] = -(float(w[w.index("strain") + 1]) - 0.0)
            elif w and w[0] in ("v_mu", "v_Phi") and w[1] != "0":
                d[w[0][2:].lower()] = (float(w[2]), float(w[3]))
    return d if "mu" in d and "phi" in d else None


def main(ref, here):
    print(f"{'point':24s} {'against':24s} {'strain':>6s} {'mu*':>16s} {'against':>16s} {'diff':>8s} "
          f"{'/err':>6s} {'Phi':>17s} {'against':>17s} {'diff':>8s} {'/err':>6s}")
    for a, b in PAIRS:
        da = done(os.path.join(here, a))
        db = done(os.path.join(here, b)) or done(os.path.join(ref, b))
        if da is None or db is None:
            print(f"{a:24s} {b:24s} (not finished)")
            continue
        row = f"{a:24s} {b:24s} {da['strain']:6.2f}"
        for k in ("mu", "phi"):
            (va, ea), (vb, eb) = da[k], db[k]
            diff, comb = va - vb, math.hypot(ea, eb)
            row += f" {va:9.4f}+-{ea:.4f} {vb:9.4f}+-{eb:.4f} {diff:+8.4f} {diff / comb:6.1f}"
        print(row)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
