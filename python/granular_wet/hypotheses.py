# GRANULAR_WET: analysis tools for DEM of wet granular materials (GPL-2.0).
"""The paper's open question, clue by clue: tables and figures of doc/hypotheses.rst.

    python3 -m granular_wet.hypotheses report [--csv examples/flow_curves/results/flow_curves.csv]
        [--cell-grid examples/shear_cell/cell.json] [--cell-points examples/shear_cell/results] [--doc doc]

The excess of a clue: at each I, mu* as the clue makes the experiment read it over the Lees-Edwards
mu*(I) of the flow-curve campaign (the simulations of the paper), minus 1; the paper's experiments
have +17 % (P* = 2) and +30 % (P* = 3) at the top of I = 3e-3 to 0.1.
- annular geometry alone (granular_wet.annular): the campaign's flow curves read through eq. 7a-c by
  the cells A1 and A2 (the radius-dependent rate averaged);
- the virtual rheometer (examples/shear_cell): mu* from the top wall's forces at the apparent I = V/H,
  over the campaign's curve at that I; the profiles across the gap (granular_wet.shearcell).
"""
import argparse
import json
import math
import os
import sys

import numpy as np

from . import annular, campaign, flowcurve, logs, paperdata, plots, shearcell, sweep

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
CSV = os.path.join(ROOT, "examples", "flow_curves", "results", "flow_curves.csv")
CELL_GRID = os.path.join(ROOT, "examples", "shear_cell", "cell.json")
CELL_POINTS = os.path.join(ROOT, "examples", "shear_cell", "results")
DOC = os.path.join(ROOT, "doc")
PSTARS = ("dry", 3.0, 2.0)
I_GRID = (0.003, 0.01, 0.03, 0.1)


def le_curves(csv_path=CSV, pstars=PSTARS):
    """The campaign's main flow curves (our model, N = 1000): {label: dict(I, mu, mu_err, phi, phi_err)}."""
    rows = [r for r in flowcurve.read_table(csv_path) if not r.get("variant") and r.get("model", "ours") == "ours"]
    out = {}
    for p in pstars:
        sel = [r for r in rows if (flowcurve.is_dry(r["Pstar_target"]) if p == "dry"
                                   else not flowcurve.is_dry(r["Pstar_target"]) and abs(float(r["Pstar_target"]) - p) < 1e-9)]
        sel.sort(key=lambda r: float(r["I"]))
        if len(sel) < 4:
            raise logs.InputError("%s: %d points at P* = %s, a fit needs 4 or more" % (csv_path, len(sel), p))
        out[p] = {k: np.array([float(r[k]) for r in sel]) for k in ("I", "mu", "mu_err", "phi", "phi_err")}
    return out


def fitted(curves):
    """{label: (mu_fn, phi_fn, info)} with the Jop et al. form fitted to each curve."""
    out = {}
    for p, c in curves.items():
        mu_fn, mp, mchi = annular.jop_fit(c["I"], c["mu"], c["mu_err"])
        phi_fn, pp, pchi = annular.jop_fit(c["I"], c["phi"], c["phi_err"])
        out[p] = (mu_fn, phi_fn, {"mu_params": mp, "mu_chi2": mchi, "phi_params": pp, "phi_chi2": pchi})
    return out


def _label(p):
    return flowcurve.pstar_label(p)


def annular_rows(fits, I_values=I_GRID):
    return annular.bias_table({p: (f[0], f[1]) for p, f in fits.items()}, I_values=I_values)


def annular_inc(rows, fits):
    lines = []
    for r in rows:
        lines.append((_label(r["Pstar"]), r["cell"], "7c as printed" if r["definition"] == "paper" else "torque-weighted",
                      "%.3g" % r["I"], "%.4f" % r["mu_true"], "%.4f" % r["mu_read"], "%+.1f %%" % (100 * r["rel"]),
                      "%.4f" % r["phi_true"], "%.4f" % r["phi_read"], "%+.4f" % r["dphi"]))
    t = campaign._rst_table(("P*", "cell", "rate", "I read", "mu* true", "mu* read", "excess", "Phi true",
                             "Phi read", "Phi read - true"), lines)
    fit_lines = [(_label(p), "%.4f" % f[2]["mu_params"][0], "%.4f" % f[2]["mu_params"][1], "%.3g" % f[2]["mu_params"][2],
                  "%.2f" % f[2]["mu_chi2"], "%.4f" % f[2]["phi_params"][0], "%.4f" % f[2]["phi_params"][1],
                  "%.3g" % f[2]["phi_params"][2], "%.2f" % f[2]["phi_chi2"]) for p, f in fits.items()]
    tf = campaign._rst_table(("P*", "mu1", "mu2", "I0", "chi2/dof", "Phi1", "Phi2", "I0 (Phi)", "chi2/dof (Phi)"),
                             fit_lines)
    return ("The fits of the campaign's curves (mu* = mu1 + (mu2 - mu1)/(1 + I0/I), the same form for Phi):\n\n"
            + tf + "\nWhat the cells read (excess: mu* read over the true mu* at the I read, minus 1):\n\n" + t)


def cell_points(grid=CELL_GRID, out=CELL_POINTS):
    """Finished and running points of the virtual rheometer: list of dicts (tag, Pstar, I target,
    result or progress, profile analysis)."""
    if not os.path.exists(grid):
        return []
    points, _ = sweep.load_grid(grid)
    res = []
    for p in points:
        d = os.path.join(out, p["tag"])
        rec = {"tag": p["tag"], "Pstar": p["Pstar"], "I_target": float(p["I"]), "point": p, "done": False}
        st_path = os.path.join(d, "stats.txt")
        if not os.path.exists(st_path):
            res.append(rec)
            continue
        st = logs.read_flow_stats(st_path)
        rec["done"] = os.path.exists(os.path.join(d, sweep.RESULT))
        rec["strain"] = st.header.get("strain")
        for key, name in (("v_muw", "mu"), ("v_Iapp", "Iapp"), ("v_Hc", "H"), ("v_sigw", "sigw"), ("v_mub", "mub"),
                          ("v_side", "side"), ("v_Phiapp", "phiapp"), ("c_ybot", "ybot")):
            if key in st.estimates:
                e = st.estimates[key]
                rec[name], rec[name + "_err"], rec[name + "_plateau"] = e["mean"], e["error"], e["plateau"]
        segs = campaign._segments(d)
        rec["cpu_s"] = sum(s.get("cpu_s", 0.0) or 0.0 for s in segs) if segs else None
        prof_path = os.path.join(d, "profile.chunk")
        if os.path.exists(prof_path) and "H" in rec and st.header.get("steady_from_step") is not None:
            try:
                prof = shearcell.read_profiles(prof_path, first_step=int(st.header["steady_from_step"]))
                rec["profile"] = shearcell.analyse(prof, rec["ybot"], rec["ybot"] + rec["H"], rec["Iapp"] * rec["H"])
            except logs.InputError as e:
                rec["profile_error"] = str(e)
        res.append(rec)
    return res
