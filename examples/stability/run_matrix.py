#!/usr/bin/python3
"""Stability matrix of pair wet/hertz/mindlin + fix sigma22/ly (doc/stability.rst, "Stability matrix").

    source build/env.sh
    nice -n 10 /usr/bin/python3 examples/stability/run_matrix.py [--jobs 1] [--only SUBSTRING] [--table]

For every case (stiffness kappa, reduced pressure P* or dry, inertial number I, bridge volume V/a^3, and
the polydisperse packings of diameter ratio 2 and 3) a short sheared run of a small dense packing, from a
packing prepared once per kappa and diameter ratio (in.prepare: dry, compressed from a loose lattice
under shear at I = 0.1 by fix sigma22/ly for 25 tau0), checks:

* no LAMMPS error, no NaN, no lost atom;
* the largest overlap h_max (compute pair/local, every nsteps/50 steps) within FACTOR x h_ref, where h_ref
  is the Hertz overlap of the mean load or of a collision, whichever is larger:
    h_static/a = (3 F_ref/(sigma22 a^2))^(2/3) / kappa,  F_ref = pi sigma22 a^2/(Phi Z) + F0,  Phi Z = 2.4,
    h_coll/a   = (15 pi v^2/48)^(2/5) kappa^(-3/5)   (m* v^2/2 = (2/5) F h, equal grains of diameter a),
  v = max(I a/tau0, sqrt(2 KE_max/m)): the shear velocity or the largest rms speed of the grains (the
  packings are prepared at I = 0.1, so that the runs at I = 1e-3 start with the fluctuations of I = 0.1);
  this is a physics check of the base run (reported, not part of the stability verdict);
* no blow-up: the peculiar kinetic energy per grain (compute temp/deform) below KE_MAX times its scale,
  the larger of its value at the start and m (I L_y/tau0)^2/2 (a grain moving with the shear velocity across
  the cell); and for a ladder rung, the mean over its second half below KE_HEAT times that of the base run
  over the same time window (no numerical heating; both start from the same packing), and h_max below
  OV_GROW times that of the base run (or FACTOR h_ref);
* sigma22 held: the mean of sigma22 over the second half of the run within S22_TOL of the target (with
  the drift of L_y, which the controller turns into a bias sigma_t T tau0 dlnL_y/dt, reported beside it).

and the largest stable time step: dtfrac (dt = dtfrac 0.6 kappa^-1/2, the Hertz contact time under the
load sigma22 a^2) from the ladder LADDER, going up from 0.05 until the first rung that is not stable (the
first three checks; sigma22 is not required) or down to 0.02 when 0.05 fails. A rung that fails while the
loop gain of fix sigma22/ly, g = 0.25 kappa dt/(T tau0) (doc/fix_sigma22_ly.rst), is above 1 is run again
with T raised to make g = 0.5: the ladder then tells the limit of the contact integration apart from that
of the stress controller. Each case is written to results/cases/NAME.json (atomically) and skipped when
it exists; results/matrix.csv and doc/stability_matrix.inc are rebuilt from all cases after each one
(--table rebuilds them only).

The time-step advisor: the runs use pair_style dt_fraction 1e-9, so that the advisor prints the shortest
contact time sqrt(m*/K_N) of the contacts at the start of every chunk and at the first in-run check; the
default advisor (dt_fraction 0.05) warns when dt exceeds 0.05 of it. The table gives dt/min t_c.
"""
import argparse
import concurrent.futures as cf
import csv
import json
import math
import os
import re
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
RESULTS = os.path.join(HERE, "results")
CASES = os.path.join(RESULTS, "cases")
WORK = os.path.join(HERE, "work")     # packings and logs (not committed)

