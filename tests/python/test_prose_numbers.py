# GRANULAR_WET (GPL-2.0): the numbers that README.md's summary and doc/flow_curves.rst's comparison
# with the paper state in prose are those of the committed results. Each sentence is found by its
# words, each number in it is recomputed from examples/flow_curves/results/*.csv (and the paper's values
# in granular_wet.paperdata) and must be what the sentence prints, to the printed precision: a
# regenerated table cannot leave a stale sentence behind.
import csv
import math
import os
import re

import numpy as np
import pytest

from granular_wet import hypotheses, paperdata

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
RESULTS = os.path.join(ROOT, "examples", "flow_curves", "results")
NUM = r"([+-]?\d+(?:\.\d+)?)"
SIM = {p["Pstar"]: p for p in paperdata.points(kind="simulation")}
EXP = {p["Pstar"]: p for p in paperdata.points(kind="experiment")}
IS = ("0.1", "0.03", "0.01", "0.003", "0.001")


def _text(name):
    with open(os.path.join(ROOT, name), encoding="utf-8") as f:
        t = f.read()
    # rst's maths as the README writes it, then one space between words
    for a, b in ((r"\mu^*_c", "muc"), (r"\mu^*", "mu*"), (r"\Phi", "Phi"), (r"P^*", "P*"), (r"\sigma_{22}^{cap}", "s22cap")):
        t = t.replace(":math:`%s`" % a, b)
    return " ".join(t.split())


def _rows(name):
    with open(os.path.join(RESULTS, name)) as f:
        return list(csv.DictReader(f))


FLOW = _rows("flow_curves.csv")
SENS = _rows("sensitivity.csv")


def _numbers(row):
    """A CSV row with its numeric fields as floats (the others as they are)."""
    return {k: (float(v) if re.match(r"^[-+]?[\d.]+(e[-+]?\d+)?$", v) else v) for k, v in row.items()}


def point(pstar, I, model="ours", variant=""):
    got = [r for r in FLOW if r["Pstar_target"] == pstar and r["I_target"] == I and r["model"] == model
           and r["variant"] == variant]
    assert len(got) == 1, (pstar, I, model, variant, len(got))
    return _numbers(got[0])


def sens(pstar, variant):
    got = [r for r in SENS if r["Pstar"] == pstar and r["variant"] == variant]
    assert len(got) == 1, (pstar, variant)
    return {k: float(got[0][k]) for k in ("mu", "mu_err", "phi", "phi_err")}


def printed_as(s, value):
    """s (as printed) is value rounded to s's decimals."""
    d = len(s.split(".")[1]) if "." in s else 0
    return abs(float(s) - value) <= 0.5 * 10 ** -d + 1e-9


def find(text, pattern):
    m = re.search(pattern.replace(" ", r"\s+").replace("NUM", NUM), text)
    assert m, "no sentence matches %r" % pattern
    return m.groups()


def check(text, pattern, *values):
    got = find(text, pattern)
    assert len(got) == len(values)
    bad = [(g, v) for g, v in zip(got, values) if v is not None and not printed_as(g, v)]
    assert not bad, "%r: printed %s, the results give %s" % (pattern, [b[0] for b in bad], [round(b[1], 6) for b in bad])
    return got


# ---------------------------------------------------------------- README's "In short"
README = _text("README.md")


def test_readme_quasistatic_values():
    dry, p2, p3, p1, p05 = (point(p, "0.001") for p in ("dry", "2", "3", "1", "0.5"))
    check(README, r"dry mu\* NUM \(the paper: 0\.25\)", dry["mu"])
    check(README, r"P\* = 2 mu\* NUM / Phi NUM", p2["mu"], p2["phi"])
    check(README, r"P\* = 3 mu\* NUM / Phi NUM", p3["mu"], p3["phi"])
    check(README, r"P\* = 1 NUM / NUM and P\* = 0\.5 NUM / NUM", p1["mu"], p1["phi"], p05["mu"], p05["phi"])
    check(README, r"our mu\* is NUM above the first and NUM above the second",
          p3["mu"] - SIM[3.0]["mu"], p3["mu"] - EXP[3.0]["mu"])
    check(README, r"at P\* = 2 its experiment is NUM below its simulation, and ours is NUM above",
          SIM[2.0]["mu"] - EXP[2.0]["mu"], p2["mu"] - SIM[2.0]["mu"])


def test_readme_stock_and_n():
    ours = [point("dry", I) for I in IS]
    stock = [point("dry", I, "stock", "stock") for I in IS]
    within, lo, hi = find(README, r"mu\* within NUM, in error bars\) for NUM-NUM times our CPU time")
    diffs = [abs(s["mu"] - o["mu"]) for s, o in zip(stock, ours)]
    assert max(diffs) <= float(within) + 5e-4, diffs
    assert all(d <= (s["mu_err"] ** 2 + o["mu_err"] ** 2) ** 0.5 for d, s, o in zip(diffs, stock, ours)), diffs
    ratios = [s["cpu_s"] / o["cpu_s"] for s, o in zip(stock, ours)]
    assert printed_as(lo, min(ratios)) and printed_as(hi, max(ratios)), ratios
    (phi_within,) = find(README, r"gives the N = 1000 mu\* at P\* = 2, I = 0\.01 and 0\.003, and Phi within NUM")
    for I in ("0.01", "0.003"):
        a, b = point("2", I), point("2", I, variant="N 4000")
        assert abs(a["mu"] - b["mu"]) <= (a["mu_err"] ** 2 + b["mu_err"] ** 2) ** 0.5, I
        assert abs(a["phi"] - b["phi"]) <= float(phi_within), I


# ---------------------------------------------------------------- doc/flow_curves.rst, against the paper
FC = _text("doc/flow_curves.rst")


