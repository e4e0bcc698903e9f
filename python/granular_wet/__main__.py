# GRANULAR_WET: analysis tools for DEM of wet granular materials (GPL-2.0).
"""Command-line tools: python3 -m granular_wet <command> ...  (see doc/python.rst).

  reduce      time averages with error bars of thermo columns of a log
  flowplot    mu*(I) and Phi(I) from a flow-curve CSV
  timeseries  stresses and Phi against strain from a log (paper fig. 5)
  profile     v_x(y) from a fix ave/chunk file (paper fig. 4)
  errorcost   error bar of a column against CPU/wall time
  rheometer   annular cell reading (T, Fn, omega, H) to (I, P*, mu*)
  sweep       resumable (I, P*) sweep (same as python3 -m granular_wet.sweep)
"""
import argparse
import json
import sys

import numpy as np


def _pairs(items):
    out = {}
    for it in items:
        name, sep, col = it.partition("=")
        out[name] = col if sep else name
    return out


def _discard(s):
    if s == "auto":
        return s
    return float(s) if "." in s else int(s)


def _table(args):
    from . import flowcurve, logs
    return flowcurve.select_runs(logs.read_log(args.log), args.run)


def cmd_reduce(a):
    from . import flowcurve
    table, partial = _table(a)
    res = flowcurve.reduce_columns(table, _pairs(a.columns), _discard(a.discard))
    res["partial"] = partial
    if a.json:
        print(json.dumps(res, indent=2, default=float))
        return 0
    print("samples used: %d (first %d discarded)%s" % (res["n_samples"], res["start"],
                                                    ", LAST RUN PARTIAL" if partial else ""))
    for k in _pairs(a.columns):
        print("%-10s %.8g +- %.3g  tau_int %.3g  n_eff %.1f  %s" % (
            k, res[k], res[k + "_err"], res[k + "_tau"], res[k + "_neff"],
            "plateau" if res[k + "_plateau"] else "NO PLATEAU (too short or not stationary)"))
    return 0


def cmd_flowplot(a):
    from . import flowcurve, plots
    print(plots.plot_flow_curves(flowcurve.read_table(a.table), a.out, paper=not a.no_paper))
    return 0


def cmd_timeseries(a):
    from . import plots
    table, _ = _table(a)
    cols = _pairs(a.columns)
    strain = np.asarray(table[a.strain])
    print(plots.plot_time_series(strain, {k: table[c] for k, c in cols.items()}, a.out))
    return 0


def cmd_profile(a):
    from . import logs, plots
    y, v, e = logs.read_ave_chunk_profile(a.file, a.value, a.coord, a.skip)
    print(plots.plot_velocity_profile(y, v, a.out, err=e))
    return 0


def cmd_errorcost(a):
    from . import flowcurve, plots
    table, _ = _table(a)
    c, e, p = flowcurve.error_vs_cost(table[a.column], table[a.cost], n_points=a.points)
    print(plots.plot_error_vs_cost(c, e, a.out, plateau=p, xlabel=a.cost))
    return 0


def cmd_rheometer(a):
    from . import rheometer
    s12, s22, g = rheometer.forward(a.cell, a.T, a.Fn, a.omega, a.H, a.rate)
    I, P, mu = rheometer.reduced(s12, s22, g, a.a, a.rho, a.Gamma)
    print("sigma12 %.6g Pa  sigma22 %.6g Pa  gamma_dot %.6g 1/s" % (s12, s22, g))
    print("I %.6g  P* %.6g  mu* %.6g" % (I, P, mu))
    return 0


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if argv and argv[0] == "sweep":
        from . import sweep
        return sweep.main(argv[1:])
    ap = argparse.ArgumentParser(prog="python3 -m granular_wet", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)

    def logargs(p):
        p.add_argument("log")
        p.add_argument("--run", default="last", help="last (default), all (concatenated) or an index")

    p = sub.add_parser("reduce", help="time averages of thermo columns")
    logargs(p)
    p.add_argument("--columns", nargs="+", required=True, help="name=column, e.g. mu=v_mu phi=v_phi")
    p.add_argument("--discard", default="auto", help="auto, a fraction (0.2) or a sample index")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=cmd_reduce)
    p = sub.add_parser("flowplot", help="flow curves from a CSV table")
    p.add_argument("table")
    p.add_argument("--out", default="flowcurve.png")
    p.add_argument("--no-paper", action="store_true", help="leave out the paper's points")
    p.set_defaults(func=cmd_flowplot)
    p = sub.add_parser("timeseries", help="stresses and Phi against strain")
    logargs(p)
    p.add_argument("--strain", required=True, help="thermo column of the strain")
    p.add_argument("--columns", nargs="+", required=True, help="label=column; labels phi* go below")
    p.add_argument("--out", default="timeseries.png")
    p.set_defaults(func=cmd_timeseries)
    p = sub.add_parser("profile", help="velocity profile from fix ave/chunk")
    p.add_argument("file")
    p.add_argument("--value", default="vx")
    p.add_argument("--coord", default="Coord1")
    p.add_argument("--skip", type=float, default=0.0, help="fraction of blocks to skip (transient)")
    p.add_argument("--out", default="profile.png")
    p.set_defaults(func=cmd_profile)
    p = sub.add_parser("errorcost", help="error bar against CPU time")
    logargs(p)
    p.add_argument("--column", required=True)
    p.add_argument("--cost", default="CPU", help="thermo column of the cumulative cost (CPU, Elapsed...)")
    p.add_argument("--points", type=int, default=12)
    p.add_argument("--out", default="errorcost.png")
    p.set_defaults(func=cmd_errorcost)
    p = sub.add_parser("rheometer", help="annular cell reading to reduced numbers (SI units)")
    p.add_argument("--cell", default="A1", choices=["A1", "A2"])
    for k in ("T", "Fn", "omega", "H", "a", "rho", "Gamma"):
        p.add_argument("--" + k, type=float, required=True)
    p.add_argument("--rate", default="paper", choices=["paper", "torque", "area"])
    p.set_defaults(func=cmd_rheometer)
    a = ap.parse_args(argv)
    return a.func(a)


if __name__ == "__main__":
    sys.exit(main())
