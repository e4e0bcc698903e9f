# GRANULAR_WET (GPL-2.0): the sweep runner, killed mid-grid, resumes and runs every point exactly once.
import csv
import json
import os
import signal
import subprocess
import sys
import time

import pytest

from granular_wet import sweep

HERE = os.path.dirname(os.path.abspath(__file__))
PYTHON = "/usr/bin/python3" if os.path.exists("/usr/bin/python3") else sys.executable
FAKE_LMP = "%s %s" % (PYTHON, os.path.join(HERE, "fake_lmp.py"))
FAKE_MPIRUN = "%s %s" % (PYTHON, os.path.join(HERE, "fake_mpirun.py"))
GRID = {"I": [0.001, 0.01], "Pstar": [2, 3], "columns": {"mu": "v_mu", "phi": "v_phi"}}
TAGS = ["I0.001_P2", "I0.01_P2", "I0.001_P3", "I0.01_P3"]


def prepare(tmp_path, sleep):
    (tmp_path / "grid.json").write_text(json.dumps(GRID))
    (tmp_path / "template.in").write_text("# the fake lmp only checks that it exists\n")
    env = dict(os.environ)
    env["PYTHONPATH"] = os.path.join(os.path.dirname(os.path.dirname(HERE)), "python")
    env["FAKE_LMP_COUNTER"] = str(tmp_path / "counter.txt")
    env["FAKE_LMP_SLEEP"] = str(sleep)
    env.pop("FAKE_LMP_FAIL", None)
    env.pop("FAKE_LMP_PARTIAL", None)
    return env


def command(tmp_path, np_=2):
    return [PYTHON, "-m", "granular_wet.sweep", "--grid", str(tmp_path / "grid.json"),
            "--input", str(tmp_path / "template.in"), "--np", str(np_), "--out", str(tmp_path / "out"),
            "--lmp", FAKE_LMP, "--mpirun", FAKE_MPIRUN, "--progress-interval", "0.5"]


def counter(tmp_path):
    p = tmp_path / "counter.txt"
    return [l.split()[0] for l in p.read_text().splitlines()] if p.exists() else []


def wait_mid_second_point(tmp_path, proc, timeout=60):
    """Wait until the first point finished and the second is inside its run (its log half
    written, the fake lmp sleeping): killing now interrupts a point, not a result write."""
    t0 = time.time()
    while time.time() - t0 < timeout:
        assert proc.poll() is None, "sweep ended before it could be killed"
        if len(counter(tmp_path)) == 1:
            log = tmp_path / "out" / TAGS[1] / "log.lammps"
            if log.exists() and "Step" in log.read_text():
                return
        time.sleep(0.02)
    raise AssertionError("timeout waiting for the second point")


def check_complete(tmp_path):
    runs = counter(tmp_path)
    assert sorted(runs) == sorted(TAGS), runs  # every point exactly once
    with open(tmp_path / "out" / "flowcurve.csv") as f:
        rows = list(csv.DictReader(f))
    assert sorted(r["tag"] for r in rows) == sorted(TAGS)
    for r in rows:
        # the fake lmp's stationary mu is 0.25 + 0.1/P* + 0.5 I (noise 0.01 after a transient)
        expect = 0.25 + 0.1 / float(r["Pstar"]) + 0.5 * float(r["I"])
        assert abs(float(r["mu"]) - expect) < 5 * float(r["mu_err"]) + 1e-3
        assert float(r["mu_err"]) > 0 and r["mu_plateau"] == "1"
    assert (tmp_path / "out" / "flowcurve.png").stat().st_size > 1000


