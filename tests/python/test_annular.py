# GRANULAR_WET (GPL-2.0): what an annular cell reports for a known flow curve (granular_wet.annular),
# against the radial averages worked in closed form.
import math

import numpy as np
import pytest

from granular_wet import annular, rheometer as rh


@pytest.mark.parametrize("cell", ["A1", "A2"])
@pytest.mark.parametrize("pstar", [None, 2.0])
def test_linear_flow_curve(cell, pstar):
    # mu = m0 + b I(r), I(r) = I_app r / (f Re): the torque weight r^2 gives <r>_{r^2} = f_torque Re, so
    # the reading is m0 + b I_app f_torque / f: with eq. 7c as printed f_torque / f = 1 - x^4
    # (x = Ri/Re: A1 0.0474, A2 0.1411), with the torque-weighted rate exactly the curve.
    # Phi = p0 + c I reads p0 + c I f_area / f (the sample volume weights r).
    x = rh.CELLS[cell].ratio
    m0, b, p0, c = 0.3, 0.5, 0.6, -0.1
    for I in (0.003, 0.1):
        Ir, mu, phi = annular.reading(cell, lambda i: m0 + b * i, I, pstar, lambda i: p0 + c * i, "paper")
        assert Ir == pytest.approx(I, rel=1e-12)
        assert mu == pytest.approx(m0 + b * I * (1.0 - x ** 4), rel=1e-12)
        fa = rh.shear_rate_factor(cell, "area") / rh.shear_rate_factor(cell, "paper")
        assert phi == pytest.approx(p0 + c * I * fa, rel=1e-12)
        _, mu_t, _ = annular.reading(cell, lambda i: m0 + b * i, I, pstar, None, "torque")
        assert mu_t == pytest.approx(m0 + b * I, rel=1e-12)
    # the bias of the printed eq. 7c is not small in A2: the slope read is 14 % low
    if cell == "A2":
        assert 1.0 - x ** 4 == pytest.approx(0.8589, abs=1e-4)


def test_quadratic_flow_curve():
    # mu = b I^2: the reading is b I^2 <r^2>_{r^2} / (f Re)^2, <r^2>_{r^2} = (3/5)(Re^5 - Ri^5)/(Re^3 - Ri^3)
    c = rh.A1
    f = rh.shear_rate_factor(c, "paper") * c.Re
    r2 = 0.6 * (c.Re ** 5 - c.Ri ** 5) / (c.Re ** 3 - c.Ri ** 3)
    _, mu, _ = annular.reading(c, lambda i: 4.0 * i ** 2, 0.05, 3.0)
    assert mu == pytest.approx(4.0 * 0.05 ** 2 * r2 / f ** 2, rel=1e-12)


def test_constant_curve_reads_itself_and_I_goes_through_eq7c():
    # a rate-independent material reads the same mu*, Phi in any cell: the stress reduction alone (7a, 7b)
    for cell in ("A1", "A2"):
        I, mu, phi = annular.reading(cell, lambda i: 0.25 + 0 * i, 0.01, None, lambda i: 0.61 + 0 * i)
        assert (mu, phi) == pytest.approx((0.25, 0.61), rel=1e-12)
    # the local rate at Re is I_app / f: a curve that is a step at I_app / f (A1: 1/0.835) reads the
    # share of torque beyond that radius, i.e. zero for a step just beyond Re
    f = rh.shear_rate_factor("A1", "paper")
    _, mu, _ = annular.reading("A1", lambda i: np.where(i > 1.001 * 0.01 / f, 1.0, 0.0), 0.01, None)
    assert mu == 0.0
    _, mu, _ = annular.reading("A1", lambda i: np.where(i > 0.999 * 0.01 / f, 1.0, 0.0), 0.01, None, n=400)
    assert 0.0 < mu < 0.01


def test_curves_through_the_points():
    I = np.array([1e-3, 3e-3, 1e-2, 3e-2, 1e-1])
    y = 0.26 + 0.01 * np.log(I / 1e-3)              # linear in ln I: PCHIP keeps it so, between and beyond
    f = annular.log_interpolant(I[::-1], y[::-1])
    assert f(I) == pytest.approx(y, rel=1e-12)
    assert float(f(0.05)) == pytest.approx(0.26 + 0.01 * np.log(50.0), rel=1e-12)
    assert float(f(0.12)) == pytest.approx(0.26 + 0.01 * np.log(120.0), rel=1e-12)
    q, c, chi2 = annular.quadratic_fit(I, 0.3 + 0.2 * I + 3.0 * I ** 2, np.full(5, 1e-3))
    assert c == pytest.approx((0.3, 0.2, 3.0), rel=1e-8) and chi2 < 1e-12
    assert float(q(0.2)) == pytest.approx(0.3 + 0.04 + 0.12, rel=1e-10)


def test_bias_table_sign_for_a_rising_curve():
    # mu* rising with I: the printed 7c overstates the rate, so each cell reads less than the true curve
    mu = lambda i: 0.26 + 0.34 / (1.0 + 0.4 / np.asarray(i))
    phi = lambda i: 0.617 - 0.2 * np.asarray(i)
    rows = annular.bias_table({"dry": (mu, phi)}, I_values=(0.1,), definitions=("paper",))
    assert {r["cell"] for r in rows} == {"A1", "A2"}
    for r in rows:
        assert r["rel"] < 0.0 and math.isfinite(r["dphi"])
    a1, a2 = sorted(rows, key=lambda r: r["cell"])
    assert a2["rel"] < a1["rel"]  # A2 has the larger Ri/Re
