"""Track curve against closed forms: circular arc and helix with a cant ramp (thesis ch. 3.2)."""

import warnings

import numpy as np
import pytest

import switchsurf as ss
from geometry_cases import circle_with_cant


def between_nodes(curve, n=7):
    S = curve.S
    f = np.linspace(0, 1, n + 2)[1:-1]
    return (S[:-1, None] + np.diff(S)[:, None] * f).ravel()


@pytest.mark.parametrize("grade", [0.0, 0.02])
def test_circle_and_helix_with_cant_reproduced_between_nodes(grade):
    curve, position, frame = circle_with_cant(grade=grade)
    s = between_nodes(curve)
    assert np.abs(curve.position(s) - position(s)).max() < 1e-6
    # frame error as a rotation angle: |log(A_true^T A)| ~ off-diagonal size
    D = np.swapaxes(frame(s), -1, -2) @ curve.frame(s)
    assert np.abs(D - np.eye(3)).max() < 1e-6


def test_position_error_falls_sixteenfold_when_spacing_halves():
    """Observed on a circle of radius 20 m: max errors 5.6e-5, 3.5e-6, 2.2e-7 m at
    h = 2, 1, 0.5 m, ratios 15.93 and 15.98 — order 3.99, the fourth order of
    not-a-knot cubic interpolation."""
    errs = []
    for h in (2.0, 1.0, 0.5):
        curve, position, _ = circle_with_cant(R=20.0, spacing=h, length=16.0, check=False)
        s = between_nodes(curve, 11)
        errs.append(np.abs(curve.position(s) - position(s)).max())
    ratios = np.array(errs[:-1]) / np.array(errs[1:])
    # not-a-knot cubic interpolation is fourth order: halving h divides the error by ~16
    assert np.all((ratios > 12) & (ratios < 20)), ratios


def test_frames_orthonormal():
    curve, _, _ = circle_with_cant(grade=0.03)
    A = curve.frame(np.linspace(*curve.S_range, 301))
    np.testing.assert_allclose(A @ np.swapaxes(A, -1, -2), np.broadcast_to(np.eye(3), A.shape), atol=1e-12)


@pytest.mark.parametrize("nu", [1, 2])
def test_derivatives_against_central_differences(nu):
    curve, _, _ = circle_with_cant(grade=0.01, cant_rate=0.05)
    s = np.linspace(1, 19, 37)
    h = 1e-5
    for f in (curve.position, curve.frame):
        fd = (f(s + h, nu - 1) - f(s - h, nu - 1)) / (2 * h)
        np.testing.assert_allclose(f(s, nu), fd, atol=1e-8)


def test_to_global_is_R_plus_A_times_local():
    curve, position, frame = circle_with_cant()
    S, y, z = np.array([3.3, 7.1]), np.array([0.1, -0.2]), np.array([0.01, 0.0])
    expected = position(S) + np.einsum("...ij,...j->...i", frame(S), np.stack([0 * y, y, z], -1))
    np.testing.assert_allclose(curve.to_global(S, y, z), expected, atol=1e-6)
    # broadcasting: one S, many y
    assert curve.to_global(5.0, np.zeros((4, 3)), 0.0).shape == (4, 3, 3)


def test_diagnostics_of_consistent_data():
    curve, _, _ = circle_with_cant(grade=0.02)
    d = curve.diagnostics()
    assert d.ok
    assert d.max_tangent_angle < 1e-6 and d.max_stretch < 1e-6 and d.max_curvature < 1e-9


def test_diagnostics_detect_each_inconsistency_and_warn():
    curve, _, _ = circle_with_cant()
    S = curve.S
    # heading rotated by 0.01 rad: dR/dS no longer along the frame's x axis
    with pytest.warns(ss.ConsistencyWarning, match="x axis"):
        bad = ss.TrackCurve(S, curve.X, curve.Y, curve.Z, curve.phi, curve.theta, curve.psi + 0.01, CH=curve.CH)
    assert bad.diagnostics().max_tangent_angle == pytest.approx(0.01, rel=1e-3)
    # positions stretched by 1 %: S is not arc length
    with pytest.warns(ss.ConsistencyWarning, match="arc length"):
        ss.TrackCurve(S, 1.01 * curve.X, 1.01 * curve.Y, curve.Z, curve.phi, curve.theta, curve.psi, CH=curve.CH)
    # wrong curvature data
    with pytest.warns(ss.ConsistencyWarning, match="C_H"):
        ss.TrackCurve(S, curve.X, curve.Y, curve.Z, curve.phi, curve.theta, curve.psi, CH=2 * curve.CH)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        ss.TrackCurve(S, curve.X, curve.Y, curve.Z, curve.phi, curve.theta, curve.psi + 0.01, check=False)


def test_heading_crossing_pi_is_unwrapped():
    S = np.arange(0.0, 11.0)
    psi = np.pi - 0.5 + S / 10
    wrapped = np.angle(np.exp(1j * psi))
    X = np.cumsum(np.r_[0, np.diff(S)]) * 0  # positions are irrelevant here
    c = ss.TrackCurve(S, X, X, X, 0 * S, 0 * S, wrapped, check=False)
    np.testing.assert_allclose(np.diff(c.angles(np.linspace(0, 10, 50))[:, 2]), 10 / 49 / 10, atol=1e-12)


def test_bad_arguments():
    S = np.arange(6.0)
    z = np.zeros(6)
    with pytest.raises(ss.TrackError, match="strictly increasing"):
        ss.TrackCurve(S[::-1], z, z, z, z, z, z, check=False)
    with pytest.raises(ss.TrackError, match="at least 4 nodes"):
        ss.TrackCurve(S[:3], z[:3], z[:3], z[:3], z[:3], z[:3], z[:3])
    with pytest.raises(ss.TrackError, match="NaN"):
        ss.TrackCurve(S, z + np.nan, z, z, z, z, z)
    with pytest.raises(ss.TrackError, match="one value per node"):
        ss.TrackCurve(S, z[:5], z, z, z, z, z)
    with pytest.raises(ss.TrackError, match="unknown track spline kind"):
        ss.TrackCurve(S, S, z, z, z, z, z, spline="quintic")
    c = ss.TrackCurve(S, S, z, z, z, z, z)
    with pytest.raises(ss.DomainError, match="outside") as info:
        c.position([1.0, 7.5])
    assert info.value.S == 7.5
    assert isinstance(info.value, ValueError)


def test_every_spline_kind_builds_a_track():
    curve, position, _ = circle_with_cant()
    for kind in ss.SPLINE_KINDS:
        c = ss.TrackCurve(curve.S, curve.X, curve.Y, curve.Z, curve.phi, curve.theta, curve.psi,
                          spline=kind, check=False)
        err = np.abs(c.position(curve.S) - position(curve.S)).max()
        assert err < (1e-3 if kind == "smoothing" else 1e-12), kind
