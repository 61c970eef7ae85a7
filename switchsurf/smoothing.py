r"""Profile smoothing as CONTACT smooths measured profiles (``ismooth = 0``).

Measured profiles come in steps of 0.01 mm and carry the noise of the
measuring device; CONTACT smooths them before it searches for contact
(``reference/contact-src/m_profile.f90``, ``profile_finish_grid``;
``m_spline_make.f90``, ``ppspline_make_simple_kink`` and
``ppspline_make_simple_sec_smoothing``). This module does the same, from the
mathematics.

The curve
---------
A profile is a polyline of points (y_i, z_i), i = 0 … n−1, parameterised by
its summed chord length s_i (s_0 = 0, s_{i+1} = s_i + |p_{i+1} − p_i|). Each
coordinate f ∈ {y, z} is smoothed on its own as a function of s: the result
is the natural cubic smoothing spline that minimises

.. math::

    \sum_i w_i \, (f(s_i) - d_i)^2 \;+\; \lambda \int f''(s)^2 \, ds ,

with d_i the data. Its minimiser is a natural cubic spline with knots at the
data sites (Reinsch 1967); with γ the second derivatives at the interior
knots it solves

.. math::

    (R + \lambda\, Q^T W^{-1} Q)\,\gamma = Q^T d, \qquad f = d - \lambda\, W^{-1} Q\,\gamma ,

where R is the tridiagonal (h_{i−1} + h_i)/3, h_i/6 matrix of ∫f''² for the
steps h_i = s_{i+1} − s_i and Q the second-difference matrix with entries
1/h_{i−1}, −1/h_{i−1} − 1/h_i, 1/h_i. CONTACT writes the same system for
b = γ/2 with R and Q scaled by 6 and 3 and the weight κ = 2λ/3 on
3Q^T W^{-1} 3Q; the two are one system, λ is CONTACT's ``SMOOTH``
(the comment of ``profile_setopt``: λ = (1 − p)/p with weight p on the data
and 1 − p on the second derivative). λ has units of mm³ with s in mm
(data weight 1). λ ≤ 1e-10 is interpolation: the points come back as they
are, as in CONTACT.

Kinks
-----
A corner (a rail's gauge corner in a worn profile, the edge of a chamfer)
must not be rounded off, so the profile is first split at its *kinks*
(``profile_find_kinks``): a point where the polyline turns by more than
``high`` (30°) while every other point within ``width`` (2 mm, straight
distance from it, walking outward until the first point that far) turns by at
most ``low`` (``high``/5 = 6°). Two kinks with one point between them get
that point as an extra break. Each section between breaks — the breaks
belong to both — is smoothed on its own with natural ends, its break points
weighted 100 (all others 1), so the profile stays within a fraction of a
micrometre of its corners. A break's value is the one of the section after
it, as CONTACT stores it.

What is kept downstream
-----------------------
:func:`smooth_profile` returns the smoothing spline's values at the input's
own arc-length places, as CONTACT replaces its grid points by them
(``grid_make_ppspline``). Inside a section the smoothing spline *is* the
natural cubic spline through those values in the input's chord length, so a
natural cubic interpolation of the returned points in that parameter gives
CONTACT's curve back exactly. switchsurf's profile splines re-parameterise the
returned points by their own summed chord length and use their own end
conditions (not-a-knot, across kinks too), so what they build differs from
CONTACT's spline between the points — by far less than the smoothing moves
the points, since the chord lengths differ only by the noise removed — but
passes through the same points. On the measured profiles of CONTACT's test
bank, smoothed as it smooths them, the points move by 15–550 µm and a
not-a-knot cubic in their own chord length stays within 1 µm of CONTACT's
curve (``tests/test_smoothing.py``).
"""

from __future__ import annotations

import math

import numpy as np
from scipy import sparse
from scipy.sparse.linalg import spsolve

from .errors import ProfileError
from .validate import positive, real

__all__ = ["smooth_profile", "find_kinks", "KINK_HIGH", "KINK_LOW", "KINK_WIDTH", "KINK_WEIGHT"]

#: CONTACT's default kink threshold (rad): a point turning by more than this may be a kink.
KINK_HIGH = math.radians(30.0)
#: CONTACT's default for the neighbours (rad): KINK_HIGH / 5, 6°.
KINK_LOW = KINK_HIGH / 5.0
#: CONTACT's default half-width (mm) of the neighbourhood that must be straight.
KINK_WIDTH = 2.0
#: Weight of a break point relative to the other points (CONTACT: ×100).
KINK_WEIGHT = 100.0
#: CONTACT keeps at most 99 section ends (``max_num_kinks``); further kinks are ignored.
MAX_BREAKS = 99
#: At or below this λ CONTACT interpolates instead of smoothing.
LAMBDA_INTERPOLATE = 1e-10


