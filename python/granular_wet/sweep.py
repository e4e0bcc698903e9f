# GRANULAR_WET: analysis tools for DEM of wet granular materials (GPL-2.0).
"""Resumable sweep over (I, P*) points: one LAMMPS job per point, reduced to mu*, Phi with error bars.

    python3 -m granular_wet.sweep --grid grid.json --input template.in --np 2 --out DIR \
        [--lmp lmp] [--mpirun mpirun] [--jobs K] [--budget 2:30:00] [--plugin file.so] [--nice 19]
        [--only 'I0.01_*,I0.001_P1']

Each point runs in DIR/<tag>/ as  mpirun -np N lmp -in template.in -log log.lammps
-var I <I> -var Pstar <P*> -var tag <tag> [-var name value for the grid's "vars"]  (--np 0: no mpirun).
A point counts as done only when DIR/<tag>/result.json exists; it is written atomically after the
job ended with status 0 and its output was reduced. Failed points are recorded (DIR/<tag>/failed.json,
DIR/failures.json), never given a result, retried on the next invocation; the exit status is then
nonzero. --jobs runs that many points at once; --only runs the points whose tags match one of its
comma-separated shell patterns (in the grid's order), the others wait for a later invocation. At the
end DIR/flowcurve.csv and DIR/flowcurve.png, over every finished point of the grid.

Two kinds of grid (doc/granular_wet_python.rst):
- "mode": "log" (default): a point is one uninterrupted LAMMPS run, reduced from its log; a killed
  point starts again from nothing on the next invocation.
- "mode": "checkpoint": the input script checkpoints itself (restart file and statistics state) and
  continues from its last checkpoint when started again in the same folder (examples/flow_curves/
  in.flow_point). The runner passes -var walltime <s>, the time left of --budget, so that LAMMPS stops
  with a checkpoint before the budget ends; it keeps one log per invocation (log.<k>.lammps) and the
  CPU time of each in segments.json. A job that exits with status 0 has finished the point when it
  wrote the grid's "done_file" (default done.txt); the result is then read from the fix flow/stats
  estimates file ("stats_file", default stats.txt), otherwise the point is paused and resumes on the
  next invocation, on this machine or any other that has the folder.
"""
import argparse
import datetime
import fcntl
import fnmatch
import hashlib
import itertools
import json
import os
import re
import shlex
import shutil
import signal
import socket
import subprocess
import sys
import time

import numpy as np

from . import flowcurve, logs, stats

RESULT = "result.json"
FAILED = "failed.json"
SEGMENTS = "segments.json"


class Interrupted(Exception):
    def __init__(self, signum):
        super().__init__("signal %d" % signum)
        self.signum = signum


def _num_str(v):
    # Shortest text that reads back as the same number (LAMMPS parses it with strtod).
    return repr(float(v)) if isinstance(v, float) else str(v)


def _tag_num(v):
    # %.12g: the same number always gives the same tag (2 and 2.0 -> "2"); words (dry) stay words
    try:
        return "%.12g" % float(v)
    except (TypeError, ValueError):
        return str(v)


def make_tag(point):
    if "tag" in point:
        tag = str(point["tag"])
    else:
        tag = "I%s_P%s" % (_tag_num(point["I"]), _tag_num(point["Pstar"]))
    return re.sub(r"[^A-Za-z0-9._+-]", "_", tag)


def parse_duration(text):
    """Seconds from '5400', '90m', '1.5h' or 'H:MM:SS'."""
    t = str(text).strip()
    try:
        if ":" in t:
            s = 0.0
            for part in t.split(":"):
                s = 60.0 * s + float(part)
            return s
        if t[-1:] in "smh" and t[:-1]:
            return float(t[:-1]) * {"s": 1, "m": 60, "h": 3600}[t[-1]]
        return float(t)
    except ValueError:
        raise ValueError("budget %r: give seconds, 90m, 1.5h or H:MM:SS" % text) from None


