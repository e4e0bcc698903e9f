# GRANULAR_WET: analysis tools for DEM of wet granular materials (GPL-2.0).
"""Numbers of the paper to compare with.

Source: "Rheology of wet granular materials in shear flow: experiments and discrete simulations",
E3S Web of Conferences 9, 14008 (2016) (UNSAT 2016), section 4; all at I = 1e-3.
"""

SOURCE = "E3S Web of Conferences 9, 14008 (2016), section 4"

#: Quasistatic macroscopic friction of the dry material (the grain friction mu = 0.09 was chosen for it).
DRY_MU_QUASISTATIC = 0.25

#: Wet points at I = 1e-3: (P*, kind, mu*, Phi), kind "simulation" or "experiment".
WET_POINTS = (
    {"I": 1e-3, "Pstar": 2.0, "kind": "simulation", "mu": 0.364, "phi": 0.597},
    {"I": 1e-3, "Pstar": 2.0, "kind": "experiment", "mu": 0.340, "phi": 0.595},
    {"I": 1e-3, "Pstar": 3.0, "kind": "simulation", "mu": 0.294, "phi": 0.605},
    {"I": 1e-3, "Pstar": 3.0, "kind": "experiment", "mu": 0.299, "phi": 0.606},
)

#: Section 4: in the inertial regime (I > 3e-3) the experiments' mu* grows faster with I than the
#: simulations' (up to 30 % at P* = 3, 17 % at P* = 2); Phi agrees within 0.5-0.8 %.
INERTIAL_REMARK = ("I > 3e-3: experimental mu* above simulation by up to 30% (P*=3), 17% (P*=2); "
                   "Phi within 0.5-0.8%")
#: The same excess as numbers: the largest (experiment / simulation - 1) of mu* above I = 3e-3, by P*.
INERTIAL_EXCESS = {3.0: 0.30, 2.0: 0.17}
#: The inertial number above which that excess is stated.
INERTIAL_FROM = 3e-3


def points(Pstar=None, kind=None):
    """The wet points, optionally selected by P* and kind."""
    if isinstance(Pstar, str):  # "dry": no wet point
        return []
    return [p for p in WET_POINTS
            if (Pstar is None or abs(p["Pstar"] - Pstar) < 1e-9) and (kind is None or p["kind"] == kind)]
