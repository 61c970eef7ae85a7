"""A rigid wheelset on a pair of rails: :class:`Wheelset`, :class:`RailPair`, :func:`wheelset_contact`.

Frames
------
Everything is in the track centre line's frame (x along the track, y to the
left, z up; m, rad). A :class:`Wheelset` has its wheels' profile origins at
±b from its centre along the axle (b = spacing/2; the left wheel at +b); a
:class:`RailPair` has its rails' profile origins at lateral places y_l and
y_r of the track frame (±g with g = spacing/2 when centred). Each rail's
surface answers in its own track frame: the same orientation (y to the
left, z up — a left rail read with ``side="left"`` is already mirrored into
it), its origin at the rail's profile origin.

The wheelset centre sits at (S, y, R̄0 + dz), R̄0 the mean of the two nominal
radii, rotated by R = Rx(roll)·Rz(yaw) about itself: roll positive lifts the
left wheel. In the right rail's frame the right wheel is the
:func:`~switchsurf.first_touch` wheel with lateral shift y − b + g and
``pivot_y = +b``, the left wheel in the left rail's frame has y + b − g and
``pivot_y = −b`` (for a centred pair; in general y ∓ b − y_{r,l}). Both
wheels then share the centre C: its lift above a rail's profile origin is
the same dz for both.

Without load the wheelset's dz and roll are those at which both wheels just
touch. For a roll θ each wheel's first touch gives the lift dz_l(θ), dz_r(θ)
its side needs; the wheelset rests at the root of

    f(θ) = dz_l(θ) − dz_r(θ),

one equation in one unknown, continuous (each lift is a minimum of gaps
that move continuously with θ). Its slope is known in closed form at every
evaluation: turning the wheel by dθ about the track's x axis through C
moves the contact point X by dθ·e_x × (X − C), so (the envelope theorem:
the minimum moves with the minimiser's partial derivative)

    d dz/dθ = −n_h · (e_x × (X − C)),     n_h = (−∂h/∂x, −∂h/∂y, 1),

n_h taken from the contact's normal. The root is found by Newton steps
until a sign change brackets it, then by the root of the cubic through the
values and slopes of the last two evaluations (bisection whenever that
would leave the bracket), every position on its own: a table's positions are solved together, and each
one's result is the same whatever the others (bit for bit), so a table
split over processes is identical to the one-process table.

A roll step does not search either wheel in full: between steps close
together the minima of each wheel's gap move by a fraction of a millimetre,
so each is followed from where it was (:mod:`~switchsurf.contact.tracking`:
Newton's method in the profile point and the circle's angle, a descent along
the contact locus where that fails), starting from the valleys of the
search's coarse grid. The roll they settle on is checked by a full search of
both wheels (:func:`~switchsurf.first_touch`'s, every contact within
``near``), which gives the answer: where its two lifts do not agree (the
steps followed the wrong minima), its contacts are followed too and the roll
solved again (:func:`solve_wheelsets`). A position of the demo table takes
about 3.6 roll steps, a look at each wheel's coarse grid and about one full
search of each wheel, where every step used to search both in full.

Curved and canted track
-----------------------
:meth:`RailPair.from_track` puts the rails on the Track's own left and right
curves. At centre-line position S each rail is met where its curve crosses
the centre line's normal plane (S_rail, a Newton solve of
(R_rail(S_rail) − R_c(S))·t_c(S) = 0); the rail frame there is
A_rail = A_rail(S_rail), and the wheelset's centre and axle are carried into
it: C_rail = A_railᵀ(R_c + A_c·(0, y, R̄0) − R_rail), axle and roll axis by
M = A_railᵀA_c. The wheel's pose in the rail frame is M·Rx(θ)·Rz(ψ) written as
Rx(θ′)·Rz(ψ′)·Ry(β) (the last a spin about the axle, which a wheel of
revolution does not feel). The lift is taken along the rail frame's z: a
rail frame banked by δ against the centre line's would make that off by
dz·δ laterally, so rail curves whose bank differs from the centre line's by
more than :data:`BANK_TOLERANCE` are refused (rails offset in the canted
plane, as the demo track's, have none).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
from scipy import optimize

from ..errors import DomainError
from ..polynomials import hermite_cubic, horner_derivs
from ..rotation import Rx, Rz
from ..surfaces.base import check_surface
from ..track import Track
from ..validate import angle, length, positive, real, real_scalar
from .placement import ContactError, Placement, check_query
from .results import FirstTouch
from .search import contact_scan, valleys
from .tracking import follow
from .wheel import WheelProfile

__all__ = ["Wheelset", "RailPair", "RailFrames", "WheelsetContact", "WheelsetSolution", "wheelset_contact",
           "solve_wheelsets", "BANK_TOLERANCE", "LIFT_TOL", "MAX_ITERATIONS", "MAX_STEP",
           "CHECK_TOL", "MAX_ROUNDS", "SAME_SEED",
           "hermite_root"]

#: Largest |sin| of the bank angle between a rail curve's frame and the centre line's that
#: :meth:`RailPair.from_track` accepts (the lift is along the rail frame's z; see the module docstring).
BANK_TOLERANCE = 1e-4
#: |dz_l − dz_r| (m) at which the two lifts count as equal (0.1 nm: the roll is then good to 1e-10 rad).
LIFT_TOL = 1e-10
#: Newton–bisection steps at most per position.
MAX_ITERATIONS = 60
#: Largest roll step (rad) before the root is bracketed.
MAX_STEP = 0.02
#: A check's full search confirms the followed roll when its two lifts agree to this (m): 1 nm, ten times
#: LIFT_TOL, which the followed steps meet, for the ends of runs of rail (found to 0.1 nm along the profile
#: by two different searches); f is continuous, so a larger |f| means the steps followed the wrong minima.
CHECK_TOL = 1e-9
#: Rounds of followed roll steps, each checked by a full search, before every step searches in full.
MAX_ROUNDS = 3
#: Two seeds of one position closer than this along the profile (m) are one.
SAME_SEED = 1e-6
#: Points per segment (part) sampled for a rail's lateral extent in the range check.
EXTENT_SAMPLES = 33

SIDES = ("left", "right")


# ====================================================================== the wheelset


class Wheelset:
    """Two wheels of revolution on one rigid axle.

    Parameters
    ----------
    left, right : WheelProfile
        The wheels (``side="left"`` and ``side="right"``), each in the track
        frame's orientation (:func:`~switchsurf.read_wheel`).
    spacing : float
        Distance between the two wheels' profile origins (m), default 1.5
        (CONTACT's S1002 wheelset: flange backs 1360 mm apart, each 70 mm
        from its profile origin). Each origin lies spacing/2 from the
        wheelset centre.

    Attributes
    ----------
    left, right : WheelProfile
    spacing : float
        m.
    half : float
        b = spacing/2 (m).
    nominal_radius : float
        R̄0, the mean of the two wheels' nominal radii (m): the wheelset
        centre's height above the rails' profile origins when dz = 0.

    Raises
    ------
    ContactError
        A wheel that is not a WheelProfile or of the other side, a spacing
        that is not a positive length (or surely mm).
    """

    def __init__(self, left, right, spacing=1.5):
        for side, wheel in (("left", left), ("right", right)):
            if not isinstance(wheel, WheelProfile):
                raise ContactError(f"the {side} wheel must be a WheelProfile, got {type(wheel).__name__}",
                                   fix=f"use ss.read_wheel(path, side={side!r})")
            if wheel.side != side:
                raise ContactError(f"the {side} wheel is a {wheel.side} wheel: its flange would face the field side",
                                   fix=f"read it with side={side!r} (read_wheel mirrors it), or swap the wheels")
        self.left = left
        self.right = right
        self.spacing = length(spacing, "spacing", max_plausible=10.0, error=ContactError, example="1.5")
        self.half = 0.5 * self.spacing
        self.nominal_radius = 0.5 * (left.nominal_radius + right.nominal_radius)

    @classmethod
    def by_flange_back(cls, left, right, distance=1.360, position=0.0):
        """The wheelset whose flange backs are ``distance`` apart (CONTACT's FBDIST and FBPOS).

        CONTACT places each wheel's profile origin FBDIST/2 − FBPOS from the
        wheelset centre (``wr_set_wheel_marker`` in its ``m_wr_profiles.f90``),
        FBPOS the flange back's lateral place in the profile file, positive
        towards the field side: so spacing = distance − 2·position.

        Parameters
        ----------
        left, right : WheelProfile
            As for :class:`Wheelset`.
        distance : float
            Flange-back distance (m), default 1.360 (standard gauge).
        position : float
            Where the flange back lies in each wheel's profile (m), measured
            from the profile origin towards the field side, as CONTACT's
            FBPOS: 0 for MiniProf wheels (their origin is the flange back),
            −0.070 for the Manchester benchmark's S1002 (``MBench_S1002_v3.prw``).

        Returns
        -------
        Wheelset
            With ``spacing = distance − 2·position``.

        Raises
        ------
        ContactError
            As for :class:`Wheelset`; a wheel whose profile reaches more than
            2 mm beyond its flange back towards the track centre (``position``
            wrong for that profile).
        """
        distance = length(distance, "distance", max_plausible=10.0, error=ContactError, example="1.360")
        position = real_scalar(position, "position", error=ContactError)
        ws = cls(left, right, distance - 2.0 * position)
        # the flange back at y_w = −position (right wheel: track centre at +y_w; left: mirrored)
        for wheel, sign in ((ws.left, -1.0), (ws.right, 1.0)):
            inner = sign * (wheel.y_range[1] if sign > 0 else wheel.y_range[0])
            if inner > -position + 0.002:
                raise ContactError(
                    f"the {wheel.side} wheel's profile reaches {inner * 1000:.4g} mm from its origin towards the "
                    f"track centre, beyond its flange back at {-position * 1000:.4g} mm (position = {position:g} m)",
                    fix="give position= the flange back's place in the profile (0 for MiniProf wheels, -0.070 for "
                        "CONTACT's S1002)")
        return ws

    def __repr__(self):
        return f"Wheelset({self.left!r}, {self.right!r}, spacing={self.spacing:g})"


# ====================================================================== the rails


class RailFrames(NamedTuple):
    """One rail's frame at n centre-line positions: where the wheelset lands in it.

    Parameters
    ----------
    S : ndarray, shape (n,)
        The rail surface's track position (m) matching each centre-line S.
    offset : ndarray, shape (n, 3)
        The centre line's point in the rail's frame, A_railᵀ(R_c − R_rail) (m).
    M : ndarray, shape (n, 3, 3) or None
        A_railᵀ·A_c, the centre line's axes in the rail frame; None where it
        is the identity (a :class:`RailPair` without a track).
    """

    S: np.ndarray
    offset: np.ndarray
    M: np.ndarray | None


def _check_rail(surface, side):
    check_surface(surface, f"the {side} rail", error=ContactError)
    if surface.side is not None and surface.side != side:
        raise ContactError(f"the {side} rail is a {surface.side} rail's surface: its gauge face would look "
                           "away from the track centre",
                           fix=f"build it with side={side!r} (read_slices mirrors it), or swap the rails")
    return surface


class RailPair:
    """Two running surfaces, the left and the right rail of a track, placed about its centre line.

    Parameters
    ----------
    left, right : SwitchSurface or PartsSurface
        The rails' surfaces (either mode; a surface that knows its side must
        be of the side it is given for), each in its own track frame with the
        rail's profile origin at y = z = 0. Without a track they share S.
    spacing : float
        Lateral distance between the two profile origins (m).
    offset : float
        Lateral place (m, to the left) of the midpoint between the profile
        origins from the track centre line: the left origin lies at
        offset + spacing/2, the right at offset − spacing/2. Default 0.

    Attributes
    ----------
    left, right : RunningSurface
    spacing, offset : float
        m (for :meth:`from_track`, at the start of the centre line).
    track : Track or None
        The track whose curves carry the rails (:meth:`from_track`).
    S_range : (float, float)
        Where both rails are (m, centre-line S for a track).

    Raises
    ------
    ContactError
        Not running surfaces, a rail of the other side, a spacing that is not
        a positive length, rails whose S ranges do not overlap.
    """

    def __init__(self, left, right, spacing, *, offset=0.0):
        self.left = _check_rail(left, "left")
        self.right = _check_rail(right, "right")
        self.spacing = length(spacing, "spacing", max_plausible=10.0, error=ContactError, example="1.5")
        self.offset = real_scalar(offset, "offset", error=ContactError)
        self.track = None
        self._lateral = (self.offset + 0.5 * self.spacing, self.offset - 0.5 * self.spacing)
        lo = max(left.S_range[0], right.S_range[0])
        hi = min(left.S_range[1], right.S_range[1])
        if not lo <= hi:
            raise ContactError(f"the rails share no S: left {left.S_range}, right {right.S_range} m",
                               fix="give surfaces over the same stretch of track")
        self.S_range = (float(lo), float(hi))

    # ------------------------------------------------------------ builders
    @classmethod
    def by_gauge(cls, left, right, gauge=1.435, depth=0.014, S=None):
        """The pair placed so that its gauge, ``depth`` below the top of each rail, is ``gauge``.

        EN 13848-1 measures the gauge between the gauge faces 14 mm below the
        running surface. As CONTACT's ``find_gauge_meas_pt``
        (``m_wr_profiles.f90``): on each rail's profile at S, of the points on
        the gauge side of its highest point that lie at most ``depth`` below
        it, the one nearest the track centre is the gauge point (where the
        gauge face crosses the line ``depth`` down, or a gauge corner that
        overhangs it); the rails are placed with their gauge points
        ``gauge`` apart, the track centre line midway between them.

        Parameters
        ----------
        left, right : SwitchSurface or PartsSurface
            As for :class:`RailPair`.
        gauge : float
            Track gauge (m), default 1.435.
        depth : float
            Gauge measuring depth below the top of each rail (m), default 0.014.
        S : float, optional
            Where the gauge is measured (m); default the start of the rails'
            shared S range (the approach to a switch).

        Returns
        -------
        RailPair
            Its ``spacing`` the distance between the profile origins, its
            ``offset`` half the difference of the two rails' gauge points.

        Raises
        ------
        ContactError
            As for :class:`RailPair`; a rail without material at S.
        DomainError
            S outside the rails' shared range.
        """
        gauge = length(gauge, "gauge", max_plausible=10.0, error=ContactError, example="1.435")
        depth = positive(depth, "depth", unit="m", error=ContactError, example="0.014")
        probe = cls(left, right, 1.0)
        S = probe.S_range[0] if S is None else real_scalar(S, "S", error=ContactError)
        if not probe.S_range[0] <= S <= probe.S_range[1]:
            raise DomainError(f"S = {S:g} m is outside the rails' shared range {probe.S_range} m",
                              fix="measure the gauge where both rails are")
        y_l = gauge_point(probe.left, S, depth, "left")
        y_r = gauge_point(probe.right, S, depth, "right")
        # gauge points at ±gauge/2: left origin at gauge/2 − y_l, right at −gauge/2 − y_r
        o_l, o_r = 0.5 * gauge - y_l, -0.5 * gauge - y_r
        return cls(left, right, o_l - o_r, offset=0.5 * (o_l + o_r))

    @classmethod
    def from_track(cls, track, left, right):
        """The pair whose surfaces lie on a Track's left and right curves; the wheelset in the centre line's frame.

        Parameters
        ----------
        track : Track
            Its ``center`` carries the wheelset; ``left`` and ``right`` the
            curves the two surfaces were built on (their S is those curves'
            arc length).
        left, right : SwitchSurface or PartsSurface
            As for :class:`RailPair`, built on ``track.left`` and ``track.right``.

        Returns
        -------
        RailPair
            Whose :meth:`frames` follow the curves (module docstring);
            ``S_range`` in the centre line's S.

        Raises
        ------
        ContactError
            Not a Track; as for :class:`RailPair`; rail curves banked against
            the centre line by more than :data:`BANK_TOLERANCE`.
        """
        if not isinstance(track, Track):
            raise ContactError(f"track must be a Track, got {type(track).__name__}",
                               fix="read it with ss.read_track(path), or use ss.demo.load_track()")
        c = track.center
        S0 = np.array([c.S_range[0]])
        ends = [rail_frames_on_curve(c, curve, S0, side=side)[0]
                for side, curve in (("left", track.left), ("right", track.right))]
        pair = cls(left, right, 1.0)
        y_l, y_r = -ends[0].offset[0, 1], -ends[1].offset[0, 1]
        pair.spacing, pair.offset = float(y_l - y_r), float(0.5 * (y_l + y_r))
        pair.track = track
        pair._lateral = None
        pair.S_range = _centre_range(track, left, right)
        return pair

    # ------------------------------------------------------------ frames
    def frames(self, S):
        """Each rail's frame at centre-line positions S: (left, right) :class:`RailFrames`.

        Parameters
        ----------
        S : array_like, shape (n,)
            Centre-line positions (m), within ``S_range``.

        Returns
        -------
        left, right : RailFrames
            The rail surface's S, the centre line's point in the rail frame
            and the rotation between the frames (None without a track).

        Raises
        ------
        ContactError
            Rail curves banked against the centre line by more than
            :data:`BANK_TOLERANCE` (:meth:`from_track`).
        """
        S = np.atleast_1d(np.asarray(S, dtype=float))
        if self.track is None:
            out = []
            for y0 in self._lateral:
                off = np.zeros((S.size, 3))
                off[:, 1] = -y0
                out.append(RailFrames(S.copy(), off, None))
            return tuple(out)
        return tuple(rail_frames_on_curve(self.track.center, curve, S, side=side)[0]
                     for side, curve in (("left", self.track.left), ("right", self.track.right)))

    def __repr__(self):
        where = " on its track's curves" if self.track is not None else ""
        return (f"RailPair(spacing={self.spacing:.8g}, offset={self.offset:.6g}{where}, "
                f"S = {self.S_range[0]:g} .. {self.S_range[1]:g} m)")


def _centre_range(track, left, right):
    """Centre-line S where both rails' surfaces are (their S ranges carried over by the normal plane)."""
    c = track.center
    Sc = np.linspace(*c.S_range, 2001)
    ok = np.ones(Sc.size, dtype=bool)
    for curve, surface in ((track.left, left), (track.right, right)):
        Sr = rail_frames_on_curve(c, curve, Sc, check=False)[0].S
        lo, hi = surface.S_range
        ok &= (Sr >= lo - 1e-9) & (Sr <= hi + 1e-9)
    if not ok.any():
        raise ContactError("the rails' surfaces share no stretch of the track's centre line",
                           fix="build the surfaces on the track's left and right curves")
    k = np.flatnonzero(ok)
    return float(Sc[k[0]]), float(Sc[k[-1]])


