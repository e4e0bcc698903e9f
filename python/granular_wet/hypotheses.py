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
The rise of a clue that changes the Lees-Edwards box itself (1: bridge viscosity, 2: liquid migration,
4: the law of the menisci): its mu*(I)/mu*(3e-3) over the campaign's, minus 1 (0 at I = 3e-3 by
definition), the measure of the paper's +17 % / +30 %; clue 4 gives it at I = 0.1 (the slope).
"""
import argparse
import json
import math
import os
import sys

import numpy as np

from . import annular, campaign, flowcurve, logs, paperdata, plots, shearcell, stats, sweep

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
CSV = os.path.join(ROOT, "examples", "flow_curves", "results", "flow_curves.csv")
CELL_GRID = os.path.join(ROOT, "examples", "shear_cell", "cell.json")
CELL_POINTS = os.path.join(ROOT, "examples", "shear_cell", "results")
DOC = os.path.join(ROOT, "doc")
FLOW = os.path.join(ROOT, "examples", "flow_curves")
CLUE1 = (os.path.join(FLOW, "viscosity.json"), os.path.join(FLOW, "results", "viscosity"))
CLUE2 = (os.path.join(FLOW, "clue2.json"), os.path.join(FLOW, "results", "clue2"))
CLUE4 = (os.path.join(FLOW, "clue4.json"), os.path.join(FLOW, "results", "clue4"))
CHECK = (os.path.join(FLOW, "clues_check.json"), os.path.join(FLOW, "results", "clues_check"))
CAMPAIGN = (os.path.join(FLOW, "campaign.json"), os.path.join(FLOW, "results", "campaign"))
#: the I at which the paper's experiments and simulations agree, from which a rise is measured
I_FROM = paperdata.INERTIAL_FROM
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
    points, opts = sweep.load_grid(grid)
    res = []
    for p in points:
        d = os.path.join(out, p["tag"])
        rec = {"tag": p["tag"], "Pstar": p["Pstar"], "I_target": float(p["I"]), "point": p, "done": False}
        # the cell's shape, the grid's own where the point sets none (None if neither does)
        rec["shape"] = tuple(float(p[k]) if k in p else float(opts["vars"][k]) if k in opts.get("vars", {}) else None
                             for k in ("H", "Lz"))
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
            e = st.estimate(key)
            if e:
                rec[name], rec[name + "_err"], rec[name + "_plateau"] = e["mean"], e["error"], e["plateau"]
        if os.path.exists(os.path.join(d, "cell.txt")):
            rec["ybot"] = sweep.read_done_file(os.path.join(d, "cell.txt"))["ybot"]
        imb = cell_imbalance(os.path.join(d, "series.txt"))
        if imb:
            rec["imbalance"], rec["imbalance_err"], rec["imbalance_plateau"] = imb
        rec["plates"] = plates_share(os.path.join(d, "plates.txt"), st.header.get("steady_from_step"))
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


def plates_share(path, first_step):
    """The backing plates' mean y force (both) over the set normal force in the steady blocks of
    plates.txt (from the step statistics start at); None for a point run before the plates (no file) or without steady blocks yet."""
    if not os.path.exists(path) or first_step is None:
        return None
    t = logs.read_ave_file(path)
    # a block written again after a kill (the file is appended to) counts once, its last copy
    last = {s: b + u for s, b, u in zip(t["TimeStep"], t["v_fpbot"], t["v_fptop"]) if s >= float(first_step)}
    return float(np.mean(list(last.values()))) if last else None


def cell_excess(rec, fits):
    """mu* of the cell over the Lees-Edwards mu* at its apparent I, minus 1, with its error."""
    p = "dry" if flowcurve.is_dry(rec["Pstar"]) else float(rec["Pstar"])
    if p not in fits or "mu" not in rec:
        return None, None
    ref = float(fits[p][0](rec["Iapp"]))
    return rec["mu"] / ref - 1.0, rec["mu_err"] / ref


def cell_imbalance(series_path):
    """From a cell point's series (fix flow/stats *series*): mu* (top) - mu* (bottom) - side share over
    its steady samples, the flowing grains' mean x acceleration (their momentum's rate of change) over
    the set normal force, zero in steady shear: (mean, block-transform error, plateau), or None."""
    if not os.path.exists(series_path):
        return None
    try:
        ser = logs.read_flow_series(series_path)
        x = (ser["v_muw"] - ser["v_mub"] - ser["v_side"])[ser["steady"]]
    except (logs.InputError, KeyError):
        return None  # not a cell's series: no imbalance to show
    if x.size < 2:
        return None
    b = stats.block_transform(x)
    return b.mean, b.error, b.plateau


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
            campaign._pm(r.get("imbalance"), r.get("imbalance_err"), 3) + ("" if r.get("imbalance_plateau", 1) else " (x)"),
            "--" if r.get("plates") is None else "%.4f" % r["plates"],
            "%.3f" % r.get("sigw", math.nan),
            "%.2f" % pr.get("w80", math.nan), "%.2f" % pr.get("core", math.nan),
            "%.2f / %.2f" % (pr.get("slip_bot", math.nan), pr.get("slip_top", math.nan)), band,
            "%.4f" % pr.get("phi_core", math.nan),
            "%.0f" % r["cpu_s"] if r.get("cpu_s") else "--"))
    t = campaign._rst_table(("point", "I app", "H", "strain", "mu* (top wall)", "excess over LE", "mu* (bottom)",
                             "side share", "top - bottom - side", "plates", "sigma22 top", "w80", "core rate", "slip bot / top", "bands (y - y_bot)",
                             "Phi core", "CPU s"), lines) if lines else "No point has statistics yet.\n"
    if preparing:
        t += "\nIn preparation (no production statistics yet): %s.\n" % ", ".join(preparing)
    if pending:
        t += "\nNot started yet: %s.\n" % ", ".join(pending)
    return t


def _shape_label(shape):
    """A cell shape (H, Lz) as the figures name it, 'H = 12, Lz = 16' (the parts known)."""
    return ", ".join("%s = %g" % (n, v) for n, v in zip(("H", "Lz"), shape) if v is not None)


def figure_profiles(recs, path):
    plt = plots._plt()
    fig, axs = plt.subplots(1, 3, figsize=(11, 4.5), sharey=True)
    # finished points; the most common cell shape solid, the others dashed and named
    done = [r for r in recs if r.get("done") and r.get("profile")]
    shapes = [r.get("shape") for r in done]
    usual = max(set(shapes), key=shapes.count) if shapes else None
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for k, r in enumerate(done):
        pr = r["profile"]
        eta = (pr["y"] - r["ybot"]) / pr["H"]
        lab = "%s, I = %.3g" % (_label(r["Pstar"] if not flowcurve.is_dry(r["Pstar"]) else "dry"), r["Iapp"])
        other = r.get("shape") != usual
        if other:
            lab += ", " + _shape_label(r["shape"])
        style = dict(color=colours[k % len(colours)], ls="--" if other else "-")
        axs[0].plot(pr["u"], eta, label=lab, **style)
        axs[1].plot(pr["phi"], eta, **style)
        axs[2].plot(pr["I"] / pr["I_app"], eta, **style)
    axs[0].plot([0, 1], [0, 1], "k:", lw=0.8)
    axs[0].set_xlabel("vx / V")
    axs[0].set_ylabel("(y - y_bottom) / H")
    axs[1].set_xlabel("solid fraction (bins of centres)")
    axs[2].set_xlabel("local I / apparent I")
    axs[2].axvline(1.0, color="k", ls=":", lw=0.8)
    fig.legend(*axs[0].get_legend_handles_labels(), loc="lower center", ncol=4, fontsize=7)
    fig.tight_layout(rect=(0, 0.2, 1, 1))
    return plots._save(fig, path)


#: how the clues of the Lees-Edwards box show on the excess figure: (label, marker, colour)
CLUE_STYLE = {1: ("clue 1: bridge viscosity", "v", "tab:blue"), 2: ("clue 2: liquid migration", "^", "tab:green"),
              4: ("clue 4", "P", "tab:purple")}


def figure_excess(ann_rows, recs, fits, path, clues=None):
    """The excess of mu* over the Lees-Edwards curve against I, every clue, the paper's marked. clues:
    {1: records, 2: records, 4: records} with their rises (clue_rises), shown as the rise over 3e-3."""
    plt = plots._plt()
    fig, axs = plt.subplots(1, 3, figsize=(12, 4), sharey=True)
    for ax, p in zip(axs, PSTARS):
        for cell, mk in (("A1", "o"), ("A2", "s")):
            for d, ls in (("paper", "-"), ("torque", "--")):
                rs = sorted((r for r in ann_rows if r["Pstar"] == p and r["cell"] == cell and r["definition"] == d),
                            key=lambda r: r["I"])
                ax.plot([r["I"] for r in rs], [100 * r["rel"] for r in rs], ls, marker=mk, ms=4,
                        label="annular %s, eq. 7c %s" % (cell, "as printed" if d == "paper" else "torque-weighted"))
        # finished points only, one series per cell shape (H, Lz)
        shapes = {}
        for r in recs:
            if r.get("done") and "mu" in r and (flowcurve.is_dry(r["Pstar"]) if p == "dry" else
                                                not flowcurve.is_dry(r["Pstar"]) and abs(float(r["Pstar"]) - p) < 1e-9):
                shapes.setdefault(r.get("shape", (None, None)), []).append((r["Iapp"],) + cell_excess(r, fits))
        for k, (shape, pts) in enumerate(sorted(shapes.items(), key=lambda kv: (kv[0][0] or 0, kv[0][1] or 0))):
            what = _shape_label(shape)
            ax.errorbar([q[0] for q in pts], [100 * q[1] for q in pts], [100 * q[2] for q in pts],
                        fmt="DsP^"[k % 4], color="k", mfc="k" if k == 0 else "none",
                        label="virtual rheometer (top wall)" + (", " + what if what else ""))
        variants = sorted({r["variant"] for c in (clues or {}).values() for r in c})
        for n, rs in sorted((clues or {}).items()):
            lab, mk, col = CLUE_STYLE[n]
            for r in rs:
                if "rise" not in r or not r.get("rise_done", True) or p == "dry" or r["Pstar"] != p:
                    continue  # the figure shows finished rises only (the tables mark the others)
                shift = 1.0 + 0.04 * (variants.index(r["variant"]) - len(variants) / 2.0) if n == 4 else 1.0
                name = "%s (%s)" % (lab, r["variant"]) if n == 4 else lab
                ax.errorbar([r["I"] * shift], [100 * r["rise"]], [100 * r["rise_err"]], fmt=mk, ms=5,
                            color=col if n != 4 else None, label=name + ", rise over I = 3e-3")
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


def film_per_grain(nb, volume):
    """The film per grain that holds the liquid of a fixed-volume point: nb bridges per grain (2 N_b/N,
    compute flow/stress) of volume V each, every bridge shared by two grains: V nb/2."""
    return volume * nb / 2.0


def clue_points(grid, out):
    """Every point of a clue's grid, finished or not: dicts with tag, Pstar, I (target), variant (the
    tag after I.._P.._), done, and where statistics exist mu, phi, nb (and the films' columns of a
    migration point) with _err and _plateau, the steady strain, the CPU of its segments."""
    if not os.path.exists(grid):
        return []
    points, opts = sweep.load_grid(grid)
    res = []
    for p in points:
        d = os.path.join(out, p["tag"])
        rec = {"tag": p["tag"], "Pstar": float(p["Pstar"]), "I": float(p["I"]), "point": p,
               "variant": p["tag"].split("_", 2)[2] if p["tag"].count("_") >= 2 else "",
               "done": os.path.exists(os.path.join(d, sweep.RESULT)), "started": os.path.isdir(d)}
        segs = campaign._segments(d)
        rec["cpu_s"] = sum(s.get("cpu_s", 0.0) or 0.0 for s in segs) if segs else None
        try:
            st = logs.read_flow_stats(os.path.join(d, opts["stats_file"]))
        except (OSError, logs.InputError):
            res.append(rec)
            continue
        discard = float(p.get("discard", opts["vars"].get("discard", 1.0)))
        rec["strain"] = max(float(st.header.get("strain", 0.0)) - discard, 0.0)
        for name, key in opts["columns"].items():
            e = st.estimate(key)  # None in the transient (the file's zeros are not values)
            if e:
                rec[name], rec[name + "_err"], rec[name + "_plateau"] = e["mean"], e["error"], bool(e["plateau"])
                rec[name + "_lower"] = bool(e.get("slow_short", False))
        if "film" in opts["columns"]:
            rec["drift"] = film_drift(os.path.join(d, "series.txt"), opts["columns"])
            rec["across"] = film_across_y(os.path.join(d, "film.chunk"), int(st.header.get("steady_from_step", 0)))
        res.append(rec)
    return res


def film_drift(series_path, columns):
    """The films' standard deviation in the last quarter of the steady series minus the first
    quarter's (liquid gathering: > 0), or None without a steady series of 8 samples."""
    try:
        ser = logs.read_flow_series(series_path)
    except (OSError, logs.InputError):
        return None
    key = columns.get("film_sd")
    if key not in ser:
        return None
    y = ser[key][ser["steady"]]
    if y.size < 8:
        return None
    q = y.size // 4
    return float(np.mean(y[-q:]) - np.mean(y[:q]))


