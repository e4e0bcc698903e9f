# GRANULAR_WET: analysis tools for DEM of wet granular materials (GPL-2.0).
"""Command-line tools: python3 -m granular_wet <command> ...  (see doc/granular_wet_python.rst).

  reduce      time averages with error bars of thermo columns of a log
  flowplot    mu*(I) and Phi(I) from a flow-curve CSV
  timeseries  stresses and Phi against strain from a log (paper fig. 5)
  profile     v_x(y) from a fix ave/chunk file (paper fig. 4)
  errorcost   error bar of a column against CPU/wall time
  rheometer   annular cell reading (T, Fn, omega, H) to (I, P*, mu*)
  portable    rewrite logs and records so that they name no absolute path of the machine
  sweep       resumable (I, P*) sweep (same as python3 -m granular_wet.sweep)
"""
import argparse
import contextlib
import json
import os
import sys

import numpy as np

from .logs import InputError

#: Exit status of a command that failed on its input (argparse uses 2 for usage errors too).
EXIT_INPUT = 2
#: Exit status of an unexpected failure (a bug).
EXIT_BUG = 3


class _Parser(argparse.ArgumentParser):
    """argparse with a one-line error (usage on --help only)."""

    def error(self, message):
        sys.stderr.write("%s: error: %s (see %s --help)\n" % (self.prog, message, self.prog))
        sys.exit(EXIT_INPUT)


def _pairs(items):
    out = {}
    for it in items:
        name, sep, col = it.partition("=")
        if not name or (sep and not col):
            raise argparse.ArgumentTypeError("bad column %r: give name=column or column" % it)
        out[name] = col if sep else name
    return out


def _pairs1(item):
    return _pairs([item])


def _discard(s):
    if s == "auto":
        return s
    try:
        return float(s) if "." in s or "e" in s.lower() else int(s)
    except ValueError:
        raise argparse.ArgumentTypeError("%r: give auto, a fraction (0.2) or a sample index (100)" % s) from None


def _positive(s):
    try:
        v = float(s)
    except ValueError:
        raise argparse.ArgumentTypeError("%r is not a number" % s) from None
    if not v > 0:
        raise argparse.ArgumentTypeError("%s: must be > 0" % s)
    return v


def _number(s):
    try:
        return float(s)
    except ValueError:
        raise argparse.ArgumentTypeError("%r is not a number" % s) from None


def _at_least(k):
    def conv(s):
        try:
            v = int(s)
        except ValueError:
            raise argparse.ArgumentTypeError("%r is not an integer" % s) from None
        if v < k:
            raise argparse.ArgumentTypeError("%d: must be at least %d" % (v, k))
        return v
    return conv


@contextlib.contextmanager
def _about(path):
    """Prefix the InputErrors raised inside with the file they are about."""
    try:
        yield
    except InputError as e:
        msg = str(e)
        if msg.startswith(str(path)):
            raise
        raise InputError("%s: %s" % (path, msg)) from None


def _table(args):
    from . import flowcurve, logs
    with _about(args.log):
        return flowcurve.select_runs(logs.read_log(args.log), args.run)


def _needs_longer(n, need):
    return "run at least %.3g times longer for a plateau (>= %d steady samples, has %d)" % (need / n, need, n)


def cmd_reduce(a):
    from . import flowcurve
    table, partial = _table(a)
    cols = a.columns
    with _about(a.log):
        res = flowcurve.reduce_columns(table, cols, a.discard)
    res["partial"] = partial
    if res["n_nonfinite"]:
        sys.stderr.write("note: %d thermo rows with nan/inf in %s left out\n"
                         % (res["n_nonfinite"], ", ".join(cols.values())))
    if partial:
        sys.stderr.write("note: the last run of %s has no Loop time line (killed or crashed): "
                         "its rows up to the last complete line are used\n" % a.log)
    if a.json:
        print(json.dumps(res, indent=2, default=float))
        return 0
    n = res["n_samples"]
    print("samples used: %d (first %d discarded)%s" % (n, res["start"], ", LAST RUN PARTIAL" if partial else ""))
    for k in cols:
        tau = res[k + "_tau"]
        tau_txt = "tau_int %.3g%s" % (tau, " (series too short to estimate it)" if res[k + "_tau_short"] else "")
        neff = res[k + "_neff"]
        neff_txt = ("n_eff <= %d" % n) if res[k + "_tau_short"] else "n_eff %.1f" % neff
        if res[k + "_plateau"]:
            verdict = "plateau"
        else:
            verdict = "no plateau (error corrected for the correlation its blocks miss): " + _needs_longer(
                n, res[k + "_samples_needed"])
        print("%-10s %.8g +- %.3g  %s  %s  %s" % (k, res[k], res[k + "_err"], tau_txt, neff_txt, verdict))
    return 0


