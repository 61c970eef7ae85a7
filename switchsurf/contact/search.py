"""Rigid first touch between a wheel of revolution and a running surface.

Geometry
--------
Everything is in the surface's track frame (x = S along the track, y to the
left, z up; m, rad). A wheel placed at track position S, lateral shift y,
roll θ and yaw ψ has its wheelset centre at C = (S, y + y_p, R0 + dz) and is
rotated by R = Rx(θ)·Rz(ψ) (roll after yaw, as CONTACT), y_p = ``pivot_y``;
unrotated, its profile origin sits at (S, y, dz) and its circle bottom on
the rail's profile origin when y = dz = 0. The wheel profile point s at angle
φ on its circle lies at X(s, φ), and its vertical gap to the rail height
h(x, y) is

    G(s, φ) = X_z(s, φ) − h(X_x, X_y)        (evaluated with dz = 0),

(:mod:`~switchsurf.contact.placement` has X, G and their derivatives). The
wheel first touches the rail when it is lifted by

    dz = −min_{s, φ} G(s, φ).

The contacts are the local minima of G; each has ``gap`` = G − min G, and
those with gap <= ``near`` are reported (two patches on a crossing). A
minimum from which the gap rises by less than ``SEPARATION`` (2 µm) on the
way to a deeper one is a shoulder of that one's valley, not a contact of its
own: the two would be one patch as soon as the wheel is pressed in by that
much (a measured or interpolated rail has such µm ripples).

The minimum is found as CONTACT does (``src/m_wr_locatecp.f90``), along the
contact locus (:mod:`~switchsurf.contact.locus`): per profile point s the
lowest point of its circle, φ*(s), solved from ∂G/∂φ = 0, which turns the
2-D search into one for the minima of the locus gap g(s) = G(s, φ*(s)),
whose derivative g′(s) = ∂G/∂s needs first derivatives of h alone.

The search
----------
Each step is a function of its own, passing small records
(``CoarseGap``, :class:`~switchsurf.contact.locus.Brackets`,
``Candidates``, ``Finalists``):

1. ``_coarse_pass`` — g and g′ on a grid of profile points, every
   ``GRID_SPACING`` (1.5 mm) of arc length, over the part of the wheel above
   the rail's lateral extent (sampled once per distinct S), each locus solved
   to ``COARSE_TOL_PHI`` (1e-6 rad) in at most ``COARSE_STEPS`` (3) steps
   (enough to find the minima; g is then an upper bound good to µm where it
   matters, to 1e-13 m where the solve converged); a point whose circle has no rail at its bottom is
   tried ahead and behind (a nose that begins ahead of the wheel), else left
   out. Then ``_fine_pass``: every interval where g may come within
   ``near`` of the lowest point (its lower end less a quarter of its width
   times its end slopes), or where the rail begins or ends, is split into
   ``FINE_SPLIT`` (15) parts, 0.1 mm: on worn, noisy and steep measured
   faces g has dips narrower than the coarse spacing, and ripples of the
   profile points a mm apart. Each new point's locus is solved from two
   starts, its neighbours' angles and the circle's bottom (once where the
   two coincide), the lower kept. The grid then differs per position (padded).
   ``_at_edges``: grid points near the lowest whose circle's lowest point
   over the rail is the rail's edge (∂G/∂φ ≠ 0 where the solve stops, kept
   from the solve: a yawed wheel over the end of a rail profile) are solved tightly, with
   the slope of g along the edge (``solve_locus(edge=True)``).
2. ``_candidates`` — every sign change of g′ from − to + between
   neighbouring points brackets a local minimum, and so does a run end where
   g falls towards the end (profile end, or where the rail ends). The two
   tangents at the bracket ends bound g from below there; brackets whose
   bound is within ``near`` of the lowest point are refined. A minimum can
   also hide between two points without a sign change (a dip, a hump and the
   fall into a second dip within one spacing): g′(a) < 0 with g(b) > g(a), or
   g′(b) > 0 with g(a) > g(b), proves one inside [a, b]; such an interval is
   shrunk (``_hidden_minima``: trial points from the cubic through both
   ends' values and slopes, always keeping a part that still proves a
   minimum) until its end slopes change sign.
3. Refinement (:func:`~switchsurf.contact.locus.refine_brackets`): Illinois
   regula falsi on g′(s) = 0 inside the bracket, each step with a tight locus
   solve (|Δφ| < ``TOL_PHI`` = 1e-11; at the rail's edge g′ is its slope
   along the edge), until the bracket is narrower than
   ``TOL_S`` (1e-9 m) or the tangents at its ends show that g cannot fall
   more than 1e-12 m below the best point: a true stationary point of G in
   both s and φ (or the crease where g′ jumps). A bracket at a rail end is
   narrowed to the end, to 0.1 nm, by 16-section (:func:`~switchsurf.contact.locus.find_edge`). The lowest grid
   point also competes, so a flat (degenerate) minimum without a sign change
   is not lost.
4. ``_finalists`` solves every candidate's locus tightly;
   ``_touches`` keeps, of the minima within ``near``, deepest first,
   those whose locus gap on the way to every deeper contact rises by at
   least ``SEPARATION`` (module docstring, above): the ridge between
   neighbouring candidates is the highest of ``RIDGE_POINTS`` (15) points
   solved between them and of the grid's points there (``_ridges``); between
   two further apart, the highest of the neighbours' ridges between them.

The rail height and its gradient come from one function, :func:`rail_height`,
built on the surfaces' public ``height(S, y, gradient=True)``. The only other
read of the surface is its lateral extent near each position (sampled with
``local_point``), which picks the profile points that lie over the rail.

A wheelset's roll steps (:mod:`~switchsurf.contact.wheelset`) need each
wheel's deepest contact at rolls close together: :func:`valleys` gives the
coarse grid's valleys to start from, which
:mod:`~switchsurf.contact.tracking` follows; :func:`contact_scan` checks
the roll they settle on.

Limits
------
- Dips of g narrower than the fine pass's 0.1 mm, and the coarse pass's
  intervals that it does not refine (g surely more than ``near`` above the
  lowest at both ends, by their slopes), are not searched. Held to the
  brute force (:mod:`~switchsurf.contact.brute`, a 10 µm grid) on every
  measured rail × wheel of the shared set (``tests/test_contact_measured.py``,
  ``scripts/contact_sweep.py``).
- One locus branch per profile point: if a wheel circle meets a rail that
  rises so sharply along x (curvature in x above the wheel's, 1/ρ) that the
  circle has two separate low points, the one the iteration reaches from
  x = 0 is taken (as in CONTACT). A nose that begins ahead of a wheel point
  with no rail beneath it is found.
- The track frame is treated as Cartesian over the contact's distance from
  the wheel centre: exact on straight track; on a curve of radius R_c the
  neglected terms are of order x²/R_c (4 µm at x = 50 mm, R_c = 300 m).
- The wheel's position S must lie within the surface's ``S_range``; its
  points beyond it see what the surface gives there (parts mode's swept
  ends: CONTACT's constant extrapolation), or no rail where it refuses.
"""

