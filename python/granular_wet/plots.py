# GRANULAR_WET: analysis tools for DEM of wet granular materials (GPL-2.0).
"""PNG plots (matplotlib, Agg backend): flow curves, time series, velocity profile, error vs cost."""
import os

import numpy as np

from . import flowcurve, logs, paperdata


def _plt():
    import matplotlib
    matplotlib.use("Agg")  # no display on compute nodes / CI
    import matplotlib.pyplot as plt
    return plt


def _save(fig, path):
    # Write next to the target then rename, as for the tables: a killed run leaves no half PNG.
    path = os.fspath(path)
    root, ext = os.path.splitext(path)
    tmp = "%s.tmp%d%s" % (root, os.getpid(), ext or ".png")
    fig.savefig(tmp, dpi=120)
    os.replace(tmp, path)
    fig.clf()
    _plt().close(fig)
    return path


def _groups(rows):
    # Series by target P* when the table has one: a measured P* scatters around it. Dry points
    # (P* "dry", or 0 / empty in older tables) form the series "dry", last.
    by = {}
    for r in rows:
        p = r.get("Pstar_target")
        if p is None:
            p = r.get("Pstar")
        if r.get("I") is None:
            continue
        by.setdefault(flowcurve.pstar_value(p), []).append(r)
    return {p: sorted(by[p], key=lambda r: float(r["I"])) for p in sorted(by, key=flowcurve.pstar_sort_key)}


def _col(rows, name):
    out = []
    for r in rows:
        v = r.get(name)
        try:
            out.append(np.nan if v is None else float(v))
        except ValueError:
            raise logs.InputError("column %s holds %r, not a number" % (name, v)) from None
    return np.array(out)


def _err(rows, name):
    e = _col(rows, name)
    return e if np.isfinite(e).any() else None


def flow_axes(ax_mu, ax_phi):
    """mu*(I) and Phi(I) panels: log I axis, labels, grid."""
    for ax, lab in ((ax_mu, r"$\mu^*$"), (ax_phi, r"$\Phi$")):
        ax.set_xscale("log")
        ax.set_xlabel("I")
        ax.set_ylabel(lab)
        ax.grid(True, which="both", alpha=0.3)


def excess_band(ax, I, mu, excess, color, i_from=paperdata.INERTIAL_FROM, label=None):
    """The paper's inertial remark drawn on a flow curve: above I = i_from its experiments exceed its
    simulations by up to `excess` (relative). The band rises from the curve at i_from to (1 + excess)
    times it at the curve's largest I, linearly in ln I (the paper gives the largest excess, not where it
    is reached)."""
    I, mu = np.asarray(I, dtype=float), np.asarray(mu, dtype=float)
    ok = np.isfinite(I) & np.isfinite(mu) & (I > 0)
    I, mu = I[ok], mu[ok]
    if I.size < 2 or I.max() <= i_from:
        return None
    order = np.argsort(I)
    x = np.geomspace(i_from, I.max(), 40)
    base = np.exp(np.interp(np.log(x), np.log(I[order]), np.log(mu[order])))
    ramp = excess * np.log(x / i_from) / np.log(I.max() / i_from)
    ax.plot(x, base * (1 + ramp), ls="--", lw=1.0, color=color)
    return ax.fill_between(x, base, base * (1 + ramp), color=color, alpha=0.12, lw=0, label=label)


