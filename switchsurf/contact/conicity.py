"""The equivalent conicity of a wheelset from its rolling radius difference Δr(y) (EN 15302, UIC 519).

A wheelset displaced by y from its centred place rolls with radii differing
by Δr(y); for coned wheels (tread slope γ) Δr = 2γy, and the wheelset snakes
along the track with Klingel's wavelength L = 2π·sqrt(e·r0/γ) (e half the
distance between the contact points, r0 the nominal radius). For real
profiles Δr is not linear, and the *equivalent conicity* λ(A) is the γ of the
cone that behaves alike at amplitude A. Two definitions, both giving γ for
Δr = 2γy:

``"harmonic"``
    The harmonic linearisation: Δr(A sin τ) replaced by its first harmonic,

        λ(A) = 1/(2A) · (1/π) ∫₀^{2π} Δr(A sin τ) sin τ dτ.

    For Δr = 2γy + c·y³: λ = γ + (3/8)·c·A², since (1/π)∫ sin⁴ τ dτ = 3/4.
    Taken about y = 0; a constant part of Δr (an asymmetric wheelset) does
    not enter.

``"uic519"``
    As EN 15302 does it: the kinematic oscillation y″ = −Δr(y)/(2·e·r0)
    (″ along the track) is a conservative oscillator, V(y) = ∫F, F = Δr/(2 e r0);
    at energy E it swings between the turning points y₁ < y₂ with
    V(y₁) = V(y₂) = E, about the minimum of V (where Δr changes sign, not
    y = 0 when Δr(0) ≠ 0), with amplitude A = (y₂ − y₁)/2 (half the peak to
    peak) and wavelength

        L = 2 ∫_{y₁}^{y₂} dy / sqrt(2 (E − V(y))),     λ = (2π/L)² · e · r0.

    A stretch where Δr = 0 lets the wheelset drift without restoring force:
    an amplitude within it has L = ∞, λ = 0.

Δr is read from its samples by linear interpolation; V is then piecewise
quadratic and exact at the samples. The integrals: the harmonic one by the
trapezoidal rule on :data:`HARMONIC_POINTS` points (periodic), the
wavelength by Gauss–Legendre on each half swing after the substitution
y = y_t − (y_t − y₀)·w², which removes the turning point's 1/sqrt singularity.
Pure numpy.
"""

from __future__ import annotations

import numpy as np

from ..validate import choice, positive, real
from .placement import ContactError

__all__ = ["equivalent_conicity", "METHODS", "HARMONIC_POINTS", "GAUSS_POINTS"]

METHODS = ("harmonic", "uic519")
#: τ points of the harmonic integral's trapezoidal rule.
HARMONIC_POINTS = 4096
#: Gauss–Legendre points per half swing of the wavelength integral.
GAUSS_POINTS = 256
#: |Δr| (m) below which a sample counts as part of a flat stretch (no restoring force).
FLAT = 1e-12
#: Bisections of the energy at which the swing has the amplitude asked for.
ENERGY_STEPS = 200


def _check(y, delta_r, amplitude):
    y = real(y, "y", error=ContactError)
    d = real(delta_r, "delta_r", error=ContactError)
    if y.ndim != 1 or d.shape != y.shape or y.size < 3:
        raise ContactError(f"y and delta_r must be 1-d arrays of one length >= 3, got shapes {y.shape} and {d.shape}",
                           fix="give Δr sampled at increasing y")
    if np.any(np.diff(y) <= 0):
        k = int(np.argmax(np.diff(y) <= 0)) + 1
        raise ContactError(f"y must increase strictly; y[{k}] = {y[k]:.6g} m does not exceed y[{k - 1}] = "
                           f"{y[k - 1]:.6g} m", fix="sort the samples")
    A = real(amplitude, "amplitude", error=ContactError)
    if np.any(A <= 0):
        raise ContactError(f"amplitude = {A[A <= 0].ravel()[0]!r} m must be positive", fix="e.g. 0.003 (3 mm)")
    return y, d, A


def _harmonic(y, d, A):
    tau = np.linspace(0.0, 2.0 * np.pi, HARMONIC_POINTS, endpoint=False)
    s = np.sin(tau)
    yy = A[..., None] * s
    if np.any(yy < y[0] - 1e-15) or np.any(yy > y[-1] + 1e-15):
        raise ContactError(f"amplitude up to {A.max():.6g} m reaches beyond the samples of Δr, y = "
                           f"{y[0]:.6g} .. {y[-1]:.6g} m", fix="sample Δr over ±amplitude, or give a smaller one")
    b1 = 2.0 * np.mean(np.interp(yy, y, d) * s, axis=-1)          # (1/π)∫ = 2·mean over the period
    return b1 / (2.0 * A)


