"""The blend into an incoming or outgoing profile: heights blended vertically, not along chords.

Between the end section at S_e (p_e(t) = p(t, S_e), slope ∂p/∂S there) and
an end profile P at S_T = S_e ± L, a point of fixed t must not be carried
along the straight chord from p_e(t) to P(t): where the two profiles share a
convex crown but their segments end at different places, p_e(t) and P(t) sit
at different places on that crown and the chord sags below it (on the demo
switch the points slide up to 2.5 mm, and the chord sags 0.16 mm). Here
instead a point moves *along* the profiles, and the heights blend
vertically. With s = |S − S_e| the distance from the end section and
u = s/L,

    y(t, S) = y_e(t) + y_S(t)·g_a(s) + (y_P(t) − y_e(t))·h(u),
    z(t, S) = Z(y(t, S), S) + (1 − h(u))·δ(t) + c(t)·g_a(s),
    Z(y, S) = (1 − h(u))·z_e(y) + h(u)·z_P(y),

where

- z_e(y) and z_P(y) are the end section's and the end profile's own splines
  over their whole width (every segment, not only the one continued), and
  beyond a profile's node range its tangent line at that end (a linear
  extension, so Z stays C¹ in y; the y-blend reaches there only where the
  end slope y_S carries a point a little past a profile's end);
- h(u) = 3u² − 2u³ is the monotone smoothstep (h(0) = 0, h(1) = 1,
  h′(0) = h′(1) = 0);
- g_a(s) = s·(1 − s/a)² on [0, a], 0 beyond (g_a(0) = 0, g_a′(0) = 1,
  g_a(a) = g_a′(a) = 0, 0 ≤ g_a ≤ 4a/27) carries the end slope;
- y_S(t) is the end section's slope ∂y/∂S at S_e (along the distance s), and
  c(t) = z_S(t) − z_e′(y_e(t))·y_S(t) its slope ∂z/∂S *at constant y*, so
  that ∂z/∂S at constant t is the inner surface's at S_e;
- δ(t) = z(t, S_e) − z_e(y_e(t)) is zero to rounding for every longitudinal
  scheme that passes through the sections (all but ``"smoothing"``); it
  keeps the end exact where the surface does not pass through its section.

At s = 0 this is the inner surface with its slope (h′(0) = 0, g_a′(0) = 1):
C¹ in S at S_e. At s = L it is P(t) with zero slope, swept beyond: C¹ at S_T.
Along constant y the height is a convex combination of the two profiles'
heights at that y, (1 − h)·z_e(y) + h·z_P(y), plus at most |c|·4a/27 (and
the (1 − h)·δ of a smoothing scheme): it cannot overshoot the two profiles
by more than the slope term. The slope term's length a is chosen so that
term stays below :data:`END_SLOPE_DEPARTURE` (:func:`slope_decay_length`).

Derivatives up to order 2 in t and in S come from the chain rule, carried
as truncated bivariate Taylor polynomials in (t, s) (the private helpers
``_mul`` and ``_compose``): z_t = Z_y·y_t, z_tt = Z_yy·y_t² + Z_y·y_tt,
z_S = Z_y·y_S + Z_S, and so on to every order asked for.
"""

from __future__ import annotations

import math

import numpy as np

from ..polynomials import hermite_basis, horner

__all__ = ["END_SLOPE_DEPARTURE", "slope_decay_length", "departure_rate", "Graph", "smoothstep",
           "slope_blend", "vertical_blend", "lateral_blend"]

#: The most (m) the slope term c·g_a of the blend into an end profile may add to the height along
#: constant y: its length a is shortened until |c|·4a/27 stays below this (:func:`slope_decay_length`).
END_SLOPE_DEPARTURE = 20e-6