def rail_frames_on_curve(center, curve, S, *, side="rail", check=True):
    """The :class:`RailFrames` of a rail curve at centre-line positions S (module docstring).

    Parameters
    ----------
    center : TrackCurve
        The track's centre line.
    curve : TrackCurve
        The rail's curve.
    S : ndarray, shape (n,)
        Centre-line positions (m).
    side : str
        The rail's name, for messages.
    check : bool
        Refuse a bank difference above :data:`BANK_TOLERANCE`.

    Returns
    -------
    frames : RailFrames
        The rail's S where its curve crosses each centre-line normal plane,
        the offset and the rotation.
    bank : ndarray, shape (n,)
        sin of the bank between the frames, (A_railᵀA_c)[1, 2].

    Raises
    ------
    ContactError
        ``check`` and a bank difference above :data:`BANK_TOLERANCE`.
    """
    S = np.asarray(S, dtype=float)
    Rc = center.position(S)
    Ac = center.frame(S)
    tc = Ac[..., :, 0]
    lo, hi = curve.S_range
    Sr = np.clip(S, lo, hi)
    for _ in range(12):
        g = np.einsum("ni,ni->n", curve.position(Sr) - Rc, tc)
        gp = np.einsum("ni,ni->n", curve.position(Sr, 1), tc)
        step = g / gp
        Sr = np.clip(Sr - step, lo, hi)
        if np.all(np.abs(step) < 1e-13):
            break
    Ar = curve.frame(Sr)
    off = np.einsum("nji,nj->ni", Ar, Rc - curve.position(Sr))
    M = np.einsum("nji,njk->nik", Ar, Ac)
    bank = M[:, 1, 2]
    if check and np.any(np.abs(bank) > BANK_TOLERANCE):
        k = int(np.argmax(np.abs(bank)))
        raise ContactError(f"the {side} rail's curve is banked {np.arcsin(bank[k]):.3g} rad against the centre "
                           f"line at S = {S[k]:.6g} m; the wheelset's lift would move it sideways in the rail's frame",
                           S=float(S[k]), fix="give rail curves offset from the centre line in its canted plane "
                                              "(the same bank angle phi)")
    return RailFrames(Sr, off, M), bank