def test_flow_curves_quasistatic_points():
    dry, p2, p3 = point("dry", "0.001"), point("2", "0.001"), point("3", "0.001")
    check(FC, r"\*\*Dry\*\* \(final: NUM strains of steady shear, NUM s of CPU\)\. mu\* = NUM \+- NUM against "
              r"the paper's 0\.25: NUM above it", dry["strain"], dry["cpu_s"], dry["mu"], dry["mu_err"], dry["mu"] - 0.25)
    check(FC, r"Phi = NUM \+- NUM \(the paper gives no dry solid fraction\)", dry["phi"], dry["phi_err"])
    check(FC, r"\*\*P\* = 3\*\* \(final: NUM strains of steady shear, NUM s of CPU\)\. Phi = NUM \+- NUM agrees",
          p3["strain"], p3["cpu_s"], p3["phi"], p3["phi_err"])
    check(FC, r"mu\* = NUM \+- NUM does not\. The paper's simulation \(NUM\) and its experiment \(NUM\)",
          p3["mu"], p3["mu_err"], SIM[3.0]["mu"], EXP[3.0]["mu"])
    check(FC, r"ours lies NUM above the first and NUM above the second, more than ten times its error bar",
          p3["mu"] - SIM[3.0]["mu"], p3["mu"] - EXP[3.0]["mu"])
    assert (p3["mu"] - EXP[3.0]["mu"]) > 10 * p3["mu_err"]
    assert ("(the block transform found no plateau: the corrected estimate" in FC) == (not p3["mu_plateau"])
    p3_01 = point("3", "0.01")
    check(FC, r"mu\* is the same at I = 0\.01 \(NUM \+- NUM\)", p3_01["mu"], p3_01["mu_err"])
    check(FC, r"\*\*P\* = 2\*\* \(final: NUM strains of steady shear, NUM s of CPU\)\. mu\* = NUM \+- NUM against "
              r"the paper's simulation 0\.364: NUM above it", p2["strain"], p2["cpu_s"], p2["mu"], p2["mu_err"],
          p2["mu"] - SIM[2.0]["mu"])
    n_err = {"two": 2, "three": 3, "four": 4}[find(FC, r"within the campaign's tolerance of 0\.01 but (\w+) error "
                                                       r"bars \(here the block transform found a plateau\)")[0]]
    assert round((p2["mu"] - SIM[2.0]["mu"]) / p2["mu_err"]) == n_err and p2["mu_plateau"]
    check(FC, r"The paper's experiment \(0\.340\) lies NUM below its simulation, and NUM below ours",
          SIM[2.0]["mu"] - EXP[2.0]["mu"], p2["mu"] - EXP[2.0]["mu"])
    check(FC, r"Phi = NUM \+- NUM is NUM above the paper's 0\.597", p2["phi"], p2["phi_err"], p2["phi"] - SIM[2.0]["phi"])
    check(FC, r"\(its experiments by NUM\), ours by NUM\.", EXP[3.0]["phi"] - EXP[2.0]["phi"], p3["phi"] - p2["phi"])


def test_flow_curves_experiments_and_gap():
    dry = paperdata.DRY_MU_QUASISTATIC
    p = {P: EXP[P]["mu"] / dry - 1 for P in (2.0, 3.0)}
    check(FC, r"Its effective pressures, with the dry 0\.25, are NUM and NUM: a ratio of NUM",
          p[2.0], p[3.0], p[3.0] / p[2.0])
    (pct,) = find(FC, r"differ by up to NUM %; with a dry value")
    ratios = [(EXP[3.0]["mu"] / d - 1) / (EXP[2.0]["mu"] / d - 1)
              for d in (dry * (1 + float(pct) / 100), dry * (1 - float(pct) / 100))]
    check(FC, r"with a dry value of 0\.25 \+- \d+ % the ratio lies anywhere between NUM and NUM", *ratios)
    s3, s2 = point("3", "0.01"), point("2", "0.01")
    check(FC, r"\(NUM and NUM at P\* = 3 and 2, I = 0\.01: ratio NUM\)", s3["s22cap"], s2["s22cap"],
          s2["s22cap"] / s3["s22cap"])
    check(FC, r"the paper's two simulated values imply a ratio of NUM instead of 2/3",
          (SIM[3.0]["mu"] / dry - 1) / (SIM[2.0]["mu"] / dry - 1))


def test_flow_curves_largest_miss_against_the_experiments():
    miss = {v: max(abs(sens(P, v)["mu"] - EXP[float(P)]["mu"]) for P in ("2", "3"))
            for v in ("coulomb_total", "cap_zero", "default")}
    check(FC, r"does better than the default \(largest miss NUM against NUM,",
          max(miss["coulomb_total"], miss["cap_zero"]), miss["default"])


@pytest.mark.parametrize("variant,words", [("coulomb_total", r"\*coulomb total\* gives"),
                                           ("cap_zero", r"\*overlap_cap zero\*"), ("default", r"the default")])
def test_flow_curves_force_law_choices_against_the_experiments(variant, words):
    a, b = sens("3", variant), sens("2", variant)
    check(FC, words + r" NUM and NUM \(NUM and NUM", a["mu"], b["mu"], a["mu"] - EXP[3.0]["mu"], b["mu"] - EXP[2.0]["mu"])


def test_flow_curves_stock_comparison():
    ours = [point("dry", I) for I in IS]
    stock = [point("dry", I, "stock", "stock") for I in IS]
    seg = find(FC, r"At I = 0\.1, 0\.03, 0\.01, 0\.003 and 0\.001, mu\* is (.*?) against our (.*?) \(differences")
    for part, rows in zip(seg, (stock, ours)):
        vals = re.findall(NUM + r"(?: \+- " + NUM + ")?", part)
        assert len(vals) == 5, part
        for (v, e), r in zip(vals, rows):
            assert printed_as(v, r["mu"]) and (not e or printed_as(e, r["mu_err"])), (v, e, r["tag"])
    ratios, times = find(FC, r"The stock run costs (.*?) times our CPU time \((.*?)\), the preparation")
    ratios = re.findall(NUM, ratios)
    assert len(ratios) == 5 and all(printed_as(x, s["cpu_s"] / o["cpu_s"]) for x, s, o in zip(ratios, stock, ours))
    pairs = re.findall(r"(\d+) s against (\d+) s", times)
    assert len(pairs) == 5
    assert all(printed_as(a, s["cpu_s"]) and printed_as(b, o["cpu_s"]) for (a, b), s, o in zip(pairs, stock, ours))


def test_flow_curves_n4000_at_i001():
    a, b = point("2", "0.01", variant="N 4000"), point("2", "0.01")
    got = check(FC, r"\*\*The number of grains, P\* = 2, I = 0\.01\*\* \(N = 4000 against the default 1000, both final "
                    r"over 10 steady strains; NUM s of CPU against NUM s\)\. Nothing moves: mu\* NUM \+- NUM (\(no plateau\) "
                    r")?against NUM \+- NUM", a["cpu_s"], b["cpu_s"], a["mu"], a["mu_err"], None,
                b["mu"], b["mu_err"])
    assert bool(got[4]) == (not a["mu_plateau"])


