"""Fast exact evaluation kernels of the switch surface (thesis ch. 3.3).

Everything here works on flat arrays of queries (segment ``j``, parameter
``t``, position ``S``) and returns *local* derivatives in the track frame,

    D[q, a, b, c] = ∂^(a+b) p_c / ∂t^a ∂S^b  at query q,   p = (y, z),

for a ≤ ``nt`` and b ≤ ``nS``. :mod:`switchsurf.surfaces.thesis` turns them into
global points, tangents, normals and curvatures. Three exact evaluators:

- :class:`TensorPatch` — longitudinal scheme linear in its data and
  y-linear parameterisation. Then z_k(y_k(t)) is a polynomial in t between
  the union of all sections' profile knots mapped to t, and the local point
  Σ_k L_k(S)·C_k(t) is one polynomial in (t, S) on each cell of that union
  grid times the section grid: a tensor-product piecewise polynomial. It is
  built once (Taylor re-expansion of every profile piece, then one
  contraction with the cardinal functions) and evaluated in O(1) per query,
  like a B-spline surface.
- :func:`cardinal_local` — longitudinal scheme linear in its data, any
  parameterisation: Σ_k L_k^(b)(S)·C_k^(a)(t) with the section nodes C_k(t)
  evaluated for every section at once (:class:`SectionStack`).
- :func:`hermite_local` — PCHIP, Akima and makima, which are *not* linear in
  their data. Each is a cubic Hermite interpolant whose node slopes are
  formulas in the node values; those formulas (scipy's, reproduced exactly)
  are evaluated per query, carrying first and second t-derivatives through
  them by forward differentiation (a 2-jet). Exact, and honest about the
  non-linearity: where a slope formula switches branch (a sign change of the
  data differences, Akima's flat-stretch cutoff) the surface is only
  piecewise smooth in t, as the scheme itself is.
"""

from __future__ import annotations

import numpy as np

from ..polynomials import hermite_basis, horner, horner_derivs, polyder, taylor_shift
from ..splines import ppoly_jets

__all__ = [
    "SectionStack",
    "TensorPatch",
    "cardinal_local",
    "hermite_local",
    "hermite_slopes",
]


