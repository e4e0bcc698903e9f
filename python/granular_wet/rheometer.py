# GRANULAR_WET: analysis tools for DEM of wet granular materials (GPL-2.0).
"""Annular shear cell reduction (paper eq. 7a-c) and conversion to reduced numbers (eq. 1-3). SI units.

sigma12 = 3 T / (2 pi Re^3 [1 - (Ri/Re)^3])       (7a, with the 2 pi the text as extracted lacks)
sigma22 = Fn / (pi Re^2 [1 - (Ri/Re)^2])           (7b)
gamma_dot = 3 Re omega / (4 H [1 - (Ri/Re)^3])     (7c, as printed; see shear_rate for variants)

7a: a uniform shear stress over the annulus Ri < r < Re gives the torque
T = int sigma12 r 2 pi r dr = (2 pi / 3) sigma12 (Re^3 - Ri^3); the extracted text reads
3T / (2 Re^3 [...]), which is a torque per volume, not a stress: the pi was lost. doc/granular_wet_python.rst.
"""
import math
from dataclasses import dataclass


@dataclass(frozen=True)
class Cell:
    name: str
    Ri: float  # inner radius, m
    Re: float  # outer radius, m

    @property
    def ratio(self):
        return self.Ri / self.Re

    @property
    def area(self):
        """Area of the annulus, m^2."""
        return math.pi * (self.Re ** 2 - self.Ri ** 2)


# The paper's two cells (section 3).
A1 = Cell("A1", 0.021, 0.045)
A2 = Cell("A2", 0.038, 0.062)
CELLS = {"A1": A1, "A2": A2}

SHEAR_RATE_DEFINITIONS = ("paper", "torque", "area")


def _cell(cell):
    return CELLS[cell] if isinstance(cell, str) else cell


def shear_rate_factor(cell, definition="paper"):
    """gamma_dot / (Re omega / H) for the local rate r omega / H averaged over the annulus.

    "paper":  3 / (4 [1 - x^3])                  eq. 7c as printed (x = Ri/Re)
    "torque": 3 [1 - x^4] / (4 [1 - x^3])        weighted by r^2 (torque weight); equals "paper"
                                                 for Ri = 0 (plate-plate), below it otherwise
    "area":   2 [1 - x^3] / (3 [1 - x^2])        area mean; with 7a-b it makes sigma12 gamma_dot
                                                 times the sample volume equal the power T omega
    All three are rates (1/s). "paper" is the default so that numbers compare with the paper.
    """
    x = _cell(cell).ratio
    if definition == "paper":
        return 3.0 / (4.0 * (1.0 - x ** 3))
    if definition == "torque":
        return 3.0 * (1.0 - x ** 4) / (4.0 * (1.0 - x ** 3))
    if definition == "area":
        return 2.0 * (1.0 - x ** 3) / (3.0 * (1.0 - x ** 2))
    raise ValueError("shear rate definition must be one of %s" % (SHEAR_RATE_DEFINITIONS,))


def shear_stress(cell, T):
    """sigma12 (Pa) from the torque T (N m), eq. 7a with 2 pi."""
    c = _cell(cell)
    return 3.0 * T / (2.0 * math.pi * c.Re ** 3 * (1.0 - c.ratio ** 3))


def normal_stress(cell, Fn):
    """sigma22 (Pa) from the normal force Fn (N), eq. 7b."""
    c = _cell(cell)
    return Fn / (math.pi * c.Re ** 2 * (1.0 - c.ratio ** 2))


def shear_rate(cell, omega, H, definition="paper"):
    """gamma_dot (1/s) from the rotation rate omega (rad/s) and the sample height H (m), eq. 7c."""
    c = _cell(cell)
    return shear_rate_factor(c, definition) * c.Re * omega / H


def forward(cell, T, Fn, omega, H, definition="paper"):
    """(sigma12, sigma22, gamma_dot) from a rheometer reading (T, Fn, omega, H)."""
    return shear_stress(cell, T), normal_stress(cell, Fn), shear_rate(cell, omega, H, definition)


def inverse(cell, sigma22, gamma_dot, H, sigma12=None, definition="paper"):
    """Rheometer settings for target stresses/rate: returns (Fn, omega) or (Fn, omega, T) if sigma12."""
    c = _cell(cell)
    Fn = sigma22 * math.pi * c.Re ** 2 * (1.0 - c.ratio ** 2)
    omega = gamma_dot * H / (shear_rate_factor(c, definition) * c.Re)
    if sigma12 is None:
        return Fn, omega
    T = sigma12 * 2.0 * math.pi * c.Re ** 3 * (1.0 - c.ratio ** 3) / 3.0
    return Fn, omega, T


def capillary_force_scale(Gamma, a):
    """F0 = pi Gamma a (N): the maximum bridge force between two perfectly wetted beads of diameter a."""
    return math.pi * Gamma * a


def reduced(sigma12, sigma22, gamma_dot, a, rho, Gamma):
    """(I, P*, mu*) from stresses and rate: I = gamma_dot a sqrt(rho/sigma22),
    P* = sigma22 a^2 / F0, mu* = sigma12 / sigma22."""
    I = gamma_dot * a * math.sqrt(rho / sigma22)
    Pstar = sigma22 * a ** 2 / capillary_force_scale(Gamma, a)
    return I, Pstar, sigma12 / sigma22


def run_to_reduced(cell, T, Fn, omega, H, a, rho, Gamma, definition="paper"):
    """Convert a rheometer run (T, Fn, omega, H) to (I, P*, mu*) for beads of diameter a (m),
    density rho (kg/m^3) and liquid surface tension Gamma (N/m)."""
    s12, s22, g = forward(cell, T, Fn, omega, H, definition)
    return reduced(s12, s22, g, a, rho, Gamma)


def settings_for(cell, I, Pstar, H, a, rho, Gamma, mu=None, definition="paper"):
    """Rheometer settings (Fn, omega[, T]) to reach target (I, P*) (and torque for a given mu*)."""
    sigma22 = Pstar * capillary_force_scale(Gamma, a) / a ** 2
    gamma_dot = I * math.sqrt(sigma22 / rho) / a
    return inverse(cell, sigma22, gamma_dot, H, None if mu is None else mu * sigma22, definition)


def viscosity_number(eta, Pstar, a, rho, Gamma):
    """Liquid viscosity eta (Pa s) in the units of the simulations (a = 1, rho = 1, sigma22 = 1):
    eta* = eta / (sigma22 tau0) = eta / (a sqrt(rho sigma22)), with sigma22 = P* F0 / a^2 the normal
    stress at which beads of diameter a (m), density rho (kg/m^3) wetted by a liquid of surface
    tension Gamma (N/m) are sheared at the reduced pressure P*."""
    sigma22 = Pstar * capillary_force_scale(Gamma, a) / a ** 2
    return eta / (a * math.sqrt(rho * sigma22))
