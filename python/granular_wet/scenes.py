# GRANULAR_WET: analysis tools for DEM of wet granular materials (GPL-2.0).
"""Scenes beyond the shear box: the column collapse (examples/wet_pour) and the rotating drum (examples/wet_drum).

Geometry measured from LAMMPS text dumps of quasi-2D scenes (horizontal x, vertical z, periodic y):

* ``surface_profile``: the height of the free surface, the highest grain top z + r in bins of x;
* ``heap_front`` and ``heap_angle``: where a deposit's continuous part ends, and its mean slope;
* ``drum_surface`` and ``flowing_layer``: the free surface of a drum fitted by a line (dynamic angle of
  repose) and the depth below it where the downslope velocity changes sign (flowing layer's thickness).

Command line (doc/examples_scenes.rst): ``python3 -m granular_wet.scenes pour|drum RESULTS_DIR --doc DOC_DIR``
reads the committed results and writes the tables (CSV) and figures (PNG).
"""
import argparse
import csv
import gzip
import math
import os
import re
import sys

import numpy as np

from .logs import InputError


def read_dump(path):
    """Frames of a LAMMPS text dump (dump custom or write_dump; gzipped when the name ends in .gz): a list of
    dicts, column name -> array, and 'step'."""
    frames = []
    with (gzip.open(path, "rt") if str(path).endswith(".gz") else open(path)) as f:
        lines = f.read().splitlines()
    i = 0
    while i < len(lines):
        if lines[i].startswith("ITEM: TIMESTEP"):
            step = int(lines[i + 1])
            n = int(lines[i + 3])
            j = i + 4
            while not lines[j].startswith("ITEM: ATOMS"):
                j += 1
            names = lines[j].split()[2:]
            data = np.array([lines[j + 1 + k].split() for k in range(n)], dtype=float).reshape(n, len(names))
            frame = {name: data[:, c] for c, name in enumerate(names)}
            frame["step"] = step
            frames.append(frame)
            i = j + 1 + n
        else:
            i += 1
    if not frames:
        raise InputError("%s: no dump frame (ITEM: TIMESTEP) in the file" % path)
    return frames


def surface_profile(x, top, lo, hi, width=1.0):
    """Bin centres and the highest `top` (z + r) of the grains in each x bin of [lo, hi); NaN in an empty bin."""
    edges = np.arange(lo, hi + 0.5 * width, width)
    centres = 0.5 * (edges[1:] + edges[:-1])
    h = np.full(len(centres), np.nan)
    k = np.floor((np.asarray(x) - lo) / width).astype(int)
    for b, t in zip(k, top):
        if 0 <= b < len(h) and not (t <= h[b]):
            h[b] = t
    return centres, h


def heap_front(x, top, base, x0=0.0, width=1.0, min_height=0.5):
    """x of the end of a deposit's continuous part: scanning the bins of `width` from x0 outwards, the upper
    edge of the last bin before the first one whose surface is less than `min_height` above `base` (the floor's
    top). Grains that rolled off beyond a gap are not counted."""
    x = np.asarray(x)
    centres, h = surface_profile(x, top, x0, x.max() + width, width)
    filled = np.nan_to_num(h - base, nan=0.0) >= min_height
    if not filled[0]:
        raise InputError("no deposit at x0 = %g (the first bin is empty)" % x0)
    gap = np.flatnonzero(~filled)
    last = (gap[0] if len(gap) else len(filled)) - 1
    return centres[last] + 0.5 * width


def heap_angle(x, top, base, front, x0=0.0, width=1.0, lo=0.2, hi=0.8):
    """Mean slope of a deposit in degrees (positive when the surface falls towards the front): a straight-line
    fit of the surface height between x0 + lo (front - x0) and x0 + hi (front - x0)."""
    centres, h = surface_profile(x, top, x0, front, width)
    a, b = x0 + lo * (front - x0), x0 + hi * (front - x0)
    sel = (centres >= a) & (centres <= b) & np.isfinite(h)
    if sel.sum() < 3:
        raise InputError("heap_angle: fewer than 3 surface points between x = %g and %g" % (a, b))
    slope = np.polyfit(centres[sel], h[sel] - base, 1)[0]
    return math.degrees(math.atan(-slope))


