"""First touch on measured and worn profiles, held to the brute force on the same geometry.

- The brute force itself (switchsurf.contact.brute: a 10 µm grid of profile
  points, each circle sampled and refined without derivatives) against
  closed forms to nm: a 1:20 cone on a circular crown with roll and yaw, a
  barrel wheel on a flat rail rising 1:10, a barrel wheel over two crowns
  (both contacts and the second one's gap).
- first_touch against that brute force on every rail × wheel of the shared
  measured set (CONTACT's test bank, ``data/contact/measured``: MiniProf and
  SIMPACK rails, MiniProf and SIMPACK worn wheels) at a thinned set of
  lateral shifts from flange contact (y = −16 mm) to the field side
  (y = +8 mm), with and without roll and yaw: dz within 1 µm, every contact
  at least 5 µm deep (its valley's rim at least 5 µm above it) and within
  ``near`` listed. The full sweep (every 0.5 mm, three rotations) is
  ``scripts/contact_sweep.py``.

The rails are prismatic parts-mode surfaces: the profile at two slices
(SliceSet.from_arrays), as CONTACT sweeps a single rail profile.
"""

import pathlib
import warnings

import numpy as np
import pytest

import switchsurf as ss
from switchsurf.cleaning import clean_profile
from switchsurf.contact import first_touch
from switchsurf.contact.brute import first_touch_brute, valley_depths

import test_contact as tc

MEASURED = pathlib.Path(__file__).resolve().parents[1].parent / "shared" / "data" / "contact" / "measured"

#: Rails: (file, whether MiniProf with z up, read with mirror_z=True).
RAILS = {"avg_HR.BAN": True, "rail_left_iter288.ban": True, "guard_rail_test.ban": True,
         "site_b_hr.prr": False, "circ_r300.prr": False}
WHEELS = ("Car7216_0001r.whl", "Car7358_0001r.whl", "avg_wheel.whl", "whl_left_iter288.whl",
          "worn_high_mileage.prw")
#: Rotations tried: (roll, yaw) in rad, about a wheelset centre 0.75 m from the rail's gauge side.
ROTATIONS = ((0.0, 0.0), (0.01, 0.013), (-0.008, -0.006))
#: Clearance (m) at y = 0 between the wheel's flange (10 mm below its tread datum) and the rail's gauge
#: point (14 mm below its top): flange contact begins near y = −8 mm.
CLEARANCE = 0.008
S0 = 0.5                   # track position of every query (m), between the two slices
DEEP = 5e-6                # a contact whose valley is at least this deep must be listed (m)


# ===================================================================== geometry


def measured_rail(name):
    """A prismatic parts-mode surface of a measured rail (right side) and its cleaned points (CONTACT frame, mm).

    MiniProf rails of the set store z up and are read with ``mirror_z=True``;
    the points are cleaned as ``read_slices`` cleans a slice, then placed at
    S = 0 and 1 m.
    """
    path = MEASURED / name
    if not path.is_file():
        pytest.skip(f"the measured profiles are absent: {path}")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ss.SwitchSurfWarning)
        prof = ss.read_ban(path, mirror_z=True) if RAILS[name] else ss.read_prr(path)
        yc, zc, _, _ = clean_profile(prof.y, prof.z, prof.lines, path=str(path))
        pts = np.stack([-yc / 1000.0, -zc / 1000.0], axis=1)
        surf = ss.PartsSurface(ss.SliceSet.from_arrays([0.0, 1.0], [pts, pts], side="right"), curve=None)
    return surf, (yc, zc)


def measured_wheel(name):
    """A measured wheel of the set, read as a right wheel (R0 = 0.46 m)."""
    path = MEASURED / name
    if not path.is_file():
        pytest.skip(f"the measured profiles are absent: {path}")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ss.SwitchSurfWarning)
        return ss.read_wheel(path)


def gauge_point(yc, zc):
    """Track y (m) of a rail's gauge point: 14 mm below the top of its running head, on the track-centre side.

    The guard rail's running head is the part beyond its flangeway (y_c > 25
    mm); a rail whose track-centre side does not reach 14 mm below its top
    (``avg_HR.BAN``) gives its first point.
    """
    head = yc > 25.0 if yc.min() < -50.0 else np.ones(yc.size, dtype=bool)
    yh, zh = yc[head], zc[head]
    top = int(np.argmin(zh))
    below = np.flatnonzero(zh[:top] >= zh[top] + 14.0)
    return -(yh[below[-1]] if below.size else yh[0]) / 1000.0


def flange_point(wheel):
    """y_w (m) of the flange's face towards the tread, 10 mm below the tread datum (z_w = −10 mm)."""
    s = np.linspace(0.0, wheel.length, 20001)
    y, z = wheel.point(s)
    tip = int(np.argmin(z))
    face = np.flatnonzero((y < y[tip]) & (z >= -0.010))
    return float(y[face[np.argmax(y[face])]])


def case(rail, wheel):
    """(surface, wheel, y0): y0 the wheel's lateral place (m) at y = 0, flange ``CLEARANCE`` from the gauge point."""
    surf, (yc, zc) = measured_rail(rail)
    w = measured_wheel(wheel)
    return surf, w, gauge_point(yc, zc) + CLEARANCE - flange_point(w)