def _potential(y, F):
    """V at the samples: the exact integral of the linear interpolant of F."""
    return np.concatenate([[0.0], np.cumsum(0.5 * (F[1:] + F[:-1]) * np.diff(y))])


def _at(y, F, V, x):
    """V(x) between samples (piecewise quadratic)."""
    k = np.clip(np.searchsorted(y, x, side="right") - 1, 0, y.size - 2)
    h = x - y[k]
    slope = (F[k + 1] - F[k]) / (y[k + 1] - y[k])
    return V[k] + F[k] * h + 0.5 * slope * h * h


def _integral(y, F, V, a, b):
    """∫_a^b F ds (a <= b, arrays) of the linear interpolant of F, exact: the trapezoids of the partial end
    intervals plus the samples' V between them, so that a short stretch is never a difference of large V."""
    ka = np.clip(np.searchsorted(y, a, side="right") - 1, 0, y.size - 2)
    kb = np.clip(np.searchsorted(y, b, side="right") - 1, 0, y.size - 2)

    def F_at(x, k):
        return F[k] + (F[k + 1] - F[k]) * (x - y[k]) / (y[k + 1] - y[k])

    Fa, Fb = F_at(a, ka), F_at(b, kb)
    same = 0.5 * (Fa + Fb) * (b - a)
    apart = (0.5 * (Fa + F[np.minimum(ka + 1, y.size - 1)]) * (y[np.minimum(ka + 1, y.size - 1)] - a)
             + (V[kb] - V[np.minimum(ka + 1, y.size - 1)]) + 0.5 * (F[kb] + Fb) * (b - y[kb]))
    return np.where(ka == kb, same, apart)


def _rise(y, F, V, x, yt):
    """V(yt) − V(x), the potential's rise from x to the turning point yt (exact, see ``_integral``)."""
    yt = np.full(np.shape(x), yt)
    return np.where(x <= yt, _integral(y, F, V, np.minimum(x, yt), yt), -_integral(y, F, V, yt, np.maximum(x, yt)))


def _turning(y, F, V, j0, E, direction):
    """The turning point on one side of the minimum j0 at energy E: the first place V reaches E (else NaN)."""
    idx = np.arange(j0, y.size) if direction > 0 else np.arange(j0, -1, -1)
    above = np.flatnonzero(V[idx] >= E)
    if above.size == 0:
        return np.nan
    k1 = idx[above[0]]
    k0 = idx[above[0] - 1] if above[0] > 0 else k1
    a, b = (k0, k1) if direction > 0 else (k1, k0)
    lo, hi = y[a], y[b]
    for _ in range(80):                                        # V is monotone on [a, b] here
        mid = 0.5 * (lo + hi)
        if (_at(y, F, V, mid) >= E) == (direction > 0):
            hi = mid
        else:
            lo = mid
    return 0.5 * (lo + hi)


def _half_swing(y, F, V, y0, yt, E):
    """∫ dy / sqrt(2(E − V)) from the centre y0 to the turning point yt (y = yt − (yt − y0)·w²)."""
    w, g = np.polynomial.legendre.leggauss(GAUSS_POINTS)
    w, g = 0.5 * (w + 1.0), 0.5 * g
    x = yt - (yt - y0) * w * w
    gap = np.maximum(_rise(y, F, V, x, yt), 0.0)        # E = V(yt) exactly: no roundoff at w → 0
    with np.errstate(divide="ignore"):
        f = 2.0 * abs(yt - y0) * w / np.sqrt(2.0 * gap)
    return float(np.sum(g * np.where(np.isfinite(f), f, 0.0)))


def _uic519(y, d, A, e, r0):
    F = d / (2.0 * e * r0)
    V = _potential(y, F)
    # the centre: the local minimum of V nearest y = 0 (a flat stretch: its middle)
    low = np.flatnonzero((np.r_[np.inf, V[:-1]] >= V) & (np.r_[V[1:], np.inf] >= V))
    j0 = int(low[np.argmin(np.abs(y[low]))])
    top = min(V[j0:].max(), V[:j0 + 1].max())
    out = np.empty(A.shape)
    for i, a in np.ndenumerate(A):
        out[i] = _one_amplitude(y, F, V, j0, top, a, e, r0)
    return out


