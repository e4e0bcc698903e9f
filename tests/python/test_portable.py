# GRANULAR_WET (GPL-2.0): committed logs and records name no folder of the machine that wrote them.
# The sweep records paths inside the repository relative to the folder a command ran in and the
# cache of frozen copies as ~/...; the committed results hold no absolute path of the kind.
import io
import json
import os
import re
import subprocess
import sys

import pytest

from granular_wet import sweep

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
PYTHON = "/usr/bin/python3" if os.path.exists("/usr/bin/python3") else sys.executable
#: A path of a machine's own folders (work trees, home folders, temporary files), at the start of a word.
MACHINE_PATH = re.compile(r"(?<![\w.~$/-])/(?:work|root|home|tmp|Users|scratch|mnt|srv)/[^\s\"']*")


def committed_files(*tops):
    try:
        out = subprocess.run(["git", "-C", ROOT, "ls-files", "-z", "--"] + list(tops), capture_output=True,
                             check=True).stdout.decode()
        files = [f for f in out.split("\0") if f]
    except (OSError, subprocess.CalledProcessError):  # an exported tree without git: every file
        files = [os.path.relpath(os.path.join(d, f), ROOT) for t in tops for d, _, fs in os.walk(os.path.join(ROOT, t))
                 for f in fs]
    return files


def machine_paths(path):
    try:
        with open(os.path.join(ROOT, path), encoding="utf-8") as f:
            text = f.read()
    except (UnicodeDecodeError, FileNotFoundError):  # restart files are binary
        return []
    found = MACHINE_PATH.findall(text)
    # and wherever this clone and this user's home are, whatever their names
    for p in {ROOT, os.path.expanduser("~")} - {"/"}:
        found += [p] * len(re.findall(r"(?<![\w.~$/-])%s/" % re.escape(p), text))
    return found


def test_committed_records_name_no_machine_path():
    files = committed_files("examples", "doc", "tests/python/data", "README.md")
    assert len(files) > 100  # the campaign's records are there to be checked
    bad = {f: sorted(set(p))[:3] for f in files for p in [machine_paths(f)] if p}
    assert not bad, "%d files hold absolute paths, e.g. %s" % (len(bad), sorted(bad.items())[:5])


def test_portable_paths_rules(tmp_path):
    root = str(tmp_path / "repo")
    cwd = os.path.join(root, "examples", "flow_curves", "results", "campaign", "I0.01_P2")
    text = ("lmp -in %s/examples/flow_curves/in.flow_point -var plugin /home/u/.cache/granular_wet/plugins/x.so\n"
            "Loaded 1 plugins from /old/clone/build\n/usr/bin/python3 -m x; 0.3797 +- 0.0020 at 1/2\n" % root)
    out = sweep.portable_paths(text, cwd, root, old_roots=("/old/clone",), home="/home/u")
    assert out == ("lmp -in ../../../in.flow_point -var plugin ~/.cache/granular_wet/plugins/x.so\n"
                   "Loaded 1 plugins from ../../../../../build\n/usr/bin/python3 -m x; 0.3797 +- 0.0020 at 1/2\n")
    # the same folder as a root and as the home folder: the repository wins, a path outside both stays
    assert sweep.portable_paths("%s/a /var/x" % root, root, root, home=root) == "a /var/x"


def test_sweep_writes_relative_records(tmp_path):
    # a repository with a grid and an input script; the sweep's records name neither absolutely
    repo = tmp_path / "repo"
    (repo / ".git").mkdir(parents=True)
    (repo / "template.in").write_text("# the fake lmp only checks that it exists\n")
    grid = repo / "grid.json"
    grid.write_text(json.dumps({"I": [0.01], "Pstar": [2], "columns": {"mu": "v_mu", "phi": "v_phi"}}))
    points, opts = sweep.load_grid(str(grid))
    out = repo / "results"
    os.environ.pop("FAKE_LMP_FAIL", None)
    sw = sweep.Sweep(points, opts, str(repo / "template.in"), str(out), np_=0, stream=io.StringIO(),
                     lmp="%s %s" % (PYTHON, os.path.join(HERE, "fake_lmp.py")))
    os.environ["FAKE_LMP_SLEEP"] = "0"
    try:
        assert sw.run() == 0
    finally:
        os.environ.pop("FAKE_LMP_SLEEP", None)
    d = out / points[0]["tag"]
    log = (d / "log.lammps").read_text()
    assert "include ../../template.in" in log  # the echo, relative to the point's folder
    assert "-in ../../template.in" in (d / "stdout.txt").read_text()
    record = json.loads((d / "result.json").read_text())
    assert record["command"][record["command"].index("-in") + 1] == "../../template.in"
    for f in ("log.lammps", "stdout.txt", "result.json"):
        assert str(repo) not in (d / f).read_text(), f


def _copied_point(tmp_path, log_text):
    """A repository (repo/.git) with one point's folder, results/I0.01_P2, and its log: (repo, folder, log)."""
    repo = tmp_path / "repo"
    (repo / ".git").mkdir(parents=True)
    d = repo / "results" / "I0.01_P2"
    d.mkdir(parents=True)
    log = d / "log.1.lammps"
    log.write_text(log_text)
    return repo, d, log


def _portable(*args):
    env = dict(os.environ, PYTHONPATH=os.path.join(ROOT, "python"))
    return subprocess.run([PYTHON, "-m", "granular_wet", "portable", "--old-root", "/scratch/u/gw"] + [str(a) for a in args],
                          env=env, capture_output=True, text=True)


def test_portable_command_rewrites_a_copied_record(tmp_path):
    # results copied from a machine where the repository was /scratch/u/gw and the home folder /home/u
    repo, d, log = _copied_point(tmp_path, "Loaded 1 plugins from /scratch/u/gw/build\nplugin load "
                                 "/home/u/.cache/granular_wet/plugins/p.so\n  1000   0.37959062   0.60242362\n")
    (d / "restart.bin").write_bytes(b"\x00\xff/scratch/u/gw\x00")
    r = _portable(repo / "results", "--home", "/home/u")
    assert r.returncode == 0, r.stderr
    assert log.read_text() == ("Loaded 1 plugins from ../../build\nplugin load ~/.cache/granular_wet/plugins/p.so\n"
                               "  1000   0.37959062   0.60242362\n")
    assert (d / "restart.bin").read_bytes() == b"\x00\xff/scratch/u/gw\x00"  # binary files untouched
    assert "1 files rewritten" in r.stdout


def test_portable_refuses_a_folder_whose_sweep_is_running(tmp_path):
    # a running point's log is open in LAMMPS: rewritten (a new file), it would lose what LAMMPS writes next
    import fcntl
    repo, d, log = _copied_point(tmp_path, "Loaded 1 plugins from /scratch/u/gw/build\n")
    with open(repo / "results" / ".sweep.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX | fcntl.LOCK_NB)  # as the sweep holds it while it runs
        (tmp_path / "link").symlink_to(d)
        # the point, its sweep's folder, a folder above it, the point through a link
        for target in (d, repo / "results", repo, tmp_path / "link"):
            r = _portable(target)
            assert r.returncode == 2 and "a sweep is running in %s" % (repo / "results") in r.stderr, r.stderr
            assert log.read_text() == "Loaded 1 plugins from /scratch/u/gw/build\n"
    r = _portable(repo / "results")  # the sweep stopped
    assert r.returncode == 0 and log.read_text() == "Loaded 1 plugins from ../../build\n", r.stderr
