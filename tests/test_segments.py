"""Segmentation by the sign of z'' (thesis ch. 2.5), held against closed forms and scipy."""

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from scipy import interpolate, optimize

import switchsurf as ss
from switchsurf import ProfileSection, SegmentationError, check_segment_counts
from switchsurf.segments import curvature_runs, segment_profile, sign_changes

# z = c(a y²/2 − y⁴/12): z'' = c(a − y²), inflection points at exactly ±√a.
A, C = 0.02 ** 2, 7500.0
Y = np.arange(-70, 71) * 0.5e-3          # every 0.5 mm over ±35 mm
Z = C * (A * Y ** 2 / 2 - Y ** 4 / 12)
ROOT = np.sqrt(A)


@pytest.mark.parametrize("kind, options", [
    ("cubic", {}),
    ("cubic-natural", {}),
    # Clamped with the true end slopes z'(±35 mm).
    ("cubic-clamped", {"end_slopes": (C * (A * Y[0] - Y[0] ** 3 / 3), C * (A * Y[-1] - Y[-1] ** 3 / 3))}),
    ("smoothing", {}),
])
def test_quartic_breakpoints_within_10_micrometres(kind, options):
    sec = ProfileSection(0.0, Y, Z, kind, **options)
    assert sec.n_segments == 3
    np.testing.assert_allclose(sec.breakpoints[1:-1], [-ROOT, ROOT], atol=10e-6, rtol=0)
    assert sec.breakpoints[0] == Y[0] and sec.breakpoints[-1] == Y[-1]


@pytest.mark.parametrize("kind", ["akima", "makima", "pchip"])
def test_quartic_c1_kinds_three_segments_with_default_suppression(kind):
    # Their z'' jumps at nodes and flickers in sign; the default min_width
    # removes the flicker, leaving breakpoints within a node spacing.
    raw = ProfileSection(0.0, Y, Z, kind, min_width=0, curvature_threshold=0)
    assert raw.n_segments > 3
    sec = ProfileSection(0.0, Y, Z, kind)
    assert sec.n_segments == 3
    np.testing.assert_allclose(sec.breakpoints[1:-1], [-ROOT, ROOT], atol=0.5e-3)


def _literal_sign_changes(spline, y):
    """Slow literal reading of the rule: scan z'' of a scipy spline on a fine
    grid within every interval (one-sided limits at the nodes), and locate
    each change between consecutive non-zero samples by bisection, or at the
    node when the change happens across it."""
    pts, vals, node_of = [], [], []
    for i in range(y.size - 1):
        a, b = y[i], y[i + 1]
        t = np.linspace(a, b, 41)
        t[0], t[-1] = a + 1e-9 * (b - a), b - 1e-9 * (b - a)
        pts.extend(t)
        vals.extend(spline(t, 2))
        node_of.extend([i] + [None] * 39 + [i + 1])
    pts, vals = np.array(pts), np.array(vals)
    keep = np.flatnonzero(vals != 0)
    out = []
    for p, q in zip(keep[:-1], keep[1:]):
        if vals[p] * vals[q] > 0:
            continue
        if node_of[p] is not None and node_of[p] == node_of[q]:
            out.append(y[node_of[p]])
        elif q == p + 2 and vals[p + 1] == 0:
            out.append(pts[p + 1])
        else:
            out.append(optimize.brentq(lambda s: spline(s, 2), pts[p], pts[q], xtol=1e-15))
    return np.array(out)


@settings(max_examples=40, deadline=None)
@given(st.lists(st.integers(-1000, 1000), min_size=6, max_size=30), st.sampled_from(["cubic", "pchip", "akima"]))
def test_sign_changes_match_a_literal_scan(values, kind):
    z = 1e-6 * np.array(values, dtype=float)       # µm steps up to ±1 mm
    y = np.linspace(0.0, 0.5e-3 * (z.size - 1), z.size)
    ref = {"cubic": interpolate.CubicSpline, "pchip": interpolate.PchipInterpolator,
           "akima": interpolate.Akima1DInterpolator}[kind](y, z)
    # Stretches where z'' vanishes identically have no sign; the literal scan
    # cannot say where they change it, so such data are left out.
    d2 = ref.derivative(2)
    ends = np.abs(np.stack([d2.c[-1], d2(y[1:] - 1e-12 * y[-1])]))
    assume(np.all(np.max(ends, axis=0) > 1e-9 * max(np.max(ends), 1e-300)))
    expected = _literal_sign_changes(ref, y)
    got = sign_changes(ProfileSection(0.0, y, z, kind).pp, y[0], y[-1])
    # Flat stretches (z'' ≡ 0) are excluded by construction of random data.
    assert got.size == expected.size
    np.testing.assert_allclose(got, expected, atol=1e-12)


