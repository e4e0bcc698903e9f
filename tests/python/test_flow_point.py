# GRANULAR_WET (GPL-2.0): the campaign's point script (examples/flow_curves/in.flow_point) with the real
# LAMMPS and plugin: a point killed with SIGKILL after a checkpoint continues from it and ends where the
# uninterrupted point ends, and one killed between its last checkpoint and its done file finishes without
# running on; through the sweep runner in checkpoint mode, a budget pauses a point and the
# next invocation finishes it, with the CPU time of both segments recorded.
import json
import os
import signal
import subprocess
import sys
import time

import pytest

from granular_wet import logs, sweep

from test_fix_vs_python import LMP, PLUGIN, ROOT

POINT = os.path.join(ROOT, "examples", "flow_curves", "in.flow_point")
# 200 grains at I = 0.1: preparation 40 tau0 (2.5e5 steps), then 0.3 strain of transient and 0.6 of
# steady shear; a checkpoint every 0.1 strain (100 samples of 1e-3 strain, 2e6 atom-steps)
SMALL = ["-var", "I", "0.1", "-var", "N", "200", "-var", "discard", "0.3",
         "-var", "min_strain", "0.6", "-var", "max_strain", "0.6", "-var", "ckpt", "1.2e6"]

needs_lammps = pytest.mark.skipif(LMP is None or PLUGIN is None, reason="needs lmp and the plugin (build first)")


def lmp(folder, *extra, log="log.1.lammps"):
    """The point's command: SMALL, with extra -var pairs replacing its own (LAMMPS keeps the first of two)."""
    mine = {extra[i + 1] for i in range(len(extra) - 1) if extra[i] == "-var"}
    small = [x for i in range(0, len(SMALL), 3) if SMALL[i + 1] not in mine for x in SMALL[i:i + 3]]
    return [LMP, "-in", POINT, "-log", log, "-var", "plugin", PLUGIN] + small + list(extra)


def env():
    e = dict(os.environ)
    lib = os.path.join(os.path.dirname(os.path.dirname(LMP)), "lib")
    if os.path.isdir(lib):
        e["LD_LIBRARY_PATH"] = lib + os.pathsep + e.get("LD_LIBRARY_PATH", "")
    e["PYTHONPATH"] = os.path.join(ROOT, "python")
    return e


def run(cmd, cwd=None, timeout=600):
    """cmd to its end: (return code, stdout and stderr as text)."""
    r = subprocess.run(cmd, cwd=cwd, env=env(), stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=timeout)
    return r.returncode, r.stdout.decode()


def done(folder):
    return sweep.read_done_file(os.path.join(folder, "done.txt"))


@needs_lammps
@pytest.mark.parametrize("model", ["ours", "stock"])
def test_killed_point_continues_from_its_checkpoint(tmp_path, model):
    # wet with our styles; dry with stock pair granular + fix deform/pressure, whose restart needs care
    # (its cutoff is not in the restart file: a continued point without contacts would show here)
    extra = ["-var", "Pstar", "2.0"] if model == "ours" else ["-var", "Pstar", "dry", "-var", "model", "stock"]
    ref, cut = tmp_path / "ref", tmp_path / "cut"
    ref.mkdir()
    cut.mkdir()
    rc, out = run(lmp(ref, *extra), ref)
    assert rc == 0, out[-3000:]
    # the same point, killed (no chance to clean up) once its second checkpoint is on disk
    p = subprocess.Popen(lmp(cut, *extra), cwd=cut, env=env(), stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT)
    t0 = time.time()
    while time.time() - t0 < 600:
        st = cut / "stats.txt"
        if (cut / "point.restart").exists() and st.exists() and logs.read_flow_stats(str(st)).header["strain"] > 0.15:
            break
        assert p.poll() is None, "point ended before it could be killed"
        time.sleep(0.05)
    p.send_signal(signal.SIGKILL)
    p.wait()
    assert not (cut / "done.txt").exists()
    rc, cont = run(lmp(cut, *extra, log="log.2.lammps"), cut)
    assert rc == 0, cont[-3000:]
    a, b = done(ref), done(cut)
    assert a["lin_rms"][0] > 0 and b["lin_rms"][0] > 0
    # the stop rule is deterministic in strain: same steady window, same number of samples
    assert a["steady_strain"] == pytest.approx(0.6, abs=0.11)
    assert b["steady_strain"] == pytest.approx(a["steady_strain"], abs=1e-6)
    sa = logs.read_flow_stats(str(ref / "stats.txt"))
    sb = logs.read_flow_stats(str(cut / "stats.txt"))
    assert sb.header["samples"] == sa.header["samples"] and sb.header["steady"] == sa.header["steady"]
    assert sb.header["step"] == sa.header["step"]
    # the series holds every sample once, steps strictly increasing across the kill
    ser = logs.read_flow_series(str(cut / "series.txt"))
    assert (ser["step"][1:] > ser["step"][:-1]).all()
    # a restarted run recomputes the forces at its set-up (the damping with full-step velocities), so the
    # trajectories part: the same physics within the error bars, not the same digits
    for key in ("v_mu", "v_Phi"):
        ea, eb = sa[key], sb[key]
        assert abs(ea["mean"] - eb["mean"]) < 5 * max(ea["error"], eb["error"]) + 1e-4, key
    # the continued point's contacts (and bridges, stress parts) are there and sane, also in the samples
    # taken after the kill
    assert 3.0 < sb["v_Z"]["mean"] < 7.0
    assert ser["v_Z"][-1] > 3.0 and ser["v_sig"][-1] > 0.5
    if model == "ours":
        assert sb["v_nb"]["mean"] > sb["v_Z"]["mean"]
        assert sb["v_s22c"]["mean"] > 1.0 > 0.0 > sb["v_s22cap"]["mean"]
    assert "PAUSED" not in cont and "DONE" in cont

    # killed after its last checkpoint, before it wrote done.txt: the next invocation finishes at once on
    # the restored statistics, the velocity profile's included, without running on
    first = (ref / "done.txt").read_text()
    (ref / "done.txt").unlink()
    rc, out = run(lmp(ref, *extra, log="log.2.lammps"), ref)
    assert rc == 0 and "DONE" in out, out[-3000:]
    assert (ref / "done.txt").read_text() == first
    assert logs.read_flow_stats(str(ref / "stats.txt")).header["step"] == sa.header["step"]


