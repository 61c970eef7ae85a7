"""Segmentation by a prescribed curvature-sign pattern, held against independent truth.

References: a slow, literal pool-adjacent-violators fit and an exhaustive
search over breakpoints (the dynamic programme must find the same optimum);
chains of circular arcs with known junctions and turns; the demo
generator's noise-free breakpoints (``demo_switch_breakpoints.csv``); plain
rail heads, which have no valley.
"""

import ast
import dataclasses
import itertools
import math
import pathlib
import subprocess
import sys

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import switchsurf as ss
from switchsurf.errors import ProfileError, SegmentationError
from switchsurf.pattern import (DEFAULT_MIN_TURN, chord_angles, isolated_spikes, monotone_interval_costs,
                                segment_by_pattern)

DATA = pathlib.Path(ss.__file__).resolve().parent / "data"
VALLEY = (-1, 1, -1)


# -- references ------------------------------------------------------------------

def slow_isotonic(x, w):
    """Non-decreasing weighted least squares, literally: pool the first violating
    neighbours into their weighted mean until no pair violates. Returns (fit, error)."""
    blocks = [[float(a), float(b), 1] for a, b in zip(x, w)]        # mean, weight, count
    while True:
        for i in range(len(blocks) - 1):
            if blocks[i][0] > blocks[i + 1][0]:
                (m1, w1, n1), (m2, w2, n2) = blocks[i], blocks[i + 1]
                blocks[i:i + 2] = [[(m1 * w1 + m2 * w2) / (w1 + w2), w1 + w2, n1 + n2]]
                break
        else:
            break
    fit = np.concatenate([np.full(n, m) for m, _, n in blocks]) if blocks else np.array([])
    return fit, float(np.sum(np.asarray(w) * (np.asarray(x) - fit) ** 2))


def exhaustive(theta, w, directions):
    """Best breakpoints (non-empty segments) by trying every placement."""
    n = theta.size
    best = (np.inf, None)
    for cuts in itertools.combinations(range(1, n), len(directions) - 1):
        ends = (0, *cuts, n)
        cost = sum(slow_isotonic(d * theta[a:b], w[a:b])[1] for d, a, b in zip(directions, ends[:-1], ends[1:]))
        if cost < best[0]:
            best = (cost, ends)
    return best


def arc_chain(curvatures, lengths, theta0=0.0, spacing=0.5e-3, offset=0.0):
    """Tangent-continuous circular arcs of the given curvatures (1/m) and lengths (m).

    Points every ``spacing`` of arc length from ``offset``; returns y, z and
    the junctions (m) as points (k, 2), in closed form.
    """
    kappa, length = np.asarray(curvatures, float), np.asarray(lengths, float)
    s_start = np.concatenate([[0.0], np.cumsum(length)])
    angle = theta0 + np.concatenate([[0.0], np.cumsum(kappa * length)])
    y0 = np.concatenate([[0.0], np.cumsum((np.sin(angle[1:]) - np.sin(angle[:-1])) / kappa)])
    z0 = np.concatenate([[0.0], np.cumsum(-(np.cos(angle[1:]) - np.cos(angle[:-1])) / kappa)])

    def point(s):
        j = np.clip(np.searchsorted(s_start, s, side="right") - 1, 0, kappa.size - 1)
        t0, t = angle[j], angle[j] + kappa[j] * (s - s_start[j])
        return np.stack([y0[j] + (np.sin(t) - np.sin(t0)) / kappa[j],
                         z0[j] - (np.cos(t) - np.cos(t0)) / kappa[j]], axis=-1)

    s = offset + spacing * np.arange(int(np.floor((s_start[-1] - offset) / spacing)) + 1)
    p = point(s)
    return p[:, 0], p[:, 1], point(s_start[1:-1])


def demo_truth():
    """[(section, (4, 2) noise-free breakpoints (y, z) in m)] of the demo switch."""
    truth = ss.demo.load_true_breakpoints()
    return [(sec, truth[sec.label].points) for sec in ss.read_profiles(DATA / "demo_switch.csv")]


