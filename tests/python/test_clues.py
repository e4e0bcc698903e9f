# GRANULAR_WET (GPL-2.0): the paper's clues 2 and 4 as studies (doc/hypotheses.rst): the options of the
# campaign's point script (examples/flow_curves/in.flow_point: law, rupture, vspread, migration from
# uniform films) with the real LAMMPS and plugin on tiny points, and the report code
# (granular_wet.hypotheses: rises over I = 3e-3, the clue tables, the cost estimates) on synthetic points.
import json
import math
import os
import re
import signal
import subprocess
import time

import numpy as np
import pytest

from granular_wet import campaign, hypotheses, logs, sweep

from test_fix_vs_python import LMP, PLUGIN, ROOT
from test_flow_point import POINT, env, run

FLOW = os.path.join(ROOT, "examples", "flow_curves")
# 100 grains, kappa 1e3 (a time step 3 times the campaign's), I = 0.1: seconds per point
TINY = ["-var", "I", "0.1", "-var", "N", "100", "-var", "kappa", "1e3", "-var", "discard", "0.2",
        "-var", "min_strain", "0.4", "-var", "max_strain", "0.4", "-var", "ckpt", "3e5", "-var", "Pstar", "2"]
FILM = 3.5e-3

needs_lammps = pytest.mark.skipif(LMP is None or PLUGIN is None, reason="needs lmp and the plugin (build first)")


def tiny(*extra, log="log.1.lammps"):
    """The tiny point's command, extra -var pairs replacing TINY's (LAMMPS keeps the first of two)."""
    mine = {extra[i + 1] for i in range(len(extra) - 1) if extra[i] == "-var"}
    base = [x for i in range(0, len(TINY), 3) if TINY[i + 1] not in mine for x in TINY[i:i + 3]]
    return [LMP, "-in", POINT, "-log", log, "-var", "plugin", PLUGIN] + base + list(extra)


def commands(log_path, name):
    """The commands of a LAMMPS log that start with name, as executed (the echo with its variables
    substituted; those of an if indented), one space apart."""
    with open(log_path) as f:
        return [" ".join(l.split()) for l in f if l.strip().startswith(name + " ") and "$" not in l]


@needs_lammps
def test_migration_point_starts_from_uniform_films_and_resumes_after_a_kill(tmp_path):
    mig = ["-var", "migration", "yes", "-var", "film", str(FILM)]
    ref, cut = tmp_path / "ref", tmp_path / "cut"
    ref.mkdir()
    cut.mkdir()
    rc, out = run(tiny(*mig), ref)
    assert rc == 0 and "DONE" in out, out[-3000:]
    assert commands(ref / "log.1.lammps", "pair_style")[0] == "pair_style wet/hertz/mindlin migration d_film"
    # bridges up to vmax: the pair_coeff volume is vmax, the films hold the liquid
    assert "volume 1.0e-2" in commands(ref / "log.1.lammps", "pair_coeff")[0]
    ser = logs.read_flow_series(str(ref / "series.txt"))
    for k in ("v_filmmean", "v_filmsd", "v_filmmax", "v_vbridge"):
        assert k in ser
    # the liquid has moved: most of it is in bridges, the films are no longer uniform, no film is
    # negative or above what the grains had plus what bridges can return (total liquid N film)
    assert (ser["v_filmmean"] > 0).all() and (ser["v_filmmean"] < 0.5 * FILM).all()
    assert (ser["v_filmsd"] > 0).all() and (ser["v_filmmax"] <= 100 * FILM).all()
    # the mean bridge, from the liquid out of the films over the N nb/2 bridges, near the film per
    # bridge end (film nb/2 per grain at nb ~ 6: a few 1e-3)
    assert (ser["v_vbridge"] > 2e-4).all() and (ser["v_vbridge"] < 1e-2).all()
    # the films across y, one block per 0.1 strain
    text = (ref / "film.chunk").read_text()
    assert "c_filmv" in text and len(re.findall(r"^\d+ 10 100$", text, re.M)) >= 4

    # killed after its second checkpoint, then the same command: the films come back from the restart
    p = subprocess.Popen(tiny(*mig), cwd=cut, env=env(), stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT)
    t0 = time.time()
    while time.time() - t0 < 600:
        st = cut / "stats.txt"
        if (cut / "point.restart").exists() and st.exists() and logs.read_flow_stats(str(st)).header["strain"] > 0.25:
            break
        assert p.poll() is None, "point ended before it could be killed"
        time.sleep(0.02)
    p.send_signal(signal.SIGKILL)
    p.wait()
    assert not (cut / "done.txt").exists()
    rc, cont = run(tiny(*mig, log="log.2.lammps"), cut)
    assert rc == 0 and "DONE" in cont, cont[-3000:]
    sa, sb = logs.read_flow_stats(str(ref / "stats.txt")), logs.read_flow_stats(str(cut / "stats.txt"))
    assert sb.header["steady"] == sa.header["steady"] and sb.header["step"] == sa.header["step"]
    s2 = logs.read_flow_series(str(cut / "series.txt"))
    assert (s2["step"][1:] > s2["step"][:-1]).all()
    # no jump of the films across the kill (films lost at the restart would drop the mean to 0)
    assert (s2["v_filmmean"] > 0).all()
    assert np.max(np.abs(np.diff(s2["v_filmmean"]))) < 0.3 * np.mean(s2["v_filmmean"]) + 1e-4
    for key in ("v_mu", "v_Phi", "v_filmmean", "v_vbridge"):
        ea, eb = sa.estimates[key], sb.estimates[key]
        assert abs(ea["mean"] - eb["mean"]) < 5 * max(ea["error"], eb["error"]) + 1e-4 * abs(ea["mean"]), key