from __future__ import annotations

import math
import warnings
from typing import NamedTuple

import numpy as np

from ..progress import as_progress, silent
from ..validate import count
from .locus import EDGE_F, LOCUS_STEPS, TOL_PHI, TOL_S, Brackets, Locus, find_edge, refine_brackets, solve_locus
from .placement import (X_FRACTION, ContactError, Placement, ProfilePoints, WheelTangents, check_query,
                        rail_height)
from .results import Contact, ContactScan, FirstTouch

__all__ = ["Contact", "FirstTouch", "ContactScan", "ContactError", "first_touch", "contact_scan",
           "rail_height", "valleys"]

# ---------------------------------------------------------------- tuning (named, not passed)
#: Spacing (m) of the coarse pass's profile points along the wheel's arc length.
GRID_SPACING = 1.5e-3
#: The coarse pass's locus solves: tolerance (rad) and steps at most (a few give µm upper bounds of g).
#: A solve stops at a point whose next step is below the tolerance, so its φ is off by about that much and
#: its g by ½·ρ·(1e-6)² ≈ 2e-13 m, and ∂G/∂φ there is below ρ·1e-6 ≈ 5e-7 m/rad: under ``EDGE_F``, which
#: tells a solve that stopped at the rail's edge.
COARSE_TOL_PHI = 1e-6
COARSE_STEPS = 3
#: Slack (m) on the coarse pass's values when choosing what to refine: its locus solve takes at most a
#: few steps, so its gaps are upper bounds good to a few µm where it matters.
COARSE_MARGIN = 1e-4
#: The locus solves' steps at most for :func:`valleys` (seeds, refined where they are followed).
VALLEY_STEPS = 1
#: Parts into which the fine pass splits a coarse interval where g may be low (1.5 mm / 15 = 0.1 mm).
FINE_SPLIT = 15
#: The fine pass's locus solves: steps at most (they start from their neighbours' angles).
FINE_STEPS = 2
#: Profile points searched reach this far (m) beyond the rail's sampled lateral extent.
LATERAL_MARGIN = 0.005
#: Points per segment (part) sampled for the rail's lateral extent.
EXTENT_SAMPLES = 17
#: Trials of the shrinking of an interval that hides a minimum (``_hidden_minima``).
HIDDEN_STEPS = 8
#: Two candidates closer than this along the profile (m) are one place.
SAME_PLACE = 1e-6
#: Rise of the gap (m) between two local minima below which they are one contact: the shallower one is a
#: shoulder of the deeper one's valley, and the two patches are one as soon as it is pressed in that far.
SEPARATION = 2e-6
#: Locus points sampled between two minima for the ridge between them, and their solves' steps at most.
RIDGE_POINTS = 15
RIDGE_STEPS = 10


# ====================================================================== records


class CoarseGap(NamedTuple):
    """Step 1: the locus gap g and its slope g′ on the grid, n positions × M profile points.

    ``s`` the grid of each position (n, M), increasing, NaN-padded at the end
    (the fine pass adds different points per position); ``G``, ``D`` (g′),
    ``phi`` (φ*), shape (n, M), NaN where the point was not searched, its
    circle has no rail, or it is padding; ``valid``
    where both g and g′ are known; ``lowest`` (n,) the lowest g of each
    position; ``F`` (n, M) ∂G/∂φ where each solve stopped (``_at_edges``).
    """

    s: np.ndarray
    G: np.ndarray
    D: np.ndarray
    phi: np.ndarray
    valid: np.ndarray
    lowest: np.ndarray
    F: np.ndarray


class Candidates(NamedTuple):
    """Steps 2–3: places (s, φ) that may be minima, flat over the positions and ordered by position.

    ``p`` the position of each, ``sample`` where it is only the lowest grid
    point (it stands in for a minimum the brackets missed).
    """

    p: np.ndarray
    s: np.ndarray
    phi: np.ndarray
    sample: np.ndarray

    @classmethod
    def by_position(cls, *groups):
        """The candidates of several groups, gathered by position (stable: within one, in group order)."""
        joined = cls(*(np.concatenate(fields) for fields in zip(*groups)))
        order = np.argsort(joined.p, kind="stable")
        return cls(*(v[order] for v in joined))


