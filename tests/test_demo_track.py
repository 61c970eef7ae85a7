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
    # rails at +-717.5 mm from the centre line, measured along the centre frame's y axis
    for name, sign in (("left", 1), ("right", -1)):
        cv = track[name]
        P = np.column_stack([cv.X, cv.Y, cv.Z])
        C = np.column_stack([track.center.X, track.center.Y, track.center.Z])
        ey = track.center.frame(track.center.S)[:, :, 1]
        np.testing.assert_allclose(P - C, sign * 0.7175 * ey, atol=1e-12)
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
