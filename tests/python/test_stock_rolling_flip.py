# GRANULAR_WET (GPL-2.0): examples/restart_history/in.stock_rolling_flip, the input of
# doc/lammps_report_rolling_history_sign.md. Two grains rolling on each other at a constant rate: the
# torque on the held grain grows smoothly with our pair, while stock pair granular's rolling spring
# reverses when the half list gives the pair to the other grain (what the report and doc/validation.rst
# state; if a LAMMPS version keeps the sign, the stock half of this test fails and those texts are due
# for an update).
import os
import subprocess

import numpy as np
import pytest

from test_fix_vs_python import LMP, PLUGIN, ROOT
from test_flow_point import env

EXAMPLE = os.path.join(ROOT, "examples", "restart_history", "in.stock_rolling_flip")
needs_lammps = pytest.mark.skipif(LMP is None or PLUGIN is None, reason="needs lmp and the plugin (build first)")


def torque(tmp_path, style):
    subprocess.run([LMP, "-in", EXAMPLE, "-var", "style", style, "-var", "plugin", PLUGIN, "-log", "none",
                    "-screen", "none"], cwd=tmp_path, env=env(), check=True, timeout=300)
    return np.loadtxt(tmp_path / ("tz.%s.txt" % style))[:, 1]


@needs_lammps
def test_rolling_torque_smooth_with_ours_reversed_with_stock(tmp_path):
    ours, stock = torque(tmp_path, "ours"), torque(tmp_path, "stock")
    assert len(ours) == len(stock) == 100001
    # after the first steps (the tangential spring reaching its sliding limit) ours changes by the
    # rolling spring's loading rate, the same at every step: no jump
    d = np.diff(ours[100:])
    assert d.min() > 0 and d.max() < 2 * np.median(d)
    assert ours[-1] > 1.5 * ours[10000]
    # the two agree until the pair first changes hands, then stock's rolling part changes sign
    jump = int(np.argmax(np.abs(np.diff(stock[100:])))) + 100
    assert np.allclose(ours[: jump + 1], stock[: jump + 1], rtol=1e-4, atol=1e-6)
    before, after = stock[jump], stock[jump + 1]
    assert after < 0.2 * before and ours[jump + 1] == pytest.approx(before, rel=1e-3)
    # tangential part t and rolling part r: t + r before, t - r after; t is the torque once the
    # tangential spring slides, before the rolling spring has loaded
    assert (before + after) / 2 == pytest.approx(ours[150], rel=0.05)