# ------------------------------------------------------------ section stack
class SectionStack:
    """All sections' profile splines z_k(y), stacked for joint evaluation.

    Parameters
    ----------
    pps : list of scipy.interpolate.PPoly
        z_k(y) of each section (y increasing), any orders.
    ends : ndarray, shape (n, m, 2)
        (y_start, y_end) of every section's segments (m), from
        ``ProfileSection.segment_ends``.
    parameterisation : {"y-linear", "arc-length"}

    Notes
    -----
    Coefficients are padded to one order and concatenated, so every section
    is evaluated by one gather and one Horner pass; the interval search runs
    once per section (a loop over sections, never over queries).
    """

    def __init__(self, pps, ends, parameterisation="y-linear"):
        self.n = len(pps)
        self.order = max(p.c.shape[0] for p in pps)
        self.knots = [np.asarray(p.x, dtype=float) for p in pps]
        blocks = []
        for p in pps:
            c = np.asarray(p.c, dtype=float)
            pad = np.zeros((self.order - c.shape[0], c.shape[1]))
            blocks.append(np.concatenate([pad, c]).T)          # (pieces, P)
        sizes = [b.shape[0] for b in blocks]
        self.offsets = np.concatenate([[0], np.cumsum(sizes)[:-1]]).astype(np.intp)
        self.coef = np.concatenate(blocks)                     # (total, P)
        self.left = np.concatenate([k[:-1] for k in self.knots])
        self.ends = np.asarray(ends, dtype=float)
        self.parameterisation = parameterisation
        if parameterisation == "arc-length":
            self._prepare_arc_length()

    def _pieces(self, y):
        """Index of the piece of each section's spline that holds y[k, q], within the section.

        scipy's convention: y in [x_i, x_i+1) is in piece i, and the end
        pieces extend outwards. Returns ndarray of intp, shape (n, Q).
        """
        idx = np.empty(y.shape, dtype=np.intp)
        for k, x in enumerate(self.knots):
            idx[k] = np.clip(np.searchsorted(x, y[k], side="right") - 1, 0, x.size - 2)
        return idx

    # z_k(y) and its y-derivatives for every section
    def z(self, y, nu):
        """z_k and its y-derivatives at y[k, q].

        Parameters
        ----------
        y : ndarray, shape (n, Q)
        nu : int

        Returns
        -------
        ndarray, shape (nu + 1, n, Q)
        """
        idx = self._pieces(y) + self.offsets[:, None]
        c = np.moveaxis(self.coef[idx], -1, 0)                 # (P, n, Q)
        return horner_derivs(c, y - self.left[idx], nu)

    # --------------------------------------------------------- arc length
    _GL = np.polynomial.legendre.leggauss(16)

    def _piece_arc(self, piece, y):
        """Arc length from the left knot of ``piece`` to ``y`` (Gauss–Legendre)."""
        xg, wg = self._GL
        x0 = self.left[piece]
        half = 0.5 * (y - x0)
        u = half[..., None] * (xg + 1.0)                       # (..., G)
        c = np.moveaxis(self.coef[piece], -1, 0)[..., None]    # (P, ..., 1)
        dz = horner(polyder(c), u)
        return half * np.sum(wg * np.sqrt(1.0 + dz * dz), axis=-1)

    def _prepare_arc_length(self):
        # cumulative arc length at each section's knots
        self.cum = np.zeros(self.coef.shape[0] + self.n)
        self.cum_off = np.zeros(self.n, dtype=np.intp)
        pos = 0
        for k, x in enumerate(self.knots):
            pieces = self.offsets[k] + np.arange(x.size - 1)
            arcs = self._piece_arc(pieces, x[1:])
            self.cum_off[k] = pos
            self.cum[pos : pos + x.size] = np.concatenate([[0.0], np.cumsum(arcs)])
            pos += x.size
        self.seg_arc = self.arc(self.ends.reshape(self.n, -1)).reshape(self.ends.shape)

    def arc(self, y):
        """Arc length Σ_k(y) of each section from its first knot, y shape (n, Q).

        Parameters
        ----------
        y : ndarray, shape (n, Q)
            Lateral positions (m), row k on section k.

        Returns
        -------
        ndarray, shape (n, Q)
            Arc length (m) of z_k from the section's first knot to y[k, q],
            by 16-point Gauss–Legendre quadrature on the piece holding it.
        """
        out = np.empty(y.shape)
        idx = self._pieces(y)
        for k, i in enumerate(idx):                           # per section: keeps the quadrature small
            out[k] = self.cum[self.cum_off[k] + i] + self._piece_arc(self.offsets[k] + i, y[k])
        return out

    def nodes(self, seg, t, nt):
        """Section nodes C_k(t) = (y_k(t), z_k(t)) and their t-derivatives.

        Thesis §3.3: y_k(t) = (1 − t)·y_start + t·y_end (``"y-linear"``), or y
        such that the arc length from y_start is t times the segment's
        (``"arc-length"``); z_k(t) = z_k(y_k(t)).

        Parameters
        ----------
        seg, t : ndarray, shape (Q,)
        nt : int, at most 2

        Returns
        -------
        ndarray, shape (nt + 1, n, Q, 2)
        """
        a = self.ends[:, seg, 0]                               # (n, Q)
        b = self.ends[:, seg, 1]
        out = np.zeros((nt + 1, self.n, t.size, 2))
        if self.parameterisation == "y-linear":
            y = a + t * (b - a)
            zd = self.z(y, nt)
            out[0, ..., 0] = y
            out[0, ..., 1] = zd[0]
            if nt >= 1:
                yt = b - a
                out[1, ..., 0] = yt
                out[1, ..., 1] = zd[1] * yt
            if nt >= 2:
                out[2, ..., 1] = zd[2] * yt * yt
            return out
        sa = self.seg_arc[:, seg, 0]
        sb = self.seg_arc[:, seg, 1]
        target = sa + t * (sb - sa)
        lo, hi = np.minimum(a, b), np.maximum(a, b)
        y = a + t * (b - a)
        for _ in range(60):
            dz = self.z(y, 1)[1]
            step = (self.arc(y) - target) / np.sqrt(1.0 + dz * dz)
            y_new = np.clip(y - step, lo, hi)
            done = np.all(np.abs(y_new - y) <= 1e-15)
            y = y_new
            if done:
                break
        zd = self.z(y, 2)
        out[0, ..., 0] = y
        out[0, ..., 1] = zd[0]
        if nt >= 1:
            g = 1.0 + zd[1] ** 2
            yt = (sb - sa) / np.sqrt(g)
            out[1, ..., 0] = yt
            out[1, ..., 1] = zd[1] * yt
        if nt >= 2:
            ytt = -yt * yt * zd[1] * zd[2] / g
            out[2, ..., 0] = ytt
            out[2, ..., 1] = zd[2] * yt * yt + zd[1] * ytt
        return out


