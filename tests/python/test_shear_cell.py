# GRANULAR_WET (GPL-2.0): the virtual rheometer (examples/shear_cell/in.shear_cell) with the real LAMMPS and
# plugin, a small cell run briefly: the top wall carries the set normal force (its momentum balance),
# moves at the set velocity as one body, no grain escapes (the backing plates of a holed wall hold them);
# the profiles' reader and the band analysis.
import json
import os
import subprocess

import numpy as np
import pytest

from granular_wet import hypotheses, logs, shearcell, sweep

from test_fix_vs_python import LMP, PLUGIN, ROOT
from test_flow_point import env

CELL = os.path.join(ROOT, "examples", "shear_cell", "in.shear_cell")
# 6 x 6 wall, H = 6: 200 grains and two walls of 36; compression about 20 tau0, 0.1 strain of preparation,
# 0.05 strain of transient and 0.15 of production at I = 0.1 (about 130000 steps, 3e7 atom-steps)
SMALL = ["-var", "I", "0.1", "-var", "H", "6", "-var", "Lx", "6", "-var", "Lz", "6", "-var", "settle_time", "3",
         "-var", "prep_strain", "0.1", "-var", "discard", "0.05", "-var", "min_strain", "0.15",
         "-var", "max_strain", "0.15", "-var", "profile_every", "0.1", "-var", "bin", "1.0"]

needs_lammps = pytest.mark.skipif(LMP is None or PLUGIN is None, reason="needs lmp and the plugin (build first)")


def small_cmd(*extra):
    """SMALL with extra -var pairs replacing its own (LAMMPS keeps the first of two index variables)."""
    mine = {extra[i + 1] for i in range(len(extra) - 1) if extra[i] == "-var"}
    small = [x for i in range(0, len(SMALL), 3) if SMALL[i + 1] not in mine for x in SMALL[i:i + 3]]
    return [LMP, "-in", CELL, "-log", "log.lammps", "-var", "plugin", PLUGIN] + small + list(extra)


def run_small(folder, *extra):
    r = subprocess.run(small_cmd(*extra), cwd=folder, env=env(), stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       timeout=600)
    return r.returncode, r.stdout.decode()


@needs_lammps
@pytest.mark.parametrize("pstar", ["2.0", "dry"])
def test_cell_walls_load_velocity_and_containment(tmp_path, pstar):
    top = tmp_path
    tmp_path = top / "cell"
    tmp_path.mkdir()
    rc, out = run_small(tmp_path, "-var", "Pstar", pstar, "-var", "trace", "1")
    assert rc == 0 and "DONE" in out, out[-3000:]
    t = logs.read_ave_file(str(tmp_path / "trace.txt"))
    vy, F = t["c_tvy"], t["f_af[2]"]
    area, nwall, dt = 36.0, 36, 0.03 * 0.6 / 100.0
    mass = nwall * np.pi / 6.0  # the top wall's grains: diameter 1, density 1
    # the top wall moves as one body (every grain the same vy and vx at every step) ...
    assert np.max(t["c_tmax[1]"] - t["c_tmin[1]"]) < 1e-12
    assert np.max(t["c_tmax[2]"] - t["c_tmin[2]"]) < 1e-12
    # ... at the set velocity V = I H, H the gap when production starts, constant
    assert t["c_tmax[2]"] == pytest.approx(np.full(len(vy), 0.1 * t["v_Hc"][0]), rel=1e-12)
    # ... loaded by the set normal force sigma22 Lx Lz: its momentum changes by the grains' force minus
    # that load, step by step (velocity Verlet: the mean of the forces at both ends of the step)
    dp = mass * np.diff(vy)
    impulse = 0.5 * dt * (F[1:] + F[:-1] - 2.0 * area)
    assert np.max(np.abs(dp - impulse)) < 1e-9 * max(np.max(np.abs(dp)), 1e-3)
    # and over the run the grains carry that load on average (the wall's momentum is bounded)
    assert np.mean(F) / area == pytest.approx(1.0, abs=0.1)
    # the readings' x forces are all the x force on the flowing grains: their x momentum changes by the
    # top wall's pull minus the bottom and side walls' drag, step by step, so that the readings' imbalance
    # (mu* top - bottom - side) is the flowing grains' acceleration
    fx = -t["f_sfx[1]"] - t["f_frz[1]"] + t["c_zwf"]
    dpx = np.diff(t["c_tpx"])
    assert np.max(np.abs(dpx - 0.5 * dt * (fx[1:] + fx[:-1]))) < 1e-9 * np.max(np.abs(dpx))
    assert np.max(np.abs(dpx)) > 1e-6  # the grains' momentum does change
    # no grain escapes: every flowing grain between the walls (in the roughness at most) and the side walls
    assert np.all(t["c_fmin[1]"] > t["c_ybot"] - 0.25) and np.all(t["c_fmax[1]"] < t["c_ytop"] + 0.75)
    assert np.all(t["c_fmin[2]"] > 0.4) and np.all(t["c_fmax[2]"] < 6.0 - 0.4)
    d = sweep.read_done_file(str(tmp_path / "done.txt"))
    # the reading: apparent I close to the set one (H moves a little), mu* of both walls plausible, the side
    # walls' share of the shear force small but there
    assert d["Iapp"][0] == pytest.approx(0.1, rel=0.05)
    assert 0.1 < d["mu"][0] < 1.0 and 0.1 < d["mub"][0] < 1.0
    assert 0.0 < d["side"][0] < 0.5
    # the profiles' analysis on the run's own output: a velocity rising from the bottom wall to the top one
    st = logs.read_flow_stats(str(tmp_path / "stats.txt"))
    prof = shearcell.read_profiles(str(tmp_path / "profile.chunk"), int(st.header["steady_from_step"]))
    a = shearcell.analyse(prof, d["ybot"], d["ybot"] + d["H"][0], 0.1 * t["v_Hc"][0])
    assert np.all(np.diff(a["u"]) > -0.1) and 0.0 <= a["u"][0] < 0.5 < a["u"][-1] <= 1.0
    assert np.all((a["phi"] > 0.3) & (a["phi"] < 0.75))
    assert 0.2 < a["mu_core"] < 1.0
    # the report reads the point as the sweep lays it out (one folder per tag) and sets its mu* against
    # the Lees-Edwards curve at its apparent I
    (top / "grid.json").write_text(json.dumps({"mode": "checkpoint", "points": [{"I": 0.1, "Pstar": pstar,
                                                                                  "tag": "cell"}]}))
    rec, = hypotheses.cell_points(str(top / "grid.json"), str(top))
    assert rec["mu"] == pytest.approx(d["mu"][0], rel=1e-7) and rec["ybot"] == pytest.approx(d["ybot"], rel=1e-7)
    assert rec["profile"]["w80"] == pytest.approx(a["w80"], rel=1e-3)  # V read as <V/H> <H>
    fits = hypotheses.fitted(hypotheses.le_curves())
    ex, exe = hypotheses.cell_excess(rec, fits)
    ref = float(fits["dry" if pstar == "dry" else 2.0][0](rec["Iapp"]))
    assert ex == pytest.approx(rec["mu"] / ref - 1.0) and exe == pytest.approx(rec["mu_err"] / ref)
    assert "cell (unfinished)" in hypotheses.cell_inc([rec], fits)