def film_across_y(chunk_path, first_step):
    """Where the liquid sits across the gap (film.chunk of a migration point, blocks from first_step on):
    (the bins' steady mean film, max - min over the mean, and its correlation with the bins' number
    density: > 0, the films are thicker where the packing is denser), or None without such blocks."""
    try:
        f = logs.read_ave_file(chunk_path)
    except (OSError, logs.InputError):
        return None
    if not f.is_blocks or "c_filmv" not in f.columns or not isinstance(f.data["c_filmv"], np.ndarray):
        return None
    keep = f.blocks[f.block_columns[0]] >= first_step
    if not keep.any():
        return None
    cnt = f.data["Ncount"][keep]
    film = (f.data["c_filmv"][keep] * cnt).sum(axis=0) / np.maximum(cnt.sum(axis=0), 1e-300)
    dens = f.data["density/number"][keep].mean(axis=0)
    corr = float(np.corrcoef(film, dens)[0, 1]) if np.ptp(film) > 0 and np.ptp(dens) > 0 else 0.0
    return float(np.ptp(film) / np.mean(film)), corr


def _le_at(curves, fits, pstar, I):
    """The campaign's mu* at (P*, I) and its error: the point's own where the campaign has one (its
    measured I within 1 % of I), else the curve through the points (error of the nearest point)."""
    c = curves[pstar]
    k = int(np.argmin(np.abs(np.log(c["I"] / I))))
    if abs(c["I"][k] / I - 1.0) < 1e-2:
        return float(c["mu"][k]), float(c["mu_err"][k])
    return float(fits[pstar][0](I)), float(c["mu_err"][k])