def test_flow_curves_figure_caption():
    # the rise of our curves and of the tops of the bands of the paper's excess (plots.excess_band)
    import math
    rise = {}
    for P in ("2", "3"):
        lo, hi, top = point(P, "0.003")["mu"], point(P, "0.03")["mu"], point(P, "0.1")["I"]
        ramp = paperdata.INERTIAL_EXCESS[float(P)] * math.log(0.03 / paperdata.INERTIAL_FROM) / math.log(
            top / paperdata.INERTIAL_FROM)
        rise[P] = (hi - lo, hi * (1 + ramp) - lo)
    check(FC, r"From I = 0\.003 to 0\.03 our curves rise by NUM \(P\* = 2\) and NUM \(P\* = 3\), the tops of the "
              r"bands by NUM and NUM\.", rise["2"][0], rise["3"][0], rise["2"][1], rise["3"][1])
    main = [r for r in FLOW if r["model"] == "ours" and not r["variant"]]
    for col, name in (("mu_err", "mu\\*"), ("phi_err", "Phi")):
        e = [float(r[col]) for r in main]
        check(FC, r"error bars \(one standard error\), .*?NUM-NUM in %s" % name, min(e), max(e))



def _shift(a, b, k="mu"):
    return a[k] - b[k], (a[k + "_err"] ** 2 + b[k + "_err"] ** 2) ** 0.5


def test_flow_curves_n4000_at_i0003():
    a, b = point("2", "0.003", variant="N 4000"), point("2", "0.003")
    d, e = _shift(a, b, "phi")
    check(FC, r"strains; NUM s of CPU against NUM s\)\. mu\* NUM \+- NUM against NUM \+- NUM \(NUM \+- NUM\)",
          a["cpu_s"], b["cpu_s"], a["mu"], a["mu_err"], b["mu"], b["mu_err"], *_shift(a, b))
    check(FC, r"Phi is NUM \+- NUM against NUM \+- NUM: NUM \+- NUM, NUM error bars \(both without a plateau\)",
          a["phi"], a["phi_err"], b["phi"], b["phi_err"], d, e, d / e)
    ratio = a["cpu_s"] / b["cpu_s"]
    check(FC, r"would cost NUM times \(the ratio at I = 0\.003\) the NUM s of N = 1000, about NUM h of CPU",
          ratio, point("2", "0.001")["cpu_s"], ratio * point("2", "0.001")["cpu_s"] / 3600)


def test_flow_curves_effective_pressure_at_i001():
    dry, p2, p3 = (point(P, "0.01") for P in ("dry", "2", "3"))
    e2, e3 = p2["mu"] / dry["mu"] - 1, p3["mu"] / dry["mu"] - 1
    check(FC, r"Ours imply NUM and NUM at I = 0\.01 \(ratio NUM\), with our dry NUM", e2, e3, e3 / e2, dry["mu"])


def _eight():
    rows = [r for r in SENS if r["Pstar"] == "3" and r["variant"] not in ("coulomb_total", "cap_zero")]
    w = [float(r["mu_err"]) ** -2 for r in rows]
    m = sum(wi * float(r["mu"]) for wi, r in zip(w, rows)) / sum(w)
    chi2 = sum(wi * (float(r["mu"]) - m) ** 2 for wi, r in zip(w, rows))
    return len(rows), m, sum(w) ** -0.5, chi2


def test_flow_curves_sensitivity_time_step_and_the_eight_points():
    n, m, e, chi2 = _eight()
    assert n == 8
    de, dt = sens("3", "default"), sens("3", "dthalf")
    below, below_err = _shift(de, dt)
    check(FC, r"mu\* = NUM \+- NUM, NUM \+- NUM below the default's \(neither with a plateau\), and Phi = NUM, "
              r"NUM \+- NUM below", dt["mu"], dt["mu_err"], below, below_err, dt["phi"], *_shift(de, dt, "phi"))
    moves = "nothing" if abs(below) <= below_err else "mu*"
    assert ("Halving the time step moves %s beyond its error bar" % moves) in FC
    check(FC, r"mu\* = NUM \+- NUM \(weighted mean, :math:`\\chi\^2` = NUM for 7 degrees of freedom\), the "
              r"default NUM error bars below it and the halved time step NUM below", m, e, chi2,
          (m - de["mu"]) / de["mu_err"], (m - dt["mu"]) / dt["mu_err"])
    check(FC, r"the eight P\* = 3 points are one value, NUM \+- NUM \(:math:`\\chi\^2` = NUM for 7", m, e, chi2)


def test_flow_curves_sensitivity_force_law_shifts():
    d3, d2 = sens("3", "default"), sens("2", "default")
    ct3, ct2 = _shift(d3, sens("3", "coulomb_total")), _shift(d2, sens("2", "coulomb_total"))
    cz3, cz2 = _shift(d3, sens("3", "cap_zero")), _shift(d2, sens("2", "cap_zero"))
    check(FC, r"mu\* falls by NUM \+- NUM at P\* = 3, to NUM \+- NUM \(the paper's simulation: 0\.294\), and by NUM "
              r"\+- NUM at P\* = 2, to NUM \+- NUM \(the paper's: 0\.364\)", *ct3, sens("3", "coulomb_total")["mu"],
          sens("3", "coulomb_total")["mu_err"], *ct2, sens("2", "coulomb_total")["mu"], sens("2", "coulomb_total")["mu_err"])
    check(FC, r"it falls by NUM \+- NUM, to NUM \+- NUM \(the paper's 0\.294\), and by NUM \+- NUM at P\* = 2, to NUM "
              r"\+- NUM \(the paper's 0\.364\)", *cz3, sens("3", "cap_zero")["mu"], sens("3", "cap_zero")["mu_err"],
          *cz2, sens("2", "cap_zero")["mu"], sens("2", "cap_zero")["mu_err"])
    check(FC, r"lower mu\* by NUM-NUM at P\* = 3 and NUM-NUM at 2", min(ct3[0], cz3[0]), max(ct3[0], cz3[0]),
          min(ct2[0], cz2[0]), max(ct2[0], cz2[0]))
    r = ct2[0] / ct3[0]
    check(FC, r"the two falls are in the ratio NUM \+- NUM", r, r * ((ct2[1] / ct2[0]) ** 2 + (ct3[1] / ct3[0]) ** 2) ** 0.5)