def found_points(seg):
    return np.stack([seg.breakpoints_y, seg.breakpoints_z], axis=1)


# -- the costs and the optimum ------------------------------------------------------

@settings(max_examples=40, deadline=None)
@given(st.lists(st.tuples(st.floats(-2.0, 2.0), st.floats(0.1, 3.0)), min_size=1, max_size=12))
def test_interval_costs_match_a_literal_isotonic_fit(data):
    x, w = np.array(data).T
    C = monotone_interval_costs(x, w)
    scale = max(1.0, float(np.sum(w * x * x)))
    for a in range(x.size + 1):
        assert C[a, a] == 0.0
        for b in range(a + 1, x.size + 1):
            assert C[a, b] == pytest.approx(slow_isotonic(x[a:b], w[a:b])[1], abs=1e-12 * scale)
        assert np.all(np.isinf(C[a, :a]))


def test_interval_costs_match_scipy():
    isotonic = pytest.importorskip("scipy.optimize").__dict__.get("isotonic_regression")
    if isotonic is None:
        pytest.skip("scipy.optimize.isotonic_regression needs scipy >= 1.12")
    rng = np.random.default_rng(4)
    x, w = np.cumsum(rng.standard_normal(60)), rng.uniform(0.5, 2.0, 60)
    C = monotone_interval_costs(x, w)
    for a, b in [(0, 60), (3, 41), (17, 18), (20, 59)]:
        fit = isotonic(x[a:b], weights=w[a:b]).x
        assert C[a, b] == pytest.approx(np.sum(w[a:b] * (x[a:b] - fit) ** 2), rel=1e-10)


@settings(max_examples=30, deadline=None)
@given(st.lists(st.tuples(st.floats(0.2e-3, 1e-3), st.floats(-0.6e-3, 0.6e-3)), min_size=8, max_size=16),
       st.sampled_from([(-1, 1, -1), (1, -1), (1, -1, 1, -1)]))
def test_dynamic_programme_finds_the_exhaustive_optimum(steps, pattern):
    dy, dz = np.array(steps).T
    y, z = np.concatenate([[0.0], np.cumsum(dy)]), np.concatenate([[0.0], np.cumsum(dz)])
    if y.size < 2 * len(pattern) + 1:
        return
    seg = segment_by_pattern(y, z, pattern, force=True, spike_mad=None)
    theta, w = chord_angles(y, z)
    np.testing.assert_allclose(seg.theta, theta, rtol=0, atol=1e-15)
    np.testing.assert_allclose(seg.chord_length, w, rtol=1e-15)
    cost, ends = exhaustive(theta, w, pattern)          # y increases: θ follows the pattern's signs
    assert seg.cost == pytest.approx(cost, rel=1e-9, abs=1e-15)
    # The same breakpoints, unless another placement is equally good to rounding.
    if tuple(seg.chord_breaks) != ends:
        alt = sum(slow_isotonic(d * theta[a:b], w[a:b])[1]
                  for d, a, b in zip(pattern, seg.chord_breaks[:-1], seg.chord_breaks[1:]))
        assert alt == pytest.approx(cost, rel=1e-9, abs=1e-15)
    # The fit is monotone the way the pattern says on every segment, and its error is the cost.
    for d, a, b in zip(pattern, seg.chord_breaks[:-1], seg.chord_breaks[1:]):
        assert b > a
        assert np.all(d * np.diff(seg.theta_fit[a:b]) >= -1e-12)
    assert np.sum(w * (theta - seg.theta_fit) ** 2) == pytest.approx(seg.cost, rel=1e-9, abs=1e-15)


# -- exact geometry ---------------------------------------------------------------------

@settings(max_examples=40, deadline=None)
@given(first=st.sampled_from([-1, 1]),
       arcs=st.lists(st.tuples(st.floats(3e-3, 100e-3), st.floats(0.4, 1.5)), min_size=1, max_size=5),
       theta0=st.floats(-1.0, 1.0), offset=st.floats(0.0, 0.5e-3), reverse=st.booleans())
