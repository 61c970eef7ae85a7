"""Minima of the gap followed from where they were: the wheelset's roll steps between full searches.

:func:`~switchsurf.first_touch` searches the whole wheel for every minimum of
the gap. A wheelset's roll solve (:mod:`~switchsurf.contact.wheelset`) asks
each wheel for its deepest contact at a few rolls close together, between
which the minima move by a fraction of a millimetre, or a few on a
conformal tread: :func:`follow` takes each *seed* (a minimum at the
previous roll, or a valley of the search's coarse grid) to the local minimum
it now lies in. First by Newton's method in the profile point and the
circle's angle (:func:`~switchsurf.contact.locus.newton_minimum`: a few
evaluations, each reading three points per seed at once); where that does
not converge, by a descent along the contact locus g(s)
(:mod:`~switchsurf.contact.locus`), in steps along the profile that start at
``DESCENT_STEP`` and double until g′ changes sign, the valley then found as
the full search finds it (Newton's method again, else
:func:`~switchsurf.contact.locus.refine_brackets`).

It sees only the valleys it is given. The wheelset's solve therefore checks
every roll it settles on with a full search, and where that finds a deeper
minimum (a flange coming into contact as the wheelset rolls) follows it too
and solves again; the answer is the full search's at the roll where both
wheels' full searches agree.

A descent that meets no rail, or finds g rising without its slope changing
sign (a hump between the seed and a valley beyond it), gives up: that seed
is lost, and a wheel with no seed left is searched in full.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from .locus import EDGE_F, TOL_PHI, TOL_S, Brackets, find_edge, newton_minimum, refine_brackets, solve_locus

__all__ = ["Followed", "follow", "DESCENT_STEP", "DESCENT_STEPS", "START_STEPS"]

#: First step (m) along the wheel profile's arc length from a seed; each further step doubles.
DESCENT_STEP = 2e-4
#: Steps at most before a descent gives up (0.2 mm · (2¹⁰ − 1): 205 mm, more than a wheel profile).
DESCENT_STEPS = 10
#: Steps either side at most for a seed whose circle no longer meets the rail (0.2 mm · (2⁵ − 1): 6 mm).
START_STEPS = 5


class Followed(NamedTuple):
    """The local minima reached from seeds, each of shape (k,).

    Parameters
    ----------
    s : ndarray, shape (k,)
        Arc length of the minimum along the wheel profile (m).
    phi : ndarray, shape (k,)
        φ* there (rad).
    G : ndarray, shape (k,)
        The locus gap g at the minimum (m).
    X : ndarray, shape (k, 3)
        The wheel point there (m, track frame, not lifted).
    normal : ndarray, shape (k, 3)
        The wheel surface's unit normal there, upwards.
    valid : ndarray of bool, shape (k,)
        Where the descent found a minimum; elsewhere the seed is lost and the
        other fields mean nothing.
    """

    s: np.ndarray
    phi: np.ndarray
    G: np.ndarray
    X: np.ndarray
    normal: np.ndarray
    valid: np.ndarray


def _solve(pl, p, s, phi0):
    """g, g′ and φ* at (p, s), tightly, from φ0 alone: a circle with no rail there has none (the rail's end
    is near, and a descent looks for it); g′ along the rail's edge where the lowest point is there."""
    pts = pl.points(p, s)
    r = solve_locus(pl, p, pts, phi0, TOL_PHI, multistart=False)
    e = np.flatnonzero(r.valid & (np.abs(r.F) > EDGE_F))
    if e.size:                                   # the circle's lowest point over the rail is its edge
        r = r._replace(Gs=r.Gs.copy())
        r.Gs[e] = solve_locus(pl, p[e], pts.take(e), phi0[e], TOL_PHI, multistart=False, edge=True).Gs
    ok = r.valid & np.isfinite(r.G) & np.isfinite(r.Gs)
    return np.where(ok, r.G, np.nan), np.where(ok, r.Gs, np.nan), r.phi, ok