def rise(mu, err, mu0, err0, le, le_err, le0, le_err0):
    """(mu/mu0)/(le/le0) - 1 and its error (relative errors of the four in quadrature)."""
    r = (mu / mu0) / (le / le0)
    rel = math.sqrt((err / mu) ** 2 + (err0 / mu0) ** 2 + (le_err / le) ** 2 + (le_err0 / le0) ** 2)
    return r - 1.0, r * rel


def clue_rises(recs, curves, fits):
    """Per point with mu* at I > I_FROM whose variant has mu* at I_FROM too (same P*): its rise over
    I_FROM against the campaign's, and the excess mu*/mu*_LE - 1 at its own I. Adds 'rise', 'rise_err',
    'excess', 'excess_err' to the records ('rise_done': both points finished); returns them."""
    base = {(r["variant"], r["Pstar"]): r for r in recs if "mu" in r and abs(r["I"] / I_FROM - 1) < 1e-9}
    for r in recs:
        if "mu" not in r or r["Pstar"] not in curves:
            continue
        le, le_e = _le_at(curves, fits, r["Pstar"], r["I"])
        r["mu_le"], r["mu_le_err"] = le, le_e
        r["excess"], r["excess_err"] = r["mu"] / le - 1.0, math.hypot(r["mu_err"] / le, r["mu"] * le_e / le ** 2)
        b = base.get((r["variant"], r["Pstar"]))
        if b is not None and b is not r:
            le0, le0_e = _le_at(curves, fits, r["Pstar"], I_FROM)
            r["rise"], r["rise_err"] = rise(r["mu"], r["mu_err"], b["mu"], b["mu_err"], le, le_e, le0, le0_e)
            r["rise_done"] = bool(r.get("done", True) and b.get("done", True))
    return recs


