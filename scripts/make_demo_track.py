"""Generate switchsurf's demo turnout track, ``switchsurf/data/demo_track.csv``.

Run ``python scripts/make_demo_track.py`` (after ``scripts/make_demo_switch.py``,
whose incoming rail profile places the rails); rerunning reproduces the file
byte for byte (everything is computed from closed forms, fixed-order
quadrature and a root of the profile's cubic spline rounded to 0.1 µm).

The centre line (arc length S from 0 to 30 m, a node every 0.5 m):

- 0–6 m straight approach, heading ψ = 0;
- 6–18 m transition into a right-hand curve of radius 300 m. Curvature
  follows Bloss's cubic ramp κ(u) = κ₀(3u² − 2u³), u = (S − 6 m)/12 m,
  which starts and ends with zero rate of change so the splines through the
  nodes stay smooth;
- 18–30 m circular curve, κ₀ = −1/300 1/m (negative: turning right).

Cant rises along the transition to φ₀ = asin(100/1500) ≈ 0.0667 rad: 100 mm
of cant over 1500 mm, the distance cant is stated over on standard-gauge
track (about that between the running circles of a wheelset's wheels, 1.5 m
apart; the rail curves here are 1.496 m apart), a common value for a 300 m
curve at moderate speed (equilibrium cant for 80 km/h would be about
250 mm). For a right-hand curve the left (outer) rail is raised, which is a
positive rotation φ about the direction of travel.
The cant ramp is the quintic c(u) = 10u³ − 15u⁴ + 6u⁵, smooth to the second
derivative: the rails rise and fall by h·sin φ relative to the centre line,
so a ramp with a jump in φ″ would put a kink in the rails' grade that no
spline through nodes 0.5 m apart follows to the diagnostics' tolerance.
The grade is a constant 2 ‰ rising: θ = −atan(0.002) (θ > 0 tilts the x
axis downwards in A = Rz(ψ)Ry(θ)Rx(φ)).

Left and right rail curves are the centre line offset by ±h along the centre
frame's y axis, i.e. in the canted plane, h placing the rails by the gauge
rule (EN 13848-1; CONTACT's ``find_gauge_meas_pt``): the gauge, measured
14 mm below the top of each rail between the gauge faces, is the standard
1435 mm. The rail profiles' origins are not their gauge faces: on the demo's
incoming rail (``demo_incoming.csv``, the 60E1 stock rail inclined 1:40, its
crown at y = −5 mm of the right rail's frame) the top is at y = −12.48 mm and
the gauge face 14 mm below it at y = +30.5340 mm, so h = 0.7175 m + 30.5340 mm
= 0.748034 m (:func:`half_spacing`; the left rail is that rail's mirror
image, its gauge face at y = −30.5340 mm). Placed at ±0.7175 m instead, the
profile origins 1435 mm apart, the gauge faces would be only 1.374 m apart
and no wheelset would fit between them. Each rail curve has its own arc
length (computed by Gauss–Legendre quadrature), its own frame (x along the
offset curve's tangent, y the centre frame's y made orthogonal to it,
z = x × y) and its own Euler angles. The
nodes of all three curves sit at the same centre-line stations.
"""

from __future__ import annotations

import pathlib
import sys

import numpy as np

OUT = pathlib.Path(__file__).resolve().parents[1] / "switchsurf" / "data" / "demo_track.csv"

LENGTH, SPACING = 30.0, 0.5
S1, S2 = 6.0, 18.0               # transition start and end (m)
KAPPA0 = -1.0 / 300.0            # curvature of the circular curve (1/m)
PHI0 = float(np.arcsin(0.100 / 1.5))
THETA = -float(np.arctan(0.002))
GAUGE, DEPTH = 1.435, 0.014     # EN 13848-1: gauge measured 14 mm below the top of each rail
GAUSS = np.polynomial.legendre.leggauss(12)


