"""Brute-force first touch: the gap sampled densely and minimised by zooming grids (the slow reference).

The same gap G(s, φ) as :mod:`switchsurf.contact.search`, minimised without
the contact locus and without any derivative:

1. A coarse mesh of the wheel's lower surface (``ds`` in profile arc length
   s, ``dx`` along the circle, |x| <= 0.5·ρ) gives, per mesh column, the
   angle φ of its lowest point.
2. A fine grid of profile points every ``ds_fine`` (10 µm): on each point's
   circle, G is sampled at ``BAND_POINTS`` (17) angles in a band around
   the coarse columns' lowest φ (moved while the lowest sample sits at its
   edge), and the parabola through the lowest sample and its two
   neighbours gives the envelope e(s) = min_φ G(s, φ) — its vertex
   evaluated, kept only where G there is lower than the sample's (across a
   jump of the height a parabola's vertex means nothing). Where the lowest
   sample lies next to one with no rail (the circle's lowest point over the
   rail is the rail's edge), ``INNER_LEVELS`` zooming grids find the edge.
3. Every local minimum of e on the fine grid that may be a contact once
   refined (``_worth_refining``: not surely beyond ``near``, not surely a
   shoulder of a deeper one) is refined by nested zooming grids: in s over
   the two grid spacings around it (``ZOOM_POINTS`` points, then ± one
   spacing around the best, until the spacing is below ``tol``), each trial
   s with ``INNER_LEVELS`` zooming grids in φ over two band spacings around
   the seed's φ.
4. The minima within ``near`` are kept, deepest first, unless the envelope
   on the fine grid between one and a deeper one rises by less than
   ``SEPARATION`` above it (the search's rule for one contact; a grid point
   with no rail under its circle is an infinitely high ridge).

A zooming grid needs no derivative and finds a minimum at a crease or at
the rail's edge as well as a smooth one, so the only approximation is the
fine grid's spacing (and one band of angles per profile point, around the
coarse mesh's lowest):
two minima of e closer than 10 µm along the profile are one. It is slow:
about 20 evaluations of the rail height per 10 µm of wheel profile.

It shares with the search only the public geometry of
:mod:`switchsurf.contact.placement` (the query's checks, the placed wheel's
gap G and the Contact of a minimum), and answers with the same
:class:`~switchsurf.contact.results.FirstTouch`.
"""

from __future__ import annotations

import numpy as np

from .placement import X_FRACTION, ContactError, Placement, check_query
from .results import FirstTouch
from .search import SEPARATION

__all__ = ["first_touch_brute", "valley_depths", "BAND_POINTS", "ZOOM_POINTS"]

#: Angles sampled on each fine grid point's circle, evenly over its band.
BAND_POINTS = 17
#: Zooming grids in φ on each circle of step 3 (and at the rail's edges in step 2): 0.03 µm in x.
INNER_LEVELS = 5
#: Points of each zooming grid in s (step 3).
ZOOM_POINTS = 21


