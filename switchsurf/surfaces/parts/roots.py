"""The height of a parts-mode surface: the top of the section, the highest root of y(S, v) = y.

At (S, y) the height is the highest material: among all v with
y(S, v) = y — a vertical line meets an undercut gauge face, an overhang or a
small loop of the section spline more than once — the one of greatest
z(S, v), what a wheel lowered from above meets. On a patch [S_i, S_i+1] ×
[j, j+1], y is a bicubic in (σ, u) = (S − S_i, v − j); it is bounded on each
quarter of the piece in S by its 16 tensor-product Bernstein coefficients
(convex hull; :func:`patch_bounds`), and so is z. An index of 1 mm bins in y
lists, per quarter piece, the segments whose y bounds meet each bin, highest
z bound first (:func:`height_index`); a candidate is one gather of its 16
polynomial coefficients, evaluated at the query's S into a cubic in u. The
cubic's critical points (a quadratic's roots) cut [0, 1] into at most three
pieces on which it is monotone, so a sign change on a piece is exactly one
root, none is missed however close two roots lie; each is refined by
Newton's method (safeguarded by bisection) to 1e-12 in u, and z there
decides. A query looks at its candidates highest z bound first and stops
looking once a root it has found lies at least as high as every bound left,
so below the top nothing is solved: on a vertical face, where many segments
meet the bin, usually one or two candidates.

Most of the cost is the number of candidates a query looks at: with bounds
over whole pieces in S and over the four B-spline coefficients of a segment
(an earlier index), a random query over the 20-slice UK set evaluated 6.3
candidates on average; with the tensor Bernstein bounds on quarter pieces,
1.5 candidates meet it, of which it evaluates 1.4 (a measured rail as two
slices: 1.0). Taking the first root from the track-centre side instead (an
earlier rule, wrong under an undercut) evaluated fewer, a neighbouring
segment uphill being ruled out without a look: per random query the top
costs 1.1–1.3 times as much, and a contact scan (``contact_scan`` over the
UK set, a measured rail) 1.03–1.06 times (``benchmarks/bench_slices.py`` and
``bench_contact.py`` time it).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ...polynomials import affine_matrix, bernstein_matrix, extremes, horner, polyder
from .build import UNIFORM

__all__ = ["HeightIndex", "height_index", "patch_bounds", "solve_v"]


@dataclass(frozen=True)
class HeightIndex:
    """Where to look for roots: per S piece, the v segments meeting each y bin.

    Built by :func:`height_index`.

    Parameters
    ----------
    lo, hi : ndarray, shape (K·n_sub, N − 1)
        Bounds of y over each patch (m), row i·n_sub + m for the sub-piece m
        of S piece i (:func:`patch_bounds`); ±inf where undefined.
    z_hi : ndarray, shape (K·n_sub, N − 1)
        Upper bound of z over each patch (m), rows as ``lo``; −inf where
        undefined.
    start : ndarray of int, shape (K·n_sub, n_bins + 1)
        For sub-piece row r and bin b, the candidates are
        ``segments[start[r, b]:start[r, b + 1]]`` (compressed rows; the
        segments of a bin sorted by decreasing ``z_hi``).
    segments : ndarray of int
        The candidate segments j, bin after bin, sub-piece after sub-piece.
    y0, width : float
        First bin's lower edge and the bin width (m).
    y_poly, z_poly : ndarray, shape (K, N − 1, 4, 4)
        For piece i and segment j, y and z as polynomials in (σ, u):
        ``[i, j, p, a]`` is the coefficient of σ^(3−p)·u^a (σ = S − knot_i,
        u = v − j), so one gather of 16 numbers gives a candidate's cubic in
        u at any S. Together 256 bytes per patch (about 23 MB for the
        148-slice UK crossing, of the whole index's 36 MB).
    n_sub : int
        Sub-pieces per S piece of ``lo``, ``hi`` and ``start`` (default 1).

    Attributes
    ----------
    n_bins : int
        Number of y bins of the index.
    """

    lo: np.ndarray
    hi: np.ndarray
    z_hi: np.ndarray
    start: np.ndarray
    segments: np.ndarray
    y0: float
    width: float
    y_poly: np.ndarray
    z_poly: np.ndarray
    n_sub: int = 1
    """Sub-pieces per S piece of ``lo``, ``hi`` and ``start``."""

    @property
    def n_bins(self):
        """Number of y bins of the index."""
        return self.start.shape[1] - 1


def _segment_polys(patch):
    """y and z of every patch as polynomials in (σ, u): shape (K, N − 1, 4, 4) each (:class:`HeightIndex`)."""
    nj = patch.n_points - 1
    # segment j at fixed S is Σ_c column_{j+c}(S)·w_c(u), w = the uniform B-spline weights (UNIFORM)
    out = []
    for x in (0, 1):
        cols = np.stack([patch.A[:, c:c + nj, :, x] for c in range(4)], axis=-1)   # (K, nj, 4 p, 4 c)
        out.append(cols @ UNIFORM)                                                 # (K, nj, 4 p, 4 a)
    return tuple(out)


def patch_bounds(patch, n_sub=1, y_poly=None):
    """Bounds of y (or z) over each patch [knots_i, knots_i+1] × [v_j, v_j+1], its S piece cut in ``n_sub``.

    y on a patch is a bicubic in (σ, u); on the sub-piece m, σ = (m + τ)·h/n_sub,
    it is bounded by its 16 tensor-product Bernstein coefficients in (τ, u)
    on [0, 1]² (convex hull), a bound that tightens as the sub-pieces
    shorten and as u spans one segment.

    Parameters
    ----------
    patch : PartsPatch
        The surface's piecewise polynomial (:func:`~switchsurf.surfaces.parts.build.build_patch`):
        K pieces in S, N resampled points in v.
    n_sub : int
        Sub-pieces each S piece is cut into (equal lengths); 1: whole pieces.
    y_poly : ndarray, shape (K, N − 1, 4, 4), optional
        y of every patch as a polynomial in (σ, u), as in
        :class:`HeightIndex` (or z, for its bounds); y computed from the
        patch when not given.

    Returns
    -------
    lo, hi : ndarray, shape (K·n_sub, N − 1)
        Row i·n_sub + m: sub-piece m of piece i (m); +inf and −inf where the
        patch is undefined.
    """
    if y_poly is None:
        y_poly = _segment_polys(patch)[0]
    K, nj = y_poly.shape[:2]
    h = np.diff(patch.knots) / n_sub                                    # (K,) sub-piece lengths
    s0 = (np.arange(K * n_sub) % n_sub) * np.repeat(h, n_sub)           # (R,) sub-piece starts in σ
    hs = np.repeat(h, n_sub)
    M = bernstein_matrix(3)
    # σ = s0 + hs·τ, then τ-powers → τ-Bernstein, per sub-piece: (K, n_sub, 4 b, 4 σ-powers highest first)
    L = (M @ affine_matrix(s0, hs, 3)).reshape(K, n_sub, 4, 4)
    C = y_poly[..., ::-1] @ M.T                                         # (K, nj, 4 σ-powers, 4 c): u → Bernstein
    lo, hi = np.empty((K, n_sub, nj)), np.empty((K, n_sub, nj))
    with np.errstate(invalid="ignore"):
        for m in range(n_sub):
            B = (L[:, m, None] @ C).reshape(K, nj, 16)                  # (K, nj, 4 b × 4 c)
            lo[:, m], hi[:, m] = extremes(B)
    lo, hi = lo.reshape(K * n_sub, nj), hi.reshape(K * n_sub, nj)
    # The bound is exact at a corner (a profile's end point is a Bernstein coefficient), where the
    # products above and the evaluation of y may round apart: widen by far more than that rounding.
    pad = BOUND_PAD * (1.0 + np.maximum(np.abs(lo), np.abs(hi)))
    lo, hi = lo - pad, hi + pad
    d = patch.defined
    ok = np.repeat(d[:, :nj] & d[:, 1:nj + 1] & d[:, 2:nj + 2] & d[:, 3:nj + 3], n_sub, axis=0)
    return np.where(ok, lo, np.inf), np.where(ok, hi, -np.inf)


#: Relative widening of the patch bounds (m per m), against rounding.
BOUND_PAD = 1e-12


#: Sub-pieces in S of the height index: bounds over a quarter of each piece.
N_SUB = 4


def height_index(patch, width=1e-3, n_sub=N_SUB):
    """The :class:`HeightIndex` of a patch: its bounds and the segments meeting each y bin.

    Parameters
    ----------
    patch : PartsPatch
        The surface's piecewise polynomial (:func:`~switchsurf.surfaces.parts.build.build_patch`):
        K pieces in S, N resampled points in v.
    width : float
        Width of the y bins (m); default 1 mm.
    n_sub : int
        Sub-pieces per S piece over which the bounds are taken; default
        ``N_SUB`` (4, quarter pieces).

    Returns
    -------
    HeightIndex
        The bounds, the candidate segments of each (sub-piece, bin) by
        decreasing upper bound of z, and the patches' polynomials in (σ, u);
        with no defined patch, an index with no candidates.
    """
    y_poly, z_poly = _segment_polys(patch)
    lo, hi = patch_bounds(patch, n_sub, y_poly)
    z_hi = patch_bounds(patch, n_sub, z_poly)[1]
    R = lo.shape[0]
    fin = np.isfinite(lo)
    if not np.any(fin):
        return HeightIndex(lo, hi, z_hi, np.zeros((R, 2), dtype=np.intp), np.zeros(0, dtype=np.intp), 0.0,
                           width, y_poly, z_poly, n_sub)
    y0 = float(np.min(lo[fin]))
    nb = int(np.floor((np.max(hi[fin]) - y0) / width)) + 1
    ii, jj = np.nonzero(fin)
    by_z = np.lexsort((-z_hi[ii, jj], ii))                    # by sub-piece, then highest z bound first
    ii, jj = ii[by_z], jj[by_z]
    b0 = np.floor((lo[ii, jj] - y0) / width).astype(np.intp)
    span = np.floor((hi[ii, jj] - y0) / width).astype(np.intp) - b0 + 1
    rep = np.repeat(np.arange(ii.size), span)
    bins = b0[rep] + (np.arange(rep.size) - np.repeat(np.cumsum(span) - span, span))
    key = ii[rep] * nb + bins                                  # (sub-piece, bin) of every entry
    order = np.argsort(key, kind="stable")                     # stable: the highest z bound stays first
    counts = np.bincount(key, minlength=R * nb).reshape(R, nb)
    start = np.zeros((R, nb + 1), dtype=np.intp)
    flat = np.concatenate([[0], np.cumsum(counts.ravel())])
    start[:, :nb] = flat[:-1].reshape(R, nb)
    start[:, nb] = flat[1:].reshape(R, nb)[:, -1]
    return HeightIndex(lo, hi, z_hi, start, jj[rep][order].astype(np.intp), y0, width, y_poly, z_poly, n_sub)


def solve_v(patch, index, S, y, *, chunk=4096, jet=0):
    """v of the surface point at lateral position y: the root of y(S, v) = y where z(S, v) is highest.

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
        v (real) of the top of the section at (S, y); NaN where no present
        part covers y. Of two roots equally high (one on a segment join,
        found from both sides), either.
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


def _at_S(G, s, nu=0):
    """The polynomials ``G`` (n, 4 σ powers highest first, 4), or their nu-th σ-derivative, at σ = s (n,): (n, 4)."""
    return horner(polyder(np.moveaxis(G, 1, 0), nu), s[:, None])


def _in_u(P):
    """Cubics in u with coefficients ``P`` (..., 4), ascending, in the PPoly layout: (4, ...)."""
    return np.moveaxis(P, -1, 0)[::-1]


def _solve(patch, index, i_all, sig_all, y, chunk, jet):
    """:func:`solve_v` on the pieces ``i_all`` at local positions ``sig_all``: (v, J or an empty array)."""
    v_out = np.full(y.size, np.nan)
    J_out = np.full((y.size, 2, 2, 2) if jet else (y.size, 0, 0, 0), np.nan)
    nj = index.y_poly.shape[1]
    h = np.diff(patch.knots)
    flat_y, flat_z = index.y_poly.reshape(-1, 4, 4), index.z_poly.reshape(-1, 4, 4)
    for c0 in range(0, y.size, chunk):
        sl = slice(c0, c0 + chunk)
        i, sig, yq = i_all[sl], sig_all[sl], y[sl]
        qq, rows, rq, jj = _candidates(index, i, sig, h[i], yq)
        if qq.size == 0:
            continue
        row, u, Py, Pz = _top_roots(flat_y, flat_z, qq, rows, lambda c: index.z_hi[rq[c], jj[c]], sig, yq)
        q = np.flatnonzero(row >= 0)
        v_out[c0 + q] = row[q] % nj + u[q]
        if jet:
            J_out[c0 + q] = _jet(flat_y, flat_z, row[q], sig[q], u[q], Py[q], Pz[q], jet)
    return v_out, J_out


def _candidates(index, i, sig, h, yq):
    """Candidate patches of the queries, by query, highest z bound first: (query, patch row, index row, segment).

    A candidate is a patch of the query's S piece ``i`` (of length ``h``) whose y bounds on the
    query's sub-piece contain its y; its patch row indexes ``y_poly`` and ``z_poly`` flattened to
    (K·(N − 1), 4, 4), its index row and segment the bounds (``z_hi[row, segment]``).
    """
    nb, nj, n_sub = index.n_bins, index.y_poly.shape[1], index.n_sub
    row = i * n_sub + np.clip((sig * (n_sub / h)).astype(np.intp), 0, n_sub - 1)    # the sub-piece in S
    with np.errstate(invalid="ignore"):
        bq = np.floor((yq - index.y0) / index.width)
    inrange = (bq >= 0) & (bq < nb)
    bq = np.where(inrange, bq, 0).astype(np.intp)
    first, last = index.start[row, bq], index.start[row, bq + 1]
    n = np.where(inrange, last - first, 0)
    qq = np.repeat(np.arange(i.size), n)
    jj = index.segments[np.repeat(first, n) + (np.arange(qq.size) - np.repeat(np.cumsum(n) - n, n))]
    rq = row[qq]
    keep = (index.lo[rq, jj] <= yq[qq]) & (index.hi[rq, jj] >= yq[qq])
    qq, jj, rq = qq[keep], jj[keep], rq[keep]
    return qq, i[qq] * nj + jj, rq, jj


def _top_roots(flat_y, flat_z, qq, rows, z_hi, sig, yq):
    """Per query, the highest root among its candidates ``(qq, rows)`` (by query, z bound down).

    Candidates are looked at in two rounds — each query's first, then all the rest at once,
    only those whose z bound ``z_hi(c)`` (a function of candidate indices) lies above the root
    the query has found: most queries are answered by their first candidate.

    Returns
    -------
    row : ndarray of int, shape (nq,)
        Patch row of the top root; −1 where there is none.
    u : ndarray, shape (nq,)
        The root in that patch's segment, in [0, 1].
    Py, Pz : ndarray, shape (nq, 4)
        The cubics in u of y and z at the query's S there (ascending powers).
    """
    nq = sig.size
    best_u, best_row = np.full(nq, np.nan), np.full(nq, -1)
    Py, Pz = np.zeros((nq, 4)), np.zeros((nq, 4))
    heads = np.r_[0, np.flatnonzero(qq[1:] != qq[:-1]) + 1]
    rest = np.ones(qq.size, dtype=bool)
    rest[heads] = False
    best_z = None
    for cand in (heads, np.flatnonzero(rest)):                # the first of each query, then all the rest
        if best_z is not None:
            if cand.size == 0:
                break
            cand = cand[z_hi(cand) > best_z[qq[cand]]]
            if cand.size == 0:
                break
        qc, s_ = qq[cand], sig[qq[cand]]
        poly = _at_S(np.take(flat_y, rows[cand], axis=0), s_)    # (nc, 4) in u
        poly[:, 0] -= yq[qc]
        k, u = _roots(poly)                                   # every root, of candidate k
        pz = _at_S(np.take(flat_z, rows[cand[k]], axis=0), s_[k])
        q = qc[k]
        several = k.size > 1 and np.any(k[1:] == k[:-1])      # a cubic with more than one root
        if best_z is None and not several:                    # the first round: one root per query
            top = np.arange(k.size)
        else:
            z = horner(_in_u(pz), u)
            top = _highest(q, z, nq)                          # each query's highest root of the round
            if best_z is not None:
                top = top[z[top] > best_z[q[top]]]
        qt = q[top]
        best_u[qt], best_row[qt] = u[top], rows[cand[k[top]]]
        Py[qt], Pz[qt] = poly[k[top]], pz[top]
        if best_z is None:                                    # the z found, where more candidates wait
            best_z = np.full(nq, -np.inf)
            waiting = np.zeros(nq, dtype=bool)
            waiting[qq[rest]] = True
            found = np.flatnonzero(waiting & (best_row >= 0))
            best_z[found] = horner(_in_u(Pz[found]), best_u[found])
    Py[:, 0] += yq                                            # y's own cubic, not y − y_q
    return best_row, best_u, Py, Pz


def _highest(q, z, nq):
    """Indices into (q, z) of the highest z of each query q (any order, q < nq)."""
    count = np.bincount(q, minlength=nq)
    one = count[q] == 1
    if np.all(one):
        return np.arange(q.size)
    several = np.flatnonzero(~one)
    order = several[np.lexsort((z[several], q[several]))]
    last = order[np.r_[q[order][1:] != q[order][:-1], True]]
    return np.concatenate([np.flatnonzero(one), last])


def _roots(poly):
    """Every root in [0, 1] of the cubics ``poly`` (n, 4; powers u^0..u^3): (which cubic, root), flat.

    A cubic whose derivative's Bernstein coefficients c1, c1 + c2, c1 + 2·c2 + 3·c3 share a
    sign is monotone: a root there is a sign change between two of u = 0, 1/4, ..., 1 (almost
    every candidate). Otherwise its critical points cut [0, 1] into at most three pieces on each of
    which it is monotone: a sign change (or a zero) on a piece is one root. Points that are no
    critical point (a negative discriminant, rounding) only cut a monotone piece again, which
    changes nothing.
    """
    c1, c2, c3 = poly[:, 1], poly[:, 2], poly[:, 3]
    d1 = c1 + c2
    d2 = d1 + c2 + 3.0 * c3
    mono = ((c1 > 0) & (d1 > 0) & (d2 > 0)) | ((c1 < 0) & (d1 < 0) & (d2 < 0))
    # a monotone cubic: its values at u = 0, 1/4, ..., 1, and the quarter with the sign change,
    # a bracket short enough for a few Newton steps from its regula falsi point
    f = poly @ _U_QUARTERS
    f[np.abs(f) < 1e-15] = 0.0                                # a root at a segment end counts once found
    sgn = f[:, :-1] * f[:, 1:] <= 0
    k = np.flatnonzero(mono & sgn.any(axis=1))
    b = np.argmax(sgn[k], axis=1)
    lo, flo = _QUARTERS[b], f[k, b]
    hi = _QUARTERS[b + 1]
    bent = np.flatnonzero(~mono)
    if bent.size:
        kb, lob, hib, flob = _monotone_pieces(poly[bent])
        k, lo, hi, flo = (np.concatenate(x) for x in ((k, bent[kb]), (lo, lob), (hi, hib), (flo, flob)))
    return k, _root_in(poly[k], lo, hi, flo)


_QUARTERS = np.linspace(0.0, 1.0, 5)
_U_QUARTERS = _QUARTERS[None, :] ** np.arange(4)[:, None]     # (4, 5): u^a at the quarter points


def _monotone_pieces(poly):
    """The pieces [lo, hi] of [0, 1] between the critical points of the cubics ``poly`` (n, 4) with a
    sign change: (which cubic, lo, hi, value at lo)."""
    a, b, c = 3.0 * poly[:, 3], 2.0 * poly[:, 2], poly[:, 1]          # the derivative a·u² + b·u + c
    with np.errstate(divide="ignore", invalid="ignore"):
        w = -0.5 * (b + np.copysign(np.sqrt(np.maximum(b * b - 4.0 * a * c, 0.0)), b))
        r = np.stack([w / a, c / w], axis=1)                  # both roots, without cancellation
    r = np.where(np.isfinite(r), np.clip(r, 0.0, 1.0), 1.0)
    r.sort(axis=1)
    P = np.concatenate([np.zeros((r.shape[0], 1)), r, np.ones((r.shape[0], 1))], axis=1)   # (n, 4)
    f = poly[:, :1] + P * (poly[:, 1:2] + P * (poly[:, 2:3] + P * poly[:, 3:4]))
    f[np.abs(f) < 1e-15] = 0.0
    k, m = np.nonzero(f[:, :-1] * f[:, 1:] <= 0)
    lo, hi, flo = P[k, m], P[k, m + 1], f[k, m]
    # and its quarter with the sign change, as for a monotone cubic: a start close enough for Newton
    Q = lo[:, None] + (hi - lo)[:, None] * _QUARTERS[None, 1:4]
    pk = poly[k]
    fQ = pk[:, :1] + Q * (pk[:, 1:2] + Q * (pk[:, 2:3] + Q * pk[:, 3:4]))
    fQ[np.abs(fQ) < 1e-15] = 0.0
    Q = np.concatenate([lo[:, None], Q, hi[:, None]], axis=1)
    fQ = np.concatenate([flo[:, None], fQ, f[k, m + 1][:, None]], axis=1)
    b = np.argmax(fQ[:, :-1] * fQ[:, 1:] <= 0, axis=1)
    r = np.arange(k.size)
    return k, Q[r, b], Q[r, b + 1], fQ[r, b]


def _jet(flat_y, flat_z, rows, s, u, Py, Pz, jet):
    """J (n, 2, 2, 2) of :func:`solve_v` at the roots u of the patch rows at σ = s, from their cubics in u."""
    J = np.full((u.size, 2, 2, 2), np.nan)
    # c[:, r, a, x]: the cubic in u of ∂^a/∂S^a of y (x = 0) and z (x = 1), a < 2 with the slopes
    na = 2 if jet > 1 else 1
    c = np.empty((4, u.size, na, 2))
    c[:, :, 0, 0], c[:, :, 0, 1] = _in_u(Py), _in_u(Pz)
    if jet > 1:
        c[:, :, 1, 0] = _in_u(_at_S(np.take(flat_y, rows, axis=0), s, 1))
        c[:, :, 1, 1] = _in_u(_at_S(np.take(flat_z, rows, axis=0), s, 1))
    uu = u[:, None, None]
    J[:, 0, :na] = horner(c, uu)
    if jet > 1:
        J[:, 1] = horner(polyder(c), uu)                      # ∂/∂v = ∂/∂u
    return J


def _root_in(poly, lo, hi, flo):
    """Root in [lo, hi] of the cubics ``poly`` (r, 4; powers u^0..u^3), each with a sign change there.

    Newton's method from the regula falsi point, a few steps for all roots
    at once; the roots that then have not converged to 1e-12 in u (or left
    their bracket) are found by safeguarded Newton–bisection.
    """
    c = np.ascontiguousarray(_in_u(poly))
    dc = polyder(c)
    fhi = horner(c, hi)
    with np.errstate(divide="ignore", invalid="ignore"):
        u = lo - flo * (hi - lo) / (fhi - flo)          # regula falsi start
        u = np.where(np.isfinite(u) & (u >= lo) & (u <= hi), u, 0.5 * (lo + hi))
        step = np.zeros_like(u)
        for _ in range(4):
            step = horner(c, u) / horner(dc, u)
            u = u - step
    slow = ~(np.abs(step) < 1e-12) | ~((u >= lo) & (u <= hi))
    if np.any(slow):
        u[slow] = _bracketed_root(poly[slow], lo[slow], hi[slow], flo[slow])
    return u


def _bracketed_root(poly, lo, hi, flo):
    """Safeguarded Newton–bisection for the cubics ``poly`` on their brackets [lo, hi]."""
    c = np.ascontiguousarray(_in_u(poly))
    dc = polyder(c)
    fhi = horner(c, hi)
    with np.errstate(divide="ignore", invalid="ignore"):
        u = lo - flo * (hi - lo) / (fhi - flo)
    u = np.where(np.isfinite(u) & (u >= lo) & (u <= hi), u, 0.5 * (lo + hi))
    for _ in range(60):
        fu = horner(c, u)
        left = np.sign(fu) == np.sign(flo)
        lo = np.where(left, u, lo)
        flo = np.where(left, fu, flo)
        hi = np.where(left, hi, u)
        du = horner(dc, u)
        with np.errstate(divide="ignore", invalid="ignore"):
            un = u - fu / du
        bad = ~((un > lo) & (un < hi)) | ~np.isfinite(un)
        un = np.where(bad, 0.5 * (lo + hi), un)
        done = np.all(np.abs(un - u) < 1e-12)
        u = un
        if done:
            break
    return u