def _start(pl, p, s0, x0):
    """g, g′, φ* at each seed; a seed whose circle no longer meets the rail (the rail's end has passed it) moves
    to the nearest place, either side, at ``DESCENT_STEP`` doubling, where it does."""
    L = pl.wheel.length
    a = np.clip(np.asarray(s0, dtype=float), 0.0, L)
    ga, da, pa, ok = _solve(pl, p, a, pl.phi_at_x(p, pl.points(p, a), x0))
    step = DESCENT_STEP
    for _ in range(START_STEPS):
        j = np.flatnonzero(~ok)
        if j.size == 0:
            break
        for sign in (-1.0, 1.0):
            j = j[~ok[j]]
            b = np.clip(a[j] + sign * step, 0.0, L)
            gb, db, pb, okb = _solve(pl, p[j], b, pl.phi_at_x(p[j], pl.points(p[j], b), x0[j]))
            jj = j[okb]
            a[jj], ga[jj], da[jj], pa[jj], ok[jj] = b[okb], gb[okb], db[okb], pb[okb], True
        step *= 2.0
    return a, ga, da, pa, ok


def follow(pl, p, s0, x0):
    """The local minimum of G(s, φ) that each seed now lies in (module docstring).

    First by Newton's method in (s, φ) from the seed
    (:func:`~switchsurf.contact.locus.newton_minimum`); where
    that does not converge (a minimum at the rail's edge, or a valley that
    is not convex from the seed), by a descent along the locus
    (``_descend``).

    Parameters
    ----------
    pl : Placement
        The wheel's placements (:class:`~switchsurf.contact.placement.Placement`).
    p : ndarray of int, shape (k,)
        Position of each seed.
    s0 : ndarray, shape (k,)
        Arc length of each seed along the wheel profile (m).
    x0 : ndarray, shape (k,)
        Its place ahead of the wheel centre (m), where its circle's solve starts.

    Returns
    -------
    Followed
    """
    s0, x0 = np.asarray(s0, dtype=float), np.asarray(x0, dtype=float)
    out = _newton(pl, p, s0, x0)
    rest = np.flatnonzero(~out.valid)
    if rest.size:
        d = _descend(pl, p[rest], s0[rest], x0[rest])
        for mine, theirs in zip(out, d):
            mine[rest] = theirs
    return out


def _newton(pl, p, s0, x0):
    """:func:`~switchsurf.contact.locus.newton_minimum` from each seed, as a :class:`Followed`."""
    s0 = np.clip(s0, 0.0, pl.wheel.length)
    r = newton_minimum(pl, p, s0, pl.phi_at_x(p, pl.points(p, s0), x0))
    normal = np.full((p.size, 3), np.nan)
    i = np.flatnonzero(r.valid)
    if i.size:
        normal[i] = pl.normals(p[i], pl.points(p[i], r.s[i]), r.phi[i])
    return Followed(r.s, r.phi, r.G, r.X, normal, r.valid)