# ------------------------------------------------------------ tensor patch
class TensorPatch:
    """Exact tensor-product piecewise polynomial of a linear scheme, y-linear.

    For segment j, the t-grid T_j is the union of {0, 1} and every section's
    profile knots mapped to t by t = (y − y_start)/(y_end − y_start). On a
    T_j interval each z_k(y_k(t)) is a single polynomial piece of z_k,
    re-expanded in (t − T_i); the cardinal functions L_k(S) are polynomials
    on each section interval, so Σ_k L_k(S)·z_k(t) is a polynomial of degree
    (deg z, deg L) on every (t, S) cell. y(t, S) = Y_a(S) + t·Y_d(S) with
    Y_a = Σ L_k·y_start,k and Y_d = Σ L_k·(y_end,k − y_start,k).

    Parameters
    ----------
    stack : SectionStack
    cardinal : scipy.interpolate.PPoly
        L_k(S) for all k, ``c`` of shape (R, n − 1, n).
    """

    def __init__(self, stack, cardinal):
        self.S_knots = np.asarray(cardinal.x, dtype=float)
        Lc = np.asarray(cardinal.c, dtype=float)                # (R, nS, n)
        self.R = Lc.shape[0]
        self.nS = Lc.shape[1]
        P = stack.order
        self.P = P
        m = stack.ends.shape[1]
        t_knots, blocks = [], []
        for j in range(m):
            a, b = stack.ends[:, j, 0], stack.ends[:, j, 1]
            taus = [np.array([0.0, 1.0])]
            for k, x in enumerate(stack.knots):
                tau = (x - a[k]) / (b[k] - a[k])
                taus.append(tau[(tau > 0.0) & (tau < 1.0)])
            T = np.unique(np.concatenate(taus))
            T0, Tm = T[:-1], 0.5 * (T[:-1] + T[1:])
            width = b - a
            y0 = a[:, None] + T0[None, :] * width[:, None]      # (n, U)
            ym = a[:, None] + Tm[None, :] * width[:, None]
            idx = stack._pieces(ym) + stack.offsets[:, None]
            c = np.moveaxis(stack.coef[idx], -1, 0)             # (P, n, U)
            # the piece re-expanded at y0, then y − y0 = width·(t − T_i): coefficient of (t − T_i)^r
            # is z^(r)(y0)/r!·width^r; stored descending
            Zc = taylor_shift(c, y0 - stack.left[idx]) * width[:, None] ** np.arange(P - 1, -1, -1)[:, None, None]
            # C[u, s, r, p] = Σ_k Lc[r, s, k] Zc[p, k, u]
            blocks.append(np.einsum("rsk,pku->usrp", Lc, Zc, optimize=True))
            t_knots.append(T)
        self.t_knots = t_knots
        sizes = [T.size - 1 for T in t_knots]
        # layout (P, R, cells): a gather yields contiguous (P, R, Q) blocks for Horner
        self.coef = np.ascontiguousarray(
            np.concatenate([blk.reshape(-1, self.R, P) for blk in blocks]).transpose(2, 1, 0))
        # one sorted key array over all segments: t + 2j (see evaluate)
        self._keys = np.concatenate([T[:-1] + 2.0 * j for j, T in enumerate(t_knots)])
        self._t_left = np.concatenate([T[:-1] for T in t_knots])
        self._first = np.concatenate([[0], np.cumsum(sizes)[:-1]]).astype(np.intp)
        self._last = self._first + np.asarray(sizes) - 1
        ya = stack.ends[:, :, 0]
        yd = stack.ends[:, :, 1] - stack.ends[:, :, 0]
        self.m = m
        # (2, R, nS·m): Y_a and Y_d of every (S-interval, segment)
        self.ycoef = np.ascontiguousarray(
            np.einsum("rsk,kjw->wrsj", Lc, np.stack([ya, yd], axis=-1)).reshape(2, self.R, -1))
        # the same, one contiguous row (R, 2, m) per S-interval: all segments' boundary curves by one gather
        self._yrows = np.ascontiguousarray(self.ycoef.reshape(2, self.R, self.nS, m).transpose(2, 1, 0, 3))

    def _S_interval(self, S):
        """Index of the S-interval (section interval) of each S, and the offset into it."""
        iS = np.clip(np.searchsorted(self.S_knots, S, side="right") - 1, 0, self.nS - 1)
        return iS, S - self.S_knots[iS]

    def S_intervals(self, S):
        """The S-interval (section interval) of each flat S: ndarray of intp, shape (Q,).

        What :meth:`ends`, :meth:`locate` and :meth:`evaluate` take as ``iS``:
        a caller that asks several of them at the same S finds it once.

        Parameters
        ----------
        S : ndarray, shape (Q,)
            Track positions (m), flat, between the first and last section.

        Returns
        -------
        ndarray of intp, shape (Q,)
            Index i of the section interval [S_i, S_i+1] holding each S
            (the end intervals take S at the ends).
        """
        return self._S_interval(S)[0]

    def ends(self, S, iS=None):
        """y (m) at t = 0 and t = 1 of every segment at flat S within the sections: (2, Q, m).

        The boundary curves Y_a(S) and Y_a(S) + Y_d(S), by the Horner steps :meth:`evaluate`
        takes for y at t = 0 and 1 (so the same numbers). ``iS``: the S-intervals, when known.

        Parameters
        ----------
        S : ndarray, shape (Q,)
            Track positions (m), flat, between the first and last section.
        iS : ndarray of intp, shape (Q,), optional
            The S-intervals of the queries (:meth:`S_intervals`), when the
            caller knows them; found here otherwise.

        Returns
        -------
        ndarray, shape (2, Q, m)
            [0]: y (m) at t = 0 of each of the m segments, [1]: y at t = 1.
        """
        if iS is None:
            iS, dv = self._S_interval(S)
        else:
            dv = S - self.S_knots[iS]
        Y = horner(self._yrows[iS].transpose(1, 0, 2, 3), dv[:, None, None])   # (Q, 2, m)
        return np.stack([Y[:, 0], Y[:, 0] + Y[:, 1]])

    def locate(self, S, y, iS=None):
        """Segment and t at flat (S, y) within the sections, in closed form.

        y(t, S) = Y_a(S) + t·Y_d(S) is linear in t, so within a segment whose
        boundary curves enclose y, t = (y − Y_a)/Y_d exactly. Where several
        segments enclose y (a shared boundary, or segments overlapping in y)
        the one whose surface is highest there wins, the later segment on a tie;
        seg = −1 and t = NaN where none does.

        Parameters
        ----------
        S : ndarray, shape (Q,)
            Track positions (m), flat, between the first and last section.
        y : ndarray, shape (Q,)
            Lateral positions (m) in the track frame.
        iS : ndarray of intp, shape (Q,), optional
            The S-intervals of the queries (:meth:`S_intervals`), when the
            caller knows them; found here otherwise.

        Returns
        -------
        seg : ndarray of intp, shape (Q,)
            The segment covering y at S, −1 where none does.
        t : ndarray, shape (Q,)
            Its place in [0, 1] with y(t, S) = y; NaN where seg is −1.
        """
        if iS is None:
            iS = self._S_interval(S)[0]
        y0, y1 = self.ends(S, iS)                                              # (Q, m) each
        yq = y[:, None]
        inside = (yq >= np.minimum(y0, y1)) & (yq <= np.maximum(y0, y1))
        width = y1 - y0
        with np.errstate(invalid="ignore"):
            t_all = np.clip(np.where(width != 0, (yq - y0) / np.where(width != 0, width, 1.0), 0.0), 0.0, 1.0)
        count = inside.sum(axis=1)
        seg = np.argmax(inside, axis=1)
        multi = np.flatnonzero(count > 1)
        if multi.size:
            q, j = np.nonzero(inside[multi])
            z = np.full((multi.size, self.m), -np.inf)
            z[q, j] = self.evaluate(j, t_all[multi[q], j], S[multi[q]], 0, 0, iS=iS[multi[q]])[:, 0, 0, 1]
            seg[multi] = self.m - 1 - np.argmax(z[:, ::-1], axis=1)          # the last of the highest
        t = np.take_along_axis(t_all, seg[:, None], axis=1)[:, 0]
        none = count == 0
        seg[none], t[none] = -1, np.nan
        return seg, t

    @property
    def n_coefficients(self):
        """Number of stored polynomial coefficients of z (for size comparisons)."""
        return self.coef.size

    def evaluate(self, seg, t, S, nt, nS, iS=None, lateral=False):
        """Local derivatives D[q, a, b, c] for a ≤ nt, b ≤ nS (see module doc); ``iS``: the
        S-intervals of the queries, when known; ``lateral``: y alone (z NaN).

        The t-interval is found by one search in the keys t + 2j of all
        segments; floating-point rounding of t + 2j is monotone, so a query
        can only land in the neighbouring cell when it is within 4e-16 of a
        knot, where the neighbouring polynomial agrees to rounding.

        Parameters
        ----------
        seg : ndarray of int, shape (Q,)
            Segment of each query, 0 .. m − 1.
        t : ndarray, shape (Q,)
            Place within the segment, in [0, 1].
        S : ndarray, shape (Q,)
            Track positions (m), flat, between the first and last section.
        nt, nS : int
            Highest derivative orders in t and in S (each at most the
            patch's degree; 0, 1 or 2 in use).
        iS : ndarray of intp, shape (Q,), optional
            The S-intervals of the queries (:meth:`S_intervals`), when the
            caller knows them; found here otherwise.
        lateral : bool
            Only y is wanted (finding the point at a given y): z is left NaN
            and its coefficients are not gathered; y is the same number.

        Returns
        -------
        ndarray, shape (Q, nt + 1, nS + 1, 2)
            D[q, a, b] = ∂^(a+b)(y, z)/∂t^a ∂S^b (m, per unit t, per metre of S).
        """
        if iS is None:
            iS = self._S_interval(S)[0]
        dv = S - self.S_knots[iS]
        out = np.empty((nt + 1, nS + 1, 2, t.size))
        if lateral:
            out[:, :, 1] = np.nan
        else:
            pos = np.searchsorted(self._keys, t + 2.0 * seg, side="right") - 1
            pos = np.clip(pos, self._first[seg], self._last[seg])
            cell = pos * self.nS + iS
            C = self.coef[:, :, cell]                                 # (P, R, Q)
            du = t - self._t_left[pos]
            # Horner in S (over r) for every t-power, then in t (over p)
            CS = horner_derivs(C.transpose(1, 0, 2), dv, nS)         # (nS+1, P, Q)
            out[:, :, 1] = horner_derivs(CS.transpose(1, 0, 2), du, nt)   # (nt+1, nS+1, Q)
        Y = horner_derivs(self.ycoef[:, :, iS * self.m + seg].transpose(1, 0, 2), dv, nS)  # (nS+1, 2, Q)
        out[0, :, 0] = Y[:, 0] + t * Y[:, 1]
        if nt >= 1:
            out[1, :, 0] = Y[:, 1]
        if nt >= 2:
            out[2:, :, 0] = 0.0
        return out.transpose(3, 0, 1, 2)