def gauge_point(surface, S, depth, side):
    """The gauge point's lateral place y (m) in a rail's own frame at S (:meth:`RailPair.by_gauge`).

    Parameters
    ----------
    surface : RunningSurface
        The rail.
    S : float
        Track position (m) of the rail.
    depth : float
        Measuring depth below the rail's highest point (m).
    side : {"left", "right"}
        The rail's side: its track centre lies at −y (left) or +y (right).

    Returns
    -------
    float
        y of the gauge point (m): for a right rail its largest y with material
        within ``depth`` of the top, on the gauge side of the top.

    Raises
    ------
    ContactError
        No material at S.
    """
    y, z = _profile_points(surface, S, samples=401)
    if y.size < 2:
        raise ContactError(f"the {side} rail has no material at S = {S:g} m", S=float(S),
                           fix="measure the gauge where the rail is")
    inward = 1.0 if side == "right" else -1.0           # towards the track centre
    top = int(np.argmax(z))
    u = inward * y
    band = (z >= z[top] - depth) & (u >= u[top])
    k = np.flatnonzero(band)
    j = k[np.argmax(u[k])]
    # where the face crosses the line depth down, between point j and the next one further in (if any)
    nxt = np.flatnonzero((u > u[j]) & (z < z[top] - depth))
    if nxt.size:
        i = nxt[np.argmin(u[nxt])]
        zt = z[top] - depth
        w = (z[j] - zt) / (z[j] - z[i])
        if 0.0 <= w <= 1.0:
            return _face_crossing(surface, S, y[j], y[i], zt, float(y[j] + w * (y[i] - y[j])))
    return float(y[j])