def test_flow_curves_sensitivity_stiffness():
    d, k3, k5 = sens("3", "default"), sens("3", "kappa1e3"), sens("3", "kappa1e5")
    check(FC, r"depend on it: NUM \+- NUM \(NUM \+- NUM\) at 1e3 and NUM \+- NUM \(NUM \+- NUM\) at 1e5, against the "
              r"default's NUM at 1e4", k3["mu"], k3["mu_err"], *_shift(k3, d), k5["mu"], k5["mu_err"], *_shift(k5, d),
          d["mu"])
    c = (k3["phi"] - d["phi"]) / (1e-3 - 1e-4)
    check(FC, r"as :math:`1/\\kappa`: NUM, NUM and NUM \(shifts NUM \+- NUM and NUM \+- NUM from the default\); "
              r":math:`\\Phi_\\infty \+ c/\\kappa` through the first two \(c = NUM\) gives NUM at 1e5",
          k3["phi"], d["phi"], k5["phi"], *_shift(k3, d, "phi"), *_shift(k5, d, "phi"), c, d["phi"] - c * 9e-5)


def test_flow_curves_viscous_rise():
    from granular_wet import campaign
    rows = _rows("viscosity.csv")

    def row(P, I, variant):
        got = [r for r in rows if r["Pstar"] == P and r["variant"] == variant and "%.1g" % float(r["I"]) == I]
        assert len(got) == 1, (P, I, variant)
        return {k: float(got[0][k]) for k in ("mu", "mu_err")}

    rise = {}
    for P in ("3", "2"):
        vals = []
        for I in ("0.003", "0.01", "0.03", "0.1"):
            a, b = row(P, I, "visc"), row(P, I, "default")
            vals += campaign.relative_change(a["mu"], a["mu_err"], b["mu"], b["mu_err"])
            rise[P, I] = vals[-2] / 100
        check(FC, r"P\* = P NUM \+- NUM % NUM \+- NUM % NUM \+- NUM % NUM \+- NUM %".replace(" P ", " %s " % P), *vals)
    import math
    slope = {P: math.log(rise[P, "0.01"] / rise[P, "0.003"]) / math.log(0.01 / 0.003) for P in ("2", "3")}
    check(FC, r"at P\* = 3 the rise is steeper between I = 0\.003 and 0\.01, slope NUM", slope["3"])
    (p3, p2) = find(FC, r"puts the rise there at about NUM % \(P\* = 3\) and NUM % \(P\* = 2\)")
    for got, P in ((p3, "3"), (p2, "2")):
        assert abs(float(got) - 100 * rise[P, "0.003"] * (0.001 / 0.003) ** slope[P]) <= 0.5, (P, got)
    check(FC, r"the ratio of the rises is NUM at I = 0\.003", rise["2", "0.003"] / rise["3", "0.003"])



def test_flow_curves_reruns_table_is_compare_txt():
    # the table of "The reruns": each rerun in results/campaign against its first run in campaign_fixed/before
    fixed = os.path.join(RESULTS, "campaign_fixed")
    cmp = {}
    with open(os.path.join(fixed, "compare.txt")) as f:
        for line in f.readlines()[1:]:
            w = line.split()
            cmp[w[0], w[2]] = (float(w[-2]), float(w[-1]))
    for label, tag in (("P* = 0.5, 0.003", "I0.003_P0.5"), ("P* = 2, 0.003", "I0.003_P2"), ("P* = 3, 0.003", "I0.003_P3"),
                       ("P* = 3, 0.01", "I0.01_P3"), ("P* = 2, 0.01", "I0.01_P2_N4000")):
        assert os.path.isdir(os.path.join(fixed, "before", tag)), tag
        want = [v for q in ("nb", "open", "mu", "phi", "Z") for v in cmp[tag, q]]
        check(FC, label.replace("*", r"\*").replace(".", r"\.") + " " + " ".join([r"NUM \(NUM\)"] * 5), *want)


# ---------------------------------------------------------------- doc/error_vs_cost.rst, the coverage
EC = _text("doc/error_vs_cost.rst")


def _win(I, q, strain, name="coverage_windows.csv"):
    got = [r for r in _rows(name) if r["I"] == I and r["quantity"] == q and r["strain"] == strain]
    assert len(got) == 1, (I, q, strain)
    return {k: float(v) for k, v in got[0].items() if k not in ("I", "quantity", "strain")}


def test_error_vs_cost_windows_at_i_01():
    w = {s: _win("0.1", "mu", s) for s in ("1", "1.5", "2", "3", "4")}
    check(EC, r"At I = 0\.1 it does not: over 1 strain it is NUM of the real deviation and covers NUM \(NUM and "
              r"NUM over 1\.5 strains, NUM and NUM over 2, NUM and NUM over 3, NUM and NUM over 4\)",
          *[v for s in ("1", "1.5", "2", "3", "4") for v in (w[s]["ratio_new"], w[s]["cover_new"])])
    # the rule: shorter than 3 slow times (10 I = 1 strain here) is a lower bound, 3 and longer is not
    assert [w[s]["lower_frac"] for s in ("1", "1.5", "2", "3", "4")] == [1, 1, 1, 0, 0]
    check(EC, r"3 is where the windows at I = 0\.1 reach their real deviation \(NUM; coverage NUM over 3 strains, "
              r"NUM over 4\)", w["3"]["ratio_new"], w["3"]["cover_printed"], w["4"]["cover_printed"])
    low = [_win(I, "mu", "1") for I in ("0.03", "0.01", "0.003", "0.001")]
    check(EC, r"at I <= 0\.03 the corrected error covers NUM-NUM of 1-strain windows \(NUM-NUM uncorrected\)",
          min(r["cover_new"] for r in low), max(r["cover_new"] for r in low),
          min(r["cover_old"] for r in low), max(r["cover_old"] for r in low))
    check(EC, r"NUM at 1 response time \(I = 0\.1, 1 strain\), NUM at 3, NUM at 3\.3 \(I = 0\.03, 1 strain\)",
          w["1"]["ratio_new"], w["3"]["ratio_new"], _win("0.03", "mu", "1")["ratio_new"])
    floor = [_win(I, "mu", "1")["ratio_floor"] for I in ("0.1", "0.03")]
    check(EC, r"gives error bars NUM-NUM times the real deviation at I >= 0\.03 over 1 strain", min(floor), max(floor))
    other = [_win("0.1", q, s) for q in ("s12c", "muc") for s in ("1", "3")]
    check(EC, r"show the same deficit \(NUM-NUM at 1 strain, NUM-NUM at 3, at I = 0\.1\)",
          min(other[0]["ratio_new"], other[2]["ratio_new"]), max(other[0]["ratio_new"], other[2]["ratio_new"]),
          min(other[1]["ratio_new"], other[3]["ratio_new"]), max(other[1]["ratio_new"], other[3]["ratio_new"]))