@needs_lammps
def test_law_rupture_and_spread_of_volumes_reach_the_pair(tmp_path):
    # walltime 2 s: the commands of the set-up are echoed, the preparation pauses
    a = tmp_path / "law"
    a.mkdir()
    rc, out = run(tiny("-var", "law", "willett", "-var", "rupture", "willett", "-var", "walltime", "2"), a)
    assert rc == 0, out[-3000:]
    pc = commands(a / "log.1.lammps", "pair_coeff")
    assert len(pc) == 1 and pc[0].endswith("volume 1.0e-3 law willett rupture willett")
    b = tmp_path / "spread"
    b.mkdir()
    rc, out = run(tiny("-var", "vspread", "0.9", "-var", "volume", "2e-3", "-var", "walltime", "2"), b)
    assert rc == 0, out[-3000:]
    log = (b / "log.1.lammps").read_text()
    assert "create_box 2 box" in " ".join(log.split())
    pc = commands(b / "log.1.lammps", "pair_coeff")
    vol = {tuple(c.split()[1:3]): float(c.split()[c.split().index("volume") + 1]) for c in pc}
    assert vol[("*", "*")] == 2e-3
    assert vol[("1", "1")] == pytest.approx(0.1 * 2e-3, rel=1e-12) and vol[("2", "2")] == pytest.approx(1.9 * 2e-3, rel=1e-12)
    # half the grains of each type (a position-seeded draw)
    n2 = int(re.search(r"(\d+) settings made for type/fraction", log).group(1))
    assert 30 <= n2 <= 70


@needs_lammps
def test_the_options_refuse_what_they_cannot_do(tmp_path):
    cases = [
        (["-var", "Pstar", "dry", "-var", "law", "soulie"], "are for wet points of model ours"),
        (["-var", "Pstar", "dry", "-var", "migration", "yes", "-var", "film", "1e-3"], "are for wet points of model ours"),
        (["-var", "vspread", "1"], "vspread must be in [0, 1)"),
        (["-var", "vspread", "0.5", "-var", "from", "packing.restart"], "from must be none"),
        (["-var", "migration", "maybe"], "migration must be yes or no"),
        (["-var", "migration", "yes"], "migration needs film > 0"),
        (["-var", "migration", "yes", "-var", "film", "1e-3", "-var", "vspread", "0.5"], "exclude each other"),
        (["-var", "migration", "yes", "-var", "film", "1e-3", "-var", "from", "packing.restart"], "from must be none"),
        (["-var", "migration", "yes", "-var", "film", "1e-3", "-var", "vmax", "1e-4"], "vmax 1e-4 below volume"),
    ]
    for extra, msg in cases:
        rc, out = run(tiny(*extra), tmp_path)
        assert rc == 1 and msg in out, (extra, out[-2000:])


@needs_lammps
def test_the_campaign_point_command_is_unchanged(tmp_path):
    # the committed point's set-up, echoed by the script of today with the same variables: the same pair
    # and statistics commands (whitespace aside), so a default point is the campaign's
    d = os.path.join(FLOW, "results", "campaign", "I0.1_P2")
    old = {n: commands(os.path.join(d, "log.1.lammps"), n) for n in ("pair_style", "pair_coeff", "create_box")}
    rc, out = run([LMP, "-in", POINT, "-log", "log.1.lammps", "-var", "plugin", PLUGIN, "-var", "I", "0.1",
                   "-var", "Pstar", "2.0", "-var", "draw", "legacy", "-var", "walltime", "2"], tmp_path)
    assert rc == 0, out[-3000:]
    for n, lines in old.items():
        assert commands(tmp_path / "log.1.lammps", n)[-len(lines):] == lines, n