# ------------------------------------------------------- cardinal evaluation
def cardinal_local(stack, cardinal, seg, t, S, nt, nS):
    """Σ_k L_k^(b)(S) · C_k^(a)(t): exact for schemes linear in their data.

    Parameters
    ----------
    stack : SectionStack
        The sections' profile splines, which give the nodes C_k(t).
    cardinal : scipy.interpolate.PPoly
        The cardinal functions L_k(S) of the longitudinal scheme, one per
        section (``c`` of shape (R, n − 1, n)).
    seg : ndarray of int, shape (Q,)
        Segment of each query, 0 .. m − 1, checked.
    t : ndarray, shape (Q,)
        Place within the segment, in [0, 1].
    S : ndarray, shape (Q,)
        Track positions (m), between the first and last section.
    nt, nS : int
        Highest derivative orders in t and in S (each 0, 1 or 2).

    Returns
    -------
    ndarray, shape (Q, nt + 1, nS + 1, 2)
        D[q, a, b] = ∂^(a+b)(y, z)/∂t^a ∂S^b (m, per unit t, per metre of S).
    """
    C = stack.nodes(seg, t, nt)                    # (nt+1, n, Q, 2)
    L = ppoly_jets(cardinal, S, nS)                # (Q, nS+1, n)
    return np.einsum("qbk,akqc->qabc", L, C)


