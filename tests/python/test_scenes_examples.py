# GRANULAR_WET (GPL-2.0): the scenes beyond the shear box, short, with the real LAMMPS and plugin
# (doc/examples_scenes.rst): examples/wet_pour/in.wet_pour (fix pour, fix wall/gran, neighbor multi, a floor of
# frozen grains) and examples/wet_drum/in.wet_drum (a ring of glued grains turned by fix move rotate).
import math
import os
import re
import shutil
import subprocess

import numpy as np
import pytest

from granular_wet import scenes
from test_fix_vs_python import LMP, PLUGIN, ROOT
from test_flow_point import env

POUR = os.path.join(ROOT, "examples", "wet_pour", "in.wet_pour")
DRUM = os.path.join(ROOT, "examples", "wet_drum", "in.wet_drum")
needs_lammps = pytest.mark.skipif(LMP is None or PLUGIN is None, reason="needs lmp and the plugin (build first)")

# a column 4 wide and 6 high (N = 53) on a floor 16 long, 2 thick
SMALL_POUR = {"W0": "4", "H0": "6", "Ly": "2", "Lx": "16", "t_pour": "12", "t_wet": "0.5", "t_collapse": "4"}


def lmp(script, cwd, **var):
    cmd = [LMP, "-in", script, "-var", "plugin", PLUGIN, "-log", "log.lammps", "-echo", "none", "-screen", "none"]
    for k, v in var.items():
        cmd += ["-var", k, v]
    subprocess.run(cmd, cwd=cwd, env=env(), check=True, timeout=300)
    return (cwd / "log.lammps").read_text()


@pytest.fixture(scope="module")
def column(tmp_path_factory):
    """The short dry pour and collapse; its column (restart file) is reused by the wet collapse."""
    d = tmp_path_factory.mktemp("pour_dry")
    log = lmp(POUR, d, **SMALL_POUR)
    return d, log


@needs_lammps
def test_pour_fills_the_column_and_the_dry_column_spreads(column):
    d, log = column
    assert "fix pour inserted" not in log                      # all N grains were poured
    assert "WARNING: Pair wet/hertz/mindlin" not in log        # dt is below 1/20 of the contact time
    n = round(4 * 6 * 2 * 0.6 / (math.pi / 6 * 1.04))
    f = scenes.read_dump(str(d / "final.dump"))[-1]
    assert len(f["x"]) == n
    # nothing fell through the floor of frozen grains (centres at z = 0, spacing 1: a grain of radius 0.4 in a
    # hollow has its centre at z = 0.557) or out of the back wall at x = 0
    assert f["z"].min() > 0.55 and (f["x"] - f["radius"]).min() > -0.05
    front = scenes.heap_front(f["x"], f["z"] + f["radius"], 0.5)
    assert front > 4.0 + 2.0                                   # the gate at x = 4 is gone: the column spread
    assert re.search(r"collapse: Bo dry N %d front" % n, log)


@needs_lammps
def test_wet_column_spreads_less_than_the_dry_one(column, tmp_path):
    d, _ = column
    shutil.copy(d / "column.restart", tmp_path / "column.restart")    # the same poured column, wetted
    log = lmp(POUR, tmp_path, Bo="20", **SMALL_POUR)
    assert "Reading restart file" in log and "Created orthogonal box" not in log    # no second pour
    dry = scenes.read_dump(str(d / "final.dump"))[-1]
    wet = scenes.read_dump(str(tmp_path / "final.dump"))[-1]
    np.testing.assert_array_equal(np.sort(dry["radius"]), np.sort(wet["radius"]))    # same grains
    front = {k: scenes.heap_front(f["x"], f["z"] + f["radius"], 0.5) for k, f in (("dry", dry), ("wet", wet))}
    # bridges of F0 = 20 m g hold the small column (a cohesive height of many diameters): it spreads by less
    # than half the dry column's spreading beyond the gate at x = 4
    assert front["wet"] - 4.0 < 0.5 * (front["dry"] - 4.0)


@needs_lammps
def test_drum_lifts_the_bed_towards_plus_x(tmp_path):
    # R = 4 (fill 0.5: 55 grains), one rate Fr = 0.05, turned by 0.6 + 0.3 rad
    log = lmp(DRUM, tmp_path, R="4", Ly="2", t_fill="25", rates="0.05", transient="0.3", measure="0.3",
              every="0.1")
    assert "WARNING: Pair wet/hertz/mindlin" not in log
    fr, om = scenes.drum_rates(str(tmp_path / "log.lammps"))[0]
    assert fr == 0.05 and om == pytest.approx(math.sqrt(0.05 / 4), rel=1e-5)
    frames = scenes.read_dump(str(tmp_path / "drum_1.dump"))
    assert len(frames) >= 3
    angles = []
    for f in frames:
        assert np.hypot(f["x"], f["z"]).max() < 4.0              # inside the ring of wall grains
        a, b, beta, _ = scenes.drum_surface(f["x"], f["z"] + f["radius"], 4.0)
        angles.append(beta)
    # the wall grains turn about -y: the bed is carried up on the +x side, the surface rises towards +x
    assert min(angles) > 10.0, angles
    # and the grains near the wall move with it: at the bottom, towards +x
    f = frames[-1]
    near = (np.hypot(f["x"], f["z"]) > 2.8) & (f["z"] < -2.5)
    assert near.sum() >= 3 and f["vx"][near].mean() > 0.3 * om * 4.0


ROTATING_REGION = """
plugin load {plugin}
units lj
atom_style sphere
atom_modify map array
boundary f p f
comm_modify vel yes
region box block -6 6 0 2 -6 6 units box
create_box 1 box
create_atoms 1 single 0 1 -4.5 units box
set atom 1 diameter 1.0 density 1.0
pair_style wet/hertz/mindlin
pair_coeff * * 1e4 0.3 0.09 0.2 gamma 0.2 volume 1e-3
timestep 5e-4
fix grav all gravity 1.0 vector 0 0 -1
variable theta equal {omega}*time
region drum cylinder y 0 0 5 INF INF side in rotate v_theta 0 0 0 0 -1 0 units box
fix wall all wall/gran/region granular hertz/material 1e4 0.3598 0.3 tangential mindlin NULL 1.0 0.5 damping tsuji region drum
fix nve all nve/sphere
run 4000
print "grain: $(vx[1]) $(z[1])"
"""


@needs_lammps
@pytest.mark.parametrize("omega", [0.0, 0.2])
def test_rotating_region_drives_the_fix_wall_gran_region_contact(tmp_path, omega):
    # a grain at the bottom of a cylinder region of radius 5 turning about -y: the wall under it moves along +x
    # at omega R = 1 and drags it through the fix's tangential (Mindlin) contact; a region at rest does not
    (tmp_path / "in.region").write_text(ROTATING_REGION.format(plugin=PLUGIN, omega=omega))
    log = lmp(str(tmp_path / "in.region"), tmp_path)
    vx, z = (float(v) for v in re.search(r"^grain: (\S+) (\S+)", log, re.M).groups())
    assert z < -4.4                                            # on the wall
    if omega == 0.0:
        assert abs(vx) < 1e-6
    else:
        assert vx > 0.05 * omega * 5.0