class Finalists(NamedTuple):
    """Step 4: every candidate solved tightly: its profile point, locus and wheel tangents."""

    points: ProfilePoints
    locus: Locus
    tangents: WheelTangents


# ====================================================================== step 1: the coarse pass


def _samples(wheel, ds):
    n = max(int(math.ceil(wheel.length / ds)), 3)
    return np.linspace(0.0, wheel.length, n + 1)


def _lateral_extent(surface, S, window):
    """(y_min, y_max) of the rail's material within ``window`` of each S (m); NaN where none.

    Sampled with ``local_point`` on ``EXTENT_SAMPLES`` points of every segment
    (part) at S − window, S − window/2, …, S + window (within ``S_range``): a
    part's ends (``segment_boundaries``) need not be its lateral extremes in
    parts mode, and a nose may begin ahead of the wheel centre.
    """
    S, back = np.unique(S, return_inverse=True)             # a table's positions share their S
    lo, hi = surface.S_range
    m = surface.n_segments
    shifts = np.linspace(-1.0, 1.0, 5) * window
    Sq = np.clip(S[:, None] + shifts[None, :], lo, hi)                     # (n, 5)
    t = np.linspace(0.0, 1.0, EXTENT_SAMPLES)
    seg = np.repeat(np.arange(m), EXTENT_SAMPLES)
    tt = np.tile(t, m)
    with np.errstate(invalid="ignore"):
        y = surface.local_point(seg[None, None, :], tt[None, None, :], Sq[:, :, None])[..., 0]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)      # all-NaN rows: no material there
        return np.nanmin(y, axis=(1, 2))[back], np.nanmax(y, axis=(1, 2))[back]


def _over_the_rail(pl, s_grid, y_lo, y_hi):
    """(n, M) mask of the profile points whose place at x = 0 (exact without yaw) lies over the rail."""
    wheel = pl.wheel
    yw_grid, _ = wheel.point(s_grid)
    Ypos = (pl.C[:, None, 1] + pl.R[:, None, 1, 1] * (yw_grid[None, :] - pl.pivot[:, None])
            + pl.R[:, None, 1, 2] * (-(pl.R0 - wheel.point(s_grid)[1]))[None, :])
    inside = (Ypos >= y_lo[:, None] - LATERAL_MARGIN) & (Ypos <= y_hi[:, None] + LATERAL_MARGIN)
    return inside & np.isfinite(y_lo)[:, None]


def _coarse_pass(pl, query, fine=True, steps=COARSE_STEPS):
    """Step 1 (module docstring): g and g′ on the coarse grid, at every position; a ``CoarseGap``
    (without ``fine``, the coarse grid alone: no fine pass), each locus solved in ``steps`` at most.

    Raises ContactError for a position where no profile point meets the rail.
    """
    s_grid = _samples(pl.wheel, GRID_SPACING)
    n, M = query.size, s_grid.size
    y_lo, y_hi = _lateral_extent(pl.surface, query.S, X_FRACTION * pl.R0)
    P, I = np.nonzero(_over_the_rail(pl, s_grid, y_lo, y_hi))
    g = pl.points(P, s_grid[I])
    _, _, zero = pl.phi_bounds(P, g)
    r = solve_locus(pl, P, g, zero, COARSE_TOL_PHI, maxit=steps)
    G = np.full((n, M), np.nan)
    D = np.full((n, M), np.nan)
    PH = np.full((n, M), np.nan)
    FF = np.full((n, M), np.nan)
    v = r.valid
    G[P[v], I[v]] = r.G[v]
    D[P[v], I[v]] = r.Gs[v]
    PH[P[v], I[v]] = r.phi[v]
    FF[P[v], I[v]] = r.F[v]
    valid = np.isfinite(G) & np.isfinite(D)
    if not np.all(valid.any(axis=1)):
        i = int(np.argmin(valid.any(axis=1)))
        raise _never_meets(pl.wheel, query, i, y_lo[i], y_hi[i])
    s_all = np.broadcast_to(s_grid, (n, M))
    lowest = np.where(valid, G, np.inf).min(axis=1)
    coarse = CoarseGap(s_all, G, D, PH, valid, lowest, FF)
    return _fine_pass(pl, coarse, query.near) if fine else coarse