def compare(surf, wheel, y0, y, roll=0.0, yaw=0.0, near=0.0005):
    """first_touch and the brute force at shift y0 + y: (dz difference (m), brute contacts not listed).

    A brute-force contact must be listed when its valley is at least
    ``DEEP`` deep and its gap at most ``near`` − 1 µm: some contact of the
    search within 0.5 mm of it along the wheel profile with a gap within 1 µm.
    """
    kw = dict(roll=roll, yaw=yaw, pivot_y=0.75 - y0 if (roll or yaw) else None, near=near)
    fast = first_touch(surf, wheel, S0, y0 + y, **kw)
    slow = first_touch_brute(surf, wheel, S0, y0 + y, **kw)
    depth = valley_depths(surf, wheel, slow)
    missing = []
    for c, d in zip(slow.contacts, depth):
        if d < DEEP or c.gap > near - 1e-6:
            continue
        if not any(abs(f.s_wheel - c.s_wheel) < 5e-4 and abs(f.gap - c.gap) < 1e-6 for f in fast.contacts):
            missing.append(c)
    return fast.dz - slow.dz, missing


# ===================================================================== the brute force against closed forms


def test_brute_force_cone_on_crown_with_roll_and_yaw():
    """tc.cone_on_crown's closed form (test_contact.py): a 1:20 cone on a crown of radius 0.3 m, to 1 nm."""
    surf = tc.parts_surface(tc.crown(0.3))
    for roll, yaw, shift in ((0.01, 0.004, -0.002), (-0.008, -0.006, 0.003)):
        b = first_touch_brute(surf, tc.cone_wheel(1 / 20), 0.5, shift, roll=roll, yaw=yaw, pivot_y=tc.PIVOT)
        dz, X, beta, _ = tc.cone_on_crown(0.5, shift, roll, yaw, 1 / 20, 0.3, tc.PIVOT)
        assert abs(b.dz - dz) < 1e-9
        assert np.abs(np.array([b.contacts[0].x, b.contacts[0].y, b.contacts[0].z]) - X).max() < 20e-6


def test_brute_force_barrel_on_a_rail_rising_one_in_ten():
    """A barrel wheel (radius 0.2 m) on a flat rail rising 1:10 in S: dz = 0.05 + R0(√1.01 − 1), to 1 nm.

    The wheel circle of radius R0 touches the plane z = S/10 where its normal
    is the plane's: x = S + R0 sin(atan 0.1), lifted R0(√1.01 − 1) above the
    plane's height at S (0.05 m at S = 0.5).
    """
    surf = tc.parts_surface(tc.flat(), rise=0.1)
    b = first_touch_brute(surf, tc.barrel_wheel(0.2), 0.5, 0.0)
    assert abs(b.dz - (0.05 + tc.R0 * (np.sqrt(1.01) - 1))) < 1e-9
    assert abs(b.contacts[0].x - (0.5 + tc.R0 * np.sin(np.arctan(0.1)))) < 20e-6


def test_brute_force_two_crowns_both_contacts_and_the_second_gap():
    """tc.two_crowns (test_contact.py): crowns of radius 0.08 m, 0.2 mm apart in height, a barrel wheel of 0.5 m.

    Each crown alone lifts the wheel to top − 0.08 − 0.5 + √(0.58² − (y − c)²)
    (the wheel circle's centre 0.58 m from the crown's); the first touch is
    the higher, the second contact's gap their difference; to 1 nm.
    """
    y, z, _ = tc.two_crowns()
    surf = tc.parts_surface((y, z))
    b = first_touch_brute(surf, tc.barrel_wheel(0.5), 0.5, 0.001)
    dzs = [top - 0.08 - 0.5 + np.sqrt(0.58 ** 2 - (0.001 - c) ** 2) for top, c in ((0.0, -0.02), (-2e-4, 0.02))]
    assert b.n_contacts == 2
    assert abs(b.dz - max(dzs)) < 1e-9
    assert abs(b.contacts[1].gap - abs(dzs[0] - dzs[1])) < 1e-9
    assert valley_depths(surf, tc.barrel_wheel(0.5), b)[1] > 1e-4


# ===================================================================== first_touch against the brute force

#: A thinned set of positions per rail × wheel: (y in mm, rotation index); the full sweep is the script's.
THINNED = ((-16.0, 0), (-9.5, 1), (-4.0, 2), (1.5, 0), (8.0, 1))


@pytest.mark.parametrize("rail", sorted(RAILS))
@pytest.mark.parametrize("wheel", WHEELS)
def test_first_touch_agrees_with_brute_force_on_measured_profiles(rail, wheel):
    """dz within 1 µm of the brute force's and every contact at least 5 µm deep listed, at THINNED positions.

    The undercut gauge face of ``rail_left_iter288.ban`` is held too: its
    height is the top of the section, so the gap has no jump there that a
    wheel could sink through (before, those positions differed by up to mm).
    """
    surf, w, y0 = case(rail, wheel)
    bad = []
    for y_mm, r in THINNED:
        roll, yaw = ROTATIONS[r]
        diff, missing = compare(surf, w, y0, y_mm / 1000.0, roll, yaw)
        if abs(diff) >= 1e-6 or missing:
            bad.append((y_mm, ROTATIONS[r], diff, missing))
    assert not bad, (rail, wheel, bad)