def _face_crossing(surface, S, y_a, y_b, level, guess):
    """Where the face between y_a and y_b crosses z = level: the root of the height there (to 1e-12 m),
    or ``guess`` (the samples' linear interpolation) where the height does not bracket it (an undercut)."""
    def f(y):
        return float(surface.height(S, y)) - level

    with np.errstate(invalid="ignore"):
        fa, fb = f(y_a), f(y_b)
    if np.isfinite(fa) and np.isfinite(fb) and fa * fb < 0.0:
        return float(optimize.brentq(f, y_a, y_b, xtol=1e-12))
    return guess


def _profile_points(surface, S, samples):
    """The rail's profile at S as points (y, z), ordered by y, sampled along every segment (part)."""
    seg = np.repeat(np.arange(surface.n_segments), samples)
    t = np.tile(np.linspace(0.0, 1.0, samples), surface.n_segments)
    with np.errstate(invalid="ignore"):
        p = surface.local_point(seg, t, np.full(seg.size, float(S)))
    ok = np.all(np.isfinite(p), axis=1)
    p = p[ok]
    order = np.argsort(p[:, 0], kind="stable")
    return p[order, 0], p[order, 1]


def lateral_extent(surface, S):
    """(y_min, y_max) of a rail's material at each track position S (m); NaN where none.

    Parameters
    ----------
    surface : RunningSurface
        The rail.
    S : ndarray, shape (n,)
        Its track positions (m).

    Returns
    -------
    lo, hi : ndarray, shape (n,)
        The lateral extent of the rail's profile at each S.
    """
    S, back = np.unique(np.asarray(S, dtype=float), return_inverse=True)     # a table's positions share their S
    seg = np.repeat(np.arange(surface.n_segments), EXTENT_SAMPLES)
    t = np.tile(np.linspace(0.0, 1.0, EXTENT_SAMPLES), surface.n_segments)
    with np.errstate(invalid="ignore"):
        y = surface.local_point(seg[None, :], t[None, :], S[:, None])[..., 0]
    lo = np.full(y.shape[0], np.nan)
    hi = np.full(y.shape[0], np.nan)
    ok = np.isfinite(y).any(axis=1)
    lo[ok] = np.nanmin(y[ok], axis=1)
    hi[ok] = np.nanmax(y[ok], axis=1)
    return lo[back], hi[back]


# ====================================================================== the solve


class SideQuery(NamedTuple):
    """One wheel's first-touch query in its rail's frame at n positions (see the module docstring).

    Parameters
    ----------
    S, shift, roll, yaw : ndarray, shape (n,)
        The :func:`~switchsurf.contact_scan` arguments (m, rad).
    pivot : float
        ``pivot_y`` (m): +b for the right wheel, −b for the left.
    lift : ndarray, shape (n,)
        What turns the wheel's first-touch dz into the wheelset's: dz = t + lift (m).
    axis : ndarray, shape (n, 3)
        The centre line's x axis (the roll axis) in the rail frame.
    """

    S: np.ndarray
    shift: np.ndarray
    roll: np.ndarray
    yaw: np.ndarray
    pivot: float
    lift: np.ndarray
    axis: np.ndarray


