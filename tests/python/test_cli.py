# GRANULAR_WET (GPL-2.0): the command line on bad or short input: one line on stderr saying what is
# wrong and what to do, a nonzero exit status, no traceback; and dry points shown as dry.
import json
import os
import subprocess
import sys

import numpy as np
import pytest

from granular_wet import __main__ as cli
from granular_wet import flowcurve, plots

from synthetic import ar1

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.join(HERE, "data")
PYTHON = "/usr/bin/python3" if os.path.exists("/usr/bin/python3") else sys.executable


def write_log(path, columns, rows, loop=True, runs=1):
    """A log.lammps with the default thermo layout: header after the memory line, rows, Loop time."""
    lines = ["LAMMPS (4 Feb 2025)", "units lj"]
    for k in range(runs):
        lines += ["Per MPI rank memory allocation (min/avg/max) = 11.75 | 11.75 | 11.75 Mbytes",
                  "   " + "   ".join(columns)]
        lines += ["   " + "   ".join("%.10g" % v for v in r) for r in rows]
        if loop or k < runs - 1:
            lines += ["Loop time of 0.1 on 1 procs for %d steps with 100 atoms" % len(rows), ""]
    path.write_text("\n".join(lines) + "\n")
    return str(path)


def short_log(tmp_path, n=20, **kw):
    mu = 0.5 + 0.01 * ar1(0.3, n, 5)
    rows = [(i * 100, i * 0.01, mu[i], 0.6, 10.0) for i in range(n)]
    return write_log(tmp_path / "log.lammps", ["Step", "CPU", "v_mu", "v_Phi", "v_sig"], rows, **kw)


def fails(capsys, *argv, status=2):
    """Run a command in process; it must fail with one stderr line and nothing on stdout."""
    rc = cli.main([str(a) for a in argv])
    out, err = capsys.readouterr()
    assert rc == status, (rc, out, err)
    assert err.endswith("\n") and err.count("\n") == 1 and "Traceback" not in err, err
    assert out == ""
    return err


def test_reduce_short_log_reports_what_the_data_support(tmp_path, capsys):
    log = short_log(tmp_path)
    assert cli.main(["reduce", log, "--columns", "mu=v_mu", "phi=v_Phi", "--discard", "0", "--json"]) == 0
    res = json.loads(capsys.readouterr().out)
    assert res["n_samples"] == 20 and res["mu_neff"] <= 20 and res["mu_tau_short"] and not res["mu_plateau"]
    assert res["mu_samples_needed"] > 20
    assert cli.main(["reduce", log, "--columns", "mu=v_mu", "--discard", "0"]) == 0
    line = [l for l in capsys.readouterr().out.splitlines() if l.startswith("mu ")][0]
    assert "n_eff <= 20" in line and "too short" in line
    assert "run at least %.3g times longer" % (res["mu_samples_needed"] / 20.0) in line
    assert ">= %d steady samples, has 20" % res["mu_samples_needed"] in line
    # a constant column has its exact answer: zero error, plateau, nothing more needed
    assert cli.main(["reduce", log, "--columns", "phi=v_Phi", "--discard", "0"]) == 0
    line = [l for l in capsys.readouterr().out.splitlines() if l.startswith("phi ")][0]
    assert line.split()[1:4] == ["0.6", "+-", "0"] and line.endswith("  plateau")


def test_reduce_long_log_not_flagged(tmp_path, capsys):
    n = 2 ** 13
    mu = 0.5 + 0.01 * ar1(0.5, n, 7)
    log = write_log(tmp_path / "log", ["Step", "v_mu"], [(i, mu[i]) for i in range(n)])
    assert cli.main(["reduce", log, "--columns", "mu=v_mu", "--discard", "0", "--json"]) == 0
    res = json.loads(capsys.readouterr().out)
    assert res["mu_plateau"] and not res["mu_tau_short"] and res["mu_samples_needed"] == 0
    assert res["mu_neff"] == pytest.approx(n / 3.0, rel=0.2)


def test_reduce_failures(tmp_path, capsys):
    log = short_log(tmp_path)
    err = fails(capsys, "reduce", log, "--columns", "mu=v_nope")
    assert "v_nope" in err and "it has: Step, CPU, v_mu" in err
    (tmp_path / "notes.txt").write_text("this is not\na log\n")
    assert "no thermo output" in fails(capsys, "reduce", tmp_path / "notes.txt", "--columns", "v_mu")
    (tmp_path / "empty").write_text("")
    assert "no thermo output" in fails(capsys, "reduce", tmp_path / "empty", "--columns", "v_mu")
    assert "No such file" in fails(capsys, "reduce", tmp_path / "nothere", "--columns", "v_mu")
    assert "the log has 1 run(s), indices 0..0" in fails(capsys, "reduce", log, "--run", "3", "--columns", "v_mu")
    assert "--run must be" in fails(capsys, "reduce", log, "--run", "first", "--columns", "v_mu")
    assert "leaves 1, need at least 2" in fails(capsys, "reduce", log, "--discard", "19", "--columns", "v_mu")
    assert "fraction in [0, 1)" in fails(capsys, "reduce", log, "--discard", "1.5", "--columns", "v_mu")
    assert "--discard" in fails(capsys, "reduce", log, "--discard", "half", "--columns", "v_mu")
    assert "bad column" in fails(capsys, "reduce", log, "--columns", "mu=")
    # a header but no thermo row (killed at once)
    empty_run = write_log(tmp_path / "log.norows", ["Step", "v_mu"], [], loop=False)
    assert "need at least 2" in fails(capsys, "reduce", empty_run, "--columns", "v_mu")