def _fine_pass(pl, coarse, near):
    """Step 1b: the coarse grid refined to ``FINE_SPLIT`` parts in every interval where g may come within
    ``near`` of the lowest point; a ``CoarseGap`` whose grid differs per position (padded with NaN).

    An interval [a, b] is refined when min(g(a), g(b)) − (b − a)(|g′(a)| + |g′(b)|)/4 is within ``near``
    (and ``COARSE_MARGIN``) of the lowest grid value, or when the rail begins or ends inside it: on a
    measured or worn profile a dip of g can be narrower than the coarse spacing (a noisy, steep gauge
    face), and so can the run of rail at its end. The new points' loci start from their ends' angles.
    """
    s, G, D, PH, valid, lowest, FF = coarse
    n, M = G.shape
    h = s[:, 1:] - s[:, :-1]
    g0, g1 = np.where(valid, G, np.inf)[:, :-1], np.where(valid, G, np.inf)[:, 1:]
    d0, d1 = np.where(valid, np.abs(D), 0.0)[:, :-1], np.where(valid, np.abs(D), 0.0)[:, 1:]
    lb = np.minimum(g0, g1) - 0.25 * h * (d0 + d1)
    edge = valid[:, :-1] != valid[:, 1:]
    pick = (lb <= lowest[:, None] + near + COARSE_MARGIN) & (valid[:, :-1] | valid[:, 1:])
    P, I = np.nonzero(pick | (edge & (np.minimum(g0, g1) <= lowest[:, None] + near + COARSE_MARGIN)))
    if P.size == 0:
        return coarse
    w = np.arange(1, FINE_SPLIT) / FINE_SPLIT
    Pf = np.repeat(P, w.size)
    Sf = (s[P, I][:, None] + w[None, :] * h[P, I][:, None]).ravel()
    pa, pb = PH[P, I], PH[P, I + 1]
    pa, pb = np.where(np.isfinite(pa), pa, pb), np.where(np.isfinite(pb), pb, pa)
    phi0 = (pa[:, None] + w[None, :] * (pb - pa)[:, None]).ravel()
    g = pl.points(Pf, Sf)
    r = _lower_branch(pl, Pf, g, phi0, COARSE_TOL_PHI, FINE_STEPS)
    ok = r.valid & np.isfinite(r.G) & np.isfinite(r.Gs)
    # merge, per position in increasing s: the coarse columns and the new points, padded at the end
    Pm = np.concatenate([np.repeat(np.arange(n), M), Pf])
    Sm = np.concatenate([s.ravel(), Sf])
    order = np.lexsort((Sm, Pm))
    Pm = Pm[order]
    counts = np.bincount(Pm, minlength=n)
    col = np.arange(Pm.size) - np.repeat(np.cumsum(counts) - counts, counts)
    Mn = int(counts.max())
    out = [np.full((n, Mn), np.nan) for _ in range(5)]
    new = [Sf] + [np.where(ok, v, np.nan) for v in (r.G, r.Gs, r.phi, r.F)]
    for dst, a, b in zip(out, (s, G, D, PH, FF), new):
        dst[Pm, col] = np.concatenate([a.ravel(), b])[order]
    valid_n = np.isfinite(out[1]) & np.isfinite(out[2])
    low = np.where(valid_n, out[1], np.inf).min(axis=1)
    _at_edges(pl, out, valid_n, low, near)
    return CoarseGap(*out[:4], valid_n, low, out[4])


def _lower_branch(pl, p, g, phi0, tol, maxit, edge=False):
    """The locus of pairs solved from two starts, φ0 and the circle's bottom (x = 0), the lower G kept.

    A circle over the end of a rail, or over a rail rising fast along x, can
    have two low points (one inside, one at the rail's edge); the start
    decides which a solve reaches, and starts interpolated between
    neighbours can both miss the lower. Where the two starts lie within
    ``tol`` of each other they are one start, solved once.
    """
    k = p.size
    _, _, zero = pl.phi_bounds(p, g)
    two = np.flatnonzero(~(np.abs(phi0 - zero) <= tol))
    g2 = ProfilePoints(*(np.concatenate([v, v[two]]) for v in g))
    r = solve_locus(pl, np.concatenate([p, p[two]]), g2, np.concatenate([phi0, zero[two]]), tol, maxit=maxit,
                    multistart=True, edge=edge)
    G = np.where(r.valid & np.isfinite(r.G), r.G, np.inf)
    at = np.arange(k)
    at[two] = np.where(G[k:] < G[two], k + np.arange(two.size), two)
    return r.take(at)


def _at_edges(pl, grid, valid, low, near):
    """Grid points within ``near`` whose loose solve stopped short of ∂G/∂φ = 0 (the rail's edge crosses the
    circle, or the solve is not done yet) solved tightly, with the slope of g along the edge there (in place:
    ``grid`` = [s, G, D, φ, F] of shape (n, M), F = ∂G/∂φ where each solve stopped)."""
    s, G, D, PH, FF = grid
    P, J = np.nonzero(valid & (G <= low[:, None] + near + COARSE_MARGIN) & (np.abs(FF) > EDGE_F))
    if P.size == 0:
        return
    r = solve_locus(pl, P, pl.points(P, s[P, J]), PH[P, J], TOL_PHI, multistart=False, edge=True)
    ok = r.valid & np.isfinite(r.G) & np.isfinite(r.Gs)
    G[P[ok], J[ok]], D[P[ok], J[ok]], PH[P[ok], J[ok]] = r.G[ok], r.Gs[ok], r.phi[ok]
    FF[P[ok], J[ok]] = r.F[ok]


def _never_meets(wheel, query, i, y_lo, y_hi):
    """The ContactError of position i, whose wheel meets no rail (the rail's extent y_lo .. y_hi, or NaN)."""
    y = query.y[i]
    ylo, yhi = wheel.y_range
    return ContactError(
        f"the wheel never meets the rail at y = {y:.6g} m: its profile spans y = "
        f"{y + ylo:.6g} .. {y + yhi:.6g} m and the rail y = {y_lo:.6g} .. {y_hi:.6g} m"
        if np.isfinite(y_lo) else
        f"the wheel never meets the rail at y = {y:.6g} m: no rail under any point of "
        "its profile", S=float(query.S[i]),
        fix="place the wheel over the rail (check y, the wheel's side, and the profile's origin)")


# ====================================================================== steps 2 and 3: candidates


