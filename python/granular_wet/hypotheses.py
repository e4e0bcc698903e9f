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
    """{label: (mu_fn, phi_fn, info)}: the curves through the measured points (PCHIP in ln I), and as a
    cross-check the weighted quadratic in I (info: its mu_fn, coefficients and chi2 per dof)."""
    out = {}
    for p, c in curves.items():
        q, coef, chi2 = annular.quadratic_fit(c["I"], c["mu"], c["mu_err"])
        out[p] = (annular.log_interpolant(c["I"], c["mu"]), annular.log_interpolant(c["I"], c["phi"]),
                  {"quad": q, "quad_coef": coef, "quad_chi2": chi2})
    return out


def _label(p):
    return flowcurve.pstar_label(p)


def annular_rows(fits, I_values=I_GRID):
    return annular.bias_table({p: (f[0], f[1]) for p, f in fits.items()}, I_values=I_values)


def annular_inc(rows, fits):
    lines = []
    for r in rows:
        lines.append((_label(r["Pstar"]), r["cell"], "7c as printed" if r["definition"] == "paper" else "torque-weighted",
                      "%.3g" % r["I"], "%.4f" % r["mu_true"], "%.4f" % r["mu_read"], "%+.2f %%" % (100 * r["rel"]),
                      "%.4f" % r["phi_true"], "%.4f" % r["phi_read"], "%+.4f" % r["dphi"]))
    t = campaign._rst_table(("P*", "cell", "rate", "I read", "mu* true", "mu* read", "excess", "Phi true",
                             "Phi read", "Phi read - true"), lines)
    # cross-check: the same reading of the weighted quadratic fits, at I = 0.1 with 7c as printed
    chk = []
    for p, f in fits.items():
        for cell in ("A1", "A2"):
            Ir, mur, _ = annular.reading(cell, f[2]["quad"], 0.1, None if p == "dry" else p)
            chk.append((_label(p), cell, "%.2f" % f[2]["quad_chi2"], "%+.2f %%" % (100 * (mur / float(f[2]["quad"](Ir)) - 1))))
    tc = campaign._rst_table(("P*", "cell", "quadratic fit chi2/dof", "excess at I = 0.1 (7c as printed)"), chk)
    return ("What the cells read (excess: mu* read over the true mu* at the I read, minus 1; the true curves\n"
            "pass through the campaign's points, monotone cubic in ln I):\n\n" + t +
            "\nThe same with a weighted quadratic mu*(I) fitted to the campaign's points instead:\n\n" + tc)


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
            rec["started"] = os.path.isdir(d)
            res.append(rec)
            continue
        st = logs.read_flow_stats(st_path)
        rec["done"] = os.path.exists(os.path.join(d, sweep.RESULT))
        # steady strain: samples times the sampling interval (the box is orthogonal: fix flow/stats' own
        # strain is 0 here)
        rec["strain"] = st.header.get("steady", 0) * float(p.get("sample", 1.0e-3))
        for key, name in (("v_muw", "mu"), ("v_Iapp", "Iapp"), ("v_Hc", "H"), ("v_sigw", "sigw"), ("v_mub", "mub"),
                          ("v_side", "side"), ("v_Phiapp", "phiapp")):
            if key in st.estimates:
                e = st.estimates[key]
                rec[name], rec[name + "_err"], rec[name + "_plateau"] = e["mean"], e["error"], e["plateau"]
        if os.path.exists(os.path.join(d, "cell.txt")):
            rec["ybot"] = sweep.read_done_file(os.path.join(d, "cell.txt"))["ybot"]
        segs = campaign._segments(d)
        rec["cpu_s"] = sum(s.get("cpu_s", 0.0) or 0.0 for s in segs) if segs else None
        prof_path = os.path.join(d, "profile.chunk")
        if os.path.exists(prof_path) and "H" in rec and "ybot" in rec and st.header.get("steady_from_step") is not None:
            try:
                prof = shearcell.read_profiles(prof_path, first_step=int(st.header["steady_from_step"]))
                rec["profile"] = shearcell.analyse(prof, rec["ybot"], rec["ybot"] + rec["H"], rec["Iapp"] * rec["H"])
            except logs.InputError as e:
                rec["profile_error"] = str(e)
        res.append(rec)
    return res