def gauge_point(profile, depth=DEPTH):
    """(y, z) of a right rail's gauge point: its gauge face ``depth`` below its top (m).

    The top is the highest point of the profile's spline z(y) (a root of its
    derivative); the gauge side of a right rail is +y (towards the track
    centre), where the face falls monotonically below the crown, so the
    gauge point is the root of z(y) = top − depth there.
    """
    from scipy.optimize import brentq

    pp = profile.pp
    crit = pp.derivative().roots(extrapolate=False)
    crit = np.concatenate([crit, [profile.y[0], profile.y[-1]]])
    y_top = float(crit[np.argmax(profile(crit))])
    level = float(profile(y_top)) - depth
    y_gauge = brentq(lambda y: float(profile(y)) - level, y_top, float(profile.y[-1]), xtol=1e-14)
    return y_gauge, level


def half_spacing(gauge=GAUGE, depth=DEPTH):
    """Half the lateral distance between the rail curves (m), 0.1 µm rounded: the gauge rule.

    The right rail is the demo's incoming profile, the left its mirror image,
    so the gauge faces lie at ∓(h − y_g) from the centre line, y_g the right
    rail's gauge point (:func:`gauge_point`): h = gauge/2 + y_g.
    """
    from switchsurf.course.demo import load_end_profiles

    y_gauge, _ = gauge_point(load_end_profiles()[0], depth)
    return round(gauge / 2 + y_gauge, 7)


def ramp(S, nu=0):
    """Bloss ramp b(u) = 3u² − 2u³ on the transition and its S-derivatives (0, 1, 2)."""
    L = S2 - S1
    u = np.clip((np.asarray(S, dtype=float) - S1) / L, 0.0, 1.0)
    inside = (S > S1) & (S < S2)
    if nu == 0:
        return 3 * u**2 - 2 * u**3
    if nu == 1:
        return np.where(inside, (6 * u - 6 * u**2) / L, 0.0)
    return np.where(inside, (6 - 12 * u) / L**2, 0.0)


def cant_ramp(S, nu=0):
    """Quintic ramp c(u) = 10u³ − 15u⁴ + 6u⁵ on the transition and its S-derivatives."""
    L = S2 - S1
    u = np.clip((np.asarray(S, dtype=float) - S1) / L, 0.0, 1.0)
    if nu == 0:
        return 10 * u**3 - 15 * u**4 + 6 * u**5
    if nu == 1:
        return 30 * (u**2 - 2 * u**3 + u**4) / L
    return 60 * (u - 3 * u**2 + 2 * u**3) / L**2


def heading(S, nu=0):
    """ψ(S) = ∫κ, closed form, and its derivatives."""
    S = np.asarray(S, dtype=float)
    L = S2 - S1
    if nu >= 1:
        return KAPPA0 * ramp(S, nu - 1)
    u = np.clip((S - S1) / L, 0.0, 1.0)
    psi_ramp = KAPPA0 * L * (u**3 - u**4 / 2)
    return np.where(S > S2, KAPPA0 * L / 2 + KAPPA0 * (S - S2), psi_ramp)


def centre_angles(S, nu=0):
    """(φ, θ, ψ) of the centre frame and their S-derivatives, shape (..., 3)."""
    S = np.asarray(S, dtype=float)
    theta = np.full_like(S, THETA) if nu == 0 else np.zeros_like(S)
    return np.stack([PHI0 * cant_ramp(S, nu), theta, heading(S, nu)], axis=-1)


def _frames(S):
    from switchsurf.rotation import rotation_matrix, rotation_matrix_partials

    a, da = centre_angles(S), centre_angles(S, 1)
    A = rotation_matrix(a[..., 0], a[..., 1], a[..., 2])
    P = rotation_matrix_partials(a[..., 0], a[..., 1], a[..., 2])
    dA = sum(P[i] * da[..., i, None, None] for i in range(3))
    return A, dA