def test_film_of_the_clue2_grid_is_the_fixed_volume_points_liquid():
    rows, _ = campaign.load(os.path.join(FLOW, "campaign.json"), os.path.join(FLOW, "results", "campaign"))
    nb = {(float(r["Pstar_target"]), float(r["I_target"])): r["nb"] for r in rows
          if r["Pstar_target"] != "dry" and not r.get("variant") and r["N"] == 1000}
    points, opts = sweep.load_grid(os.path.join(FLOW, "clue2.json"))
    assert len(points) == 8
    for p in points:
        assert p["migration"] == "yes"
        assert p["film"] == pytest.approx(hypotheses.film_per_grain(nb[(p["Pstar"], p["I"])], 1.0e-3), rel=1e-5)


def write_point(d, mu, mu_err, steady, extra=None, done=True, series=None):
    """A point's folder as the sweep leaves it: stats.txt of fix flow/stats (mu*, Phi, more), result.json
    when done, segments.json with its CPU."""
    d.mkdir(parents=True)
    vals = {"v_mu": (mu, mu_err), "v_Phi": (0.6, 0.001), "v_nb": (7.0, 0.01), "v_sig": (1.0, 0.001)}
    vals.update(extra or {})
    cols = "quantity n mean error rel_error tau_int tau_error plateau"
    lines = ["# fix flow/stats st: steady-state estimates",
             "# step 1000 wall 1 strain %g samples 100 steady 80 steady_from_step 200 nevery 1 slow 1" % steady,
             "# " + cols] + ["%s 80 %r %r 0.01 1 1 1" % (k, v[0], v[1]) for k, v in vals.items()]
    (d / "stats.txt").write_text("\n".join(lines) + "\n")
    if series is not None:
        (d / "series.txt").write_text(series)
    (d / "segments.json").write_text(json.dumps([{"cpu_s": 100.0, "outcome": "done" if done else "paused"}]))
    if done:
        (d / sweep.RESULT).write_text(json.dumps({"result": {}}))


def test_clue_rise_over_3e3_against_the_campaigns_and_unfinished_rows(tmp_path):
    curves = hypotheses.le_curves()
    fits = hypotheses.fitted(curves)
    at = {I: int(np.argmin(np.abs(np.log(curves[2.0]["I"] / I)))) for I in (0.003, 0.1)}
    le = {I: float(curves[2.0]["mu"][k]) for I, k in at.items()}
    grid = {"mode": "checkpoint", "columns": {"mu": "v_mu", "phi": "v_Phi", "nb": "v_nb"},
            "points": [{"I": 0.003, "Pstar": 2.0, "tag": "I0.003_P2_x"}, {"I": 0.1, "Pstar": 2.0, "tag": "I0.1_P2_x"},
                       {"I": 0.003, "Pstar": 3.0, "tag": "I0.003_P3_x"}, {"I": 0.1, "Pstar": 3.0, "tag": "I0.1_P3_x"}]}
    (tmp_path / "grid.json").write_text(json.dumps(grid))
    # P* = 2: the clue's mu* 10 % above the campaign at 3e-3, 32 % at 0.1: a rise of 1.32/1.10 - 1 = 20 %
    write_point(tmp_path / "I0.003_P2_x", 1.10 * le[0.003], 0.004, 1.5)
    write_point(tmp_path / "I0.1_P2_x", 1.32 * le[0.1], 0.003, 4.0, done=False)
    write_point(tmp_path / "I0.003_P3_x", 0.35, 0.004, 1.5)
    recs = hypotheses.clue_rises(hypotheses.clue_points(str(tmp_path / "grid.json"), str(tmp_path)), curves, fits)
    r = {x["tag"]: x for x in recs}
    assert r["I0.1_P2_x"]["rise"] == pytest.approx(0.2, rel=1e-9)
    assert not r["I0.1_P2_x"]["rise_done"]  # the point at 0.1 is unfinished: not in the figure
    e = [0.003 / (1.32 * le[0.1]), 0.004 / (1.10 * le[0.003]), curves[2.0]["mu_err"][at[0.1]] / le[0.1],
         curves[2.0]["mu_err"][at[0.003]] / le[0.003]]
    assert r["I0.1_P2_x"]["rise_err"] == pytest.approx(1.2 * math.sqrt(sum(x * x for x in e)), rel=1e-9)
    assert r["I0.1_P2_x"]["excess"] == pytest.approx(0.32, rel=1e-9)
    assert "rise" not in r["I0.003_P2_x"] and "rise" not in r["I0.003_P3_x"] and "mu" not in r["I0.1_P3_x"]
    # steady strain: the production strain less the discard
    assert r["I0.1_P2_x"]["strain"] == pytest.approx(3.0)
    rows = hypotheses.clue4_rows(recs, curves, fits)
    assert [(w["variant"], w["Pstar"]) for w in rows] == [("x", 2.0), ("x", 3.0)]
    assert rows[0]["rise"] == pytest.approx(0.2, rel=1e-9)
    assert rows[0]["dmu"] == pytest.approx(1.32 * le[0.1] - 1.10 * le[0.003])
    assert "rise" not in rows[1]
    # the mu*(3e-3) that the paper's +17 % would need with this mu*(0.1): 1.32/1.17 times the campaign's,
    # once the point at 0.1 is finished
    assert "need_lo" not in rows[0] and "need_lo" not in rows[1]
    r["I0.1_P2_x"]["done"] = True
    assert hypotheses.clue4_rows(recs, curves, fits)[0]["need_lo"] == pytest.approx(1.32 / 1.17 * le[0.003], rel=1e-9)
    r["I0.1_P2_x"]["done"] = False
    t = hypotheses.clue4_inc(rows)
    assert "+20.0 +-" in t and "(unfinished)" in t and "P* = 3" in t
    t2 = hypotheses.clue2_inc(recs, [])
    assert "I0.1_P2_x (unfinished)" in t2 and "I0.1_P3_x (unfinished)" in t2