def turning_angles(y, z):
    """Turn of the polyline at each point (rad, in (−π, π]), 0 at the two ends.

    Parameters
    ----------
    y, z : ndarray, shape (n,)
        The points, in order.

    Returns
    -------
    ndarray, shape (n,)
        atan2 of the outgoing minus atan2 of the incoming segment, wrapped to [−π, π].
    """
    a = np.arctan2(np.diff(z), np.diff(y))
    d = np.zeros(y.size)
    t = a[1:] - a[:-1]
    d[1:-1] = t + np.where(t < -np.pi, 2.0 * np.pi, 0.0) - np.where(t > np.pi, 2.0 * np.pi, 0.0)
    return d


def _quiet_around(y, z, turn, i, low, width):
    """Every point within ``width`` of point ``i`` (walking outward both ways) turns by at most ``low``."""
    n = y.size
    for step in (-1, 1):
        k = i
        while 1 <= k + step <= n - 2:
            k += step
            if math.hypot(y[k] - y[i], z[k] - z[i]) >= width:
                break
            if abs(turn[k]) > low:
                return False
    return True


def find_kinks(y, z, *, high=KINK_HIGH, low=KINK_LOW, width=KINK_WIDTH):
    """The section ends of a profile: its first point, its kinks and its last point.

    A kink is an interior point that turns by more than ``high`` while every
    point within ``width`` of it turns by at most ``low`` (CONTACT's
    ``profile_find_kinks``; module docstring). A kink two points after the
    previous break adds the point between them as a break too.

    Parameters
    ----------
    y, z : array_like, shape (n,)
        The profile's points in order (mm).
    high, low : float
        Angle thresholds (rad); default 30° and 6°. ``high`` ≥ π finds none.
    width : float
        Half-width (mm) of the neighbourhood that must be straight; 0 makes
        every sharp turn a kink.

    Returns
    -------
    ndarray of int, shape (m,)
        Indices of the section ends, increasing, 0 and n − 1 included.
    """
    y = np.asarray(y, dtype=float)
    z = np.asarray(z, dtype=float)
    turn = turning_angles(y, z)
    breaks = [0]
    for i in range(1, y.size - 1):
        if abs(turn[i]) <= high or not _quiet_around(y, z, turn, i, low, width):
            continue
        if len(breaks) >= MAX_BREAKS - 2:
            continue                                  # CONTACT ignores kinks beyond its table
        if i - breaks[-1] == 2:
            breaks.append(i - 1)
        breaks.append(i)
    breaks.append(y.size - 1)                         # at most MAX_BREAKS − 1 before it
    return np.array(breaks, dtype=int)


def smooth_section(s, data, lam, weights):
    """Natural cubic smoothing spline values at the knots ``s`` (the Reinsch system).

    Parameters
    ----------
    s : ndarray, shape (m,)
        Knots, strictly increasing (mm).
    data : ndarray, shape (m, k)
        Data at the knots, k columns smoothed alike.
    lam : float
        λ, the weight of ∫f''² (mm³).
    weights : ndarray, shape (m,)
        Positive data weights w_i.

    Returns
    -------
    ndarray, shape (m, k)
        f(s_i): the minimiser of Σ w_i (f(s_i) − d_i)² + λ ∫ f''² among
        functions with square-integrable f'' (a natural cubic spline).
    """
    m = s.size
    if m < 3 or lam <= LAMBDA_INTERPOLATE:
        return data.copy()
    h = np.diff(s)
    inv = 1.0 / h
    # Q: m × (m − 2), column j the second difference at interior knot j + 1
    cols = np.arange(m - 2)
    Q = sparse.csc_matrix((np.concatenate([inv[:-1], -inv[:-1] - inv[1:], inv[1:]]),
                           (np.concatenate([cols, cols + 1, cols + 2]), np.tile(cols, 3))), shape=(m, m - 2))
    R = sparse.diags([(h[:-1] + h[1:]) / 3.0, h[1:-1] / 6.0, h[1:-1] / 6.0], [0, 1, -1], format="csc")
    Winv = sparse.diags(1.0 / weights)
    A = (R + lam * (Q.T @ Winv @ Q)).tocsc()
    gamma = spsolve(A, Q.T @ data)
    gamma = gamma.reshape(m - 2, -1)
    return data - lam * (Winv @ (Q @ gamma))