def cmd_flowplot(a):
    from . import flowcurve, plots
    with _about(a.table):
        rows = flowcurve.read_table(a.table)
        print(plots.plot_flow_curves(rows, a.out, paper=not a.no_paper))
    return 0


def cmd_timeseries(a):
    from . import logs, plots
    table, _ = _table(a)
    cols = a.columns
    with _about(a.log):
        logs.require_columns(table, [a.strain] + list(cols.values()), "thermo columns")
        strain = np.asarray(table[a.strain])
        if strain.size < 2:
            raise InputError("%d thermo rows in the selected run, a time series needs at least 2" % strain.size)
        print(plots.plot_time_series(strain, {k: table[c] for k, c in cols.items()}, a.out))
    return 0


def cmd_profile(a):
    from . import logs, plots
    y, v, e = logs.read_ave_chunk_profile(a.file, a.value, a.coord, a.skip)
    print(plots.plot_velocity_profile(y, v, a.out, err=e))
    return 0


def cmd_errorcost(a):
    from . import flowcurve, logs, plots
    table, _ = _table(a)
    with _about(a.log):
        logs.require_columns(table, [a.column, a.cost], "thermo columns")
        try:
            c, e, p = flowcurve.error_vs_cost(table[a.column], table[a.cost], n_points=a.points)
        except InputError as err:
            raise InputError("%s: %s" % (a.column, err)) from None
    print(plots.plot_error_vs_cost(c, e, a.out, plateau=p, xlabel=a.cost))
    return 0


def cmd_rheometer(a):
    from . import rheometer
    s12, s22, g = rheometer.forward(a.cell, a.T, a.Fn, a.omega, a.H, a.rate)
    I, P, mu = rheometer.reduced(s12, s22, g, a.a, a.rho, a.Gamma)
    print("sigma12 %.6g Pa  sigma22 %.6g Pa  gamma_dot %.6g 1/s" % (s12, s22, g))
    print("I %.6g  P* %.6g  mu* %.6g" % (I, P, mu))
    return 0


def cmd_portable(a):
    from . import sweep
    busy = sorted({d for top in a.paths for d in sweep.running_sweeps(top)})
    if busy:
        sys.stderr.write("portable: a sweep is running in %s; run it again when the sweep has stopped (its running "
                         "points' logs are open)\n" % ", ".join(busy))
        return 2
    changed = 0
    for top in a.paths:
        files = [top] if os.path.isfile(top) else [os.path.join(d, f) for d, _, fs in os.walk(top) for f in fs]
        for f in sorted(files):
            root = sweep.repository_root(f)
            if sweep.portable_file(f, root=root, old_roots=tuple(a.old_root), home=a.home):
                changed += 1
                print(f)
    print("%d files rewritten" % changed)
    return 0


def _tag_pair(item):
    a, sep, b = item.partition("=")
    if not sep or not a or not b:
        raise argparse.ArgumentTypeError("bad pair %r: give TAG=REFTAG" % item)
    return a, b


def cmd_compare(a):
    from . import compare
    for d in (a.dir, a.ref):
        if not os.path.isdir(d):
            raise InputError("%s is not a folder of points" % d)
    print(compare.table(compare.rows(a.dir, a.ref, a.pairs, a.quantities)))
    return 0