def _status(r):
    return r["tag"] + ("" if r["done"] else " (unfinished)")


def _pm_rec(r, k, nd=3):
    if k not in r:
        return "--"
    return campaign._pm(r[k], r[k + "_err"], nd, lower=r.get(k + "_lower", False)) + \
        ("" if r.get(k + "_plateau", True) else " (x)")


def _pct(r, k):
    return "%+.1f +- %.1f %%" % (100 * r[k], 100 * r[k + "_err"]) if k in r else "--"


def clue2_inc(recs, campaign_rows):
    """rst table of clue 2: each migration point against the campaign's fixed-volume point."""
    fixed = {(float(c["Pstar_target"]), float(c["I_target"])): c for c in campaign_rows
             if not flowcurve.is_dry(c["Pstar_target"])}
    lines = []
    for r in recs:
        if "mu" not in r:
            lines.append((r["tag"] + " (unfinished)",) + ("--",) * 12 + ("%.0f" % r["cpu_s"] if r.get("cpu_s") else "--",))
            continue
        c = fixed.get((r["Pstar"], r["I"]), {})
        v = float(r["point"].get("film", math.nan)) / (float(c["nb"]) / 2) if c.get("nb") else 1.0e-3
        lines.append((
            _status(r), "%.2f" % r.get("strain", 0.0), _pm_rec(r, "mu"), _pm_rec(r, "phi", 4),
            "%+.4f" % (r["mu"] - float(c["mu"])) if c else "--",
            "%+.4f" % (r["phi"] - float(c["phi"])) if c and "phi" in r else "--",
            "%.3f / %.3f" % (r["nb"], float(c["nb"])) if c and "nb" in r else "--",
            "%.3f" % (r["film"] / float(r["point"]["film"])) if "film" in r else "--",
            "%.2f" % (r["vbridge"] / v) if "vbridge" in r else "--",
            "%.2f / %.2f" % (r["film_sd"] / v, r["film_max"] / v) if "film_sd" in r else "--",
            "%+.3f" % (r["drift"] / v) if r.get("drift") is not None else "--",
            "%.2f / %+.2f" % r["across"] if r.get("across") else "--",
            _pct(r, "rise"), "%.0f" % r["cpu_s"] if r.get("cpu_s") else "--"))
    head = ("point", "strain", "mu*", "Phi", "mu* - fixed V", "Phi - fixed V", "bridges per grain (fixed V)",
            "film share", "mean bridge / V", "film sd / max (V)", "film sd drift (V)",
            "film across y: spread / corr. density", "rise over 3e-3", "CPU s")
    return campaign._rst_table(head, lines)


