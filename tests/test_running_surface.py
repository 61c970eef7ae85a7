"""What both surface modes share (switchsurf.surfaces.base): one query check, one meaning of ends."""

import warnings

import numpy as np
import pytest

import switchsurf as ss
from switchsurf.errors import DomainError, TrackError
from switchsurf.surfaces.base import end_blend


@pytest.fixture(scope="module")
def both():
    """The demo switch in thesis mode and in parts mode, on the same rail curve."""
    track, sections = ss.demo.load()
    thesis = ss.SwitchSurface(track.right, sections)
    parts = ss.PartsSurface(ss.SliceSet.from_sections(sections), track.right)
    return thesis, parts


@pytest.mark.parametrize("mode", [0, 1], ids=["thesis", "parts"])
@pytest.mark.parametrize("segment, t, S, words", [
    (0, True, 10.0, "t must be a real number"),
    (0, np.nan, 10.0, r"outside \[0, 1\]"),
    (0, 1.0 + 1e-9, 10.0, r"outside \[0, 1\].*t must lie"),
    (3, 0.5, 10.0, r"segment 3 is out of range \(outside 0..2\): this surface has 3 segments"),
    (True, 0.5, 10.0, "must be integers"),
    (0.5, 0.5, 10.0, r"must be integers \(whole numbers\)"),
    (0, 0.5, np.nan, "outside the track curve"),
    (0, 0.5, 31.0, "outside the track curve"),
])
def test_one_query_check_with_the_same_words(both, mode, segment, t, S, words):
    with pytest.raises(DomainError, match=words):
        both[mode].point(segment, t, S)


@pytest.mark.parametrize("mode", [0, 1], ids=["thesis", "parts"])
def test_t_within_rounding_is_accepted(both, mode):
    s = both[mode]
    np.testing.assert_array_equal(s.local_point(1, 1.0 + 1e-13, 12.0), s.local_point(1, 1.0, 12.0))
    np.testing.assert_array_equal(s.local_point(1, -1e-13, 12.0), s.local_point(1, 0.0, 12.0))


@pytest.mark.parametrize("mode", [0, 1], ids=["thesis", "parts"])
def test_sweep_covers_the_curve_and_blends_C1(both, mode):
    """ends='sweep' in either mode: S_range is the curve's; at the first and last section and at
    the end of each blend zone the surface is continuous and C¹ in S (one-sided differences);
    beyond the zone it is the end profile, unchanged."""
    s = both[mode]
    assert s.S_range == s.curve.S_range
    t = np.linspace(0.05, 0.95, 7)
    h = 1e-6
    for S_e, ell, side in ((s.S_sections[0], s.blend_length[0], -1), (s.S_sections[-1], s.blend_length[1], 1)):
        lo, hi = s.S_range
        for S_j in [S for S in (S_e, S_e + side * ell) if lo + 2 * h <= S <= hi - 2 * h]:
            for j in range(s.n_segments):
                jump = s.local_point(j, t, S_j + 1e-12) - s.local_point(j, t, S_j - 1e-12)
                assert np.abs(jump).max() < 1e-12
                mid = s.local_point(j, t, S_j)
                d_left = (mid - s.local_point(j, t, S_j - h)) / h
                d_right = (s.local_point(j, t, S_j + h) - mid) / h
                assert np.abs(d_left - d_right).max() < 1e-4 * max(1e-2, np.abs(d_left).max())
        far = S_e + side * (ell + 0.5)
        if not lo <= far <= hi:
            continue                                   # the blend zone reaches the curve's end
        for j in range(s.n_segments):
            np.testing.assert_allclose(s.local_point(j, t, far), s.local_point(j, t, S_e), rtol=0, atol=1e-15)
            assert np.abs(s.local_point(j, t, far, nu_S=1)).max() == 0.0


def test_parts_blend_is_the_formula(both):
    """Parts mode holds its blend zones as pieces of its patch; they equal
    p_e(v) + ∂p/∂S(v, S_e)·g(s), computed here from the surface at the end slice."""
    _, parts = both
    v = np.linspace(0, parts.n_points - 1, 41)
    for S_e, ell, side in ((parts.S_sections[0], parts.blend_length[0], -1.0),
                           (parts.S_sections[-1], parts.blend_length[1], 1.0)):
        p_e = parts.local_point_v(v, np.full(v.shape, S_e))
        d_e = parts.local_point_v(v, np.full(v.shape, S_e), nu_S=1)
        for frac in (0.1, 1 / 3, 0.8):
            s = side * frac * ell
            g, g1, _ = end_blend(np.array(s), side, ell)
            got = parts.local_point_v(v, np.full(v.shape, S_e + s))
            np.testing.assert_allclose(got, p_e + d_e * g, rtol=0, atol=1e-12)
            np.testing.assert_allclose(parts.local_point_v(v, np.full(v.shape, S_e + s), nu_S=1), d_e * g1,
                                       rtol=0, atol=1e-10)


def test_the_two_modes_agree_in_the_swept_ends(both):
    """Beyond the blend zones both modes are their end section swept, exactly, so they differ
    there as they do at the section (28 µm at most, next to the gauge face; see test_modes)."""
    thesis, parts = both
    sec = thesis.sections[0]
    y = np.linspace(sec.segment_ends(0)[0] - 1e-4, sec.segment_ends(2)[1] + 1e-4, 60)
    S_e = parts.S_sections[0]
    for surf in both:
        np.testing.assert_array_equal(surf.height(1.0, y), surf.height(S_e, y))
    assert np.nanmax(np.abs(parts.height(1.0, y) - thesis.height(1.0, y))) < 28e-6


def test_ends_error_refuses_beyond_the_sections_in_both_modes():
    track, sections = ss.demo.load()
    for surf in (ss.SwitchSurface(track.right, sections, ends="error"),
                 ss.PartsSurface(ss.SliceSet.from_sections(sections), track.right, ends="error")):
        assert surf.S_range == (3.0, 26.0)
        with pytest.raises(DomainError, match=r"outside the (sections|slices).*ends='error'"):
            surf.height(2.9, 0.0)


def test_parts_without_a_curve_use_a_straight_reference_line():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ss.SwitchSurfWarning)
        nose = ss.SwitchSurface.from_slices(ss.demo.contact_path("cross_nose.slcs"))
    assert isinstance(nose.curve, ss.TrackCurve)
    r = nose.point(1, 0.5, 0.05)
    yz = nose.local_point(1, 0.5, 0.05)
    np.testing.assert_allclose(r, [0.05, yz[0], yz[1]], rtol=0, atol=1e-15)   # S = X, frame = identity


def test_straight_track_curve():
    c = ss.TrackCurve.straight((-2.0, 3.0), name="right")
    S = np.array([-2.0, 0.5, 3.0])
    np.testing.assert_array_equal(c.position(S), np.stack([S, 0 * S, 0 * S], axis=-1))
    np.testing.assert_array_equal(c.frame(S), np.broadcast_to(np.eye(3), (3, 3, 3)))
    np.testing.assert_array_equal(c.position(0.5, 1), [1.0, 0.0, 0.0])
    assert c.diagnostics().ok and c.name == "right" and c.S_range == (-2.0, 3.0)
    with pytest.raises(TrackError, match="first below the second"):
        ss.TrackCurve.straight((1.0, 1.0))
