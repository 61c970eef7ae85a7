"""The height of a parts-mode surface: the first root of y(S, v) = y.

Among the v segments [j, j+1] whose y-range contains y, tried in increasing
v (from the track-centre side), the first root of y(S, v) = y counts, and
z(S, v) there is the height (CONTACT's rule). Each segment at fixed S is a
cubic in u = v − j; its y-range over a patch [S_i, S_i+1] × [j, j+1] is
bounded by the Bernstein coefficients of its columns' cubics in S and its
four B-spline coefficients (convex hulls). An index of 1 mm bins in y lists,
per S piece, the segments whose bounds meet each bin, in increasing v
(:func:`height_index`); sign changes are looked for on four sub-intervals of
each candidate, and the first is refined by safeguarded Newton–bisection to
1e-12 in u. Two roots closer than a quarter segment (≈ 0.12 mm) can be
missed — only at a vertical tangent.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .build import UNIFORM, uniform_weights

__all__ = ["HeightIndex", "height_index", "patch_bounds", "solve_v"]


@dataclass(frozen=True)
class HeightIndex:
    """Where to look for roots: per S piece, the v segments meeting each y bin.

    Attributes
    ----------
    lo, hi : ndarray, shape (K, N − 1)
        Bounds of y over each patch (m); ±inf where undefined.
    table : ndarray of int, shape (K, n_bins, n_candidates)
        Segments j whose bounds meet each bin, sorted in v, −1 padded.
    y0, width : float
        First bin's lower edge and the bin width (m).
    """

    lo: np.ndarray
    hi: np.ndarray
    table: np.ndarray
    y0: float
    width: float


def patch_bounds(patch):
    """Bounds of y over each patch [knots_i, knots_i+1] × [v_j, v_j+1]: (lo, hi), shape (K, N − 1).

    Each column's cubic in S is bounded on its piece by its Bernstein
    coefficients, and the patch by its four columns (convex hulls); +inf and
    −inf where the patch is undefined.
    """
    a = patch.A[..., 0]                                  # (K, M, 4) highest power first
    h = np.diff(patch.knots)[:, None]
    a3, a2, a1, a0 = (a[..., p] for p in range(4))
    bern = np.stack([a0, a0 + a1 * h / 3, a0 + 2 * a1 * h / 3 + a2 * h * h / 3,
                     a0 + a1 * h + a2 * h * h + a3 * h ** 3], axis=-1)
    with np.errstate(invalid="ignore"):
        cmin, cmax = bern.min(axis=-1), bern.max(axis=-1)
    nj = patch.n_points - 1
    lo = np.min(np.stack([cmin[:, r:r + nj] for r in range(4)]), axis=0)
    hi = np.max(np.stack([cmax[:, r:r + nj] for r in range(4)]), axis=0)
    d = patch.defined
    ok = d[:, :nj] & d[:, 1:nj + 1] & d[:, 2:nj + 2] & d[:, 3:nj + 3]
    return np.where(ok, lo, np.inf), np.where(ok, hi, -np.inf)


def height_index(patch, width=1e-3):
    """The :class:`HeightIndex` of a patch: its bounds and the segments meeting each y bin."""
    lo, hi = patch_bounds(patch)
    fin = np.isfinite(lo)
    if not np.any(fin):
        return HeightIndex(lo, hi, np.full((lo.shape[0], 1, 1), -1), 0.0, width)
    y0 = float(np.min(lo[fin]))
    nb = int(np.floor((np.max(hi[fin]) - y0) / width)) + 1
    b0 = np.where(fin, np.floor((lo - y0) / width), 0).astype(int)
    b1 = np.where(fin, np.floor((hi - y0) / width), -1).astype(int)
    count = np.zeros((lo.shape[0], nb + 1), dtype=int)
    ii, jj = np.nonzero(fin)
    np.add.at(count, (ii, b0[ii, jj]), 1)
    np.add.at(count, (ii, b1[ii, jj] + 1), -1)
    per_bin = np.cumsum(count, axis=1)[:, :nb]
    K = max(int(per_bin.max()), 1)
    table = np.full((lo.shape[0], nb, K), -1)
    for i in range(lo.shape[0]):
        js = np.flatnonzero(fin[i])
        span = b1[i, js] - b0[i, js] + 1
        rep_j = np.repeat(js, span)
        rep_b = np.repeat(b0[i, js], span) + (np.arange(span.sum()) - np.repeat(np.cumsum(span) - span, span))
        order = np.lexsort((rep_j, rep_b))
        rep_j, rep_b = rep_j[order], rep_b[order]
        start = np.searchsorted(rep_b, np.arange(nb))
        slot = np.arange(rep_b.size) - start[rep_b]
        table[i, rep_b, slot] = rep_j
    return HeightIndex(lo, hi, table, y0, width)


def solve_v(patch, index, S, y, *, chunk=2048):
    """v of the surface point at lateral position y: the first root of y(S, v) = y in increasing v.

    Parameters
    ----------
    patch : PartsPatch
    index : HeightIndex
        :func:`height_index` of the patch.
    S, y : ndarray, shape (Q,)
        Track positions (within the patch's knots) and lateral coordinates (m).
    chunk : int
        Queries handled at a time (memory ~ chunk × candidates × 160 bytes).

    Returns
    -------
    ndarray, shape (Q,)
        v (real); NaN where no present part covers y.
    """
    i, sig = patch.locate_S(S)
    out = _solve(patch, index, i, sig, y, chunk)
    # at a knot the piece to the left may hold parts the one to the right lacks (where a part ends)
    again = np.isnan(out) & (sig == 0) & (i > 0)
    if np.any(again):
        left = i[again] - 1
        out[again] = _solve(patch, index, left, patch.knots[left + 1] - patch.knots[left], y[again], chunk)
    return out


def _solve(patch, index, i_all, sig_all, y, chunk):
    """:func:`solve_v` on the pieces ``i_all`` at local positions ``sig_all``."""
    out = np.full(y.size, np.nan)
    lo_b, hi_b, table, y0, width = index.lo, index.hi, index.table, index.y0, index.width
    nb = table.shape[1]
    sub = np.linspace(0.0, 1.0, 5)
    Wsub = uniform_weights(sub)                         # (5, 4)
    for c0 in range(0, y.size, chunk):
        sl = slice(c0, c0 + chunk)
        i, sig, yq = i_all[sl], sig_all[sl], y[sl]
        with np.errstate(invalid="ignore"):
            bq = np.floor((yq - y0) / width)
        inrange = (bq >= 0) & (bq < nb)
        bq = np.where(inrange, bq, 0).astype(int)
        cj = table[i, bq]                                 # (q, K) candidate segments, -1 = none
        jc = np.maximum(cj, 0)
        cand = (cj >= 0) & inrange[:, None] & (lo_b[i[:, None], jc] <= yq[:, None]) \
            & (hi_b[i[:, None], jc] >= yq[:, None])
        qq, kk = np.nonzero(cand)
        if qq.size == 0:
            continue
        jj = cj[qq, kk]
        cols = jj[:, None] + np.arange(4)
        a = patch.A[i[qq, None], cols, :, 0]              # (nc, 4 cols, 4 powers)
        s = sig[qq, None]
        cwin = ((a[..., 0] * s + a[..., 1]) * s + a[..., 2]) * s + a[..., 3]   # (nc, 4)
        f = cwin @ Wsub.T - yq[qq, None]                  # (nc, 5) values at sub-points
        f[np.abs(f) < 1e-15] = 0.0                        # a root at a segment end counts once found
        sgn = f[:, :-1] * f[:, 1:] <= 0                   # sign change (or zero) per sub-interval
        has = np.any(sgn, axis=1)
        first_sub = np.argmax(sgn, axis=1)
        # candidates come sorted by query, then by v (the table is), so the
        # first candidate with a sign change is each query's first root
        sel = np.flatnonzero(has)
        qs = qq[sel]
        sel = sel[np.r_[True, qs[1:] != qs[:-1]]] if sel.size else sel
        if sel.size == 0:
            continue
        q, j, b = qq[sel], jj[sel], first_sub[sel]
        poly = cwin[sel] @ UNIFORM                       # (r, 4) power coefficients in u
        poly[:, 0] -= yq[q]
        u = _first_root(poly, sub[b], sub[b + 1], f[sel, b])
        out[c0 + q] = j + u
    return out


def _first_root(poly, lo, hi, flo):
    """Root in [lo, hi] of the cubics ``poly`` (r, 4; powers u^0..u^3) by safeguarded Newton–bisection."""
    fhi = ((poly[:, 3] * hi + poly[:, 2]) * hi + poly[:, 1]) * hi + poly[:, 0]
    with np.errstate(divide="ignore", invalid="ignore"):
        u = lo - flo * (hi - lo) / (fhi - flo)          # regula falsi start
    u = np.where(np.isfinite(u) & (u >= lo) & (u <= hi), u, 0.5 * (lo + hi))
    for _ in range(40):
        fu = ((poly[:, 3] * u + poly[:, 2]) * u + poly[:, 1]) * u + poly[:, 0]
        left = np.sign(fu) == np.sign(flo)
        lo = np.where(left, u, lo)
        flo = np.where(left, fu, flo)
        hi = np.where(left, hi, u)
        du = (3 * poly[:, 3] * u + 2 * poly[:, 2]) * u + poly[:, 1]
        with np.errstate(divide="ignore", invalid="ignore"):
            un = u - fu / du
        bad = ~((un > lo) & (un < hi)) | ~np.isfinite(un)
        un = np.where(bad, 0.5 * (lo + hi), un)
        done = np.all(np.abs(un - u) < 1e-12)
        u = un
        if done:
            break
    return u
