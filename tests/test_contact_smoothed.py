"""CONTACT's first touch on its test-bank cases with measured, smoothed profiles.

Truth: CONTACT's published results, repository eve70a/CONTACT (the version stored
beside commit d431cdb): ``testbank/testbank.inp`` for each case's input and
``testbank/testbank.ref_out`` for its result. The cases that smooth measured
profiles (``SMOOTH`` > 0, ``ISMOOTH`` 0) and whose profiles are in
``../shared/data/contact/measured``:

- case 22 (avg_HR.BAN, λ 10, on avg_wheel.whl, λ 10; left wheel, rail placed by gauge),
- case 27 (rail_left_iter288.ban, λ 0.1, on whl_left_iter288.whl, λ 10; left, by gauge),
- case 28 (as 27 with KNKWID 0: "many kinks"),
- case 32 (guard_rail_test.ban, λ 0.1, on Car7358_0001r.whl, λ 10; right wheel, rail at
  RAILY0 = 717.56 mm, guard-rail contact under 13 mrad yaw).

Not reproduced: case 23 (avg_low2.ban) and case 29 (rail_left_iter795.ban,
whl_left_iter795.whl) and case 30 (Car7813_0001r.whl) use profiles that are not
in the shared data; case 31 (Car7216 on the guard rail) prescribes the position
(Z = 4.334 mm, no "0, NR" line), and its only numbers — the loaded patches'
approaches along normals at 3° and 83° — do not give a vertical first touch to
the micrometre.

With the vertical force prescribed (NORM 1), CONTACT's Newton–Raphson
iteration starts from the first-contact height: its line "0, NR, z_ws, Fz:
z0  0.000" in the case's block of testbank.ref_out (as in
tests/test_contact.py). CONTACT's frame is mm, y right, z down; a left case is
computed as the mirrored right one (its wr_set_rail_marker / wr_set_wheel_marker
in src/m_wr_profiles.f90: the rail profile read with MIRRORY, the wheelset's y,
roll and yaw times −1). The rail is placed as CONTACT places it
(src/m_wr_profiles.f90): with GAUGHT > 0 its gauge point — on CONTACT's
smoothed spline, the innermost point within GAUGHT of its top (find_gauge_meas_pt)
— at half the gauge GAUGWD from the track centre and its top at z = 0; with
GAUGHT ≤ 0 at (RAILY0, RAILZ0). The wheel's profile origin lies FBDIST/2 − FBPOS
from the wheelset centre, which sits NOMRAD above it.

Measured here (smoothed / not smoothed, first touch minus CONTACT's, µm):
case 22 +0.04 / +11.6, case 27 +3.5 / −179, case 28 +2.0 / −219, case 32
(brute force) +6.6 / +57. The rest is CONTACT's own discretisation (its
0.5 mm contact grid); smoothing as CONTACT does is what closes the gap.
"""

import math
import warnings

import numpy as np
import pytest
from scipy.interpolate import CubicSpline
from scipy.optimize import brentq

from switchsurf.cleaning import clean_profile
from switchsurf.contact import WheelProfile, first_touch
from switchsurf.contact.brute import first_touch_brute
from switchsurf.io.miniprof import read_ban
from switchsurf.smoothing import KINK_WEIGHT, find_kinks, smooth_profile, smooth_section
from switchsurf.surfaces.parts import PartsSurface, SliceSet

MEASURED = "data/contact/measured"

