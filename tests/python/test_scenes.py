# GRANULAR_WET (GPL-2.0): python/granular_wet/scenes.py on synthetic heaps and drums of known geometry.
import math

import numpy as np
import pytest

from granular_wet import scenes
from granular_wet.logs import InputError


def triangle_heap(H, L, base=0.5, seed=1, strays=()):
    """Grains of diameter 0.8-1.2 on a square lattice filling 0 < x < L, base < z < base + H (1 - x/L)."""
    rng = np.random.default_rng(seed)
    xs, zs, rs = [], [], []
    for x in np.arange(0.5, L, 1.0):
        hmax = H * (1.0 - x / L)
        for z in np.arange(base + 0.5, base + hmax, 1.0):
            r = rng.uniform(0.4, 0.6)
            xs.append(x)
            zs.append(min(z, base + hmax - r))
            rs.append(r)
    for x in strays:    # grains that rolled away beyond a gap
        xs.append(x)
        zs.append(base + 0.5)
        rs.append(0.5)
    return np.array(xs), np.array(zs), np.array(rs)


@pytest.mark.parametrize("H,L", [(10.0, 30.0), (6.0, 12.0), (16.0, 20.0)])
def test_heap_front_and_angle_of_a_triangle(H, L):
    x, z, r = triangle_heap(H, L, strays=(L + 4.0, L + 9.5))
    front = scenes.heap_front(x, z + r, 0.5)
    assert abs(front - L) <= 1.0          # the strays beyond the gap are not the front
    angle = scenes.heap_angle(x, z + r, 0.5, front)
    assert angle == pytest.approx(math.degrees(math.atan(H / L)), abs=2.0)


def test_heap_front_needs_a_deposit_at_the_wall():
    x, z, r = triangle_heap(5.0, 10.0)
    with pytest.raises(InputError, match="no deposit"):
        scenes.heap_front(x + 5.0, z + r, 0.5)


def drum_bed(beta_deg, R, delta, omega, u0, seed=2):
    """A half-filled drum, surface through the centre at angle beta; rigid rotation about -y (omega) below the
    flowing layer; in the layer (depth < delta), downslope velocity u0 (1 - depth/delta) + the rotation's."""
    rng = np.random.default_rng(seed)
    b = math.tan(math.radians(beta_deg))
    c = 1.0 / math.sqrt(1 + b * b)
    t, n = np.array([c, b * c]), np.array([-b * c, c])
    pts = []
    for s in np.arange(-R, R, 0.9):
        for h in np.arange(0.45, 2 * R, 0.9):
            p = s * t - h * n
            if np.hypot(*p) < R - 0.5:
                pts.append((p, h))
    x = np.array([p[0] for p, _ in pts])
    z = np.array([p[1] for p, _ in pts])
    depth = np.array([h for _, h in pts])
    r = rng.uniform(0.4, 0.6, len(x))
    vx, vz = omega * (-z), omega * x          # rotation about -y: v = (-omega z, omega x)
    down = np.clip(u0 * (1.0 - depth / delta), 0.0, None) + omega * np.clip(np.minimum(depth, delta), 0, None)
    vx, vz = vx - down * t[0], vz - down * t[1]
    return x, z, r, vx, vz


@pytest.mark.parametrize("beta,delta", [(25.0, 3.0), (35.0, 4.5)])
def test_drum_angle_and_flowing_layer(beta, delta):
    R, omega = 10.0, 0.03
    x, z, r, vx, vz = drum_bed(beta, R, delta, omega, u0=0.5)
    a, b, angle, rms = scenes.drum_surface(x, z + 0.45, R)
    assert angle == pytest.approx(beta, abs=1.5)
    assert rms < scenes.FLAT
    c, prof, thick = scenes.flowing_layer(x, z, vx, vz, a, b)
    assert prof[0] > 0 and prof[-1] < 0      # downslope at the top, the rigid rotation's upslope below
    assert thick == pytest.approx(delta, abs=0.5)


def test_flowing_layer_is_nan_without_flow():
    x, z, r, _, _ = drum_bed(30.0, 10.0, 3.0, 0.03, 0.0)
    vx, vz = -0.03 * z, 0.03 * x            # rigid rotation only: upslope everywhere in the bed
    a, b, _, _ = scenes.drum_surface(x, z + 0.45, 10.0)
    _, prof, thick = scenes.flowing_layer(x, z, vx, vz, a, b)
    assert np.all(prof[1:] < 0) and math.isnan(thick)


def test_read_dump_frames(tmp_path):
    p = tmp_path / "d.dump"
    frame = "ITEM: TIMESTEP\n{}\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS ff pp ff\n0 1\n0 1\n0 1\n" \
            "ITEM: ATOMS id x z radius\n1 0.5 0.25 0.5\n2 1.5 {} 0.4\n"
    p.write_text(frame.format(10, 0.75) + frame.format(20, 1.25))
    f = scenes.read_dump(str(p))
    assert [g["step"] for g in f] == [10, 20]
    assert f[1]["z"].tolist() == [0.25, 1.25] and f[0]["radius"].tolist() == [0.5, 0.4]
    import gzip
    with gzip.open(tmp_path / "d.dump.gz", "wt") as g:
        g.write(p.read_text())
    assert [g["step"] for g in scenes.read_dump(str(tmp_path / "d.dump.gz"))] == [10, 20]
    (tmp_path / "e.dump").write_text("nothing\n")
    with pytest.raises(InputError, match="no dump frame"):
        scenes.read_dump(str(tmp_path / "e.dump"))


def test_drum_surface_of_a_clump_is_not_flat():
    x, z, r, _, _ = drum_bed(30.0, 10.0, 3.0, 0.03, 0.0)
    clump = (x > -2) & (x < 1)
    z = np.where(clump, z + 3.0, z)            # a clump of grains 3 d above the surface in the middle
    assert scenes.drum_surface(x, z + 0.45, 10.0)[3] > scenes.FLAT
