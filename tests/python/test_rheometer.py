# GRANULAR_WET (GPL-2.0): eq. 7a-c of the paper for the cells A1 and A2, worked by hand.
import math

import pytest

from granular_wet import rheometer as rh

T, FN, OMEGA, H = 0.01, 5.0, 0.1, 0.01  # N m, N, rad/s, m


def test_A1_by_hand():
    # A1: Ri = 0.021 m, Re = 0.045 m; x = Ri/Re = 0.466667, x^2 = 0.217778, x^3 = 0.101630
    # Re^2 = 2.025e-3 m^2, Re^3 = 9.1125e-5 m^3
    # sigma12 = 3 T / (2 pi Re^3 (1 - x^3)) = 0.03 / (2 pi 9.1125e-5 0.898370) = 0.03 / 5.14367e-4 = 58.324 Pa
    # sigma22 = Fn / (pi Re^2 (1 - x^2)) = 5 / (pi 2.025e-3 0.782222) = 5 / 4.97628e-3 = 1004.77 Pa
    # gamma_dot = 3 Re omega / (4 H (1 - x^3)) = 0.0135 / (0.04 0.898370) = 0.0135 / 0.0359348 = 0.375680 1/s
    s12, s22, g = rh.forward(rh.A1, T, FN, OMEGA, H)
    assert s12 == pytest.approx(58.324, rel=1e-4)
    assert s22 == pytest.approx(1004.77, rel=1e-5)
    assert g == pytest.approx(0.375680, rel=1e-5)


def test_A2_by_hand():
    # A2: Ri = 0.038 m, Re = 0.062 m; x = 0.612903, x^2 = 0.375650, x^3 = 0.230237
    # Re^2 = 3.844e-3 m^2, Re^3 = 2.38328e-4 m^3
    # sigma12 = 0.03 / (2 pi 2.38328e-4 0.769763) = 0.03 / 1.152688e-3 = 26.026 Pa
    # sigma22 = 5 / (pi 3.844e-3 0.624350) = 5 / 7.539822e-3 = 663.146 Pa
    # gamma_dot = 3 0.062 0.1 / (4 0.01 0.769763) = 0.0186 / 0.0307905 = 0.604082 1/s
    s12, s22, g = rh.forward("A2", T, FN, OMEGA, H)
    assert s12 == pytest.approx(26.026, rel=1e-4)
    assert s22 == pytest.approx(663.146, rel=1e-5)
    assert g == pytest.approx(0.604082, rel=1e-5)


def test_stress_is_torque_over_annulus_integral():
    # Uniform sigma12 over the annulus: T = int_Ri^Re sigma12 r 2 pi r dr (midpoint rule here),
    # so the 2 pi of 7a is required (the extracted paper text lacks it).
    c, s12 = rh.A1, 40.0
    n = 20000
    dr = (c.Re - c.Ri) / n
    torque = sum(s12 * 2 * math.pi * (c.Ri + (k + 0.5) * dr) ** 2 * dr for k in range(n))
    assert rh.shear_stress(c, torque) == pytest.approx(s12, rel=1e-7)
    # and sigma22 times the annulus area is the normal force
    assert rh.normal_stress(c, 900.0 * c.area) == pytest.approx(900.0, rel=1e-12)


def test_shear_rate_variants():
    # Plate-plate limit Ri -> 0: "paper" and "torque" definitions coincide (3 Re omega / 4H).
    plate = rh.Cell("plate", 0.0, 0.05)
    assert rh.shear_rate(plate, 1.0, 0.01, "paper") == pytest.approx(0.75 * 0.05 / 0.01)
    assert rh.shear_rate(plate, 1.0, 0.01, "torque") == pytest.approx(0.75 * 0.05 / 0.01)
    # Thin gap Ri -> Re: the true rate is Re omega / H; "torque" and "area" tend to it.
    thin = rh.Cell("thin", 0.0499, 0.05)
    for d in ("torque", "area"):
        assert rh.shear_rate(thin, 1.0, 0.01, d) == pytest.approx(5.0, rel=2e-3)
    # Power balance of the "area" definition: sigma12 gamma_dot V = T omega.
    c = rh.A2
    s12, s22, g = rh.forward(c, T, FN, OMEGA, H, "area")
    assert s12 * g * c.area * H == pytest.approx(T * OMEGA, rel=1e-12)
    with pytest.raises(ValueError):
        rh.shear_rate(c, 1.0, 0.01, "nonsense")


@pytest.mark.parametrize("cell", ["A1", "A2"])
@pytest.mark.parametrize("definition", rh.SHEAR_RATE_DEFINITIONS)
def test_round_trip(cell, definition):
    s12, s22, g = rh.forward(cell, T, FN, OMEGA, H, definition)
    Fn, om, Tq = rh.inverse(cell, s22, g, H, sigma12=s12, definition=definition)
    assert (Fn, om, Tq) == pytest.approx((FN, OMEGA, T), rel=1e-12)


def test_reduced_numbers_by_hand():
    # A1 reading above, polystyrene beads a = 500 um, rho = 1050 kg/m^3, Gamma = 0.047 N/m:
    # F0 = pi Gamma a = pi 0.047 5e-4 = 7.38274e-5 N
    # I = gamma_dot a sqrt(rho/sigma22) = 0.375680 5e-4 sqrt(1050/1004.77) = 1.92022e-4
    # P* = sigma22 a^2 / F0 = 1004.77 2.5e-7 / 7.38274e-5 = 3.40241
    # mu* = 58.324 / 1004.77 = 0.0580475
    I, P, mu = rh.run_to_reduced("A1", T, FN, OMEGA, H, 5e-4, 1050.0, 0.047)
    assert I == pytest.approx(1.92022e-4, rel=1e-5)
    assert P == pytest.approx(3.40241, rel=1e-5)
    assert mu == pytest.approx(0.0580475, rel=1e-5)
    # settings_for inverts it
    Fn, om, Tq = rh.settings_for("A1", I, P, H, 5e-4, 1050.0, 0.047, mu=mu)
    assert (Fn, om, Tq) == pytest.approx((FN, OMEGA, T), rel=1e-10)


def test_viscosity_number_by_hand():
    # the paper's experiment: a = 500 um, rho = 1050 kg/m^3, Gamma = 47 mN/m, eta = 0.5 Pa s
    # P* = 2: sigma22 = 2 pi 0.047 / 5e-4 = 590.62 Pa, a sqrt(rho sigma22) = 5e-4 sqrt(620150) = 0.39375 Pa s
    from granular_wet import rheometer
    assert rheometer.viscosity_number(0.5, 2.0, 5e-4, 1050.0, 0.047) == pytest.approx(0.5 / 0.39375, rel=2e-4)
    # eta* falls as 1/sqrt(P*)
    r = rheometer.viscosity_number(0.5, 3.0, 5e-4, 1050.0, 0.047) / rheometer.viscosity_number(0.5, 2.0, 5e-4, 1050.0, 0.047)
    assert r == pytest.approx((2.0 / 3.0) ** 0.5, rel=1e-12)
