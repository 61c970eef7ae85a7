"""Piecewise-polynomial kernels: Horner's rule, the cubic Hermite basis, Bernstein bounds.

Every surface of switchsurf is a piecewise polynomial, and the same few
operations on polynomials recur in both modes, in the blends at the ends and
in the root finder of parts mode. They are written here once.

Layout. Coefficient arrays are in scipy's ``PPoly`` layout: the powers run
along axis 0, **highest first** — ``c[p]`` multiplies x^(P−1−p) — and any
further axes are independent polynomials, broadcast against the abscissae.
Bernstein coefficients are in ``BPoly``'s layout: ``b[a]`` multiplies the
Bernstein polynomial C(n, a)·u^a·(1 − u)^(n−a) on [0, 1].

==========================  ===========================================================
:func:`horner`              values of polynomials (Horner's rule)
:func:`horner_derivs`       values and derivatives 0..nu in one pass (repeated Horner)
:func:`taylor`              the Taylor coefficients at a point, p^(r)(x)/r!
:func:`polyder`             coefficients of a derivative
:func:`taylor_shift`        coefficients of p(x + a)
:func:`hermite_basis`       h00, h10, h01, h11 of the cubic Hermite form, and derivatives
:func:`hermite_cubic`       power coefficients of the cubic with given end values and slopes
:func:`affine_matrix`       power coefficients after x = x0 + h·τ, as a matrix
:func:`bernstein_matrix`    power → Bernstein coefficients on [0, 1], as a matrix
:func:`power_to_bernstein`  the conversion along chosen axes (tensor products)
:func:`bernstein_bounds`    bounds of a (tensor-product) polynomial on [0, 1]^d
:func:`extremes`            min and max over the last axis, by halving
==========================  ===========================================================

Where scipy serves. scipy's ``PPoly``, ``NdPPoly`` and ``BPoly`` hold one
polynomial per interval (cell) and evaluate one derivative order per call,
validating and searching intervals each time; the kernels here run on
coefficients already gathered per query, and :func:`horner_derivs` returns
every order at once, which is what the surfaces' evaluators need (a point,
its tangents and second derivatives from one gather). On the hot paths that
is faster than ``PPoly.__call__`` per order or ``NdPPoly``; the tests hold
the kernels against scipy's (``CubicHermiteSpline``, ``BPoly.from_power_basis``)
and numpy's (``polyval``, ``polyder``) on the same data. Where a whole spline is
built once, the callers use scipy directly (``CubicHermiteSpline``,
``PchipInterpolator``, ``CubicSpline``).
"""

from __future__ import annotations

import functools
import math

import numpy as np

__all__ = [
    "horner",
    "horner_derivs",
    "taylor",
    "polyder",
    "taylor_shift",
    "HERMITE",
    "hermite_basis",
    "hermite_cubic",
    "affine_matrix",
    "bernstein_matrix",
    "power_to_bernstein",
    "bernstein_bounds",
    "extremes",
]


# -------------------------------------------------------------- Horner's rule
def horner(c, x, mul=np.multiply):
    """Values of polynomials by Horner's rule: ((c0·x + c1)·x + c2)·x + …

    Parameters
    ----------
    c : array_like, shape (P, ...)
        Coefficients, highest power first (PPoly layout).
    x : array_like, shape (...)
        Abscissae (offsets from the pieces' left ends), broadcast against ``c[0]``.
    mul : callable, optional
        The product ``mul(y, x)``; another one evaluates over another ring
        (truncated Taylor polynomials, where x and every ``c[p]`` are such
        polynomials: a composition f(x)).

    Returns
    -------
    ndarray, shape broadcast(c.shape[1:], x.shape)
    """
    c = np.asarray(c)
    if c.shape[0] == 1:
        return c[0] * np.ones_like(x, dtype=float)
    y = mul(c[0], x) + c[1]
    for p in range(2, c.shape[0]):
        y = mul(y, x) + c[p]
    return y


def taylor(c, x, nu):
    """Taylor coefficients p^(r)(x)/r!, r = 0..nu, by repeated Horner (synthetic division).

    Parameters
    ----------
    c : array_like, shape (P, ...)
        Coefficients, highest power first.
    x : array_like, shape (...)
    nu : int
        Highest order wanted (orders >= P are zero).

    Returns
    -------
    ndarray, shape (nu + 1,) + broadcast(c.shape[1:], x.shape)
        Order r at index r.
    """
    c = np.asarray(c)
    x = np.asarray(x)
    P = c.shape[0]
    d = np.zeros((nu + 1,) + np.broadcast_shapes(c.shape[1:], x.shape))
    d[0] = c[0]
    for p in range(1, P):
        for r in range(min(nu, p), 0, -1):
            # d[r] is still zero when r == p: its first step is a copy
            if r == p:
                d[r] = d[r - 1]
            else:                              # in place: the same numbers, no temporaries
                d[r] *= x
                d[r] += d[r - 1]
        d[0] *= x
        d[0] += c[p]
    return d


