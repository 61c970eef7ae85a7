"""The bundled demo track: reproducible, self-consistent, what its docstring says."""

import importlib.util
import pathlib
import warnings

import numpy as np
import pytest

from switchsurf.course.demo import load_track, track_path, track_summary

ROOT = pathlib.Path(__file__).resolve().parents[1]


def _generator():
    spec = importlib.util.spec_from_file_location("make_demo_track", ROOT / "scripts" / "make_demo_track.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_generator_reproduces_the_file_byte_for_byte(tmp_path):
    out = tmp_path / "demo_track.csv"
    _generator().main(out)
    assert out.read_bytes() == track_path().read_bytes()


def _half_spacing_by_gauge(gauge=1.435, depth=0.014):
    """The gauge rule (EN 13848-1) on the incoming rail, in closed form from the 60E1 arcs.

    The incoming rail is a 60E1 head, its crown at y = −5 mm, inclined 1:40
    towards the track centre (+y for a right rail): the upright head turned
    by −atan(1/40). Its top is the top of the turned R300 crown circle, its
    gauge face 14 mm below that on the gauge-side R13 arc. Arc centres as
    published for 60E1 (EN 13674-1): R300 at (0, −300) mm, R13 at
    (23.0160, −14.9491) mm, crown at the origin. The left rail is the mirror
    image, so the rail curves lie gauge/2 + y_face from the centre line.
    """
    a = -np.arctan(1 / 40)
    turn = np.array([[np.cos(a), -np.sin(a)], [np.sin(a), np.cos(a)]])
    crown = np.array([-0.005, 0.0])
    c300 = crown + turn @ np.array([0.0, -0.300])
    c13 = crown + turn @ np.array([0.0230160, -0.0149491])
    level = c300[1] + 0.300 - depth
    y_face = c13[0] + np.sqrt(0.013**2 - (level - c13[1]) ** 2)
    return gauge / 2 + y_face


def test_incoming_rail_is_the_turned_60e1_head():
    # the closed form above rests on this: the nodes near the crown lie on the turned R300 circle
    from switchsurf import demo

    inc, _ = demo.load_end_profiles()
    a = -np.arctan(1 / 40)
    c300 = np.array([-0.005, 0.0]) + 0.300 * np.array([np.sin(a), -np.cos(a)])
    near = np.abs(inc.y + 0.005) < 0.008
    assert near.sum() > 20
    r = np.hypot(inc.y[near] - c300[0], inc.z[near] - c300[1])
    np.testing.assert_allclose(r, 0.300, atol=2e-7)


def test_rails_are_placed_by_the_gauge_rule():
    # the rail curves 1.496 m apart, so that the gauge faces 14 mm down are 1435 mm apart;
    # the crown centres 1435 mm apart (as the demo had it) leave them 1.374 m apart
    track = load_track()
    C = np.column_stack([track.center.X, track.center.Y, track.center.Z])
    L = np.column_stack([track.left.X, track.left.Y, track.left.Z])
    R = np.column_stack([track.right.X, track.right.Y, track.right.Z])
    spacing = np.linalg.norm(L - R, axis=1)
    # the script finds the gauge face on the profile's cubic spline z(y), which 0.1 mm from the
    # profile's last node, on a face steeper than 12:1, lies 0.7 µm inside the R13 arc
    assert spacing == pytest.approx(2 * _half_spacing_by_gauge(), abs=2e-6)
    np.testing.assert_allclose(np.linalg.norm(L - C, axis=1), spacing / 2, atol=1e-12)
    # the profile origins 1435 mm apart would leave the gauge faces 1.374 m apart
    assert 1.435 - 2 * (_half_spacing_by_gauge(gauge=0.0)) == pytest.approx(1.374, abs=1e-3)


def test_demo_track_passes_its_own_diagnostics():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        track = load_track()
    for cv in track.curves().values():
        assert cv.diagnostics().ok


def test_demo_track_geometry():
    track = load_track()
    s = track_summary(track)
    assert 25 <= s["length_center"] <= 40
    # C_H is the plan-view curvature: 1/300 per 3-D metre is 1/(300 cos θ) per plan metre
    assert s["min_radius"] == pytest.approx(300.0 * np.cos(np.arctan(0.002)), rel=1e-9)
    assert s["max_cant_mm"] == pytest.approx(100.0, rel=1e-9)
    assert s["grade_permille"] == pytest.approx(2.0, rel=1e-5)
    spacing = np.diff(track.center.S)
    assert spacing.min() >= 0.5 - 1e-12 and spacing.max() <= 1.0
    # rails at +-h from the centre line, measured along the centre frame's y axis
    # (h itself: test_rails_are_placed_by_the_gauge_rule)
    h = np.hypot(track.left.Y[0] - track.center.Y[0], track.left.X[0] - track.center.X[0])
    for name, sign in (("left", 1), ("right", -1)):
        cv = track[name]
        P = np.column_stack([cv.X, cv.Y, cv.Z])
        C = np.column_stack([track.center.X, track.center.Y, track.center.Z])
        ey = track.center.frame(track.center.S)[:, :, 1]
        np.testing.assert_allclose(P - C, sign * h * ey, atol=1e-12)
    # straight approach, then turning right, cant raising the left rail
    c = track.center
    assert np.all(c.psi[c.S <= 6] == 0) and c.psi[-1] < 0
    assert np.all(c.phi >= 0) and track.left.Z[-1] > track.right.Z[-1]


def test_rail_frames_follow_their_own_curve():
    # independent check of each rail's Euler angles: dR/dS of a finely splined
    # position agrees with the frame's x axis far below the tolerance
    track = load_track()
    for cv in (track.left, track.right):
        s = np.linspace(cv.S[1], cv.S[-2], 200)
        h = 1e-4
        fd = (cv.position(s + h) - cv.position(s - h)) / (2 * h)
        ex = cv.frame(s)[:, :, 0]
        assert np.abs(fd - ex).max() < 3e-5


def test_demo_load_gives_track_and_right_rail_sections():
    from switchsurf import demo

    track, sections = demo.load()
    assert all(sec.curve == "right" for sec in sections)
    lo, hi = track.right.S_range
    assert all(lo < sec.S < hi for sec in sections)
    incoming, outgoing = demo.load_end_profiles()
    assert incoming.S < sections[0].S and outgoing.S > sections[-1].S