def _run(func, prog, cmd, input_errors=(InputError,)):
    """Run a command; a failure ends in one line on stderr and a nonzero status."""
    try:
        return func()
    except input_errors as e:
        sys.stderr.write("%s %s: error: %s\n" % (prog, cmd, e))
        return EXIT_INPUT
    except OSError as e:
        where = e.filename if e.filename is not None else ""
        sys.stderr.write("%s %s: error: %s%s%s: check the path\n"
                         % (prog, cmd, where, ": " if where else "", e.strerror or e))
        return EXIT_INPUT
    except Exception as e:  # a bug: one line, the traceback on request
        if os.environ.get("GRANULAR_WET_TRACEBACK"):
            raise
        sys.stderr.write("%s %s: internal error: %s: %s (a bug: please report it with the command; "
                         "GRANULAR_WET_TRACEBACK=1 shows the traceback)\n" % (prog, cmd, type(e).__name__, e))
        return EXIT_BUG


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if argv and argv[0] == "sweep":
        from . import sweep
        # the sweep reports a bad grid file as ValueError (json's errors are ValueErrors too)
        return _run(lambda: sweep.main(argv[1:]), "python3 -m granular_wet", "sweep", (ValueError,))
    ap = _Parser(prog="python3 -m granular_wet", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)

    def logargs(p):
        p.add_argument("log")
        p.add_argument("--run", default="last", help="last (default), all (concatenated) or an index")

    p = sub.add_parser("reduce", help="time averages of thermo columns")
    logargs(p)
    p.add_argument("--columns", nargs="+", required=True, type=_pairs1,
                   help="name=column, e.g. mu=v_mu phi=v_phi")
    p.add_argument("--discard", default="auto", type=_discard, help="auto, a fraction (0.2) or a sample index")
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
    p.add_argument("--columns", nargs="+", required=True, type=_pairs1,
                   help="label=column; labels phi* go below")
    p.add_argument("--out", default="timeseries.png")
    p.set_defaults(func=cmd_timeseries)
    p = sub.add_parser("profile", help="velocity profile from fix ave/chunk")
    p.add_argument("file")
    p.add_argument("--value", default="vx")
    p.add_argument("--coord", default="Coord1")
    p.add_argument("--skip", type=_number, default=0.0, help="fraction of blocks to skip (transient)")
    p.add_argument("--out", default="profile.png")
    p.set_defaults(func=cmd_profile)
    p = sub.add_parser("errorcost", help="error bar against CPU time")
    logargs(p)
    p.add_argument("--column", required=True)
    p.add_argument("--cost", default="CPU", help="thermo column of the cumulative cost (CPU, Elapsed...)")
    p.add_argument("--points", type=_at_least(2), default=12)
    p.add_argument("--out", default="errorcost.png")
    p.set_defaults(func=cmd_errorcost)
    p = sub.add_parser("rheometer", help="annular cell reading to reduced numbers (SI units)")
    p.add_argument("--cell", default="A1", choices=["A1", "A2"])
    p.add_argument("--T", type=_number, required=True, help="torque, N m")
    p.add_argument("--omega", type=_number, required=True, help="rotation rate, rad/s")
    for k in ("Fn", "H", "a", "rho", "Gamma"):
        p.add_argument("--" + k, type=_positive, required=True)
    p.add_argument("--rate", default="paper", choices=["paper", "torque", "area"])
    p.set_defaults(func=cmd_rheometer)
    p = sub.add_parser("compare", help="the points of one folder against those of another",
                       description="Each estimate of both points with its error bar, the difference and the "
                       "difference over the two error bars combined. A paused point is read from its "
                       "stats.txt (mu* and Phi; its steady strain printed negative).")
    p.add_argument("dir", help="folder of points (the sweep's --out)")
    p.add_argument("ref", help="folder of the points compared against")
    p.add_argument("--pairs", nargs="+", type=_tag_pair, default=None,
                   help="TAG=REFTAG, REFTAG looked up in DIR then REF (default: the same tags)")
    p.add_argument("--quantities", nargs="+", default=["mu", "phi", "Z", "nb", "open"],
                   choices=["mu", "phi", "Z", "nb", "open"])
    p.set_defaults(func=cmd_compare)
    p = sub.add_parser("portable", help="logs and records without absolute paths of the machine",
                       description="Rewrite text files in place: a path inside the file's repository (or "
                       "inside an --old-root, where that repository was on the machine that wrote the "
                       "file) relative to the file's folder, a path in the home folder as ~/...; numbers "
                       "and everything else unchanged. The sweep writes its records so already.")
    p.add_argument("paths", nargs="+", help="files or folders (walked)")
    p.add_argument("--old-root", action="append", default=[],
                   help="an absolute path where the repository was when the files were written")
    p.add_argument("--home", default=None, help="the home folder of the machine that wrote them (default: ~)")
    p.set_defaults(func=cmd_portable)
    try:
        a = ap.parse_args(argv)
    except SystemExit as e:  # --help, or a usage error already printed in one line
        return e.code
    if hasattr(a, "columns"):
        a.columns = {k: v for d in a.columns for k, v in d.items()}
    return _run(lambda: a.func(a), ap.prog, a.cmd)


if __name__ == "__main__":
    sys.exit(main())