def clue4_rows(recs, curves, fits):
    """One row per (variant, P*): mu* at I_FROM and 0.1, the rise of mu* between them against the
    campaign's (the slope), with errors; points not (yet) measured give None."""
    out = []
    keys = []
    for r in recs:
        if (r["variant"], r["Pstar"]) not in keys:
            keys.append((r["variant"], r["Pstar"]))
    for v, p in keys:
        lo = [r for r in recs if r["variant"] == v and r["Pstar"] == p and abs(r["I"] / I_FROM - 1) < 1e-9]
        hi = [r for r in recs if r["variant"] == v and r["Pstar"] == p and r["I"] > I_FROM]
        row = {"variant": v, "Pstar": p, "lo": lo[0] if lo else None, "hi": hi[0] if hi else None}
        if row["hi"] and row["hi"]["done"] and "mu" in row["hi"] and p in curves and p in paperdata.INERTIAL_EXCESS:
            # the mu*(3e-3) that would give the paper's excess rise with this change's mu*(0.1)
            b = row["hi"]
            le0, _ = _le_at(curves, fits, p, I_FROM)
            le1, _ = _le_at(curves, fits, p, b["I"])
            row["need_lo"] = b["mu"] * le0 / (le1 * (1.0 + paperdata.INERTIAL_EXCESS[p]))
        if row["lo"] and row["hi"] and "mu" in row["lo"] and "mu" in row["hi"] and p in curves:
            a, b = row["lo"], row["hi"]
            le0, le0e = _le_at(curves, fits, p, a["I"])
            le1, le1e = _le_at(curves, fits, p, b["I"])
            row["dmu"], row["dmu_err"] = b["mu"] - a["mu"], math.hypot(a["mu_err"], b["mu_err"])
            row["dmu_le"], row["dmu_le_err"] = le1 - le0, math.hypot(le0e, le1e)
            row["rise"], row["rise_err"] = rise(b["mu"], b["mu_err"], a["mu"], a["mu_err"], le1, le1e, le0, le0e)
        out.append(row)
    return out