# ----------------------------------------------------- Hermite (non-linear)
# A 2-jet is an array whose axis 0 holds (value, d/dt, d²/dt²).
def _jmul(a, b):
    return np.stack([a[0] * b[0], a[1] * b[0] + a[0] * b[1], a[2] * b[0] + 2 * a[1] * b[1] + a[0] * b[2]])


def _jdiv(a, b):
    q0 = a[0] / b[0]
    q1 = (a[1] - q0 * b[1]) / b[0]
    q2 = (a[2] - 2 * q1 * b[1] - q0 * b[2]) / b[0]
    return np.stack([q0, q1, q2])


def _jrecip(b):
    return _jdiv(np.stack([np.ones_like(b[0]), np.zeros_like(b[0]), np.zeros_like(b[0])]), b)


def _jabs(a):
    return np.sign(a[0]) * a


def _pad_jet(J):
    """Extend a jet with fewer orders to the full (value, d1, d2) with zeros."""
    if J.shape[0] == 3:
        return J
    return np.concatenate([J, np.zeros((3 - J.shape[0],) + J.shape[1:])])


def _pchip_edge(h0, h1, m0, m1):
    d = (((2 * h0 + h1) * m0) - h0 * m1) / (h0 + h1)
    mask = np.sign(d[0]) != np.sign(m0[0])
    mask2 = (np.sign(m0[0]) != np.sign(m1[0])) & (np.abs(d[0]) > 3.0 * np.abs(m0[0]))
    mmm = ~mask & mask2
    d = np.where(mask, 0.0, d)
    return np.where(mmm, 3.0 * m0, d)