@needs_lammps
def test_backing_plates_keep_the_grains_in_a_holed_cell(tmp_path):
    # walls of 0.4 grains per a^2 have holes the grains pass through: the plates behind them stop them,
    # and the top plate's reaction loads the top wall (its momentum changes by the grains' force plus the
    # plate's minus the set load), so that a grain caught between the layer and its plate pushes on
    # nothing (without the reaction this cell reads mu* near 1.3)
    rc, out = run_small(tmp_path, "-var", "Pstar", "dry", "-var", "trace", "1", "-var", "wall_density", "0.4")
    assert rc == 0 and "DONE" in out, out[-3000:]
    t = logs.read_ave_file(str(tmp_path / "trace.txt"))
    plates = np.loadtxt(str(tmp_path / "plates.txt"), ndmin=2)
    assert np.all(plates[:, 2] > 0.01), "no grain reached the top plate: the test would not mean anything"
    assert np.all(t["c_fmin[1]"] > t["c_ybot"] - 1.0) and np.all(t["c_fmax[1]"] < t["c_ytop"] + 1.0)
    vy, F, P = t["c_tvy"], t["f_af[2]"], t["f_ptop[2]"]
    area, dt, mass = 36.0, 0.03 * 0.6 / 100.0, round(0.4 * 36) * np.pi / 6.0
    dp = mass * np.diff(vy)
    impulse = 0.5 * dt * (F[1:] + F[:-1] + P[1:] + P[:-1] - 2.0 * area)
    assert np.max(np.abs(P)) > 0.1 * area
    assert np.max(np.abs(dp - impulse)) < 1e-9 * max(np.max(np.abs(dp)), 1e-3)
    d = sweep.read_done_file(str(tmp_path / "done.txt"))
    assert 0.1 < d["mu"][0] < 1.0


@needs_lammps
def test_cell_resumes_from_its_checkpoint(tmp_path):
    # checkpoints every chunk; the point killed after its last one (done.txt removed) finishes on the
    # restored statistics at once, with the same result
    rc, out = run_small(tmp_path, "-var", "ckpt", "2e6")
    assert rc == 0 and "DONE" in out, out[-3000:]
    first = (tmp_path / "done.txt").read_text()
    (tmp_path / "done.txt").unlink()
    rc, out = run_small(tmp_path, "-var", "ckpt", "2e6")
    assert rc == 0 and "DONE" in out, out[-3000:]
    assert "read_restart" in out or "Reading restart file" in out
    assert (tmp_path / "done.txt").read_text() == first