def _candidates(pl, coarse, near):
    """Steps 2 and 3: every place that may be a minimum within ``near``, refined; a ``Candidates``.

    In order per position: the refined brackets (sign changes of g′, then
    hidden minima), the run ends, intervals still shrinking, the lowest grid
    point.
    """
    G, D, valid = coarse.G, coarse.D, coarse.valid
    both = valid[:, :-1] & valid[:, 1:]
    sc = both & (((D[:, :-1] < 0) & (D[:, 1:] >= 0)) | ((D[:, :-1] <= 0) & (D[:, 1:] > 0)))
    brackets = _sign_change_brackets(coarse, sc, near)
    groups = []
    # minima hidden inside an interval without a sign change (a dip, a hump and a second dip in 1.5 mm)
    G0, G1, D0, D1 = G[:, :-1], G[:, 1:], D[:, :-1], D[:, 1:]
    hid = both & ~sc & (((D0 < 0) & (G1 > G0)) | ((D1 > 0) & (G0 > G1)))
    hid &= np.minimum(G0, G1) <= coarse.lowest[:, None] + near + COARSE_MARGIN
    ph, ih = np.nonzero(hid)
    stuck = None
    if ph.size:
        hidden, stuck = _hidden_minima(pl, ph, coarse.s[ph, ih], coarse.s[ph, ih + 1], coarse.phi[ph, ih],
                                       coarse.phi[ph, ih + 1])
        brackets = Brackets.join(brackets, hidden)
    if brackets.p.size:
        refined = refine_brackets(pl, brackets, TOL_S, TOL_PHI)
        k = np.flatnonzero(refined.found)
        groups.append(_group(brackets.p[k], refined.s[k], refined.phi[k]))
    groups.append(_run_ends(pl, coarse, near))
    if stuck is not None:
        groups.append(stuck)
    # the lowest sample always competes (a flat, degenerate minimum has no sign change)
    n = coarse.G.shape[0]
    jmin = np.argmin(np.where(valid, G, np.inf), axis=1)
    groups.append(_group(np.arange(n), coarse.s[np.arange(n), jmin], coarse.phi[np.arange(n), jmin], sample=True))
    return Candidates.by_position(*groups)


def _group(p, s, phi, sample=False):
    """Candidates of one kind (all samples, or none)."""
    return Candidates(p, np.asarray(s, dtype=float), np.asarray(phi, dtype=float), np.full(p.size, sample))


def _sign_change_brackets(coarse, sc, near):
    """The grid intervals where g′ changes sign from − to + and g may fall within ``near`` of the lowest."""
    pp, ii = np.nonzero(sc)
    s0, s1 = coarse.s[pp, ii], coarse.s[pp, ii + 1]
    g0, g1 = coarse.G[pp, ii], coarse.G[pp, ii + 1]
    d0, d1 = coarse.D[pp, ii], coarse.D[pp, ii + 1]
    with np.errstate(divide="ignore", invalid="ignore"):
        sx = (g1 - g0 + d0 * s0 - d1 * s1) / (d0 - d1)
    lb = np.where(np.isfinite(sx), g0 + d0 * (np.clip(sx, s0, s1) - s0), np.minimum(g0, g1))
    lb = np.minimum(lb, np.minimum(g0, g1))
    need = lb <= coarse.lowest[pp] + near + COARSE_MARGIN
    return Brackets(pp, s0, s1, g0, g1, d0, d1, coarse.phi[pp, ii], coarse.phi[pp, ii + 1]).take(need)


def _run_ends(pl, coarse, near):
    """Candidates where g falls towards the end of a run of rail: the profile's end, or the rail's (found)."""
    G, D, valid = coarse.G, coarse.D, coarse.valid
    n, M = G.shape
    prev_valid = np.concatenate([np.zeros((n, 1), bool), valid[:, :-1]], axis=1)
    next_valid = np.concatenate([valid[:, 1:], np.zeros((n, 1), bool)], axis=1)
    start = valid & ~prev_valid & (D > 0)
    stop = valid & ~next_valid & (D < 0)
    low = G <= coarse.lowest[:, None] + near + COARSE_MARGIN
    (q0, j0), (q1, j1) = np.nonzero(start & low), np.nonzero(stop & low)
    q, j = np.concatenate([q0, q1]), np.concatenate([j0, j1])
    kind = np.concatenate([np.full(q0.size, -1), np.full(q1.size, 1)])
    s_end = coarse.s[q, j].copy()
    at_profile_end = ((kind == -1) & (s_end <= 0.0)) | ((kind == 1) & (s_end >= pl.wheel.length))
    phi_end = coarse.phi[q, j].copy()
    e = np.flatnonzero(~at_profile_end)
    if e.size:
        s_end[e], phi_end[e] = find_edge(pl, q[e], s_end[e], coarse.s[q[e], j[e] + kind[e]], phi_end[e])
    return _group(q, s_end, phi_end)


