# GRANULAR_WET (GPL-2.0): readers of real LAMMPS output (tests/python/data, see README.md there).
import os

import numpy as np
import pytest

from granular_wet import logs

DATA = os.path.join(os.path.dirname(__file__), "data")


def test_two_runs_with_warning():
    runs = logs.read_log(os.path.join(DATA, "log.two_runs"))
    assert len(runs) == 2
    r0, r1 = runs
    assert r0.columns == ["Step", "Atoms", "KinEng", "Pxy", "Pyy", "v_mu"]
    assert r1.columns == ["Step", "Time", "Atoms", "KinEng", "Pyy", "Press"]
    assert not r0.partial and not r1.partial
    # run 400 steps, thermo 50 -> 9 rows; the WARNING line between steps 150 and 200 is not a row
    assert list(r0["Step"]) == list(range(0, 401, 50))
    assert len(r0.warnings) == 1 and "Lost atoms" in r0.warnings[0]
    assert r0["Atoms"][3] == 120 and r0["Atoms"][4] == 118
    assert r0["v_mu"][1] == pytest.approx(0.34200716)
    # mu = -pxy/pyy, computed by LAMMPS, agrees with the columns read
    np.testing.assert_allclose(r0["v_mu"], -r0["Pxy"] / r0["Pyy"], rtol=1e-6)
    assert list(r1["Step"]) == list(range(400, 701, 50))
    np.testing.assert_allclose(r1["Time"], r1["Step"] * 2e-6)
    assert r0.nsteps == 400 and r1.nsteps == 300 and r0.natoms == 118 and r0.nprocs == 1
    assert r0.loop_time == pytest.approx(0.00200203)


def test_partial_last_run_is_kept_and_flagged():
    runs = logs.read_log(os.path.join(DATA, "log.partial"))
    assert len(runs) == 2
    assert not runs[0].partial
    assert runs[1].partial and runs[1].loop_time is None
    # rows 400..600 are complete; the row of step 650 was cut mid-line and is dropped
    assert list(runs[1]["Step"]) == [400, 450, 500, 550, 600]
    assert runs[1]["Press"][-1] == pytest.approx(0.86043945)


def test_concat_runs_drops_repeated_step():
    runs = logs.read_log(os.path.join(DATA, "log.two_runs"))
    t = logs.concat_runs(runs)
    assert sorted(t) == ["Atoms", "KinEng", "Pyy", "Step"]  # columns common to both runs
    assert list(t["Step"]) == list(range(0, 701, 50))


def test_generic_thermo_text():
    # hand-written: default thermo style, a run killed after an ERROR, a fix print line inside
    text = (
        "LAMMPS (4 Feb 2025)\n"
        "Per MPI rank memory allocation (min/avg/max) = 3 | 3 | 3 Mbytes\n"
        "   Step          Temp          E_pair         E_mol          TotEng         Press     \n"
        "         0   1.44          -6.7733681      0             -4.6218056     -5.0244179    \n"
        "step 50 written by fix print\n"
        "        50   nan           -6.7           0             -4.6            -nan\n"
        "Loop time of 0.1 on 4 procs for 50 steps with 4000 atoms\n"
        "Per MPI rank memory allocation (min/avg/max) = 3 | 3 | 3 Mbytes\n"
        "WARNING: Inconsistent image flags (src/domain.cpp:1051)\n"
        "   Elapsed       Temp     \n"
        "        50   1.0\n"
        "ERROR: Lost atoms: original 4000 current 3999 (src/thermo.cpp:488)\n"
    )
    runs = logs.parse_log(text)
    assert [len(r) for r in runs] == [2, 1]
    assert not runs[0].partial and runs[1].partial
    assert np.isnan(runs[0]["Temp"][1]) and np.isnan(runs[0]["Press"][1])
    assert runs[0].nprocs == 4 and runs[0].natoms == 4000
    assert runs[1].columns == ["Elapsed", "Temp"]  # header found after the memory line, not by "Step"


