"""The contact locus: per wheel profile point the lowest point of its circle, and the minima of g(s) along it.

As in CONTACT (``src/m_wr_locatecp.f90``, ``locus_iterate_varprof``), the
2-D minimisation of the gap G(s, φ) (:mod:`~switchsurf.contact.placement`)
is reduced to a 1-D one: for each profile point s the wheel's lowest point
over the rail is where the wheel circle's tangent lies in the rail's tangent
plane,

    ∂G/∂φ = n_h · (R·q_φ) = 0,

— unrotated, tan φ = ∂h/∂x: the x on the circle where wheel and rail slopes
agree. :func:`solve_locus` solves it per point by a bracketed Newton–secant
iteration (the first step with the wheel's own curvature, later ones
secant, bisection when a step leaves the bracket), within |x| <= 0.5·ρ on
each circle (CONTACT uses a bracketed secant, with x bounded by ±0.5·R0 for
every circle). This gives the locus gap g(s) = G(s, φ*(s)) and, by the
envelope theorem, its derivative g′(s) = ∂G/∂s from first derivatives of h
alone. :func:`refine_brackets` then finds g′(s) = 0 inside brackets
[a, b] with g′(a) < 0 < g′(b), by Illinois regula falsi.

These are the pieces :func:`~switchsurf.contact.first_touch` is made of,
public so that other minimisations of the same gap (the course's gap
function) use them rather than a solver of their own.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from .placement import ProfilePoints, take_pairs

__all__ = ["Locus", "solve_locus", "Brackets", "Refined", "refine_brackets", "TOL_PHI", "TOL_S",
           "LOCUS_STEPS", "OFF_CENTRE_STARTS", "REFINE_TOL_G", "REFINE_STEPS", "EDGE_F", "EDGE_DS", "EDGE_TOL_PHI",
           "NEARBY_STARTS", "find_edge", "EDGE_TOL_S", "EDGE_SPLIT", "newton_minimum", "NewtonMinimum",
           "NEWTON_STEPS", "NEWTON_DS", "NEWTON_DPHI", "NEWTON_MAX_DS", "NEWTON_SLIDE"]

#: Convergence of a tight locus solve (rad in φ): the refinement's and the final evaluation's.
TOL_PHI = 1e-11
#: Width (m) of a refined bracket in s at which :func:`refine_brackets` stops.
TOL_S = 1e-9
#: Newton–secant steps of a locus solve at most (it converges in a few; bisection may take more).
LOCUS_STEPS = 40
#: Places x ahead of the wheel centre (m) tried, in turn, for a circle with no rail at its bottom.
OFF_CENTRE_STARTS = (0.03, -0.03, 0.1, -0.1)
#: :func:`refine_brackets` stops when g cannot fall by more than this (m) below its best point.
REFINE_TOL_G = 1e-12
#: Regula falsi steps of :func:`refine_brackets` at most.
REFINE_STEPS = 60
#: |∂G/∂φ| (m/rad) above which a solve that stopped lies at the rail's edge (converged ones: below 1e-7).
EDGE_F = 1e-6
#: Step (m) in s of the central differences for the slope of g along the rail's edge.
EDGE_DS = 1e-6
#: Their solves' tolerance (rad) at least: the edge found to 1e-9 rad moves g by ~1e-11 m, 1e-5 of the
#: differences' step.
EDGE_TOL_PHI = 1e-9
#: Angles (rad) tried either side of a start with no rail, in turn, by a solve with ``edge``.
NEARBY_STARTS = (1e-5, 1e-4, 1e-3, 1e-2)
#: Newton's steps in (s, φ) at most (:func:`newton_minimum`).
NEWTON_STEPS = 8
#: Forward differences of the exact gradient for Newton's Hessian: in s (m) and in φ (rad).
NEWTON_DS = 1e-6
NEWTON_DPHI = 1e-6
#: Newton's largest step in s (m).
NEWTON_MAX_DS = 3e-3
#: Newton's step in s (m) where G is not convex there: down the slope of g.
NEWTON_SLIDE = 5e-4
#: Parts into which each step of :func:`find_edge` splits its interval.
EDGE_SPLIT = 16
#: Width (m) in s to which :func:`find_edge` narrows the end of a run of rail: g, falling towards it with a
#: slope of order 1, is then known there to 0.1 nm.
EDGE_TOL_S = 1e-10

class Locus(NamedTuple):
    """The locus solved at pairs (:mod:`~switchsurf.contact.placement`), each of shape (k,).

    ``phi`` the angle reached; ``G``, ``F``, ``Gs``, ``D``, ``X`` (k, 3) and
    ``h`` as :class:`~switchsurf.contact.placement.GapValues` gives them at
    ``phi`` (so ``G`` is g(s) and ``Gs`` is g′(s)); ``valid`` where a rail
    point was found on the pair's circle. Made by :func:`solve_locus`.

    Parameters
    ----------
    phi : ndarray, shape (k,)
        The angle φ*(s) reached on each pair's circle (rad).
    G : ndarray, shape (k,)
        The locus gap g(s) = G(s, φ*) (m).
    F : ndarray, shape (k,)
        ∂G/∂φ at φ* (m/rad), about 0 where the solve converged.
    Gs : ndarray, shape (k,)
        ∂G/∂s at φ*, which is g′(s) (dimensionless).
    D : ndarray, shape (k,)
        ∂²G/∂φ² without the rail's curvature (m/rad²).
    X : ndarray, shape (k, 3)
        The wheel point at φ* (m, track frame).
    h : ndarray, shape (k,)
        The rail height under it (m).
    valid : ndarray of bool, shape (k,)
        Where a rail point was found on the pair's circle; elsewhere the
        other fields mean nothing.
    """

    phi: np.ndarray
    G: np.ndarray
    F: np.ndarray
    Gs: np.ndarray
    D: np.ndarray
    X: np.ndarray
    h: np.ndarray
    valid: np.ndarray

    take = take_pairs


def solve_locus(pl, p, g, phi0, tol, maxit=LOCUS_STEPS, multistart=True, edge=False, nearby=False):
    """φ*(s) with ∂G/∂φ = 0 for each pair, by bracketed Newton–secant (module docstring).

    Parameters
    ----------
    pl : Placement
    p : ndarray of int, shape (k,)
        Position of each pair.
    g : ProfilePoints
        Profile quantities of each pair (:meth:`Placement.points`).
    phi0 : ndarray, shape (k,)
        Starting angles (clipped to the bounds of |x| <= 0.5·ρ).
    tol : float
        Convergence tolerance on φ (rad): a step, or the bracket, below it.
    maxit : int
        Steps at most; a few give an upper bound of g good to µm.
    multistart : bool
        Where there is no rail at the start, try ``OFF_CENTRE_STARTS`` ahead
        and behind (a nose that begins ahead of the wheel centre).
    edge : bool
        Where the circle's lowest point over the rail lies at the rail's edge
        (∂G/∂φ above ``EDGE_F`` when the solve stops: the rail ends, or
        begins, on the circle), give as ``Gs`` the slope of g(s) along that
        edge, by central differences of the points ``EDGE_DS`` either side,
        solved alongside (the envelope theorem does not hold at a bound).
    nearby : bool
        Where there is no rail at the start, try ``NEARBY_STARTS`` either
        side first (a start just beyond the rail's edge); ``edge`` does too.

    Returns
    -------
    Locus
    """
    if edge:
        return _solve_with_edge_slopes(pl, p, g, phi0, tol, maxit, multistart)
    lo, hi, _ = pl.phi_bounds(p, g)
    phi = np.clip(phi0, lo, hi)
    values = pl.evaluate(p, g, phi)
    ok = np.isfinite(values.F) & np.isfinite(values.G) & (lo <= hi)
    if nearby and not np.all(ok):
        _start_nearby(pl, p, g, lo, hi, phi, values, ok)
    if multistart and not np.all(ok):
        _start_off_centre(pl, p, g, lo, hi, phi, values, ok)
    _newton_secant(pl, p, g, lo, hi, phi, values, ok, tol, maxit)
    return Locus(phi, *values, valid=ok)


def _solve_with_edge_slopes(pl, p, g, phi0, tol, maxit, multistart):
    """solve_locus with ``edge``: the pairs and the points ``EDGE_DS`` either side solved together (one
    iteration, not one after the other), the central difference of g taken where the pair's solve stopped at
    the rail's edge (|∂G/∂φ| > ``EDGE_F``)."""
    m = p.size
    L = pl.wheel.length
    sp = np.concatenate([g.s, np.clip(g.s - EDGE_DS, 0.0, L), np.clip(g.s + EDGE_DS, 0.0, L)])
    pp = np.tile(p, 3)
    g3 = ProfilePoints(*(np.concatenate([v, w]) for v, w in zip(g, pl.points(pp[m:], sp[m:]))))
    r3 = solve_locus(pl, pp, g3, np.tile(phi0, 3), tol, maxit, multistart=multistart, nearby=True)
    r = r3.take(slice(0, m))
    gm, gp = r3.G[m:2 * m], r3.G[2 * m:]
    both = r3.valid[m:2 * m] & r3.valid[2 * m:] & np.isfinite(gm) & np.isfinite(gp) & (sp[2 * m:] > sp[m:2 * m])
    at_edge = r.valid & (np.abs(r.F) > EDGE_F) & both
    with np.errstate(divide="ignore", invalid="ignore"):
        fd = (gp - gm) / (sp[2 * m:] - sp[m:2 * m])
    return r._replace(Gs=np.where(at_edge, fd, r.Gs))


def _start_nearby(pl, p, g, lo, hi, phi, values, ok):
    """Where there is no rail at the start (just beyond the rail's edge), start ``NEARBY_STARTS`` either side."""
    _restart(pl, p, g, lo, hi, phi, values, ok,
             (lambda miss, gm, d=d * sign: phi[miss] + d for d in NEARBY_STARTS for sign in (1.0, -1.0)))


def _start_off_centre(pl, p, g, lo, hi, phi, values, ok):
    """Where there is no rail at the start, start ahead or behind instead (in place: phi, values, ok)."""
    _restart(pl, p, g, lo, hi, phi, values, ok,
             (lambda miss, gm, x=x: pl.phi_at_x(p[miss], gm, x) for x in OFF_CENTRE_STARTS))


def _restart(pl, p, g, lo, hi, phi, values, ok, starts):
    """Each pair with no rail at its start tried at the angles ``start(miss, g_miss)`` of ``starts`` in turn
    (clipped to its bounds), until it has one (in place: phi, values, ok)."""
    for start in starts:
        miss = np.flatnonzero(~ok & (lo <= hi))
        if miss.size == 0:
            return
        gm = g.take(miss)
        ph = np.clip(start(miss, gm), lo[miss], hi[miss])
        e = pl.evaluate(p[miss], gm, ph)
        good = np.isfinite(e.F) & np.isfinite(e.G)
        j = miss[good]
        phi[j] = ph[good]
        for mine, new in zip(values, e):
            mine[j] = new[good]
        ok[j] = True


def _newton_secant(pl, p, g, lo, hi, phi, values, ok, tol, maxit):
    """The bracketed Newton–secant iteration on F = ∂G/∂φ (in place: the bracket lo, hi, phi and values).

    F(lo) < 0 < F(hi) is assumed at the bounds and learnt from evaluations;
    the first step's slope is D (the wheel's own curvature), later ones the
    secant when it is positive; a step outside the bracket bisects it. A step
    onto no material shrinks the bracket from that side and keeps the last
    point; from then on the bracket need only narrow to ``EDGE_TOL_PHI`` (if
    the lowest point is the rail's edge, g is then known to 1e-11 m; if it is
    inside, the steps converge first).
    """
    k = p.size
    width = np.full(k, float(tol))
    prev_phi = np.full(k, np.nan)
    prev_F = np.full(k, np.nan)
    active = np.flatnonzero(ok)
    for _ in range(maxit):
        if active.size == 0:
            break
        F = values.F[active]
        ph = phi[active]
        neg = F < 0
        lo[active] = np.where(neg, np.maximum(lo[active], ph), lo[active])
        hi[active] = np.where(neg, hi[active], np.minimum(hi[active], ph))
        with np.errstate(divide="ignore", invalid="ignore"):
            sec = (F - prev_F[active]) / (ph - prev_phi[active])
        slope = np.where(np.isfinite(sec) & (sec > 0), sec, values.D[active])
        with np.errstate(divide="ignore", invalid="ignore"):
            step = -F / slope
        converged = np.isfinite(step) & (np.abs(step) < tol)
        new = ph + step
        bad = ~np.isfinite(new) | (new <= lo[active]) | (new >= hi[active])
        new = np.where(bad, 0.5 * (lo[active] + hi[active]), new)
        done = converged | (hi[active] - lo[active] < width[active])
        active = active[~done]
        new = new[~done]
        if active.size == 0:
            break
        e = pl.evaluate(p[active], g.take(active), new)
        fin = np.isfinite(e.F) & np.isfinite(e.G)
        nan_side_hi = ~fin & (new > phi[active])
        hi[active] = np.where(nan_side_hi, new, hi[active])
        lo[active] = np.where(~fin & ~nan_side_hi, new, lo[active])
        j = active[fin]
        prev_phi[j] = phi[j]
        prev_F[j] = values.F[j]
        phi[j] = new[fin]
        for mine, fresh in zip(values, e):
            mine[j] = fresh[fin]
        # after a step onto no material the secant is stale
        prev_phi[active[~fin]] = np.nan
        width[active[~fin]] = max(tol, EDGE_TOL_PHI)


# ====================================================================== minima of g(s)


class Brackets(NamedTuple):
    """Intervals [a, b] of arc length holding a minimum of g, each of shape (k,).

    ``p`` the position of each; ``ga``, ``gb`` g at the ends; ``da``, ``db``
    g′ at the ends (da < 0 < db); ``pa``, ``pb`` φ* at the ends (to start the
    locus solves inside from). Refined by :func:`refine_brackets`.

    Parameters
    ----------
    p : ndarray of int, shape (k,)
        Position index of each bracket.
    a, b : ndarray, shape (k,)
        Its ends in wheel-profile arc length s (m), a < b.
    ga, gb : ndarray, shape (k,)
        The locus gap g at a and at b (m).
    da, db : ndarray, shape (k,)
        g′ at a and at b (dimensionless), da < 0 < db.
    pa, pb : ndarray, shape (k,)
        φ* at a and at b (rad).
    """

    p: np.ndarray
    a: np.ndarray
    b: np.ndarray
    ga: np.ndarray
    gb: np.ndarray
    da: np.ndarray
    db: np.ndarray
    pa: np.ndarray
    pb: np.ndarray

    take = take_pairs

    @classmethod
    def join(cls, *parts):
        """The brackets of several records, in order.

        Parameters
        ----------
        *parts : Brackets
            Records to join, their brackets kept in the order given.

        Returns
        -------
        Brackets
            Every field the concatenation of the parts' fields.
        """
        return cls(*(np.concatenate(fields) for fields in zip(*parts)))


class Refined(NamedTuple):
    """The best point of each refined bracket, shape (k,): ``s``, ``phi``, and ``found`` where there is one.

    Made by :func:`refine_brackets`.

    Parameters
    ----------
    s : ndarray, shape (k,)
        Arc length along the wheel profile of the best point (m); NaN where
        none was found.
    phi : ndarray, shape (k,)
        φ* there (rad); NaN where none was found.
    found : ndarray of bool, shape (k,)
        Whether the bracket's refinement found a point with a valid locus solve.
    """

    s: np.ndarray
    phi: np.ndarray
    found: np.ndarray


def refine_brackets(pl, brackets, tol_s=TOL_S, tol_phi=TOL_PHI):
    """Refine brackets [a, b] with g′(a) < 0 < g′(b) to g′(s) = 0 by Illinois regula falsi.

    Each trial point gets a tight locus solve (to ``tol_phi``); the value kept
    at an end that survives two steps in a row is halved (the Illinois
    modification, which makes regula falsi superlinear). A bracket is done
    when it is narrower than ``tol_s`` or when g cannot fall below the best
    value found by more than ``REFINE_TOL_G``: with the true slopes at both
    ends, the tangents' meeting point bounds g from below on the bracket
    (exact for convex g, and at a crease).

    Parameters
    ----------
    pl : Placement
    brackets : Brackets
    tol_s : float
        Final bracket width (m).
    tol_phi : float
        Locus tolerance (rad).

    Returns
    -------
    Refined
        The best trial point of each bracket (a trial whose locus solve fails
        ends its bracket: ``found`` False if it had none yet).
    """
    p = brackets.p
    a, b = brackets.a.astype(float), brackets.b.astype(float)
    ga, gb = brackets.ga.astype(float), brackets.gb.astype(float)
    ta, tb = brackets.da.astype(float), brackets.db.astype(float)      # true slopes
    da, db = ta.copy(), tb.copy()                                       # Illinois-weighted slopes
    pa, pb = brackets.pa.astype(float), brackets.pb.astype(float)
    n = p.size
    s_out = np.full(n, np.nan)
    phi_out = np.full(n, np.nan)
    g_out = np.full(n, np.inf)
    fresh = np.zeros(n, dtype=bool)
    side = np.zeros(n, dtype=int)             # -1: a was replaced last, +1: b was
    active = np.arange(n)
    for _ in range(REFINE_STEPS):
        if active.size == 0:
            break
        A, B, dA, dB = a[active], b[active], da[active], db[active]
        with np.errstate(divide="ignore", invalid="ignore"):
            s_new = (A * dB - B * dA) / (dB - dA)
        bad = ~np.isfinite(s_new) | (s_new <= A) | (s_new >= B)
        s_new = np.where(bad, 0.5 * (A + B), s_new)
        w = (s_new - A) / (B - A)
        phi0 = (1 - w) * pa[active] + w * pb[active]
        r = solve_locus(pl, p[active], pl.points(p[active], s_new), phi0, tol_phi, multistart=False, edge=True)
        d, gv = r.Gs, r.G
        fin = r.valid & np.isfinite(d) & np.isfinite(gv)
        k = active
        better = fin & (gv < g_out[k])
        kb = k[better]
        s_out[kb], phi_out[kb], g_out[kb] = s_new[better], r.phi[better], gv[better]
        fresh[kb] = True
        neg = fin & (d < 0)
        pos = fin & (d >= 0)
        ia, ib = k[neg], k[pos]
        db[ia] = np.where(side[ia] == -1, 0.5 * db[ia], db[ia])
        a[ia], da[ia], ta[ia], ga[ia], pa[ia], side[ia] = s_new[neg], d[neg], d[neg], gv[neg], r.phi[neg], -1
        da[ib] = np.where(side[ib] == 1, 0.5 * da[ib], da[ib])
        b[ib], db[ib], tb[ib], gb[ib], pb[ib], side[ib] = s_new[pos], d[pos], d[pos], gv[pos], r.phi[pos], 1
        with np.errstate(divide="ignore", invalid="ignore"):
            sx = np.clip((gb[k] - ga[k] + ta[k] * a[k] - tb[k] * b[k]) / (ta[k] - tb[k]), a[k], b[k])
        lower = np.where(np.isfinite(sx), ga[k] + ta[k] * (sx - a[k]), -np.inf)
        done = ~fin | (b[k] - a[k] < tol_s) | (g_out[k] - lower < REFINE_TOL_G)
        active = k[~done]
    return Refined(s_out, phi_out, fresh)


def find_edge(pl, p, s_in, s_out, phi_in, tol_s=EDGE_TOL_S, tol_phi=1e-7, multistart=True, maxit=LOCUS_STEPS):
    """The end of a run of rail along the profile, between s_in (rail found) and s_out (none).

    Where g falls towards the rail's end (the profile reaches past it), the
    end is a minimum of g along its run: a wheel profile point whose circle
    just still meets the rail. Each step solves ``EDGE_SPLIT`` − 1 points
    evenly inside the interval at once and keeps the part between the last
    point with rail and the first without, counted from s_in (a bisection
    ``EDGE_SPLIT`` times as fast per step).

    Parameters
    ----------
    pl : Placement
    p : ndarray of int, shape (k,)
        Position of each pair.
    s_in, s_out : ndarray, shape (k,)
        Arc lengths (m) where the circle meets the rail, and where it does not.
    phi_in : ndarray, shape (k,)
        φ* at s_in (rad), where the solves start.
    tol_s : float
        Width (m) of the interval at which the search stops.
    tol_phi : float
        The locus solves' tolerance (rad): only whether a circle meets the rail is asked.
    multistart : bool
        As for :func:`solve_locus`: a circle with no rail at its start is tried ahead and behind.
    maxit : int
        The solves' steps at most (whether the circle meets the rail is known before the first; the
        steps give the next start).

    Returns
    -------
    s, phi : ndarray, shape (k,)
        The last arc length found on the rail (within ``tol_s`` of its end) and φ* there.
    """
    s_in, s_out, phi_in = (np.array(v, dtype=float) for v in (s_in, s_out, phi_in))
    w = np.arange(1, EDGE_SPLIT) / EDGE_SPLIT
    active = np.flatnonzero(np.abs(s_out - s_in) > tol_s)
    while active.size:
        a, b = s_in[active], s_out[active]
        m = active.size
        sm = (a[:, None] + w[None, :] * (b - a)[:, None]).ravel()
        pp = np.repeat(p[active], w.size)
        r = solve_locus(pl, pp, pl.points(pp, sm), np.repeat(phi_in[active], w.size), tol_phi, maxit=maxit,
                        multistart=multistart)
        valid = r.valid.reshape(m, w.size)
        # the first point without rail from s_in's side; the one before it (or s_in) has rail
        first_out = np.where(valid.all(axis=1), w.size, np.argmin(valid, axis=1))
        rows = np.arange(m)
        sm, ph = sm.reshape(m, w.size), r.phi.reshape(m, w.size)
        has_in = first_out > 0
        j_in = np.maximum(first_out - 1, 0)
        new_in = np.where(has_in, sm[rows, j_in], a)
        new_phi = np.where(has_in, ph[rows, j_in], phi_in[active])
        new_out = np.where(first_out < w.size, sm[rows, np.minimum(first_out, w.size - 1)], b)
        moved = (new_in != a) | (new_out != b)
        s_in[active], phi_in[active], s_out[active] = new_in, new_phi, new_out
        active = active[moved & (np.abs(new_out - new_in) > tol_s)]
    return s_in, phi_in


class NewtonMinimum(NamedTuple):
    """What :func:`newton_minimum` reached, each of shape (k,).

    Parameters
    ----------
    s, phi : ndarray, shape (k,)
        The minimum's arc length along the profile (m) and its angle (rad).
    G : ndarray, shape (k,)
        The gap there (m).
    X : ndarray, shape (k, 3)
        The wheel point there (m, track frame, not lifted).
    valid : ndarray of bool, shape (k,)
        Where Newton's steps converged; elsewhere the other fields mean nothing.
    """

    s: np.ndarray
    phi: np.ndarray
    G: np.ndarray
    X: np.ndarray
    valid: np.ndarray


def newton_minimum(pl, p, s, phi, steps=NEWTON_STEPS):
    """A minimum of G(s, φ) by Newton's method on its gradient (∂G/∂s, ∂G/∂φ) = 0, from (s, φ).

    The gradient is exact (:meth:`~switchsurf.contact.placement.Placement.evaluate`);
    the Hessian comes from forward differences of it (``NEWTON_DS``,
    ``NEWTON_DPHI``), the three points of a step read in one evaluation. A
    step is at most ``NEWTON_MAX_DS`` in s. A pair has converged when its
    step is below ``TOL_S`` and ``TOL_PHI``; that step is taken and the gap
    read there. Where G is not convex at a step's point (a shoulder beside a
    valley, a ridge), the step slides ``NEWTON_SLIDE`` down the slope of g
    along s instead, the circle's angle by its own Newton step; a pair
    converges only where G is convex. It fails where a point has no rail,
    where G is concave along the circle, where a step leaves the profile, or
    in ``steps`` steps (a crease such as the rail's edge, where the gradient
    jumps, is not a stationary point).

    Parameters
    ----------
    pl : Placement
    p : ndarray of int, shape (k,)
        Position of each pair.
    s, phi : ndarray, shape (k,)
        The starts: arc length (m) and angle (rad).
    steps : int
        Steps at most.

    Returns
    -------
    NewtonMinimum
    """
    L = pl.wheel.length
    k = p.size
    s, phi = np.array(s, dtype=float), np.array(phi, dtype=float)
    done = np.zeros(k, bool)
    failed = np.zeros(k, bool)
    for _ in range(steps):
        j = np.flatnonzero(~done & ~failed)
        if j.size == 0:
            break
        m = j.size
        sj, pj = s[j], phi[j]
        ds = np.where(sj + NEWTON_DS <= L, NEWTON_DS, -NEWTON_DS)
        g0, g1 = pl.points(p[j], sj), pl.points(p[j], sj + ds)
        g3 = ProfilePoints(*(np.concatenate([a, b, a]) for a, b in zip(g0, g1)))
        v = pl.evaluate(np.tile(p[j], 3), g3, np.concatenate([pj, pj, pj + NEWTON_DPHI]))
        ok = (np.isfinite(v.G) & np.isfinite(v.Gs) & np.isfinite(v.F)).reshape(3, m).all(axis=0)
        gs, gf = v.Gs[:m], v.F[:m]
        h_ss = (v.Gs[m:2 * m] - gs) / ds
        h_pp = (v.F[2 * m:] - gf) / NEWTON_DPHI
        h_sp = 0.5 * ((v.F[m:2 * m] - gf) / ds + (v.Gs[2 * m:] - gs) / NEWTON_DPHI)
        det = h_ss * h_pp - h_sp * h_sp
        convex = (h_ss > 0) & (h_pp > 0) & (det > 0)
        ok &= h_pp > 0
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            d_s = -(h_pp * gs - h_sp * gf) / det
            d_p = -(h_ss * gf - h_sp * gs) / det
            # not convex in s (a shoulder, or beyond a valley's inflection): down the slope of g, NEWTON_SLIDE
            # along s, the circle's angle by its own Newton step
            d_s = np.where(convex, d_s, -np.sign(gs) * NEWTON_SLIDE)
            d_p = np.where(convex, d_p, -gf / h_pp)
            scale = np.minimum(1.0, NEWTON_MAX_DS / np.abs(d_s))
        ok &= np.isfinite(d_s) & np.isfinite(d_p)
        s_new = sj + scale * d_s
        ok &= (s_new >= 0.0) & (s_new <= L)
        failed[j[~ok]] = True
        s[j[ok]], phi[j[ok]] = s_new[ok], pj[ok] + scale[ok] * d_p[ok]
        done[j[ok & convex & (np.abs(d_s) < TOL_S) & (np.abs(d_p) < TOL_PHI)]] = True
    valid = done & ~failed
    G = np.full(k, np.nan)
    X = np.full((k, 3), np.nan)
    i = np.flatnonzero(valid)
    if i.size:
        v = pl.evaluate(p[i], pl.points(p[i], s[i]), phi[i])
        good = np.isfinite(v.G)
        G[i], X[i] = v.G, v.X
        valid[i[~good]] = False
    return NewtonMinimum(s, phi, G, X, valid)
