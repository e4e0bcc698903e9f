# GRANULAR_WET (GPL-2.0): the stability matrix of examples/stability/run_matrix.py (doc/stability.rst):
# its verdicts on synthetic runs, and the committed results against the script's current criteria.
import csv
import importlib.util
import json
import os

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCRIPT = os.path.join(ROOT, "examples", "stability", "run_matrix.py")


@pytest.fixture(scope="module")
def rm():
    spec = importlib.util.spec_from_file_location("run_matrix", SCRIPT)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def run(**kw):
    """a stable synthetic run: 1000 steps, kinetic energy 1e-3 flat, overlap 1e-3 with h_ref 1e-3"""
    out = dict(rc=0, errors=[], nsteps=1000, steps_done=1000, nan=False, lost=0, ke_max=1e-3, ke_scale=1e-3,
               ke_mean=1e-3, hmax=1e-3, href=1e-3, dtfrac=0.05, series=[[t * 0.1, 1e-3] for t in range(11)])
    out.update(kw)
    return out


def test_verdicts_of_synthetic_runs(rm):
    base = run()
    assert rm.verdict(base) is None
    assert rm.verdict(run(lost=3)).startswith("lost 3")
    assert rm.verdict(run(nan=True)) == "nan"
    assert rm.verdict(run(rc="timeout")) == "timeout"
    assert rm.verdict(run(steps_done=500)).startswith("incomplete")
    assert rm.verdict(run(errors=["ERROR: Lost atoms"])).startswith("error")
    assert rm.verdict(run(ke_max=1e-3 * (rm.KE_MAX + 1))).startswith("kinetic energy")
    # the base run is not judged by its overlap (a physics check), a rung is, against the base
    assert rm.verdict(run(hmax=1e-3 * (rm.FACTOR + 1))) is None
    assert rm.verdict(run(hmax=1e-3 * (rm.FACTOR + 1)), base).startswith("overlap")
    assert rm.verdict(run(hmax=1e-3 * 0.9 * rm.FACTOR), base) is None
    # heating: the rung's mean kinetic energy against the base's over the same time window
    hot = run(ke_mean=1e-3 * (rm.KE_HEAT + 1), ke_max=1e-3 * (rm.KE_HEAT + 1), ke_scale=1e-3 * (rm.KE_HEAT + 1))
    assert rm.verdict(hot, base).startswith("heating")
    # a base whose kinetic energy relaxes: a rung as short as its first half is compared with that half
    relaxing = run(series=[[t * 0.1, 10.0 ** -t] for t in range(11)])
    short = run(ke_mean=0.5 * (1e-2 + 1e-1), series=[[t * 0.1, 10.0 ** -t] for t in range(3)])
    assert rm.base_ke(relaxing, short) == pytest.approx(0.5 * (1e-1 + 1e-2))
    assert rm.verdict(short, relaxing) is None


def test_overlap_estimate(rm):
    # Hertz: F = E~ sqrt(a) h^(3/2)/3 with E~ = kappa^(3/2) sigma22: h/a = (3F)^(2/3)/kappa
    c = dict(kappa=1e4, I=1e-3, Pstar="dry", ratio=rm.MONO_RATIO)
    F = 3.141592653589793 / 2.4
    assert rm.h_ref(c) == pytest.approx((3 * F) ** (2 / 3) / 1e4)
    c["Pstar"] = 0.1
    assert rm.h_ref(c) == pytest.approx((3 * (F + 10)) ** (2 / 3) / 1e4)
    # a collision at v: (2/15) E~ h^(5/2) = m* v^2/2 with m* = pi/12
    c = dict(kappa=1e3, I=0.5, Pstar="dry", ratio=rm.MONO_RATIO)
    h = rm.h_ref(c)
    assert 2 / 15 * 1e3 ** 1.5 * h ** 2.5 == pytest.approx(3.141592653589793 / 12 * 0.5 ** 2 / 2)


def test_committed_results_match_the_criteria(rm):
    names = [c["name"] for c in rm.cases()]
    files = os.listdir(rm.CASES)
    assert sorted(n + ".json" for n in names) == sorted(f for f in files if f.endswith(".json"))
    rows = list(csv.DictReader(open(os.path.join(rm.RESULTS, "matrix.csv"))))
    assert sorted(r["name"] for r in rows) == sorted(names)
    for n in names:
        res = json.load(open(os.path.join(rm.CASES, n + ".json")))
        b = res["base"]
        vb = rm.verdict(b)
        assert (vb is None) == (b["fail"] is None), n
        for r in res["rungs"]:
            assert (rm.verdict(r, b if vb is None else None) is None) == (r["fail"] is None), (n, r["dtfrac"])
        # the largest stable dtfrac is a stable run, and no stable rung of the default T is above it
        # before the first failure
        if res["dtfrac_max"] is not None:
            stable = [x["dtfrac"] for x in [b] + res["rungs"] if x["fail"] is None and x["tau"] == rm.TAU]
            assert res["dtfrac_max"] == max(stable), n