KAPPAS = [1e3, 1e4, 1e5, 1e6]
PSTARS = [0.1, 1.0, 10.0]
VOLUMES = [1e-4, 1e-3, 1e-2, 5e-2]
INERTIAL = [1e-3, 0.1, 0.5]
LADDER = [0.02, 0.05, 0.1, 0.2, 0.3, 0.5, 0.7, 1.0]
BASE = 0.05
FACTOR = 5.0          # allowed h_max / h_ref
KE_MAX = 10.0         # allowed peculiar kinetic energy per grain / its scale (below)
KE_HEAT = 3.0         # allowed mean kinetic energy of a ladder rung / that of the base run
OV_GROW = 3.0         # allowed largest overlap of a ladder rung / that of the base run (or FACTOR h_ref)
S22_TOL = 0.05        # sigma22 held: |mean/target - 1| <= 5 %
TAU = 10.0            # fix sigma22/ly default response time
# run lengths: strain STRAIN[I] at the base dtfrac, clamped to [NMIN, NMAX] steps; ladder rungs
# max(LMIN, LTC / dtfrac) steps (LTC contact times)
STRAIN = {1e-3: 0.02, 0.1: 0.2, 0.5: 0.5}
NMIN, NMAX = 4000, 40000
LMIN, LTC = 1000, 300
POLY = [(r, k, I) for r in (2.0, 3.0) for k in (1e4, 1e6) for I in (0.1,)] + [(3.0, 1e4, 0.5)]
POLY_STATES = [("dry", None), (1.0, 1e-3), (0.1, 5e-2)]
MONO_RATIO = 1.22     # diameters uniform in [0.9, 1.1]


def fmt(x):
    return "dry" if x == "dry" else ("%g" % x)


def cases():
    out = []
    for k in KAPPAS:
        for I in INERTIAL:
            out.append(dict(kappa=k, I=I, Pstar="dry", V=None, ratio=MONO_RATIO))
            for P in PSTARS:
                for V in VOLUMES:
                    out.append(dict(kappa=k, I=I, Pstar=P, V=V, ratio=MONO_RATIO))
    for r, k, I in POLY:
        for P, V in POLY_STATES:
            out.append(dict(kappa=k, I=I, Pstar=P, V=V, ratio=r))
    for c in out:
        c["name"] = "k%s_I%s_P%s_V%s_r%s" % (fmt(c["kappa"]), fmt(c["I"]), fmt(c["Pstar"]),
                                             "none" if c["V"] is None else fmt(c["V"]), fmt(c["ratio"]))
    return out


def plugin():
    build = os.environ.get("GRANULAR_WET_BUILD", os.path.join(ROOT, "build"))
    p = os.path.join(build, "granularwetplugin.so")
    if not os.path.exists(p):
        sys.exit("no plugin at %s: run tools/setup.sh and source build/env.sh" % p)
    return p


def packing(kappa, ratio):
    """restart file of the packing at kappa (prepared on first use)"""
    path = os.path.join(WORK, "prep_k%s_r%s.restart" % (fmt(kappa), fmt(ratio)))
    if os.path.exists(path):
        return path
    # each kappa from the loose lattice (a packing of a softer kappa, run at the stiffer one, stores
    # (kappa'/kappa)^(1/2) times the elastic energy it can dissipate and explodes to a gas)
    # the committed matrix was prepared with the per-rank random() diameters, on one rank
    args = ["-var", "kappa", repr(kappa), "-var", "ratio", repr(ratio), "-var", "out", path + ".tmp",
            "-var", "draw", "legacy"]
    log = path + ".log"
    t0 = time.time()
    r = subprocess.run(["lmp", "-in", os.path.join(HERE, "in.prepare"), "-var", "plugin", plugin(),
                        "-log", log, "-screen", "none"] + args, cwd=WORK)
    if r.returncode != 0 or not os.path.exists(path + ".tmp"):
        sys.exit("preparation failed: see %s" % log)
    os.replace(path + ".tmp", path)
    line = [l for l in open(log) if l.startswith("PREPARED")]
    print("[prep] %s (%.0f s)" % (line[-1].strip() if line else path, time.time() - t0), flush=True)
    return path


def grain_mass(c):
    return math.pi / 6 * 2 * (1 + c["ratio"] ** 2) / (1 + c["ratio"]) ** 2     # rho <d^3> pi/6


