"""Bridges per grain (nb) and their share without contact (open) across the checkpoints of a point:
the first sample after each write_restart of the point script against the last at or before it, beside the
scatter between neighbouring samples elsewhere. Usage: python3 analyze.py DIR... (point folders, with
series.txt and log.1.lammps)."""
import re
import sys

import numpy as np

THERMO = re.compile(r"^\s+(\d+)\s+-?[\d.]+(e[-+]?\d+)?\s")
HALT = re.compile(r"^Fix halt condition .* met on step (\d+)")    # a run fix halt ended: no last thermo line

for folder in sys.argv[1:]:
    d = np.loadtxt(f"{folder}/series.txt")
    ends, last = [], None
    for line in open(f"{folder}/log.1.lammps"):
        m = THERMO.match(line) or HALT.match(line)
        if m:
            last = int(m.group(1))
        elif line.startswith("write_restart point.restart.tmp") and last is not None:
            ends.append(last)
    st = d[:, 0]
    for col, name in [(7, "nb"), (8, "open")]:
        y = d[:, col]
        # the last sample at or before the checkpoint, and the next one
        ks = [int(np.searchsorted(st, e, side="right")) - 1 for e in ends]
        jumps = [y[k + 1] - y[k] for k in ks if 0 <= k and k + 1 < len(st)]
        scatter = np.diff(y[st > st[0]]).std()
        print(f"{folder} {name}: across {len(jumps)} checkpoints " + " ".join(f"{j:+.4f}" for j in jumps)
              + f"; between neighbouring samples sd {scatter:.4f}")
