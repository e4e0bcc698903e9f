# GRANULAR_WET: analysis tools for DEM of wet granular materials (GPL-2.0).
"""What an annular shear cell reports for a known flow curve: the radial average of eq. 7a-c.

The lid of an annular cell (inner radius Ri, outer Re, sample height H) turns at omega over a fixed
base; at radius r the sample is sheared at r omega / H, so the local inertial number grows with r:
I(r) = (r omega / H) a sqrt(rho / sigma22). The torque integrates the local shear stress
sigma22 mu*(I(r)) over the annulus with the weight 2 pi r^2, the normal force the (uniform) sigma22,
and the mass in the cell the local solid fraction with the weight 2 pi r. The rheometer then reduces
(T, Fn, omega, H) by eq. 7a-c (granular_wet.rheometer) to one (I, mu*, Phi) as if the sample were
sheared homogeneously. This module makes that reading from a flow curve mu*(I), Phi(I): the bias of
the annular geometry alone, with a shear homogeneous in height and no wall effect.

For a linear mu*(I) = m0 + b I the reading is m0 + b I (1 - x^4) with eq. 7c as printed (x = Ri/Re),
exactly m0 + b I with the torque-weighted rate ("torque"); Phi(I) = p0 + c I reads p0 + c I f_area/f
(doc/hypotheses.rst).
"""
import math

import numpy as np

from . import rheometer

# Beads and liquid of the paper's experiments (section 3.1): only dimensionless results leave this module,
# which do not depend on these; they make the reading go through the rheometer's own SI reduction.
BEAD_A = 5.0e-4        # m
BEAD_RHO = 1050.0      # kg/m^3
GAMMA = 0.047          # N/m
SIGMA_DRY = 900.0      # Pa: the normal stress of the paper's fig. 7 for a dry sample
HEIGHT = 0.01          # m


def _nodes(cell, n):
    """Gauss-Legendre nodes and weights on [Ri, Re]."""
    x, w = np.polynomial.legendre.leggauss(n)
    half = 0.5 * (cell.Re - cell.Ri)
    return half * x + 0.5 * (cell.Re + cell.Ri), half * w


def reading(cell, mu_of_I, I_app, Pstar=None, phi_of_I=None, definition="paper", n=64):
    """(I, mu*, Phi) the cell reports when it is set to the apparent inertial number I_app and its
    sample obeys mu_of_I (and phi_of_I; None: Phi is None) locally. Pstar: the reduced pressure (None:
    dry). The settings come from rheometer.settings_for, the reading from rheometer.run_to_reduced."""
    c = rheometer._cell(cell)
    P = 1.0 if Pstar is None else float(Pstar)
    gamma = GAMMA
    if Pstar is None:  # dry: choose the liquid so that sigma22 is SIGMA_DRY; F0 plays no part
        gamma = SIGMA_DRY * BEAD_A ** 2 / (P * math.pi * BEAD_A)
    sigma22 = P * rheometer.capillary_force_scale(gamma, BEAD_A) / BEAD_A ** 2
    Fn, omega = rheometer.settings_for(c, I_app, P, HEIGHT, BEAD_A, BEAD_RHO, gamma, definition=definition)
    r, w = _nodes(c, n)
    I_r = r * omega / HEIGHT * BEAD_A * math.sqrt(BEAD_RHO / sigma22)
    mu_r = np.asarray(mu_of_I(I_r), dtype=float)
    torque = float(np.sum(w * sigma22 * mu_r * 2.0 * math.pi * r ** 2))
    I, Pr, mu = rheometer.run_to_reduced(c, torque, Fn, omega, HEIGHT, BEAD_A, BEAD_RHO, gamma, definition)
    phi = None
    if phi_of_I is not None:
        phi_r = np.asarray(phi_of_I(I_r), dtype=float)
        phi = float(np.sum(w * phi_r * 2.0 * math.pi * r) / c.area)  # grain volume / sample volume
    return I, mu, phi


def log_interpolant(I, y):
    """y(I) through the measured points, monotone piecewise cubic in ln I (scipy's PCHIP), continued by
    its end cubics a little beyond the points (the cells' radii reach 1.2 I_app)."""
    from scipy.interpolate import PchipInterpolator
    I = np.asarray(I, dtype=float)
    order = np.argsort(I)
    f = PchipInterpolator(np.log(I[order]), np.asarray(y, dtype=float)[order], extrapolate=True)
    return lambda x: f(np.log(np.asarray(x, dtype=float)))


def quadratic_fit(I, y, err):
    """Weighted least-squares y = c0 + c1 I + c2 I^2: (function, (c0, c1, c2), chi2 per degree of freedom)."""
    I = np.asarray(I, dtype=float)
    w = 1.0 / np.asarray(err, dtype=float)
    A = np.vstack([np.ones_like(I), I, I ** 2]).T
    c = np.linalg.lstsq(A * w[:, None], np.asarray(y, dtype=float) * w, rcond=None)[0]
    chi2 = float(np.sum(((A @ c - y) * w) ** 2)) / max(len(I) - 3, 1)
    return (lambda x: c[0] + c[1] * np.asarray(x, dtype=float) + c[2] * np.asarray(x, dtype=float) ** 2), tuple(c), chi2


def bias_table(curves, cells=("A1", "A2"), I_values=(0.003, 0.01, 0.03, 0.1), definitions=("paper", "torque")):
    """Rows of what each cell reports against the true curve. curves: {P*-label: (mu_fn, phi_fn)},
    P*-label 'dry' or a number. Each row: Pstar, cell, definition, I, mu_true, mu_read, rel (mu_read /
    mu_true(I_read) - 1), phi_true, phi_read, dphi."""
    rows = []
    for label, (mu_fn, phi_fn) in curves.items():
        P = None if str(label) == "dry" else float(label)
        for cell in cells:
            for d in definitions:
                for I in I_values:
                    Ir, mur, phir = reading(cell, mu_fn, I, P, phi_fn, d)
                    mut = float(mu_fn(Ir))
                    pht = float(phi_fn(Ir))
                    rows.append({"Pstar": label, "cell": cell, "definition": d, "I": Ir, "mu_true": mut,
                                 "mu_read": mur, "rel": mur / mut - 1.0, "phi_true": pht, "phi_read": phir,
                                 "dphi": phir - pht})
    return rows