@needs_lammps
def test_sweep_budget_pauses_and_next_invocation_finishes(tmp_path):
    grid = {"mode": "checkpoint", "columns": {"mu": "v_mu", "phi": "v_Phi", "sig": "v_sig"},
            "vars": {"N": 200, "discard": 0.3, "min_strain": 0.6, "max_strain": 0.6, "ckpt": 1.2e6},
            "points": [{"I": 0.1, "Pstar": 2.0}, {"I": 0.1, "Pstar": "dry"}]}
    (tmp_path / "grid.json").write_text(json.dumps(grid))
    base = [sys.executable, "-m", "granular_wet.sweep", "--grid", str(tmp_path / "grid.json"), "--input", POINT,
            "--out", str(tmp_path / "out"), "--np", "0", "--lmp", LMP, "--plugin", PLUGIN, "--jobs", "2",
            "--progress-interval", "2"]
    # a budget far too short for a point: the runner starts nothing (a fresh point needs 300 s)
    rc, out = run(base + ["--budget", "100"])
    assert rc == 1 and "budget spent: 2 points not started" in out, out
    # first invocation: both points at once; the dry one is stopped by SIGTERM to the runner after its
    # first checkpoint and shows as paused work on the next invocation
    p = subprocess.Popen(base, env=env(), stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    dry = tmp_path / "out" / "I0.1_Pdry"
    t0 = time.time()
    while not (dry / "point.restart").exists():
        assert time.time() - t0 < 600 and p.poll() is None
        time.sleep(0.05)
    p.send_signal(signal.SIGTERM)
    text = p.communicate(timeout=120)[0].decode()
    assert p.returncode == 128 + signal.SIGTERM, text
    assert "interrupted by signal 15" in text
    rc, text = run(base, timeout=900)
    assert rc == 0, text
    assert "2 points, 0 already done, 2 to run" in text
    res = json.loads((dry / "result.json").read_text())["result"]
    segs = json.loads((dry / "segments.json").read_text())
    assert [s["outcome"] for s in segs] == ["interrupted", "done"]
    assert segs[0]["cpu_s"] > 0 and segs[1]["cpu_s"] > 0
    assert res["cpu_s"] == pytest.approx(sum(s["cpu_s"] for s in segs))
    assert res["steady_strain"] == pytest.approx(0.6, abs=0.11)
    assert 0.55 < res["phi"] < 0.65 and res["mu_err"] > 0
    # measured I from the measured sigma22 (target 1)
    assert res["I"] == pytest.approx(0.1 / res["sig"] ** 0.5)
    csv = (tmp_path / "out" / "flowcurve.csv").read_text()
    assert "I0.1_Pdry" in csv and "I0.1_P2" in csv


PREP = os.path.join(os.path.dirname(POINT), "in.flow_prep")


def prepare(folder, *extra):
    """A packing of 200 grains prepared by in.flow_prep in folder: its path."""
    folder.mkdir()
    packing = str(folder / "packing.restart")
    rc, out = run([LMP, "-in", PREP, "-log", "log.lammps", "-var", "plugin", PLUGIN, "-var", "N", "200",
                   "-var", "scriptdir", os.path.dirname(POINT), "-var", "I", "0.1", "-var", "prepared", packing]
                  + list(extra), folder)
    assert rc == 0 and "PREPARED 200 grains" in out, out[-3000:]
    assert sorted(os.listdir(folder)) == ["log.lammps", "packing.restart"]    # a packing, not a point
    return packing


@needs_lammps
def test_a_prepared_packing_starts_points_without_preparing_again(tmp_path):
    packing = prepare(tmp_path / "prep", "-var", "Pstar", "2.0")
    pt = tmp_path / "point"
    pt.mkdir()
    rc, out = run(lmp(pt, "-var", "Pstar", "2.0", "-var", "from", packing), pt)
    assert rc == 0 and "DONE" in out, out[-3000:]
    log = (pt / "log.1.lammps").read_text()
    assert "Created 200 atoms" not in log and "\nread_restart " in log    # no second preparation
    assert done(pt)["steady_strain"] == pytest.approx(0.6, abs=0.11)
    st = logs.read_flow_stats(str(pt / "stats.txt"))
    assert 0.55 < st["v_Phi"]["mean"] < 0.65 and 3.0 < st["v_Z"]["mean"] < 7.0 and st["v_nb"]["mean"] > st["v_Z"]["mean"]
    assert st["v_sig"]["mean"] == pytest.approx(1.0, abs=0.05)

    # paused by its walltime (1 s of about 5), off the grid where fix halt looks, a point ends where the
    # uninterrupted one ends: same steady strain, same samples
    longer = ["-var", "Pstar", "2.0", "-var", "from", packing, "-var", "min_strain", "1.5", "-var", "max_strain", "1.5"]
    ref, cut = tmp_path / "ref", tmp_path / "paused"
    ref.mkdir()
    cut.mkdir()
    rc, out = run(lmp(ref, *longer), ref)
    assert rc == 0 and "DONE" in out, out[-3000:]
    rc, out = run(lmp(cut, *longer, "-var", "walltime", "1"), cut)
    assert rc == 0 and "PAUSED at steady strain" in out, out[-3000:]
    rc, out = run(lmp(cut, *longer, log="log.2.lammps"), cut)
    assert rc == 0 and "DONE" in out, out[-3000:]
    assert done(cut)["steady_strain"] == pytest.approx(done(ref)["steady_strain"], abs=1e-6)
    sr = logs.read_flow_stats(str(ref / "stats.txt"))
    sc = logs.read_flow_stats(str(cut / "stats.txt"))
    assert sc.header["samples"] == sr.header["samples"] and sc.header["step"] == sr.header["step"]

    # the packing's N must be the point's; stage prep makes a packing, it does not start from one
    def fails(args, message):
        bad = tmp_path / ("bad%d" % len(os.listdir(tmp_path)))
        bad.mkdir()
        rc, out = run([LMP, "-in", POINT, "-log", "none", "-var", "plugin", PLUGIN, "-var", "I", "0.1"] + args, bad, 300)
        assert rc != 0 and message in out, out[-2000:]
    fails(["-var", "N", "300", "-var", "Pstar", "2.0", "-var", "from", packing],
          "ERROR: the packing %s has 200 grains, not N = 300" % packing)
    fails(["-var", "stage", "prep", "-var", "from", packing], "ERROR: stage prep makes a packing: from must be none")
    fails(["-var", "stage", "both"], "ERROR: stage must be point or prep, not both")


@needs_lammps
def test_a_stock_point_from_a_prepared_dry_packing(tmp_path):
    # the stock styles take over the packing that our styles prepared, as in a fresh stock point
    packing = prepare(tmp_path / "prep", "-var", "Pstar", "dry")
    pt = tmp_path / "point"
    pt.mkdir()
    rc, out = run(lmp(pt, "-var", "Pstar", "dry", "-var", "model", "stock", "-var", "from", packing), pt)
    assert rc == 0 and "DONE" in out, out[-3000:]
    log = (pt / "log.1.lammps").read_text()
    assert "\npair_style granular" in log and "\nfix dp all deform/pressure" in log
    st = logs.read_flow_stats(str(pt / "stats.txt"))
    assert 0.55 < st["v_Phi"]["mean"] < 0.65 and 2.5 < st["v_Z"]["mean"] < 7.0
    assert st["v_sig"]["mean"] == pytest.approx(1.0, abs=0.05)