def test_breakpoints_land_on_the_junctions_of_circular_arcs(first, arcs, theta0, offset, reverse):
    signs = first * (-1) ** np.arange(len(arcs))
    radius, turn = np.array(arcs).T
    length = np.maximum(radius * turn, 2.5e-3)              # at least five chords per arc
    y, z, junctions = arc_chain(signs / radius, length, theta0, offset=offset)
    if reverse:                                             # the same curve, listed the other way
        y, z, junctions, signs, radius, length = y[::-1], z[::-1], junctions[::-1], signs[::-1], \
            radius[::-1], length[::-1]
    # Pattern signs are those of z'' for y increasing; dθ/ds flips with the direction.
    orientation = np.sign(y[-1] - y[0])
    direction = -1 if reverse else 1
    pattern = tuple(int(orientation * direction * p) for p in signs)
    # force: an end arc the points cover only in part may turn less than min_turn
    seg = segment_by_pattern(y, z, pattern, force=True)
    assert seg.orientation == orientation
    assert list(seg.segment_signs) == list(pattern)
    assert seg.spikes.size == 0
    np.testing.assert_allclose(found_points(seg)[1:-1], junctions, atol=0.05e-3, rtol=0)
    # Evidence is the turn: exact inside; at the profile's ends short by what the
    # points do not cover (up to a chord at either end) and half an end chord.
    true_turn = length / radius
    chord_turn = 0.5e-3 / radius
    ends = np.zeros(len(arcs), bool)
    ends[[0, -1]] = True
    assert np.all(np.abs(seg.evidence - true_turn)[~ends] < 0.01)
    assert not set(seg.weak) - {0, len(arcs) - 1}                # every arc turns >= 0.4 rad
    assert np.all((seg.evidence - true_turn)[ends] < 0.01)
    assert np.all((true_turn - seg.evidence)[ends] < 3 * chord_turn[ends] + 0.01)


def test_overhanging_face():
    # A crown that turns past the vertical (y runs back for a while), a valley,
    # and a crown: the pattern is still (-1, +1, -1), in summed chord length.
    y, z, junctions = arc_chain([-1 / 6e-3, 1 / 4e-3, -1 / 20e-3], [15e-3, 8e-3, 20e-3], theta0=0.6)
    assert np.any(np.diff(y) < 0) and y[-1] > y[0]
    seg = segment_by_pattern(y, z, VALLEY)
    np.testing.assert_allclose(found_points(seg)[1:3], junctions, atol=0.05e-3)


def test_the_pattern_of_a_profile_read_the_other_way():
    # Crown then valley, for y increasing; listed towards -y, the same points are
    # valley then crown in point order, and the segments follow the points.
    y, z, junctions = arc_chain([-1 / 13e-3, 1 / 5e-3], [12e-3, 6e-3], theta0=0.3)
    forward = segment_by_pattern(y, z, (-1, 1))
    backward = segment_by_pattern(y[::-1], z[::-1], (1, -1))
    assert forward.orientation == 1 and backward.orientation == -1
    np.testing.assert_allclose(backward.breakpoints_y, forward.breakpoints_y[::-1], atol=1e-9)
    np.testing.assert_allclose(backward.evidence, forward.evidence[::-1], atol=1e-9)
    np.testing.assert_allclose(found_points(forward)[1], junctions[0], atol=0.05e-3)
    with pytest.raises(SegmentationError, match="do not support"):
        segment_by_pattern(y[::-1], z[::-1], (-1, 1))


def test_a_single_segment_is_the_whole_profile():
    y, z = ss.rail_head("60E1", 1 / 40)
    seg = segment_by_pattern(y, z, (-1,))
    assert seg.n_segments == 1 and seg.breakpoints_s[0] == 0.0
    assert (seg.breakpoints_y[0], seg.breakpoints_y[-1]) == (y[0], y[-1])
    # 60E1 turns its tangent by 2 (π/2 − atan(1/20)) from flank to flank, less the end chords'.
    assert seg.evidence[0] == pytest.approx(math.pi - 2 * math.atan(1 / 20), abs=0.1)


