# GRANULAR_WET (GPL-2.0): `pip install python/` into a virtual environment that sees Debian's numpy and
# matplotlib (offline: no build isolation, no index), then the installed command-line entry point.
import os
import shutil
import subprocess
import sys

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


def _has(mod):
    return subprocess.run([sys.executable, "-c", "import %s" % mod], capture_output=True).returncode == 0


@pytest.mark.skipif(not (_has("venv") and _has("ensurepip") and _has("setuptools")),
                    reason="needs python3-venv and python3-setuptools (tools/setup.sh installs them)")
def test_pip_install_into_venv(tmp_path):
    src = tmp_path / "src"
    shutil.copytree(os.path.join(ROOT, "python"), src, ignore=shutil.ignore_patterns("__pycache__"))
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--system-site-packages", str(venv)], check=True)
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    py = str(venv / "bin" / "python")
    r = subprocess.run([py, "-m", "pip", "install", "--no-build-isolation", "--no-deps", "--no-index", str(src)],
                       env=env, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stdout + r.stderr
    # the installed copy, not the source tree, answers
    where = subprocess.run([py, "-c", "import granular_wet; print(granular_wet.__file__)"], env=env, cwd=str(tmp_path),
                           capture_output=True, text=True)
    assert where.stdout.strip().startswith(str(venv)), where.stdout + where.stderr
    cmd = str(venv / "bin" / "granular-wet")
    r = subprocess.run([cmd, "--help"], env=env, capture_output=True, text=True)
    assert r.returncode == 0 and "reduce" in r.stdout and "sweep" in r.stdout
    # a real computation through the entry point: annular cell A1 reading to reduced numbers
    r = subprocess.run([cmd, "rheometer", "--cell", "A1", "--T", "0.01", "--Fn", "5", "--omega", "0.1", "--H", "0.01",
                        "--a", "5e-4", "--rho", "1050", "--Gamma", "0.047"], env=env, capture_output=True, text=True)
    ref = subprocess.run([sys.executable, "-m", "granular_wet", "rheometer", "--cell", "A1", "--T", "0.01", "--Fn", "5",
                          "--omega", "0.1", "--H", "0.01", "--a", "5e-4", "--rho", "1050", "--Gamma", "0.047"],
                         env=dict(os.environ, PYTHONPATH=os.path.join(ROOT, "python")), capture_output=True, text=True)
    assert r.returncode == 0 and "mu*" in r.stdout and r.stdout == ref.stdout
    # a failure through the entry point: one line, status 2
    r = subprocess.run([cmd, "reduce", str(tmp_path / "missing.log"), "--columns", "mu=v_mu"], env=env,
                       capture_output=True, text=True)
    assert r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1
