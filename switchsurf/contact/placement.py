"""A wheel placed over a running surface, and its gap G(s, φ): the geometry every contact search shares.

Geometry
--------
Everything is in the surface's track frame (x = S along the track, y to the
left, z up; m, rad). A wheel placed at track position S, lateral shift y,
roll θ and yaw ψ has its wheelset centre at

    C = (S, y + y_p, R0 + dz),     R = Rx(θ)·Rz(ψ)     (roll after yaw, as CONTACT),

with y_p = ``pivot_y`` the centre's lateral place when y = 0, measured from
the rail's profile origin, and R0 the nominal radius. The wheel profile
point s (arc length; y_w(s), z_w(s), rolling radius ρ(s) = R0 − z_w(s)) at
angle φ on its circle (φ = 0 at the bottom, φ > 0 ahead) is

    X(s, φ) = C + R·q,     q = (ρ sin φ,  y_w − y_p,  −ρ cos φ),

and the vertical gap to the rail height h(x, y) is

    G(s, φ) = X_z(s, φ) − h(X_x, X_y)        (evaluated with dz = 0),

with the derivatives, n_h = (−∂h/∂x, −∂h/∂y, 1),

    ∂G/∂φ = n_h · (R·q_φ),   ∂G/∂s = n_h · (R·q_s),
    q_φ = (ρ cos φ, 0, ρ sin φ),   q_s = (ρ′ sin φ, y_w′, −ρ′ cos φ).

Both :mod:`~switchsurf.contact.search` (the contact locus) and
:mod:`~switchsurf.contact.brute` (a mesh of the wheel surface) minimise this
G; they share only what is here:

- :func:`check_query` — the checks of a query (wheel, side, S, y, roll, yaw,
  pivot, near), giving a :class:`Query` of flat arrays;
- :class:`Placement` — the wheels placed at n positions: profile quantities
  (:class:`ProfilePoints`), G and its derivatives (:class:`GapValues`), the
  wheel's tangents (:class:`WheelTangents`) and the :class:`~switchsurf.contact.Contact` of a
  minimum;
- :func:`rail_height` — the only read of the rail's height.

Pairs
-----
The arrays of :class:`Placement`'s methods hold *pairs* (position p, profile
point s): ``p`` an int array of position indices, one per pair, so that the
profile points of many positions are evaluated together.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from ..errors import DomainError, SwitchSurfError
from ..rotation import Rx, Rz
from ..surfaces.base import check_surface
from ..validate import angle, real, real_scalar, within
from .results import Contact
from .wheel import WheelProfile

__all__ = ["ContactError", "rail_height", "Query", "check_query", "ProfilePoints", "GapValues", "WheelTangents",
           "Placement", "X_FRACTION", "take_pairs"]


class ContactError(SwitchSurfError):
    """A contact query that cannot be answered: no rail under the wheel, a rotation without its pivot.

    Parameters
    ----------
    what : str
        What was wrong, in one sentence.
    file : str or os.PathLike, optional
        The file in which the problem was found.
    line : int, optional
        1-based line number in ``file``.
    section : int or str, optional
        Index or name of the profile section concerned.
    S : float, optional
        Track position (m) concerned: where the wheel was placed.
    fix : str, optional
        What the user can do about it.
    """


#: |x| bound of the wheel's lower surface searched, as a fraction of ρ (CONTACT: 0.5·R0).
X_FRACTION = 0.5


def rail_height(surface, S, y):
    """Height of the running surface and its gradient at track positions (S, y).

    The surface's own ``height(S, y, gradient=True)``: for the surface point
    with y(t, S) = y, ∂z/∂y = z_t / y_t and ∂z/∂S = z_S − z_t · y_S / y_t
    (differentiating z(t(S, y), S) with y held fixed).

    Parameters
    ----------
    surface : RunningSurface
        Thesis or parts mode.
    S, y : array_like
        Track position and lateral coordinate (m, track frame); broadcast.

    Returns
    -------
    z, dz_dS, dz_dy : ndarray, broadcast shape of S and y
        Height (m) and its slopes; NaN where there is no material: y beyond
        the rail's lateral extent, an absent part, or S outside the surface's
        ``S_range`` (beyond its sweep, or beyond the sections with
        ``ends="error"``).

    Notes
    -----
    This is the only place the contact search reads the rail's height; the
    search also samples the surface's ``local_point`` for the rail's lateral
    extent near each position, which only picks the profile points searched.
    """
    S, y = np.broadcast_arrays(np.asarray(S, dtype=float), np.asarray(y, dtype=float))
    shape = S.shape
    Sf, yf = S.ravel(), y.ravel()
    out = np.full((3, Sf.size), np.nan)
    lo, hi = surface.S_range
    inside = np.isfinite(Sf) & np.isfinite(yf) & (Sf >= lo) & (Sf <= hi)
    if np.any(inside):
        out[:, inside] = surface.height(Sf[inside], yf[inside], gradient=True)
    return out[0].reshape(shape), out[1].reshape(shape), out[2].reshape(shape)


# ====================================================================== the query


class Query(NamedTuple):
    """A checked contact query: n positions as flat float arrays of shape (n,), and the options.

    ``pivot`` is zero where no ``pivot_y`` was given (``pivot_given`` False).
    Made by :func:`check_query`.

    Parameters
    ----------
    S : ndarray, shape (n,)
        Track position of each wheel centre (m), within the surface.
    y : ndarray, shape (n,)
        Lateral shift of each wheel (m, to the left).
    roll, yaw : ndarray, shape (n,)
        Rotation Rx(roll)·Rz(yaw) of each wheel about its wheelset centre (rad).
    pivot : ndarray, shape (n,)
        Lateral place of the wheelset centre at y = 0, from the rail's
        profile origin (m); zeros when ``pivot_y`` was not given.
    near : float
        Gap (m) within which further local minima are reported as contacts.
    pivot_given : bool
        Whether the query gave ``pivot_y``.
    """

    S: np.ndarray
    y: np.ndarray
    roll: np.ndarray
    yaw: np.ndarray
    pivot: np.ndarray
    near: float
    pivot_given: bool

    @property
    def size(self):
        """Number of positions."""
        return self.S.size

    def part(self, positions):
        """The query of some positions only (a slice or an index array); the options kept.

        Parameters
        ----------
        positions : slice or ndarray of int or bool
            The positions to keep, indexing the arrays of shape (n,).

        Returns
        -------
        Query
            The positions chosen, with the same ``near`` and ``pivot_given``.
        """
        return self._replace(S=self.S[positions], y=self.y[positions], roll=self.roll[positions],
                             yaw=self.yaw[positions], pivot=self.pivot[positions])


def check_query(surface, wheel, S, y=0.0, roll=0.0, yaw=0.0, pivot_y=None, near=0.0005):
    """Check the arguments of a first-touch query (``first_touch``'s) and flatten them.

    Parameters
    ----------
    surface, wheel, S, y, roll, yaw, pivot_y, near
        As for :func:`switchsurf.first_touch`; S, y, roll, yaw (and pivot_y)
        broadcast together.

    Returns
    -------
    Query

    Raises
    ------
    ContactError
        Not a running surface or not a WheelProfile; a wheel of the other side than the surface's;
        ``near`` negative; values that are not finite or do not broadcast;
        roll or yaw without ``pivot_y``.
    DomainError
        S outside the surface's ``S_range``.
    """
    check_surface(surface, error=ContactError)
    if not isinstance(wheel, WheelProfile):
        raise ContactError(f"wheel must be a WheelProfile, got {type(wheel).__name__}",
                           fix="use ss.read_wheel(path) or ss.WheelProfile(y, z)")
    side = surface.side                  # "right", "left", or None where the data do not say
    if side is not None and wheel.side != side:
        raise ContactError(f"a {wheel.side} wheel on the {side} rail: the wheel's profile would face the wrong way "
                           "(its flange on the field side)",
                           fix=f"read the wheel with side={side!r}, or use the {wheel.side} rail's surface")
    near = real_scalar(near, "near", error=ContactError)
    if near < 0:
        raise ContactError(f"near = {near!r} m must be a gap >= 0", fix="e.g. 0.0005 (0.5 mm)")
    S, y = real(S, "S", error=ContactError), real(y, "y", error=ContactError)
    roll, yaw = angle(roll, "roll", error=ContactError), angle(yaw, "yaw", error=ContactError)
    try:
        arrays = np.broadcast_arrays(S, y, roll, yaw)
    except ValueError:
        raise ContactError(f"S, y, roll and yaw do not broadcast together: shapes {np.shape(S)}, {np.shape(y)}, "
                           f"{np.shape(roll)}, {np.shape(yaw)}", fix="give arrays of one shape") from None
    S, y, roll, yaw = (a.ravel().astype(float) for a in arrays)
    rotated = np.any(roll != 0) or np.any(yaw != 0)
    if pivot_y is None:
        if rotated:
            raise ContactError("roll and yaw turn the wheel about the wheelset centre, so they need pivot_y, its "
                               "lateral place at y = 0 measured from the rail's profile origin (m); pivot_y is "
                               "needed only when roll or yaw is non-zero",
                               fix="e.g. pivot_y=0.75 for a right wheel whose track centre is 750 mm to its "
                                   "left, -0.75 for a left wheel")
        pivot = np.zeros(S.size)
    else:
        pivot = real(pivot_y, "pivot_y", error=ContactError,
                     fix="give the wheelset centre's lateral place (m) at y = 0, from the rail's profile origin")
        try:
            pivot = np.broadcast_to(pivot, S.shape).astype(float)
        except ValueError:
            raise ContactError(f"pivot_y of shape {np.shape(pivot_y)} does not broadcast with the positions",
                               fix="give one pivot_y, or one per position") from None
    lo, hi = (float(v) for v in surface.S_range)
    within(S, lo, hi, name="S", what="the surface", verb="lies", error=DomainError,
           fix="place the wheel within the surface's S_range")
    return Query(S, y, roll, yaw, pivot, near, pivot_y is not None)


# ====================================================================== records of pairs


def take_pairs(record, index):
    """The same record (a NamedTuple of arrays, one entry per pair) for some pairs only.

    ``index`` is an index or boolean array; every field is indexed with it.
    The records here have it as their method ``take``.

    Parameters
    ----------
    record : NamedTuple
        A record of pairs (:class:`ProfilePoints`, :class:`GapValues`,
        :class:`WheelTangents`, :class:`~switchsurf.contact.locus.Locus`, ...)
        whose fields are arrays of first dimension k, one entry per pair.
    index : int, slice or ndarray of int or bool
        The pairs to keep.

    Returns
    -------
    NamedTuple
        A record of the same type, every field ``field[index]``.
    """
    return type(record)(*(v[index] for v in record))


class ProfilePoints(NamedTuple):
    """Profile quantities of pairs, shape (k,): ρ = R0 − z_w, ρ′, η = y_w − y_p, η′ = y_w′; s and y_w.

    Made by :meth:`Placement.points`; primes are derivatives in s.

    Parameters
    ----------
    s : ndarray, shape (k,)
        Arc length of each pair's wheel profile point (m).
    rho : ndarray, shape (k,)
        Rolling radius ρ = R0 − z_w(s) (m).
    drho : ndarray, shape (k,)
        ρ′ = −z_w′(s) (dimensionless).
    eta : ndarray, shape (k,)
        η = y_w(s) − y_p: the point's lateral place from the wheelset centre (m).
    deta : ndarray, shape (k,)
        η′ = y_w′(s) (dimensionless).
    yw : ndarray, shape (k,)
        The profile's lateral coordinate y_w(s) (m).
    """

    s: np.ndarray
    rho: np.ndarray
    drho: np.ndarray
    eta: np.ndarray
    deta: np.ndarray
    yw: np.ndarray

    take = take_pairs


class GapValues(NamedTuple):
    """The gap and its derivatives at pairs (s, φ), shape (k,) (module docstring).

    ``G``; ``F`` = ∂G/∂φ; ``Gs`` = ∂G/∂s; ``D`` the part of ∂²G/∂φ² without
    the rail's curvature, n_h · (R·q_φφ); ``X`` the wheel point, shape (k, 3);
    ``h`` the rail height under it. NaN where there is no rail under X.
    Made by :meth:`Placement.evaluate`.

    Parameters
    ----------
    G : ndarray, shape (k,)
        The gap G(s, φ) (m), with dz = 0.
    F : ndarray, shape (k,)
        ∂G/∂φ (m/rad).
    Gs : ndarray, shape (k,)
        ∂G/∂s (dimensionless).
    D : ndarray, shape (k,)
        n_h · (R·q_φφ), ∂²G/∂φ² without the rail's curvature (m/rad²).
    X : ndarray, shape (k, 3)
        The wheel point X(s, φ) (m, track frame).
    h : ndarray, shape (k,)
        The rail height h(X_x, X_y) under it (m).
    """

    G: np.ndarray
    F: np.ndarray
    Gs: np.ndarray
    D: np.ndarray
    X: np.ndarray
    h: np.ndarray

    take = take_pairs


class WheelTangents(NamedTuple):
    """The wheel surface's tangents X_s = R·q_s and X_φ = R·q_φ at pairs, shape (k, 3).

    Made by :meth:`Placement.tangents`.

    Parameters
    ----------
    Xs : ndarray, shape (k, 3)
        ∂X/∂s (dimensionless), track frame.
    Xphi : ndarray, shape (k, 3)
        ∂X/∂φ (m/rad), track frame.
    """

    Xs: np.ndarray
    Xphi: np.ndarray

    take = take_pairs


# ====================================================================== the placement


class Placement:
    """Wheels placed at n positions, and the gap G(s, φ) of the module docstring.

    Parameters
    ----------
    surface : RunningSurface
    wheel : WheelProfile
    query : Query
        The positions (:func:`check_query`).

    Attributes
    ----------
    S, yaw, pivot : ndarray, shape (n,)
    R0 : float
        The wheel's nominal radius (m).
    R : ndarray, shape (n, 3, 3)
        Rx(roll)·Rz(yaw) of each position.
    C : ndarray, shape (n, 3)
        Wheelset centres (S, y + y_p, R0), not lifted.
    """

    def __init__(self, surface, wheel, query):
        self.surface = surface
        self.wheel = wheel
        self.S, self.yaw, self.pivot = query.S, query.yaw, query.pivot
        self.R0 = wheel.nominal_radius
        self.R = np.einsum("nij,njk->nik", Rx(query.roll), Rz(query.yaw))
        self.C = np.stack([query.S, query.y + query.pivot, np.full(query.S.shape, self.R0)], axis=-1)

    def points(self, p, s):
        """:class:`ProfilePoints` of pairs (position p, arc length s).

        Parameters
        ----------
        p : ndarray of int, shape (k,)
            Position index of each pair.
        s : ndarray, shape (k,)
            Arc length along the wheel profile of each pair (m).

        Returns
        -------
        ProfilePoints
            ρ, ρ′, η, η′ and y_w of each pair, shape (k,).
        """
        yw, zw = self.wheel.point(s)
        dyw, dzw = self.wheel.point(s, 1)
        return ProfilePoints(s=s, rho=self.R0 - zw, drho=-dzw, eta=yw - self.pivot[p], deta=dyw, yw=yw)

    def phi_bounds(self, p, g):
        """Bounds (lo, hi) on φ from |x| <= ``X_FRACTION``·ρ (x ahead of the wheel centre), and φ where x = 0.

        Parameters
        ----------
        p : ndarray of int, shape (k,)
            Position index of each pair.
        g : ProfilePoints
            The pairs' profile quantities (:meth:`points`).

        Returns
        -------
        lo, hi, phi0 : ndarray, each shape (k,)
            φ (rad) at x = −``X_FRACTION``·ρ, at x = +``X_FRACTION``·ρ and at x = 0.
        """
        xmax = X_FRACTION * g.rho
        return tuple(self.phi_at_x(p, g, x) for x in (-xmax, xmax, 0.0))

    def phi_at_x(self, p, g, x):
        """φ of the circle point x ahead of the wheel centre (the arcsin argument clipped to ±1).

        Parameters
        ----------
        p : ndarray of int, shape (k,)
            Position index of each pair.
        g : ProfilePoints
            The pairs' profile quantities (:meth:`points`).
        x : float or ndarray, shape (k,)
            Distance ahead of the wheel centre along the track (m), X_x − S.

        Returns
        -------
        ndarray, shape (k,)
            φ (rad) in [−π/2, π/2], yaw taken into account.
        """
        psi = self.yaw[p]
        # X_x − S = ρ sin φ cos ψ − η sin ψ (roll leaves x alone)
        return np.arcsin(np.clip((x + g.eta * np.sin(psi)) / (g.rho * np.cos(psi)), -1.0, 1.0))

    @staticmethod
    def _tangents(R, g, c, s):
        """R·q_s and R·q_φ: the wheel surface's tangents X_s and X_φ (rotation R, cos φ and sin φ given)."""
        rho, drho, deta = g.rho, g.drho, g.deta
        Rq_s = np.einsum("kij,kj->ki", R, np.stack([drho * s, deta, -drho * c], axis=-1))
        Rq_phi = np.einsum("kij,kj->ki", R, np.stack([rho * c, np.zeros_like(rho), rho * s], axis=-1))
        return Rq_s, Rq_phi

    def tangents(self, p, g, phi):
        """:class:`WheelTangents` at φ (for the normal): the wheel's alone, no rail height is read.

        Parameters
        ----------
        p : ndarray of int, shape (k,)
            Position index of each pair.
        g : ProfilePoints
            The pairs' profile quantities (:meth:`points`).
        phi : ndarray, shape (k,)
            Angle on each pair's circle (rad, 0 at the bottom, > 0 ahead).

        Returns
        -------
        WheelTangents
            X_s and X_φ of each pair, shape (k, 3).
        """
        return WheelTangents(*self._tangents(self.R[p], g, np.cos(phi), np.sin(phi)))

    def normals(self, p, g, phi):
        """The wheel surface's unit normals X_s × X_φ at pairs, turned upwards: shape (k, 3).

        Parameters
        ----------
        p : ndarray of int, shape (k,)
            Position index of each pair.
        g : ProfilePoints
            The pairs' profile quantities (:meth:`points`).
        phi : ndarray, shape (k,)
            Angle on each pair's circle (rad).

        Returns
        -------
        ndarray, shape (k, 3)
            At a minimum of the gap, the contact's normal (the rail's there).
        """
        tg = self.tangents(p, g, phi)
        n = np.cross(tg.Xs, tg.Xphi)
        n = n / np.linalg.norm(n, axis=1, keepdims=True)
        return np.where(n[:, 2:3] < 0, -n, n)

    def evaluate(self, p, g, phi):
        """:class:`GapValues` of pairs (p, s) at angles φ, shape (k,): one read of the rail height.

        Parameters
        ----------
        p : ndarray of int, shape (k,)
            Position index of each pair.
        g : ProfilePoints
            The pairs' profile quantities (:meth:`points`).
        phi : ndarray, shape (k,)
            Angle on each pair's circle (rad, 0 at the bottom, > 0 ahead).

        Returns
        -------
        GapValues
            G and its derivatives, the wheel point and the rail height under
            it; NaN where there is no rail.
        """
        rho, eta = g.rho, g.eta
        c, s = np.cos(phi), np.sin(phi)
        R = self.R[p]
        q = np.stack([rho * s, eta, -rho * c], axis=-1)
        X = self.C[p] + np.einsum("kij,kj->ki", R, q)
        h, hS, hy = rail_height(self.surface, X[:, 0], X[:, 1])
        # n_h·(R·v) = (Rᵀn_h)·v with n_h = (−h_S, −h_y, 1): the derivatives of G along the wheel's own
        # q_φ = (ρc, 0, ρs), q_s = (ρ′s, η′, −ρ′c) and q_φφ = (−ρs, 0, ρc)
        w = np.einsum("kij,ki->kj", R, np.stack([-hS, -hy, np.ones_like(hS)], axis=-1))
        ws, wc = w[:, 0] * s - w[:, 2] * c, w[:, 0] * c + w[:, 2] * s
        return GapValues(G=X[:, 2] - h, F=rho * wc, Gs=g.drho * ws + g.deta * w[:, 1], D=-rho * ws, X=X, h=h)

    def contact(self, i, k, g, values, tangents, g_min):
        """The :class:`~switchsurf.contact.Contact` of pair k, at position i, for a first touch with lowest gap ``g_min``.

        ``g``, ``values`` and ``tangents`` hold the pair's profile point, gap
        and wheel tangents (with others); the normal is the wheel surface's,
        X_s × X_φ, turned upwards.

        Parameters
        ----------
        i : int
            Index of the position (of the wheel centre's S).
        k : int
            Index of the pair in ``g``, ``values`` and ``tangents``.
        g : ProfilePoints
            Profile quantities of the pairs.
        values : GapValues
            Gap values of the pairs, at the minimum's φ.
        tangents : WheelTangents
            Wheel tangents of the pairs, at the same φ.
        g_min : float
            The lowest gap of the position (m); the contact's ``gap`` is
            measured from it.

        Returns
        -------
        Contact
            The rail point, gap, wheel coordinates, contact angle and normal.
        """
        X = values.X[k]
        n = np.cross(tangents.Xs[k], tangents.Xphi[k])
        n = n / np.linalg.norm(n)
        if n[2] < 0:
            n = -n
        return Contact(x=float(X[0]), y=float(X[1]), z=float(values.h[k]), gap=float(values.G[k] - g_min),
                       y_wheel=float(g.yw[k]), radius=float(g.rho[k]), angle=float(np.arctan2(-n[1], n[2])),
                       normal=n, s_wheel=float(g.s[k]), x_wheel=float(X[0] - self.S[i]))