def test_demo_sections_exact_agree_with_the_geometric_truth_and_the_thesis_rule():
    for sec, truth in demo_truth():
        seg = segment_by_pattern(sec.y, np.asarray(sec.z), VALLEY)
        assert seg.spikes.size == 0
        found = found_points(seg)
        np.testing.assert_array_equal(found[[0, -1]], truth[[0, -1]])
        distance = np.hypot(*(found - truth).T)
        assert np.all(distance < 0.1e-3), (sec.label, distance)
        # The thesis rule (cubic spline, z'' sign changes) agrees to 0.2 mm where its
        # spline does not miss the geometry (ringing at curvature jumps, flat faces).
        thesis = sec.breakpoints
        assert sec.n_segments == 3
        for j in (1, 2):
            assert abs(seg.breakpoints_y[j] - thesis[j]) <= 0.2e-3 or distance[j] <= 0.2e-3


# -- measured-like data -------------------------------------------------------------------

def corrupt(y, z, truth, rng, noise, spikes=False, gap=False):
    """Gaussian z noise, 1 % of points moved by ±0.2 mm, or 3 mm of points removed
    at least 4.5 mm (centre) from every breakpoint."""
    z = z + noise * rng.standard_normal(z.size)
    if spikes:
        k = max(1, round(0.01 * z.size))
        idx = rng.choice(z.size, k, replace=False)
        z[idx] += 0.2e-3 * rng.choice([-1.0, 1.0], k)
    if gap:
        s = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(y), np.diff(z)))])
        sb = np.interp(truth[1:-1, 0], y, s)
        centres = np.linspace(3e-3, s[-1] - 3e-3, 2000)
        centre = rng.choice(centres[np.all(np.abs(centres[:, None] - sb) > 4.5e-3, axis=1)])
        keep = np.abs(s - centre) > 1.5e-3
        y, z = y[keep], z[keep]
    return y, z


@pytest.mark.parametrize("noise, spikes, gap, p95, worst", [
    (10e-6, False, False, 0.5e-3, 1.0e-3),
    (20e-6, False, False, 0.75e-3, 1.5e-3),
    (10e-6, True, False, 0.5e-3, 1.0e-3),
    (10e-6, False, True, 0.5e-3, 1.0e-3),
])
def test_noisy_demo_sections_give_the_pattern_near_the_truth(noise, spikes, gap, p95, worst):
    # A few draws here; benchmarks/bench_pattern.py runs hundreds.
    rng = np.random.default_rng(2024)
    distances = []
    for _ in range(3):
        for sec, truth in demo_truth():
            y, z = corrupt(sec.y, np.asarray(sec.z), truth, rng, noise, spikes, gap)
            seg = segment_by_pattern(y, z, VALLEY, where=dict(section=sec.label, S=sec.S))  # no error
            assert list(seg.segment_signs) == list(VALLEY) and seg.weak.size == 0
            assert np.all(seg.evidence > 0.6)
            distances.append(np.hypot(*(found_points(seg) - truth)[1:-1].T))
    distances = np.concatenate(distances)
    assert np.percentile(distances, 95) <= p95
    assert distances.max() <= worst


@pytest.mark.parametrize("name", ["60E1", "54E1"])
@pytest.mark.parametrize("inclination", [0.0, 1 / 40, 1 / 20])
def test_a_plain_rail_head_has_no_valley(name, inclination):
    rng = np.random.default_rng(7)
    y0, z0 = ss.rail_head(name, inclination)
    for noise, spikes, reverse in [(0.0, False, False), (10e-6, True, True), (20e-6, False, False),
                                   (20e-6, True, True)]:
        y, z = corrupt(y0, z0, None, rng, noise, spikes)
        if reverse:
            y, z = y[::-1], z[::-1]
        with pytest.raises(SegmentationError) as info:
            segment_by_pattern(y, z, VALLEY, where=dict(section=name, S=2.0))
        text = str(info.value)
        assert text.startswith(f"section {name}, S = 2 m:")
        assert "segment 1 (z'' > 0, a valley" in text and f"min_turn = {DEFAULT_MIN_TURN:g} rad" in text
        assert "force=True" in text and "pattern=(-1,)" in text
        forced = segment_by_pattern(y, z, VALLEY, force=True)
        assert 1 in forced.weak and forced.evidence[1] < 0.2
        assert list(forced.segment_signs) == list(VALLEY)