def departure_rate(p_t, p_S):
    """How fast (per m of S) the inner surface leaves the end profile along constant y: (Q,).

    |y_t·z_S − z_t·y_S| / max(|y_t|, |z_t|) from the lateral tangent (y_t, z_t)
    and the slope (y_S, z_S) at the end section: the slope ∂z/∂S at constant y,
    c = z_S − (z_t/y_t)·y_S, where the profile is not steeper than 45°, and
    its slope ∂y/∂S at constant z where it is (on a vertical face a height
    along constant y means nothing, and c itself has no bound).

    Parameters
    ----------
    p_t : ndarray, shape (..., 2)
        The lateral tangent (y_t, z_t) of the inner surface at the end
        section (m per unit t).
    p_S : ndarray, shape (..., 2)
        Its slope (y_S, z_S) along S there (dimensionless, per metre of S).

    Returns
    -------
    ndarray, shape (...)
        The departure rate (dimensionless, m of height per m of S); 0 where
        the tangent vanishes, NaN where the inputs are (a part absent).
    """
    yt, zt = p_t[..., 0], p_t[..., 1]
    num = np.abs(yt * p_S[..., 1] - zt * p_S[..., 0])
    den = np.maximum(np.abs(yt), np.abs(zt))
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(den > 0, num / np.where(den > 0, den, 1.0), 0.0)


def slope_decay_length(L, rate, tolerance=END_SLOPE_DEPARTURE):
    """The length a (m) over which the end slope decays: L, or shorter so |rate|·4a/27 <= tolerance.

    Parameters
    ----------
    L : float
        Length of the blend zone (m).
    rate : array_like
        :func:`departure_rate` at samples of the continued segments (NaN ignored).
    tolerance : float
        The most (m) the slope term may add to the height along constant y;
        default :data:`END_SLOPE_DEPARTURE` (20 µm).

    Returns
    -------
    float
        The slope decay length a (m), 0 < a <= L: L where the largest rate
        keeps |rate|·4L/27 within ``tolerance``, else 27·tolerance/(4·max|rate|).
    """
    r = np.asarray(rate, dtype=float)
    r = r[np.isfinite(r)]
    top = float(r.max()) if r.size else 0.0
    if top * 4.0 * L / 27.0 <= tolerance:
        return float(L)
    return float(27.0 * tolerance / (4.0 * top))


def _per_s(k, length, ndim):
    """1/length^k for k = 0..n, shaped to scale (n + 1, ...) derivatives in u = s/length to derivatives in s."""
    return (length ** -np.arange(k + 1.0)).reshape((-1,) + (1,) * ndim)


def smoothstep(s, L, n):
    """h(s/L) = 3u² − 2u³ for 0 <= s <= L (1 beyond) and its first n s-derivatives: (n + 1, Q).

    h is h01 of the cubic Hermite basis (:func:`~switchsurf.polynomials.hermite_basis`).

    Parameters
    ----------
    s : ndarray, shape (Q,)
        Distance from the end section (m), s >= 0.
    L : float
        Length of the blend zone (m).
    n : int
        Highest s-derivative wanted (0, 1, 2, …).

    Returns
    -------
    ndarray, shape (n + 1, Q)
        Row k is d^k h/ds^k (per m^k); beyond the zone (s >= L) h = 1 and
        its derivatives are 0.
    """
    u = np.minimum(s / L, 1.0)
    out = hermite_basis(u, n)[:, 2] * _per_s(n, L, u.ndim)
    out[1:] = np.where(s < L, out[1:], 0.0)
    return out


def slope_blend(s, a, n):
    """g_a(s) = s·(1 − s/a)² for 0 <= s <= a (0 beyond) and its first n s-derivatives: (n + 1, Q).

    g_a(s) = a·h10(s/a), h10 = u·(1 − u)² of the cubic Hermite basis
    (:func:`~switchsurf.polynomials.hermite_basis`).

    Parameters
    ----------
    s : ndarray, shape (Q,)
        Distance from the end section (m), s >= 0.
    a : float
        Slope decay length (m): where g_a and its slope reach zero.
    n : int
        Highest s-derivative wanted (0, 1, 2, …).

    Returns
    -------
    ndarray, shape (n + 1, Q)
        Row k is d^k g_a/ds^k (g_a in m, g_a′ dimensionless, g_a″ in 1/m);
        0 beyond s = a.
    """
    w = s / a
    return np.where(w <= 1.0, hermite_basis(w, n)[:, 1] * (a * _per_s(n, a, w.ndim)), 0.0)