def test_ave_time_scalar():
    f = logs.read_ave_file(os.path.join(DATA, "ave_time.dat"))
    assert not f.is_blocks
    assert f.columns == ["TimeStep", "c_thermo_temp", "c_thermo_press[2]", "c_thermo_press[4]"]
    assert list(f["TimeStep"]) == list(range(50, 701, 50))
    assert f["c_thermo_press[2]"][0] == pytest.approx(0.265207)


def test_ave_time_vector():
    f = logs.read_ave_file(os.path.join(DATA, "ave_vector.dat"))
    assert f.is_blocks
    assert f.block_columns == ["TimeStep", "Number-of-rows"] and f.columns == ["Row", "c_thermo_press"]
    assert list(f.blocks["TimeStep"]) == list(range(100, 701, 100))
    p = f["c_thermo_press"]
    assert p.shape == (7, 6)
    assert list(f["Row"][0]) == [1, 2, 3, 4, 5, 6]
    assert p[0, 1] == pytest.approx(0.24936)  # pyy at step 100, also in ave_time.dat
    s = logs.read_ave_file(os.path.join(DATA, "ave_time.dat"))
    np.testing.assert_allclose(p[:, 1], s["c_thermo_press[2]"][1::2], rtol=1e-5)


def test_ave_chunk_profile():
    f = logs.read_ave_file(os.path.join(DATA, "vprofile.chunk"))
    assert f.columns == ["Chunk", "Coord1", "Ncount", "vx"]
    assert f["vx"].shape[1] == 4
    y, vx, err = logs.read_ave_chunk_profile(os.path.join(DATA, "vprofile.chunk"), "vx")
    np.testing.assert_allclose(y, [0.0005, 0.0015, 0.0025, 0.0035])
    # the input ramps v_x from 0 to 0.2 m/s across y: the profile increases with y
    assert np.all(np.diff(vx) > 0)
    assert np.all(err > 0)


def test_ave_file_cut_mid_block(tmp_path):
    src = open(os.path.join(DATA, "ave_vector.dat")).read()
    cut = src[: src.index("700 6") + 12]  # header of the last block and part of its rows
    p = tmp_path / "cut.dat"
    p.write_text(cut)
    f = logs.read_ave_file(str(p))
    assert f["c_thermo_press"].shape == (6, 6)


def test_scalar_file_with_more_comment_lines(tmp_path):
    # three comment lines but rows as wide as the last one: a scalar table, not blocks
    p = tmp_path / "series.dat"
    p.write_text("# fix flow/stats fs: raw series\n# written by a test\n# step strain steady v_mu\n"
                 "100 0.01 0 0.5\n200 0.02 1 0.4\n300 0.03 1 0.41\n")
    f = logs.read_ave_file(str(p))
    assert not f.is_blocks and f.columns == ["step", "strain", "steady", "v_mu"]
    assert list(f["v_mu"]) == [0.5, 0.4, 0.41]


def test_log_of_the_project_example():
    """examples/wet_shear_box (plugin loaded): the thermo block and the RESULT line agree."""
    path = os.path.join(DATA, "log.wet_shear_box")
    runs = logs.read_log(path)
    assert len(runs) == 1 and not runs[0].partial
    r = runs[0]
    assert r.columns[:5] == ["Step", "v_strain", "c_sig[2]", "c_sig[4]", "v_mu"]
    assert list(r["Step"]) == list(range(0, 6001, 2000))
    # strain = gamma_dot t = 0.5 * 1e-4 * step; Phi fixed (constant volume); mu* = -sigma12/sigma22
    np.testing.assert_allclose(r["v_strain"], 0.5e-4 * r["Step"], rtol=1e-6)
    assert np.ptp(r["v_phi"]) == 0.0 and 0.55 < r["v_phi"][0] < 0.65
    np.testing.assert_allclose(r["v_mu"], -r["c_sig[4]"] / r["c_sig[2]"], rtol=1e-6)
    result = [l for l in open(path) if l.startswith("RESULT")][-1].split()
    assert float(result[3]) == pytest.approx(r["v_mu"][-1], abs=1e-4)
    assert r.natoms == 1372