def _integrate(f, a, b, pieces=8):
    """∫_a^b f(s) ds by composite 12-point Gauss–Legendre (exact order, fixed cost)."""
    edges = np.linspace(a, b, pieces + 1)
    x, w = GAUSS
    total = 0.0
    for lo, hi in zip(edges[:-1], edges[1:]):
        s = 0.5 * (hi - lo) * x + 0.5 * (hi + lo)
        total = total + 0.5 * (hi - lo) * np.tensordot(w, f(s), axes=(0, 0))
    return total


def centre_tangent(S):
    A, _ = _frames(S)
    return A[..., :, 0]


def rail_derivative(S, offset):
    """dR_rail/dS_centre of the rail at lateral offset ``offset`` (m)."""
    A, dA = _frames(S)
    return A[..., :, 0] + offset * dA[..., :, 1]


def build():
    from switchsurf.rotation import angles_from_matrix

    S = np.round(np.arange(0.0, LENGTH + SPACING / 2, SPACING), 12)
    R = np.zeros((S.size, 3))
    for k in range(1, S.size):
        R[k] = R[k - 1] + _integrate(centre_tangent, S[k - 1], S[k])
    a = centre_angles(S)
    A, _ = _frames(S)
    theta_c = a[:, 1]
    curves = {"center": dict(S=S, CH=heading(S, 1) / np.cos(theta_c), X=R[:, 0], Y=R[:, 1], Z=R[:, 2],
                             phi=a[:, 0], theta=a[:, 1], psi=a[:, 2])}
    half = half_spacing()
    for name, offset in (("left", half), ("right", -half)):
        P = R + offset * A[:, :, 1]
        speed = lambda s, o=offset: np.linalg.norm(rail_derivative(s, o), axis=-1)  # noqa: E731
        sigma = np.zeros(S.size)
        for k in range(1, S.size):
            sigma[k] = sigma[k - 1] + _integrate(speed, S[k - 1], S[k])
        x = rail_derivative(S, offset)
        x /= np.linalg.norm(x, axis=-1, keepdims=True)
        y = A[:, :, 1] - np.einsum("ij,ij->i", A[:, :, 1], x)[:, None] * x
        y /= np.linalg.norm(y, axis=-1, keepdims=True)
        F = np.stack([x, y, np.cross(x, y)], axis=-1)
        phi, theta, psi = angles_from_matrix(F)
        # Horizontal curvature of the rail: dψ_r/dσ / cos θ_r, ψ_r differentiated
        # centrally on the closed-form curve (step 1e-4 m, error ~1e-10 1/m).
        h = 1e-4

        def rail_heading(s, o=offset):
            xx = rail_derivative(s, o)
            return np.arctan2(xx[..., 1], xx[..., 0])

        dpsi = (rail_heading(S + h) - rail_heading(S - h)) / (2 * h) / speed(S)
        curves[name] = dict(S=sigma, CH=dpsi / np.cos(theta), X=P[:, 0], Y=P[:, 1], Z=P[:, 2],
                            phi=phi, theta=theta, psi=psi)
    return curves


def main(out=OUT):
    from switchsurf.io.track import write_track
    from switchsurf.track import Track, TrackCurve

    c = build()
    half = half_spacing()
    track = Track(**{n: TrackCurve(**v, name=n) for n, v in c.items()})
    write_track(out, track, comments=[
        "switchsurf demo turnout track, generated by scripts/make_demo_track.py (do not edit)",
        "centre: 6 m straight, 12 m Bloss transition to R = 300 m right-hand, 12 m circular;",
        "cant to asin(100/1500) rad along the transition (quintic ramp); grade 2 per mille rising;",
        f"left/right rails offset by +/-{half:.7f} m along the centre frame's y axis: gauge 1435 mm measured",
        "14 mm below the top of the rails (demo_incoming.csv and its mirror image) between the gauge faces",
    ])
    return out


if __name__ == "__main__":
    print(main(pathlib.Path(sys.argv[1]) if len(sys.argv) > 1 else OUT))
