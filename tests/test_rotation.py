"""Rotations against scipy's Rotation and finite differences (thesis ch. 2.2)."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

import switchsurf as ss

angle = st.floats(-np.pi, np.pi, allow_nan=False)


def scipy_matrix(phi, theta, psi):
    phi, theta, psi = np.broadcast_arrays(phi, theta, psi)
    e = np.stack([psi, theta, phi], axis=-1).reshape(-1, 3)
    return Rotation.from_euler("ZYX", e).as_matrix().reshape(phi.shape + (3, 3))


@pytest.mark.parametrize("shapes", [((), (), ()), ((5,), (5,), (5,)), ((4, 1), (1, 3), ()), ((2, 1, 6), (6,), (3, 1))])
def test_matches_scipy_for_broadcast_shapes(shapes):
    rng = np.random.default_rng(len(shapes[0]))
    phi, theta, psi = (rng.uniform(-np.pi, np.pi, s) for s in shapes)
    A = ss.rotation_matrix(phi, theta, psi)
    assert A.shape == np.broadcast_shapes(*shapes) + (3, 3)
    np.testing.assert_allclose(A, scipy_matrix(phi, theta, psi), rtol=0, atol=1e-14)


def test_product_of_elementary_rotations_and_printed_ry_typo():
    phi, theta, psi = 0.3, -0.2, 1.1
    np.testing.assert_allclose(ss.rotation_matrix(phi, theta, psi),
                               ss.Rz(psi) @ ss.Ry(theta) @ ss.Rx(phi), atol=1e-15)
    # The corrected third row of Ry (the thesis prints it garbled).
    np.testing.assert_allclose(ss.Ry(theta)[2], [-np.sin(theta), 0, np.cos(theta)], atol=1e-16)
    # Each elementary matrix is a right-handed rotation: e_y -> e_z for Rx(pi/2).
    np.testing.assert_allclose(ss.Rx(np.pi / 2) @ [0, 1, 0], [0, 0, 1], atol=1e-15)
    np.testing.assert_allclose(ss.Ry(np.pi / 2) @ [0, 0, 1], [1, 0, 0], atol=1e-15)
    np.testing.assert_allclose(ss.Rz(np.pi / 2) @ [1, 0, 0], [0, 1, 0], atol=1e-15)


@settings(max_examples=60, deadline=None)
@given(angle, st.floats(-1.5, 1.5), angle)
def test_orthonormal_and_proper(phi, theta, psi):
    A = ss.rotation_matrix(phi, theta, psi)
    np.testing.assert_allclose(A @ A.T, np.eye(3), atol=1e-14)
    assert np.linalg.det(A) == pytest.approx(1.0, abs=1e-14)


@settings(max_examples=60, deadline=None)
@given(angle, st.floats(-1.5, 1.5), angle)
def test_inverse_round_trip(phi, theta, psi):
    got = ss.angles_from_matrix(ss.rotation_matrix(phi, theta, psi))
    np.testing.assert_allclose(ss.rotation_matrix(*got), ss.rotation_matrix(phi, theta, psi), atol=1e-13)
    np.testing.assert_allclose(got[1], theta, atol=1e-12)


@pytest.mark.parametrize("theta", [np.pi / 2, -np.pi / 2])
def test_inverse_at_gimbal_lock_sets_phi_zero_and_reproduces_matrix(theta):
    A = ss.rotation_matrix(0.4, theta, -0.7)
    phi, th, psi = ss.angles_from_matrix(A)
    assert phi == 0.0
    assert th == pytest.approx(theta, abs=1e-12)
    np.testing.assert_allclose(ss.rotation_matrix(phi, th, psi), A, atol=1e-14)
    # only psi - phi (theta = +pi/2) or psi + phi (theta = -pi/2) is defined
    expected = -0.7 - 0.4 if theta > 0 else -0.7 + 0.4
    assert psi == pytest.approx(expected, abs=1e-12)


def test_partials_against_central_differences():
    rng = np.random.default_rng(7)
    a = rng.uniform(-2, 2, (3, 10))
    parts = ss.rotation_matrix_partials(*a)
    h = 1e-6
    for i in range(3):
        up, dn = a.copy(), a.copy()
        up[i] += h
        dn[i] -= h
        fd = (ss.rotation_matrix(*up) - ss.rotation_matrix(*dn)) / (2 * h)
        np.testing.assert_allclose(parts[i], fd, atol=1e-9)


@pytest.mark.parametrize("R", [ss.Rx, ss.Ry, ss.Rz])
def test_elementary_second_derivative(R):
    a, h = 0.37, 1e-4
    fd = (R(a + h) - 2 * R(a) + R(a - h)) / h**2
    np.testing.assert_allclose(R(a, 2), fd, atol=1e-7)
