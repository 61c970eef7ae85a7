"""Exact curves with closed forms, shared by the tests."""

import numpy as np

import switchsurf as ss


def circle_with_cant(R=150.0, spacing=1.0, length=20.0, cant_rate=0.004, grade=0.0, name=None, check=True):
    """Nodes on an exact circular arc (or helix when ``grade`` != 0) with a linear cant ramp.

    Returns the TrackCurve and the closed forms (position(S), frame(S)).
    The curve turns left with plan radius R; ``grade`` is the constant pitch
    angle θ, so ψ = S·cos θ / R with S the 3-D arc length, Z = −S·sin θ.
    """
    theta = grade
    ct = np.cos(theta)

    def psi(S):
        return ct * S / R

    def position(S):
        S = np.asarray(S, dtype=float)
        return np.stack([R * np.sin(psi(S)), R * (1 - np.cos(psi(S))), -np.sin(theta) * S], axis=-1)

    def frame(S):
        S = np.asarray(S, dtype=float)
        return ss.rotation_matrix(cant_rate * S, np.full_like(S, theta), psi(S))

    S = np.arange(0.0, length + spacing / 2, spacing)
    P = position(S)
    curve = ss.TrackCurve(S, P[:, 0], P[:, 1], P[:, 2], cant_rate * S, np.full_like(S, theta), psi(S),
                          CH=np.full_like(S, 1 / R), name=name, check=check)
    return curve, position, frame
