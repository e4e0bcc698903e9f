# GRANULAR_WET: analysis tools for DEM of wet granular materials (GPL-2.0).
"""Profiles across the gap of the virtual rheometer (examples/shear_cell/in.shear_cell) and its shear bands.

profile.chunk holds, per bin of y (the gap direction) and per block of strain, the mean vx of the grains
whose centre is in the bin, their number density, mean volume and mean per-atom virial stresses yy and xy
(compute stress/atom NULL virial: stress times volume). From the steady blocks:

  Phi(y) = n(y) <v_grain>(y)               solid fraction (centres binned: layering shows near the walls)
  sigma22(y) = -n <s_yy>, sigma12(y) = n <s_xy>       contact + capillary stresses (no kinetic part)
  gamma_dot(y) = d<vx>/dy (over a window of about one diameter), I(y) = gamma_dot a sqrt(rho/sigma22(y))

A shear band is a run of bins where the local rate is at least twice the apparent one V/H; the
measures of localisation (all 1 for a homogeneous shear, lower when the shear localises):
  w80   = (y(u = 0.9) - y(u = 0.1)) / (0.8 H), u = vx/V: the width that takes 80 % of the velocity jump
  core  = the rate fitted over the middle half of the gap over V/H
and the slips: the share of V lost between each wall and the first diameter of grains beside it.
Units of the script: a = 1, rho = 1, sigma22 = 1.
"""
import math

import numpy as np

from . import logs
from .logs import InputError

COLUMNS = ("vx", "density/number", "v_vatom", "c_sa[2]", "c_sa[4]")


def read_profiles(path, first_step=0):
    """Steady mean profiles from profile.chunk (blocks with TimeStep >= first_step): dict of arrays
    y, n (number density), phi, vx, s22, s12, and nblocks. Grain-weighted over blocks."""
    f = logs.read_ave_file(path)
    if not f.is_blocks:
        raise InputError("%s: not a fix ave/chunk file" % path)
    logs.require_columns(f.columns, ("Coord1", "Ncount") + COLUMNS, "columns", path)
    if not isinstance(f.data["vx"], np.ndarray) or f.data["vx"].ndim != 2:
        raise InputError("%s: the number of bins changes between blocks" % path)
    steps = f.blocks[f.block_columns[0]]
    keep = steps >= first_step
    if not keep.any():
        raise InputError("%s: no block at or after step %d" % (path, first_step))
    cnt = f.data["Ncount"][keep]
    wsum = cnt.sum(axis=0)

    def mean(name):
        v = f.data[name][keep]
        with np.errstate(invalid="ignore", divide="ignore"):
            return np.where(wsum > 0, (v * cnt).sum(axis=0) / np.where(wsum > 0, wsum, 1.0), np.nan)

    n = f.data["density/number"][keep].mean(axis=0)
    return {
        "y": f.data["Coord1"][0],
        "n": n,
        "count": cnt.mean(axis=0),
        "phi": n * mean("v_vatom"),
        "vx": mean("vx"),
        "s22": -n * mean("c_sa[2]"),
        "s12": n * mean("c_sa[4]"),
        "nblocks": int(keep.sum()),
    }


def _smooth_gradient(y, v, width):
    """dv/dy by a least-squares line over a window of `width` around each bin (NaN where too few)."""
    out = np.full_like(v, np.nan)
    for i, yi in enumerate(y):
        m = (np.abs(y - yi) <= 0.5 * width + 1e-9) & np.isfinite(v)
        if m.sum() >= 2:
            out[i] = np.polyfit(y[m], v[m], 1)[0]
    return out


def _crossing(y, u, level):
    """First y where the (monotone part of the) profile u crosses level, linearly interpolated."""
    for k in range(len(y) - 1):
        a, b = u[k], u[k + 1]
        if np.isfinite(a) and np.isfinite(b) and (a - level) * (b - level) <= 0 and a != b:
            return y[k] + (level - a) / (b - a) * (y[k + 1] - y[k])
    return math.nan


def analyse(prof, ybot, ytop, V, width=1.0, band_factor=2.0):
    """Gap analysis of steady profiles between the wall planes ybot, ytop (mean centres of the walls'
    grains) with the top wall at velocity V. Returns a dict: H, gamma_app, I_app, the profiles
    restricted to the gap (y, u = vx/V, phi, I, mu, gamma), w80, core, slip_bot, slip_top, the bands
    [(y_from, y_to, width, peak gamma / gamma_app)], phi_core and mu_core (middle half)."""
    H = ytop - ybot
    if not H > 0 or not V > 0:
        raise InputError("the gap (H = %g) and the wall velocity (V = %g) must be positive" % (H, V))
    g_app = V / H
    y = prof["y"]
    m = (y > ybot + 0.5) & (y < ytop - 0.5)   # bins of flowing grains (the walls' centres excluded)
    yy, u = y[m], prof["vx"][m] / V
    gamma = _smooth_gradient(yy, prof["vx"][m], width)
    s22 = prof["s22"][m]
    with np.errstate(invalid="ignore", divide="ignore"):
        I = gamma * np.sqrt(1.0 / s22)
        mu = prof["s12"][m] / s22
    mid = (yy >= ybot + 0.25 * H) & (yy <= ytop - 0.25 * H) & np.isfinite(u)
    core = np.polyfit(yy[mid], prof["vx"][m][mid], 1)[0] / g_app if mid.sum() >= 2 else math.nan
    near_b = (yy <= ybot + 1.5) & np.isfinite(u)
    near_t = (yy >= ytop - 1.5) & np.isfinite(u)
    slip_bot = float(np.mean(u[near_b])) if near_b.any() else math.nan
    slip_top = float(1.0 - np.mean(u[near_t])) if near_t.any() else math.nan
    # the walls' own planes close the profile (u = 0 and 1 there): a band against a wall crosses 0.9 there
    yw, uw = np.concatenate([[ybot], yy, [ytop]]), np.concatenate([[0.0], u, [1.0]])
    w80 = (_crossing(yw, uw, 0.9) - _crossing(yw, uw, 0.1)) / (0.8 * H)
    bands = []
    fast = np.isfinite(gamma) & (gamma >= band_factor * g_app)
    k = 0
    while k < len(yy):
        if fast[k]:
            j = k
            while j + 1 < len(yy) and fast[j + 1]:
                j += 1
            step = yy[1] - yy[0] if len(yy) > 1 else 0.0
            bands.append((float(yy[k] - 0.5 * step), float(yy[j] + 0.5 * step), float((j - k + 1) * step),
                          float(np.nanmax(gamma[k:j + 1]) / g_app)))
            k = j + 1
        else:
            k += 1
    return {
        "H": H, "gamma_app": g_app, "I_app": g_app, "y": yy, "u": u, "phi": prof["phi"][m], "gamma": gamma,
        "I": I, "mu": mu, "w80": float(w80), "core": float(core), "slip_bot": slip_bot, "slip_top": slip_top,
        "bands": bands,
        "phi_core": float(np.nanmean(prof["phi"][m][mid])) if mid.any() else math.nan,
        "mu_core": float(np.nanmean(mu[mid])) if mid.any() else math.nan,
    }