def clue4_inc(rows):
    lines = []
    for w in rows:
        cells = []
        for k in ("lo", "hi"):
            r = w[k]
            cells.append("--" if r is None else (_pm_rec(r, "mu") if "mu" in r else "(unfinished)") +
                         ("" if r is None or r["done"] or "mu" not in r else " (unfinished)"))
        cpu = sum((w[k] or {}).get("cpu_s") or 0.0 for k in ("lo", "hi"))
        lines.append((w["variant"], _label(w["Pstar"]), cells[0], cells[1],
                      campaign._pm(w.get("dmu"), w.get("dmu_err"), 3), campaign._pm(w.get("dmu_le"), w.get("dmu_le_err"), 3),
                      _pct(w, "rise"), "%.3f" % w["need_lo"] if "need_lo" in w else "--",
                      "%.0f" % cpu if cpu else "--"))
    head = ("change", "P*", "mu* at I = 3e-3", "mu* at I = 0.1", "rise of mu*", "campaign's rise", "excess rise",
            "paper's rise needs", "CPU s")
    return campaign._rst_table(head, lines)


def check_factors(grid=CHECK[0], out=CHECK[1]):
    """CPU of each option's short point over the default one's (the same preparation and strain):
    {variant: ratio}; {} until the check has its reference point."""
    recs = {r["variant"]: r for r in clue_points(grid, out) if r["done"] and r.get("cpu_s")}
    if "ref" not in recs:
        return {}
    return {v: r["cpu_s"] / recs["ref"]["cpu_s"] for v, r in recs.items() if v != "ref"}


def _factor_of(point, factors):
    for key, name in (("migration", "mig"), ("law", None), ("rupture", "rupwillett"), ("vspread", "spread")):
        if key in point:
            n = name or str(point[key])
            return factors.get(n), n
    if "volume" in point:
        n = "V%g" % float(point["volume"])
        return factors.get(n), n
    return 1.0, "ref"


def cost_rows(grid, model, factors, tol_phi=0.002):
    """Estimated CPU of every point of a grid on one core: the campaign's fitted cost model
    (campaign.cost_model: CPU per strain, error^2 x strain of mu* and Phi, as log y = c(P*) + b log I)
    times the option's measured CPU factor (check_factors; 1 where not measured), for the steady
    strain that the grid's tolerance on mu* needs, between its min_strain and max_strain."""
    points, opts = sweep.load_grid(grid)

    def pred(fit, pstar, I):
        c, b, _ = fit
        key = [k for k in c if not flowcurve.is_dry(k) and abs(float(k) - pstar) < 1e-9][0]
        return math.exp(c[key] + b * math.log(I))

    out = []
    for p in points:
        v = dict(opts["vars"])
        v.update(p)
        ps, I = float(p["Pstar"]), float(p["I"])
        tol = float(v.get("tol_mu", 0.01))
        lo, hi, disc = float(v.get("min_strain", 1.0)), float(v.get("max_strain", 5.0)), float(v.get("discard", 1.0))
        k_mu, k_phi = pred(model["mu"], ps, I), pred(model["phi"], ps, I)
        need = max(k_mu / tol ** 2, k_phi / tol_phi ** 2, stats.SLOW_RUNS * flowcurve.flow_point_slow(I))
        steady = min(max(need, lo), hi)
        f, fname = _factor_of(p, factors)
        cps = pred(model["cpu"], ps, I) * (f if f else 1.0)
        out.append({"tag": p["tag"], "cps": cps, "factor": f, "factor_of": fname, "steady": steady,
                    "need": need, "reached": need <= hi, "mu_err": math.sqrt(k_mu / steady),
                    "cpu_s": cps * (steady + disc), "cpu_max_s": cps * (hi + disc)})
    return out


def cost_inc(rows):
    lines = [(r["tag"], "%.0f" % r["cps"], "%.2f (%s)" % (r["factor"], r["factor_of"]) if r["factor"] else
              "1 (not measured)", "%.2f" % r["steady"], "%.4f" % r["mu_err"],
              "yes" if r["reached"] else "no (needs %.1f)" % r["need"], "%.0f" % r["cpu_s"], "%.0f" % r["cpu_max_s"])
             for r in rows]
    t = campaign._rst_table(("point", "CPU per strain (s)", "option's CPU factor", "steady strain", "mu* error",
                             "tolerance reached", "CPU s", "CPU s at max_strain"), lines)
    return t + "\nTotal: %.1f CPU hours on one core (%.1f if every point runs to its max_strain).\n" % (
        sum(r["cpu_s"] for r in rows) / 3600.0, sum(r["cpu_max_s"] for r in rows) / 3600.0)


