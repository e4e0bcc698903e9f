# GRANULAR_WET: analysis tools for DEM of wet granular materials (GPL-2.0).
"""Flow-curve points from logs, and flow-curve tables (CSV, written atomically)."""
import csv
import io
import json
import math
import os
import sys
import tempfile
import time

import numpy as np

from . import logs, stats

#: Leading columns of a flow-curve table; others follow in first-seen order.
FLOW_COLUMNS = ["I", "Pstar", "mu", "mu_err", "phi", "phi_err"]


def atomic_write_text(path, text):
    """Write text so that path is either absent/old or complete: a temporary file in the same
    folder (same file system, so os.replace is atomic), flushed to disk, then renamed."""
    path = os.fspath(path)
    folder = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(prefix="." + os.path.basename(path) + ".", suffix=".tmp", dir=folder)
    try:
        with os.fdopen(fd, "w", newline="") as f:
            f.write(text)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def atomic_write_json(path, obj):
    atomic_write_text(path, json.dumps(obj, indent=2, sort_keys=True, default=_json_default) + "\n")


def _json_default(o):
    if isinstance(o, (np.floating, np.integer)):
        return o.item()
    if isinstance(o, np.bool_):
        return bool(o)
    if isinstance(o, np.ndarray):
        return o.tolist()
    raise TypeError("not JSON serialisable: %r" % (o,))


def _fmt(v):
    if v is None:
        return ""
    if isinstance(v, (bool, np.bool_)):
        return "1" if v else "0"
    if isinstance(v, (float, np.floating)):
        return "" if math.isnan(v) else repr(float(v))
    return str(v)


def table_columns(rows):
    cols = list(FLOW_COLUMNS)
    for r in rows:
        for k in r:
            if k not in cols:
                cols.append(k)
    return cols


def format_table(rows):
    """CSV text of the rows (dicts), sorted by (P*, I); missing values are empty fields."""
    rows = sorted(rows, key=lambda r: (_num(r.get("Pstar")), _num(r.get("I"))))
    cols = table_columns(rows)
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(cols)
    for r in rows:
        w.writerow([_fmt(r.get(c)) for c in cols])
    return buf.getvalue()


def _num(v):
    try:
        return float(v)
    except (TypeError, ValueError):
        return math.inf


def write_table(path, rows):
    atomic_write_text(path, format_table(rows))


def read_table(path):
    """Rows of a flow-curve CSV as dicts; numeric fields as float, empty fields as None."""
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    out = []
    for r in rows:
        d = {}
        for k, v in r.items():
            if v == "":
                d[k] = None
            else:
                try:
                    d[k] = float(v)
                except ValueError:
                    d[k] = v
        out.append(d)
    return out


def select_runs(runs, which="last"):
    """Pick the runs to reduce: "last", "all" (concatenated), or an index."""
    if not runs:
        raise ValueError("log has no thermo output")
    if which == "last":
        r = runs[-1]
        return {c: r[c] for c in r.columns}, r.partial
    if which == "all":
        return logs.concat_runs(runs), runs[-1].partial
    r = runs[int(which)]
    return {c: r[c] for c in r.columns}, r.partial


def reduce_columns(table, columns, discard="auto"):
    """Time averages of several thermo columns with a common start.

    columns maps output names to thermo column names, e.g. {"mu": "v_mu", "phi": "v_phi"}.
    discard: "auto" (steady-state detection on every column; the latest start is used for all,
    the system being stationary only when all are), a fraction of the samples, or an int index.
    Returns {name: mean, name_err, name_tau, name_neff, name_plateau} plus start/n_samples.
    """
    missing = [c for c in columns.values() if c not in table]
    if missing:
        raise KeyError("thermo columns not in log: %s (have %s)" % (missing, sorted(table)))
    series = {k: np.asarray(table[c], dtype=float) for k, c in columns.items()}
    n = min(len(v) for v in series.values())
    if discard == "auto":
        start = max(stats.detect_steady_state(v[:n])[0] for v in series.values())
    elif isinstance(discard, float):
        start = int(discard * n)
    else:
        start = int(discard)
    out = {"start": start, "n_samples": n - start}
    for k, v in series.items():
        s = stats.summarize(v[:n], start=start)
        out[k] = s.mean
        out[k + "_err"] = s.error
        out[k + "_tau"] = s.tau_int
        out[k + "_neff"] = s.n_eff
        out[k + "_plateau"] = s.plateau
    return out


def point_from_log(path, columns, run="last", discard="auto"):
    """Reduce the thermo output of one log (see reduce_columns); adds 'partial'."""
    table, partial = select_runs(logs.read_log(path), run)
    out = reduce_columns(table, columns, discard)
    out["partial"] = partial
    return out


def error_vs_cost(x, cost, n_points=12, min_samples=64, progress=True):
    """Block-transform error of the mean of prefixes of x against the cost spent to produce them.

    cost: cumulative CPU or wall time of each sample (e.g. the CPU thermo column). Prefix lengths
    are spaced geometrically from min_samples to len(x). Returns (cost, error, plateau) arrays;
    for a stationary series error ~ cost^(-1/2) once a plateau is found.
    """
    x = np.asarray(x, dtype=float)
    cost = np.asarray(cost, dtype=float)
    n = x.size
    if n < min_samples:
        raise ValueError("series shorter than min_samples")
    lens = np.unique(np.geomspace(min_samples, n, n_points).astype(int))
    c, e, p = [], [], []
    t0 = time.time()
    for i, m in enumerate(lens):
        b = stats.block_transform(x[:m])
        c.append(cost[m - 1])
        e.append(b.error)
        p.append(b.plateau)
        if progress:
            sys.stderr.write("\rerror_vs_cost: %d/%d prefixes (%.1f s)" % (i + 1, len(lens), time.time() - t0))
            sys.stderr.flush()
    if progress:
        sys.stderr.write("\n")
    return np.array(c), np.array(e), np.array(p, dtype=bool)
