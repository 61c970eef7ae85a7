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
    start : ndarray of int, shape (K, n_bins + 1)
        For piece i and bin b, the candidates are ``segments[start[i, b]:start[i, b + 1]]``
        (compressed rows; the segments of a bin sorted in v).
    segments : ndarray of int
        The candidate segments j, bin after bin, piece after piece.
    y0, width : float
        First bin's lower edge and the bin width (m).
    windows : ndarray, shape (K, N − 1, 4, 4)
        For piece i and segment j, the y power coefficients (highest first, in
        σ) of the four columns j … j + 3 that make the segment, side by side
        in memory (one gather per candidate).
    """

    lo: np.ndarray
    hi: np.ndarray
    start: np.ndarray
    segments: np.ndarray
    y0: float
    width: float
    windows: np.ndarray

    @property
    def n_bins(self):
        return self.start.shape[1] - 1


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
    K = lo.shape[0]
    nj = patch.n_points - 1
    Ay = patch.A[..., 0]                                       # (K, M, 4)
    windows = np.ascontiguousarray(np.stack([Ay[:, r:r + nj] for r in range(4)], axis=2))   # (K, nj, 4, 4)
    fin = np.isfinite(lo)
    if not np.any(fin):
        return HeightIndex(lo, hi, np.zeros((K, 2), dtype=np.intp), np.zeros(0, dtype=np.intp), 0.0, width,
                           windows)
    y0 = float(np.min(lo[fin]))
    nb = int(np.floor((np.max(hi[fin]) - y0) / width)) + 1
    ii, jj = np.nonzero(fin)                                   # ordered by piece, then v
    b0 = np.floor((lo[ii, jj] - y0) / width).astype(np.intp)
    span = np.floor((hi[ii, jj] - y0) / width).astype(np.intp) - b0 + 1
    rep = np.repeat(np.arange(ii.size), span)
    bins = b0[rep] + (np.arange(rep.size) - np.repeat(np.cumsum(span) - span, span))
    key = ii[rep] * nb + bins                                  # (piece, bin) of every entry
    order = np.argsort(key, kind="stable")                     # stable: v stays increasing within a bin
    counts = np.bincount(key, minlength=K * nb).reshape(K, nb)
    start = np.zeros((K, nb + 1), dtype=np.intp)
    flat = np.concatenate([[0], np.cumsum(counts.ravel())])
    start[:, :nb] = flat[:-1].reshape(K, nb)
    start[:, nb] = flat[1:].reshape(K, nb)[:, -1]
    return HeightIndex(lo, hi, start, jj[rep][order].astype(np.intp), y0, width, windows)


def solve_v(patch, index, S, y, *, chunk=4096, jet=0):
    """v of the surface point at lateral position y: the first root of y(S, v) = y in increasing v.

    Parameters
    ----------
    patch : PartsPatch
    index : HeightIndex
        :func:`height_index` of the patch.
    S, y : ndarray, shape (Q,)
        Track positions (within the patch's knots) and lateral coordinates (m).
    chunk : int
        Queries handled at a time (memory ~ chunk × candidates × 200 bytes).
    jet : {0, 1, 2}
        Also return the local point there (1), and its first derivatives (2).

    Returns
    -------
    v : ndarray, shape (Q,)
        v (real); NaN where no present part covers y.
    J : ndarray, shape (Q, 2, 2, 2), with ``jet``
        J[q, a, b] = ∂^(a+b)(y, z)/∂v^a ∂S^b at (v, S); NaN where v is (and
        the derivatives with ``jet=1``).
    """
    i, sig = patch.locate_S(S)
    v, J = _solve(patch, index, i, sig, y, chunk, jet)
    # at a knot the piece to the left may hold parts the one to the right lacks (where a part ends)
    again = np.isnan(v) & (sig == 0) & (i > 0)
    if np.any(again):
        left = i[again] - 1
        v[again], J[again] = _solve(patch, index, left, patch.knots[left + 1] - patch.knots[left], y[again],
                                    chunk, jet)
    return (v, J) if jet else v


def _solve(patch, index, i_all, sig_all, y, chunk, jet):
    """:func:`solve_v` on the pieces ``i_all`` at local positions ``sig_all``: (v, J or an empty array)."""
    v_out = np.full(y.size, np.nan)
    J_out = np.full((y.size, 2, 2, 2) if jet else (y.size, 0, 0, 0), np.nan)
    lo_b, hi_b, start, segments = index.lo, index.hi, index.start, index.segments
    nb = index.n_bins
    sub = np.linspace(0.0, 1.0, 5)
    Wsub = uniform_weights(sub)                         # (5, 4)
    for c0 in range(0, y.size, chunk):
        sl = slice(c0, c0 + chunk)
        i, sig, yq = i_all[sl], sig_all[sl], y[sl]
        with np.errstate(invalid="ignore"):
            bq = np.floor((yq - index.y0) / index.width)
        inrange = (bq >= 0) & (bq < nb)
        bq = np.where(inrange, bq, 0).astype(np.intp)
        first, last = start[i, bq], start[i, bq + 1]
        n = np.where(inrange, last - first, 0)
        qq = np.repeat(np.arange(i.size), n)            # one row per candidate, by query then v
        jj = segments[np.repeat(first, n) + (np.arange(qq.size) - np.repeat(np.cumsum(n) - n, n))]
        iq = i[qq]
        keep = (lo_b[iq, jj] <= yq[qq]) & (hi_b[iq, jj] >= yq[qq])
        qq, jj, iq = qq[keep], jj[keep], iq[keep]
        if qq.size == 0:
            continue
        spow = np.stack([sig * sig * sig, sig * sig, sig, np.ones_like(sig)], axis=1)     # (q, 4)
        flat = index.windows.reshape(-1, 4, 4)
        # Candidates come sorted by query, then by v. Look at each query's first candidate, then at
        # the next one of the queries still without a root, and so on: most roots are found at once.
        heads = np.r_[0, np.flatnonzero(qq[1:] != qq[:-1]) + 1]
        rank = np.arange(qq.size) - np.repeat(heads, np.diff(np.r_[heads, qq.size]))
        by_rank = np.argsort(rank, kind="stable")
        bounds = np.searchsorted(rank[by_rank], np.arange(3))
        open_ = np.ones(i.size, dtype=bool)
        hits, hit_cwin, hit_sub, hit_f = [], [], [], []
        for r in range(3):                                    # the first two one by one, then all the rest
            cand = by_rank[bounds[r]:] if r == 2 else by_rank[bounds[r]:bounds[r + 1]]
            cand = np.sort(cand[open_[qq[cand]]]) if r == 2 else cand[open_[qq[cand]]]
            if cand.size == 0:
                break
            cwin = np.einsum("ncp,np->nc", np.take(flat, iq[cand] * index.windows.shape[1] + jj[cand], axis=0),
                             spow[qq[cand]])                  # (nc, 4) the columns at S
            f = cwin @ Wsub.T - yq[qq[cand], None]            # (nc, 5) values at sub-points
            f[np.abs(f) < 1e-15] = 0.0                        # a root at a segment end counts once found
            sgn = f[:, :-1] * f[:, 1:] <= 0                   # sign change (or zero) per sub-interval
            has = np.flatnonzero(sgn.any(axis=1))
            if r == 2 and has.size:                           # in query-then-v order: each query's first
                has = has[np.r_[True, qq[cand[has]][1:] != qq[cand[has]][:-1]]]
            open_[qq[cand[has]]] = False
            first_sub = np.argmax(sgn[has], axis=1)
            hits.append(cand[has])
            hit_cwin.append(cwin[has])
            hit_sub.append(first_sub)
            hit_f.append(f[has, first_sub])
        if not hits:
            continue
        sel = np.concatenate(hits)
        if sel.size == 0:
            continue
        cwin, first_sub, f_lo = np.concatenate(hit_cwin), np.concatenate(hit_sub), np.concatenate(hit_f)
        q, j, b = qq[sel], jj[sel], first_sub
        poly = cwin @ UNIFORM                            # (r, 4) power coefficients in u
        poly[:, 0] -= yq[q]
        u = _first_root(poly, sub[b], sub[b + 1], f_lo)
        v_out[c0 + q] = j + u
        if jet:
            A = patch.A[iq[sel, None], j[:, None] + np.arange(4)]   # (r, 4 cols, 4 powers, 2)
            ss = sig[q, None, None]
            c0_ = ((A[:, :, 0] * ss + A[:, :, 1]) * ss + A[:, :, 2]) * ss + A[:, :, 3]
            w0 = uniform_weights(u)
            J = np.full((q.size, 2, 2, 2), np.nan)
            J[:, 0, 0] = np.einsum("ra,rac->rc", w0, c0_)
            if jet > 1:
                c1_ = (3 * A[:, :, 0] * ss + 2 * A[:, :, 1]) * ss + A[:, :, 2]
                w1 = uniform_weights(u, 1)
                J[:, 1, 0] = np.einsum("ra,rac->rc", w1, c0_)
                J[:, 0, 1] = np.einsum("ra,rac->rc", w0, c1_)
                J[:, 1, 1] = np.einsum("ra,rac->rc", w1, c1_)
            J_out[c0 + q] = J
    return v_out, J_out


def _first_root(poly, lo, hi, flo):
    """Root in [lo, hi] of the cubics ``poly`` (r, 4; powers u^0..u^3), each with a sign change there.

    Newton's method from the regula falsi point, a few steps for all roots
    at once; the roots that then have not converged to 1e-12 in u (or left
    their bracket) are found by safeguarded Newton–bisection.
    """
    c3, c2, c1, c0 = poly[:, 3], poly[:, 2], poly[:, 1], poly[:, 0]
    fhi = ((c3 * hi + c2) * hi + c1) * hi + c0
    with np.errstate(divide="ignore", invalid="ignore"):
        u = lo - flo * (hi - lo) / (fhi - flo)          # regula falsi start
        u = np.where(np.isfinite(u) & (u >= lo) & (u <= hi), u, 0.5 * (lo + hi))
        step = np.zeros_like(u)
        for _ in range(4):
            fu = ((c3 * u + c2) * u + c1) * u + c0
            step = fu / ((3 * c3 * u + 2 * c2) * u + c1)
            u = u - step
    slow = ~(np.abs(step) < 1e-12) | ~((u >= lo) & (u <= hi))
    if np.any(slow):
        u[slow] = _bracketed_root(poly[slow], np.asarray(lo, float)[slow], np.asarray(hi, float)[slow],
                                  np.asarray(flo, float)[slow])
    return u


def _bracketed_root(poly, lo, hi, flo):
    """Safeguarded Newton–bisection for the cubics ``poly`` on their brackets [lo, hi]."""
    c3, c2, c1, c0 = poly[:, 3], poly[:, 2], poly[:, 1], poly[:, 0]
    fhi = ((c3 * hi + c2) * hi + c1) * hi + c0
    with np.errstate(divide="ignore", invalid="ignore"):
        u = lo - flo * (hi - lo) / (fhi - flo)
    u = np.where(np.isfinite(u) & (u >= lo) & (u <= hi), u, 0.5 * (lo + hi))
    for _ in range(60):
        fu = ((c3 * u + c2) * u + c1) * u + c0
        left = np.sign(fu) == np.sign(flo)
        lo = np.where(left, u, lo)
        flo = np.where(left, fu, flo)
        hi = np.where(left, hi, u)
        du = (3 * c3 * u + 2 * c2) * u + c1
        with np.errstate(divide="ignore", invalid="ignore"):
            un = u - fu / du
        bad = ~((un > lo) & (un < hi)) | ~np.isfinite(un)
        un = np.where(bad, 0.5 * (lo + hi), un)
        done = np.all(np.abs(un - u) < 1e-12)
        u = un
        if done:
            break
    return u
