# GRANULAR_WET: analysis tools for DEM of wet granular materials (GPL-2.0).
"""Analysis of GRANULAR_WET simulations: LAMMPS log readers, error bars of time averages, annular
shear cell reduction, flow-curve tables and plots, and a resumable (I, P*) sweep runner.

Modules: logs, stats, rheometer, flowcurve, plots, paperdata, sweep (`python3 -m granular_wet.sweep`),
campaign (`python3 -m granular_wet.campaign report`). Installed with pip, the command `granular-wet`
is `python3 -m granular_wet`.
Only numpy is needed to import the package; matplotlib is imported by plots when a plot is made.
"""
__version__ = "0.2.0"