def hermite_slopes(kind, x, J):
    """Node slopes of scipy's PCHIP / Akima / makima as 2-jets in t.

    Parameters
    ----------
    kind : {"pchip", "akima", "makima"}
    x : ndarray, shape (n,)
        Node abscissae S_k.
    J : ndarray, shape (3, n, ...)
        Node values as 2-jets (value, d/dt, d²/dt²).

    Returns
    -------
    ndarray, shape (3, n, ...)
        Slopes dp/dS at the nodes, as 2-jets; the same formulas as
        ``scipy.interpolate.PchipInterpolator._find_derivatives`` and
        ``Akima1DInterpolator.__init__``, branch for branch.
    """
    n = x.size
    extra = (None,) * (J.ndim - 2)
    h = np.diff(x)[(slice(None),) + extra]                 # (n-1, 1...)
    m = (J[:, 1:] - J[:, :-1]) / h                          # (3, n-1, ...)
    if n == 2:
        return np.stack([m[:, 0], m[:, 0]], axis=1)
    if kind == "pchip":
        hk = h
        smk = np.sign(m[0])
        cond = (smk[1:] != smk[:-1]) | (m[0, 1:] == 0) | (m[0, :-1] == 0)
        w1 = 2 * hk[1:] + hk[:-1]
        w2 = hk[1:] + 2 * hk[:-1]
        safe = np.where(m[0] == 0, 1.0, m)                  # 1/0 only where discarded
        whmean = (w1 * _jrecip(safe[:, :-1]) + w2 * _jrecip(safe[:, 1:])) / (w1 + w2)
        inner = np.where(cond, 0.0, _jrecip(np.where(cond, 1.0, whmean)))
        d0 = _pchip_edge(hk[0], hk[1], m[:, 0], m[:, 1])
        d1 = _pchip_edge(hk[-1], hk[-2], m[:, -1], m[:, -2])
        return np.concatenate([d0[:, None], inner, d1[:, None]], axis=1)
    # Akima / makima: slopes extended by two on each side
    mm = np.empty((3, n + 3) + J.shape[2:])
    mm[:, 2:-2] = m
    mm[:, 1] = 2.0 * mm[:, 2] - mm[:, 3]
    mm[:, 0] = 2.0 * mm[:, 1] - mm[:, 2]
    mm[:, -2] = 2.0 * mm[:, -3] - mm[:, -4]
    mm[:, -1] = 2.0 * mm[:, -2] - mm[:, -3]
    fill = 0.5 * (mm[:, 3:] + mm[:, :-3])
    dm = _jabs(mm[:, 1:] - mm[:, :-1])
    if kind == "makima":
        pm = _jabs(mm[:, 1:] + mm[:, :-1])
        f1 = dm[:, 2:] + 0.5 * pm[:, 2:]
        f2 = dm[:, :-2] + 0.5 * pm[:, :-2]
    else:
        f1 = dm[:, 2:]
        f2 = dm[:, :-2]
    f12 = f1 + f2
    # scipy compares with the largest f12 of the whole fit (one column here)
    ok = f12[0] > 1e-9 * np.max(f12[0], axis=0, keepdims=True)
    safe = np.where(ok, f12, 1.0)
    slope = mm[:, 1:-2] + _jmul(_jdiv(f2, safe), mm[:, 2:-1] - mm[:, 1:-2])
    return np.where(ok, slope, fill)