def cell_excess(rec, fits):
    """mu* of the cell over the Lees-Edwards mu* at its apparent I, minus 1, with its error."""
    p = "dry" if flowcurve.is_dry(rec["Pstar"]) else float(rec["Pstar"])
    if p not in fits or "mu" not in rec:
        return None, None
    ref = float(fits[p][0](rec["Iapp"]))
    return rec["mu"] / ref - 1.0, rec["mu_err"] / ref


def cell_inc(recs, fits):
    lines, pending, preparing = [], [], []
    for r in recs:
        if "mu" not in r:
            (preparing if r.get("started") else pending).append(r["tag"])
            continue
        ex, exe = cell_excess(r, fits)
        pr = r.get("profile", {})
        bands = pr.get("bands", [])
        band = "; ".join("%.1f-%.1f" % (b[0] - r["ybot"], b[1] - r["ybot"]) for b in bands) if bands else "none"
        lines.append((
            r["tag"] + ("" if r["done"] else " (unfinished)"), "%.4g" % r["Iapp"], "%.2f" % r["H"],
            "%.2f" % (r.get("strain") or 0.0),
            campaign._pm(r["mu"], r["mu_err"], 3) + ("" if r.get("mu_plateau") else " (x)"),
            "%+.1f +- %.1f %%" % (100 * ex, 100 * exe) if ex is not None else "--",
            campaign._pm(r.get("mub"), r.get("mub_err"), 3), "%.3f" % r.get("side", math.nan),
            "%.3f" % r.get("sigw", math.nan),
            "%.2f" % pr.get("w80", math.nan), "%.2f" % pr.get("core", math.nan),
            "%.2f / %.2f" % (pr.get("slip_bot", math.nan), pr.get("slip_top", math.nan)), band,
            "%.4f" % pr.get("phi_core", math.nan),
            "%.0f" % r["cpu_s"] if r.get("cpu_s") else "--"))
    t = campaign._rst_table(("point", "I app", "H", "strain", "mu* (top wall)", "excess over LE", "mu* (bottom)",
                             "side share", "sigma22 top", "w80", "core rate", "slip bot / top", "bands (y - y_bot)",
                             "Phi core", "CPU s"), lines) if lines else "No point has statistics yet.\n"
    if preparing:
        t += "\nIn preparation (no production statistics yet): %s.\n" % ", ".join(preparing)
    if pending:
        t += "\nNot started yet: %s.\n" % ", ".join(pending)
    return t


def figure_profiles(recs, path):
    plt = plots._plt()
    fig, axs = plt.subplots(1, 3, figsize=(11, 4), sharey=True)
    for r in recs:
        pr = r.get("profile")
        if not pr:
            continue
        eta = (pr["y"] - r["ybot"]) / pr["H"]
        lab = "%s, I = %.3g" % (_label(r["Pstar"] if not flowcurve.is_dry(r["Pstar"]) else "dry"), r["Iapp"])
        axs[0].plot(pr["u"], eta, label=lab)
        axs[1].plot(pr["phi"], eta)
        axs[2].plot(pr["I"] / pr["I_app"], eta)
    axs[0].plot([0, 1], [0, 1], "k:", lw=0.8)
    axs[0].set_xlabel("vx / V")
    axs[0].set_ylabel("(y - y_bottom) / H")
    axs[1].set_xlabel("solid fraction (bins of centres)")
    axs[2].set_xlabel("local I / apparent I")
    axs[2].axvline(1.0, color="k", ls=":", lw=0.8)
    axs[0].legend(fontsize=7)
    fig.tight_layout()
    return plots._save(fig, path)