def _hidden_minima(pl, p, a, b, pa, pb):
    """Brackets [a′, b′] with g′(a′) < 0 < g′(b′) inside grid intervals whose slopes do not change sign.

    Between two grid points a minimum, a hump and the rise into a second
    minimum can all fit: g′ < 0 at both ends (or > 0 at both), so no sign
    change shows it, yet g(b) > g(a) with g′(a) < 0 (or g(a) > g(b) with
    g′(b) > 0) proves that the lowest g on [a, b] is inside, a local
    minimum. The ends are first solved tightly (the coarse values may be off
    by µm, as much as such a dip), then the interval is shrunk: the cubic
    through both ends' values and slopes gives a trial point c (kept at
    least a tenth of the interval from either end); of [a, c] and [c, b]
    the one that still proves an inner minimum is kept, the one with the
    lower end when both do, until the slopes at its ends change sign.

    Returns the brackets (for :func:`~switchsurf.contact.locus.refine_brackets`)
    and, as candidates, the lower end of each interval that was still
    shrinking after ``HIDDEN_STEPS`` trials.
    """
    def solve(q, s, phi0):
        r = _lower_branch(pl, q, pl.points(q, s), phi0, TOL_PHI, LOCUS_STEPS, edge=True)
        ok = r.valid & np.isfinite(r.G) & np.isfinite(r.Gs)
        return np.where(ok, r.G, np.nan), np.where(ok, r.Gs, np.nan), r.phi

    def proves(ga, da, gb, db):
        return ((da < 0) & (db > 0)) | ((da < 0) & (gb >= ga)) | ((db > 0) & (ga >= gb))

    a, b = a.astype(float), b.astype(float)
    ga, da, pa = solve(p, a, pa)
    gb, db, pb = solve(p, b, pb)
    live = proves(ga, da, gb, db)
    for _ in range(HIDDEN_STEPS):
        live &= ~((da < 0) & (db > 0))
        k = np.flatnonzero(live)
        if k.size == 0:
            break
        sc, w = _hermite_minimum(a[k], b[k], ga[k], gb[k], da[k], db[k])
        gc, dc, pc = solve(p[k], sc, (1 - w) * pa[k] + w * pb[k])
        lk = proves(ga[k], da[k], gc, dc)
        rk = proves(gc, dc, gb[k], db[k])
        left = lk & (~rk | (np.minimum(ga[k], gc) <= np.minimum(gc, gb[k])))
        right = rk & ~left
        kl, kr = k[left], k[right]
        b[kl], gb[kl], db[kl], pb[kl] = sc[left], gc[left], dc[left], pc[left]
        a[kr], ga[kr], da[kr], pa[kr] = sc[right], gc[right], dc[right], pc[right]
        live[k[~(left | right)]] = False       # a failed solve: give up on that interval
    bracket = (da < 0) & (db > 0)
    j = np.flatnonzero(bracket)
    st = np.flatnonzero(live & ~bracket)
    use_a = ga[st] <= gb[st]
    stuck = _group(p[st], np.where(use_a, a[st], b[st]), np.where(use_a, pa[st], pb[st]))
    return Brackets(p[j], a[j], b[j], ga[j], gb[j], da[j], db[j], pa[j], pb[j]), stuck


def _hermite_minimum(a, b, ga, gb, da, db):
    """The trial point c of ``_hidden_minima`` in [a, b], and its place w = (c − a)/(b − a) in [0.1, 0.9].

    The minimum of the cubic Hermite through both ends' values and slopes:
    in w, with A = h·da, B = h·db, Δ = gb − ga (h = b − a),
    h·p′ = A + (6Δ − 4A − 2B)w + 3(A + B − 2Δ)w², at the root where p′ goes
    from − to + (p″ = c1 + 2 c2 w > 0).
    """
    h = b - a
    dA, dB, dl = da * h, db * h, gb - ga
    c2, c1, c0 = 3 * (dA + dB - 2 * dl), 6 * dl - 4 * dA - 2 * dB, dA
    with np.errstate(divide="ignore", invalid="ignore"):
        disc = np.sqrt(np.maximum(c1 * c1 - 4 * c2 * c0, 0.0))
        w = np.where(np.abs(c2) > 1e-300, (-c1 + disc) / (2 * c2), -c0 / c1)
    w = np.clip(np.where(np.isfinite(w), w, 0.5), 0.1, 0.9)
    return a + w * h, w


# ====================================================================== step 4: the contacts


def _finalists(pl, cands):
    """Every candidate's locus solved tightly (its last evaluation is at the φ returned), with its tangents."""
    points = pl.points(cands.p, cands.s)
    locus = solve_locus(pl, cands.p, points, cands.phi, TOL_PHI, multistart=False)
    return Finalists(points, locus, pl.tangents(cands.p, points, locus.phi))


def _within_near(cands, G, n, near):
    """Per position, the candidates within ``near`` of its lowest, deepest first, each place once.

    Returns the kept candidates' indices of each position and each position's lowest gap.
    """
    starts = np.searchsorted(cands.p, np.arange(n + 1))
    lists, g_mins = [], []
    for i in range(n):
        k0 = int(starts[i])
        Gi = G[k0:int(starts[i + 1])]
        ok = np.isfinite(Gi)
        order = np.argsort(np.where(ok, Gi, np.inf), kind="stable")
        g_min = float(Gi[order[0]])
        kept = []
        for o in order:
            if not ok[o] or Gi[o] - g_min > near:
                continue
            kk = k0 + o
            if any(abs(cands.s[kk] - cands.s[c]) < SAME_PLACE for c in kept):
                continue
            if cands.sample[kk] and kept:
                continue                          # a sample point only stands in for a missed minimum
            kept.append(kk)
        lists.append(kept)
        g_mins.append(g_min)
    return lists, g_mins


def _grid_ridge(coarse, P, sa, sb):
    """Highest g of the grid strictly between arc lengths sa and sb at positions P (k,); +inf where a grid
    point there has no rail under its circle (a padding point, beyond the grid, counts for nothing)."""
    lo, hi = np.minimum(sa, sb), np.maximum(sa, sb)
    out = np.full(P.size, -np.inf)
    for c0 in range(0, P.size, 512):                      # (pairs × grid points) in chunks
        q = slice(c0, c0 + 512)
        s = coarse.s[P[q]]
        between = (s > lo[q, None]) & (s < hi[q, None])
        g = np.where(coarse.valid[P[q]], coarse.G[P[q]], np.inf)
        out[q] = np.max(np.where(between, g, -np.inf), axis=1)
    return out