#: Each case's input, testbank.inp (lines quoted by their content, in the case's block):
#: rail/wheel = (file, MIRRORY, MIRRORZ as CONTACT applies it, SMOOTH) from the "RFNAME, MIRRORY, SCALE,
#: SMOOTH, MIRRORZ" and "WFNAME, ..." lines (MIRRORZ 0 = automatic: CONTACT's log says "INFO: mirroring
#: z_rail" for these z-up rails; the wheels are z down); width = KNKWID of the "ISMOOTH, ZIGTRS, KNKHGH,
#: KNKLOW, KNKWID" lines; gauge = (GAUGHT, GAUGWD) of "GAUGHT, GAUGSQ, GAUGWD, CANT" (CANT 0), or
#: absolute = (RAILY0, RAILZ0) of "GAUGHT, RAILY0, RAILZ0, CANT" (GAUGHT −1); fb = (FBDIST, FBPOS) and R0 =
#: NOMRAD of "FBDIST, FBPOS, NOMRAD"; y, roll, yaw of "S, Y, FZ, ROLL, YAW, PITCH" (or "% S, Y, FZ" and
#: "% ROLL, YAW, PITCH"); left = CONFIG 0 (first digit of "C-P-B-T-N-F-S"). z0 (mm) from testbank.ref_out,
#: the case's line "0, NR, z_ws, Fz:  z0  0.000".
CASES = {
    22: dict(rail=("avg_HR.BAN", True, True, 10.0), wheel=("avg_wheel.whl", False, False, 10.0), width=2.0,
             gauge=(15.875, 1435.10), fb=(1352.20, 0.0), R0=419.1, left=True,
             y=-12.916008, roll=0.1413332e-2, yaw=-0.7708929e-2,
             z0=0.1647,                             # "0, NR,  z_ws, Fz:       0.1647       0.000"
             ycp=40.4836, zcp=7.0811, deltcp=0.6455),   # CONTACT REFERENCE LOCATION: YCP(R), ZCP(R), DELTCP(TR)
    27: dict(rail=("rail_left_iter288.ban", True, True, 0.1), wheel=("whl_left_iter288.whl", False, False, 10.0),
             width=2.0, gauge=(15.875, 1435.10), fb=(1347.40, 0.0), R0=457.2, left=True,
             y=-10.35066, roll=0.766666e-3, yaw=-0.3624925e-2,
             z0=-4.1702,                            # "0, NR,  z_ws, Fz:      -4.1702       0.000"
             ycp=31.1092, zcp=19.8779, deltcp=1.2952),
    28: dict(rail=("rail_left_iter288.ban", True, True, 0.1), wheel=("whl_left_iter288.whl", False, False, 10.0),
             width=0.0, gauge=(15.875, 1435.10), fb=(1347.40, 0.0), R0=457.2, left=True,
             y=-10.35066, roll=0.766666e-3, yaw=-0.3624925e-2,
             z0=-4.2101,                            # "0, NR,  z_ws, Fz:      -4.2101       0.000"
             ycp=31.0756, zcp=19.7767, deltcp=1.2645),
    # case 32 keeps case 30's track (ZTRACK 0): guard_rail_test.ban 1 1.00 0.100 1 1, RAILY0 717.56, RAILZ0 0
    32: dict(rail=("guard_rail_test.ban", True, True, 0.1), wheel=("Car7358_0001r.whl", False, False, 10.0),
             width=2.0, absolute=(717.56, 0.0), fb=(1347.40, 0.0), R0=431.8, left=False,
             y=-9.920520, roll=-0.4340344e-2, yaw=-0.1325679e-1,
             z0=-5.3631,                            # "0, NR,  z_ws, Fz:      -5.3631       0.000"
             ycp=-51.8904, zcp=5.3158, deltcp=1.3419),
}