class Graph:
    """A profile's spline z(y) over its node range, extended by its end tangents beyond.

    Parameters
    ----------
    pp : scipy.interpolate.PPoly
        z(y), y increasing.
    """

    def __init__(self, pp):
        self.pp = pp
        self.lo, self.hi = float(pp.x[0]), float(pp.x[-1])
        self._d = [pp]
        self._ends = np.array([[float(pp(self.lo)), float(pp(self.lo, 1))],
                               [float(pp(self.hi)), float(pp(self.hi, 1))]])

    def _derivative(self, k):
        while len(self._d) <= k:
            self._d.append(self._d[-1].derivative())
        return self._d[k]

    def jets(self, y, K):
        """z and its y-derivatives up to order K at y: (K + 1, Q). Beyond the node range the end tangent:
        z(y_end) + z′(y_end)·(y − y_end), slope z′(y_end), higher derivatives 0.

        Parameters
        ----------
        y : array_like, shape (Q,)
            Lateral positions (m), anywhere (beyond the node range the end
            tangent line).
        K : int
            Highest y-derivative wanted (0, 1, 2, …).

        Returns
        -------
        ndarray, shape (K + 1, Q)
            Row k is d^k z/dy^k at y (z in m, z′ dimensionless, z^(k) in
            1/m^(k − 1)).
        """
        y = np.asarray(y, dtype=float)
        yc = np.clip(y, self.lo, self.hi)
        out = np.stack([self._derivative(k)(yc) for k in range(K + 1)])
        for end, past in ((self.lo, y < self.lo), (self.hi, y > self.hi)):
            if np.any(past):
                z0, z1 = self._ends[0 if end == self.lo else 1]
                out[0, past] = z0 + z1 * (y[past] - end)
                if K >= 1:
                    out[1, past] = z1
                out[2:, past] = 0.0
        return out


# ------------------------------------------------------------- Taylor arithmetic
# T[q, a, b] = ∂^(a+b) f / ∂t^a ∂s^b / (a!·b!) at query q: a truncated Taylor polynomial in (t, s).

def _mul(X, Y):
    """Product of two truncated Taylor polynomials (Q, A + 1, B + 1)."""
    A, B = X.shape[1] - 1, X.shape[2] - 1
    Z = np.zeros(np.broadcast_shapes(X.shape, Y.shape))
    for a in range(A + 1):
        for b in range(B + 1):
            acc = Z[:, a, b]
            for i in range(a + 1):
                for j in range(b + 1):
                    acc += X[:, i, j] * Y[:, a - i, b - j]
    return Z


def _compose(graph, X, shift=0):
    """f(X) for f = the shift-th derivative of a :class:`Graph`, X a Taylor polynomial (Q, A + 1, B + 1)."""
    A, B = X.shape[1] - 1, X.shape[2] - 1
    K = A + B
    f = graph.jets(X[:, 0, 0], K + shift)[shift:]          # f^(k)(x0), k = 0..K
    d = X.copy()
    d[:, 0, 0] = 0.0
    # f(x0 + d) = Σ f^(k)(x0)/k!·d^k: Horner in d, the coefficients constant polynomials
    c = np.zeros((K + 1,) + X.shape)
    c[:, :, 0, 0] = f[::-1] / np.array([math.factorial(k) for k in range(K, -1, -1)], dtype=float)[:, None]
    return horner(c, d, mul=_mul)


def _taylor_t(J):
    """t-derivative jets (Q, A + 1) as a Taylor polynomial in t alone, (Q, A + 1, 1)."""
    fac = np.array([math.factorial(a) for a in range(J.shape[1])], dtype=float)
    return (J / fac)[:, :, None]


def _taylor_s(J):
    """s-derivative jets (B + 1, Q) as a Taylor polynomial in s alone, (Q, 1, B + 1)."""
    fac = np.array([math.factorial(b) for b in range(J.shape[0])], dtype=float)
    return (J.T / fac)[:, None, :]