def drum_surface(x, top, R, width=1.0, frac=0.6):
    """The free surface of a drum centred at x = z = 0 of radius R: the line z = a + b x fitted to the highest
    grain tops in bins of x over |x| < frac R. Returns (a, b, angle = atan b in degrees, rms distance of the
    surface points from the line): the surface of the rolling regime is flat (rms below half a diameter); a
    larger rms says the line does not describe the surface (slumps, clumps, grains carried over)."""
    centres, h = surface_profile(x, top, -frac * R, frac * R, width)
    sel = np.isfinite(h)
    if sel.sum() < 3:
        raise InputError("drum_surface: fewer than 3 surface points within |x| < %g" % (frac * R))
    b, a = np.polyfit(centres[sel], h[sel], 1)
    rms = float(np.sqrt(np.mean((h[sel] - a - b * centres[sel]) ** 2)))
    return a, b, math.degrees(math.atan(b)), rms


def flowing_layer(x, z, vx, vz, a, b, half_width=2.0, dh=0.5, depth_max=None):
    """Downslope velocity against depth below the surface line z = a + b x (surface rising towards +x, flow
    towards -x), in a strip of +-half_width along the surface around the point of the line nearest the drum
    centre (0, 0). Returns (depth bin centres, mean downslope velocity, thickness): the thickness is the depth of
    the first change of sign from downslope (> 0) to upslope, interpolated linearly; NaN when there is none."""
    c = 1.0 / math.sqrt(1.0 + b * b)
    t = np.array([c, b * c])                      # up the slope
    n = np.array([-b * c, c])                     # out of the bed
    p0 = np.array([-a * b, a]) * c * c            # foot of the perpendicular from (0, 0) to the line
    dx, dz = np.asarray(x) - p0[0], np.asarray(z) - p0[1]
    s = dx * t[0] + dz * t[1]
    depth = -(dx * n[0] + dz * n[1])
    vdown = -(np.asarray(vx) * t[0] + np.asarray(vz) * t[1])
    sel = (np.abs(s) < half_width) & (depth > -1.0)
    if depth_max is None:
        depth_max = depth[sel].max() if sel.any() else 0.0
    edges = np.arange(0.0, depth_max + dh, dh)
    k = np.floor(depth[sel] / dh).astype(int)
    centres, prof = [], []
    for i in range(len(edges) - 1):
        m = k == i
        if m.sum():
            centres.append(0.5 * (edges[i] + edges[i + 1]))
            prof.append(vdown[sel][m].mean())
    centres, prof = np.array(centres), np.array(prof)
    thick = float("nan")
    for i in range(len(prof) - 1):
        if prof[i] > 0.0 >= prof[i + 1]:
            thick = centres[i] + (centres[i + 1] - centres[i]) * prof[i] / (prof[i] - prof[i + 1])
            break
    return centres, prof, thick


# ---------------------------------------------------------------------------------------------------- results

def _cases(results):
    if not os.path.isdir(results):
        raise InputError("%s: not a directory" % results)
    out = []
    for name in sorted(os.listdir(results)):
        d = os.path.join(results, name)
        m = re.fullmatch(r"(dry|Bo([0-9.]+))", name)
        if os.path.isdir(d) and m:
            out.append((name, 0.0 if name == "dry" else float(m.group(2)), d))
    if not out:
        raise InputError("%s: no case folder (dry, Bo<number>)" % results)
    return sorted(out, key=lambda c: c[1])


def _write_csv(path, header, rows):
    tmp = path + ".tmp"
    with open(tmp, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)
    os.replace(tmp, path)


def pour_rows(results, W0=10.0, base=0.5):
    """Per case: Bo, N, front L_f, relative runout (L_f - W0)/W0, final height H_f, deposit angle."""
    rows, deposits = [], {}
    for name, bo, d in _cases(results):
        f = read_dump(os.path.join(d, "final.dump"))[-1]
        top = f["z"] + f["radius"]
        front = heap_front(f["x"], top, base)
        angle = heap_angle(f["x"], top, base, front)
        hf = top.max() - base
        rows.append([name, bo, len(top), round(front, 2), round((front - W0) / W0, 3), round(hf, 2), round(angle, 1)])
        deposits[name] = (bo, f)
    return rows, deposits


def _write_inc(path, title, header, rows):
    """An rst csv-table (included by doc/examples_scenes.rst)."""
    lines = [".. csv-table:: %s" % title, "   :header: %s" % ", ".join('"%s"' % h for h in header), ""]
    lines += ["   " + ", ".join('"%s"' % v if isinstance(v, str) else "%g" % v for v in r) for r in rows]
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write("\n".join(lines) + "\n")
    os.replace(tmp, path)