FLOW_STATS = """# fix flow/stats st: steady-state estimates
# step 8192 wall 0.03 strain 0.5 samples 8193 steady 8153 steady_from_step 40 nevery 1
# quantity n mean error rel_error tau_int tau_error plateau error_error error_tau block_size
v_x 8153 2.005 0.0100 0.005 15.2 2.9 1 0.0013 0.0096 256
c_p[2] 8153 1.0 0.002 0.002 3.0 0.5 0 0.0002 0.0019 4
# block transform of v_x: level block_size nblocks error error_error
# 0 1 8153 0.0025 1.9e-05
# 1 2 4076 0.0035 3.8e-05
# block transform of c_p[2]: level block_size nblocks error error_error
# 0 1 8153 0.0010 1.0e-05
"""


def test_read_flow_stats(tmp_path):
    p = tmp_path / "stats.txt"
    p.write_text(FLOW_STATS)
    f = logs.read_flow_stats(p)
    assert f.fix_id == "st" and f.names() == ["v_x", "c_p[2]"]
    assert f.header["strain"] == 0.5 and f.header["steady_from_step"] == 40
    assert f["v_x"]["mean"] == 2.005 and f["v_x"]["plateau"] and f["v_x"]["block_size"] == 256
    assert not f["c_p[2]"]["plateau"] and f["c_p[2]"]["n"] == 8153
    assert [lv["nblocks"] for lv in f.levels["v_x"]] == [8153, 4076] and len(f.levels["c_p[2]"]) == 1
    # not such a file, or a damaged line: a clear error
    p.write_text("# fix ave/time\n1 2\n")
    with pytest.raises(ValueError, match="not a fix flow/stats file"):
        logs.read_flow_stats(p)
    p.write_text(FLOW_STATS.replace("v_x 8153 2.005", "v_x 8153 two"))
    with pytest.raises(ValueError, match="bad estimate line"):
        logs.read_flow_stats(p)


def test_read_flow_series(tmp_path):
    p = tmp_path / "series.txt"
    p.write_text("# fix flow/stats st: raw series (steady = 0: discarded transient)\n# step strain steady v_x v_y\n"
                 "0 0 0 1.5 0.9\n1 0.1 1 1.6 0.8\n2 0.2 1 1.7 0.7\n")
    s = logs.read_flow_series(p)
    assert list(s["steady"]) == [False, True, True]
    assert list(s["v_y"][s["steady"]]) == [0.8, 0.7] and list(s["strain"]) == [0, 0.1, 0.2]
    p.write_text("# something else\n# a b\n1 2\n")
    with pytest.raises(ValueError, match="not a fix flow/stats series file"):
        logs.read_flow_series(p)


def test_readers_on_empty_and_cut_files(tmp_path):
    # every reader names the file and what is wrong; all raise logs.InputError (a ValueError)
    empty = tmp_path / "empty"
    empty.write_text("")
    assert logs.read_log(empty) == []
    for reader, what in ((logs.read_ave_file, "empty file"),
                         (logs.read_flow_stats, "not a fix flow/stats file"),
                         (logs.read_flow_series, "not a fix flow/stats series file")):
        with pytest.raises(logs.InputError, match=what):
            reader(empty)
    # a chunk file cut before its first block is complete: no profile, and it says so
    with open(os.path.join(DATA, "vprofile.chunk")) as f:
        head = f.read().splitlines()[:5]  # 3 comment lines, a block header of 4 rows, one row
    cut = tmp_path / "cut.chunk"
    cut.write_text("\n".join(head) + "\n")
    with pytest.raises(logs.InputError, match="no complete block"):
        logs.read_ave_chunk_profile(cut, "vx")
    with pytest.raises(logs.ColumnError, match=r"not in .*vprofile.chunk: vy \(it has: Chunk, Coord1, Ncount, vx\)"):
        logs.read_ave_chunk_profile(os.path.join(DATA, "vprofile.chunk"), "vy")
    # a series file with a short row
    s = tmp_path / "series.txt"
    s.write_text("# fix flow/stats st: raw series\n# step strain steady v_x\n1 0 1 2.0\n2 0 1\n")
    with pytest.raises(logs.InputError, match="a row of 3 fields, the header names 4"):
        logs.read_flow_series(s)
    s.write_text("# fix flow/stats st: raw series\n# step strain steady v_x\n")
    assert logs.read_flow_series(s)["v_x"].size == 0
