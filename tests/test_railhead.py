"""Rail heads from their published arcs, and the Manchester benchmark UIC60 (60E1) rail."""

import math
import pathlib

import numpy as np
import pytest
from scipy import optimize
from scipy.spatial import cKDTree

from switchsurf import ProfileError, rail_head
from switchsurf.railhead import head_arcs

SHARED = pathlib.Path(__file__).resolve().parents[1].parent / "shared"
# The benchmark rail ships unchanged with the package's CONTACT data; the
# shared folder beside the repository is the fallback for a trimmed install.
SHIPPED = pathlib.Path(__file__).resolve().parents[1] / "switchsurf" / "data" / "contact" / "MBench_UIC60_v3.prr"
PRR = SHIPPED if SHIPPED.exists() else SHARED / "data" / "contact" / "MBench_UIC60_v3.prr"


def test_60e1_arc_centres_follow_from_tangency_as_published():
    # EN 13674-1: centres (0, −300), (7.5005, −80.1279), (23.0160, −14.9491) mm.
    arcs = head_arcs("60E1")
    published = [(0.0, -300.0), (7.5005, -80.1279), (23.0160, -14.9491)]
    for (centre, radius, _, _), want, r in zip(arcs, published, (300, 80, 13)):
        np.testing.assert_allclose(1000 * centre, want, atol=1e-4)
        assert 1000 * radius == pytest.approx(r)
    # Head half-width 36.000 mm at z = −14.300 mm, where the 1:20 flank begins.
    c, r, _, end = arcs[-1]
    np.testing.assert_allclose(1000 * (c + r * np.array([math.cos(end), math.sin(end)])),
                               [36.000, -14.300], atol=1e-3)


def test_54e1_is_a_70_mm_head():
    c, r, _, end = head_arcs("54E1")[-1]
    y_end, z_end = c + r * np.array([math.cos(end), math.sin(end)])
    assert 1000 * y_end == pytest.approx(35.000, abs=1e-3)
    assert 1000 * c[0] + 1000 * r * math.cos(math.atan(1 / 20)) == pytest.approx(35.000, abs=1e-3)


@pytest.mark.parametrize("name, ends", [("60E1", (10.228, 26.0265)), ("54E1", (10.012, 24.8635))])
def test_upright_nodes_lie_on_their_arcs(name, ends):
    y, z = rail_head(name, spacing=0.2e-3)
    arcs = head_arcs(name)
    a = np.abs(y) * 1000
    for (centre, radius, _, _), lo, hi in zip(arcs, (0.0,) + ends, ends + (1e9,)):
        m = (a > lo + 1e-6) & (a < hi - 1e-6)
        d = np.hypot(np.abs(y[m]) - centre[0], z[m] - centre[1])
        np.testing.assert_allclose(d, radius, atol=1e-12)
    # Symmetric, crown at the origin, y increasing, spacing as asked.
    np.testing.assert_allclose(y, -y[::-1], atol=1e-15)
    np.testing.assert_allclose(z, z[::-1], atol=1e-15)
    assert np.max(z) == pytest.approx(0.0, abs=1e-12)
    assert np.all(np.diff(y) > 0)
    step = np.hypot(np.diff(y), np.diff(z))
    assert np.all(np.abs(step / 0.2e-3 - 1) < 0.01)


def test_inclination_leans_towards_the_track_centre():
    # A right rail's track centre is at +y: its crown normal tilts to +y, so
    # the highest point of the R300 crown moves 300·sin(atan(1/40)) ≈ 7.5 mm
    # to the field side (−y), and the gauge side (+y) drops.
    shift = 300e-3 * math.sin(math.atan(1 / 40))
    y, z = rail_head("60E1", 1 / 40, "right", spacing=0.05e-3)
    assert y[np.argmax(z)] == pytest.approx(-shift, abs=0.05e-3)
    yl, zl = rail_head("60E1", 1 / 40, "left", spacing=0.05e-3)
    assert yl[np.argmax(zl)] == pytest.approx(shift, abs=0.05e-3)
    np.testing.assert_allclose(yl, -y[::-1], atol=1e-15)
    # The inclined head is the upright one turned about the crown.
    yu, zu = rail_head("60E1", 0.0, spacing=0.05e-3)
    phi = -math.atan(1 / 40)
    np.testing.assert_allclose(y, yu * math.cos(phi) - zu * math.sin(phi), atol=1e-15)
    np.testing.assert_allclose(z, yu * math.sin(phi) + zu * math.cos(phi), atol=1e-15)