def test_film_drift_and_the_clue2_columns(tmp_path):
    n = 40
    sd = np.linspace(1e-4, 3e-4, n)  # the films' spread grows: liquid gathers
    rows = "\n".join("%d %g %d 0.4 0.6 %g %g" % (i, 0.01 * i, 1, 2e-4, sd[i]) for i in range(n))
    series = "# fix flow/stats st: raw series\n# step strain steady v_mu v_Phi v_filmmean v_filmsd\n" + rows + "\n"
    cols = {"mu": "v_mu", "phi": "v_Phi", "film": "v_filmmean", "film_sd": "v_filmsd"}
    (tmp_path / "s.txt").write_text(series)
    q = n // 4
    assert hypotheses.film_drift(str(tmp_path / "s.txt"), cols) == pytest.approx(np.mean(sd[-q:]) - np.mean(sd[:q]))
    assert hypotheses.film_drift(str(tmp_path / "none.txt"), cols) is None
    grid = {"mode": "checkpoint", "columns": dict(cols, nb="v_nb", vbridge="v_vbridge", film_max="v_filmmax"),
            "points": [{"I": 0.1, "Pstar": 2.0, "tag": "I0.1_P2_mig", "migration": "yes", "film": 3.5e-3}]}
    (tmp_path / "grid.json").write_text(json.dumps(grid))
    write_point(tmp_path / "I0.1_P2_mig", 0.44, 0.003, 4.0, series=series,
                extra={"v_filmmean": (3.5e-4, 1e-5), "v_filmsd": (2e-4, 1e-5), "v_filmmax": (2e-3, 1e-4),
                       "v_vbridge": (1.0e-3, 1e-5)})
    recs = hypotheses.clue_points(str(tmp_path / "grid.json"), str(tmp_path))
    fixed = [{"Pstar_target": 2.0, "I_target": 0.1, "mu": 0.43, "phi": 0.595, "nb": 7.0}]
    t = hypotheses.clue2_inc(recs, fixed)
    line = [l for l in t.splitlines() if l.startswith("I0.1_P2_mig")][0]
    # film share 0.1 of the start, mean bridge 1e-3 / (3.5e-3 / 3.5) = 1.00 V, mu* - fixed +0.0100
    assert "0.100" in line and "1.00" in line and "+0.0100" in line and "(unfinished)" not in line


