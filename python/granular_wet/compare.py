"""Points of one folder against points of another: each estimate of both with its error bar, the
difference and the difference over the two error bars combined.

    python3 -m granular_wet compare DIR REF [--pairs TAG=REFTAG ...] [--quantities mu phi ...]

A point is a folder DIR/TAG written by the sweep (granular_wet.sweep). A finished one (done.txt) is read
from its result.json; one that paused at a checkpoint from its stats.txt (fix flow/stats's estimates at
the last checkpoint: mu* and Phi only), its steady strain then printed negative. Without --pairs every
point of DIR is compared with the point of the same tag in REF; with them each TAG of DIR with REFTAG,
looked up in DIR first and then in REF.
"""
import json
import math
import os

#: quantities and their names in result.json, in stats.txt
QUANTITIES = {"mu": ("mu", "v_mu"), "phi": ("phi", "v_Phi"), "Z": ("Z", "v_Z"),
              "nb": ("nb", "v_nb"), "open": ("open", "v_open")}


def _from_result(folder):
    with open(os.path.join(folder, "result.json")) as f:
        r = json.load(f)["result"]
    est = {"strain": float(r["steady_strain"])}
    for q, (name, column) in QUANTITIES.items():
        for key in (name, column):
            if key in r and key + "_err" in r:
                est[q] = (float(r[key]), float(r[key + "_err"]))
                break
    return est


def _from_stats(folder):
    est = {}
    with open(os.path.join(folder, "stats.txt")) as f:
        for line in f:
            w = line.split()
            if line.startswith("# step"):
                # "steady" counts samples; the strain a sample spans is strain / samples
                strain, samples, steady = (float(w[w.index(k) + 1]) for k in ("strain", "samples", "steady"))
                est["strain"] = -strain * steady / samples if samples else 0.0
            elif w and not line.startswith("#"):
                for q, (_, column) in QUANTITIES.items():
                    if w[0] == column and int(w[1]) > 0:
                        est[q] = (float(w[2]), float(w[3]))
    return est


def estimates(folder):
    """{quantity: (value, error), "strain": steady strain} of a point, or None if it has no estimates
    yet; a paused point's steady strain is negative."""
    if os.path.isfile(os.path.join(folder, "done.txt")) and os.path.isfile(os.path.join(folder, "result.json")):
        return _from_result(folder)
    if os.path.isfile(os.path.join(folder, "stats.txt")):
        est = _from_stats(folder)
        return est if "mu" in est else None
    return None


def _points(folder):
    return sorted(t for t in os.listdir(folder) if os.path.isdir(os.path.join(folder, t)))


def rows(here, ref, pairs=None, quantities=tuple(QUANTITIES)):
    """(tag, against, quantity, strain, value, error, ref value, ref error, diff, diff / combined error);
    a pair of which one side has no estimates gives one row with None in place of the numbers."""
    pairs = pairs or [(t, t) for t in _points(here) if os.path.isdir(os.path.join(ref, t))]
    out = []
    for a, b in pairs:
        ea = estimates(os.path.join(here, a))
        eb = None
        for top in (ref,) if a == b else (here, ref):
            if os.path.isdir(os.path.join(top, b)):
                eb = estimates(os.path.join(top, b))
                break
        if ea is None or eb is None:
            out.append((a, b, None, None, None, None, None, None, None, None))
            continue
        for q in quantities:
            if q in ea and q in eb:
                (va, sa), (vb, sb) = ea[q], eb[q]
                comb = math.hypot(sa, sb)
                out.append((a, b, q, ea["strain"], va, sa, vb, sb, va - vb, (va - vb) / comb if comb else math.nan))
    return out


def table(rows_):
    lines = ["%-24s %-24s %-5s %7s %11s %9s %11s %9s %9s %7s"
             % ("point", "against", "qty", "strain", "value", "err", "against", "err", "diff", "/err")]
    for a, b, q, s, va, sa, vb, sb, d, z in rows_:
        if q is None:
            lines.append("%-24s %-24s (no estimates yet)" % (a, b))
        else:
            lines.append("%-24s %-24s %-5s %7.2f %11.5f %9.5f %11.5f %9.5f %+9.5f %+7.2f"
                         % (a, b, q, s, va, sa, vb, sb, d, z))
    return "\n".join(lines)