def test_reduce_nan_and_partial(tmp_path, capsys):
    n = 400
    mu = 0.5 + 0.01 * ar1(0.3, n, 5)
    rows = [(i, mu[i] if i % 50 else float("nan"), float("nan")) for i in range(n)]
    log = write_log(tmp_path / "log", ["Step", "v_mu", "v_bad"], rows, loop=False, runs=2)
    assert cli.main(["reduce", log, "--columns", "mu=v_mu", "--discard", "0", "--json"]) == 0
    out, err = capsys.readouterr()
    res = json.loads(out)
    assert res["partial"] and res["n_nonfinite"] == 8 and res["n_samples"] == n - 8
    assert res["mu"] == pytest.approx(np.mean([m for i, m in enumerate(mu) if i % 50]))
    assert "8 thermo rows with nan/inf" in err and "no Loop time line" in err
    err = fails(capsys, "reduce", log, "--columns", "v_bad")
    assert "0 thermo rows with finite values" in err and "v_bad 400" in err


def test_errorcost_short_log_one_line_no_traceback(tmp_path):
    log = short_log(tmp_path)
    env = dict(os.environ, PYTHONPATH=os.path.join(os.path.dirname(os.path.dirname(HERE)), "python"))
    p = subprocess.run([PYTHON, "-m", "granular_wet", "errorcost", log, "--column", "v_mu",
                        "--out", str(tmp_path / "e.png")], env=env, capture_output=True, text=True, timeout=120)
    assert p.returncode == 2 and p.stdout == "" and "Traceback" not in p.stderr
    assert p.stderr.count("\n") == 1
    assert "v_mu: 20 samples with finite values, the error against cost needs at least 64" in p.stderr
    assert not (tmp_path / "e.png").exists()


def test_errorcost_failures(tmp_path, capsys):
    log = short_log(tmp_path)
    assert "Elapsed" in fails(capsys, "errorcost", log, "--column", "v_mu", "--cost", "Elapsed")
    assert "at least 2" in fails(capsys, "errorcost", log, "--column", "v_mu", "--points", "1")
    n = 256
    rows = [(i, 0.01 * i, v) for i, v in enumerate(ar1(0.5, n, 3))]
    ok = write_log(tmp_path / "log.ok", ["Step", "CPU", "v_mu"], rows)
    assert cli.main(["errorcost", ok, "--column", "v_mu", "--out", str(tmp_path / "e.png")]) == 0
    assert os.path.getsize(tmp_path / "e.png") > 2000


def test_timeseries_and_profile_failures(tmp_path, capsys):
    log = short_log(tmp_path)
    assert "v_strain" in fails(capsys, "timeseries", log, "--strain", "v_strain", "--columns", "v_mu")
    one = write_log(tmp_path / "log1", ["Step", "v_mu"], [(0, 1.0)])
    assert "at least 2" in fails(capsys, "timeseries", one, "--strain", "Step", "--columns", "v_mu")
    chunk = os.path.join(DATA, "vprofile.chunk")
    assert "vy" in fails(capsys, "profile", chunk, "--value", "vy")
    assert "fraction in [0, 1)" in fails(capsys, "profile", chunk, "--skip", "1")
    assert "not a fix ave/chunk file" in fails(capsys, "profile", os.path.join(DATA, "ave_time.dat"))
    (tmp_path / "empty.chunk").write_text("")
    assert "empty file" in fails(capsys, "profile", tmp_path / "empty.chunk")
    assert "No such file" in fails(capsys, "profile", tmp_path / "none.chunk")


def test_rheometer_bad_values(capsys):
    args = ["rheometer", "--T", "0.01", "--omega", "0.1", "--H", "0.01", "--a", "5e-4", "--rho", "1050",
            "--Gamma", "0.047"]
    assert "--Fn" in fails(capsys, *(args + ["--Fn", "0"]))
    assert "not a number" in fails(capsys, *(args + ["--Fn", "five"]))


def test_internal_error_is_one_line(monkeypatch, capsys):
    def boom(a):
        raise ZeroDivisionError("division by zero")
    monkeypatch.setattr(cli, "cmd_rheometer", boom)
    err = fails(capsys, "rheometer", "--T", "1", "--Fn", "1", "--omega", "1", "--H", "1", "--a", "1",
                "--rho", "1", "--Gamma", "1", status=3)
    assert "internal error: ZeroDivisionError" in err and "GRANULAR_WET_TRACEBACK=1" in err


# ---------------------------------------------------------------- flow-curve tables and dry points