def test_spikes_are_dropped_and_reported():
    sec, truth = demo_truth()[4]
    y, z = sec.y, np.asarray(sec.z).copy()
    assert isolated_spikes(y, z)[0].size == 0                   # exact data: nothing stands out
    rng = np.random.default_rng(3)
    z += 10e-6 * rng.standard_normal(z.size)
    slope = np.abs(np.diff(z) / np.diff(y))
    flat = np.flatnonzero((slope[:-1] < 0.5) & (slope[1:] < 0.5))[::9][:4] + 1   # spikes show best there
    z[flat] += 0.2e-3 * np.array([1, -1, 1, -1])
    seg = segment_by_pattern(y, z, VALLEY)
    np.testing.assert_array_equal(seg.spikes, flat)
    np.testing.assert_array_equal(seg.spikes, isolated_spikes(y, z)[0])
    assert np.all(np.isnan(seg.s[flat])) and np.isfinite(np.delete(seg.s, flat)).all()
    assert seg.theta.size == y.size - flat.size - 1
    assert np.all(np.hypot(*(found_points(seg) - truth)[1:-1].T) < 0.3e-3)


@pytest.mark.parametrize("apart", [1, 2])
@pytest.mark.parametrize("signs", [(1, 1), (1, -1)])
def test_two_spikes_close_together_are_dropped(apart, signs):
    # Side by side or one node apart they lack a single spike's signature, and
    # left in place a raised pair is a valley 0.5 mm wide.
    rng = np.random.default_rng(11)
    y, z = ss.rail_head("60E1", 1 / 40)
    z = z + 10e-6 * rng.standard_normal(z.size)
    k = 60
    z[k] += 0.2e-3 * signs[0]
    z[k + apart] += 0.2e-3 * signs[1]
    spikes, _ = isolated_spikes(y, z)
    np.testing.assert_array_equal(spikes, [k, k + apart])
    with pytest.raises(SegmentationError, match="do not support"):
        segment_by_pattern(y, z, VALLEY)


def test_ends_and_corners_are_never_spikes():
    y = np.linspace(0.0, 20e-3, 41)
    z = np.where(y < 10e-3, 0.0, 0.3 * (y - 10e-3))              # a kink, not a spike
    z[0] += 0.2e-3
    z[-1] -= 0.2e-3
    assert isolated_spikes(y, z)[0].size == 0


# -- the result and its errors ------------------------------------------------------------

def test_result_is_immutable_and_shaped_as_documented():
    sec, _ = demo_truth()[0]
    seg = segment_by_pattern(sec.y, np.asarray(sec.z), VALLEY)
    n, m = sec.y.size, 3
    assert seg.breakpoints_s.shape == seg.breakpoints_y.shape == seg.breakpoints_z.shape == (m + 1,)
    assert seg.evidence.shape == seg.segment_signs.shape == (m,) and seg.chord_breaks.shape == (m + 1,)
    assert seg.s.shape == (n,) and seg.theta.shape == seg.theta_fit.shape == seg.chord_length.shape == (n - 1,)
    assert np.all(np.diff(seg.breakpoints_s) > 0) and seg.breakpoints_s[-1] == pytest.approx(seg.s[-1])
    np.testing.assert_allclose(seg.breakpoints_y, np.interp(seg.breakpoints_s, seg.s, sec.y))
    assert seg.residual == pytest.approx(math.sqrt(seg.cost / np.sum(seg.chord_length)))
    with pytest.raises(dataclasses.FrozenInstanceError):
        seg.evidence = None
    for name in ("breakpoints_s", "breakpoints_y", "breakpoints_z", "segment_signs", "evidence", "spikes",
                 "s", "theta", "chord_length", "theta_fit", "chord_breaks"):
        assert not getattr(seg, name).flags.writeable, name


