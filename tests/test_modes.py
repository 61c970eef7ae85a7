"""One library, two modes: the thesis demo switch in thesis mode and in parts mode.

``SliceSet.from_sections`` puts features at the sections' z'' breakpoints;
both surfaces are built on ``track.right``. Truth: the section nodes (both
modes must reproduce them) and the documented part/segment numbering. The
figures asserted are the ones measured (see ``switchsurf.parts``, "Thesis
data in parts mode"), with a margin.
"""

import numpy as np
import pytest

from switchsurf import SwitchSurface, demo
from switchsurf.errors import ProfileError, SegmentationError
from switchsurf.surfaces.parts import PartsSurface
from switchsurf.profile import ProfileSection
from switchsurf.surfaces.parts import SliceSet


@pytest.fixture(scope="module")
def demo_modes():
    track, sections = demo.load()
    sl = SliceSet.from_sections(sections)
    return track, sections, sl, PartsSurface(sl, track.right)


def _grid(thesis, dS, dy):
    """(S, y) over the sections, y across the thesis surface's lateral extent at each S."""
    S = np.arange(thesis.S_sections[0], thesis.S_sections[-1] + 1e-9, dS)
    b = thesis.segment_boundaries(S)
    lo, hi = b.min(axis=1)[:, None], b.max(axis=1)[:, None]
    f = np.linspace(0.0, 1.0, int(np.ceil(np.max(hi - lo) / dy)) + 1)
    Y = np.clip(lo + (hi - lo) * f, lo, hi)
    return np.broadcast_to(S[:, None], Y.shape), Y


def test_slices_of_the_demo_keep_side_nodes_and_breakpoints(demo_modes):
    _, sections, sl, _ = demo_modes
    assert sl.n_slices == 9 and sl.n_parts == 3 and sl.side == "right"
    np.testing.assert_array_equal(sl.S, [s.S for s in sections])
    for k, sec in enumerate(sections):
        pts = sl.profiles[k]
        assert np.all(np.diff(pts[:, 0]) < 0)                    # track-centre side (+y) first
        np.testing.assert_allclose(sec(pts[:, 0]), pts[:, 1], rtol=0, atol=1e-15)   # on z_k(y)
        nodes = np.isin(sec.y, pts[:, 0])
        assert nodes.sum() >= sec.y.size - 2                     # at most the two interior breakpoints replace nodes
        s = sl.arc_length(k)
        for p in range(3):
            y_part = np.interp(sl.features[k, [p, p + 1]], s, pts[:, 0])
            np.testing.assert_allclose(y_part, sec.segment_ends(p), rtol=0, atol=1e-15)


def test_parts_are_the_segments_on_the_same_curve(demo_modes):
    track, sections, _, surf = demo_modes
    thesis = SwitchSurface(track.right, sections)
    assert surf.longitudinal == "not-a-knot" and surf.n_segments == thesis.n_segments == 3
    for k, sec in enumerate(sections):
        for p in range(3):
            ends = surf.local_point(p, np.array([0.0, 1.0]), sec.S)
            np.testing.assert_allclose(ends[:, 0], sec.segment_ends(p), rtol=0, atol=1e-12)
    # same global placement: a point of the section maps to the same place in both modes
    S = sections[4].S
    seg, t = thesis.locate(S, 0.01)
    z = surf.height(S, 0.01)
    np.testing.assert_allclose(thesis.point(seg, t, S), track.right.to_global(S, 0.01, z), atol=2e-6)