def contact_points(shared, name, mirror_y, mirror_z, wheel):
    """A test-bank file as CONTACT reads it (mm, y right, z down): mirrored, its zig-zag repaired (the mean of
    the two points, as filter_double_kinks), a rail's y ascending and a wheel's descending (check_inversion)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        p = read_ban(shared / MEASURED / name, mirror_y=mirror_y, mirror_z=mirror_z)
        y, z, _, _ = clean_profile(np.asarray(p.y, float), np.asarray(p.z, float))
    if (y[0] > y[-1]) != wheel:
        y, z = y[::-1], z[::-1]
    return y, z


def contact_spline(y, z, lam, width):
    """CONTACT's smoothed curve: per section between kinks, the natural cubic through that section's smoothed
    values in the input's chord length s (grid_make_ppspline). Returns s and the sections' splines."""
    s = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(y), np.diff(z)))])
    br = find_kinks(y, z, width=width)
    w = np.ones(y.size)
    w[br[1:-1]] = KINK_WEIGHT
    return s, [CubicSpline(s[a:b + 1], smooth_section(s[a:b + 1], np.stack([y[a:b + 1], z[a:b + 1]], 1), lam,
                                                      w[a:b + 1]), bc_type="natural")
               for a, b in zip(br[:-1], br[1:])]


def gauge_point(y, z, s, splines, gauge_height, per=40):
    """(y_gauge, z_min) as CONTACT's find_gauge_meas_pt (no cant): z_min the spline's top; among the points
    before the top within gauge_height of it, if the first is also the innermost, y_gauge is the spline's y
    where z = z_min + gauge_height, else the spline's least y between the first and last of them."""
    t = np.concatenate([(c.x[:-1, None] + np.arange(per)[None] / per * np.diff(c.x)[:, None]).ravel()
                        for c in splines] + [s[-1:]])
    owner = [next(c for c in splines if c.x[0] <= v <= c.x[-1]) for v in t]
    P = np.array([c(v) for c, v in zip(owner, t)])
    top = int(np.argmin(P[:, 1]))
    z_min = P[top, 1]
    before = np.flatnonzero(s < t[top])
    cand = before[z[before] - z_min <= gauge_height]
    first, last = int(cand[0]), int(before[-1]) + 1
    if int(cand[np.argmin(y[cand])]) == first:
        f = P[:, 1] - (z_min + gauge_height)
        k = int(np.flatnonzero((f[:-1] > 0) & (f[1:] <= 0) & (t[1:] <= s[last]))[0])
        c = owner[k]
        r = brentq(lambda v: c(v)[1] - z_min - gauge_height, t[k], min(t[k + 1], c.x[-1]), xtol=1e-13)
        return float(c(r)[0]), float(z_min)
    inside = (t >= s[first]) & (t <= s[last])
    return float(P[inside, 0].min()), float(z_min)


def setup(shared, case, smooth=True):
    """(surface, wheel, y, keywords, rail placement) of a case, in switchsurf's frame: one rail swept
    straight, its profile placed as CONTACT places it relative to the wheel's profile origin."""
    c = CASES[case]
    (rn, rmy, rmz, rlam), (wn, wmy, wmz, wlam) = c["rail"], c["wheel"]
    ry, rz = contact_points(shared, rn, rmy, rmz, wheel=False)
    wy, wz = contact_points(shared, wn, wmy, wmz, wheel=True)
    if not smooth:
        rlam = wlam = 0.0                                   # CONTACT's SMOOTH 0: interpolating splines
    s, splines = contact_spline(ry, rz, rlam, c["width"])
    ry, rz = smooth_profile(ry, rz, rlam, kink_width=c["width"])
    wy, wz = smooth_profile(wy, wz, wlam, kink_width=c["width"])
    if "gauge" in c:
        height, gauge = c["gauge"]
        y_gauge, z_min = gauge_point(ry, rz, s, splines, height)
        rail_y, rail_z = gauge / 2.0 - y_gauge, -z_min
    else:
        rail_y, rail_z = c["absolute"]
    offset = c["fb"][0] / 2.0 - c["fb"][1]                  # wheel profile origin from the wheelset centre
    pts = np.stack([-(ry + rail_y - offset), -(rz + rail_z)], 1) / 1000.0
    surf = PartsSurface(SliceSet.from_arrays(np.linspace(0.0, 1.0, 5), [pts] * 5, side="right"), curve=None)
    wheel = WheelProfile(-wy / 1000.0, -wz / 1000.0, nominal_radius=c["R0"] / 1000.0, side="right")
    sgn = -1.0 if c["left"] else 1.0                        # a left case is the mirrored right one
    kw = dict(roll=sgn * c["roll"], yaw=-sgn * c["yaw"], pivot_y=offset / 1000.0)   # CONTACT's yaw is −yaw
    return surf, wheel, -sgn * c["y"] / 1000.0, kw, (rail_y, rail_z, offset)