def first_touch_brute(surface, wheel, S, y=0.0, *, roll=0.0, yaw=0.0, pivot_y=None, near=0.0005,
                      ds=1e-3, dx=4e-3, tol=1e-9, ds_fine=1e-5):
    """First touch by brute force (module docstring); same arguments and result as ``first_touch``.

    Parameters
    ----------
    surface : SwitchSurface or PartsSurface
        The running surface; its track frame is the frame of everything here.
    wheel : WheelProfile
        The wheel (:func:`switchsurf.read_wheel`).
    S : float
        Track position of the wheel centre (m), within ``surface.S_range``.
    y : float
        Lateral shift of the wheel (m, to the left).
    roll, yaw : float
        Rotation Rx(roll)·Rz(yaw) of the wheel about its wheelset centre (rad).
    pivot_y : float, optional
        Lateral place of the wheelset centre at y = 0, from the rail's
        profile origin (m); needed only when roll or yaw is non-zero.
    near : float
        Further local minima of the gap within ``near`` (m) of the deepest
        are reported as contacts.
    ds, dx : float
        Coarse mesh spacing (m) along the profile's arc length and along the
        circle (dx/R0 in φ): where the bands of the fine grid start.
    tol : float
        Spacing (m, in s) at which the zooming grids in s stop.
    ds_fine : float
        Spacing (m) of the fine grid of profile points.

    Returns
    -------
    FirstTouch
        ``dz`` (m) and ``contacts`` (deepest first), as ``first_touch`` gives them.

    Raises
    ------
    DomainError
        S outside the surface.
    ContactError
        Arguments :func:`~switchsurf.contact.placement.check_query` refuses
        (roll or yaw without pivot_y, a wheel of the other side, ...); a
        wheel that never meets the rail at this position.
    """
    query = check_query(surface, wheel, S, y, roll, yaw, pivot_y, near)
    if query.size != 1:
        raise ValueError("first_touch_brute places one wheel")
    near = query.near
    pl = Placement(surface, wheel, query)
    phi_max = float(np.arcsin(X_FRACTION))
    s_f, e, phi_e, width = _envelope(pl, ds, dx, ds_fine, phi_max, 0.0, wheel.length)
    ef = np.where(np.isfinite(e), e, np.inf)
    if not np.isfinite(ef).any():
        raise ContactError(f"the wheel never meets the rail at S = {query.S[0]:.6g} m, y = {query.y[0]:.6g} m",
                           S=float(query.S[0]))
    left = np.concatenate([[np.inf], ef[:-1]])
    right = np.concatenate([ef[1:], [np.inf]])
    seeds = np.flatnonzero(np.isfinite(ef) & (ef < left) & (ef <= right))
    seeds = _worth_refining(ef, seeds, np.maximum(left, right)[seeds] - ef[seeds], near)
    s_c, phi_c, g_c = _refine(pl, s_f, phi_e, width, seeds, tol, phi_max)
    chosen = _contacts(ef, seeds, s_c, g_c, near)
    g_min = float(g_c.min())
    p = np.zeros(len(chosen), dtype=int)
    points = pl.points(p, s_c[chosen])
    values = pl.evaluate(p, points, phi_c[chosen])
    tangents = pl.tangents(p, points, phi_c[chosen])
    contacts = [pl.contact(0, k, points, values, tangents, g_min) for k in range(len(chosen))]
    return FirstTouch(dz=-g_min, contacts=contacts, S=float(query.S[0]), shift=float(query.y[0]),
                      roll=float(query.roll[0]), yaw=float(query.yaw[0]),
                      pivot_y=float(query.pivot[0]) if query.pivot_given else None, near=near)


def valley_depths(surface, wheel, touch, ds=1e-3, dx=4e-3, ds_fine=1e-5):
    """How deep each contact of a first touch lies in its own valley of the gap (m), first contact: infinity.

    Contact k's depth is the lowest, over the deeper contacts j < k, of the
    ridge between them — the highest envelope e(s) = min_φ G(s, φ) on the
    brute force's fine grid between their profile points, at least both
    their gaps — less contact k's gap. A contact whose depth is below
    ``SEPARATION`` would not have been listed; one only just above it may
    come and go with µm changes of the geometry.

    Parameters
    ----------
    surface : SwitchSurface or PartsSurface
        The running surface of ``touch``.
    wheel : WheelProfile
        The wheel of ``touch``.
    touch : FirstTouch
        A first touch (of :func:`first_touch_brute` or ``first_touch``) on
        this surface and wheel; its placement is read from it.
    ds, dx, ds_fine : float
        The grids (m) of :func:`first_touch_brute`.

    Returns
    -------
    ndarray, shape (n_contacts,)
        Depth of each contact (m), in the order of ``touch.contacts``.
    """
    query = check_query(surface, wheel, touch.S, touch.shift, touch.roll, touch.yaw, touch.pivot_y, touch.near)
    pl = Placement(surface, wheel, query)
    s = np.array([c.s_wheel for c in touch.contacts])
    gap = np.array([c.gap for c in touch.contacts])
    out = np.full(s.size, np.inf)
    if s.size < 2:
        return out
    s_f, e, _, _ = _envelope(pl, ds, dx, ds_fine, float(np.arcsin(X_FRACTION)), float(s.min()), float(s.max()))
    e = np.where(np.isfinite(e), e + touch.dz, np.inf)
    for k in range(1, s.size):
        for j in range(k):
            a, b = sorted((s[j], s[k]))
            between = (s_f > a) & (s_f < b)
            ridge = max(float(np.max(e[between], initial=-np.inf)), gap[j], gap[k])
            out[k] = min(out[k], ridge - gap[k])
    return out