def test_error_vs_cost_controller_windows():
    rows = {r["variant"]: r for r in _rows("coverage_windows_controller.csv") if r["strain"] == "1"}
    check(EC, r"I = 0\.1 is NUM and NUM of their real deviation, against NUM at the default \*tau\* \(and NUM with "
              r"\*every\* 10", *[float(rows[v]["ratio_new"]) for v in ("tau 1", "tau 2", "default (tau 10)", "every 10")])


def test_fix_flow_stats_slow_factor():
    text = _text("doc/fix_flow_stats.rst")
    w = [_win("0.1", "mu", s)["ratio_new"] for s in ("1", "2", "3")]
    check(text, r"over windows of 1, 2 and 3 slow times is NUM, NUM and NUM of their real deviation", *w)


def test_error_vs_cost_replicas_at_i_003():
    rows = [r for r in _rows("coverage_replicas.csv") if r["point"].startswith("I = 0.03,")]
    for q, name in (("mu", "mu\\*"), ("phi", "Phi")):
        rs = [r for r in rows if r["quantity"] == q]
        assert rs and all(float(r["lower_frac"]) == 0.0 for r in rs)  # printed as error bars
        ratio = [float(r["rms_new"]) / float(r["spread"]) for r in rs]
        cov = [float(r["cover_new"]) for r in rs]
        pat = {"mu": r"the corrected error of mu\*, printed as an error bar, is NUM-NUM times the spread of the runs' "
                     r"means over 1 to NUM strains and covers NUM-NUM of them",
               "phi": r"and that of Phi NUM-NUM times, covering NUM-NUM\."}[q]
        vals = [min(ratio), max(ratio)] + ([max(float(r["strain"]) for r in rs)] if q == "mu" else []) + [min(cov), max(cov)]
        check(EC, pat, *vals)



def test_error_vs_cost_windows_of_phi():
    rows = [_win(I, "phi", s) for I in ("0.1", "0.03", "0.01") for s in ("1", "1.5")]
    vals = [f(r[k] for r in rows) for k in ("ratio_old", "cover_old", "ratio_new", "cover_new") for f in (min, max)]
    got = find(EC, r"For Phi the uncorrected error was NUM-NUM of the real deviation over 1-1\.5 strains \(the rms "
                   r"error over the rms deviation from the whole mean\) and covered NUM-NUM of the windows at I >= 0\.01; "
                   r"the corrected error is NUM-NUM times the real deviation and covers NUM-NUM")
    # the ratios are printed to one or two decimals, the coverages as measured
    assert all(printed_as(g, v) for g, v in zip(got, vals)), (got, [round(v, 4) for v in vals])


# ---------------------------------------------------------------- doc/hypotheses.rst, the virtual rheometer
HY = _text("doc/hypotheses.rst")


def _cells():
    """Every row of shear_cell.csv, its numeric fields as floats."""
    with open(os.path.join(ROOT, "examples", "shear_cell", "results", "shear_cell.csv")) as f:
        return [_numbers(r) for r in csv.DictReader(f)]


def _cell(tag):
    got = [r for r in _cells() if r["tag"] == tag]
    assert len(got) == 1, tag
    return got[0]


def _local_I(tag):
    """A cell point's local I over its apparent one: (its first bin above 0.1 H, its largest below 0.9 H)."""
    r = {x["tag"]: x for x in hypotheses.cell_points()}[tag]
    pr = r["profile"]
    eta = (pr["y"] - r["ybot"]) / pr["H"]
    ratio = np.asarray(pr["I"])[(eta > 0.1) & (eta < 0.9)] / pr["I_app"]
    return ratio[0], ratio.max()


def _cell_rise(hi, lo):
    """The cell's rise of its excess from lo to hi, (1 + e_hi)/(1 + e_lo) - 1, and its error (both in %)."""
    r = (1 + hi["excess"]) / (1 + lo["excess"])
    return 100 * (r - 1), 100 * r * math.hypot(hi["excess_err"] / (1 + hi["excess"]), lo["excess_err"] / (1 + lo["excess"]))