@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGKILL])
def test_killed_sweep_resumes(tmp_path, sig):
    env = prepare(tmp_path, sleep=1.5)
    # SIGKILL cannot be forwarded: kill the whole process group as a batch system or a
    # terminal does; SIGTERM goes to the runner alone, which must stop its child itself.
    proc = subprocess.Popen(command(tmp_path), env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            start_new_session=True)
    wait_mid_second_point(tmp_path, proc)
    if sig == signal.SIGKILL:
        os.killpg(proc.pid, sig)
    else:
        proc.send_signal(sig)
    out = proc.communicate(timeout=60)[0].decode()
    assert proc.returncode in (-sig, 128 + sig), out
    # progress: points done/total, elapsed time, running point and its last thermo step
    assert "0/4 done, 0 failed | running I0.001_P2 for 0:00:0" in out and ", step " in out
    if sig == signal.SIGTERM:
        assert "interrupted by signal 15" in out
    time.sleep(2.0)  # an orphaned fake lmp would finish (and count itself) within this time
    assert counter(tmp_path) == [TAGS[0]]
    assert (tmp_path / "out" / TAGS[0] / "result.json").exists()
    assert not (tmp_path / "out" / TAGS[1] / "result.json").exists()
    assert not list((tmp_path / "out").glob("**/*.tmp"))
    env["FAKE_LMP_SLEEP"] = "0.05"
    r = subprocess.run(command(tmp_path), env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=120)
    text = r.stdout.decode()
    assert r.returncode == 0, text
    assert "4 points, 1 already done, 3 to run" in text
    check_complete(tmp_path)
    # a third invocation has nothing left to do
    r = subprocess.run(command(tmp_path), env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=120)
    assert r.returncode == 0 and "4 already done, 0 to run" in r.stdout.decode()
    check_complete(tmp_path)


def test_failed_point_is_recorded_and_retried(tmp_path):
    env = prepare(tmp_path, sleep=0.05)
    env["FAKE_LMP_FAIL"] = TAGS[2]
    r = subprocess.run(command(tmp_path, np_=0), env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       timeout=120)
    text = r.stdout.decode()
    assert r.returncode == 1, text
    assert "FAILED %s" % TAGS[2] in text
    out = tmp_path / "out"
    assert not (out / TAGS[2] / "result.json").exists()
    assert json.loads((out / TAGS[2] / "failed.json").read_text())["returncode"] == 1
    assert list(json.loads((out / "failures.json").read_text())) == [TAGS[2]]
    assert sorted(counter(tmp_path)) == sorted(set(TAGS) - {TAGS[2]})
    with open(out / "flowcurve.csv") as f:
        assert len(list(csv.DictReader(f))) == 3
    env.pop("FAKE_LMP_FAIL")
    r = subprocess.run(command(tmp_path, np_=0), env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       timeout=120)
    assert r.returncode == 0, r.stdout.decode()
    assert not (out / TAGS[2] / "failed.json").exists()
    assert json.loads((out / "failures.json").read_text()) == {}
    check_complete(tmp_path)


def test_incomplete_log_is_a_failure(tmp_path):
    env = prepare(tmp_path, sleep=0.0)
    env["FAKE_LMP_PARTIAL"] = TAGS[0]
    r = subprocess.run(command(tmp_path, np_=0), env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       timeout=120)
    text = r.stdout.decode()
    assert r.returncode == 1 and "FAILED %s: reduction failed: last run" % TAGS[0] in text, text
    assert not (tmp_path / "out" / TAGS[0] / "result.json").exists()
    assert (tmp_path / "out" / TAGS[1] / "result.json").exists()


def test_command_line_and_grid(tmp_path):
    g = tmp_path / "g.json"
    g.write_text(json.dumps({"points": [{"I": 1e-3, "Pstar": 2, "seed": 5}, {"I": 0.01, "Pstar": 0.5}],
                             "vars": {"kappa": 10000}, "columns": {"mu": "v_mu"}}))
    points, opts = sweep.load_grid(str(g))
    assert [p["tag"] for p in points] == ["I0.001_P2", "I0.01_P0.5"]
    cmd = sweep.build_command(points[0], opts, "/x/in.shear", "lmp -sf opt", "mpirun", 4)
    assert cmd[:7] == ["mpirun", "-np", "4", "lmp", "-sf", "opt", "-in"]
    s = " ".join(cmd)
    assert "-var I 0.001 -var Pstar 2 -var tag I0.001_P2 -var kappa 10000 -var seed 5" in s
    assert sweep.build_command(points[1], opts, "in", "lmp", "mpirun", 0)[0] == "lmp"
    g.write_text(json.dumps({"points": [{"I": 1e-3, "Pstar": 2}, {"I": 0.001, "Pstar": 2.0}]}))
    with pytest.raises(ValueError, match="duplicate"):
        sweep.load_grid(str(g))