def _gap(pl, s, phi):
    """G at points (s, φ) of the one placed wheel; +inf where there is no rail."""
    p = np.zeros(s.size, dtype=int)
    G = pl.evaluate(p, pl.points(p, s), phi).G
    return np.where(np.isfinite(G), G, np.inf)


def _envelope(pl, ds, dx, ds_fine, phi_max, s_lo, s_hi):
    """Steps 1 and 2: the fine grid s (m,) over [s_lo, s_hi], its envelope e and φ there (NaN: no rail), and
    each band's spacing.

    The band of a fine point is centred on the coarse columns' lowest φ on
    either side of it (interpolated), half as wide as one coarse step plus
    their difference; while its lowest sample is at the band's edge (and the
    edge is not |x| = 0.5·ρ), the band is moved by its half-width.
    """
    wheel, R0 = pl.wheel, pl.R0
    s_mesh = np.linspace(0.0, wheel.length, int(np.ceil(wheel.length / ds)) + 1)
    phi_mesh = np.linspace(-phi_max, phi_max, int(np.ceil(2 * phi_max * R0 / dx)) + 1)
    ss_, pp_ = np.meshgrid(s_mesh, phi_mesh, indexing="ij")
    Gc = _gap(pl, ss_.ravel(), pp_.ravel()).reshape(ss_.shape)
    has = np.isfinite(Gc).any(axis=1)
    best = phi_mesh[np.argmin(Gc, axis=1)]
    s_f = np.linspace(s_lo, s_hi, int(np.ceil((s_hi - s_lo) / ds_fine)) + 1)
    a = np.minimum(np.floor(s_f / (s_mesh[1] - s_mesh[0])).astype(int), s_mesh.size - 2)
    w = np.clip((s_f - s_mesh[a]) / (s_mesh[a + 1] - s_mesh[a]), 0.0, 1.0)
    ha, hb = has[a], has[a + 1]
    use = ha | hb
    pa = np.where(ha, best[a], best[a + 1])
    pb = np.where(hb, best[a + 1], best[a])
    centre = (1 - w) * pa + w * pb
    half = (phi_mesh[1] - phi_mesh[0]) + 0.5 * np.abs(pa - pb)
    e = np.full(s_f.size, np.nan)
    phi_e = np.full(s_f.size, np.nan)
    width = 2 * half / (BAND_POINTS - 1)
    rows = np.flatnonzero(use)
    for _ in range(8):
        if rows.size == 0:
            break
        lo = np.clip(centre[rows] - half[rows], -phi_max, phi_max)
        hi = np.clip(centre[rows] + half[rows], -phi_max, phi_max)
        t = np.linspace(0.0, 1.0, BAND_POINTS)
        PH = lo[:, None] + t[None, :] * (hi - lo)[:, None]
        G = _gap(pl, np.repeat(s_f[rows], BAND_POINTS), PH.ravel()).reshape(PH.shape)
        k = np.argmin(G, axis=1)
        e[rows], phi_e[rows] = _vertex(pl, s_f[rows], PH, G, k)
        width[rows] = (hi - lo) / (BAND_POINTS - 1)
        at_lo = (k == 0) & (lo > -phi_max) & np.isfinite(G[:, 0])
        at_hi = (k == BAND_POINTS - 1) & (hi < phi_max) & np.isfinite(G[:, -1])
        centre[rows] = np.where(at_lo, centre[rows] - half[rows], np.where(at_hi, centre[rows] + half[rows],
                                                                          centre[rows]))
        rows = rows[at_lo | at_hi]
    _edges(pl, s_f, e, phi_e, width, phi_max)
    return s_f, e, phi_e, width