def test_cost_estimates_from_the_campaigns_model():
    rows, _ = campaign.load(os.path.join(FLOW, "campaign.json"), os.path.join(FLOW, "results", "campaign"))
    model = campaign.cost_model(rows)
    est = {r["tag"]: r for r in hypotheses.cost_rows(os.path.join(FLOW, "clue4.json"), model, {"willett": 2.0})}
    w, s = est["I0.003_P2_willett"], est["I0.003_P2_spread"]
    # the same point, one with a measured factor of 2 on the CPU per strain
    assert w["cps"] == pytest.approx(2 * s["cps"]) and s["factor"] is None and w["factor"] == 2.0
    # steady strain between the grid's bounds, CPU = per strain x (steady + discard)
    assert 1.0 <= s["steady"] <= 3.0 and s["cpu_s"] == pytest.approx(s["cps"] * (s["steady"] + 0.5))
    assert s["cpu_max_s"] == pytest.approx(s["cps"] * 3.5)
    assert s["mu_err"] <= 0.005 + 1e-12 or not s["reached"]
    assert "Total:" in hypotheses.cost_inc(list(est.values()))


def test_films_across_y_from_the_steady_blocks(tmp_path):
    head = ("# Chunk-averaged data for fix filmp and group all\n# Timestep Number-of-chunks Total-count\n"
            "# Chunk Coord1 Ncount density/number c_filmv\n")
    # a block before the steady window (ignored), then two steady ones: films 1, 2, 3 (x 1e-4) over the
    # bins, thicker where denser
    early = "100 3 30\n  1 0.17 10 1.0 9e-4\n  2 0.5 10 1.0 1e-4\n  3 0.83 10 1.0 1e-4\n"
    late = "".join("%d 3 30\n  1 0.17 10 1.0 1e-4\n  2 0.5 10 1.1 2e-4\n  3 0.83 10 1.2 3e-4\n" % s for s in (200, 300))
    (tmp_path / "film.chunk").write_text(head + early + late)
    spread, corr = hypotheses.film_across_y(str(tmp_path / "film.chunk"), 200)
    assert spread == pytest.approx(1.0) and corr == pytest.approx(1.0)
    spread0, _ = hypotheses.film_across_y(str(tmp_path / "film.chunk"), 0)
    means = np.array([11e-4, 5e-4, 7e-4]) / 3  # the three blocks' films per bin, averaged
    assert spread0 == pytest.approx(np.ptp(means) / np.mean(means))
    assert hypotheses.film_across_y(str(tmp_path / "film.chunk"), 400) is None
    assert hypotheses.film_across_y(str(tmp_path / "missing.chunk"), 0) is None


def test_a_point_still_in_its_transient_has_no_values(tmp_path):
    # fix flow/stats writes zeros until its first steady sample: the tables must show "--", not mu* = 0
    grid = {"mode": "checkpoint", "columns": {"mu": "v_mu", "phi": "v_Phi", "nb": "v_nb"},
            "points": [{"I": 0.01, "Pstar": 2.0, "tag": "I0.01_P2_x"}]}
    (tmp_path / "grid.json").write_text(json.dumps(grid))
    write_point(tmp_path / "I0.01_P2_x", 0.0, 0.0, 0.3, done=False)
    st = tmp_path / "I0.01_P2_x" / "stats.txt"
    st.write_text(st.read_text().replace("steady 80", "steady 0"))
    rec, = hypotheses.clue_points(str(tmp_path / "grid.json"), str(tmp_path))
    assert "mu" not in rec and "phi" not in rec
    assert "I0.01_P2_x (unfinished)" in hypotheses.clue2_inc([rec], [])


def test_report_regenerates_the_committed_tables(tmp_path):
    """The tables of doc/hypotheses.rst and shear_cell.csv are those of the committed results (the page's
    one command, run again, changes none of them)."""
    busy = sweep.running_sweeps(os.path.join(ROOT, "examples"))
    if busy:
        pytest.skip("sweeps running in %s: their results change under the report" % ", ".join(busy))
    doc = os.path.join(ROOT, "doc")
    cell_csv = os.path.join(ROOT, "examples", "shear_cell", "results", "shear_cell.csv")
    with open(os.devnull, "w") as quiet:
        hypotheses.report(doc=str(tmp_path), stream=quiet, cell_csv=str(tmp_path / "shear_cell.csv"))
    names = sorted(f for f in os.listdir(tmp_path) if f.endswith(".inc"))
    assert names == ["hypotheses_annular.inc", "hypotheses_cell.inc", "hypotheses_clue2.inc", "hypotheses_clue4.inc",
                     "hypotheses_cost.inc"]
    for name in names + ["shear_cell.csv"]:
        committed = os.path.join(doc, name) if name.endswith(".inc") else cell_csv
        with open(committed) as a, open(tmp_path / name) as b:
            assert b.read() == a.read(), "%s differs from a fresh report: run python3 -m granular_wet.hypotheses report" % name
    assert os.path.getsize(tmp_path / "hypotheses.png") > 10000