def vertical_blend(E, P, s, L, a, side, near, far, nt, nS):
    """Local derivatives in a blend zone into an end profile (module docstring): (Q, nt + 1, nS + 1, 2).

    Parameters
    ----------
    E : ndarray, shape (Q, nt + 1, >= 2, 2)
        The inner surface's derivatives ∂^(i+j)p/∂t^i ∂S^j at the end section (j = 0, 1).
    P : ndarray, shape (Q, nt + 1, 2)
        The end profile's point and t-derivatives.
    s : ndarray, shape (Q,)
        Distance from the end section, 0 <= s < L (m).
    L, a : float
        Blend zone length and slope decay length (m), a <= L.
    side : {-1.0, 1.0}
        −1 before the first section, +1 after the last: ∂/∂S = side·∂/∂s.
    near, far : Graph
        z(y) of the end section and of the end profile.
    nt, nS : int
        Orders wanted in t and in S (each <= 2).

    Returns
    -------
    ndarray, shape (Q, nt + 1, nS + 1, 2)
        D[q, i, j] = ∂^(i+j)(y, z)/∂t^i ∂S^j at each query (m, per unit t,
        per metre of S), the S-derivatives along S (side·∂/∂s).
    """
    Ye, Ze = _taylor_t(E[:, :, 0, 0]), _taylor_t(E[:, :, 0, 1])
    ZS = _taylor_t(side * E[:, :, 1, 1])
    c = ZS - _mul(_compose(near, Ye, 1), _taylor_t(side * E[:, :, 1, 0]))   # ∂z/∂S at constant y, along s
    delta = Ze - _compose(near, Ye)
    c, delta = (_pad_s(X, nS) for X in (c, delta))
    y, H, G = _lateral_taylor(E, P, s, L, a, side, nS)
    rest = -H
    rest[:, 0, 0] += 1.0                                   # 1 − h
    z_near = _compose(near, y)
    H2 = np.zeros_like(y)
    H2[:, :1, :] = H                                       # h as a polynomial in (t, s): no t terms
    z = z_near + _mul(H2, _compose(far, y) - z_near) + _ts(delta, rest) + _ts(c, G)
    fac = _factorials(nt, nS, side)
    return np.stack([y * fac, z * fac], axis=-1)


def lateral_blend(E, P, s, L, a, side, nt, nS):
    """The lateral place y alone in a blend zone into an end profile: :func:`vertical_blend`'s y, number for number.

    What finding the point at a given y needs (the segment ends, Newton's
    steps on y(t, S) = y), without the heights and their compositions.

    Parameters
    ----------
    E : ndarray, shape (Q, nt + 1, >= 2, 2)
        The inner surface's derivatives at the end section, as for :func:`vertical_blend`.
    P : ndarray, shape (Q, nt + 1, 2)
        The end profile's point and t-derivatives.
    s : ndarray, shape (Q,)
        Distance from the end section, 0 <= s < L (m).
    L, a : float
        Blend zone length and slope decay length (m), a <= L.
    side : {-1.0, 1.0}
        −1 before the first section, +1 after the last.
    nt, nS : int
        Orders wanted in t and in S (each <= 2).

    Returns
    -------
    ndarray, shape (Q, nt + 1, nS + 1)
        ∂^(i+j)y/∂t^i ∂S^j at each query (m, per unit t, per metre of S).
    """
    return _lateral_taylor(E, P, s, L, a, side, nS)[0] * _factorials(nt, nS, side)


def _pad_s(X, nS):
    """A t-only Taylor polynomial (Q, A + 1, 1) widened with zero s-terms to (Q, A + 1, nS + 1)."""
    out = np.zeros(X.shape[:2] + (nS + 1,))
    out[:, :, :1] = X
    return out


def _ts(X, Y):
    """A t-only times an s-only Taylor polynomial: their outer product."""
    return X[:, :, :1] * Y[:, :1, :]


def _factorials(nt, nS, side):
    """i!·j!·side^j: Taylor coefficients → derivatives along S (Q broadcast)."""
    return np.array([[math.factorial(i) * math.factorial(j) * side ** j for j in range(nS + 1)]
                     for i in range(nt + 1)])


def _lateral_taylor(E, P, s, L, a, side, nS):
    """y(t, s) = y_e + y_S·g_a + (y_P − y_e)·h as a Taylor polynomial (Q, nt + 1, nS + 1), with h and g_a (Q, 1, nS + 1)."""
    Ye, YS, YP = (_pad_s(_taylor_t(X), nS) for X in (E[:, :, 0, 0], side * E[:, :, 1, 0], P[:, :, 0]))
    H = _taylor_s(smoothstep(s, L, nS))
    G = _taylor_s(slope_blend(s, a, nS))
    return Ye + _ts(YS, G) + _ts(YP - Ye, H), H, G