def _edges(pl, s_f, e, phi_e, width, phi_max):
    """Where the lowest sample of a band lies next to a point with no rail (the circle's lowest point over the
    rail is at the rail's edge), zoom onto the edge: ``INNER_LEVELS`` grids of ``BAND_POINTS`` (in place)."""
    t = np.linspace(0.0, 1.0, BAND_POINTS)
    lo = np.clip(phi_e - width, -phi_max, phi_max)
    hi = np.clip(phi_e + width, -phi_max, phi_max)
    ok = np.isfinite(e)
    rows = np.flatnonzero(ok & ~(np.isfinite(_gap(pl, s_f, lo)) & np.isfinite(_gap(pl, s_f, hi))))
    a, b = lo[rows], hi[rows]
    for _ in range(INNER_LEVELS):
        if rows.size == 0:
            return
        PH = a[:, None] + t[None, :] * (b - a)[:, None]
        G = _gap(pl, np.repeat(s_f[rows], BAND_POINTS), PH.ravel()).reshape(PH.shape)
        k = np.argmin(G, axis=1)
        g = G[np.arange(k.size), k]
        better = g < e[rows]
        e[rows[better]], phi_e[rows[better]] = g[better], PH[np.arange(k.size), k][better]
        h = (b - a) / (BAND_POINTS - 1)
        a, b = np.maximum(phi_e[rows] - h, -phi_max), np.minimum(phi_e[rows] + h, phi_max)


def _vertex(pl, s, PH, G, k):
    """The lowest G of each row: at the vertex of ``_parabola``, evaluated, or sample k where that is lower
    (a parabola through samples either side of a jump of the rail's height has a vertex far below both)."""
    value, phi = _parabola(PH, G, k)
    ok = np.isfinite(phi)
    g = np.full(phi.shape, np.nan)
    g[ok] = _gap(pl, s[ok], phi[ok])
    r = np.arange(k.size)
    g0, ph0 = G[r, k], PH[r, k]
    use = ok & (g <= g0)
    return np.where(use, g, np.where(np.isfinite(g0), g0, np.nan)), np.where(use, phi, np.where(ok, ph0, np.nan))


def _parabola(PH, G, k):
    """Minimum of the parabola through sample k of each row and its neighbours (the sample itself at an edge)."""
    r = np.arange(PH.shape[0])
    g0 = G[r, k]
    ph0 = PH[r, k]
    inner = (k > 0) & (k < PH.shape[1] - 1)
    km, kp = np.clip(k - 1, 0, None), np.clip(k + 1, None, PH.shape[1] - 1)
    gm, gp = G[r, km], G[r, kp]
    h = PH[r, kp] - ph0
    with np.errstate(invalid="ignore", divide="ignore"):
        curv = gm - 2 * g0 + gp
        step = np.where(inner & np.isfinite(gm + gp) & (curv > 0) & (h > 0), 0.5 * h * (gm - gp) / curv, 0.0)
        value = np.where(step != 0, g0 + 0.25 * step * (gp - gm) / np.where(h > 0, h, 1.0), g0)
    value = np.minimum(value, g0)
    return np.where(np.isfinite(g0), value, np.nan), np.where(np.isfinite(g0), ph0 + step, np.nan)


def _zoom(f, lo, hi, tol, n=ZOOM_POINTS):
    """Minimise f over [lo, hi] by zooming grids: n points, then ± one spacing around the best, until the
    spacing is below tol; the best x and f(x) of each bracket (each shape (k,)).

    f takes an array (k, m) of trial points, one row per bracket, and gives their values.
    """
    t = np.linspace(0.0, 1.0, n)
    a, b = lo.astype(float), hi.astype(float)
    rows = np.arange(a.size)
    while True:
        X = a[:, None] + t[None, :] * (b - a)[:, None]
        F = f(X)
        k = np.argmin(F, axis=1)
        x, fx = X[rows, k], F[rows, k]
        h = (b - a) / (n - 1)
        if np.all(h < tol):
            return x, fx
        a, b = np.maximum(x - h, lo), np.minimum(x + h, hi)