def side_query(frames, ws, side, y, theta, yaw):
    """The :class:`SideQuery` of one side's wheel at roll θ (arrays of shape (n,)).

    Parameters
    ----------
    frames : RailFrames
        The side's rail frames at the n positions.
    ws : Wheelset
        The wheelset.
    side : {"left", "right"}
        Which wheel.
    y, theta, yaw : ndarray, shape (n,)
        Wheelset lateral place (m), roll and yaw (rad), in the centre line's frame.

    Returns
    -------
    SideQuery
    """
    wheel = getattr(ws, side)
    pivot = -ws.half if side == "left" else ws.half
    R0 = ws.nominal_radius
    n = y.size
    centre = np.stack([np.zeros(n), y, np.full(n, R0)], axis=-1)
    if frames.M is None:
        p = frames.offset + centre
        roll, yaw_r = theta, yaw
        axis = np.tile([1.0, 0.0, 0.0], (n, 1))
    else:
        p = frames.offset + np.einsum("nij,nj->ni", frames.M, centre)
        Q = np.einsum("nij,njk,nkl->nil", frames.M, Rx(theta), Rz(yaw))
        u = Q[:, :, 1]                                   # the axle: Rx(a)Rz(b)Ry(c)·e_y
        yaw_r = np.arcsin(np.clip(-u[:, 0], -1.0, 1.0))
        roll = np.arctan2(u[:, 2], u[:, 1])
        axis = frames.M[:, :, 0]
    return SideQuery(S=frames.S + p[:, 0], shift=p[:, 1] - pivot, roll=roll, yaw=yaw_r, pivot=pivot,
                     lift=wheel.nominal_radius - p[:, 2], axis=axis)


class SideTouch(NamedTuple):
    """One wheel's first touch at n positions: the wheelset lift it needs and its slope in the roll.

    Parameters
    ----------
    dz : ndarray, shape (n,)
        Wheelset lift (m) at which this wheel just touches.
    slope : ndarray, shape (n,)
        d dz/d roll (m/rad) at the first contact.
    touches : list of FirstTouch
        The first touches, in the rail's frame.
    """

    dz: np.ndarray
    slope: np.ndarray
    touches: list


def touch_side(surface, wheel, q, near):
    """Each wheel's first touch (:func:`~switchsurf.contact_scan`) for a :class:`SideQuery`; a :class:`SideTouch`.

    Parameters
    ----------
    surface : RunningSurface
        The rail.
    wheel : WheelProfile
        The wheel.
    q : SideQuery
        Where it is.
    near : float
        As for :func:`~switchsurf.first_touch` (m).

    Returns
    -------
    SideTouch
    """
    scan = contact_scan(surface, wheel, q.S, q.shift, roll=q.roll, yaw=q.yaw, pivot_y=q.pivot, near=near)
    n = q.S.size
    X = np.stack([scan.x, scan.y, scan.z], axis=-1)
    C = np.stack([q.S, q.shift + q.pivot, wheel.nominal_radius + scan.dz], axis=-1)
    normal = np.array([t.contacts[0].normal for t in scan.touches]).reshape(n, 3)
    nh = normal / normal[:, 2:3]
    slope = -np.einsum("ni,ni->n", nh, np.cross(q.axis, X - C))
    return SideTouch(scan.dz + q.lift, slope, scan.touches)


class WheelsetSolution(NamedTuple):
    """The solved wheelsets at n positions (:func:`solve_wheelsets`).

    Parameters
    ----------
    dz, roll : ndarray, shape (n,)
        Lift (m) and roll (rad) at which both wheels touch.
    left, right : list of FirstTouch
        Each wheel's first touch at the solved pose, in its rail's frame.
    iterations : ndarray of int, shape (n,)
        Roll steps each position took: evaluations of both wheels' lift,
        followed or searched.
    searches : ndarray of int, shape (n,)
        Full searches of a wheel each position took, both wheels' counted:
        the checks, and the steps where a wheel had no minimum left to
        follow (a look at the coarse grid's valleys is not counted).
    """

    dz: np.ndarray
    roll: np.ndarray
    left: list
    right: list
    iterations: np.ndarray
    searches: np.ndarray


class Seeds(NamedTuple):
    """Minima to follow (:mod:`~switchsurf.contact.tracking`), flat, each of shape (m,).

    Parameters
    ----------
    p : ndarray of int, shape (m,)
        The position each belongs to.
    s : ndarray, shape (m,)
        Arc length along the wheel profile (m).
    x : ndarray, shape (m,)
        Place ahead of the wheel centre (m).
    """

    p: np.ndarray
    s: np.ndarray
    x: np.ndarray

    @classmethod
    def none(cls):
        """No seeds.

        Returns
        -------
        Seeds
            Empty arrays.
        """
        return cls(np.zeros(0, dtype=int), np.zeros(0), np.zeros(0))

    @classmethod
    def of_touches(cls, k, touches):
        """Every contact of the first touches at positions k, as seeds.

        Parameters
        ----------
        k : ndarray of int, shape (m,)
            The positions.
        touches : list of FirstTouch
            One per position of k.

        Returns
        -------
        Seeds
            Each contact's profile point and place ahead of the wheel centre.
        """
        rows = [(int(i), c.s_wheel, c.x_wheel) for i, t in zip(k, touches) for c in t.contacts]
        if not rows:
            return cls.none()
        p, s, x = zip(*rows)
        return cls(np.array(p, dtype=int), np.array(s, dtype=float), np.array(x, dtype=float))

    def replace(self, k, new):
        """These seeds with those of the positions k replaced by ``new``; ordered by position, each place once.

        Parameters
        ----------
        k : ndarray of int
            The positions whose seeds are dropped.
        new : Seeds
            The seeds put in.

        Returns
        -------
        Seeds
            Two seeds of a position closer than :data:`SAME_SEED` along the profile are one.
        """
        keep = ~np.isin(self.p, k)
        p = np.concatenate([self.p[keep], new.p])
        s = np.concatenate([self.s[keep], new.s])
        x = np.concatenate([self.x[keep], new.x])
        order = np.lexsort((s, p))
        p, s, x = p[order], s[order], x[order]
        first = np.ones(p.size, bool)
        first[1:] = (p[1:] != p[:-1]) | (s[1:] - s[:-1] >= SAME_SEED)
        return Seeds(p[first], s[first], x[first])

    def add(self, other):
        """These seeds and ``other``'s, each place once.

        Parameters
        ----------
        other : Seeds
            The seeds added.

        Returns
        -------
        Seeds
            Ordered by position.
        """
        return self.replace(np.zeros(0, dtype=int), other)


def _sub_frames(fr, k):
    return RailFrames(fr.S[k], fr.offset[k], None if fr.M is None else fr.M[k])


def _side_queries(rails, ws, frames, k, y, theta, yaw):
    """Both sides' SideQuery at positions k (index array) and rolls θ (one per position of k)."""
    out = []
    for side, fr in zip(SIDES, frames):
        q = side_query(_sub_frames(fr, k), ws, side, y[k], theta, yaw[k])
        # a rail frame pitched against the centre line's puts the wheel centre a few mm along the rail:
        # at the very ends of the rail, keep it on the surface
        out.append(q._replace(S=np.clip(q.S, *getattr(rails, side).S_range)))
    return out


