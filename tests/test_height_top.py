"""Height is the top of the section: parts-mode heights on undercut, overhanging and looping sections.

``height(S, y)`` must be the highest material at (S, y), what a wheel lowered from above meets.
The truth here is independent of the root finder (``switchsurf.surfaces.parts.roots``):

- the section curve at S sampled densely through the surface's own evaluation
  (``local_point_v``, the patch's B-spline), every crossing of the vertical line with that fine
  polyline refined by bisection on the curve, and the highest kept (:func:`top_by_sampling`);
- a closed form: a circular head undercut on both sides (a vertical line near either side meets
  it twice, the lower arc first from the track-centre side);
- finite differences of the height itself for its gradient.

Data: every measured rail of ``../shared/data/contact/measured/`` (CONTACT's test bank; z-up
MiniProf files read with ``mirror_z=True``), as two identical slices; CONTACT's bundled
switch-and-crossing sets (``contact_data.SETS``) and the demo switch in parts mode.
"""

import functools
import pathlib
import warnings

import numpy as np
import pytest

import switchsurf as ss
from switchsurf.cleaning import clean_profile
from switchsurf.errors import ProfileError
from switchsurf.surfaces.parts import PartsSurface, SliceSet

from contact_data import SETS, contact_dir, scale_for

MEASURED = pathlib.Path(__file__).resolve().parents[1].parent / "shared" / "data" / "contact" / "measured"

#: The measured rails and how they are read (the z-up MiniProf files mirrored explicitly).
RAILS = {
    "avg_HR.BAN": dict(mirror_z=True),
    "rail_left_iter288.ban": dict(mirror_z=True),
    "guard_rail_test.ban": dict(mirror_z=True),
    "site_b_hr.prr": dict(),
    "circ_r300.prr": dict(),
}

#: Rails whose section a vertical line meets more than once with crossings far apart (mm).
UNDERCUT = {"rail_left_iter288.ban": 20.0, "site_b_hr.prr": 1.0}


# ===================================================================== the truth

def top_by_sampling(surf, S, y, per=16):
    """Highest z of the crossings of the vertical lines y (m) with the surface's section at S.

    The section is sampled at ``per`` points per v segment through ``local_point_v`` (no root
    finding); every polyline piece whose y-range holds a query is refined by bisection in v on
    the curve itself, to 2^-50 of the piece. Returns the top z (NaN where nothing is crossed)
    and the number of crossings of each query.
    """
    y = np.asarray(y, dtype=float)
    N = surf.n_points
    v = np.linspace(0.0, N - 1.0, (N - 1) * per + 1)
    P = surf.local_point_v(v, np.full(v.shape, S))
    ya, yb = P[:-1, 0], P[1:, 0]
    seg = np.flatnonzero(np.isfinite(ya) & np.isfinite(yb))
    lo, hi = np.minimum(ya[seg], yb[seg]), np.maximum(ya[seg], yb[seg])
    order = np.argsort(y)
    ys = y[order]
    a, b = np.searchsorted(ys, lo, "left"), np.searchsorted(ys, hi, "right")
    n = b - a
    sg = np.repeat(seg, n)
    qs = order[np.repeat(a, n) + (np.arange(n.sum()) - np.repeat(np.cumsum(n) - n, n))]
    va, vb, fa = v[sg], v[sg + 1], ya[sg] - y[qs]
    for _ in range(50):
        m = 0.5 * (va + vb)
        fm = surf.local_point_v(m, np.full(m.shape, S))[:, 0] - y[qs]
        left = (np.sign(fm) == np.sign(fa)) & (fm != 0)
        va, fa, vb = np.where(left, m, va), np.where(left, fm, fa), np.where(left, vb, m)
    z = surf.local_point_v(0.5 * (va + vb), np.full(va.shape, S))[:, 1]
    top, low = np.full(y.size, -np.inf), np.full(y.size, np.inf)
    np.maximum.at(top, qs, z)
    np.minimum.at(low, qs, z)
    top[np.isinf(top)] = np.nan
    low[np.isinf(low)] = np.nan
    return top, low, np.bincount(qs, minlength=y.size)