def pour_report(results, doc, W0=10.0, base=0.5):
    from .plots import _plt, _save
    rows, deposits = pour_rows(results, W0, base)
    _write_csv(os.path.join(results, "runout.csv"),
               ["case", "Bo", "N", "front", "runout", "height", "angle_deg"], rows)
    _write_inc(os.path.join(doc, "wet_pour_results.inc"),
               "Collapse of the same poured column (W0 = %g), dry and wet" % W0,
               ["case", "Bo", "N", "front L_f", "(L_f - W0)/W0", "H_f", "deposit angle (deg)"], rows)
    plt = _plt()
    fig, axes = plt.subplots(len(deposits), 1, figsize=(8, 1.6 * len(deposits) + 0.6), sharex=True)
    for ax, row, (name, (bo, f)) in zip(np.atleast_1d(axes), rows, deposits.items()):
        ax.scatter(f["x"], f["z"], s=30.0 * (2.0 * f["radius"]) ** 2, c=f["radius"], cmap="viridis", lw=0)
        ax.axhline(base, color="0.5", lw=1)
        ax.axvline(W0, color="0.5", ls=":", lw=1)        # the gate
        ax.axvline(row[3], color="C3", ls="--", lw=1)    # the front
        ax.set_aspect("equal")
        ax.set_ylim(-0.5, max(12.0, (f["z"] + f["radius"]).max() + 0.5))
        ax.set_ylabel("z / d")
        ax.set_title("%s: front %g (dashed), gate at %g (dotted); colour: radius" % (
            "dry" if bo == 0 else "Bo = %g" % bo, row[3], W0), fontsize=9, loc="left")
    np.atleast_1d(axes)[-1].set_xlabel("x / d")
    _save(fig, os.path.join(doc, "wet_pour_final.png"))
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(9, 3.4))
    for name, (bo, f) in deposits.items():
        c, h = surface_profile(f["x"], f["z"] + f["radius"], 0.0, f["x"].max() + 1.0)
        a1.plot(c, np.nan_to_num(h - base, nan=0.0), drawstyle="steps-mid", label="dry" if bo == 0 else "Bo = %g" % bo)
    a1.set_xlabel("x / d")
    a1.set_ylabel("surface height h / d")
    a1.legend(fontsize=8)
    bo = [r[1] for r in rows]
    a2.plot(bo, [r[4] for r in rows], "o-", label="runout (L_f - W0)/W0")
    a2.set_xlabel("Bond number Bo = F0/(m g)")
    a2.set_ylabel("relative runout")
    a3 = a2.twinx()
    a3.plot(bo, [r[6] for r in rows], "s--", color="C3")
    a3.set_ylabel("deposit angle (deg)", color="C3")
    fig.tight_layout()
    _save(fig, os.path.join(doc, "wet_pour_runout.png"))
    return rows


def drum_rates(log):
    """The Froude numbers of the drum's stages, in order, from the lines 'drum: Fr X omega Y' of its log."""
    with open(log) as f:
        found = re.findall(r"^drum: Fr (\S+) omega (\S+)", f.read(), re.M)
    if not found:
        raise InputError("%s: no 'drum: Fr ... omega ...' line" % log)
    return [(float(fr), float(om)) for fr, om in found]


#: the rms distance (in d) of a drum's surface from its line below which the surface is flat (rolling regime)
FLAT = 0.5


def drum_rows(results, R=7.5):
    """Per case and rate: Bo, Fr, omega, dynamic angle (mean, std over the frames), flowing layer thickness
    (mean, std), the surface's mean rms distance from its line, flat (1 when that is below FLAT), frames."""
    rows, snaps = [], {}
    for name, bo, d in _cases(results):
        for k, (fr, om) in enumerate(drum_rates(os.path.join(d, "log.lammps")), 1):
            path = os.path.join(d, "drum_%d.dump" % k)
            if not os.path.exists(path):
                path += ".gz"
            if not os.path.exists(path):
                continue
            frames = read_dump(path)
            ang, thick, profs, rms = [], [], [], []
            for f in frames:
                a, b, beta, res = drum_surface(f["x"], f["z"] + f["radius"], R)
                c, p, t = flowing_layer(f["x"], f["z"], f["vx"], f["vz"], a, b)
                ang.append(beta)
                rms.append(res)
                thick.append(t)
                profs.append((c, p / (om * R)))
            thick = np.array(thick)
            rows.append([name, bo, fr, round(om, 5), round(np.mean(ang), 2), round(np.std(ang), 2),
                         round(np.nanmean(thick), 2), round(np.nanstd(thick), 2), round(np.mean(rms), 2),
                         int(np.mean(rms) < FLAT), len(frames)])
            snaps[(name, fr)] = (bo, frames[-1], profs)
    return rows, snaps


