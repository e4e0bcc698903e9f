# GRANULAR_WET (GPL-2.0): flow-curve tables (atomic CSV), reduction of logs, plots, command line.
import json
import os
import subprocess
import sys

import numpy as np
import pytest

from granular_wet import flowcurve, paperdata, plots

from synthetic import ar1

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.join(HERE, "data")
PYTHON = "/usr/bin/python3" if os.path.exists("/usr/bin/python3") else sys.executable
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def test_atomic_write_keeps_old_content_on_failure(tmp_path):
    p = tmp_path / "t.csv"
    flowcurve.atomic_write_text(p, "old\n")
    with pytest.raises(TypeError):
        flowcurve.atomic_write_text(p, 12345)  # write() fails after the temp file exists
    assert p.read_text() == "old\n"
    assert [f.name for f in tmp_path.iterdir()] == ["t.csv"]  # no temp file left behind
    flowcurve.atomic_write_text(p, "new\n")
    assert p.read_text() == "new\n"


def test_table_round_trip(tmp_path):
    rows = [
        {"I": 0.01, "Pstar": 3.0, "mu": 0.31, "mu_err": 0.004, "phi": 0.6, "phi_err": 0.001, "tag": "b",
         "mu_plateau": True},
        {"I": 0.001, "Pstar": 3.0, "mu": 0.29, "mu_err": 0.003, "phi": 0.605, "phi_err": 0.001, "tag": "a",
         "mu_plateau": False},
        {"I": 0.001, "Pstar": 2.0, "mu": 0.36, "mu_err": float("nan"), "phi": 0.597, "tag": "c"},
    ]
    p = tmp_path / "fc.csv"
    flowcurve.write_table(p, rows)
    header = p.read_text().splitlines()[0].split(",")
    assert header[:6] == flowcurve.FLOW_COLUMNS
    back = flowcurve.read_table(p)
    assert [r["tag"] for r in back] == ["c", "a", "b"]  # sorted by (P*, I)
    assert back[1]["mu"] == 0.29 and back[1]["mu_plateau"] == 0.0 and back[2]["mu_plateau"] == 1.0
    assert back[0]["mu_err"] is None and back[0]["phi_err"] is None  # nan and missing -> empty


def test_reduce_columns_uses_common_start():
    n = 8192
    t = np.arange(n)
    mu = 0.3 + 0.2 * np.exp(-t / 50.0) + 0.01 * ar1(0.5, n, 1)
    phi = 0.6 - 0.05 * np.exp(-t / 400.0) + 0.001 * ar1(0.5, n, 2)  # slower transient
    r = flowcurve.reduce_columns({"v_mu": mu, "v_phi": phi}, {"mu": "v_mu", "phi": "v_phi"})
    assert r["start"] > 1000  # set by phi's slower transient, used for mu too
    assert abs(r["mu"] - 0.3) < 4 * r["mu_err"] and abs(r["phi"] - 0.6) < 4 * r["phi_err"]
    assert r["mu_plateau"] and r["phi_plateau"] and r["n_samples"] == n - r["start"]
    with pytest.raises(KeyError, match="v_nope"):
        flowcurve.reduce_columns({"v_mu": mu}, {"mu": "v_nope"})


def test_point_from_real_partial_log():
    r = flowcurve.point_from_log(os.path.join(DATA, "log.partial"), {"p": "Pyy"}, run="last", discard=0)
    assert r["partial"] is True and r["n_samples"] == 5
    assert r["p"] == pytest.approx(np.mean([0.36436208, 0.24836413, 0.24836413, 0.24836413, 0.48276066]))


def test_error_vs_cost_decreases():
    x = ar1(0.9, 2 ** 15, 4)
    cost = np.cumsum(np.full(x.size, 0.01))  # 10 ms of CPU per sample
    c, e, p = flowcurve.error_vs_cost(x, cost, n_points=8, progress=False)
    assert c[-1] == pytest.approx(cost[-1])
    assert p[-1]
    # once on the plateau, error ~ cost^-1/2 (within the noise of the estimate)
    k = np.nonzero(p)[0][0]
    assert e[-1] == pytest.approx(e[k] * np.sqrt(c[k] / c[-1]), rel=0.5)


def test_paperdata():
    (pt,) = paperdata.points(Pstar=2, kind="experiment")
    assert pt["mu"] == 0.340 and pt["phi"] == 0.595 and pt["I"] == 1e-3
    assert len(paperdata.points(Pstar=3)) == 2 and paperdata.DRY_MU_QUASISTATIC == 0.25


def _is_png(path):
    with open(path, "rb") as f:
        return f.read(8) == PNG_MAGIC and os.path.getsize(path) > 2000


def test_plots(tmp_path):
    rows = [{"I": i, "Pstar": p, "mu": 0.3 + i, "mu_err": 0.01, "phi": 0.6 - i, "phi_err": 0.002}
            for p in (2.0, 3.0) for i in (1e-3, 1e-2, 1e-1)]
    assert _is_png(plots.plot_flow_curves(rows, str(tmp_path / "fc.png")))
    s = np.linspace(0, 10, 200)
    assert _is_png(plots.plot_time_series(s, {"sigma11": np.cos(s), "sigma22": 1 + 0 * s,
                                              "sigma12": 0.3 + 0 * s, "Phi": 0.6 + 0 * s},
                                          str(tmp_path / "ts.png")))
    from granular_wet import logs
    y, v, e = logs.read_ave_chunk_profile(os.path.join(DATA, "vprofile.chunk"), "vx")
    assert _is_png(plots.plot_velocity_profile(y, v, str(tmp_path / "vp.png"), err=e))
    assert _is_png(plots.plot_error_vs_cost([1, 2, 4], [0.1, 0.07, 0.05], str(tmp_path / "ec.png"),
                                            plateau=[False, True, True]))
    assert sorted(f.name for f in tmp_path.iterdir()) == ["ec.png", "fc.png", "ts.png", "vp.png"]


def _cli(*args):
    env = dict(os.environ, PYTHONPATH=os.path.join(os.path.dirname(os.path.dirname(HERE)), "python"))
    return subprocess.run([PYTHON, "-m", "granular_wet"] + list(args), env=env, stdout=subprocess.PIPE,
                          stderr=subprocess.PIPE, timeout=120, check=True).stdout.decode()


def test_command_line(tmp_path):
    out = json.loads(_cli("reduce", os.path.join(DATA, "log.two_runs"), "--run", "0",
                          "--columns", "mu=v_mu", "--discard", "0", "--json"))
    assert out["n_samples"] == 9 and out["partial"] is False
    mu = [-0.027202407, 0.34200716, -0.015861109, 0.14097523, 0.11774275, 0.45583381, 0.18419302,
          0.014871321, 0.091563424]
    assert out["mu"] == pytest.approx(np.mean(mu))
    text = _cli("rheometer", "--cell", "A1", "--T", "0.01", "--Fn", "5", "--omega", "0.1", "--H", "0.01",
                "--a", "5e-4", "--rho", "1050", "--Gamma", "0.047")
    assert "P* 3.40241" in text and "I 0.000192022" in text
    png = str(tmp_path / "p.png")
    _cli("profile", os.path.join(DATA, "vprofile.chunk"), "--out", png)
    assert _is_png(png)