def load_grid(path):
    """Read a grid file; returns (points, options). Points: list of dicts with I, Pstar, tag and
    optional per-point LAMMPS variables."""
    with open(path) as f:
        try:
            g = json.load(f)
        except ValueError as e:
            raise ValueError("%s: not a JSON grid file: %s" % (path, e)) from None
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
    mode = g.get("mode", "log")
    if mode not in ("log", "checkpoint"):
        raise ValueError("%s: mode must be 'log' or 'checkpoint', not %r" % (path, mode))
    opts = {
        "columns": columns,
        "vars": g.get("vars", {}),
        "run": g.get("run", "last"),
        "discard": g.get("discard", "auto"),
        "mode": mode,
        "done_file": g.get("done_file", "done.txt"),
        "stats_file": g.get("stats_file", "stats.txt"),
    }
    return points, opts


def build_command(point, opts, input_path, lmp, mpirun, np_, log="log.lammps", extra=None):
    cmd = []
    if np_ > 0:
        cmd += shlex.split(mpirun) + ["-np", str(np_)]
    cmd += shlex.split(lmp) + ["-in", input_path, "-log", log]
    lvars = {"I": point["I"], "Pstar": point["Pstar"], "tag": point["tag"]}
    lvars.update(opts["vars"])
    lvars.update({k: v for k, v in point.items() if k not in ("I", "Pstar", "tag")})
    lvars.update(extra or {})
    for k, v in lvars.items():
        cmd += ["-var", k] + ([_num_str(x) for x in v] if isinstance(v, list) else [_num_str(v)])
    return cmd


