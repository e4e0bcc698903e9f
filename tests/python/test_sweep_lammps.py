# GRANULAR_WET (GPL-2.0): the sweep runner with the real LAMMPS and mpirun (stock styles only).
import csv
import glob
import json
import math
import os
import shutil
import subprocess
import sys

import pytest

from granular_wet import logs

HERE = os.path.dirname(os.path.abspath(__file__))
PYTHON = "/usr/bin/python3" if os.path.exists("/usr/bin/python3") else sys.executable


def find_lmp():
    """$GRANULAR_WET_LMP, then lmp on PATH (ctest puts LAMMPS's bin there), then the set-up cache."""
    cands = [os.environ.get("GRANULAR_WET_LMP"), shutil.which("lmp")]
    cands += sorted(glob.glob(os.path.expanduser("~/.cache/granular_wet/lammps-*/install/bin/lmp")))
    for c in cands:
        if c and os.access(c, os.X_OK):
            return c
    return None


LMP = find_lmp()
MPIRUN = shutil.which("mpirun")


@pytest.mark.skipif(LMP is None, reason="no LAMMPS executable found (set GRANULAR_WET_LMP)")
def test_real_lammps_sweep(tmp_path):
    grid = {"I": [0.01, 0.1], "Pstar": [2], "columns": {"mu": "v_mu", "phi": "v_phi"}}
    (tmp_path / "grid.json").write_text(json.dumps(grid))
    env = dict(os.environ)
    env["PYTHONPATH"] = os.path.join(os.path.dirname(os.path.dirname(HERE)), "python")
    lib = os.path.join(os.path.dirname(os.path.dirname(LMP)), "lib")
    if os.path.isdir(lib):  # the installed lmp has no rpath to liblammps
        env["LD_LIBRARY_PATH"] = lib + os.pathsep + env.get("LD_LIBRARY_PATH", "")
    env.setdefault("OMPI_MCA_rmaps_base_oversubscribe", "1")
    np_ = 2 if MPIRUN else 0
    cmd = [PYTHON, "-m", "granular_wet.sweep", "--grid", str(tmp_path / "grid.json"),
           "--input", os.path.join(HERE, "data", "in.sweep_box"), "--np", str(np_),
           "--out", str(tmp_path / "out"), "--lmp", LMP]
    r = subprocess.run(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=600)
    text = r.stdout.decode()
    assert r.returncode == 0, text
    with open(tmp_path / "out" / "flowcurve.csv") as f:
        rows = {row["tag"]: row for row in csv.DictReader(f)}
    assert sorted(rows) == ["I0.01_P2", "I0.1_P2"]
    # 200 grains of 0.5 mm in a 4 mm cube (the box does not change): Phi = 200 pi/6 a^3 / L^3 exactly
    phi = 200 * math.pi / 6 * 0.0005 ** 3 / 0.004 ** 3
    for tag, row in rows.items():
        assert float(row["phi"]) == pytest.approx(phi, rel=1e-6) and float(row["phi_err"]) == 0.0
        assert math.isfinite(float(row["mu"])) and float(row["mu_err"]) > 0
        runs = logs.read_log(str(tmp_path / "out" / tag / "log.lammps"))
        # two runs; the last (600 steps, thermo 5: 121 rows) is the one reduced
        assert [len(x) for x in runs] == [41, 121] and not runs[-1].partial
        assert runs[-1].nprocs == max(np_, 1)
        assert int(float(row["start"])) + int(float(row["n_samples"])) == 121
        assert "done %s" % tag in (tmp_path / "out" / tag / "stdout.txt").read_text()