def _evaluate(rails, ws, frames, k, y, theta, yaw, near):
    """Both wheels' SideTouch at the positions k (index array) and rolls θ[k], by full searches."""
    return [touch_side(getattr(rails, side), getattr(ws, side), q, near)
            for side, q in zip(SIDES, _side_queries(rails, ws, frames, k, y, theta, yaw))]


def follow_side(surface, wheel, q, k, seeds):
    """One wheel's lift and its slope at positions k from its seeds followed (:func:`~switchsurf.contact.tracking.follow`).

    Parameters
    ----------
    surface : RunningSurface
        The rail.
    wheel : WheelProfile
        The wheel.
    q : SideQuery
        Where it is, at the positions k.
    k : ndarray of int, shape (m,)
        The positions (increasing).
    seeds : Seeds
        The minima to follow (of these positions and others).

    Returns
    -------
    dz, slope : ndarray, shape (m,)
        As ``SideTouch``'s; NaN where no seed was followed to a minimum.
    moved : Seeds
        The minima reached, as the seeds of the next step.
    """
    m = k.size
    query = check_query(surface, wheel, q.S, q.shift, q.roll, q.yaw, q.pivot, 0.0)
    pl = Placement(surface, wheel, query)
    at = np.searchsorted(k, seeds.p)
    mine = (at < m) & (k[np.minimum(at, m - 1)] == seeds.p)
    lp = at[mine]
    fo = follow(pl, lp, seeds.s[mine], seeds.x[mine])
    v = np.flatnonzero(fo.valid)
    lp_v = lp[v]
    moved = Seeds(k[lp_v], fo.s[v], fo.X[v, 0] - pl.S[lp_v])
    dz = np.full(m, np.nan)
    slope = np.full(m, np.nan)
    if v.size:
        order = np.lexsort((fo.G[v], lp_v))
        first = np.ones(order.size, bool)
        first[1:] = lp_v[order][1:] != lp_v[order][:-1]
        w = v[order[first]]                                 # each position's deepest minimum
        i = lp[w]
        nh = fo.normal[w] / fo.normal[w, 2:3]
        slope[i] = -np.einsum("ni,ni->n", nh, np.cross(q.axis[i], fo.X[w] - pl.C[i]))
        dz[i] = -fo.G[w] + q.lift[i]
    return dz, slope, moved


def _roll_steps(lifts, k, theta0, half):
    """The roll solve of the module docstring at positions k from rolls θ0; ``lifts(k, θ)`` gives both sides'
    (dz, slope) pairs. Returns the rolls, the steps taken and the positions (of k) not solved."""
    n = k.size
    theta = theta0.astype(float).copy()
    pos = np.full((3, n), np.nan)            # a roll where f > 0 (the left wheel needs more lift), f, f′ there
    neg = np.full((3, n), np.nan)            # a roll where f < 0, f, f′ there
    prev = np.full((3, n), np.nan)           # the previous evaluation's roll, f and f′
    its = np.zeros(n, dtype=int)
    active = np.arange(n)
    for _ in range(MAX_ITERATIONS):
        if active.size == 0:
            break
        th = theta[active]
        (dl, sl), (dr, sr) = lifts(k[active], th)
        f = dl - dr
        fp = sl - sr
        its[active] += 1
        now = np.array([th, f, fp])
        cubic = hermite_root(now, prev[:, active])
        prev[:, active] = now
        pos[:, active] = np.where(f > 0, [th, f, fp], pos[:, active])
        neg[:, active] = np.where(f < 0, [th, f, fp], neg[:, active])
        a, b = pos[0, active], neg[0, active]
        bracketed = np.isfinite(a) & np.isfinite(b)
        width = np.where(bracketed, np.abs(a - b), np.inf)
        done = (np.abs(f) <= LIFT_TOL) | (width <= 4e-16 * np.maximum(1.0, np.abs(th)))
        with np.errstate(divide="ignore", invalid="ignore"):
            newton = th - f / fp
        # before a bracket: Newton if its slope has the usual sign (f falls as the roll grows), else the
        # rigid-axle estimate f ≈ f − 2bθ; steps at most MAX_STEP
        guess = np.where(np.isfinite(newton) & (fp < 0), newton, th + f / (2.0 * half))
        guess = th + np.clip(guess - th, -MAX_STEP, MAX_STEP)
        lo, hi = np.fmin(a, b), np.fmax(a, b)
        inside = np.isfinite(cubic) & (cubic > lo) & (cubic < hi)
        step = np.where(bracketed, np.where(inside, cubic, 0.5 * (lo + hi)), guess)
        theta[active] = np.where(done, th, step)
        active = active[~done]
    return theta, its, active