def test_both_modes_reproduce_the_sections(demo_modes):
    track, sections, _, surf = demo_modes
    thesis = SwitchSurface(track.right, sections)
    worst_thesis = worst_parts = worst_between = 0.0
    for sec in sections:
        z = np.asarray(sec.z)
        worst_thesis = max(worst_thesis, np.max(np.abs(thesis.height(sec.S, sec.y) - z)))
        worst_parts = max(worst_parts, np.max(np.abs(surf.height(sec.S, sec.y) - z)))
        yy = np.linspace(sec.y[0], sec.y[-1], 4001)
        worst_between = max(worst_between, np.max(np.abs(surf.height(sec.S, yy) - sec(yy))))
    assert worst_thesis < 1e-11          # measured 1e-12: exact
    assert worst_parts < 6e-6            # measured 4.05 µm (resampling at 0.5 mm)
    assert worst_between < 40e-6         # measured 28 µm, at the nearly vertical gauge-face end


def test_how_far_the_modes_differ_between_the_sections(demo_modes):
    """y-linear t (thesis) against arc-length parts: up to 0.16 mm; arc-length t: micrometres."""
    track, sections, _, surf = demo_modes
    thesis = SwitchSurface(track.right, sections)
    SS, Y = _grid(thesis, 0.25, 0.25e-3)
    d = np.abs(thesis.height(SS, Y) - surf.height(SS, Y))
    assert np.all(np.isfinite(d))
    i = int(np.argmax(d))
    assert 0.12e-3 < d.max() < 0.20e-3                     # measured 0.159 mm
    assert 21.5 < SS.flat[i] < 26.0 and -0.030 < Y.flat[i] < -0.020   # S 24.75 m, y -24.7 mm
    assert np.sqrt(np.mean(d ** 2)) < 20e-6                 # measured 13.5 µm

    arc = SwitchSurface(track.right, sections, parameterisation="arc-length")
    SS, Y = _grid(arc, 1.0, 1e-3)
    d = np.abs(arc.height(SS, Y) - surf.height(SS, Y))
    assert d.max() < 10e-6                                   # measured 2.5 µm
    # and the correspondence itself: equal (segment, t, S) are the same place to ~26 µm
    S = np.linspace(4.0, 26.0, 45)[:, None]
    t = np.linspace(0.0, 1.0, 51)[None, :]
    gap = max(np.max(np.linalg.norm(arc.local_point(j, t, S) - surf.local_point(j, t, S), axis=-1))
              for j in range(3))
    assert gap < 40e-6                                       # measured 25.7 µm (segment II)
    gap_ylin = max(np.max(np.linalg.norm(thesis.local_point(j, t, S) - surf.local_point(j, t, S), axis=-1))
                   for j in range(3))
    assert gap_ylin > 1e-3                                   # t means a different place (≈ 6 mm apart)


def test_left_and_unnamed_sections_keep_increasing_y():
    y = np.linspace(-0.03, 0.03, 61)
    z = -y ** 2 / (2 * 0.3) + 2e-4 * np.cos(200 * y)
    for curve in ("left", None):
        secs = [ProfileSection(S, y, z, curve=curve, breakpoints=[-0.01, 0.012]) for S in (0.0, 1.0, 2.0, 3.0)]
        sl = SliceSet.from_sections(secs)
        assert sl.side == "left" and np.all(np.diff(sl.profiles[0][:, 0]) > 0)
        surf = PartsSurface(sl)
        for p in range(3):
            np.testing.assert_allclose(surf.local_point(p, np.array([0.0, 1.0]), 1.0)[:, 0],
                                       secs[1].segment_ends(p), atol=1e-12)
        assert np.all(surf.normal(1, 0.5, 1.5)[..., 2] > 0.9)


def test_from_sections_bad_input():
    y = np.linspace(-0.03, 0.03, 31)
    z = -y ** 2
    a = ProfileSection(0.0, y, z, curve="right", breakpoints=[0.0])
    b = ProfileSection(1.0, y, z, curve="left", breakpoints=[0.0])
    c = ProfileSection(1.0, y, z, curve="right", breakpoints=[-0.01, 0.01])
    with pytest.raises(ProfileError, match="different track curves"):
        SliceSet.from_sections([a, b])
    with pytest.raises(SegmentationError):
        SliceSet.from_sections([a, c])
    with pytest.raises(ProfileError, match="no sections"):
        SliceSet.from_sections([])