def horner_derivs(c, x, nu):
    """Values and derivatives 0..nu of polynomials, all orders from one pass of repeated Horner.

    Parameters
    ----------
    c : array_like, shape (P, ...)
        Coefficients, highest power first (PPoly layout).
    x : array_like, shape (...)
        Offsets from the pieces' left ends.
    nu : int
        Highest derivative wanted.

    Returns
    -------
    ndarray, shape (nu + 1,) + broadcast(c.shape[1:], x.shape)
        Derivative r at index r.
    """
    d = taylor(c, x, nu)
    for r in range(2, nu + 1):
        d[r] *= math.factorial(r)
    return d


def polyder(c, nu=1):
    """Coefficients of the nu-th derivative, highest power first: shape (max(P − nu, 1), ...).

    Each coefficient is multiplied once by the integer k!/(k − nu)!, so
    ``horner(polyder(c, nu), x)`` is the hand-written derivative
    ``(3·c0·x + 2·c1)·x + c2`` of a cubic, number for number.

    Parameters
    ----------
    c : array_like, shape (P, ...)
        Power coefficients along the first axis, highest power first (scipy's
        ``PPoly`` layout), of any number of polynomials along the other axes.
    nu : int
        Derivative order, >= 0.

    Returns
    -------
    ndarray, shape (max(P − nu, 1), ...)
        The derivative's coefficients, highest power first; one zero
        coefficient when ``nu`` >= P.
    """
    c = np.asarray(c)
    P = c.shape[0]
    if nu == 0:
        return c
    if nu >= P:
        return np.zeros((1,) + c.shape[1:])
    return c[: P - nu] * _falling(P, nu).reshape((-1,) + (1,) * (c.ndim - 1))


@functools.lru_cache(maxsize=None)
def _falling(P, nu):
    """k!/(k − nu)! for the powers k = P − 1 … nu that survive nu derivatives, highest first."""
    return np.array([math.perm(k, nu) for k in range(P - 1, nu - 1, -1)], dtype=float)


def taylor_shift(c, a):
    """Coefficients of q(σ) = p(σ + a), highest power first, for p with coefficients ``c``.

    Parameters
    ----------
    c : array_like, shape (P, ...)
    a : array_like, broadcast against ``c[0]``

    Returns
    -------
    ndarray, shape (P,) + broadcast(c.shape[1:], a.shape)
    """
    return taylor(c, a, np.shape(c)[0] - 1)[::-1]


# ---------------------------------------------------------- cubic Hermite
#: The cubic Hermite basis on [0, 1] in power form: rows h00, h10, h01, h11, columns u³, u², u, 1.
#: p(u) = h00·p0 + h10·m0 + h01·p1 + h11·m1 has p(0) = p0, p′(0) = m0, p(1) = p1, p′(1) = m1.
HERMITE = np.array([[2.0, -3.0, 0.0, 1.0],
                    [1.0, -2.0, 1.0, 0.0],
                    [-2.0, 3.0, 0.0, 0.0],
                    [1.0, -1.0, 0.0, 0.0]])


def hermite_basis(u, nu=0):
    """The cubic Hermite basis h00, h10, h01, h11 at u and its u-derivatives 0..nu.

    h00 = 2u³ − 3u² + 1, h10 = u³ − 2u² + u, h01 = −2u³ + 3u², h11 = u³ − u²
    (h01 is the smoothstep 3u² − 2u³, and h10 = u·(1 − u)²). On an interval
    of length h, p(x) = h00·p0 + h·h10·m0 + h01·p1 + h·h11·m1 at u = x/h
    interpolates values p0, p1 and slopes m0, m1; the r-th x-derivative is
    the r-th u-derivative over h^r.

    Parameters
    ----------
    u : array_like, shape (...)
        Any real u (the cubics extend beyond [0, 1]).
    nu : int
        Highest derivative wanted (orders above 3 are zero).

    Returns
    -------
    ndarray, shape (nu + 1, 4) + u.shape
        ``[r, i]`` is the r-th derivative of basis function i (h00, h10, h01, h11).
    """
    u = np.asarray(u, dtype=float)
    c = HERMITE.T.reshape((4, 4) + (1,) * u.ndim)
    return horner_derivs(c, u, nu)


def hermite_cubic(h, p0, m0, p1, m1):
    """Power coefficients of the cubic with p(0) = p0, p′(0) = m0, p(h) = p1, p′(h) = m1.

    With δ = (p1 − p0)/h: p(x) = (m0 + m1 − 2δ)/h²·x³ + (3δ − 2m0 − m1)/h·x² + m0·x + p0
    (h may be negative: the interval [h, 0]). The coefficients of scipy's
    ``CubicHermiteSpline`` on each interval, for arrays of intervals at once.

    Parameters
    ----------
    h : array_like
        Interval lengths (nonzero).
    p0, m0, p1, m1 : array_like
        End values and slopes d/dx, broadcast together with ``h``.

    Returns
    -------
    ndarray, shape (4,) + broadcast shape
        Highest power first, in x = the offset from the interval's first end.
    """
    p0, m0, p1, m1 = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (p0, m0, p1, m1)))
    delta = (p1 - p0) / h
    return np.stack([(m0 + m1 - 2 * delta) / h ** 2, (3 * delta - 2 * m0 - m1) / h, m0, p0])