def test_only_runs_the_matching_points_and_tables_all_finished(tmp_path):
    env = prepare(tmp_path, sleep=0.0)
    cmd = command(tmp_path, np_=0)
    r = subprocess.run(cmd + ["--only", "I0.01_*"], env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       timeout=120)
    text = r.stdout.decode()
    assert r.returncode == 0, text
    assert "4 points, 0 already done, 2 to run, 2 left for later (--only)" in text
    assert sorted(counter(tmp_path)) == ["I0.01_P2", "I0.01_P3"]
    r = subprocess.run(cmd + ["--only", "I0.001_P3, I0.001_P2"], env=env, stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, timeout=120)
    assert r.returncode == 0, r.stdout.decode()
    check_complete(tmp_path)  # the table holds the points of both invocations
    r = subprocess.run(cmd + ["--only", "I0.3_*"], env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       timeout=120)
    text = r.stdout.decode()
    assert r.returncode == 2 and "matches no point: I0.3_*" in text and "I0.001_P2, I0.01_P2" in text, text


def test_progress_line_of_a_job_still_setting_up(tmp_path):
    import io
    (tmp_path / "template.in").write_text("# unused\n")
    points, opts = [{"I": 0.01, "Pstar": 2, "tag": "I0.01_P2"}], {"mode": "log", "columns": {"mu": "v_mu"}}
    out = io.StringIO()
    sw = sweep.Sweep(points, opts, str(tmp_path / "template.in"), str(tmp_path / "out"), stream=out)
    log = tmp_path / "log.lammps"
    log.write_text("LAMMPS (4 Feb 2025)\n1000 settings made for cutoff\n")
    job = sweep.Job(points[0], None, str(log), time.time(), None)
    sw.progress(job)
    assert "running I0.01_P2 for 0:00:00, no thermo line yet (setting up)" in out.getvalue()
    log.write_text(log.read_text() + "   Step  Temp\n  1200  0.5\n")
    sw.progress(job)
    assert out.getvalue().splitlines()[-1].endswith(", step 1200")


def test_progress_line_prints_a_lower_bound_as_such(tmp_path):
    # a running checkpointed point whose estimates file flags mu* (slow_short): "(error >= ...)", not "+-"
    import io
    (tmp_path / "template.in").write_text("# unused\n")
    points = [{"I": 0.1, "Pstar": 2, "tag": "I0.1_P2"}]
    opts = {"mode": "checkpoint", "columns": {"mu": "v_mu", "phi": "v_Phi"}, "stats_file": "stats.txt"}
    out = io.StringIO()
    sw = sweep.Sweep(points, opts, str(tmp_path / "template.in"), str(tmp_path / "out"), stream=out)
    d = tmp_path / "out" / "I0.1_P2"
    d.mkdir(parents=True)
    (d / "stats.txt").write_text(
        "# fix flow/stats st: steady-state estimates\n"
        "# step 1000 wall 5 strain 1.2 samples 1200 steady 700 steady_from_step 500 nevery 10 slow 1\n"
        "# quantity n mean error rel_error tau_int tau_error plateau error_error error_tau block_size tau_short "
        "samples_needed raw_error corr_time capped slow_short\n"
        "v_mu 700 0.4375 0.0043 0.01 40 5 0 0.001 0.004 32 1 4096 0.003 20 0 1\n"
        "v_Phi 700 0.594 0.0016 0.003 300 50 0 0.0004 0.001 32 1 8192 0.0005 300 0 0\n")
    log = tmp_path / "log.lammps"
    log.write_text("LAMMPS (4 Feb 2025)\n")
    sw.progress(sweep.Job(points[0], None, str(log), time.time(), None))
    line = out.getvalue().splitlines()[-1]
    assert "mu 0.4375 (error >= 0.0043: run < 3 slow times)" in line and "mu 0.4375 +-" not in line
    assert "phi 0.5940 +- 0.0016 (no plateau)" in line


def test_runs_do_not_autoload_the_build_folders_plugin(tmp_path, monkeypatch):
    # a run loads its frozen plugin copy: LAMMPS_PLUGIN_PATH (build/env.sh sets it) would load the build
    # folder's plugin first, whose styles would run instead once the build folder holds another build
    (tmp_path / "template.in").write_text("# unused\n")
    monkeypatch.setenv("LAMMPS_PLUGIN_PATH", str(tmp_path / "build"))
    monkeypatch.setenv("GW_KEPT", "1")
    points, opts = [{"I": 0.01, "Pstar": 2, "tag": "I0.01_P2"}], {"mode": "log", "columns": {"mu": "v_mu"}}
    env = sweep.Sweep(points, opts, str(tmp_path / "template.in"), str(tmp_path / "out")).env()
    assert "LAMMPS_PLUGIN_PATH" not in env and env["GW_KEPT"] == "1"