def _profile(y, v, V=1.0):
    n = np.full_like(y, 1.1)
    return {"y": y, "n": n, "count": n, "phi": np.full_like(y, 0.6), "vx": v * V, "s22": np.ones_like(y),
            "s12": np.full_like(y, 0.3), "nblocks": 1}


def test_analysis_of_a_linear_profile():
    y = np.arange(0.25, 20.0, 0.5)
    a = shearcell.analyse(_profile(y, (y - 0.5) / 19.0), 0.5, 19.5, 1.0)
    assert a["w80"] == pytest.approx(1.0, rel=1e-9)
    assert a["core"] == pytest.approx(1.0, rel=1e-9)
    assert a["bands"] == []
    assert a["I"] == pytest.approx(np.full(len(a["y"]), 1.0 / 19.0), rel=1e-9)
    assert a["slip_bot"] == pytest.approx(np.mean((a["y"][a["y"] <= 2.0] - 0.5) / 19.0))


def test_analysis_finds_a_band_at_the_top_wall():
    # a band of width ~3 at the top wall: u = exp(-(19.5 - y)/w0) carries 80 % of the jump over w0 ln 9
    y = np.arange(0.25, 20.0, 0.5)
    w0 = 1.5
    u = np.exp(-(19.5 - y) / w0)
    a = shearcell.analyse(_profile(y, u), 0.5, 19.5, 1.0)
    assert a["w80"] == pytest.approx(w0 * np.log(9.0) / (0.8 * 19.0), rel=0.05)
    assert a["core"] < 0.1  # the middle half moves at a few % of the homogeneous rate
    assert len(a["bands"]) == 1
    lo, hi, width, peak = a["bands"][0]
    # the rate exceeds 2 V/H where exp(-(19.5-y)/w0)/w0 > 2/19: within w0 ln(19/(2 w0)) of the wall
    assert lo == pytest.approx(19.5 - w0 * np.log(19.0 / (2.0 * w0)), abs=0.6) and hi == pytest.approx(19.0, abs=0.3)
    assert peak > 5.0


def test_plates_share_reads_the_steady_blocks(tmp_path):
    f = tmp_path / "plates.txt"
    f.write_text("# Time-averaged data for fix plates\n# TimeStep v_fpbot v_fptop\n100 0.5 0.5\n200 0.01 0.02\n"
                 "300 0.03 0.0\n")
    assert hypotheses.plates_share(str(f), 150) == pytest.approx(0.03)
    assert hypotheses.plates_share(str(f), 301) is None  # no steady block yet
    # a block written again after a kill: its last copy, once
    f.write_text(f.read_text() + "300 0.05 0.0\n")
    assert hypotheses.plates_share(str(f), 150) == pytest.approx(0.04)
    assert hypotheses.plates_share(str(tmp_path / "none.txt"), 0) is None  # a point run before the plates
    f.write_text("# Time-averaged data for fix plates\n# TimeStep v_fpbot v_fptop\n")
    assert hypotheses.plates_share(str(f), 0) is None  # a point resumed with the plates, no block yet


def test_imbalance_reads_the_steady_samples(tmp_path):
    f = tmp_path / "series.txt"
    head = ("# fix flow/stats st: raw series (steady = 0: discarded transient)\n"
            "# step strain steady v_muw v_Iapp v_Hc v_sigw v_mub v_side v_Phiapp\n")
    rng = np.random.default_rng(3)
    rows = ["%d 0 0 0.9 0.1 12 1 0.1 0.05 0.58" % s for s in range(0, 50)]  # transient: left out
    mub = 0.30 + 0.01 * rng.standard_normal(4096)
    rows += ["%d 0 1 %.17g 0.1 12 1 %.17g 0.05 0.58" % (50 + i, m + 0.06, m) for i, m in enumerate(mub)]
    f.write_text(head + "\n".join(rows) + "\n")
    mean, err, plateau = hypotheses.cell_imbalance(str(f))
    assert mean == pytest.approx(0.01, abs=1e-12) and err < 1e-12  # top - bottom - side, exactly
    assert hypotheses.cell_imbalance(str(tmp_path / "none.txt")) is None
    # a series without the walls' columns (a Lees-Edwards point's) or not a series at all: nothing to show
    f.write_text("# fix flow/stats st: raw series (steady = 0: discarded transient)\n# step strain steady v_mu v_phi\n"
                 "0 0 1 0.3 0.6\n1 0 1 0.3 0.6\n")
    assert hypotheses.cell_imbalance(str(f)) is None
    f.write_text("not a series\n")
    assert hypotheses.cell_imbalance(str(f)) is None