def drum_report(results, doc, R=7.5):
    from .plots import _plt, _save
    rows, snaps = drum_rows(results, R)
    _write_csv(os.path.join(results, "drum.csv"), ["case", "Bo", "Fr", "omega", "angle_deg", "angle_std",
                                                   "thickness", "thickness_std", "surface_rms", "flat", "frames"], rows)
    _write_inc(os.path.join(doc, "wet_drum_results.inc"),
               "Drum of radius %g: dynamic angle and flowing layer (mean and standard deviation over the frames)" % R,
               ["case", "Bo", "Fr", "omega", "angle (deg)", "std", "thickness (d)", "std", "surface rms (d)",
                "flat", "frames"], rows)
    plt = _plt()
    frs = sorted({r[2] for r in rows})
    cases = sorted({(r[1], r[0]) for r in rows})
    fig, axes = plt.subplots(1, len(cases), figsize=(3.6 * len(cases), 3.6), squeeze=False)
    last = {name: max(fr for n, fr in snaps if n == name) for _, name in cases}
    for ax, (bo, name) in zip(axes[0], cases):
        f = snaps[(name, last[name])][1]
        sp = np.hypot(f["vx"], f["vz"])
        ax.scatter(f["x"], f["z"], s=(140.0 / (2.0 * R + 2.0) * 2.0 * f["radius"]) ** 2, c=sp, cmap="magma", lw=0)
        ax.add_patch(plt.Circle((0, 0), R, fill=False, color="0.4"))
        ax.set_aspect("equal")
        ax.set_xlim(-R - 1, R + 1)
        ax.set_ylim(-R - 1, R + 1)
        ax.set_title("%s, Fr = %g (colour: speed, own scale)" % ("dry" if bo == 0 else "Bo = %g" % bo, last[name]), fontsize=9)
    fig.tight_layout()
    _save(fig, os.path.join(doc, "wet_drum_final.png"))
    fig, (a1, a2, a3) = plt.subplots(1, 3, figsize=(11, 3.4))
    for bo, name in cases:
        sel = [r for r in rows if r[0] == name]
        lab = "dry" if bo == 0 else "Bo = %g" % bo
        for ax, col in ((a1, 4), (a2, 6)):
            line = ax.errorbar([r[2] for r in sel], [r[col] for r in sel], [r[col + 1] for r in sel], fmt="-",
                               capsize=3, label=lab)
            color = line[0].get_color()
            for r in sel:    # filled: a flat surface (rolling regime); open: not flat
                ax.plot(r[2], r[col], "o", color=color, mfc=color if r[9] else "white")
        c, p = _mean_profile(snaps[(name, last[name])][2])
        a3.plot(p, c, label="%s, Fr = %g" % (lab, last[name]))
    for a in (a1, a2):
        a.set_xscale("log")
        a.set_xlabel("Froude number Fr = omega^2 R / g")
    a1.set_ylabel("dynamic angle of repose (deg)")
    a1.set_title("open: surface not flat (rms > %g d)" % FLAT, fontsize=8)
    a2.set_ylabel("flowing layer thickness / d")
    a3.axvline(0.0, color="0.5", lw=1)
    a3.invert_yaxis()
    a3.set_xlabel("downslope velocity / (omega R)")
    a3.legend(fontsize=7)
    a3.set_ylabel("depth below the surface / d")
    a1.legend(fontsize=8)
    fig.tight_layout()
    _save(fig, os.path.join(doc, "wet_drum_angle.png"))
    return rows


def _mean_profile(profs):
    n = min(len(c) for c, _ in profs)
    return profs[0][0][:n], np.mean([p[:n] for _, p in profs], axis=0)


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python3 -m granular_wet.scenes", description=__doc__.splitlines()[0])
    ap.add_argument("scene", choices=["pour", "drum"])
    ap.add_argument("results", help="folder of case folders dry, Bo<number> (examples/wet_pour/results, ...)")
    ap.add_argument("--doc", default="doc", help="folder for the PNG figures (default doc)")
    ap.add_argument("--W0", type=float, default=10.0, help="pour: column width (default 10)")
    ap.add_argument("--R", type=float, default=7.5, help="drum: radius (default 7.5)")
    a = ap.parse_args(argv)
    try:
        rows = pour_report(a.results, a.doc, a.W0) if a.scene == "pour" else drum_report(a.results, a.doc, a.R)
    except (InputError, OSError) as e:
        sys.stderr.write("%s: error: %s\n" % (ap.prog, e))
        return 2
    for r in rows:
        print(" ".join(str(v) for v in r))
    return 0


if __name__ == "__main__":
    sys.exit(main())