def _descend(pl, p, s0, x0):
    """The local minimum of g(s) that each seed now lies in, along the locus (:func:`follow`).

    From the seed, steps along the profile in the direction g falls, from
    ``DESCENT_STEP`` doubling, until g′ changes sign (a bracket, refined by
    :func:`~switchsurf.contact.locus.refine_brackets`), the profile ends
    (the minimum is its end), or the rail does (its end found by
    :func:`~switchsurf.contact.locus.find_edge`; the minimum is that end
    where g still falls there, else inside the last step, refined).

    Parameters
    ----------
    pl : Placement
        The wheel's placements (:class:`~switchsurf.contact.placement.Placement`).
    p : ndarray of int, shape (k,)
        Position of each seed.
    s0 : ndarray, shape (k,)
        Arc length of each seed along the wheel profile (m).
    x0 : ndarray, shape (k,)
        Its place ahead of the wheel centre (m), where its circle's solve starts.

    Returns
    -------
    Followed
    """
    L = pl.wheel.length
    k = p.size
    a, ga, da, pa, ok = _start(pl, p, s0, np.asarray(x0, dtype=float))
    direction = np.where(da < 0, 1.0, -1.0)
    # a seed already at the bottom (g′ = 0), or against the profile's end it falls towards, is its own minimum
    at_end = ok & (((direction > 0) & (a >= L)) | ((direction < 0) & (a <= 0.0)) | (da == 0))
    bracket = [a.copy(), a.copy(), ga.copy(), ga.copy(), da.copy(), da.copy(), pa.copy(), pa.copy()]
    bracketed = np.zeros(k, bool)
    beyond = np.full(k, np.nan)                  # where a step found no rail: the rail ends before it
    live = ok & ~at_end
    step = np.full(k, DESCENT_STEP)

    def close(t, b, gb, db, pb):
        """Brackets [a, b] going up the profile, [b, a] going down, at seeds t."""
        up = direction[t] > 0
        lo_hi = [(a[t], b), (ga[t], gb), (da[t], db), (pa[t], pb)]
        for n_, (u, v) in enumerate(lo_hi):
            bracket[2 * n_][t] = np.where(up, u, v)
            bracket[2 * n_ + 1][t] = np.where(up, v, u)
        bracketed[t] = True

    for _ in range(DESCENT_STEPS):
        j = np.flatnonzero(live)
        if j.size == 0:
            break
        b = np.clip(a[j] + direction[j] * step[j], 0.0, L)
        gb, db, pb, okb = _solve(pl, p[j], b, pa[j])
        turned = okb & np.where(direction[j] > 0, db >= 0, db <= 0)
        rose = okb & ~turned & (gb > ga[j])
        close(j[turned], b[turned], gb[turned], db[turned], pb[turned])
        beyond[j[~okb]] = b[~okb]
        on = okb & ~turned & ~rose                   # still falling: step on from b, twice as far
        jm = j[on]
        a[jm], ga[jm], da[jm], pa[jm] = b[on], gb[on], db[on], pb[on]
        step[jm] *= 2.0
        ended = on & ((b >= L) | (b <= 0.0))         # fell all the way to the profile's end
        at_end[j[ended]] = True
        live[j[~on | ended]] = False
        ok[j[rose]] = False                          # a hump between: give up
    # the rail ends within the last step: its end, where g still falls there; else a bracket inside
    e = np.flatnonzero(ok & np.isfinite(beyond) & ~bracketed & ~at_end)
    if e.size:
        se, pe = find_edge(pl, p[e], a[e], beyond[e], pa[e], multistart=False, maxit=1)
        ge, de, pe, oke = _solve(pl, p[e], se, pe)
        falls = oke & np.where(direction[e] > 0, de < 0, de > 0)
        turned = oke & ~falls
        f = e[falls]
        a[f], ga[f], pa[f] = se[falls], ge[falls], pe[falls]
        at_end[f] = True
        close(e[turned], se[turned], ge[turned], de[turned], pe[turned])
        ok[e[~oke]] = False
    ok &= bracketed | at_end
    s, phi = np.where(at_end, a, np.nan), np.where(at_end, pa, np.nan)
    kb = np.flatnonzero(bracketed & ok & ~at_end)
    if kb.size:
        r = refine_brackets(pl, Brackets(p[kb], *(v[kb] for v in bracket)), TOL_S, TOL_PHI)
        s[kb], phi[kb] = r.s, r.phi
        ok[kb[~r.found]] = False
    # every minimum's locus solved tightly at its place, as the full search's finalists are
    G = np.full(k, np.nan)
    X = np.full((k, 3), np.nan)
    normal = np.full((k, 3), np.nan)
    k_ok = np.flatnonzero(ok)
    if k_ok.size:
        pts = pl.points(p[k_ok], s[k_ok])
        loc = solve_locus(pl, p[k_ok], pts, phi[k_ok], TOL_PHI, multistart=False)
        good = loc.valid & np.isfinite(loc.G)
        G[k_ok], phi[k_ok], X[k_ok] = loc.G, loc.phi, loc.X
        normal[k_ok] = pl.normals(p[k_ok], pts, loc.phi)
        ok[k_ok[~good]] = False
    return Followed(s, phi, G, X, normal, ok)