def test_flowplot_failures(tmp_path, capsys):
    p = tmp_path / "fc.csv"
    p.write_text("")
    assert "empty file" in fails(capsys, "flowplot", p, "--out", tmp_path / "a.png")
    p.write_text("I,Pstar,mu,mu_err,phi,phi_err\n")
    assert "header line only" in fails(capsys, "flowplot", p, "--out", tmp_path / "a.png")
    p.write_text("I,mu\n0.001,0.3\n")
    assert "Pstar" in fails(capsys, "flowplot", p, "--out", tmp_path / "a.png")
    p.write_text("I,Pstar,mu\n0.001,wet,0.3\n")
    assert "line 2: Pstar is 'wet'" in fails(capsys, "flowplot", p, "--out", tmp_path / "a.png")
    p.write_text("I,Pstar,phi\n0.001,2,0.6\n")
    assert "mu" in fails(capsys, "flowplot", p, "--out", tmp_path / "a.png")
    p.write_text("I,Pstar,mu\n,2,\n")
    assert "nothing to plot" in fails(capsys, "flowplot", p, "--out", tmp_path / "a.png")
    assert "No such file" in fails(capsys, "flowplot", tmp_path / "none.csv")
    assert not list(tmp_path.glob("*.png"))


def legend_of(monkeypatch, rows, tmp_path):
    seen = {}

    def save(fig, path):
        seen["labels"] = [t.get_text() for t in fig.legends[0].get_texts()]    # below both panels
        return path
    monkeypatch.setattr(plots, "_save", save)
    plots.plot_flow_curves(rows, str(tmp_path / "x.png"), paper=False)
    return seen["labels"]


@pytest.mark.parametrize("dry", ["dry", "0", ""])
def test_dry_points_are_dry(tmp_path, monkeypatch, capsys, dry):
    p = tmp_path / "fc.csv"
    p.write_text("I,Pstar,mu,mu_err,phi,phi_err\n"
                 "0.01,%s,0.28,0.01,0.59,0.001\n0.001,%s,0.25,0.01,0.6,0.001\n"
                 "0.001,3,0.29,0.01,0.605,0.001\n" % (dry, dry))
    rows = flowcurve.read_table(p)
    assert [r["Pstar"] for r in rows] == ["dry", "dry", 3.0]
    assert legend_of(monkeypatch, rows, tmp_path) == ["P* = 3", "dry"]
    # written back: dry as "dry", after the wet points, sorted by I
    flowcurve.write_table(tmp_path / "back.csv", rows)
    lines = (tmp_path / "back.csv").read_text().splitlines()
    assert [l.split(",")[:2] for l in lines[1:]] == [["0.001", "3.0"], ["0.001", "dry"], ["0.01", "dry"]]
    monkeypatch.undo()
    assert cli.main(["flowplot", str(p), "--out", str(tmp_path / "fc.png")]) == 0
    assert os.path.getsize(tmp_path / "fc.png") > 2000


def test_dry_target_groups_measured_points(tmp_path, monkeypatch):
    rows = [{"I": 0.001, "Pstar": "dry", "Pstar_target": "dry", "mu": 0.25},
            {"I": 0.001, "Pstar": 2.1, "Pstar_target": 2.0, "mu": 0.36},
            {"I": 0.01, "Pstar": 1.9, "Pstar_target": 2.0, "mu": 0.38}]
    assert legend_of(monkeypatch, rows, tmp_path) == ["P* = 2", "dry"]
    assert flowcurve.pstar_label(0.0) == "dry" and flowcurve.pstar_label("dry") == "dry"
    assert flowcurve.pstar_label(2.5) == "P* = 2.5"


def test_sweep_bad_grid_is_one_line(tmp_path, capsys):
    base = ["sweep", "--input", tmp_path / "in.x", "--out", tmp_path / "out", "--dry-run", "--grid"]
    assert "No such file" in fails(capsys, *(base + [tmp_path / "none.json"]))
    (tmp_path / "g.json").write_text('{"I": [0.001]}')
    assert "needs 'points' or both 'I' and 'Pstar'" in fails(capsys, *(base + [tmp_path / "g.json"]))


def test_mixed_table_targets(tmp_path, monkeypatch):
    # a target column filled for stress-controlled points only: an empty target is no target, not dry
    p = tmp_path / "fc.csv"
    p.write_text("I,Pstar,mu,Pstar_target\n0.001,2.1,0.36,2\n0.01,2,0.38,\n0.001,0,0.25,dry\n")
    rows = flowcurve.read_table(p)
    assert [r["Pstar_target"] for r in rows] == [2.0, None, "dry"] and rows[2]["Pstar"] == "dry"
    assert legend_of(monkeypatch, rows, tmp_path) == ["P* = 2", "dry"]
    flowcurve.write_table(tmp_path / "back.csv", rows)
    back = (tmp_path / "back.csv").read_text().splitlines()
    assert back[0].split(",")[:2] == ["I", "Pstar"] and back[-1].startswith("0.001,dry,")
    assert back[-1].endswith(",dry") and any(l.endswith(",") for l in back[1:])