def contact_first_touch(case):
    """CONTACT's first touch as switchsurf's dz (m, up)."""
    return -CASES[case]["z0"] / 1000.0


@pytest.mark.parametrize("case", [22, 27, 28])
def test_first_touch_with_smoothing_matches_contact(shared, case):
    surf, wheel, y, kw, _ = setup(shared, case)
    touch = first_touch(surf, wheel, 0.5, y, **kw)
    assert abs(touch.dz - contact_first_touch(case)) < 5e-6
    surf_raw, wheel_raw, _, _, _ = setup(shared, case, smooth=False)
    raw = first_touch(surf_raw, wheel_raw, 0.5, y, **kw)
    assert abs(raw.dz - contact_first_touch(case)) > 10e-6            # not smoothed: 12 to 220 µm off


def test_guard_rail_contact_with_smoothing_matches_contact_brute_force(shared):
    """Case 32: the flange back on the guard rail at 79°, 13 mrad of yaw; the brute-force search on the
    smoothed geometry is 6.6 µm from CONTACT, on the raw one 57 µm."""
    surf, wheel, y, kw, _ = setup(shared, 32)
    slow = first_touch_brute(surf, wheel, 0.5, y, tol=1e-8, **kw)
    assert abs(slow.dz - contact_first_touch(32)) < 8e-6
    surf_raw, wheel_raw, _, _, _ = setup(shared, 32, smooth=False)
    raw = first_touch_brute(surf_raw, wheel_raw, 0.5, y, tol=1e-8, **kw)
    assert abs(raw.dz - contact_first_touch(32)) > 30e-6


def test_guard_rail_first_touch_finds_the_brute_force_minimum(shared):
    surf, wheel, y, kw, _ = setup(shared, 32)
    fast = first_touch(surf, wheel, 0.5, y, **kw)
    slow = first_touch_brute(surf, wheel, 0.5, y, tol=1e-8, **kw)
    assert abs(fast.dz - slow.dz) < 1e-6


@pytest.mark.parametrize("case", [22, 27, 28, 32])
def test_contact_lies_where_contact_puts_its_patch(shared, case):
    """CONTACT's CONTACT REFERENCE LOCATION of the loaded patch (YCP(R), ZCP(R) in rail-profile coordinates,
    DELTCP(TR)) lies within 1 mm and 0.05 rad of the first touch (the patch centre is not the first point)."""
    c = CASES[case]
    surf, wheel, y, kw, (rail_y, rail_z, offset) = setup(shared, case)
    slow = first_touch_brute(surf, wheel, 0.5, y, tol=1e-8, **kw)
    p = slow.contacts[0]
    sgn = -1.0 if c["left"] else 1.0
    y_rail = sgn * (-p.y * 1000.0 - rail_y + offset)                  # back to the case's own rail profile
    z_rail = -p.z * 1000.0 - rail_z
    assert abs(y_rail - c["ycp"]) < 1.0 and abs(z_rail - c["zcp"]) < 1.0
    assert abs(abs(p.angle) - c["deltcp"]) < 0.05


def test_contact_spline_is_smooth_profile():
    """The helper's sections pass through smooth_profile's points (the test's two readings agree)."""
    rng = np.random.default_rng(2)
    t = np.linspace(0.0, 30.0, 61)
    y, z = t, 0.002 * rng.standard_normal(61) + np.where(t > 15.0, t - 15.0, 0.0)
    s, splines = contact_spline(y, z, 0.5, 2.0)
    ys, zs = smooth_profile(y, z, 0.5)
    assert len(splines) == 2 and math.isclose(splines[0].x[-1], s[30])
    for c in splines:                     # a kink's stored value is the later section's: the earlier ends near it
        i = np.searchsorted(s, c.x)
        assert np.abs(c(c.x)[:-1] - np.stack([ys, zs], 1)[i][:-1]).max() < 1e-12
        assert np.abs(c(c.x)[-1] - [ys[i[-1]], zs[i[-1]]]).max() < 1e-3