def clue_records(curves, fits, clue1=CLUE1, clue2=CLUE2, clue4=CLUE4):
    """{1, 2, 4: records with their rises}: clue 1 the viscosity study's main points (variant visc)."""
    out = {}
    for n, (g, d) in ((1, clue1), (2, clue2), (4, clue4)):
        recs = clue_points(g, d)
        if n == 1:
            recs = [r for r in recs if r["variant"] == "visc"]
        out[n] = clue_rises(recs, curves, fits)
    return out


def report(csv_path=CSV, grid=CELL_GRID, points=CELL_POINTS, doc=DOC, stream=sys.stdout, clue1=CLUE1, clue2=CLUE2,
           clue4=CLUE4, check=CHECK, base=CAMPAIGN, cell_csv=None):
    """The page's tables (doc/*.inc) and figures, and the cell's summary (cell_csv, by default
    shear_cell.csv in the cell's points folder), from the committed results."""
    curves = le_curves(csv_path)
    fits = fitted(curves)
    ann = annular_rows(fits)
    flowcurve.atomic_write_text(os.path.join(doc, "hypotheses_annular.inc"), annular_inc(ann, fits))
    recs = cell_points(grid, points)
    flowcurve.atomic_write_text(os.path.join(doc, "hypotheses_cell.inc"), cell_inc(recs, fits))
    clues = clue_records(curves, fits, clue1, clue2, clue4)
    base_rows = campaign.load(*base)[0] if os.path.exists(base[0]) else []
    main_rows = [r for r in base_rows if not r.get("variant") and r.get("model", "ours") == "ours" and r.get("N") == 1000]
    flowcurve.atomic_write_text(os.path.join(doc, "hypotheses_clue2.inc"), clue2_inc(clues[2], main_rows))
    c4 = clue4_rows(clues[4], curves, fits)
    flowcurve.atomic_write_text(os.path.join(doc, "hypotheses_clue4.inc"), clue4_inc(c4))
    model = campaign.cost_model(base_rows) if base_rows else None
    if model is not None:
        factors = check_factors(*check)
        cost = ""
        for name, g in (("Clue 2", clue2[0]), ("Clue 4", clue4[0])):
            if os.path.exists(g):
                cost += "%s (``%s``):\n\n%s\n" % (name, os.path.relpath(g, ROOT), cost_inc(cost_rows(g, model, factors)))
        flowcurve.atomic_write_text(os.path.join(doc, "hypotheses_cost.inc"), cost)
    figure_excess(ann, recs, fits, os.path.join(doc, "hypotheses.png"), clues)
    if any(r.get("profile") for r in recs):
        figure_profiles(recs, os.path.join(doc, "hypotheses_profiles.png"))
    rows = []
    for r in recs:
        if "mu" in r:
            ex, exe = cell_excess(r, fits)
            pr = r.get("profile", {})
            rows.append({k: r.get(k) for k in ("tag", "Pstar", "I_target", "Iapp", "Iapp_err", "H", "mu", "mu_err",
                                                "mu_plateau", "mub", "mub_err", "side", "side_err", "sigw", "sigw_err",
                                                "phiapp", "plates", "strain", "cpu_s", "done")})
            rows[-1].update({"excess": ex, "excess_err": exe, "imbalance": r.get("imbalance"),
                             "imbalance_err": r.get("imbalance_err"), "w80": pr.get("w80"), "core": pr.get("core"),
                             "slip_bot": pr.get("slip_bot"), "slip_top": pr.get("slip_top"),
                             "phi_core": pr.get("phi_core"), "mu_core": pr.get("mu_core"),
                             "bands": len(pr.get("bands", []))})
    if rows:
        campaign.write_rows(cell_csv or os.path.join(points, "shear_cell.csv"), list(rows[0].keys()), rows)
    stream.write(annular_inc(ann, fits) + "\n" + cell_inc(recs, fits) + "\n" + clue2_inc(clues[2], main_rows) + "\n" +
                 clue4_inc(c4))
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