def smooth_profile(y, z, lam, *, path=None, kink_high=KINK_HIGH, kink_low=None, kink_width=KINK_WIDTH):
    """Smooth one profile as CONTACT does for ``ismooth = 0``.

    The profile is split at its kinks (:func:`find_kinks`, by default with
    CONTACT's 30°, 6°, 2 mm) and each section's y(s) and z(s), s its summed
    chord length, replaced by the natural cubic smoothing spline that
    minimises Σ w_i (f(s_i) − d_i)² + λ ∫ f''² ds, with w = 100 at the kinks
    and 1 elsewhere (module docstring for the mathematics and what stays
    exact downstream).

    Parameters
    ----------
    y, z : array_like, shape (n,)
        The profile's points in order along it, in mm (CONTACT's frame, or
        any frame in mm: the result does not depend on rotations or
        mirrorings of it).
    lam : float
        CONTACT's λ (``SMOOTH``), the weight on the second derivative, in
        mm³ (with the data weighted 1): CONTACT's test bank smooths measured
        rails with 0.1 and measured wheels with 10. 0 (or up to 1e-10) keeps
        the points.
    path : path-like, optional
        The file the points came from, for messages.
    kink_high, kink_low, kink_width : float
        CONTACT's ``KNKHGH``, ``KNKLOW`` (rad) and ``KNKWID`` (mm) for
        :func:`find_kinks`; default 30°, ``kink_high``/5 and 2 mm, as
        CONTACT's. ``kink_high`` ≥ π smooths the profile as one section.

    Returns
    -------
    y, z : ndarray, shape (n,)
        The smoothed points at the same arc-length places (the smoothing
        spline at the input's s_i).

    Raises
    ------
    ProfileError
        ``lam`` or a kink option negative or not a finite number; ``y`` and ``z`` not of one
        length, fewer than two points, or two successive points in one place
        (the chord length must increase).

    Examples
    --------
    A crown of radius 300 mm measured with 5 µm of noise to 0.01 mm, smoothed
    as CONTACT's test bank smooths wheels (λ = 10), against the true crown:

    >>> import numpy as np
    >>> y = np.linspace(-30.0, 30.0, 121)
    >>> rng = np.random.default_rng(0)
    >>> z = np.round(y**2 / 600 + 0.005 * rng.standard_normal(y.size), 2)
    >>> ys, zs = smooth_profile(y, z, 10.0)
    >>> rms = lambda yy, zz: np.sqrt(np.mean((zz - yy**2 / 600) ** 2))
    >>> print(f"{rms(y, z) * 1e3:.1f} µm before, {rms(ys, zs) * 1e3:.1f} µm after")
    5.6 µm before, 1.9 µm after
    """
    where = dict(file=None if path is None else str(path))
    lam = positive(lam, "lam", zero=True, unit="mm³", error=ProfileError, example="0.1", **where)
    high = positive(kink_high, "kink_high", unit="rad", error=ProfileError, example="0.5236", **where)
    low = high / 5.0 if kink_low is None else positive(kink_low, "kink_low", zero=True, unit="rad",
                                                          error=ProfileError, example="0.1047", **where)
    width = positive(kink_width, "kink_width", zero=True, unit="mm", error=ProfileError, example="2.0", **where)
    y = real(y, "y", error=ProfileError, unit="mm", **where).ravel()
    z = real(z, "z", error=ProfileError, unit="mm", **where).ravel()
    if y.size != z.size or y.size < 2:
        raise ProfileError(f"y and z must be two arrays of one length >= 2, got {y.size} and {z.size}",
                           fix="give the profile's points as two arrays y, z", **where)
    ds = np.hypot(np.diff(y), np.diff(z))
    if np.any(ds <= 0.0):
        i = int(np.argmax(ds <= 0.0))
        raise ProfileError(f"points {i} and {i + 1} lie in one place ({y[i]:.6g}, {z[i]:.6g}) mm; the arc "
                           "length must increase", fix="remove the duplicate point", **where)
    if lam <= LAMBDA_INTERPOLATE:
        return y.copy(), z.copy()
    s = np.concatenate([[0.0], np.cumsum(ds)])
    breaks = find_kinks(y, z, high=high, low=low, width=width)
    w = np.ones(y.size)
    w[breaks[1:-1]] = KINK_WEIGHT
    out = np.stack([y, z], axis=1)
    data = out.copy()
    for a, b in zip(breaks[:-1], breaks[1:]):
        # each section with natural ends; its first point is overwritten by it (the later section wins)
        out[a:b + 1] = smooth_section(s[a:b + 1], data[a:b + 1], lam, w[a:b + 1])
    return out[:, 0].copy(), out[:, 1].copy()
