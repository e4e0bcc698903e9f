# GRANULAR_WET (GPL-2.0): python -m granular_wet compare, the one comparison of two folders of points.
import json
import math
import os

import pytest

from granular_wet import __main__ as cli
from granular_wet import compare


def finished(folder, **values):
    """A finished point: done.txt and result.json with value, value_err for each keyword (a pair)."""
    os.makedirs(folder)
    r = {"steady_strain": values.pop("strain", 5.0)}
    for k, (v, e) in values.items():
        r[k], r[k + "_err"] = v, e
    with open(os.path.join(folder, "result.json"), "w") as f:
        json.dump({"result": r}, f)
    open(os.path.join(folder, "done.txt"), "w").close()


def paused(folder, mu, phi, strain=2.0, samples=100, steady=80):
    """A point paused at a checkpoint: stats.txt as fix flow/stats writes it."""
    os.makedirs(folder)
    with open(os.path.join(folder, "stats.txt"), "w") as f:
        f.write("# fix flow/stats st: steady-state estimates\n")
        f.write("# step 10 wall 1 strain %g samples %d steady %d steady_from_step 2 nevery 1\n" % (strain, samples, steady))
        f.write("# quantity n mean error rel_error\n")
        f.write("v_mu %d %r %r 0\nv_Phi %d %r %r 0\nv_Z 0 0 0 0\n" % (steady, mu[0], mu[1], steady, phi[0], phi[1]))


def test_same_tags_and_the_combined_error(tmp_path):
    here, ref = tmp_path / "new", tmp_path / "old"
    finished(str(here / "A"), mu=(0.40, 0.003), phi=(0.60, 0.001), nb=(7.1, 0.004))
    finished(str(ref / "A"), mu=(0.39, 0.004), phi=(0.60, 0.001), v_nb=(7.0, 0.003))
    finished(str(here / "B"), mu=(0.3, 0.01))  # not in ref: left out
    r = {row[2]: row for row in compare.rows(str(here), str(ref))}
    assert sorted(r) == ["mu", "nb", "phi"]
    assert r["mu"][8] == pytest.approx(0.01)
    assert r["mu"][9] == pytest.approx(0.01 / 0.005)
    assert r["nb"][6] == 7.0 and r["nb"][9] == pytest.approx(0.1 / 0.005)  # the stats column name v_nb


def test_pairs_look_in_the_folder_first_and_paused_points(tmp_path):
    here, ref = tmp_path / "new", tmp_path / "old"
    finished(str(here / "roll"), mu=(0.36, 0.002), phi=(0.597, 0.0003))
    paused(str(here / "roll_stock"), mu=(0.35, 0.002), phi=(0.598, 0.0004))
    finished(str(ref / "roll_stock"), mu=(0.0, 1.0), phi=(0.0, 1.0))  # shadowed by the folder's own point
    finished(str(ref / "dry"), mu=(0.33, 0.001), phi=(0.601, 0.0002))
    rows = compare.rows(str(here), str(ref), [("roll", "roll_stock"), ("roll_stock", "dry"), ("roll", "none")])
    mu = [r for r in rows if r[2] == "mu"]
    assert mu[0][6] == 0.35 and mu[0][8] == pytest.approx(0.01)
    assert mu[1][3] == pytest.approx(-2.0 * 80 / 100)  # a paused point's steady strain, negative
    assert rows[-1][2] is None  # no such point: one row saying so
    assert "no estimates yet" in compare.table(rows)


def test_command_line(tmp_path, capsys):
    here, ref = tmp_path / "new", tmp_path / "old"
    finished(str(here / "A"), mu=(0.40, 0.003), phi=(0.60, 0.001))
    finished(str(ref / "A"), mu=(0.39, 0.004), phi=(0.60, 0.001))
    assert cli.main(["compare", str(here), str(ref), "--quantities", "mu"]) == 0
    out = capsys.readouterr().out.splitlines()
    assert len(out) == 2 and out[1].split()[:3] == ["A", "A", "mu"] and math.isclose(float(out[1].split()[-1]), 2.0)
    assert cli.main(["compare", str(here), str(tmp_path / "nothing")]) == cli.EXIT_INPUT
    assert cli.main(["compare", str(here), str(ref), "--pairs", "A"]) != 0