def plot_flow_curves(rows, path, paper=True, title=None, excess=False):
    """mu*(I) and Phi(I), one series per P*, error bars from the table, the paper's points. excess: also
    the paper's faster rise of its experiments' mu* above I = 3e-3 (excess_band) on the curves of the
    P* it gives it for."""
    groups = _groups(rows)
    logs.require_columns(set().union(*[set(r) for r in rows]) if rows else set(), ["I", "mu"],
                         "columns", "the flow-curve table")
    npts = sum(np.sum(np.isfinite(_col(rs, "I")) & np.isfinite(_col(rs, "mu")) & (_col(rs, "I") > 0))
               for rs in groups.values())
    if npts == 0:
        raise logs.InputError("the flow-curve table has no point with a value of I > 0 and of mu: nothing to plot")
    plt = _plt()
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 4.4))
    colors = {}
    # small marks and capped bars: the error bars are of the size of the marks at this scale
    style = dict(marker="o", ms=3.5, capsize=3, elinewidth=1.2, capthick=1.2)
    for k, (p, rs) in enumerate(groups.items()):
        I = _col(rs, "I")
        label = flowcurve.pstar_label(p)
        line = ax1.errorbar(I, _col(rs, "mu"), yerr=_err(rs, "mu_err"), label=label, **style)
        colors[p] = line[0].get_color()
        phi = _col(rs, "phi")
        if np.isfinite(phi).any():
            ax2.errorbar(I, phi, yerr=_err(rs, "phi_err"), color=colors[p], label=label, **style)
        if excess and p in paperdata.INERTIAL_EXCESS:
            excess_band(ax1, I, _col(rs, "mu"), paperdata.INERTIAL_EXCESS[p], colors[p],
                        label="%s: the paper's experiments, up to +%.0f %% above I = 3e-3"
                        % (label, 100 * paperdata.INERTIAL_EXCESS[p]))
    if paper:
        ax1.axhline(paperdata.DRY_MU_QUASISTATIC, color="gray", ls=":", label="dry, quasistatic (paper)")
        for pt in paperdata.WET_POINTS:
            c = colors.get(pt["Pstar"], "k")
            m = "s" if pt["kind"] == "simulation" else "^"
            lab = "the paper's %s, P* = %g" % (pt["kind"], pt["Pstar"])
            ax1.plot(pt["I"], pt["mu"], m, mfc="none", color=c, ms=9, label=lab)
            ax2.plot(pt["I"], pt["phi"], m, mfc="none", color=c, ms=9, label=lab)
    flow_axes(ax1, ax2)
    # below both panels: inside, it hides the curves of the stronger cohesion
    handles, labels = ax1.get_legend_handles_labels()
    ncol = min(len(labels), 4 if excess else 5)
    fig.legend(handles, labels, loc="lower center", ncol=ncol, fontsize=7, frameon=False)
    if title:
        fig.suptitle(title)
    nrows = -(-len(labels) // ncol)
    fig.tight_layout(rect=(0, 0.035 * nrows + 0.02, 1, 1))
    return _save(fig, path)


def plot_time_series(strain, series, path, title=None, steady_from=None):
    """Paper fig. 5: stresses (top) and solid fraction (bottom) against strain.

    series: dict label -> array, e.g. {"sigma11": ..., "sigma22": ..., "sigma12": ..., "Phi": ...};
    entries whose label starts with "phi" (any case) go to the lower panel. steady_from: strain where
    the steady part begins (the transient before it is shaded)."""
    plt = _plt()
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    for lab, y in series.items():
        ax = ax2 if lab.lower().startswith("phi") else ax1
        ax.plot(strain, y, lw=0.8, label=lab)
    if steady_from is not None and len(strain):
        for ax in (ax1, ax2):
            ax.axvspan(np.min(strain), steady_from, color="0.85", zorder=0,
                       label="transient (discarded)" if ax is ax1 else None)
    ax1.set_ylabel("stress")
    ax2.set_ylabel(r"$\Phi$")
    ax2.set_xlabel(r"strain $\gamma$")
    for ax in (ax1, ax2):
        if ax.lines:
            ax.legend(fontsize=8)
        ax.grid(True, alpha=0.3)
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    return _save(fig, path)


def plot_velocity_profile(y, vx, path, err=None, fit=True, title=None):
    """Paper fig. 4: v_x against y, with the linear fit expected for homogeneous shear."""
    plt = _plt()
    fig, ax = plt.subplots(figsize=(5, 4))
    ax.errorbar(vx, y, xerr=err, fmt="o", capsize=2, label="chunk average")
    if fit and len(y) >= 2:
        k, b = np.polyfit(y, vx, 1)
        ys = np.linspace(np.min(y), np.max(y), 50)
        ax.plot(k * ys + b, ys, "-", label="linear fit, slope %.3g" % k)
    ax.set_xlabel(r"$v_x$")
    ax.set_ylabel("y")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    if title:
        ax.set_title(title)
    fig.tight_layout()
    return _save(fig, path)


def plot_error_vs_cost(cost, error, path, plateau=None, xlabel="CPU time (s)", title=None):
    """Error bar of mu* against the cost of the run; the cost^(-1/2) line through the last point
    shows whether the error already decreases as for independent samples."""
    plt = _plt()
    cost = np.asarray(cost, dtype=float)
    error = np.asarray(error, dtype=float)
    fig, ax = plt.subplots(figsize=(5, 4))
    if plateau is None:
        ax.loglog(cost, error, "o-", label="block-transform error")
    else:
        plateau = np.asarray(plateau, dtype=bool)
        ax.loglog(cost, error, "-", color="gray")
        ax.loglog(cost[plateau], error[plateau], "o", label="plateau found")
        ax.loglog(cost[~plateau], error[~plateau], "x", label="no plateau (corrected error)")
    if cost.size:
        ax.loglog(cost, error[-1] * np.sqrt(cost[-1] / cost), ":", label=r"$\propto$ cost$^{-1/2}$")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(r"error of $\mu^*$")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    if title:
        ax.set_title(title)
    fig.tight_layout()
    return _save(fig, path)