def _hms(s):
    s = int(max(s, 0))
    return "%d:%02d:%02d" % (s // 3600, s // 60 % 60, s % 60)


def _now():
    return datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ")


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
        if t and t[0].isdigit() and all(_is_number(x) for x in t):  # not "1000 settings made ..."
            return int(t[0])
    return None


def _is_number(x):
    try:
        float(x)
        return True
    except ValueError:
        return False


def _proc_cpu(pid):
    """CPU seconds (user + system) of a live process and its reaped children, from /proc."""
    try:
        with open("/proc/%d/stat" % pid) as f:
            fields = f.read().rsplit(")", 1)[1].split()
        ticks = os.sysconf("SC_CLK_TCK")
        return sum(float(fields[i]) for i in (11, 12, 13, 14)) / ticks
    except (OSError, ValueError, IndexError):
        return None


def read_done_file(path):
    """key value... lines of a point's done file (written by the input script at its end)."""
    out = {}
    with open(path) as f:
        for line in f:
            t = line.split()
            if not t:
                continue
            vals = []
            for x in t[1:]:
                try:
                    vals.append(float(x))
                except ValueError:
                    vals.append(x)
            out[t[0]] = vals[0] if len(vals) == 1 else vals
    return out


def done_columns(entries):
    """A done file's entries as result columns: "name mean error" ([mean, error]) as name and
    name_err; its tag line (the script's own P* and I, which the grid's point has) left out."""
    out = {}
    for k, v in entries.items():
        if k == "tag":
            continue
        if isinstance(v, list) and len(v) == 2 and all(isinstance(x, float) for x in v):
            out[k], out[k + "_err"] = v
        else:
            out[k] = v
    return out


def reduce_checkpoint_point(d, point, opts):
    """Result of a finished checkpointed point: fix flow/stats estimates, named as the grid's
    columns ({name: value key}), the done file's entries, and the measured I and P*."""
    st = logs.read_flow_stats(os.path.join(d, opts["stats_file"]))
    done = read_done_file(os.path.join(d, opts["done_file"]))
    names = {v: k for k, v in opts["columns"].items()}
    red = {"strain": st.header.get("strain"), "n_samples": st.header.get("steady"),
           "steady_from_step": st.header.get("steady_from_step"), "wall_lammps": st.header.get("wall")}
    # the raw series the fix wrote at the end of its run, when it holds the same steady samples: the
    # error bars by the rule of this version (granular_wet.stats, the rule of fix flow/stats), so
    # that results recorded by an older fix are reported by the current rule
    series = None
    try:
        ser = logs.read_flow_series(os.path.join(d, opts.get("series_file", "series.txt")))
        if int(ser["steady"].sum()) == int(st.header.get("steady", -1)):
            series = ser
    except (OSError, logs.InputError):
        pass
    for key, e in st.estimates.items():
        k = names.get(key, key)
        red[k] = e["mean"]
        red[k + "_err"] = e["error"]
        red[k + "_tau"] = e["tau_int"]
        red[k + "_plateau"] = e["plateau"]
        # the error is a lower bound (keyword slow of the fix: a run shorter than 3 slow times)
        red[k + "_lower"] = bool(e.get("slow_short", False))
        if series is not None and key in series:
            y = series[key][series["steady"]]
            if y.size >= 2 and np.ptp(y) > 0:
                b = stats.block_transform(y)
                red[k + "_err"], red[k + "_plateau"] = b.error, b.plateau
    for k, v in done_columns(done).items():
        red.setdefault(k, v)  # the estimates file has the full digits of what the done file repeats
    if "met_tolerance" in red:
        red["met_tolerance"] = bool(red["met_tolerance"])
    sig = red.get(names.get("v_sig", "sig"))
    if isinstance(sig, float) and sig > 0:
        # the control holds the target sigma22 = 1 in these units; I and P* from the measured mean
        red["I"] = float(point["I"]) / sig ** 0.5
        try:
            red["Pstar"] = float(point["Pstar"]) * sig
        except (TypeError, ValueError):
            pass
    return red


class Job:
    def __init__(self, point, proc, log_path, t0, segment):
        self.point = point
        self.proc = proc
        self.log_path = log_path
        self.t0 = t0
        self.segment = segment
        self.rc = None
        self.cpu = None


class Sweep:
    def __init__(self, points, opts, input_path, out, lmp="lmp", mpirun="mpirun", np_=1,
                 progress_interval=30.0, stream=sys.stdout, jobs=1, budget=None, nice=0, plugin=None,
                 only=None):
        self.points = points
        self.only = only
        self.opts = opts
        self.input = os.path.abspath(input_path)
        self.input_sha = None
        if opts.get("mode") == "checkpoint" and os.path.isfile(self.input):
            # LAMMPS reads its input as it goes (and again at every jump): a script edited while a
            # job runs would be read half old, half new. Jobs run a frozen copy.
            self.input, self.input_sha = frozen_copy(self.input, "inputs", "%%s-%s" % os.path.basename(self.input))
        self.out = os.path.abspath(out)
        self.root = repository_root(self.out)  # paths inside it are recorded relative to each point
        self.lmp = lmp
        self.mpirun = mpirun
        self.np = np_
        self.progress_interval = progress_interval
        self.stream = stream
        self.jobs_max = max(1, int(jobs))
        self.nice = nice
        self.plugin = plugin
        self.running = []
        self.t_start = time.time()
        self.deadline = None if budget is None else self.t_start + budget
        self.done = 0
        self.paused = set()
        self.failed = {}

    @property
    def checkpoint(self):
        return self.opts["mode"] == "checkpoint"

    def portable(self, text, cwd):
        """text as the records keep it: no absolute path of this machine (portable_paths)."""
        return portable_paths(text, cwd, self.root)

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
        s = "%d/%d done, %d failed" % (self.done, len(self.points), len(self.failed))
        if self.paused:
            s += ", %d paused" % len(self.paused)
        return s

    def time_left(self):
        return None if self.deadline is None else self.deadline - time.time()

    def env(self):
        # the run loads its frozen plugin copy; LAMMPS would also load every plugin in the folders of
        # LAMMPS_PLUGIN_PATH (build/env.sh names the build folder) before it, and the styles of the
        # first one loaded would run instead, whatever the build folder holds by then
        env = {k: v for k, v in os.environ.items() if k != "LAMMPS_PLUGIN_PATH"}
        if self.np > 0 and hasattr(os, "geteuid") and os.geteuid() == 0:
            # Open MPI refuses to start as root without these (containers, CI).
            env.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
            env.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
        return env

    # ---------------------------------------------------------------- segments (checkpoint mode)
    def segments(self, p):
        try:
            with open(os.path.join(self.point_dir(p), SEGMENTS)) as f:
                return json.load(f)
        except (OSError, ValueError):
            return []

    def save_segments(self, p, segs):
        flowcurve.atomic_write_json(os.path.join(self.point_dir(p), SEGMENTS), segs)

    def _close_stale_segments(self, p):
        # a runner killed with its jobs leaves its segment "running": it ended at the last update
        segs = self.segments(p)
        changed = False
        for s in segs:
            if s.get("outcome") == "running":
                s["outcome"] = "killed"
                changed = True
        if changed:
            self.save_segments(p, segs)
        return segs

    # ---------------------------------------------------------------- one job
    def start(self, p):
        d = self.point_dir(p)
        os.makedirs(d, exist_ok=True)
        stale = [os.path.join(d, FAILED)]
        extra, segment = {}, None
        if self.checkpoint:
            segs = self._close_stale_segments(p)
            k = len(segs) + 1
            log_name = "log.%d.lammps" % k
            if self.deadline is not None:
                extra["walltime"] = max(60, int(self.deadline - time.time()))
            if self.plugin:
                extra["plugin"] = self.plugin["path"]
        else:
            log_name = "log.lammps"
            stale.append(os.path.join(d, log_name))  # left by a killed or failed attempt: never reduce it
        for f in stale:
            if os.path.exists(f):
                os.unlink(f)
        cmd = build_command(p, self.opts, self.input, self.lmp, self.mpirun, self.np, log=log_name, extra=extra)
        out = open(os.path.join(d, "stdout.txt"), "a" if self.checkpoint else "w")
        out.write("# " + self.portable(" ".join(shlex.quote(c) for c in cmd), d) + "\n")
        out.flush()
        preexec = (lambda: os.nice(self.nice)) if self.nice else None
        proc = subprocess.Popen(cmd, cwd=d, stdout=out, stderr=subprocess.STDOUT, env=self.env(),
                                preexec_fn=preexec)
        out.close()
        t0 = time.time()
        if self.checkpoint:
            segment = {"segment": k, "started": _now(), "host": socket.gethostname(),
                       "command": [self.portable(c, d) for c in cmd],
                       "log": log_name, "wall_s": 0.0, "cpu_s": 0.0, "outcome": "running"}
            if self.input_sha:
                segment["input_sha256"] = self.input_sha
            if self.plugin:
                segment["plugin_sha256"] = self.plugin["sha256"]
                segment["source"] = self.plugin.get("source")
            self.save_segments(p, segs + [segment])
        self.running.append(Job(p, proc, os.path.join(d, log_name), t0, segment))
        self.say("%s | started %s (I = %s, P* = %s)%s" % (
            self.status(), p["tag"], p["I"], p["Pstar"],
            ", segment %d" % segment["segment"] if segment else ""))

    def reap(self):
        """Reap finished jobs (with their CPU time, from wait4); returns the finished ones."""
        finished = []
        for j in list(self.running):
            try:
                pid, status, ru = os.wait4(j.proc.pid, os.WNOHANG)
            except ChildProcessError:
                pid, status, ru = j.proc.pid, 0, None
            if pid == 0:
                continue
            j.rc = os.waitstatus_to_exitcode(status)
            j.proc.returncode = j.rc
            j.cpu = (ru.ru_utime + ru.ru_stime) if ru is not None else None
            self.running.remove(j)
            # the log echoes the command line and LAMMPS names the folders it loaded plugins from
            for f in (j.log_path, os.path.join(self.point_dir(j.point), "stdout.txt")):
                portable_file(f, root=self.root)
            finished.append(j)
        return finished

    def update_segment(self, j, outcome=None):
        if j.segment is None:
            return
        segs = self.segments(j.point)
        for s in segs:
            if s.get("segment") == j.segment["segment"]:
                s["wall_s"] = round(time.time() - j.t0, 3)
                cpu = j.cpu if j.cpu is not None else _proc_cpu(j.proc.pid)
                if cpu is not None:
                    s["cpu_s"] = round(cpu, 3)
                if outcome:
                    s["outcome"] = outcome
                    s["ended"] = _now()
                    s["returncode"] = j.rc
        self.save_segments(j.point, segs)

    def finish(self, j):
        p, d = j.point, self.point_dir(j.point)
        elapsed = time.time() - j.t0
        record = {"tag": p["tag"], "I": p["I"], "Pstar": p["Pstar"], "command": [self.portable(c, d) for c in j.proc.args],
                  "elapsed": elapsed, "returncode": j.rc}
        if j.rc != 0:
            self.update_segment(j, "failed")
            return self.fail(p, record, "exit status %d (see %s)" % (j.rc, os.path.join(d, "stdout.txt")))
        try:
            if self.checkpoint:
                if not os.path.exists(os.path.join(d, self.opts["done_file"])):
                    self.update_segment(j, "paused")
                    self.paused.add(p["tag"])
                    self.say("%s | paused %s after %s (checkpoint written; resumes on the next invocation)" % (
                        self.status(), p["tag"], _hms(elapsed)))
                    return False
                self.update_segment(j, "done")
                red = reduce_checkpoint_point(d, p, self.opts)
                segs = self.segments(p)
                red["cpu_s"] = sum(s.get("cpu_s", 0.0) for s in segs)
                red["wall_s"] = sum(s.get("wall_s", 0.0) for s in segs)
                red["segments"] = len(segs)
            else:
                runs = logs.read_log(j.log_path)
                if not runs:
                    raise ValueError("no thermo output in log.lammps")
                if runs[-1].partial:
                    raise ValueError("last run of log.lammps has no 'Loop time' line (incomplete)")
                table, _ = flowcurve.select_runs(runs, self.opts["run"])
                red = flowcurve.reduce_columns(table, self.opts["columns"], self.opts["discard"])
                if j.cpu is not None:
                    red["cpu_s"] = j.cpu
        except (OSError, ValueError, KeyError, IndexError) as e:
            return self.fail(p, record, "reduction failed: %s" % e)
        record["result"] = red
        record["finished"] = _now()
        flowcurve.atomic_write_json(os.path.join(d, RESULT), record)
        self.done += 1
        self.failed.pop(p["tag"], None)
        self.paused.discard(p["tag"])
        self.say("%s | finished %s in %s: %s" % (self.status(), p["tag"], _hms(elapsed), ", ".join(
            ("%s = %.5g (error >= %.2g)" if red.get(k + "_lower") else "%s = %.5g +- %.2g") % (k, red[k], red[k + "_err"])
            for k in self.opts["columns"]
            if isinstance(red.get(k), float) and isinstance(red.get(k + "_err"), float))))
        return True

    def fail(self, p, record, reason):
        record["error"] = reason
        flowcurve.atomic_write_json(os.path.join(self.point_dir(p), FAILED), record)
        self.failed[p["tag"]] = reason
        self.say("%s | FAILED %s: %s" % (self.status(), p["tag"], reason))
        return False

    def progress(self, j):
        """One line on a running job: its time, and in checkpoint mode the strain and error bars so far."""
        msg = "%s | running %s for %s" % (self.status(), j.point["tag"], _hms(time.time() - j.t0))
        st = None
        if self.checkpoint:
            try:
                st = logs.read_flow_stats(os.path.join(self.point_dir(j.point), self.opts["stats_file"]))
            except (OSError, ValueError, KeyError, IndexError):
                st = None
        if st is None:
            step = _last_step(j.log_path)
            msg += ", step %d" % step if step is not None else ", no thermo line yet (setting up)"
        else:
            msg += ", strain %.3f, %d steady samples" % (st.header.get("strain", 0.0), st.header.get("steady", 0))
            for name, key in list(self.opts["columns"].items())[:2]:
                e = st.estimate(key)
                if e is not None:
                    if e.get("slow_short"):
                        msg += ", %s %.4f (error >= %.4f: run < %g slow times)" % (
                            name, e["mean"], e["error"], stats.SLOW_RUNS)
                        continue
                    note = "" if e["plateau"] else " (lower bound: drift)" if e.get("capped") else " (no plateau)"
                    msg += ", %s %.4f +- %.4f%s" % (name, e["mean"], e["error"], note)
        left = self.time_left()
        if left is not None:
            msg += "; budget left %s" % _hms(left)
        self.say(msg)
        self.update_segment(j)

    def terminate_children(self):
        jobs = list(self.running)
        for j in jobs:
            j.proc.terminate()  # mpirun forwards SIGTERM to its ranks
        t0 = time.time()
        while self.running and time.time() - t0 < 10:
            self.reap()
            time.sleep(0.1)
        for j in self.running:
            j.proc.kill()
        while self.running:
            self.reap()
            time.sleep(0.05)
        for j in jobs:
            self.update_segment(j, "interrupted")  # it continues from its last checkpoint

    def can_start(self):
        left = self.time_left()
        # a fresh checkpointed point needs time for its preparation, or that work is lost
        return left is None or left > (300 if self.checkpoint else 0)

    def selected(self, p):
        return self.only is None or tag_matches(p["tag"], self.only)

    def run(self):
        todo = [p for p in self.points if not self.is_done(p)]
        self.done = len(self.points) - len(todo)
        left = [p for p in todo if not self.selected(p)]
        todo = [p for p in todo if self.selected(p)]
        self.say("%d points, %d already done, %d to run%s (out: %s%s)" % (
            len(self.points), self.done, len(todo),
            ", %d left for later (--only)" % len(left) if self.only is not None else "", self.out,
            ", budget %s" % _hms(self.time_left()) if self.deadline is not None else ""))
        queue = list(todo)
        last = time.time()
        while queue or self.running:
            while queue and len(self.running) < self.jobs_max and self.can_start():
                self.start(queue.pop(0))
            if queue and not self.running and not self.can_start():
                self.say("%s | budget spent: %d points not started" % (self.status(), len(queue)))
                break
            for j in self.reap():
                self.finish(j)
                self.write_table()
            time.sleep(0.2)
            if time.time() - last >= self.progress_interval:
                last = time.time()
                for j in self.running:
                    self.progress(j)
        self.write_table(plot=True)
        self.say("%s | table %s" % (self.status(), os.path.join(self.out, "flowcurve.csv")))
        complete = all(self.is_done(p) for p in self.points if self.selected(p))
        return 0 if not self.failed and complete else 1

    def write_table(self, plot=False):
        rows = self.collect()
        flowcurve.write_table(os.path.join(self.out, "flowcurve.csv"), rows)
        flowcurve.atomic_write_json(os.path.join(self.out, "failures.json"), self.failed)
        if rows and plot:
            try:
                from . import plots
                plots.plot_flow_curves(rows, os.path.join(self.out, "flowcurve.png"))
            except Exception as e:  # the table is what matters; a plot problem must not lose it
                self.say("no plot: %s" % e)

    def collect(self):
        rows = []
        for p in self.points:
            try:
                with open(os.path.join(self.point_dir(p), RESULT)) as f:
                    r = json.load(f)
            except (OSError, ValueError):
                continue
            row = {"I": p["I"], "Pstar": p["Pstar"]}
            # a record of an older runner holds the done file's entries as read
            red = done_columns(r["result"])
            # Measured I and P* (stress-controlled runs) replace the targets when reduced.
            for key in ("I", "Pstar"):
                if key in red:
                    row[key + "_target"] = p[key]
            row.update(red)
            row["tag"] = p["tag"]
            row["elapsed"] = r.get("elapsed")
            rows.append(row)
        return rows


#: An absolute path in a record: a slash that starts a word, up to a blank, quote or bracket.
_ABS_PATH = re.compile(r"(?<![\w.~$/-])/[^\s\"'`,;:()\[\]{}<>|=]+")


def repository_root(path):
    """The git working tree that holds path (the nearest folder above it with a .git), or None."""
    d = os.path.abspath(path)
    while True:
        if os.path.exists(os.path.join(d, ".git")):
            return d
        up = os.path.dirname(d)
        if up == d:
            return None
        d = up


def portable_paths(text, cwd, root, old_roots=(), home=None):
    """text with this machine's absolute paths replaced, so that a committed log or record names no
    folder of the machine that ran it: a path inside the repository root (or inside one of
    old_roots, where the same repository was before) relative to cwd, the folder the command ran
    in; a path inside the home folder (the cache of frozen plugins and inputs) as ~/...; any
    other (a system path such as /usr/bin/python3) as it is."""
    home = os.path.expanduser("~") if home is None else home
    cwd_rel = os.path.relpath(os.path.abspath(cwd), root) if root else None

    def inside(p, top):
        top = top.rstrip("/")
        return top and (p == top or p.startswith(top + "/"))

    def sub(m):
        p = m.group(0)
        if root:
            for top in (root,) + tuple(old_roots):
                if inside(p, top):
                    return os.path.relpath(os.path.join(root, p[len(top.rstrip("/")):].lstrip("/")),
                                           os.path.join(root, cwd_rel))
        if inside(p, home):
            return "~" + p[len(home.rstrip("/")):]
        return p
    return _ABS_PATH.sub(sub, text)


LOCK = ".sweep.lock"


def running_sweeps(top):
    """The sweep folders at, above or below top whose sweep is running (its lock held): a running
    point's log is open in LAMMPS, and a file rewritten under it would lose what LAMMPS writes next."""
    top = os.path.realpath(top)
    found, d = [], top if os.path.isdir(top) else os.path.dirname(top)
    while True:  # the folder and its parents
        found.append(d)
        up = os.path.dirname(d)
        if up == d:
            break
        d = up
    if os.path.isdir(top):
        found += [w for w, _, fs in os.walk(top) if LOCK in fs and w != top]
    held = []
    for d in found:
        path = os.path.join(d, LOCK)
        if not os.path.isfile(path):
            continue
        try:
            fd = os.open(path, os.O_RDONLY)  # flock needs no write access
        except OSError:
            continue  # unreadable: not a lock this user's sweep can hold
        try:
            fcntl.flock(fd, fcntl.LOCK_SH | fcntl.LOCK_NB)
            fcntl.flock(fd, fcntl.LOCK_UN)
        except OSError:
            held.append(d)
        finally:
            os.close(fd)
    return held


def portable_file(path, cwd=None, root=None, old_roots=(), home=None):
    """Rewrite a text file with portable_paths (cwd: the folder its commands ran in, by default its
    own); True when it changed. Binary files (restart files) are left alone."""
    try:
        with open(path, encoding="utf-8", newline="") as f:
            text = f.read()
    except (OSError, UnicodeDecodeError):
        return False
    if "\0" in text:  # binary, though it decodes
        return False
    new = portable_paths(text, cwd or os.path.dirname(os.path.abspath(path)), root, old_roots, home)
    if new == text:
        return False
    flowcurve.atomic_write_text(path, new)
    return True


def tag_matches(tag, patterns):
    """--only's rule: the tag matches one of the shell patterns (case-sensitive)."""
    return any(fnmatch.fnmatchcase(tag, pat) for pat in patterns)


def frozen_copy(path, kind, name):
    """A content-addressed copy of path in the cache (kind: plugins or inputs): (copy, sha256)."""
    with open(path, "rb") as f:
        data = f.read()
    sha = hashlib.sha256(data).hexdigest()
    cache = os.path.join(os.environ.get("XDG_CACHE_HOME", os.path.expanduser("~/.cache")), "granular_wet", kind)
    os.makedirs(cache, exist_ok=True)
    dest = os.path.join(cache, name % sha[:16])
    if not os.path.exists(dest):
        tmp = dest + ".%d.tmp" % os.getpid()
        with open(tmp, "wb") as f:
            f.write(data)
        os.replace(tmp, dest)
    return dest, sha


def freeze_plugin(path):
    """Copy the plugin to a content-addressed file, so that rebuilding the project while points run
    changes neither the running jobs nor the physics of the ones started later."""
    dest, sha = frozen_copy(path, "plugins", "granularwet-%s-plugin.so")
    source = None
    try:
        source = subprocess.run(["git", "-C", os.path.dirname(os.path.abspath(__file__)), "describe", "--always",
                                 "--dirty"], capture_output=True, text=True, timeout=10).stdout.strip() or None
    except (OSError, subprocess.SubprocessError):
        pass
    return {"path": dest, "sha256": sha, "source": source}


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python3 -m granular_wet.sweep", description=__doc__.split("\n")[0])
    ap.add_argument("--grid", required=True, help="grid JSON file")
    ap.add_argument("--input", required=True, help="LAMMPS input template (uses ${I}, ${Pstar}, ${tag})")
    ap.add_argument("--out", required=True, help="output folder (one subfolder per point)")
    ap.add_argument("--np", type=int, default=1, help="MPI ranks per point; 0 runs lmp without mpirun")
    ap.add_argument("--lmp", default="lmp", help="LAMMPS executable (may include arguments)")
    ap.add_argument("--mpirun", default="mpirun", help="MPI launcher (may include arguments)")
    ap.add_argument("--jobs", type=int, default=1, help="points run at the same time")
    ap.add_argument("--budget", help="wall time for this invocation (seconds, 90m, 1.5h or H:MM:SS); "
                    "checkpointed points stop with a checkpoint before it ends")
    ap.add_argument("--plugin", help="plugin file, copied and passed as -var plugin (checkpoint mode)")
    ap.add_argument("--nice", type=int, default=0, help="niceness added to the LAMMPS jobs")
    ap.add_argument("--progress-interval", type=float, default=30.0, help="seconds between progress lines")
    ap.add_argument("--only", help="run only the points whose tags match one of these comma-separated "
                    "shell patterns (e.g. 'I0.01_*,I0.001_P1')")
    ap.add_argument("--dry-run", action="store_true", help="print the commands of the points to run")
    a = ap.parse_args(argv)

    try:
        points, opts = load_grid(a.grid)
        budget = parse_duration(a.budget) if a.budget else None
    except (OSError, ValueError) as e:
        sys.stderr.write("sweep: %s\n" % e)
        return 2
    if a.jobs < 1:
        sys.stderr.write("sweep: --jobs must be at least 1, got %d\n" % a.jobs)
        return 2
    only = None
    if a.only is not None:
        only = [t.strip() for t in a.only.split(",") if t.strip()]
        unmatched = [t for t in only if not any(tag_matches(p["tag"], [t]) for p in points)]
        if not only or unmatched:
            sys.stderr.write("sweep: --only %r: %s; the grid's tags are %s\n" % (
                a.only, "no pattern given" if not only else "matches no point: " + ", ".join(unmatched),
                ", ".join(p["tag"] for p in points)))
            return 2
    plugin = None
    if a.plugin:
        if not os.path.isfile(a.plugin):
            sys.stderr.write("sweep: --plugin %s: no such file (build the plugin first: bash tools/setup.sh)\n" % a.plugin)
            return 2
        plugin = freeze_plugin(a.plugin)
    os.makedirs(a.out, exist_ok=True)
    sw = Sweep(points, opts, a.input, a.out, a.lmp, a.mpirun, a.np, a.progress_interval,
               jobs=a.jobs, budget=budget, nice=a.nice, plugin=plugin, only=only)
    if a.dry_run:
        for p in points:
            if not sw.is_done(p) and sw.selected(p):
                print(" ".join(shlex.quote(c) for c in build_command(p, opts, sw.input, a.lmp, a.mpirun, a.np)))
        return 0
    lock = open(os.path.join(a.out, LOCK), "w")
    try:
        fcntl.flock(lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError:
        sys.stderr.write("sweep: another sweep is running in %s\n" % a.out)
        return 2

    def on_signal(signum, frame):
        raise Interrupted(signum)

    for s in (signal.SIGTERM, signal.SIGINT, signal.SIGHUP):
        signal.signal(s, on_signal)
    try:
        return sw.run()
    except Interrupted as e:
        sw.terminate_children()
        sw.say("%s | interrupted by signal %d; rerun the same command to resume" % (sw.status(), e.signum))
        return 128 + e.signum


if __name__ == "__main__":
    sys.exit(main())