def _refine(pl, s_f, phi_e, width, seeds, tol, phi_max):
    """Step 3: each seed refined by nested zooming grids; its s, φ and G (each shape (k,)).

    In s over [s_{i−1}, s_{i+1}] around seed i of the fine grid; each trial s
    minimised in φ over two band spacings either side of the seed's φ (two
    grids of ``BAND_POINTS``, then the parabola through the lowest three).
    """
    i = seeds
    lo_s = s_f[np.maximum(i - 1, 0)]
    hi_s = s_f[np.minimum(i + 1, s_f.size - 1)]
    lo_p = np.clip(phi_e[i] - 2 * width[i], -phi_max, phi_max)
    hi_p = np.clip(phi_e[i] + 2 * width[i], -phi_max, phi_max)
    t = np.linspace(0.0, 1.0, BAND_POINTS)

    def inner(s):
        """Lowest G over φ on the circles of the points s (k, m): G and φ, each (k, m)."""
        k, m = s.shape
        a = np.broadcast_to(lo_p[:, None], s.shape)
        b = np.broadcast_to(hi_p[:, None], s.shape)
        for _ in range(INNER_LEVELS):
            PH = a[..., None] + t * (b - a)[..., None]
            G = _gap(pl, np.repeat(s.ravel(), BAND_POINTS), PH.ravel()).reshape(-1, BAND_POINTS)
            kk = np.argmin(G, axis=1)
            PHf = PH.reshape(-1, BAND_POINTS)
            best = PHf[np.arange(kk.size), kk].reshape(s.shape)
            h = (b - a) / (BAND_POINTS - 1)
            a, b = np.maximum(best - h, -phi_max), np.minimum(best + h, phi_max)
        g, ph = _vertex(pl, s.ravel(), PHf, G, kk)
        sample = (G[np.arange(kk.size), kk].reshape(s.shape), best)
        return np.where(np.isfinite(g), g, np.inf).reshape(s.shape), ph.reshape(s.shape), sample

    s_best, _ = _zoom(lambda s: inner(s)[0], lo_s, hi_s, tol)
    _, phi_par, (g_sample, phi_sample) = inner(s_best[:, None])
    # what is reported is evaluated: the parabola's vertex, or the lowest sample where that is lower
    g_par = _gap(pl, s_best, phi_par[:, 0])
    par = g_par <= g_sample[:, 0]
    g_best = np.where(par, g_par, g_sample[:, 0])
    phi_best = np.where(par, phi_par[:, 0], phi_sample[:, 0])
    # the seed itself competes (a minimum at the grid point, or a bracket whose trials all missed the rail)
    g_seed = _gap(pl, s_f[i], phi_e[i])
    seed_better = g_seed < g_best
    return (np.where(seed_better, s_f[i], s_best), np.where(seed_better, phi_e[i], phi_best),
            np.where(seed_better, g_seed, g_best))


def _worth_refining(ef, seeds, slack, near):
    """The grid minima that may be a contact once refined: neither surely beyond ``near`` nor surely a shoulder.

    Refining minimum i lowers it by at most ``slack`` (its higher neighbour's
    rise: a crease or a smooth minimum between the two neighbours). It is
    surely a shoulder when the nearest grid minimum on either side that is
    lower than it by ``slack`` lies beyond a ridge (the highest envelope
    between them) less than ``SEPARATION`` − ``slack`` above it; the nearest
    lower minimum gives the lowest ridge on its side.
    """
    slack = np.where(np.isfinite(slack), slack, np.inf)
    lb = ef[seeds] - slack
    keep = lb <= ef.min() + near
    order = np.flatnonzero(keep)
    out = []
    vals = ef[seeds]
    for k in order:
        shoulder = False
        for step in (-1, 1):
            j = k + step
            while 0 <= j < seeds.size and vals[j] >= vals[k]:
                j += step
            if not (0 <= j < seeds.size) or vals[j] > lb[k]:
                continue
            a, b = sorted((int(seeds[j]), int(seeds[k])))
            if np.max(ef[a + 1:b], initial=-np.inf) - lb[k] < SEPARATION:
                shoulder = True
                break
        if not shoulder:
            out.append(int(seeds[k]))
    return np.array(out, dtype=int)


def _contacts(ef, seeds, s_c, g_c, near):
    """Step 4: indices of the refined minima kept as contacts, deepest first (module docstring)."""
    g_min = float(g_c.min())
    chosen = []
    for o in np.argsort(g_c, kind="stable"):
        if g_c[o] - g_min > near:
            break
        same = False
        for c in chosen:
            i, j = sorted((int(seeds[o]), int(seeds[c])))
            ridge = max(float(np.max(ef[i + 1:j], initial=-np.inf)), g_c[o], g_c[c])
            if abs(s_c[o] - s_c[c]) < 1e-6 or ridge - g_c[o] < SEPARATION:
                same = True
                break
        if not same:
            chosen.append(int(o))
    return chosen