def test_pchip_sign_change_at_a_node_is_located_on_the_node():
    sec = ProfileSection(0.0, Y, Z, "pchip")
    changes = sec.segmentation.raw_sign_changes
    ref = interpolate.PchipInterpolator(Y, Z)
    on_nodes = [c for c in changes if np.min(np.abs(Y - c)) < 1e-15]
    assert on_nodes, "the quartic's pchip z'' jumps sign at some nodes"
    for c in on_nodes:
        left, right = ref(c - 1e-9, 2), ref(c + 1e-9, 2)
        assert left * right < 0


def test_runs_cover_the_range_and_alternate():
    sec = ProfileSection(0.0, Y, Z, "pchip")
    runs = curvature_runs(sec.pp, Y[0], Y[-1])
    assert runs[0].start == Y[0] and runs[-1].end == Y[-1]
    for r, s in zip(runs[:-1], runs[1:]):
        assert r.end == s.start and r.sign != s.sign


def test_min_width_removes_a_narrow_spurious_run():
    # A dimple 0.5 µm deep and about 0.6 mm wide on the left crown adds a
    # valley run about 0.3 mm wide.
    dimple = -0.5e-6 * np.exp(-((Y + 0.03) / 0.3e-3) ** 2)
    z = Z + dimple
    literal = ProfileSection(0.0, Y, z, min_width=0, curvature_threshold=0)
    assert literal.n_segments == 5
    default = ProfileSection(0.0, Y, z)
    assert default.n_segments == 3
    np.testing.assert_allclose(default.breakpoints[1:-1], [-ROOT, ROOT], atol=10e-6)


def test_curvature_threshold_removes_a_flat_wave():
    # The same shape but a million times flatter: |κ| < 3e-6 1/m everywhere.
    flat = Z * 1e-6
    assert ProfileSection(0.0, Y, flat, curvature_threshold=0).n_segments == 3
    sec = ProfileSection(0.0, Y, flat, curvature_threshold=0.5)
    assert sec.n_segments == 1
    # Realistic curvature is untouched by the default threshold.
    assert ProfileSection(0.0, Y, Z).n_segments == 3


def test_segment_profile_on_a_subrange():
    sec = ProfileSection(0.0, Y, Z)
    seg = segment_profile(sec.pp, 0.0, Y[-1])
    assert seg.breakpoints[0] == 0.0 and seg.breakpoints.size == 3
    assert seg.breakpoints[1] == pytest.approx(ROOT, abs=10e-6)
    assert list(seg.signs) == [1, -1]


def test_check_segment_counts_passes_and_returns_the_count():
    secs = [ProfileSection(S, Y, Z, curve="right", label=k) for k, S in enumerate((1.0, 2.0, 3.0))]
    assert check_segment_counts(secs) == 3
    assert check_segment_counts(secs, expected=3) == 3


def test_check_segment_counts_lists_every_offending_section():
    good = [ProfileSection(S, Y, Z, label=k) for k, S in enumerate((1.0, 2.0, 4.0))]
    crown = ProfileSection(3.0, Y, -(Y ** 2), label=3)               # one segment
    waves = ProfileSection(5.5, Y, 1e-3 * np.sin(Y / 4e-3), label=4)   # many
    with pytest.raises(SegmentationError) as info:
        check_segment_counts(good[:2] + [crown] + good[2:] + [waves])
    msg = str(info.value)
    assert "2 of 5 sections do not split into 3 segments" in msg
    assert "section 3 at S = 3 m: 1 segment(s)" in msg
    assert "section 4 at S = 5.5 m:" in msg
    n_waves = waves.n_segments
    assert f"{n_waves} segment(s)" in msg
    # Where the sign changes are, in mm (sin(y/4 mm) changes sign at multiples of 4π mm).
    assert "12.566" in msg and "raw sign changes" in msg
    assert "section 0" not in msg
    assert "explicit breakpoints" in msg


def test_check_segment_counts_reports_unsegmentable_sections():
    secs = [ProfileSection(1.0, Y, Z), ProfileSection(2.0, Y, Z, "linear", label="lin")]
    with pytest.raises(SegmentationError, match="section lin at S = 2 m: z'' of this 'linear' profile is zero"):
        check_segment_counts(secs, expected=3)


def test_sections_none_of_which_can_be_segmented_are_refused():
    y = np.linspace(-0.03, 0.03, 61)
    linear = [ss.ProfileSection(S, y, 0.01 * y, spline="linear") for S in (1.0, 2.0, 3.0, 4.0)]
    with pytest.raises(ss.SegmentationError, match="4 of 4 sections"):
        ss.check_segment_counts(linear)
    curve = ss.TrackCurve(np.arange(6.0), np.arange(6.0), *([np.zeros(6)] * 5))
    with pytest.raises(ss.SegmentationError, match="do not split"):
        ss.SwitchSurface(curve, linear)