def h_ref(c, ke_max=None):
    """the Hertz overlap of the load or of a collision, whichever is larger (module docstring)"""
    f0 = 0.0 if c["Pstar"] == "dry" else 1.0 / c["Pstar"]
    hs = (3.0 * (math.pi / 2.4 + f0)) ** (2.0 / 3.0) / c["kappa"]
    v = c["I"]
    if ke_max is not None and math.isfinite(ke_max):
        v = max(v, math.sqrt(2.0 * ke_max / grain_mass(c)))
    hc = (15.0 * math.pi * v ** 2 / 48.0) ** 0.4 * c["kappa"] ** -0.6
    return max(hs, hc)


def nbase(c):
    dt = BASE * 0.6 / math.sqrt(c["kappa"])
    return int(min(NMAX, max(NMIN, round(STRAIN[c["I"]] / (c["I"] * dt)))))


THERMO = ["step", "time", "atoms", "s22avg", "s22", "ly", "phi", "ke", "hmax", "Z", "nb", "strain", "pe"]
TC_RE = re.compile(r"shortest contact time sqrt\(m\*/K_N\) = ([0-9.eE+-]+)")


def parse_log(text):
    rows, tcs, warns, errors = [], [], [], []
    cols = None
    for line in text.splitlines():
        if line.startswith("ERROR"):
            errors.append(line.strip())
        if line.startswith("WARNING"):
            m = TC_RE.search(line)
            if m:
                tcs.append(float(m.group(1)))
            elif "viscous time" not in line:
                warns.append(line.strip())
        w = line.split()
        if w[:2] == ["Step", "Time"]:
            cols = len(w)
            continue
        if cols and len(w) == cols:
            try:
                rows.append([float(x) for x in w])
            except ValueError:
                if "nan" in line.lower() or "inf" in line.lower():
                    rows.append([float(x) if re.match(r"^[-+0-9.eE]+$|^-?nan$|^-?inf$", x, re.I)
                                 else float("nan") for x in w])
        elif cols and w[:1] == ["Loop"]:
            cols = None
    return rows, tcs, warns, errors