def test_hypotheses_cell_at_the_experiments_width():
    wide = [_cell("I0.1_P%s_Lz48" % p) for p in ("dry", "2", "3")]
    narrow = [_cell("I0.1_P%s" % p) for p in ("dry", "2", "3")]
    le = [point(p, "0.1")["mu"] for p in ("dry", "2", "3")]
    check(HY, r"read at I = 0\.1 a side share of NUM, a third of NUM-NUM, and an excess over the Lees-Edwards curve "
              r"of NUM \+- NUM % dry, NUM \+- NUM % at P\* = 2 and NUM \+- NUM % at P\* = 3, against NUM \+- NUM %, "
              r"NUM \+- NUM % and NUM \+- NUM % at :math:`L_z` = 16",
          wide[0]["side"],
          min(r["side"] for r in narrow), max(r["side"] for r in narrow),
          *[v for r in wide + narrow for v in (100 * r["excess"], 100 * r["excess_err"])])
    check(HY, r"The top wall reads 3 to 9 % more mu\* than the Lees-Edwards curve at the same I: NUM \+- NUM % dry, "
              r"NUM \+- NUM % at P\* = 2 and NUM \+- NUM % at P\* = 3 at I = 0\.1",
          *[v for r in narrow for v in (100 * r["excess"], 100 * r["excess_err"])])
    lz16 = [r for r in _cells() if "_" not in r["tag"].split("_", 1)[1]]
    assert len(lz16) >= 10 and round(min(100 * r["excess"] for r in lz16)) == 3 and \
        round(max(100 * r["excess"] for r in lz16)) == 9
    check(HY, r"The side walls' friction is the larger part: NUM-NUM of the normal force at every point",
          min(r["side"] for r in lz16), max(r["side"] for r in lz16))
    d = narrow[0]
    check(HY, r"\(dry, I = 0\.1: NUM \+ NUM = NUM against NUM \+- NUM\)", d["mub"], d["side"], d["mub"] + d["side"],
          d["mu"], d["mu_err"])
    check(README, r"an excess over the Lees-Edwards mu\* of NUM % dry and NUM / NUM % at P\* = 2 / 3 at I = 0\.1",
          *[100 * r["excess"] for r in wide])
    assert max(r["side"] for r in wide) - min(r["side"] for r in wide) < 5e-4  # printed as one value
    check(HY, r"The top wall's mu\* exceeds the Lees-Edwards one by NUM, NUM and NUM, comparable to the side walls' share",
          *[r["mu"] - m for r, m in zip(wide, le)])
    below = [100 * (1 - r["mub"] / m) for r, m in zip(wide, le)]
    check(HY, r"the bottom wall reads NUM-NUM % below the Lees-Edwards mu\* \(NUM, NUM, NUM\)\. The plates carry "
              r"NUM-NUM of the normal force", min(below), max(below), *[r["mub"] for r in wide],
          min(r["plates"] for r in wide), max(r["plates"] for r in wide))
    smaller = [100 * (1 - w["excess"] / n["excess"]) for w, n in zip(wide, narrow)]
    check(HY, r"where it is NUM-NUM % smaller than at a third of it", round(min(smaller), -1), round(max(smaller), -1))
    sig = [(d["excess"] - w["excess"]) / math.hypot(d["excess_err"], w["excess_err"]) for rows in (wide, narrow)
           for d, w in ((rows[0], rows[1]), (rows[0], rows[2]))]
    check(HY, r"\+NUM % dry against \+NUM % and \+NUM % wet at the experiment's width \(NUM and NUM combined error "
              r"bars; NUM and NUM at :math:`L_z` = 16\)", *[100 * r["excess"] for r in wide], *sig)
    # the transient: the first runs' imbalance, the reruns' balance and shift
    first = [hypotheses.cell_imbalance(os.path.join(ROOT, "examples", "shear_cell", "results", "discard1", t,
                                                    "series.txt"))[0] for t in ("I0.1_P%s%s" % (p, w) for p in
                                                                                 ("dry", "2", "3") for w in ("", "_Lz48"))]
    bal = [r["imbalance"] for r in wide + narrow]
    assert all(abs(r["imbalance"]) < r["imbalance_err"] for r in wide + narrow)  # "each within its error bar"
    with open(os.path.join(ROOT, "examples", "shear_cell", "results", "discard1", "compare.txt")) as f:
        shift = [-float(l.split()[8]) for l in f.read().splitlines()[1:] if l.strip()]
    assert len(shift) == 6 and min(shift) > 0
    check(HY, r"read \+NUM to \+NUM of the normal force there \(their flowing grains still gaining momentum\), and a "
              r"top wall NUM-NUM above the reruns", min(first), max(first), min(shift), max(shift))
    check(HY, r"The reruns read NUM to \+NUM, each within its error bar", min(bal), max(bal))
    slow = [_cell(t) for t in ("I0.%s_P%s" % (i, p) for i in ("03", "01") for p in ("dry", "2", "3"))] + \
        [_cell("I0.003_Pdry")]
    within = float(find(HY, r"every point at I <= 0\.03 balances within NUM")[0])
    assert 0.5 * within < max(abs(r["imbalance"]) for r in slow) <= within
    # the rises of the narrow cell's excess
    r03 = [_cell_rise(_cell("I0.1_P%s" % p), _cell("I0.03_P%s" % p)) for p in ("dry", "2", "3")]
    r01 = [_cell_rise(_cell("I0.1_P%s" % p), _cell("I0.01_P%s" % p)) for p in ("dry", "2", "3")]
    check(HY, r"rises from I = 0\.03 to 0\.1 by NUM \+- NUM % dry, NUM \+- NUM % at P\* = 2 and NUM \+- NUM % at P\* = 3, "
              r"from I = 0\.01 to 0\.1 by NUM \+- NUM %, NUM \+- NUM % and NUM \+- NUM % \(the I = 0\.01 excesses: "
              r"\+NUM \+- NUM %, \+NUM \+- NUM %, \+NUM \+- NUM %",
          *[v for r in r03 + r01 for v in r],
          *[v for p in ("dry", "2", "3") for v in (100 * _cell("I0.01_P%s" % p)["excess"],
                                                   100 * _cell("I0.01_P%s" % p)["excess_err"])])
    gaps = [(w[0] - d[0], math.hypot(w[1], d[1])) for rs in (r03, r01) for w, d in ((rs[1], rs[0]), (rs[2], rs[0]))]
    check(HY, r"the wet rises exceed the dry ones by NUM to NUM % \(at most NUM combined error bars\)",
          min(g for g, _ in gaps), max(g for g, _ in gaps), max(g / e for g, e in gaps))
    lo, hi = _cell("I0.003_Pdry"), _cell("I0.1_Pdry")
    check(HY, r"are the dry one, finished: NUM \+- NUM % \(the error a lower bound, no plateau\), so that the dry "
              r"cell's excess rises by NUM \+- NUM % from I = 3e-3 to 0\.1", 100 * lo["excess"], 100 * lo["excess_err"],
          *_cell_rise(hi, lo))
    assert not lo["mu_plateau"]


def _clue(n):
    with open(os.path.join(RESULTS, "clue%d" % n, "flowcurve.csv")) as f:
        return {r["tag"]: _numbers(r) for r in csv.DictReader(f)}