def _flat_width(y, d, j0):
    """Width (m) of the stretch of samples around the centre j0 where |Δr| <= :data:`FLAT` (0 if none)."""
    still = np.abs(d) <= FLAT
    if not still[j0]:
        return 0.0
    k1 = j0
    while k1 + 1 < y.size and still[k1 + 1]:
        k1 += 1
    k0 = j0
    while k0 > 0 and still[k0 - 1]:
        k0 -= 1
    return float(y[k1] - y[k0])


def _one_amplitude(y, F, V, j0, top, a, e, r0):
    def width(E):
        return _turning(y, F, V, j0, E, +1) - _turning(y, F, V, j0, E, -1)

    E0 = V[j0]
    if 2.0 * a <= _flat_width(y, F * (2.0 * e * r0), j0):
        return 0.0                                             # within a flat stretch: no restoring force
    if not width(top) >= 2.0 * a:
        raise ContactError(f"amplitude {a:.6g} m: the oscillation leaves the samples of Δr (y = {y[0]:.6g} .. "
                           f"{y[-1]:.6g} m), or Δr does not restore it", fix="sample Δr further, or give a smaller "
                                                                                 "amplitude")
    lo, hi = E0, top
    for _ in range(ENERGY_STEPS):
        mid = 0.5 * (lo + hi)
        if width(mid) < 2.0 * a:
            lo = mid
        else:
            hi = mid
        if hi - lo <= 1e-15 * max(abs(hi), 1e-300):
            break
    E = 0.5 * (lo + hi)
    y1, y2 = _turning(y, F, V, j0, E, -1), _turning(y, F, V, j0, E, +1)
    y0 = y[j0]
    L = 2.0 * (_half_swing(y, F, V, y0, y1, E) + _half_swing(y, F, V, y0, y2, E))
    return (2.0 * np.pi / L) ** 2 * e * r0


def equivalent_conicity(y, delta_r, amplitude, method="harmonic", e=None, r0=None):
    """The equivalent conicity λ(A) of a sampled rolling radius difference Δr(y) (module docstring).

    Parameters
    ----------
    y : array_like, shape (n,)
        Lateral places of the wheelset (m), strictly increasing, n >= 3.
    delta_r : array_like, shape (n,)
        Δr = r_left − r_right at each y (m), as :func:`~switchsurf.contact_geometry` gives it.
    amplitude : float or array_like, shape (...)
        Amplitudes A (m), > 0.
    method : {"harmonic", "uic519"}
        The first harmonic of Δr(A sin τ) over 2A, or the wavelength of the
        kinematic oscillation as EN 15302 (UIC 519) defines it.
    e : float, optional
        Half the distance between the contact points (m), e.g. 0.75; needed
        by ``"uic519"``.
    r0 : float, optional
        Nominal rolling radius (m), e.g. 0.46; needed by ``"uic519"``.

    Returns
    -------
    float or ndarray, shape of ``amplitude``
        λ (dimensionless); 0 where the amplitude lies within a stretch where
        Δr vanishes (``"uic519"``).

    Raises
    ------
    ContactError
        Samples that are not 1-d, of unequal length or not increasing; an
        amplitude that is not positive or takes the wheelset beyond the
        samples; ``"uic519"`` without e and r0; an unknown method.

    Examples
    --------
    Coned wheels, tread slope 1:40: Δr = 2γy gives γ by both definitions.

    >>> import numpy as np
    >>> y = np.linspace(-0.01, 0.01, 201)
    >>> print(round(float(equivalent_conicity(y, 2 * y / 40, 0.003)), 6))
    0.025
    >>> print(round(float(equivalent_conicity(y, 2 * y / 40, 0.003, "uic519", e=0.75, r0=0.46)), 6))
    0.025
    """
    method = choice(method, "method", METHODS, error=ContactError)
    y, d, A = _check(y, delta_r, amplitude)
    if method == "harmonic":
        out = _harmonic(y, d, A)
    else:
        if e is None or r0 is None:
            raise ContactError('method="uic519" needs e (half the distance between the contact points) and r0 '
                               "(the nominal radius)", fix="e.g. e=0.75, r0=0.46")
        e = positive(e, "e", unit="m", error=ContactError, example="0.75")
        r0 = positive(r0, "r0", unit="m", error=ContactError, example="0.46")
        out = _uic519(y, d, A, float(e), float(r0))
    return float(out) if np.ndim(out) == 0 else out