def two_slice_surface(profile):
    """Parts mode of one section (y, z in m, from the track-centre side) swept between S = 0 and 1."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ss.SwitchSurfWarning)      # two slices: PCHIP in S, said once
        return PartsSurface(SliceSet.from_arrays([0.0, 1.0], [profile, profile]))


def rail_profile(name):
    """A measured rail in the track frame (m, z up) from the track-centre side, as read_slices reads a right rail."""
    path = MEASURED / name
    if not path.is_file():
        pytest.skip(f"measured profiles absent: {path}")
    read = ss.read_ban if name.lower().endswith(".ban") else ss.read_prr
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ss.SwitchSurfWarning)      # the repairs are tested elsewhere
        p = read(path, **RAILS[name])
        y, z, _, _ = clean_profile(p.y, p.z, p.lines, path=str(path))
    return np.stack([-y / 1000.0, -z / 1000.0], axis=1)


@functools.cache
def rail_surface(name):
    return two_slice_surface(rail_profile(name))


def lateral_grid(surf, S, n):
    """n lateral positions spanning the section at S (m)."""
    pts = surf.local_point_v(np.linspace(0, surf.n_points - 1, 50 * surf.n_points), np.full(50 * surf.n_points, S))
    return np.linspace(np.nanmin(pts[:, 0]), np.nanmax(pts[:, 0]), n)


def assert_top(surf, S, y, tol=1e-6):
    """height == top_by_sampling within tol (m), NaN at the same places; returns the crossing counts."""
    h = surf.height(np.full(y.size, S), y)
    top, low, count = top_by_sampling(surf, S, y)
    inside = (y > y.min()) & (y < y.max())                 # the two extreme y touch the section at one point
    np.testing.assert_array_equal(np.isfinite(h)[inside], np.isfinite(top)[inside])
    both = np.isfinite(h) & np.isfinite(top)
    err = np.abs(h[both] - top[both])
    assert err.max() < tol, f"S = {S}: worst {err.max() * 1e6:.3f} um at y = {y[both][np.argmax(err)] * 1e3:.4f} mm"
    return top, low, count


# ===================================================================== measured rails

@pytest.mark.parametrize("name", sorted(RAILS))
def test_height_is_the_top_of_every_measured_rail(name):
    surf = rail_surface(name)
    y = lateral_grid(surf, 0.5, 6001)
    top, low, count = assert_top(surf, 0.5, y)
    if name in UNDERCUT:
        # the vertical meets these sections more than once, the lower crossing far below the top
        gap = (top - low)[count > 1]
        assert np.nanmax(gap) > UNDERCUT[name] * 1e-3


def test_the_undercut_gauge_face_of_a_worn_rail():
    """rail_left_iter288.ban: under the lip, the first crossing from the track-centre side is the undercut face."""
    surf = rail_surface("rail_left_iter288.ban")
    y = np.array([0.03425, 0.0350, 0.0360])
    h = surf.height(0.5, y)
    top, low, count = top_by_sampling(surf, 0.5, y)
    assert np.all(count == 2)
    np.testing.assert_allclose(h, top, rtol=0, atol=1e-9)
    assert np.all(top - low > 0.015)                           # 15 mm and more above the undercut face
    seg, t = surf.locate(0.5, y)                                # locate answers the same point
    np.testing.assert_allclose(surf.local_point(seg, t, 0.5)[:, 1], h, rtol=0, atol=1e-9)


def test_gradient_of_the_top_branch_against_finite_differences():
    """On a worn undercut rail whose section moves and changes along S (4 slices)."""
    base = rail_profile("rail_left_iter288.ban")
    S = np.array([0.0, 0.7, 1.5, 2.0])
    profiles = [base * (1.0 + 0.01 * k) + [2e-4 * k, -1e-4 * k * k] for k in range(S.size)]
    surf = PartsSurface(SliceSet.from_arrays(S, profiles))
    rng = np.random.default_rng(21)
    yy = lateral_grid(surf, 1.0, 10)
    Sq = rng.uniform(0.05, 1.95, 4000)
    yq = rng.uniform(yy[0] + 1e-3, yy[-1] - 1e-3, 4000)
    z, zS, zy = surf.height(Sq, yq, gradient=True)
    hy, hS = 1e-8, 1e-7
    fy = (surf.height(Sq, yq + hy) - surf.height(Sq, yq - hy)) / (2 * hy)
    fS = (surf.height(Sq + hS, yq) - surf.height(Sq - hS, yq)) / (2 * hS)
    ok = np.isfinite(z) & (np.abs(zy) < 20.0)                  # not on the (near) vertical faces
    assert ok.sum() > 3000
    # a branch switch (the top jumps at the lip's end) between y ± hy is a jump in the differences
    jump = np.abs(fy - zy) * hy > 1e-6
    assert np.count_nonzero(jump & ok) <= 2
    good = ok & ~jump
    np.testing.assert_allclose(zy[good], fy[good], rtol=1e-5, atol=1e-6)
    np.testing.assert_allclose(zS[good], fS[good], rtol=1e-5, atol=1e-6)
    # and the height is the top along S too
    for s in (0.35, 1.2):
        assert_top(surf, s, lateral_grid(surf, s, 1501))


# ===================================================================== closed form

def undercut_head(R=0.010, c=(0.0, -0.010), step=0.25e-3):
    """A circular head undercut on both sides: angles −60° … 240° from the track-centre side (+y first)."""
    th = np.arange(np.radians(-60.0), np.radians(240.0) + 1e-12, step / R)
    return np.stack([c[0] + R * np.cos(th), c[1] + R * np.sin(th)], axis=1)


def test_an_undercut_circular_head_against_its_closed_form():
    R, c = 0.010, (0.0, -0.010)
    surf = two_slice_surface(undercut_head(R, c))
    y = np.linspace(-0.0099, 0.0099, 397)
    z, zS, zy = surf.height(0.5, y, gradient=True)
    upper = c[1] + np.sqrt(R ** 2 - y ** 2)
    np.testing.assert_allclose(z, upper, rtol=0, atol=1e-6)
    np.testing.assert_allclose(zy, -y / np.sqrt(R ** 2 - y ** 2), rtol=0, atol=2e-3)
    np.testing.assert_allclose(zS, 0.0, rtol=0, atol=1e-9)
    # beyond |y| = R/2 the vertical meets the lower arc too (first, on the track-centre side)
    _, low, count = top_by_sampling(surf, 0.5, y)
    under = np.abs(y) > 0.0051
    assert np.all(count[under] == 2)
    np.testing.assert_allclose(low[under], c[1] - np.sqrt(R ** 2 - y[under] ** 2), rtol=0, atol=1e-6)


def test_an_overhang_made_by_one_added_point():
    """A flat-topped head with one point pulled out past the gauge face: an overhang, a wheel meets its top."""
    y = np.r_[np.linspace(0.035, 0.030, 21), np.linspace(0.030, -0.030, 121)]
    z = np.r_[np.linspace(-0.020, -0.001, 21), np.zeros(121)]
    prof = np.stack([y, z], axis=1)
    prof = np.insert(prof, 21, [0.0345, -0.0005], axis=0)   # the added point, out beyond the face, near the top
    surf = two_slice_surface(prof)
    yq = np.linspace(0.0301, 0.0344, 44)
    top, low, count = assert_top(surf, 0.5, yq)
    assert np.all(count[:-3] >= 2) and np.all(top[:-3] - low[:-3] > 1e-3)


# ===================================================================== CONTACT's sets and the demo

@pytest.mark.parametrize("name", sorted(SETS))
def test_height_is_the_top_on_contacts_switch_sets(name):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ss.SwitchSurfWarning)
        surf = PartsSurface(ss.read_slices(contact_dir() / name, profile_scale=scale_for(name)))
    S = surf.S_sections
    for s in np.r_[S[[0, 3, -1]], 0.5 * (S[5] + S[6]), 0.37 * S[1] + 0.63 * S[2]]:
        assert_top(surf, float(s), lateral_grid(surf, float(s), 2001))


def test_height_is_the_top_on_the_demo_switch_in_parts_mode():
    from switchsurf.course import demo

    track, sections = demo.load()
    surf = PartsSurface(SliceSet.from_sections(sections), track.right)
    S = surf.S_sections
    for s in (S[0], 0.5 * (S[3] + S[4]), S[-1] - 0.1):
        assert_top(surf, float(s), lateral_grid(surf, float(s), 2001))


# ===================================================================== thesis mode refuses

def test_thesis_mode_refuses_an_undercut_profile_naming_it():
    prof = undercut_head()[::-1]                                # from −y: y rises, then turns back
    with pytest.raises(ProfileError) as info:
        ss.ProfileSection(2.5, prof[:, 0], prof[:, 1], label=7, source="worn.csv:12")
    msg = str(info.value)
    for words in ("worn.csv", "section 7", "S = 2.5 m", "not increasing", "undercut or overhanging",
                  "meets the profile 2 times", "parts mode", "PartsSurface"):
        assert words in msg, f"{words!r} not in {msg!r}"


def test_thesis_mode_still_says_reverse_for_a_profile_measured_the_other_way():
    y = np.linspace(0.02, -0.02, 81)
    with pytest.raises(ProfileError, match="reverse the nodes"):
        ss.ProfileSection(0.0, y, 0.01 * y ** 2)
