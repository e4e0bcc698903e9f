# GRANULAR_WET: the benchmark scripts' log reading (examples/benchmark), on a LAMMPS log of two runs.
import os
import sys

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "examples", "benchmark"))
import run_bench_mpi  # noqa: E402
import run_bench_step  # noqa: E402

LOG = """Per MPI rank memory allocation (min/avg/max) = 11.5 | 11.99 | 12.4 Mbytes
Loop time of 9.0 on 2 procs for 500 steps with 4000 atoms

Section |  min time  |  avg time  |  max time  |%varavg| %total
---------------------------------------------------------------
Pair    | 5          | 5.5        | 6          |   1.0 | 61.1
Comm    | 1          | 1.5        | 2          |   1.0 | 16.7
Other   |            | 0.3        |            |       |  3.3
Ave neighs/atom = 4.5
Per MPI rank memory allocation (min/avg/max) = 12.0 | 12.5 | 13.0 Mbytes
Loop time of 4.0 on 2 procs for 1000 steps with 4000 atoms

Section |  min time  |  avg time  |  max time  |%varavg| %total
---------------------------------------------------------------
Pair    | 2          | 2.5        | 3          |   1.0 | 62.5
Neigh   | 0.1        | 0.2        | 0.3        |   1.0 |  5.0
Comm    | 0.5        | 0.7        | 0.9        |   1.0 | 17.5
Modify  | 0.2        | 0.3        | 0.4        |   1.0 |  7.5
Other   |            | 0.1        |            |       |  2.5
Ave neighs/atom = 4.88
Neighbor list builds = 3
"""


def test_the_last_run_is_read():
    # the warm-up run comes first in the log: its numbers must not leak into the timed run's
    t = run_bench_step.parse_timing(LOG)
    assert t["loop"] == 4.0 and t["steps"] == 1000 and t["atoms"] == 4000
    assert t["Pair"] == 2.5 and t["Comm"] == 0.7 and t["Neigh"] == 0.2 and t["Other"] == 0.1
    assert t["neighs"] == 4.88 and t["builds"] == 3
    assert run_bench_mpi.memory_mb(LOG) == 12.5
    assert run_bench_mpi.per_atom_step(t, "Pair") == pytest.approx(2.5 / 4e6 * 1e6)


def test_a_log_without_timing_is_an_error():
    with pytest.raises(RuntimeError):
        run_bench_step.parse_timing("Loop time of 1 on 1 procs for 10 steps with 5 atoms\n")
    assert run_bench_mpi.memory_mb("no memory line") != run_bench_mpi.memory_mb("no memory line")  # NaN


def test_report_is_written_whole(tmp_path, capsys):
    out = tmp_path / "r.txt"
    run_bench_step.report(["a", "b"], str(out))
    assert out.read_text() == "a\nb\n"
    assert not (tmp_path / "r.txt.tmp").exists()
    assert capsys.readouterr().out == "a\nb\n"