def _ridges(pl, coarse, lists, s, phi, G):
    """Highest locus gap between every two candidates of a position: a dict {(k1, k2): g_max}, both orders.

    Between neighbours along the profile (candidates ordered by arc length)
    the locus g(s) is solved at ``RIDGE_POINTS`` points evenly between their
    arc lengths (to ``COARSE_TOL_PHI`` or in ``RIDGE_STEPS`` steps: an upper
    bound, nm from the truth, for a threshold of µm), and the grid's points
    between them are read (``_grid_ridge``); a point whose circle has no rail
    counts as an infinitely high ridge (two rails, or two parts, with no rail
    between). The ridge between two candidates further apart is the highest
    of the neighbours' ridges between them.
    """
    ordered = [sorted(kept, key=lambda k: s[k]) for kept in lists]
    pairs = [(i, a, b) for i, kept in enumerate(ordered) for a, b in zip(kept[:-1], kept[1:])]
    out = {}
    if not pairs:
        return out
    P = np.array([q[0] for q in pairs])
    A = np.array([q[1] for q in pairs])
    B = np.array([q[2] for q in pairs])
    w = np.linspace(0.0, 1.0, RIDGE_POINTS + 2)[1:-1]
    sw = s[A][:, None] + w[None, :] * (s[B] - s[A])[:, None]
    phi0 = phi[A][:, None] + w[None, :] * (phi[B] - phi[A])[:, None]
    pp = np.repeat(P, RIDGE_POINTS)
    r = solve_locus(pl, pp, pl.points(pp, sw.ravel()), phi0.ravel(), COARSE_TOL_PHI, maxit=RIDGE_STEPS)
    g = np.where(r.valid & np.isfinite(r.G), r.G, np.inf).reshape(sw.shape)
    top = np.maximum(np.maximum(g.max(axis=1), _grid_ridge(coarse, P, s[A], s[B])), np.maximum(G[A], G[B]))
    step = dict(zip(zip(A.tolist(), B.tolist()), top.tolist()))
    for kept in ordered:
        for i, a in enumerate(kept):
            v = -np.inf
            for b0, b in zip(kept[i:-1], kept[i + 1:]):
                v = max(v, step[b0, b])
                out[a, b] = out[b, a] = v
    return out


def _touches(pl, query, coarse, cands, final):
    """Step 4: the FirstTouch of each position: its minima within ``near``, shoulders of deeper ones dropped."""
    G = final.locus.G
    lists, g_mins = _within_near(cands, G, query.size, query.near)
    ridge = _ridges(pl, coarse, lists, cands.s, final.locus.phi, G)
    touches = []
    for i, kept in enumerate(lists):
        chosen = []
        for kk in kept:
            if any(ridge[c, kk] - G[kk] < SEPARATION for c in chosen):
                continue                          # a shoulder of a deeper contact's valley, not a patch of its own
            chosen.append(kk)
        contacts = [pl.contact(i, kk, final.points, final.locus, final.tangents, g_mins[i]) for kk in chosen]
        touches.append(FirstTouch(dz=-g_mins[i], contacts=contacts, S=float(query.S[i]), shift=float(query.y[i]),
                                  roll=float(query.roll[i]), yaw=float(query.yaw[i]),
                                  pivot_y=float(query.pivot[i]) if query.pivot_given else None, near=query.near))
    return touches


def _search(surface, wheel, query):
    """First touch at every position of a :class:`~switchsurf.contact.placement.Query`: a list of FirstTouch."""
    pl = Placement(surface, wheel, query)
    coarse = _coarse_pass(pl, query)
    cands = _candidates(pl, coarse, query.near)
    return _touches(pl, query, coarse, cands, _finalists(pl, cands))


def valleys(surface, wheel, query, margin=COARSE_MARGIN):
    """The coarse pass's valleys: seeds for :mod:`~switchsurf.contact.tracking`, not an answer.

    The grid points of step 1 (without the fine pass) that lie no higher
    than their neighbours (a point whose circle has no rail counts as
    infinitely high) and within ``margin`` of the lowest.

    Parameters
    ----------
    surface : RunningSurface
        The rail.
    wheel : WheelProfile
        The wheel.
    query : Query
        The positions (:func:`~switchsurf.contact.placement.check_query`).
    margin : float
        Height (m) above the lowest grid point within which valleys are kept.

    Returns
    -------
    p, s, x : ndarray, shape (m,)
        Position, arc length along the wheel profile (m) and place ahead of
        the wheel centre (m) of each valley's lowest grid point, ordered by position.

    Raises
    ------
    ContactError
        A position where no profile point meets the rail.
    """
    pl = Placement(surface, wheel, query)
    c = _coarse_pass(pl, query, fine=False, steps=VALLEY_STEPS)
    G = np.where(c.valid, c.G, np.inf)
    pad = np.full((G.shape[0], 1), np.inf)
    left, right = np.concatenate([pad, G[:, :-1]], axis=1), np.concatenate([G[:, 1:], pad], axis=1)
    P, J = np.nonzero(np.isfinite(G) & (G <= left) & (G <= right) & (G <= c.lowest[:, None] + margin))
    s, phi = c.s[P, J], c.phi[P, J]
    g = pl.points(P, s)
    R = pl.R[P]
    x = R[:, 0, 0] * g.rho * np.sin(phi) + R[:, 0, 1] * g.eta - R[:, 0, 2] * g.rho * np.cos(phi)
    return P, s, x


# ====================================================================== public


