# GRANULAR_WET: analysis tools for DEM of wet granular materials (GPL-2.0).
"""Resumable sweep over (I, P*) points: one LAMMPS run per point, reduced to mu*, Phi with error bars.

    python3 -m granular_wet.sweep --grid grid.json --input template.in --np 2 --out DIR \
        [--lmp lmp] [--mpirun mpirun]

Each point runs in DIR/<tag>/ as  mpirun -np N lmp -in template.in -log log.lammps
-var I <I> -var Pstar <P*> -var tag <tag> [-var name value for the grid's "vars"]  (--np 0: no mpirun).
A point counts as done only when DIR/<tag>/result.json exists; it is written atomically after the
run ended with status 0 and its log was reduced. A killed sweep, rerun with the same arguments,
skips the done points and runs the others: every point is computed once. Failed points are
recorded (DIR/<tag>/failed.json, DIR/failures.json), never given a result, retried on the next
invocation; the exit status is then nonzero. At the end DIR/flowcurve.csv and DIR/flowcurve.png.
See doc/python.rst for the grid file.
"""
import argparse
import fcntl
import itertools
import json
import os
import re
import shlex
import signal
import subprocess
import sys
import time

from . import flowcurve, logs

RESULT = "result.json"
FAILED = "failed.json"


class Interrupted(Exception):
    def __init__(self, signum):
        super().__init__("signal %d" % signum)
        self.signum = signum


def _num_str(v):
    # Shortest text that reads back as the same number (LAMMPS parses it with strtod).
    return repr(float(v)) if isinstance(v, float) else str(v)


def make_tag(point):
    if "tag" in point:
        tag = str(point["tag"])
    else:
        # %.12g: the same number always gives the same tag (2 and 2.0 -> "2"), so a resumed sweep
        # recognises its points whatever the spelling in the grid file
        tag = "I%.12g_P%.12g" % (float(point["I"]), float(point["Pstar"]))
    return re.sub(r"[^A-Za-z0-9._+-]", "_", tag)


def load_grid(path):
    """Read a grid file; returns (points, options). Points: list of dicts with I, Pstar, tag and
    optional per-point LAMMPS variables."""
    with open(path) as f:
        g = json.load(f)
    if "points" in g:
        points = [dict(p) for p in g["points"]]
    elif "I" in g and "Pstar" in g:
        points = [{"I": i, "Pstar": p} for p, i in itertools.product(g["Pstar"], g["I"])]
    else:
        raise ValueError("%s: needs 'points' or both 'I' and 'Pstar' lists" % path)
    for p in points:
        if "I" not in p or "Pstar" not in p:
            raise ValueError("%s: point without I or Pstar: %r" % (path, p))
        p["tag"] = make_tag(p)
    tags = [p["tag"] for p in points]
    if len(set(tags)) != len(tags):
        raise ValueError("%s: duplicate point tags %s" % (path, sorted({t for t in tags if tags.count(t) > 1})))
    columns = g.get("columns", {"mu": "v_mu", "phi": "v_phi"})
    if not isinstance(columns, dict) or not columns:
        raise ValueError("%s: 'columns' must map names to thermo columns" % path)
    opts = {
        "columns": columns,
        "vars": g.get("vars", {}),
        "run": g.get("run", "last"),
        "discard": g.get("discard", "auto"),
    }
    return points, opts


def build_command(point, opts, input_path, lmp, mpirun, np_):
    cmd = []
    if np_ > 0:
        cmd += shlex.split(mpirun) + ["-np", str(np_)]
    cmd += shlex.split(lmp) + ["-in", input_path, "-log", "log.lammps"]
    lvars = {"I": point["I"], "Pstar": point["Pstar"], "tag": point["tag"]}
    lvars.update(opts["vars"])
    lvars.update({k: v for k, v in point.items() if k not in ("I", "Pstar", "tag")})
    for k, v in lvars.items():
        cmd += ["-var", k] + ([_num_str(x) for x in v] if isinstance(v, list) else [_num_str(v)])
    return cmd


