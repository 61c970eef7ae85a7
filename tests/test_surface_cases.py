"""Shared builders for the surface tests (no tests here): exact track curves and simple sections."""

from __future__ import annotations

import numpy as np

from switchsurf.profile import ProfileSection
from switchsurf.track import TrackCurve


def arc_curve(radius=150.0, cant=0.06, length=30.0, spacing=1.0, grade=0.0, name="right"):
    """TrackCurve with nodes on an exact circular arc (level unless grade), constant cant.

    Returns the curve and a function exact(S) -> (R(S), A(S)) of the closed form.
    """
    S = np.linspace(0.0, length, int(round(length / spacing)) + 1)
    psi = S * np.cos(grade) / radius          # a helix when grade != 0; S is 3-D arc length
    theta = np.full_like(S, grade)
    X = radius * np.sin(psi)
    Y = radius * (1.0 - np.cos(psi))
    Z = -S * np.sin(grade)
    curve = TrackCurve(S, X, Y, Z, np.full_like(S, cant), theta, psi, CH=np.full_like(S, 1.0 / radius),
                       name=name)

    def exact(s):
        from switchsurf.rotation import rotation_matrix

        s = np.asarray(s, dtype=float)
        p = s * np.cos(grade) / radius
        R = np.stack([radius * np.sin(p), radius * (1 - np.cos(p)), -s * np.sin(grade)], axis=-1)
        return R, rotation_matrix(np.full_like(s, cant), np.full_like(s, grade), p)

    return curve, exact


def straight_curve(length=30.0, spacing=1.0, name="right"):
    S = np.linspace(0.0, length, int(round(length / spacing)) + 1)
    zero = np.zeros_like(S)
    return TrackCurve(S, S.copy(), zero, zero, zero, zero, zero, CH=zero, name=name)


def crown(y, amp=0.002, width=0.03, tilt=0.0):
    """A three-segment crown-valley-crown shape on y ∈ [-width, width] (m)."""
    return -amp * np.cos(0.9 * np.pi * y / width) + tilt * y


BREAKS = np.array([-0.03, -0.03 * 0.5 / 0.9, 0.03 * 0.5 / 0.9, 0.03])


def varying_sections(S_positions, spline="cubic", curve="right", n_nodes=61, seed=0, jitter=0.0):
    """Sections whose shape, breakpoints and node count vary with S (random but smooth)."""
    rng = np.random.default_rng(seed)
    out = []
    for k, S in enumerate(S_positions):
        width = 0.03 + 0.002 * np.sin(k)
        y = np.linspace(-width, width, n_nodes + (k % 3))
        if jitter:
            y = y + jitter * (width / n_nodes) * rng.uniform(-1, 1, y.size) * (np.arange(y.size) % (y.size - 1) > 0)
        z = crown(y, amp=0.002 * (1 + 0.3 * np.sin(1.3 * k)), width=width, tilt=0.02 * np.cos(k))
        inner = np.array([-width * 0.5 / 0.9 + 0.002 * np.sin(2 * k), width * 0.5 / 0.9 - 0.001 * np.cos(k)])
        out.append(ProfileSection(S, y, z, spline=spline, curve=curve, breakpoints=inner,
                                  **({"lam": 1e-9} if spline == "smoothing" else {})))
    return out


def demo():
    """(track, sections) of the bundled demo switch."""
    from switchsurf import demo as demo_module

    return demo_module.load()