# ---------------------------------------------------------------- Bernstein
def affine_matrix(x0, h, n):
    """The matrix T with c_τ = T·c_x for the substitution x = x0 + h·τ in a degree-n polynomial.

    Both coefficient vectors highest power first. Entry (n − e', n − e) is
    C(e, e')·x0^(e − e')·h^e' for e' <= e (the binomial expansion of
    (x0 + h·τ)^e).

    Parameters
    ----------
    x0, h : array_like, shape (...)
    n : int

    Returns
    -------
    ndarray, shape (..., n + 1, n + 1)
    """
    x0 = np.asarray(x0, dtype=float)[..., None, None]
    h = np.asarray(h, dtype=float)[..., None, None]
    e = np.arange(n + 1)
    E, Ep = e[None, :], e[:, None]                             # row e' (τ power), column e (x power)
    binom = np.array([[math.comb(int(j), int(i)) for j in e] for i in e], dtype=float)
    upper = E >= Ep
    with np.errstate(invalid="ignore"):
        T = np.where(upper, binom * x0 ** np.where(upper, E - Ep, 0) * h ** Ep, 0.0)
    return T[..., ::-1, ::-1]


def bernstein_matrix(n):
    """The matrix M with b = M·c: power coefficients c (highest first) → Bernstein coefficients on [0, 1].

    b_k = Σ_{j <= k} C(k, j)/C(n, j)·a_j, with a_j the coefficient of u^j
    (scipy's ``BPoly.from_power_basis`` on the unit interval).

    Parameters
    ----------
    n : int
        The polynomial degree.

    Returns
    -------
    ndarray, shape (n + 1, n + 1)
        M, acting on power coefficients ordered highest power first.
    """
    M = np.array([[math.comb(k, j) / math.comb(n, j) if j <= k else 0.0 for j in range(n + 1)]
                  for k in range(n + 1)])
    return M[:, ::-1]


def power_to_bernstein(c, axes=(0,)):
    """Bernstein coefficients on [0, 1] along ``axes`` of power coefficients (highest first) along them.

    A tensor-product polynomial Σ c[i, j]·u^(n−i)·w^(m−j) becomes
    Σ b[a, b]·B_a,n(u)·B_b,m(w) with ``axes=(0, 1)``.

    Parameters
    ----------
    c : array_like
    axes : sequence of int
        The power axes, each converted independently.

    Returns
    -------
    ndarray, shape c.shape
    """
    b = np.asarray(c, dtype=float)
    for ax in axes:
        M = bernstein_matrix(b.shape[ax] - 1)
        b = np.moveaxis(np.tensordot(M, b, axes=([1], [ax])), 0, ax)
    return b


def extremes(B):
    """(min, max) over the last axis of B, by halving it (much faster than a reduction over a short axis).

    Parameters
    ----------
    B : array_like, shape (..., n)
        Values, e.g. Bernstein coefficients, n >= 1.

    Returns
    -------
    lo, hi : ndarray, shape (...)
        The least and the greatest value along the last axis.
    """
    lo = hi = np.asarray(B)
    while lo.shape[-1] > 1:
        n = lo.shape[-1]
        half = n // 2
        lo_, hi_ = np.minimum(lo[..., :half], lo[..., half:2 * half]), np.maximum(hi[..., :half], hi[..., half:2 * half])
        if n % 2:                                              # the odd one out goes on as it is
            lo_, hi_ = np.concatenate([lo_, lo[..., -1:]], axis=-1), np.concatenate([hi_, hi[..., -1:]], axis=-1)
        lo, hi = lo_, hi_
    return lo[..., 0], hi[..., 0]


def bernstein_bounds(c, axes=(0,)):
    """Lower and upper bounds of polynomials on [0, 1]^d: the extremes of their Bernstein coefficients.

    The convex-hull property: a polynomial on [0, 1] (tensor product on
    [0, 1]^d) lies between its least and greatest Bernstein coefficient,
    and equals them at the corners, so the bounds are attained there and
    tighten as the box shrinks.

    Parameters
    ----------
    c : array_like
        Power coefficients, highest first, along ``axes``.
    axes : sequence of int

    Returns
    -------
    lo, hi : ndarray
        Shape of ``c`` without ``axes``.
    """
    b = power_to_bernstein(c, axes)
    axes = [a % b.ndim for a in axes]
    b = np.moveaxis(b, axes, range(b.ndim - len(axes), b.ndim))
    return extremes(b.reshape(b.shape[: b.ndim - len(axes)] + (-1,)))