def test_flank_extends_at_1_in_20():
    y, z = rail_head("60E1", spacing=0.1e-3, flank=10e-3)
    assert 1000 * z[-1] == pytest.approx(-14.300 - 10 / math.hypot(1, 1 / 20), abs=1e-3)
    assert 1000 * y[-1] == pytest.approx(36.000 + 0.5 / math.hypot(1, 1 / 20), abs=1e-3)


def test_bad_arguments():
    with pytest.raises(ProfileError, match="unknown rail head 'UIC60'.*'60E1'"):
        rail_head("UIC60")
    with pytest.raises(ProfileError, match="side must be 'right' or 'left'"):
        rail_head("60E1", side="inner")
    with pytest.raises(ProfileError, match="spacing"):
        rail_head("60E1", spacing=0)
    with pytest.raises(ProfileError, match="overhangs.*shorten the flank"):
        rail_head("60E1", 1 / 10, flank=5e-3)


def _read_prr_points(path):
    """Points between point.begin and point.end of a SIMPACK .prr, in mm, z down."""
    factor = None
    points, inside = [], False
    for line in path.read_text().splitlines():
        s = line.split("!")[0].strip()
        if s.startswith("units.len.f"):
            factor = float(s.split("=")[1])
        elif s == "point.begin":
            inside = True
        elif s == "point.end":
            inside = False
        elif inside and s:
            points.append([float(v) for v in s.split()[:2]])
    assert factor is not None, "no units.len.f in the file"
    return np.array(points) * (1000.0 / factor)


@pytest.mark.skipif(not PRR.exists(), reason=f"benchmark data not found: {PRR} (it ships in switchsurf/data/contact/; "
                    "the ../shared folder next to the repository holds it too)")
def test_60e1_at_1_in_40_matches_the_manchester_benchmark_rail():
    ref = _read_prr_points(PRR)
    y, z = rail_head("60E1", 1 / 40, "right", spacing=5e-6)
    tree = cKDTree(1000 * np.column_stack([y, z]))

    def distances(lateral_sign, offset):
        # SIMPACK's z points down; the file's lateral axis may point either way.
        q = np.column_stack([lateral_sign * ref[:, 0] + offset[0], -ref[:, 1] + offset[1]])
        d, i = tree.query(q)
        head = (i > 0) & (i < y.size - 1)   # the reference point faces our head, not past its ends
        return d, head

    def rms(offset, lateral_sign):
        d, head = distances(lateral_sign, offset)
        return math.sqrt(np.mean(d[head] ** 2))

    fits = {}
    for sign in (+1, -1):
        # The file's reference point is not the crown: scan the lateral offset
        # on a 0.5 mm grid, then refine both offsets from the best.
        grid = np.arange(-20.0, 20.01, 0.5)
        dy0 = grid[np.argmin([rms([dy, 0.0], sign) for dy in grid])]
        fits[sign] = optimize.minimize(rms, [dy0, 0.0], args=(sign,), method="Nelder-Mead",
                                       options={"xatol": 1e-5, "fatol": 1e-9})
    # The data say which way the file's y points: the gauge side is at −y
    # (points listed from the track centre outwards, as CONTACT orders them),
    # so our right rail is the file's profile mirrored.
    best = fits[-1]
    assert fits[+1].fun > 10 * best.fun
    d, head = distances(-1, best.x)
    assert head.sum() > 250, "most of the benchmark's head must be compared"
    assert best.fun < 0.03
    assert np.max(d[head]) < 0.05
    # The alignment found: the file's origin lies 7.5 mm from our crown, at
    # the inclined head's highest point, and within 0.1 mm of its height.
    assert best.x[0] == pytest.approx(-300 * math.sin(math.atan(1 / 40)), abs=0.05)
    assert abs(best.x[1]) < 0.1