def _hms(s):
    s = int(s)
    return "%d:%02d:%02d" % (s // 3600, s // 60 % 60, s % 60)


def _last_step(log_path):
    """Step of the last complete thermo row of a running log (for the progress line)."""
    try:
        with open(log_path, "rb") as f:
            f.seek(0, os.SEEK_END)
            size = f.tell()
            f.seek(max(0, size - 4096))
            tail = f.read().decode(errors="replace").split("\n")[:-1]
    except OSError:
        return None
    for line in reversed(tail):
        t = line.split()
        if t and t[0].isdigit():
            return int(t[0])
    return None


class Sweep:
    def __init__(self, points, opts, input_path, out, lmp="lmp", mpirun="mpirun", np_=1,
                 progress_interval=30.0, stream=sys.stdout):
        self.points = points
        self.opts = opts
        self.input = os.path.abspath(input_path)
        self.out = os.path.abspath(out)
        self.lmp = lmp
        self.mpirun = mpirun
        self.np = np_
        self.progress_interval = progress_interval
        self.stream = stream
        self.proc = None
        self.t_start = time.time()
        self.done = 0
        self.failed = {}

    def say(self, msg):
        self.stream.write("[sweep %s] %s\n" % (_hms(time.time() - self.t_start), msg))
        self.stream.flush()

    def point_dir(self, p):
        return os.path.join(self.out, p["tag"])

    def is_done(self, p):
        try:
            with open(os.path.join(self.point_dir(p), RESULT)) as f:
                r = json.load(f)
        except (OSError, ValueError):
            return False
        return r.get("tag") == p["tag"]

    def status(self):
        return "%d/%d done, %d failed" % (self.done, len(self.points), len(self.failed))

    def env(self):
        env = dict(os.environ)
        if self.np > 0 and hasattr(os, "geteuid") and os.geteuid() == 0:
            # Open MPI refuses to start as root without these (containers, CI).
            env.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
            env.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
        return env

    def run_point(self, p):
        d = self.point_dir(p)
        os.makedirs(d, exist_ok=True)
        log_path = os.path.join(d, "log.lammps")
        for stale in (log_path, os.path.join(d, FAILED)):
            if os.path.exists(stale):
                os.unlink(stale)  # left by a killed or failed attempt: never reduce it
        cmd = build_command(p, self.opts, self.input, self.lmp, self.mpirun, self.np)
        t0 = time.time()
        with open(os.path.join(d, "stdout.txt"), "w") as out:
            out.write("# " + " ".join(shlex.quote(c) for c in cmd) + "\n")
            out.flush()
            self.proc = subprocess.Popen(cmd, cwd=d, stdout=out, stderr=subprocess.STDOUT, env=self.env())
            last = time.time()
            while True:
                try:
                    rc = self.proc.wait(timeout=0.2)
                    break
                except subprocess.TimeoutExpired:
                    pass
                if time.time() - last >= self.progress_interval:
                    last = time.time()
                    self.say("%s | running %s for %s, step %s" % (
                        self.status(), p["tag"], _hms(last - t0), _last_step(log_path)))
            self.proc = None
        elapsed = time.time() - t0
        record = {"tag": p["tag"], "I": p["I"], "Pstar": p["Pstar"], "command": cmd,
                  "elapsed": elapsed, "returncode": rc}
        if rc != 0:
            return self.fail(p, record, "exit status %d (see %s)" % (rc, os.path.join(d, "stdout.txt")))
        try:
            runs = logs.read_log(log_path)
            if not runs:
                raise ValueError("no thermo output in log.lammps")
            if runs[-1].partial:
                raise ValueError("last run of log.lammps has no 'Loop time' line (incomplete)")
            table, _ = flowcurve.select_runs(runs, self.opts["run"])
            red = flowcurve.reduce_columns(table, self.opts["columns"], self.opts["discard"])
        except (OSError, ValueError, KeyError, IndexError) as e:
            return self.fail(p, record, "reduction failed: %s" % e)
        record["result"] = red
        record["finished"] = time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime())
        flowcurve.atomic_write_json(os.path.join(d, RESULT), record)
        self.done += 1
        self.failed.pop(p["tag"], None)
        self.say("%s | finished %s in %s: %s" % (self.status(), p["tag"], _hms(elapsed), ", ".join(
            "%s = %.5g +- %.2g" % (k, red[k], red[k + "_err"]) for k in self.opts["columns"])))
        return True

    def fail(self, p, record, reason):
        record["error"] = reason
        flowcurve.atomic_write_json(os.path.join(self.point_dir(p), FAILED), record)
        self.failed[p["tag"]] = reason
        self.say("%s | FAILED %s: %s" % (self.status(), p["tag"], reason))
        return False

    def terminate_child(self):
        proc = self.proc
        if proc is None or proc.poll() is not None:
            return
        proc.terminate()  # mpirun forwards SIGTERM to its ranks
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()

    def run(self):
        todo = [p for p in self.points if not self.is_done(p)]
        self.done = len(self.points) - len(todo)
        self.say("%d points, %d already done, %d to run (out: %s)" % (
            len(self.points), self.done, len(todo), self.out))
        for p in todo:
            self.say("%s | starting %s (I = %s, P* = %s)" % (self.status(), p["tag"], p["I"], p["Pstar"]))
            self.run_point(p)
        rows = self.collect()
        flowcurve.write_table(os.path.join(self.out, "flowcurve.csv"), rows)
        flowcurve.atomic_write_json(os.path.join(self.out, "failures.json"), self.failed)
        if rows:
            try:
                from . import plots
                plots.plot_flow_curves(rows, os.path.join(self.out, "flowcurve.png"))
            except ImportError as e:  # no matplotlib: the table is what matters
                self.say("no plot: %s" % e)
        self.say("%s | table %s" % (self.status(), os.path.join(self.out, "flowcurve.csv")))
        return 0 if not self.failed and self.done == len(self.points) else 1

    def collect(self):
        rows = []
        for p in self.points:
            try:
                with open(os.path.join(self.point_dir(p), RESULT)) as f:
                    r = json.load(f)
            except (OSError, ValueError):
                continue
            row = {"I": p["I"], "Pstar": p["Pstar"]}
            red = r["result"]
            # Measured I and P* (stress-controlled runs) replace the targets when reduced.
            for key in ("I", "Pstar"):
                if key in red:
                    row[key + "_target"] = p[key]
            row.update(red)
            row["tag"] = p["tag"]
            row["elapsed"] = r.get("elapsed")
            rows.append(row)
        return rows


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python3 -m granular_wet.sweep", description=__doc__.split("\n")[0])
    ap.add_argument("--grid", required=True, help="grid JSON file")
    ap.add_argument("--input", required=True, help="LAMMPS input template (uses ${I}, ${Pstar}, ${tag})")
    ap.add_argument("--out", required=True, help="output folder (one subfolder per point)")
    ap.add_argument("--np", type=int, default=1, help="MPI ranks per point; 0 runs lmp without mpirun")
    ap.add_argument("--lmp", default="lmp", help="LAMMPS executable (may include arguments)")
    ap.add_argument("--mpirun", default="mpirun", help="MPI launcher (may include arguments)")
    ap.add_argument("--progress-interval", type=float, default=30.0, help="seconds between progress lines")
    ap.add_argument("--dry-run", action="store_true", help="print the commands of the points to run")
    a = ap.parse_args(argv)

    points, opts = load_grid(a.grid)
    os.makedirs(a.out, exist_ok=True)
    sw = Sweep(points, opts, a.input, a.out, a.lmp, a.mpirun, a.np, a.progress_interval)
    if a.dry_run:
        for p in points:
            if not sw.is_done(p):
                print(" ".join(shlex.quote(c) for c in build_command(p, opts, sw.input, a.lmp, a.mpirun, a.np)))
        return 0
    lock = open(os.path.join(a.out, ".sweep.lock"), "w")
    try:
        fcntl.flock(lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError:
        sys.stderr.write("another sweep is running in %s\n" % a.out)
        return 2

    def on_signal(signum, frame):
        raise Interrupted(signum)

    for s in (signal.SIGTERM, signal.SIGINT, signal.SIGHUP):
        signal.signal(s, on_signal)
    try:
        return sw.run()
    except Interrupted as e:
        sw.terminate_child()
        sw.say("%s | interrupted by signal %d; rerun the same command to resume" % (sw.status(), e.signum))
        return 128 + e.signum


if __name__ == "__main__":
    sys.exit(main())