def solve_wheelsets(rails, ws, S, y, yaw, near=0.0005):
    """dz and roll of the wheelset at n positions, each position solved on its own (module docstring).

    Newton steps on f(θ) = dz_l(θ) − dz_r(θ) with its closed-form slope,
    from θ = 0, at most :data:`MAX_STEP`, until a sign change of f is known;
    then the root of the cubic Hermite model through the last two
    evaluations (:func:`hermite_root`: the slope grows along the roll where
    a contact climbs a flange, and Newton's steps converge slowly there),
    or bisection where that is not strictly inside the bracket. A position is done when |f| <= :data:`LIFT_TOL` or its
    bracket is as narrow as rounding allows.

    The steps follow each wheel's minima (:mod:`~switchsurf.contact.tracking`):
    at the first, the valleys of the search's coarse grid
    (:func:`~switchsurf.contact.search.valleys`); at the later ones, the
    minima the last step reached. A wheel whose minima are all lost is
    searched in full (``near`` = 0). The roll they settle on is checked by a
    full search of both wheels, listing every contact within ``near``: where
    its two lifts agree (|f| <= :data:`CHECK_TOL`), that is the answer;
    elsewhere (the steps followed the wrong minima: a valley the coarse grid
    did not show, a flange that came into contact) its contacts are followed
    too and the roll solved again from there, at most :data:`MAX_ROUNDS`
    times, then by full searches at every step, the last round's answer
    taken as it is.

    Parameters
    ----------
    rails : RailPair
        The rails.
    ws : Wheelset
        The wheelset.
    S, y, yaw : ndarray, shape (n,)
        Centre-line positions (m), lateral places (m) and yaw (rad), checked.
    near : float
        As for :func:`~switchsurf.first_touch` (m).

    Returns
    -------
    WheelsetSolution

    Raises
    ------
    ContactError
        A position that is not solved in :data:`MAX_ITERATIONS` steps.
    """
    n = S.size
    frames = rails.frames(S)
    theta = np.zeros(n)
    its = np.zeros(n, dtype=int)
    searches = np.zeros(n, dtype=int)
    seeds = {side: Seeds.none() for side in SIDES}
    left, right, dz = [None] * n, [None] * n, np.full(n, np.nan)

    def followed(k, th):
        out = []
        qs = _side_queries(rails, ws, frames, k, y, th, yaw)
        for side, q in zip(SIDES, qs):
            surface, wheel = getattr(rails, side), getattr(ws, side)
            d, sl, moved = follow_side(surface, wheel, q, k, seeds[side])
            lost = np.flatnonzero(~np.isfinite(d))
            if lost.size:                      # no seed (the first step), or every seed lost: seeds from the
                kl = k[lost]                   # coarse grid's valleys, followed
                ql = _take_query(q, lost)
                P, s, x = valleys(surface, wheel, check_query(surface, wheel, ql.S, ql.shift, ql.roll, ql.yaw,
                                                              ql.pivot, 0.0))
                fresh = Seeds(kl[P], s, x)
                d2, sl2, moved2 = follow_side(surface, wheel, ql, kl, fresh)
                d[lost], sl[lost] = d2, sl2
                moved = moved.add(moved2)
                still = lost[~np.isfinite(d2)]
                if still.size:                 # no valley followed to its bottom: the full search
                    st = touch_side(surface, wheel, _take_query(q, still), 0.0)
                    d[still], sl[still] = st.dz, st.slope
                    moved = moved.add(Seeds.of_touches(k[still], st.touches))
                    searches[k[still]] += 1
            seeds[side] = seeds[side].replace(k, moved)
            out.append((d, sl))
        return out

    def searched(k, th):
        L, R = _evaluate(rails, ws, frames, k, y, th, yaw, 0.0)
        searches[k] += 2
        return (L.dz, L.slope), (R.dz, R.slope)

    todo = np.arange(n)
    for round_ in range(MAX_ROUNDS + 1):
        lifts = followed if round_ < MAX_ROUNDS else searched
        th, steps, stuck = _roll_steps(lifts, todo, theta[todo], ws.half)
        its[todo] += steps
        theta[todo] = th
        if stuck.size:
            i = int(todo[stuck[0]])
            raise ContactError(f"the wheelset's roll was not found in {MAX_ITERATIONS} steps at S = {S[i]:.6g} m, "
                               f"y = {y[i]:.6g} m (last roll {theta[i]:.6g} rad)", S=float(S[i]),
                               fix="check that both wheels stand on their rails there")
        # the check: both wheels searched in full at the solved rolls, every contact within ``near`` listed
        L, R = _evaluate(rails, ws, frames, todo, y, th, yaw, near)
        searches[todo] += 2
        agree = np.abs(L.dz - R.dz) <= CHECK_TOL
        if round_ == MAX_ROUNDS:
            agree[:] = True
        for j in np.flatnonzero(agree):
            i = int(todo[j])
            left[i], right[i], dz[i] = L.touches[j], R.touches[j], 0.5 * (L.dz[j] + R.dz[j])
        again = np.flatnonzero(~agree)
        if again.size == 0:
            break
        for side, T in zip(SIDES, (L, R)):
            seeds[side] = seeds[side].add(Seeds.of_touches(todo[again], [T.touches[j] for j in again]))
        todo = todo[again]
    return WheelsetSolution(dz, theta, left, right, its, searches)


def _take_query(q, idx):
    """The SideQuery of some positions only."""
    return q._replace(S=q.S[idx], shift=q.shift[idx], roll=q.roll[idx], yaw=q.yaw[idx], lift=q.lift[idx],
                      axis=q.axis[idx])


def hermite_root(a, b, steps=8):
    """The root of f's cubic Hermite model through its last two evaluations, nearest the last.

    The cubic through the values and slopes at both rolls
    (:func:`~switchsurf.polynomials.hermite_cubic`), its root by Newton's
    steps on it from Newton's step on f at ``a``: where f′ changes along
    the roll (a contact moving up a flange) it lands much nearer the root
    than Newton's step, whose error is f″·d²/(2f′). The caller keeps it
    only where it falls strictly inside a bracket of the root.

    Parameters
    ----------
    a, b : ndarray, shape (3, n)
        Roll (rad), f (m) and f′ (m/rad) at the last and at the previous
        evaluation; NaN where there is none.
    steps : int
        Newton steps on the cubic.

    Returns
    -------
    ndarray, shape (n,)
        The roll (rad); NaN (or anything, where the cubic has no root near
        ``a``) where there is no previous evaluation.
    """
    h = b[0] - a[0]
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        c = hermite_cubic(h, a[1], a[2], b[1], b[2])
        x = -a[1] / a[2]
        for _ in range(steps):
            p = horner_derivs(c, x, 1)
            x = x - p[0] / p[1]
    return a[0] + x


def check_positions(rails, ws, S, y, yaw):
    """Check the wheelset and rails and a set of positions; refuse a y that takes a wheel off its rail.

    Parameters
    ----------
    rails : RailPair
        The rails.
    ws : Wheelset
        The wheelset.
    S, y, yaw : array_like
        Centre-line positions (m), lateral places (m), yaw (rad); broadcast.

    Returns
    -------
    S, y, yaw : ndarray, shape (n,)
        Flattened float arrays of the broadcast shape.

    Raises
    ------
    ContactError
        Not a RailPair or a Wheelset; values that are not finite or do not
        broadcast; a y for which a wheel does not overlap its rail (the
        message names y and the range of y that does).
    DomainError
        S outside the rails' shared range.
    """
    if not isinstance(rails, RailPair):
        raise ContactError(f"rails must be a RailPair, got {type(rails).__name__}",
                           fix="use ss.RailPair(left, right, spacing) or ss.RailPair.by_gauge(left, right)")
    if not isinstance(ws, Wheelset):
        raise ContactError(f"wheelset must be a Wheelset, got {type(ws).__name__}",
                           fix="use ss.Wheelset(left_wheel, right_wheel, spacing)")
    S, y = real(S, "S", error=ContactError), real(y, "y", error=ContactError)
    yaw = angle(yaw, "yaw", error=ContactError)
    try:
        S, y, yaw = (a.ravel().astype(float) for a in np.broadcast_arrays(S, y, yaw))
    except ValueError:
        raise ContactError(f"S, y and yaw do not broadcast together: shapes {np.shape(S)}, {np.shape(y)}, "
                           f"{np.shape(yaw)}", fix="give arrays of one shape") from None
    lo, hi = rails.S_range
    bad = (S < lo - 1e-9) | (S > hi + 1e-9)
    if np.any(bad):
        k = int(np.argmax(bad))
        raise DomainError(f"S = {S[k]:.10g} m lies outside the rails' shared range {lo:.6g} .. {hi:.6g} m",
                          S=float(S[k]), fix="place the wheelset where both rails are")
    S = np.clip(S, lo, hi)
    y_lo, y_hi = working_range(rails, ws, S)
    off = ~((y >= y_lo) & (y <= y_hi))
    if np.any(off):
        k = int(np.argmax(off))
        raise ContactError(f"y = {y[k]:.6g} m takes a wheel off its rail at S = {S[k]:.6g} m: both wheels stand "
                           f"on their rails for y = {y_lo[k]:.6g} .. {y_hi[k]:.6g} m there", S=float(S[k]),
                           fix="keep y within that range (check the rails' and the wheelset's spacing)")
    return S, y, yaw