def run_case(c, dtfrac, nsteps, nchunk, tau, tag, base=None):
    """one LAMMPS run of case c; returns a dict of what it measured and why it failed (None: stable);
    a ladder rung is compared with the base run (heating)"""
    name = "%s_%s" % (c["name"], tag)
    log = os.path.join(WORK, "logs", name + ".log")
    args = ["lmp", "-in", os.path.join(HERE, "in.case"), "-var", "plugin", plugin(),
            "-var", "packing", packing(c["kappa"], c["ratio"]), "-var", "kappa", repr(c["kappa"]),
            "-var", "dtfrac", repr(dtfrac), "-var", "I", repr(c["I"]), "-var", "Pstar", fmt(c["Pstar"]),
            "-var", "nsteps", str(nsteps), "-var", "nchunk", str(nchunk), "-var", "tau", repr(tau),
            "-log", log, "-screen", "none"]
    if c["V"] is not None:
        args += ["-var", "volume", repr(c["V"]), "-var", "vmode", "volume" if c["ratio"] == MONO_RATIO else "vratio"]
    t0 = time.time()
    timeout = 120 + nsteps * 450 * 2e-5
    try:
        r = subprocess.run(args, cwd=WORK, timeout=timeout, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
        rc, stderr = r.returncode, r.stderr.decode(errors="replace")
    except subprocess.TimeoutExpired:
        rc, stderr = "timeout", ""
    text = open(log, errors="replace").read() if os.path.exists(log) else ""
    rows, tcs, warns, errors = parse_log(text)
    dt = dtfrac * 0.6 / math.sqrt(c["kappa"])
    out = dict(dtfrac=dtfrac, dt=dt, nsteps=nsteps, tau=tau, wall=round(time.time() - t0, 1),
               gain=0.25 * c["kappa"] * dt / tau, warnings=sorted(set(warns))[:5], errors=errors[:3])
    n0 = rows[0][2] if rows else None
    out["N"] = n0
    if rows:
        s0, g0, t0r = rows[0][0], rows[0][11], rows[0][1]       # the packing's restart step, strain, time
        for row in rows:
            row[0] -= s0
            row[1] -= t0r
            row[11] -= g0
        out["series"] = [[float("%.5g" % row[1]), float("%.4g" % row[7])] for row in rows]   # time, KE per grain
        last = rows[-1]
        out["steps_done"] = int(last[0])
        out["strain"] = last[11]
        vals = [x for row in rows for x in row]
        out["nan"] = any(math.isnan(x) or math.isinf(x) for x in vals)
        out["lost"] = int(n0 - min(row[2] for row in rows if not math.isnan(row[2])))
        fin = [row for row in rows if all(math.isfinite(x) for x in row)]
        out["hmax"] = max(row[8] for row in fin) if fin else float("nan")
        out["ke_max"] = max(row[7] for row in fin) if fin else float("nan")
        half = [row for row in fin if row[0] >= last[0] / 2 and row[0] > 0]
        # kinetic energy scale: that of the start, or of a grain moving at the shear velocity across the cell
        mgrain = grain_mass(c)
        out["ke_scale"] = max(rows[0][7], 0.5 * mgrain * (c["I"] * rows[0][5]) ** 2)
        if half:
            out["ke_mean"] = sum(row[7] for row in half) / len(half)
            out["s22_mean"] = sum(row[3] for row in half) / len(half)
            t0_, t1_ = half[0][1], half[-1][1]
            out["dlnly_dt"] = (math.log(half[-1][5] / half[0][5]) / (t1_ - t0_)) if t1_ > t0_ else 0.0
            out["Z"] = sum(row[9] for row in half) / len(half)
            out["bridges"] = sum(row[10] for row in half) / len(half)
            out["phi"] = sum(row[6] for row in half) / len(half)
    if tcs:
        out["tc_min"] = min(tcs)
        out["dt_over_tc"] = dt / min(tcs)
    out["href"] = h_ref(c, out.get("ke_max"))
    out["rc"] = rc
    out["stderr_tail"] = stderr.strip().splitlines()[-1][:120] if stderr.strip() else ""
    out["fail"] = verdict(out, base)
    out["overlap_ok"] = out.get("hmax") is not None and out["hmax"] <= FACTOR * out["href"]
    return out


def base_ke(base, out):
    """the base run's mean kinetic energy over the time window of the rung's second half (both start from
    the same packing, whose kinetic energy relaxes after the change of I and of the law), or over the
    base's second half when the base run is shorter"""
    ser = base.get("series")
    t1 = out["series"][-1][0] if out.get("series") else None
    if ser and t1 and ser[-1][0] >= t1:
        win = [k for t, k in ser if t1 / 2 <= t <= t1 and t > 0]
        if win:
            return sum(win) / len(win)
    return base.get("ke_mean")


def verdict(out, base=None):
    """why run `out` is not stable (None: stable). A base run (base None) is judged by the blow-up checks
    alone: no error, NaN, lost atom, kinetic energy beyond KE_MAX x its scale; its largest overlap against
    FACTOR h_ref is the separate physics check overlap_ok. A ladder rung (base: the base run) also must
    keep its overlap bounded, h_max <= max(FACTOR h_ref, OV_GROW h_max(base)), and not heat up (mean kinetic
    energy of its second half <= KE_HEAT x that of the base run)"""
    rc = out.get("rc", 0)
    if rc == "timeout":
        return "timeout"
    if out["errors"]:
        return "error: " + out["errors"][0][:160]
    if rc != 0:
        return "crash (rc %s) %s" % (rc, out.get("stderr_tail", ""))
    if out.get("steps_done", 0) < out["nsteps"]:
        return "incomplete (%s of %d steps)" % (out.get("steps_done"), out["nsteps"])
    if out["nan"]:
        return "nan"
    if out["lost"] > 0:
        return "lost %d atoms" % out["lost"]
    if not out["ke_max"] <= KE_MAX * out["ke_scale"]:
        return "kinetic energy %.3g per grain (%.3g x its scale)" % (out["ke_max"], out["ke_max"] / out["ke_scale"])
    if base is not None:
        lim = max(FACTOR * out["href"], OV_GROW * base["hmax"])
        if not out["hmax"] <= lim:
            return "overlap %.3g x h_ref (%.3g x that at dtfrac %g)" % (out["hmax"] / out["href"],
                                                                     out["hmax"] / base["hmax"], base["dtfrac"])
        ref = base_ke(base, out)
        if ref and not out["ke_mean"] <= KE_HEAT * ref:
            return "heating: mean kinetic energy %.3g x that at dtfrac %g" % (out["ke_mean"] / ref, base["dtfrac"])
    return None


def ladder_steps(dtfrac):
    return int(max(LMIN, LTC / dtfrac))


def do_case(c):
    res = dict(c)
    base = run_case(c, BASE, nbase(c), 8, TAU, "base")
    res["base"] = base
    rungs = []
    tau = TAU
    def rung(f, t):
        r = run_case(c, f, ladder_steps(f), 2, t, "d%g_t%g" % (f, t), base if base["fail"] is None else None)
        rungs.append(r)
        return r
    best_default = best_contact = None
    if base["fail"] is None:
        best_default = best_contact = BASE
        up = [f for f in LADDER if f > BASE]
    else:
        up = [f for f in LADDER if f < BASE][::-1]
    ctrl_limited = False
    for f in up:
        r = rung(f, tau)
        if r["fail"] is None:
            if not ctrl_limited:
                best_default = f if (best_default is None or f > best_default) else best_default
            best_contact = f if (best_contact is None or f > best_contact) else best_contact
            if base["fail"] is not None:
                break           # going down: the first stable rung is the answer
            continue
        if r["gain"] > 1.0:
            tau2 = tau * r["gain"] / 0.5
            r2 = rung(f, tau2)
            if r2["fail"] is None:
                ctrl_limited = True
                tau = tau2
                best_contact = f if (best_contact is None or f > best_contact) else best_contact
                if base["fail"] is not None:
                    break
                continue
        if base["fail"] is None:
            break               # going up: the first unstable rung ends the ladder
    res["rungs"] = rungs
    res["dtfrac_max"] = best_default
    res["dtfrac_max_contact"] = best_contact
    res["controller_limited"] = ctrl_limited
    firstfail = next((r for r in rungs if r["fail"] is not None), None)
    res["first_fail"] = None if firstfail is None else dict(dtfrac=firstfail["dtfrac"], tau=firstfail["tau"],
                                                          reason=firstfail["fail"], gain=firstfail["gain"],
                                                          dt_over_tc=firstfail.get("dt_over_tc"),
                                                          warnings=firstfail["warnings"])
    okr = [r for r in [base] + rungs if r["fail"] is None and r["dtfrac"] == best_contact]
    res["dt_over_tc_at_max"] = okr[0].get("dt_over_tc") if okr else None
    return res


def ovok(b):
    """the physics check of a base run: h_max <= FACTOR h_ref"""
    return b.get("hmax") is not None and b["hmax"] <= FACTOR * b["href"]


def s22_class(b):
    if "s22_mean" not in b:
        return "-"
    dev = b["s22_mean"] - 1.0
    if abs(dev) <= S22_TOL:
        return "held"
    # the controller's bias: <sigma> - sigma_t = sigma_t T tau0 dlnLy/dt (doc/fix_sigma22_ly.rst)
    if abs(dev - b["tau"] * b.get("dlnly_dt", 0.0)) <= S22_TOL:
        return "drift"
    return "off"


COLS = ["name", "kappa", "ratio", "I", "Pstar", "V", "N", "nsteps", "strain", "base", "hmax", "href",
        "hmax_over_href", "ke_max", "s22_mean", "dlnly_dt", "s22", "Z", "bridges", "dt_over_tc_base",
        "advisor_warns_base", "dtfrac_max", "dtfrac_max_contact", "dt_over_tc_at_max", "first_fail_dtfrac",
        "first_fail", "wall"]


def row_of(res):
    b = res["base"]
    ff = res.get("first_fail") or {}
    g = lambda d, k, f="%.4g": (f % d[k]) if d.get(k) is not None else ""
    return dict(name=res["name"], kappa="%g" % res["kappa"], ratio="%g" % res["ratio"], I="%g" % res["I"],
                Pstar=fmt(res["Pstar"]), V="" if res["V"] is None else "%g" % res["V"], N=g(b, "N", "%d"),
                nsteps=b["nsteps"], strain=g(b, "strain", "%.3g"),
                base=b["fail"] if b["fail"] is not None else ("ok" if ovok(b) else "ok; h_max > %g h_ref" % FACTOR),
                hmax=g(b, "hmax"), href="%.4g" % b["href"],
                hmax_over_href=("%.3g" % (b["hmax"] / b["href"])) if b.get("hmax") is not None else "",
                ke_max=g(b, "ke_max", "%.3g"), s22_mean=g(b, "s22_mean"), dlnly_dt=g(b, "dlnly_dt", "%.3g"),
                s22=s22_class(b), Z=g(b, "Z", "%.3g"), bridges=g(b, "bridges", "%.3g"),
                dt_over_tc_base=g(b, "dt_over_tc", "%.3g"),
                advisor_warns_base=("yes" if b["dt_over_tc"] > 0.05 else "no") if b.get("dt_over_tc") else "",
                dtfrac_max="" if res["dtfrac_max"] is None else "%g" % res["dtfrac_max"],
                dtfrac_max_contact="" if res["dtfrac_max_contact"] is None else "%g" % res["dtfrac_max_contact"],
                dt_over_tc_at_max="" if res.get("dt_over_tc_at_max") is None else "%.3g" % res["dt_over_tc_at_max"],
                first_fail_dtfrac="" if not ff else "%g" % ff["dtfrac"],
                first_fail="" if not ff else ("%s (g=%.2g)" % (ff["reason"], ff["gain"])),
                wall="%.0f" % (b["wall"] + sum(r["wall"] for r in res["rungs"])))


def recheck():
    """remove the stored cases whose runs the current verdict() judges otherwise (stable or not) than
    when they ran, so that they run again; returns their names"""
    stale = []
    for c in cases():
        p = os.path.join(CASES, c["name"] + ".json")
        if not os.path.exists(p):
            continue
        res = json.load(open(p))
        b = res["base"]
        for r in [b] + res["rungs"]:
            if "series" not in r:
                tag = "base" if r is b else "d%g_t%g" % (r["dtfrac"], r["tau"])
                log = os.path.join(WORK, "logs", "%s_%s.log" % (c["name"], tag))
                rows = parse_log(open(log, errors="replace").read())[0] if os.path.exists(log) else []
                if rows:
                    r["series"] = [[row[1] - rows[0][1], row[7]] for row in rows]
            r["href"] = h_ref(res, r.get("ke_max"))
        vb = verdict(b)
        same = (vb is None) == (b["fail"] is None)
        for r in res["rungs"]:
            vr = verdict(r, b if vb is None else None)
            same = same and ((vr is None) == (r["fail"] is None))
        if not same:
            os.remove(p)
            stale.append(c["name"])
        else:
            for r in [b] + res["rungs"]:
                r["overlap_ok"] = ovok(r)
            write_atomic(p, json.dumps(res, separators=(",", ":")))
    return stale


def load_all():
    out = []
    for c in cases():
        p = os.path.join(CASES, c["name"] + ".json")
        if os.path.exists(p):
            out.append(json.load(open(p)))
    return out


def write_atomic(path, text):
    with open(path + ".tmp", "w") as f:
        f.write(text)
    os.replace(path + ".tmp", path)


def tables():
    done = load_all()
    rows = [row_of(r) for r in done]
    import io
    s = io.StringIO()
    w = csv.DictWriter(s, fieldnames=COLS, lineterminator="\n")
    w.writeheader()
    w.writerows(rows)
    write_atomic(os.path.join(RESULTS, "matrix.csv"), s.getvalue())
    write_atomic(os.path.join(ROOT, "doc", "stability_matrix.inc"), rst(done))
    return done


def rst(done):
    """summary tables for doc/stability.rst: per kappa (and packing) the largest stable dtfrac over the
    cases, and the worst overlap, kinetic energy and sigma22 of the base runs"""
    lines = [".. generated by examples/stability/run_matrix.py --table from examples/stability/results; do not edit",
             ""]
    def block(title, sel, key):
        groups = {}
        for r in sel:
            groups.setdefault(key(r), []).append(r)
        hdr = ["group", "cases", "stable", "h<=5h_ref", "max h/h_ref", "KE/scale", "sigma22 held/drift/off",
               "dt/t_c at 0.05", "largest stable dtfrac (cases)", "contact-only"]
        body = []
        for k in sorted(groups):
            g = groups[k]
            ok = [r for r in g if r["base"]["fail"] is None]
            hh = [r["base"]["hmax"] / r["base"]["href"] for r in g if r["base"].get("hmax") is not None]
            ke = [r["base"]["ke_max"] / r["base"]["ke_scale"] for r in g if r["base"].get("ke_max") is not None]
            hok = [r for r in g if ovok(r["base"])]
            cls = [s22_class(r["base"]) for r in g]
            dtc = [r["base"]["dt_over_tc"] for r in g if r["base"].get("dt_over_tc")]
            def hist(key_):
                vals = {}
                for r in g:
                    vals[r[key_]] = vals.get(r[key_], 0) + 1
                return ", ".join("%s (%d)" % ("none" if v is None else "%g" % v, n)
                                 for v, n in sorted(vals.items(), key=lambda t: -1 if t[0] is None else t[0]))
            body.append([k, str(len(g)), str(len(ok)), str(len(hok)), "%.2f" % max(hh) if hh else "-",
                         "%.2g" % max(ke) if ke else "-",
                         "%d/%d/%d" % (cls.count("held"), cls.count("drift"), cls.count("off")),
                         "%.2f-%.2f" % (min(dtc), max(dtc)) if dtc else "-", hist("dtfrac_max"),
                         hist("dtfrac_max_contact")])
        lines.extend([title, ""])
        widths = [max(len(x) for x in col) for col in zip(hdr, *body)]
        sep = " ".join("=" * n for n in widths)
        lines.append(sep)
        lines.append(" ".join(h.ljust(n) for h, n in zip(hdr, widths)).rstrip())
        lines.append(sep)
        for b in body:
            lines.append(" ".join(x.ljust(n) for x, n in zip(b, widths)).rstrip())
        lines.extend([sep, ""])
    mono = [r for r in done if r["ratio"] == MONO_RATIO]
    poly = [r for r in done if r["ratio"] != MONO_RATIO]
    block("Nearly monodisperse packings (d in [0.9, 1.1]), by kappa and I:", mono,
          lambda r: "kappa %.0e, I %g" % (r["kappa"], r["I"]))
    block("Nearly monodisperse packings, by kappa and P*:", mono,
          lambda r: "kappa %.0e, P* %s" % (r["kappa"], fmt(r["Pstar"])))
    if poly:
        block("Polydisperse packings (I = 0.1 unless said; dtfrac of the mean-grain contact time):", poly,
              lambda r: "ratio %g, kappa %.0e, I %g" % (r["ratio"], r["kappa"], r["I"]))
    # the time-step limit against the advisor: per packing and kappa
    groups = {}
    for r in done:
        groups.setdefault((r["ratio"], r["kappa"]), []).append(r)
    hdr = ["packing, kappa", "cases", "largest stable dtfrac", "dt/t_c there", "first unstable dtfrac",
           "dt/t_c there", "how it failed", "dt/t_c at dtfrac 0.05"]
    body = []
    rng = lambda v, f="%.2f": ("-" if not v else (f % min(v) if min(v) == max(v) else (f + "-" + f) % (min(v), max(v))))
    for k in sorted(groups):
        g = groups[k]
        best = [r["dtfrac_max"] for r in g if r["dtfrac_max"] is not None]
        tbest = [r["dt_over_tc_at_max"] for r in g if r.get("dt_over_tc_at_max")]
        ff = [r["first_fail"] for r in g if r.get("first_fail")]
        how = {}
        for f in ff:
            w = "lost atoms" if f["reason"].startswith("lost") else (
                "error (no atoms left)" if "positive radius" in f["reason"] else f["reason"][:40])
            how[w] = how.get(w, 0) + 1
        t05 = [r["base"]["dt_over_tc"] for r in g if r["base"].get("dt_over_tc")]
        body.append(["%s, %.0e" % ("d in [0.9, 1.1]" if k[0] == MONO_RATIO else "ratio %g" % k[0], k[1]), str(len(g)),
                     rng(best, "%g"), rng(tbest), rng([f["dtfrac"] for f in ff], "%g"),
                     rng([f["dt_over_tc"] for f in ff if f.get("dt_over_tc")]),
                     ", ".join("%s %d" % (w, n) for w, n in sorted(how.items())), rng(t05)])
    lines.extend(["Largest stable time step and the advisor (t_c: the shortest sqrt(m*/K_N) the advisor reports "
                  "during the run):", ""])
    widths = [max(len(x) for x in col) for col in zip(hdr, *body)]
    sep = " ".join("=" * n for n in widths)
    lines.extend([sep, " ".join(h.ljust(n) for h, n in zip(hdr, widths)).rstrip(), sep])
    lines.extend(" ".join(x.ljust(n) for x, n in zip(b, widths)).rstrip() for b in body)
    lines.extend([sep, ""])
    fails = [r for r in done if r["base"]["fail"] is not None]
    lines.append("Base runs (dtfrac 0.05) that were not stable: %s" % (", ".join("%s (%s)" % (r["name"], r["base"]["fail"])
                                                                   for r in fails) or "none") + ".")
    lines.append("")
    over = [r for r in done if r["base"]["fail"] is None and not ovok(r["base"])]
    lines.append("Base runs with h_max > %g h_ref: %s" % (FACTOR, ", ".join(
        "%s (%.2f)" % (r["name"], r["base"]["hmax"] / r["base"]["href"]) for r in over) or "none") + ".")
    lines.append("")
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--only", default="", help="run only the cases whose name contains this")
    ap.add_argument("--table", action="store_true", help="rebuild matrix.csv and the .inc only")
    a = ap.parse_args()
    os.makedirs(CASES, exist_ok=True)
    os.makedirs(os.path.join(WORK, "logs"), exist_ok=True)
    if a.table:
        print("%d cases in the tables" % len(tables()))
        return
    stale = recheck()
    if stale:
        print("[matrix] %d stored cases judged otherwise by the current criteria: run again (%s)"
              % (len(stale), ", ".join(stale[:8]) + (" ..." if len(stale) > 8 else "")), flush=True)
    todo = [c for c in cases() if a.only in c["name"]
            and not os.path.exists(os.path.join(CASES, c["name"] + ".json"))]
    total = len(cases())
    print("[matrix] %d cases, %d to run, %d jobs" % (total, len(todo), a.jobs), flush=True)
    for k in sorted({(c["kappa"], c["ratio"]) for c in todo}):
        packing(*k)                 # serially, before the cases
    t0 = time.time()
    ndone = 0
    def one(c):
        res = do_case(c)
        write_atomic(os.path.join(CASES, c["name"] + ".json"), json.dumps(res, separators=(",", ":")))
        return res
    with cf.ThreadPoolExecutor(a.jobs) as ex:
        for res in ex.map(one, todo):
            ndone += 1
            b = res["base"]
            el = time.time() - t0
            print("[matrix] %d/%d %s: base %s, h/h_ref %.2f, s22 %.3f (%s), dt/t_c %.3g, largest dtfrac %s "
                  "(contact %s)%s; %.0f s, eta %.0f min" % (
                      ndone, len(todo), res["name"], "ok" if b["fail"] is None else b["fail"],
                      (b.get("hmax") or float("nan")) / b["href"], b.get("s22_mean", float("nan")),
                      s22_class(b), b.get("dt_over_tc") or float("nan"), res["dtfrac_max"],
                      res["dtfrac_max_contact"],
                      (", first fail at %g: %s" % (res["first_fail"]["dtfrac"], res["first_fail"]["reason"]))
                      if res["first_fail"] else "", el, el / ndone * (len(todo) - ndone) / 60), flush=True)
            tables()
    tables()


if __name__ == "__main__":
    main()