def first_touch(surface, wheel, S, y=0.0, *, roll=0.0, yaw=0.0, pivot_y=None, near=0.0005):
    """Where and how high a wheel first touches a running surface.

    The wheel is placed at track position S with lateral shift y, rolled and
    yawed about its wheelset centre, and lowered vertically until it touches:
    ``dz = −min G(s, φ)`` over the wheel's surface (module docstring).

    Parameters
    ----------
    surface : SwitchSurface or PartsSurface
        The running surface; its track frame is the frame of everything here.
    wheel : WheelProfile
        The wheel (:func:`switchsurf.read_wheel`).
    S : float
        Track position of the wheel centre (m), within ``surface.S_range``.
    y : float
        Lateral shift of the wheel (m, to the left). With y = dz = roll =
        yaw = 0 the wheel's profile origin sits on the rail's profile origin
        (y = z = 0) at S.
    roll, yaw : float
        Rotation R = Rx(roll)·Rz(yaw) of the wheel about its wheelset centre
        (rad, right-handed about the track frame's x and z; CONTACT's yaw,
        about its downward z, is −yaw).
    pivot_y : float, optional
        Lateral place of the wheelset centre at y = 0, from the rail's
        profile origin (m); it moves with y. Needed only when roll or yaw is
        non-zero (e.g. 0.75 for CONTACT's right wheel 750 mm from the track
        centre).
    near : float
        Second and further local minima of the gap are reported when their
        gap is at most ``near`` (m), default 0.5 mm, and the gap rises by at
        least ``SEPARATION`` (2 µm) between them and every deeper contact
        (a shallower dip in the side of a deeper valley is part of that
        contact, see the module docstring).

    Returns
    -------
    FirstTouch
        ``dz`` (m) and ``contacts`` (deepest first).

    Raises
    ------
    DomainError
        S outside the surface.
    ContactError
        roll or yaw without pivot_y; a wheel that never meets the rail at
        this position (no lateral overlap, or no rail under its profile).

    Examples
    --------
    CONTACT's S1002 wheel on its artificial crossing nose rising 1:10 (its
    test ``cross_locus``: first touch 2.1612 mm up, 45.76 mm ahead):

    >>> import pathlib, warnings
    >>> import switchsurf as ss
    >>> data = pathlib.Path(ss.__file__).parent / "data" / "contact"
    >>> with warnings.catch_warnings():
    ...     warnings.simplefilter("ignore")
    ...     surf = ss.SwitchSurface.from_slices(data / "cross_nose.slcs")
    >>> wheel = ss.read_wheel(data / "MBench_S1002_v3.prw", nominal_radius=0.46, side="right")
    >>> touch = ss.first_touch(surf, wheel, 0.0)
    >>> print(f"{touch.dz * 1e3:.4f} mm, {touch.contacts[0].x_wheel * 1e3:.2f} mm ahead")
    2.1612 mm, 45.76 mm ahead
    """
    if np.ndim(S) or np.ndim(y) or np.ndim(roll) or np.ndim(yaw):
        raise ContactError("first_touch places one wheel: S, y, roll and yaw must be scalars",
                           fix="use contact_scan for many positions")
    return _search(surface, wheel, check_query(surface, wheel, S, y, roll, yaw, pivot_y, near))[0]


#: Positions per chunk when a progress is reported: small enough for the bar to move, as fast as larger
#: chunks on the demo switch (32 to 256 positions take the same time per position; 8 take twice as long).
PROGRESS_CHUNK = 32


def contact_scan(surface, wheel, S, y=0.0, *, roll=0.0, yaw=0.0, pivot_y=None, near=0.0005, chunk=256,
                 progress=None):
    """First touch at many positions, vectorised: :func:`first_touch` for each.

    Parameters
    ----------
    surface : SwitchSurface or PartsSurface
        The running surface, as for :func:`first_touch`.
    wheel : WheelProfile
        The wheel, as for :func:`first_touch`.
    S, y : array_like
        Positions (m), broadcast together to shape (n,) (flattened).
    roll, yaw : float or array_like
        The wheel's rotation (rad), as for :func:`first_touch`; arrays are
        broadcast with S and y, one value per position.
    pivot_y : float or array_like, optional
        Lateral place of the wheelset centre (m), as for :func:`first_touch`;
        may be one per position.
    near : float
        Gap (m) within which further contacts are reported, as for
        :func:`first_touch`.
    chunk : int
        Positions searched together (memory ~ chunk × 100 profile points).
    progress : callable or bool, optional
        Called as ``progress(done, total, "first touch")`` before the first
        chunk and after each (:mod:`switchsurf.progress`; e.g.
        ``switchsurf.progress.stderr_bar()``, or True for one); with a progress the chunks
        hold at most ``PROGRESS_CHUNK`` (32) positions. Default: silent.

    Returns
    -------
    ContactScan
        Per position: ``dz``, the first contact's ``x``, ``y``, ``z``,
        ``angle``, ``y_wheel``, ``n_contacts`` and the second contact's gap;
        ``touches`` holds every :class:`FirstTouch`.

    Raises
    ------
    DomainError
        An S outside the surface.
    ContactError
        As for :func:`first_touch`, at the first position where it happens;
        positions that do not broadcast together; ``chunk`` not a whole
        number >= 1.

    Notes
    -----
    Positions are independent: a transfer from one rail to another (stock
    rail to blade, wing rail to nose) shows as a jump of ``y`` between
    neighbouring positions, with ``n_contacts == 2`` around it. Each
    position's result is the same whatever the chunks (bit for bit).
    """
    query = check_query(surface, wheel, S, y, roll, yaw, pivot_y, near)
    report = as_progress(progress)
    touches = []
    step = count(chunk, "chunk", minimum=1, error=ContactError)
    if report is not silent:
        step = min(step, PROGRESS_CHUNK)
    report(0, query.size, "first touch")
    for c0 in range(0, query.size, step):
        touches += _search(surface, wheel, query.part(slice(c0, c0 + step)))
        report(len(touches), query.size, "first touch")

    def first(attr):
        return np.array([getattr(t.contacts[0], attr) for t in touches], dtype=float)

    return ContactScan(S=query.S, shift=query.y, dz=np.array([t.dz for t in touches]), x=first("x"), y=first("y"),
                       z=first("z"), angle=first("angle"), y_wheel=first("y_wheel"),
                       n_contacts=np.array([t.n_contacts for t in touches], dtype=int),
                       second_gap=np.array([t.contacts[1].gap if t.n_contacts > 1 else np.nan for t in touches]),
                       touches=touches)