def test_unsupported_segment_error_names_where_and_what_to_do():
    y, z = ss.rail_head("60E1")
    where = dict(file="heads.csv", line=12, section=3, S=4.5)
    with pytest.raises(SegmentationError) as info:
        segment_by_pattern(y, z, VALLEY, where=where)
    err = info.value
    assert (err.file, err.line, err.section, err.S) == ("heads.csv", 12, 3, 4.5)
    assert str(err).startswith("heads.csv:12, section 3, S = 4.5 m: the data do not support the pattern "
                               "(-1, +1, -1)")
    assert "turns the tangent by only" in err.what and "force=True" in err.fix
    assert isinstance(err, ValueError)


@pytest.mark.parametrize("pattern, words", [
    ((-1, -1, 1), "does not alternate: segments 0 and 1 both have sign -1"),
    ((-1, 0, 1), "values other than +1 and -1"),
    ((1, 0.5), "values other than +1 and -1"),
    ((), "the pattern is empty"),
    (None, "not a sequence of signs"),
    ("abc", "not a sequence of signs"),
])
def test_bad_patterns_are_refused(pattern, words):
    y, z = ss.rail_head("60E1")
    with pytest.raises(SegmentationError, match="section 2") as info:
        segment_by_pattern(y, z, pattern, where=dict(section=2))
    assert words in str(info.value)


@pytest.mark.parametrize("y, z, error, words", [
    (np.arange(9.0), np.zeros(8), ProfileError, "equal length"),
    (np.zeros((3, 3)), np.zeros((3, 3)), ProfileError, "one-dimensional"),
    (np.arange(9.0), np.r_[0, 0, 0, np.nan, 0, 0, 0, 0, 0], ProfileError, "point 3 is not finite"),
    (np.r_[0, 1, 2, np.inf, 4, 5, 6, 7, 8], np.zeros(9), ProfileError, "NaN or infinity"),
    (np.r_[0, 1, 2, 2, 4, 5, 6, 7, 8], np.r_[0, 1, 2, 2, 4, 5, 6, 7, 8], ProfileError, "points 2 and 3 coincide"),
    (np.arange(6.0), np.arange(6.0) ** 2, SegmentationError, "6 points are too few for a pattern of 3"),
    (np.r_[0, 1, 2, 3, 2, 1, 0.0], np.r_[0, 1, 1.5, 1.7, 1.5, 1, 0], SegmentationError, "same y"),
])
def test_bad_points_are_refused(y, z, error, words):
    with pytest.raises(error, match="section 7, S = 1.5 m") as info:
        segment_by_pattern(1e-3 * np.asarray(y), 1e-3 * np.asarray(z), VALLEY, where=dict(section=7, S=1.5))
    assert words in str(info.value)


def test_bad_options_are_refused():
    y, z = ss.rail_head("60E1")
    for bad in (-0.1, math.nan, math.inf, "0.3"):
        with pytest.raises(SegmentationError, match="min_turn"):
            segment_by_pattern(y, z, (-1,), min_turn=bad)
    for bad in (0, -1, "6"):
        with pytest.raises(SegmentationError, match="spike_mad"):
            segment_by_pattern(y, z, (-1,), spike_mad=bad)
    with pytest.raises(TypeError, match="where="):
        segment_by_pattern(y, z, (-1,), where=dict(sektion=1))
    # A threshold of 0 accepts any segment.
    assert segment_by_pattern(y, z, VALLEY, min_turn=0).weak.size == 0


def test_a_core_module_numpy_scipy_and_errors_only():
    source = pathlib.Path(ss.__file__).resolve().parent / "pattern.py"
    imported = set()
    for node in ast.walk(ast.parse(source.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            imported |= {a.name.split(".")[0] for a in node.names}
        elif isinstance(node, ast.ImportFrom):
            imported.add("." * node.level + (node.module or ""))
    assert imported <= {"__future__", "dataclasses", "math", "numbers", "numpy", "scipy", ".errors"}, imported
    code = "import sys, switchsurf.pattern; print(sorted(m for m in ('matplotlib', 'ipywidgets') if m in sys.modules))"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "[]"