def test_hypotheses_clue2_so_far():
    c2 = _clue(2)
    mig = {(P, I): c2["I%s_P%s_mig" % (I, P)] for P in ("3", "2") for I in ("0.1", "0.03")}
    fix = {(P, I): point(P, I) for P, I in mig}
    pct = {k: 100 * (mig[k]["mu"] / fix[k]["mu"] - 1) for k in mig}
    check(HY, r"Migration lowers mu\* by NUM and NUM % at I = 0\.1 \(P\* = 3 and 2\) and by NUM and NUM % at I = 0\.03 "
              r"\(NUM-NUM combined error bars\), with NUM-NUM % fewer bridges per grain than the fixed-volume points "
              r"\(NUM-NUM against NUM-NUM\)",
          -pct["3", "0.1"], -pct["2", "0.1"], -pct["3", "0.03"], -pct["2", "0.03"],
          min(abs(_shift(mig[k], fix[k])[0]) / _shift(mig[k], fix[k])[1] for k in mig),
          max(abs(_shift(mig[k], fix[k])[0]) / _shift(mig[k], fix[k])[1] for k in mig),
          min(100 * (1 - mig[k]["nb"] / fix[k]["nb"]) for k in mig), max(100 * (1 - mig[k]["nb"] / fix[k]["nb"]) for k in mig),
          min(m["nb"] for m in mig.values()), max(m["nb"] for m in mig.values()),
          min(f["nb"] for f in fix.values()), max(f["nb"] for f in fix.values()))
    slower = {P: 100 * (1 - (mig[P, "0.1"]["mu"] / mig[P, "0.03"]["mu"]) / (fix[P, "0.1"]["mu"] / fix[P, "0.03"]["mu"]))
              for P in ("3", "2")}
    check(HY, r"0\.1 mu\* rises NUM and NUM % slower than with fixed volumes", slower["3"], slower["2"])
    m3, f3, m2, f2 = c2["I0.01_P3_mig"], point("3", "0.01"), c2["I0.01_P2_mig"], point("2", "0.01")
    check(HY, r"At I = 0\.01 \(finished\) it is lower by NUM and NUM % \(P\* = 3 and 2; NUM and NUM combined error bars, "
              r"the latter's a lower bound: no plateau\), with NUM and NUM bridges per grain against NUM and NUM",
          100 * (1 - m3["mu"] / f3["mu"]), 100 * (1 - m2["mu"] / f2["mu"]), -_shift(m3, f3)[0] / _shift(m3, f3)[1],
          -_shift(m2, f2)[0] / _shift(m2, f2)[1], m3["nb"], m2["nb"], f3["nb"], f2["nb"])
    assert m3["mu_plateau"] and not m2["mu_plateau"]
    faster = {P: 100 * ((c2["I0.1_P%s_mig" % P]["mu"] / c2["I0.01_P%s_mig" % P]["mu"]) /
                        (point(P, "0.1")["mu"] / point(P, "0.01")["mu"]) - 1) for P in ("3", "2")}
    check(HY, r"From I = 0\.01 to 0\.1 mu\* rises NUM and NUM % faster with migration than with fixed volumes \(from "
              r"0\.03, NUM and NUM % slower\)", faster["3"], faster["2"], slower["3"], slower["2"])
    check(README, r"lowers mu\* by 1-NUM % from I = 0\.01 to 0\.1", 100 * (1 - m2["mu"] / f2["mu"]))
    recs = {r["tag"]: r for r in hypotheses.clue_points(os.path.join(ROOT, "examples", "flow_curves", "clue2.json"),
                                                        os.path.join(RESULTS, "clue2"))}
    unit = {P: float(recs["I0.01_P%s_mig" % P]["point"]["film"]) / (f["nb"] / 2) for P, f in (("3", f3), ("2", f2))}
    drifts = [recs["I%s_P%s_mig" % (I, P)]["drift"] / unit[P] if I == "0.01" else None
              for I in ("0.1", "0.03", "0.01") for P in ("3", "2")]
    check(HY, r"there the films' spread drifts by \+NUM and \+NUM V, the latter a tenth of the films' standard "
              r"deviation \(NUM V\) and the largest of the six points", drifts[4], drifts[5], m2["film_sd"] / unit["2"])
    six = [abs(recs["I%s_P%s_mig" % (I, P)]["drift"]) for I in ("0.1", "0.03", "0.01") for P in ("3", "2")]
    assert max(six) == abs(recs["I0.01_P2_mig"]["drift"])
    # I = 3e-3 at P* = 3, and the rise from there
    m, f = c2["I0.003_P3_mig"], point("3", "0.003")
    u = float(recs["I0.003_P3_mig"]["point"]["film"]) / (f["nb"] / 2)
    assert recs["I0.003_P3_mig"]["done"] and not m["mu_plateau"]
    check(HY, r"At I = 3e-3, P\* = 3 \(finished, 3 steady strains, no plateau\) migration lowers mu\* by NUM %, with fewer "
              r"and fuller bridges \(NUM per grain against NUM, the mean bridge NUM V\) and the films' spread growing "
              r"through the window by \+NUM V, the largest of the points",
          100 * (1 - m["mu"] / f["mu"]), m["nb"], f["nb"], m["vbridge"] / u, recs["I0.003_P3_mig"]["drift"] / u)
    assert recs["I0.003_P3_mig"]["drift"] > max(six)
    curves = hypotheses.le_curves()
    rises = hypotheses.clue_rises(list(recs.values()), curves, hypotheses.fitted(curves))
    hi = [r for r in rises if r["tag"] == "I0.1_P3_mig"][0]
    assert hi["rise_done"]
    check(HY, r"The rise of mu\* from I = 3e-3 to 0\.1 with migration is \+NUM \+- NUM % over the fixed-volume one",
          100 * hi["rise"], 100 * hi["rise_err"])
    check(HY, r"contradicts at P\* = 3: the rise from I = 3e-3 to 0\.1 is \+NUM \+- NUM % over the fixed-volume one",
          100 * hi["rise"], 100 * hi["rise_err"])
    check(README, r"at P\* = 3 its mu\* rises from I = 0\.003 to 0\.1 by \+NUM \+- NUM % more than with fixed volumes",
          100 * hi["rise"], 100 * hi["rise_err"])