def hermite_local(kind, stack, S_nodes, seg, t, S, nt, nS):
    """Local derivatives of the non-linear schemes, per query (see module doc).

    The cubic Hermite form on the interval [S_i, S_i+1] containing S:
    p = h00·C_i + h·h10·m_i + h01·C_i+1 + h·h11·m_i+1 with u = (S − S_i)/h.

    Parameters
    ----------
    kind : {"pchip", "akima", "makima"}
        The longitudinal scheme, whose node slopes :func:`hermite_slopes` gives.
    stack : SectionStack
        The sections' profile splines, which give the nodes C_k(t).
    S_nodes : ndarray, shape (n,), increasing
        Positions of the sections (m).
    seg : ndarray of int, shape (Q,)
        Segment of each query, 0 .. m − 1, checked.
    t : ndarray, shape (Q,)
        Place within the segment, in [0, 1].
    S : ndarray, shape (Q,)
        Track positions (m), between the first and last section.
    nt, nS : int
        Highest derivative orders in t and in S (each 0, 1 or 2).

    Returns
    -------
    ndarray, shape (Q, nt + 1, nS + 1, 2)
        D[q, a, b] = ∂^(a+b)(y, z)/∂t^a ∂S^b (m, per unit t, per metre of S).
    """
    C = _pad_jet(stack.nodes(seg, t, min(nt, 2)))          # (3, n, Q, 2)
    M = hermite_slopes(kind, S_nodes, C)                   # (3, n, Q, 2)
    Q = t.size
    i = np.clip(np.searchsorted(S_nodes, S, side="right") - 1, 0, S_nodes.size - 2)
    h = S_nodes[i + 1] - S_nodes[i]
    u = (S - S_nodes[i]) / h
    q = np.arange(Q)
    c0, c1 = C[:, i, q], C[:, i + 1, q]                    # (3, Q, 2)
    m0, m1 = M[:, i, q] * h[:, None], M[:, i + 1, q] * h[:, None]
    node = np.stack([c0, m0, c1, m1], axis=-1)             # (3, Q, 2, 4): the jets h00..h11 multiply
    B = hermite_basis(u, nS)                               # (nS+1, 4, Q)
    scale = h[:, None] ** -np.arange(nS + 1)               # (Q, nS+1)
    return np.einsum("aqck,bkq->qabc", node[: nt + 1], B) * scale[:, None, :, None]