def working_range(rails, ws, S):
    """The y (m) for which both wheels overlap their rails laterally at centre-line positions S.

    Parameters
    ----------
    rails : RailPair
        The rails.
    ws : Wheelset
        The wheelset.
    S : ndarray, shape (n,)
        Centre-line positions (m), within the rails' range.

    Returns
    -------
    lo, hi : ndarray, shape (n,)
        The range of the wheelset's lateral place (m); NaN where a rail has
        no material.
    """
    frames = rails.frames(S)
    lo, hi = np.full(S.size, -np.inf), np.full(S.size, np.inf)
    zero = np.zeros(S.size)
    for side, fr in zip(SIDES, frames):
        wheel = getattr(ws, side)
        # shift(y) = a + c·y (exactly linear: p = offset + M·(0, y, R̄0))
        q0 = side_query(fr, ws, side, zero, zero, zero)
        q1 = side_query(fr, ws, side, zero + 1.0, zero, zero)
        a, c = q0.shift, q1.shift - q0.shift
        r_lo, r_hi = lateral_extent(getattr(rails, side), fr.S)
        w_lo, w_hi = wheel.y_range
        # overlap: a + c·y + w_hi >= r_lo and a + c·y + w_lo <= r_hi (c > 0)
        lo = np.fmax(lo, (r_lo - w_hi - a) / c)
        hi = np.fmin(hi, (r_hi - w_lo - a) / c)
    return lo, hi


# ====================================================================== public


@dataclass(frozen=True)
class WheelsetContact:
    """A rigid wheelset resting on its rails without load (:func:`wheelset_contact`).

    Each parameter is kept as the attribute of that name.

    Parameters
    ----------
    dz : float
        Lift of the wheelset centre above its nominal place (m, up).
    roll : float
        Roll (rad), positive lifting the left wheel.
    delta_r : float
        r_left − r_right, the rolling radii at the first contacts (m).
    left, right : FirstTouch
        Each wheel's first touch at the solved pose, every contact listed,
        in its rail's own frame (``contacts[k].y`` on the rail).
    S, y, yaw : float
        The position asked for: centre-line S (m), lateral place (m), yaw (rad).
    iterations : int
        Roll steps the solve took, each an evaluation of both wheels' lift
        (:func:`solve_wheelsets`).
    """

    dz: float
    roll: float
    delta_r: float
    left: FirstTouch
    right: FirstTouch
    S: float
    y: float
    yaw: float
    iterations: int


def wheelset_contact(rails, wheelset, S, y=0.0, yaw=0.0, *, near=0.0005):
    """A rigid wheelset without load on its rails: the lift and roll at which both wheels touch.

    Parameters
    ----------
    rails : RailPair
        The two rails.
    wheelset : Wheelset
        The two wheels.
    S : float
        Centre-line position of the wheelset (m), within ``rails.S_range``.
    y : float
        Lateral place of the wheelset centre (m, positive to the left).
    yaw : float
        Yaw (rad), about the track's z axis (as :func:`~switchsurf.first_touch`'s).
    near : float
        Second and further contacts within ``near`` (m) are listed, as for
        :func:`~switchsurf.first_touch`.

    Returns
    -------
    WheelsetContact
        ``dz``, ``roll``, ``delta_r`` and each side's first touch.

    Raises
    ------
    ContactError
        Not a RailPair or a Wheelset; a y that takes a wheel off its rail
        (the message names the range that works); arrays for S, y or yaw.
    DomainError
        S outside the rails' shared range.

    Examples
    --------
    CONTACT's S1002 wheelset on 60E1 rails inclined 1:40, gauge 1435 mm
    (prismatic parts-mode surfaces built from :func:`~switchsurf.rail_head`);
    centred, it rests level, and 3 mm to the right it rolls to the right:

    >>> import numpy as np
    >>> import switchsurf as ss
    >>> def rail(side):
    ...     y, z = ss.rail_head("60E1", inclination=1 / 40, side=side)
    ...     p = np.stack([y, z], axis=1)[::-1 if side == "right" else 1]   # from the track-centre side
    ...     return ss.PartsSurface(ss.SliceSet.from_arrays(np.arange(4.0), [p] * 4, side=side))
    >>> rails = ss.RailPair.by_gauge(rail("left"), rail("right"), gauge=1.435)
    >>> prw = ss.demo.contact_path("MBench_S1002_v3.prw")
    >>> ws = ss.Wheelset.by_flange_back(ss.read_wheel(prw, side="left"), ss.read_wheel(prw, side="right"),
    ...                                 distance=1.360, position=-0.070)
    >>> print(f"{ws.spacing:.3f} m, roll {abs(ss.wheelset_contact(rails, ws, 1.5).roll):.1e} rad")
    1.500 m, roll 0.0e+00 rad
    >>> g = ss.wheelset_contact(rails, ws, 1.5, y=-0.003)
    >>> print(f"roll {g.roll * 1e3:.3f} mrad, delta r {g.delta_r * 1e3:.3f} mm")
    roll -0.180 mrad, delta r -0.959 mm
    """
    if np.ndim(S) or np.ndim(y) or np.ndim(yaw):
        raise ContactError("wheelset_contact places one wheelset: S, y and yaw must be scalars",
                           fix="use contact_geometry for many positions")
    Sa, ya, yawa = check_positions(rails, wheelset, S, y, yaw)
    sol = solve_wheelsets(rails, wheelset, Sa, ya, yawa, near)
    L, R = sol.left[0], sol.right[0]
    return WheelsetContact(dz=float(sol.dz[0]), roll=float(sol.roll[0]),
                           delta_r=float(L.contacts[0].radius - R.contacts[0].radius), left=L, right=R,
                           S=float(Sa[0]), y=float(ya[0]), yaw=float(yawa[0]), iterations=int(sol.iterations[0]))