def test_hypotheses_clue4_so_far():
    c4 = _clue(4)
    d = {P: [c4["I0.1_P%s_%s" % (P, v)]["mu"] - point(P, "0.1")["mu"] for v in ("willett", "rabinovich", "soulie",
                                                                            "rupwillett")] for P in ("3", "2")}
    check(HY, r"move mu\* by NUM to NUM from Maugis's at P\* = 3 and by NUM to NUM at P\* = 2 \(NUM to NUM % and NUM to NUM %\)",
          min(d["3"]), max(d["3"]), min(d["2"]), max(d["2"]),
          100 * min(d["3"]) / point("3", "0.1")["mu"], 100 * max(d["3"]) / point("3", "0.1")["mu"],
          100 * min(d["2"]) / point("2", "0.1")["mu"], 100 * max(d["2"]) / point("2", "0.1")["mu"])
    # the mu*(3e-3) that the paper's rise needs (the report's column) against the campaign's there
    curves = hypotheses.le_curves()
    rows = hypotheses.clue4_rows(hypotheses.clue_rises(hypotheses.clue_points(
        os.path.join(ROOT, "examples", "flow_curves", "clue4.json"), os.path.join(RESULTS, "clue4")), curves,
        hypotheses.fitted(curves)), curves, hypotheses.fitted(curves))
    need = {P: [w["need_lo"] for w in rows if w["Pstar"] == float(P) and w["variant"] in
                ("willett", "rabinovich", "soulie", "rupwillett")] for P in ("3", "2")}
    assert all(len(v) == 4 for v in need.values())
    pct = {(v, P): 100 * (c4["I0.1_P%s_%s" % (P, v)]["mu"] / point(P, "0.1")["mu"] - 1) for v in ("spread", "V1e-4", "V1e-2")
           for P in ("3", "2")}
    check(HY, r"The spread of volumes moves mu\* at I = 0\.1 by NUM and NUM %", pct["spread", "3"], pct["spread", "2"])
    check(HY, r"lowers it by NUM and NUM %, V = :math:`10\^\{-2\}a\^3` raises it by NUM and NUM %", -pct["V1e-4", "3"],
          -pct["V1e-4", "2"], pct["V1e-2", "3"], pct["V1e-2", "2"])
    big = {w["Pstar"]: w["need_lo"] for w in rows if w["variant"] == "V1e-2"}
    lo = {P: point(P, "0.003")["mu"] for P in ("3", "2")}
    check(HY, r"the paper's rise needs :math:`\\mu\^\*\(3\\cdot10\^\{-3\}\)` = NUM at P\* = 3 and NUM at P\* = 2, the latter the "
              r"campaign's value at V = :math:`10\^\{-3\}a\^3` \(NUM\)", big[3.0], big[2.0], lo["2"])
    v2 = {w["Pstar"]: w for w in rows if w["variant"] == "V1e-2"}
    assert all(v2[P]["lo"]["done"] and v2[P]["hi"]["done"] for P in (3.0, 2.0))
    check(HY, r"read NUM and NUM, \+NUM and \+NUM % over the campaign's, as much as at I = 0\.1, so that the excess "
              r"rise is NUM \+- NUM % at P\* = 3 and \+NUM \+- NUM % at P\* = 2",
          v2[3.0]["lo"]["mu"], v2[2.0]["lo"]["mu"], 100 * v2[3.0]["lo"]["excess"], 100 * v2[2.0]["lo"]["excess"],
          100 * v2[3.0]["rise"], 100 * v2[3.0]["rise_err"], 100 * v2[2.0]["rise"], 100 * v2[2.0]["rise_err"])
    check(HY, r"raises mu\* by NUM-NUM % at I = 3e-3 and NUM-NUM % at 0\.1 \(excess rise NUM \+- NUM % and \+NUM \+- NUM %\)",
          100 * v2[3.0]["lo"]["excess"], 100 * v2[2.0]["lo"]["excess"], 100 * v2[3.0]["hi"]["excess"],
          100 * v2[2.0]["hi"]["excess"], 100 * v2[3.0]["rise"], 100 * v2[3.0]["rise_err"],
          100 * v2[2.0]["rise"], 100 * v2[2.0]["rise_err"])
    sp = [w for w in rows if w["variant"] == "spread" and w["Pstar"] == 3.0][0]
    assert sp["lo"]["done"] and sp["hi"]["done"]
    check(HY, r"at P\* = 3 its point at I = 3e-3 \(finished\) reads NUM, the campaign's value, so that its excess rise is "
              r"NUM \+- NUM %", sp["lo"]["mu"], 100 * sp["rise"], 100 * sp["rise_err"])
    assert round(sp["lo"]["mu"], 3) == round(point("3", "0.003")["mu"], 3)
    check(README, r"raises mu\* by NUM-NUM % at I = 0\.003 and NUM-NUM % at 0\.1", 100 * v2[3.0]["lo"]["excess"],
          100 * v2[2.0]["lo"]["excess"], 100 * v2[3.0]["hi"]["excess"], 100 * v2[2.0]["hi"]["excess"])
    check(HY, r"grows with the curve at P\* = 2, NUM \+- NUM against NUM \+- NUM\)", v2[2.0]["dmu"], v2[2.0]["dmu_err"],
          v2[2.0]["dmu_le"], v2[2.0]["dmu_le_err"])
    check(HY, r"to NUM-NUM \(P\* = 3\) and NUM-NUM \(P\* = 2\), NUM-NUM % and NUM-NUM % below the campaign's Maugis "
              r"values there \(NUM and NUM\)", min(need["3"]), max(need["3"]), min(need["2"]), max(need["2"]),
          100 * (1 - max(need["3"]) / lo["3"]), 100 * (1 - min(need["3"]) / lo["3"]),
          100 * (1 - max(need["2"]) / lo["2"]), 100 * (1 - min(need["2"]) / lo["2"]), lo["3"], lo["2"])


def test_hypotheses_cell_profiles():
    got = {tag: _local_I(tag) for tag in ("I0.1_Pdry", "I0.1_Pdry_Lz48")}
    check(HY, r"the local I from about NUM I near the bottom wall to NUM I \(dry; dashed in the profiles' figure\), "
              r"against NUM to NUM I at :math:`L_z` = 16", *got["I0.1_Pdry_Lz48"], *got["I0.1_Pdry"])
    check(HY, r"the local I grows from about NUM I near the bottom wall to NUM I at 0\.6-0\.8 H", *got["I0.1_Pdry"])


def test_hypotheses_cell_twice_as_high():
    hi, lo = _cell("I0.1_Pdry_H24"), _cell("I0.1_Pdry")
    check(HY, r"CPU\) is not steady after its 12 strains of transient: its flowing grains still gain momentum "
              r"through the whole window \(top - bottom - side = \+NUM \+- NUM\)", hi["imbalance"], hi["imbalance_err"])
    assert hi["imbalance"] > 2 * hi["imbalance_err"]  # "not steady"
    check(HY, r"Its top wall reads NUM \+- NUM, NUM % above the H = 12 cell's NUM \+- NUM, and the bottom and side walls "
              r"NUM between them", hi["mu"], hi["mu_err"], 100 * (hi["mu"] / lo["mu"] - 1), lo["mu"], lo["mu_err"],
          hi["mub"] + hi["side"])
    pr = {x["tag"]: x for x in hypotheses.cell_points()}["I0.1_Pdry_H24"]["profile"]
    check(HY, r"no band either \(\*w80\* NUM, core rate NUM, the local I from about NUM to NUM I", pr["w80"], pr["core"],
          *_local_I("I0.1_Pdry_H24"))
    check(HY, r"dry point at H = 24 \(``I0\.1_Pdry_H24``: :math:`L_z` = 32, the side walls' share as at H = 12, NUM "
              r"grains, NUM s of", None, hi["cpu_s"])