def figure_excess(ann_rows, recs, fits, path):
    """The excess of mu* over the Lees-Edwards curve against I, every clue, the paper's marked."""
    plt = plots._plt()
    fig, axs = plt.subplots(1, 3, figsize=(12, 4), sharey=True)
    for ax, p in zip(axs, PSTARS):
        for cell, mk in (("A1", "o"), ("A2", "s")):
            for d, ls in (("paper", "-"), ("torque", "--")):
                rs = sorted((r for r in ann_rows if r["Pstar"] == p and r["cell"] == cell and r["definition"] == d),
                            key=lambda r: r["I"])
                ax.plot([r["I"] for r in rs], [100 * r["rel"] for r in rs], ls, marker=mk, ms=4,
                        label="annular %s, eq. 7c %s" % (cell, "as printed" if d == "paper" else "torque-weighted"))
        pts = [(r["Iapp"],) + cell_excess(r, fits) for r in recs
               if "mu" in r and (flowcurve.is_dry(r["Pstar"]) if p == "dry" else
                                 not flowcurve.is_dry(r["Pstar"]) and abs(float(r["Pstar"]) - p) < 1e-9)]
        if pts:
            ax.errorbar([q[0] for q in pts], [100 * q[1] for q in pts], [100 * q[2] for q in pts], fmt="D", color="k",
                        label="virtual rheometer (top wall)")
        if p in paperdata.INERTIAL_EXCESS:
            ax.plot([3e-3, 0.1], [0, 100 * paperdata.INERTIAL_EXCESS[p]], "r:", lw=1.5,
                    label="the paper's experiments (up to)")
            ax.plot([0.1], [100 * paperdata.INERTIAL_EXCESS[p]], "r*", ms=12)
        ax.axhline(0.0, color="k", lw=0.6)
        ax.set_xscale("log")
        ax.set_xlabel("I (as read)")
        ax.set_title(_label(p))
    axs[0].set_ylabel("mu* read / mu*(I) Lees-Edwards - 1 (%)")
    seen = {}
    for ax in axs:  # one legend for every panel's curves, below them
        for h, lab in zip(*ax.get_legend_handles_labels()):
            seen.setdefault(lab, h)
    fig.legend(list(seen.values()), list(seen.keys()), fontsize=7, loc="lower center", ncol=3)
    fig.tight_layout(rect=(0, 0.14, 1, 1))
    return plots._save(fig, path)


def report(csv_path=CSV, grid=CELL_GRID, points=CELL_POINTS, doc=DOC, stream=sys.stdout):
    fits = fitted(le_curves(csv_path))
    ann = annular_rows(fits)
    flowcurve.atomic_write_text(os.path.join(doc, "hypotheses_annular.inc"), annular_inc(ann, fits))
    recs = cell_points(grid, points)
    flowcurve.atomic_write_text(os.path.join(doc, "hypotheses_cell.inc"), cell_inc(recs, fits))
    figure_excess(ann, recs, fits, os.path.join(doc, "hypotheses.png"))
    if any(r.get("profile") for r in recs):
        figure_profiles(recs, os.path.join(doc, "hypotheses_profiles.png"))
    rows = []
    for r in recs:
        if "mu" in r:
            ex, exe = cell_excess(r, fits)
            pr = r.get("profile", {})
            rows.append({k: r.get(k) for k in ("tag", "Pstar", "I_target", "Iapp", "Iapp_err", "H", "mu", "mu_err",
                                                "mu_plateau", "mub", "mub_err", "side", "side_err", "sigw", "sigw_err",
                                                "phiapp", "strain", "cpu_s", "done")})
            rows[-1].update({"excess": ex, "excess_err": exe, "w80": pr.get("w80"), "core": pr.get("core"),
                             "slip_bot": pr.get("slip_bot"), "slip_top": pr.get("slip_top"),
                             "phi_core": pr.get("phi_core"), "mu_core": pr.get("mu_core"),
                             "bands": len(pr.get("bands", []))})
    if rows:
        campaign.write_rows(os.path.join(points, "shear_cell.csv"), list(rows[0].keys()), rows)
    stream.write(annular_inc(ann, fits) + "\n" + cell_inc(recs, fits))
    return ann, recs


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python3 -m granular_wet.hypotheses", description=__doc__.split("\n")[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    r = sub.add_parser("report", help="tables and figures of doc/hypotheses.rst")
    r.add_argument("--csv", default=CSV, help="the flow-curve campaign's summary (Lees-Edwards curves)")
    r.add_argument("--cell-grid", default=CELL_GRID)
    r.add_argument("--cell-points", default=CELL_POINTS)
    r.add_argument("--doc", default=DOC)
    a = ap.parse_args(argv)
    try:
        report(a.csv, a.cell_grid, a.cell_points, a.doc)
    except logs.InputError as e:
        sys.stderr.write("error: %s\n" % e)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
