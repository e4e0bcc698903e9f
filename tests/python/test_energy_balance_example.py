# GRANULAR_WET (GPL-2.0): examples/stability/in.energy_balance with the real LAMMPS and plugin, short:
# the balance it prints closes (doc/stability.rst, "Energy balance of a sheared packing"), dry and wet.
import os
import re
import subprocess

import pytest

from test_fix_vs_python import LMP, PLUGIN, ROOT
from test_flow_point import env

EXAMPLE = os.path.join(ROOT, "examples", "stability", "in.energy_balance")
needs_lammps = pytest.mark.skipif(LMP is None or PLUGIN is None, reason="needs lmp and the plugin (build first)")


@needs_lammps
@pytest.mark.parametrize("coeffs", ["", "gamma 20 volume 1e-3"])
def test_energy_balance_example_closes(tmp_path, coeffs):
    # 0.2 time units at dt = 1e-4 after the warm-up: 2000 steps
    subprocess.run([LMP, "-in", EXAMPLE, "-var", "plugin", PLUGIN, "-var", "coeffs", coeffs, "-var", "dt", "1e-4",
                    "-var", "time", "0.2", "-log", "log.lammps", "-echo", "none", "-screen", "none"],
                   cwd=tmp_path, env=env(), check=True, timeout=300)
    text = (tmp_path / "log.lammps").read_text()
    m = re.search(r"energy balance: work (\S+) = stored (\S+) \+ dissipated (\S+); residual (\S+) of the work, "
                  r"(\S+) of the dissipated energy", text)
    assert m, text[-2000:]
    work, stored, lost, rel_work, rel_lost = (float(x) for x in m.groups())
    assert work > 0 and lost > 0
    assert work == pytest.approx(stored + lost, rel=1e-3)
    assert abs(rel_lost) < 1e-3
