"""What every running surface shares, whichever way it is built.

A running surface is a family of segments (thesis mode) or parts (parts
mode), each a patch p(t, S) = (y, z) in the yz-plane of a track curve's frame,
t ∈ [0, 1] across the segment and S along the curve, placed in space by

    r(t, S) = R(S) + A(S)·[0, y, z]ᵀ        (thesis eq. 2.5, §3.3).

:class:`RunningSurface` holds everything that follows from the local patch
and the track frame, written once for both modes: the checking of queries,
the meaning of ``ends`` and ``S_range``, the global point, tangents, normal,
second derivatives and principal curvatures, the creases across joins, the
segment boundaries, ``locate`` and ``height``, and grids for plots and
export. A mode supplies its local evaluation.

The ends
--------
Both modes mean the same by ``ends``. With ``ends="error"`` the surface is
defined from the first to the last section (slice) and refuses S beyond.
With ``ends="sweep"`` (the default) it continues over the whole track curve:
let S_e be the first (or last) section position, p_e(t) = p(t, S_e) the end
profile and d_e(t) = ∂p/∂S(t, S_e) its one-sided slope there. At distance
s = S − S_e beyond it (negative before the first section)

    p(t, S) = p_e(t) + d_e(t)·g(s),   g(s) = s·(1 − |s|/ℓ)²  for |s| ≤ ℓ,
    p(t, S) = p_e(t)                                    for |s| > ℓ,

placed on the track frame at S. g(0) = 0, g′(0) = 1 and g(±ℓ) = g′(±ℓ) = 0,
so p and ∂p/∂S are continuous at S_e and at S_e ± ℓ: the surface is C¹ in S
at both junctions (not C²), and beyond the blend zone of length ℓ (default:
the first and last section spacing) it is exactly the end profile swept
along the track curve. Inside the zone the profile departs from p_e by at
most 4ℓ/27·|d_e|. g is a cubic in s (:func:`end_blend` gives it and its
derivatives in closed form), so a mode whose patch is piecewise polynomial in
S can hold the blend zones as pieces of its own: parts mode does, with the
cubic Hermite coefficients written by
:func:`switchsurf.surfaces.parts.build.end_pieces`.

The blend into an end profile
-----------------------------
With an incoming or outgoing profile P at S_T (``targets``), the segments it
continues blend over the whole distance L = |S_T − S_e| into it instead, and
beyond S_T the surface is P swept. A point of fixed t must not travel on the
chord from p_e(t) to P(t): where the two profiles share a convex crown but
their segments end at different places, p_e(t) and P(t) sit apart on that
crown, and the chord sags below it. Both modes move points along the
profiles instead. With s = |S − S_e|, u = s/L, the smoothstep
h(u) = 3u² − 2u³ and the slope carrier g_a(s) = s·(1 − s/a)² on [0, a]
(0 beyond; g_a(0) = 0, g_a′(0) = 1, g_a(a) = g_a′(a) = 0, g_a <= 4a/27):

- thesis mode (profiles are graphs z(y); :mod:`switchsurf.surfaces.blend`)

      y(t, S) = y_e(t) + y_S(t)·g_a(s) + (y_P(t) − y_e(t))·h(u),
      z(t, S) = (1 − h(u))·z_e(y(t, S)) + h(u)·z_P(y(t, S)) + c(t)·g_a(s),

  z_e, z_P the end section's and the profile's own splines over their whole
  width (beyond a profile's last node its tangent line), y_S = ∂y/∂S at S_e
  and c = z_S − z_e′(y_e)·y_S the inner surface's slope ∂z/∂S at constant y
  there. Along constant y the height is the convex combination
  (1 − h)·z_e(y) + h·z_P(y) of the two profiles' heights plus at most
  |c|·4a/27. Its derivatives follow by the chain rule (z_t = Z_y·y_t,
  z_tt = Z_yy·y_t² + Z_y·y_tt, z_S = Z_y·y_S + Z_S, …);
- parts mode (parametric slices held as B-spline columns) resamples the end
  profile at the points nearest the neighbouring slice's, so that on a shared
  crown corresponding points lie one above the other, and blends each column

      c(s) = c_e + d_e·g_a(s) + (c_T − c_e)·h(u),

  a cubic on [0, a] and on [a, L] (:func:`~switchsurf.surfaces.parts.build.end_pieces`).

At s = 0 both are the inner surface with its slope in S (h′(0) = 0,
g_a′(0) = 1), at s = L the profile with zero slope: C¹ at both junctions,
exact at both ends. a is L unless the slope term would then reach more than
:data:`~switchsurf.surfaces.blend.END_SLOPE_DEPARTURE` (20 µm):
a = 27·20 µm / (4·max|c|) (:func:`~switchsurf.surfaces.blend.slope_decay_length`).

What a mode supplies
--------------------
:class:`RunningSurface` is an abstract base class (``abc``, the standard library's): a mode
derives from it, calls ``super().__init__(curve, S_sections, ends,
blend_length, orientation, targets)`` with its track curve, section
positions, ``ends``, blend lengths, the orientation of each segment and the
positions of its end profiles (the base checks ``ends`` and
``blend_length``), and implements the abstract members — a class that
lacks one cannot be instantiated (``TypeError`` names it):

- ``n_segments`` (property): the number of segments (parts);
- ``_local(seg, t, S, nt, nS)`` → ndarray (Q, nt + 1, nS + 1, 2), the local
  derivatives D[q, a, b] = ∂^(a+b)(y, z)/∂t^a ∂S^b at checked, flat queries
  anywhere in ``S_range`` (NaN where a part is absent); a mode that
  evaluates only between the sections gets the ends from
  ``_with_end_blends``;
- ``data_sections`` (property): the data it was built from, each seen as a
  profile section (what plots and views draw);
- ``presence_changes`` (property): where the set of present segments
  (parts) changes along the track.

It may override, where it knows better than the base's general defaults:

- ``_locate(S, y)`` → (seg, t), flat, seg = −1 and t = NaN where
  nothing covers y; the default finds the segment whose boundary curves
  enclose y and solves y(t, S) = y by Newton's method;
- ``_height(S, y, gradient)`` → (z, ∂z/∂S, ∂z/∂y), flat, the
  slopes None without ``gradient``; the default evaluates the jet at the
  point ``_locate`` finds (:func:`~switchsurf.surfaces.geometry.height_from_jet`).
  Parts mode solves for its lateral parameter directly; thesis mode finds
  segment and t in closed form between the sections of a tensor patch, and
  calls these defaults beyond them;
- ``_spline_range``: the first and last section its splines in S run
  through (default the first and last section), and ``_section_noun``, what
  its sections are called in messages ("sections", "slices").
"""

from __future__ import annotations

import abc
from dataclasses import dataclass

import numpy as np

from ..errors import DomainError, SurfaceError
from ..polynomials import hermite_basis
from ..segments import segment_name
from ..validate import beyond, choice, count, real, whole_numbers, within
from . import geometry as geo
from .blend import departure_rate, lateral_blend, slope_decay_length, vertical_blend

__all__ = ["RunningSurface", "check_surface", "SurfaceGrid", "end_blend", "S_SLACK", "T_SLACK"]

#: Slack (m) when a query S is compared with the ends of S_range, so that S
#: computed by floating-point arithmetic at an end is accepted.
S_SLACK = 1e-9

#: Slack of t beyond [0, 1] accepted as rounding (and clipped).
T_SLACK = 1e-12

ENDS = ("sweep", "error")


@dataclass(frozen=True)
class SurfaceGrid:
    """Surface sampled on a (segment, S, t) grid.

    Parameters
    ----------
    t : ndarray, shape (n_t,)
        Segment parameter values.
    S : ndarray, shape (n_S,)
        Track positions (m).
    points : ndarray, shape (m, n_S, n_t, 3)
        Global points (m) of each segment; NaN where a part is absent.
    normals : ndarray, shape (m, n_S, n_t, 3)
        Unit normals, away from the material.
    local : ndarray, shape (m, n_S, n_t, 2)
        (y, z) in the track frame (m).

    Attributes
    ----------
    n_segments : int
        Number of segments sampled (m, the first axis of ``points``).
    """

    t: np.ndarray
    S: np.ndarray
    points: np.ndarray
    normals: np.ndarray
    local: np.ndarray

    @property
    def n_segments(self):
        """Number of segments (parts) on the grid, m."""
        return self.points.shape[0]


def end_blend(s, side, ell):
    """The end blend g(s) = s·(1 − side·s/ℓ)² on 0 <= side·s <= ℓ, zero beyond, and g′, g″.

    The closed form of the blend of the module docstring, g = side·ℓ·h10(side·s/ℓ).
    Neither mode calls it — ``RunningSurface._with_end_blends`` and the end
    pieces of parts mode build the blend from the cubic Hermite kernels of
    :mod:`switchsurf.polynomials` — it is the reference they agree with,
    written out independently of them.

    Parameters
    ----------
    s : ndarray
        Distance beyond the end section (m): negative before the first
        (side = −1), positive after the last (side = +1).
    side : {-1.0, 1.0}
        Which end: −1.0 before the first section, +1.0 after the last.
    ell : float
        Length of the blend zone (m).

    Returns
    -------
    g : ndarray, shape of ``s``
        The blend g(s) (m); zero beyond the zone (side·s > ℓ).
    g1 : ndarray, shape of ``s``
        g′(s), dimensionless (1 at s = 0, 0 at the zone's far end).
    g2 : ndarray, shape of ``s``
        g″(s) (1/m).
    """
    w = side * s / ell
    inside = w <= 1.0
    g = np.where(inside, s * (1.0 - w) ** 2, 0.0)
    g1 = np.where(inside, (1.0 - w) * (1.0 - 3.0 * w), 0.0)
    g2 = np.where(inside, (-4.0 * side + 6.0 * s / ell) / ell, 0.0)
    return g, g1, g2


class RunningSurface(abc.ABC):
    """The public face of a running surface (both modes); see the module docstring.

    An abstract base class: a mode derives from it and supplies its local
    evaluation (module docstring, "What a mode supplies").

    Parameters
    ----------
    curve : TrackCurve
        The track curve the surface is placed on.
    S_sections : array_like, shape (n,), increasing
        Positions of the sections (slices) the surface is built from (m).
    ends : {"sweep", "error"}
        What the surface is beyond the first and last section.
    blend_length : float, (float, float) or None
        Lengths (m) of the blend zones of ``ends="sweep"``; None: the first
        and last section spacing.
    orientation : array_like, shape (n_segments,)
        ±1 per segment: the normal is orientation·(r_S × r_t)/|…|.
    targets : (float or None, float or None)
        Positions of the end profiles the surface blends into before the
        first and after the last section its splines in S run through
        (``_spline_range``): the incoming and outgoing rail, or None (the
        blend to the end section itself).

    Attributes
    ----------
    curve : TrackCurve
        The track curve the surface is placed on.
    S_sections : ndarray, shape (n,)
        Positions of the sections (slices) the surface is built from (m).
    ends : {"sweep", "error"}
    blend_length : (float, float)
        Lengths (m) of the blend zones before the first and after the last section.
    S_ends : (float, float)
        Where the surface's own data end (m): the first and last section,
        or the incoming and outgoing profile when it has them.

    Raises
    ------
    SurfaceError
        ``ends`` is not one of its choices, or ``blend_length`` is not one
        or two positive lengths.
    """

    #: What the data sections are called in messages ("sections", "slices").
    _section_noun = "sections"

    #: The rail the surface belongs to, "right" or "left" (None where the data do not say):
    #: a wheel of the other side is refused by the contact search.
    side = None

    # ------------------------------------------------------------ set-up
    def __init__(self, curve, S_sections, ends, blend_length, orientation, targets=(None, None)):
        """Store what the base needs; check ``ends`` and ``blend_length`` (see the class docstring)."""
        choice(ends, "ends", ENDS, error=SurfaceError)
        S_k = np.array(S_sections, dtype=float)
        S_k.setflags(write=False)
        if blend_length is None:
            blend_length = (S_k[1] - S_k[0], S_k[-1] - S_k[-2])
        ell = real(blend_length, "blend_length", error=SurfaceError)
        if ell.shape not in ((), (2,)) or not np.all(ell > 0):
            raise SurfaceError(f"blend_length {blend_length!r} must be one or two positive lengths",
                               fix="give a length in metres, e.g. the section spacing")
        self.curve = curve
        self.S_sections = S_k
        self.ends = ends
        ell = np.broadcast_to(ell, (2,))
        self.blend_length = (float(ell[0]), float(ell[1]))
        self._orient = np.asarray(orientation, dtype=float)
        self._targets_S = tuple(None if T is None else float(T) for T in targets)
        self.S_ends = tuple(float(S_k[k]) if T is None else T for k, T in zip((0, -1), self._targets_S))

    # ------------------------------------------------------- what a mode supplies
    @property
    @abc.abstractmethod
    def n_segments(self):
        """Number of segments (parts) of the surface."""

    @abc.abstractmethod
    def _local(self, seg, t, S, nt, nS):
        """Local derivatives D[q, a, b, c] = ∂^(a+b) p_c/∂t^a ∂S^b, shape (Q, nt + 1, nS + 1, 2).

        Parameters
        ----------
        seg : ndarray of int, shape (Q,)
            Segment (part) of each query, checked.
        t : ndarray, shape (Q,)
            Place within the segment, in [0, 1].
        S : ndarray, shape (Q,)
            Track positions (m), within :attr:`S_range`.
        nt, nS : int
            Highest derivative orders in t and S (each 0, 1 or 2).

        Returns
        -------
        ndarray, shape (Q, nt + 1, nS + 1, 2)
            (y, z) and their derivatives (m, per unit t, per metre of S);
            NaN where a part is absent.
        """

    @property
    @abc.abstractmethod
    def data_sections(self):
        """The data the surface was built from, each seen as a profile section, in order of S.

        Each item answers what a :class:`~switchsurf.profile.ProfileSection`
        answers to a plot or a view: ``S``, the node arrays ``y`` and ``z``,
        ``sec(y)`` (the height at y), ``n_segments``, ``breakpoints``,
        ``segment_ends(j)``, ``curve`` and ``label``.

        Returns
        -------
        tuple, length :attr:`n_sections`
        """

    @property
    @abc.abstractmethod
    def presence_changes(self):
        """Track positions (m) where the set of present segments (parts) changes, increasing.

        A segment is absent where the surface has no material of it (NaN):
        a part that ends in parts mode, a blade before its toe in thesis mode.

        Returns
        -------
        ndarray, shape (k,)
            Each position is the first section (slice) from which on the set
            differs from the one before it; empty when every segment is
            present everywhere.
        """

    # --------------------------------------------------------------- domain
    @property
    def blend_zones(self):
        """((start, end), (start, end)): where the surface blends into its ends (m), before the
        first and after the last section — to the incoming/outgoing rail when it has them."""
        lo, hi = self._spline_range
        first = (self._targets_S[0], lo) if self._targets_S[0] is not None else (lo - self.blend_length[0], lo)
        last = (hi, self._targets_S[1]) if self._targets_S[1] is not None else (hi, hi + self.blend_length[1])
        return first, last

    @property
    def _spline_range(self):
        """First and last section the splines in S run through (m)."""
        return float(self.S_sections[0]), float(self.S_sections[-1])

    @property
    def n_sections(self):
        """Number of sections (slices) the surface is built from."""
        return self.S_sections.size

    @property
    def S_range(self):
        """(S_min, S_max) where the surface may be evaluated (m).

        The whole track curve for ``ends="sweep"``; for ``ends="error"`` the
        first to the last section, or the incoming to the outgoing profile
        when the surface has them (``S_ends``).
        """
        if self.ends == "sweep":
            return self.curve.S_range
        return self.S_ends

    def _prepare(self, segment, t, S):
        """Broadcast and check a query; return flat (seg, t, S) and the broadcast shape.

        Refuses what is surely a mistake (:mod:`switchsurf.validate`): arrays
        that do not broadcast; a segment that is not a whole number in range;
        a t or S that is not a real number (bool, str, complex, None) or is
        NaN or infinite; a t outside [0, 1] beyond rounding (:data:`T_SLACK`),
        an S outside :attr:`S_range` (:data:`S_SLACK`).
        """
        m = self.n_segments
        seg = whole_numbers(segment, "segment", lo=0, hi=m - 1, error=DomainError,
                            detail=f"this surface has {m} segments, numbered 0 .. {m - 1} (I .. {segment_name(m - 1)})",
                            fix=f"choose a segment number in that range (segment I is 0)")
        # NaN and infinity are caught by the range checks, which say where the range is
        t = real(t, "t", error=DomainError, unit="", allow_nan=True, allow_inf=True,
                 fix="give t as a float in [0, 1] (0 at the segment's start, 1 at its end)")
        S = real(S, "S", error=DomainError, allow_nan=True, allow_inf=True)
        try:
            seg, t, S = np.broadcast_arrays(seg, t, S)
        except ValueError:
            raise DomainError(f"segment, t and S do not broadcast together: shapes "
                              f"{np.shape(segment)}, {np.shape(t)}, {np.shape(S)}",
                              fix="give arrays of one shape, or shapes numpy can broadcast") from None
        shape = seg.shape
        t = t.ravel()
        bad = ~((t >= -T_SLACK) & (t <= 1.0 + T_SLACK))
        if np.any(bad):
            v = float(t[bad][0])
            by = f" by {max(v - 1.0, -v):.3g}" if np.isfinite(v) else ""
            raise DomainError(f"t = {v!r} is outside [0, 1]{by}; t must lie in [0, 1], the relative place within a "
                              "segment", fix="use 0 <= t <= 1, and the next segment beyond")
        t = np.clip(t, 0.0, 1.0)
        return seg.ravel(), t, self._check_S(S.ravel(), real_checked=True), shape

    def _check_S(self, S, real_checked=False):
        """S (flat, float) checked (real, finite, within :attr:`S_range`) and clipped to it;
        ``real_checked``: S has been through ``real`` already (the range check is what is left)."""
        if not real_checked:
            S = real(S, "S", error=DomainError, allow_nan=True, allow_inf=True)     # the range check below says
        lo, hi = self.S_range
        bad = ~((S >= lo - S_SLACK) & (S <= hi + S_SLACK))
        if np.any(bad):
            s = float(S[bad][0])
            c_lo, c_hi = self.curve.S_range
            noun = self._section_noun
            if self.ends == "error" and c_lo <= s <= c_hi:
                raise DomainError(beyond(s, lo, hi, name="S", what=f"the {noun}") + ", and this surface was "
                                  "built with ends='error'", S=s,
                                  fix=f"query between the first and last of the {noun}, "
                                      "or build with ends='sweep'")
            within(S, c_lo, c_hi, name="S", slack=S_SLACK, what="the track curve", error=DomainError,
                   fix="query within the surface's S_range, or extend the track data")
        return np.clip(S, lo, hi)

    def _broadcast_Sy(self, S, y):
        S = real(S, "S", error=DomainError, allow_nan=True, allow_inf=True)     # _check_S says where it may lie
        y = real(y, "y", error=DomainError)
        try:
            S, y = np.broadcast_arrays(S, y)
        except ValueError:
            raise DomainError(f"S and y do not broadcast together: shapes {np.shape(S)}, {np.shape(y)}",
                              fix="give arrays of one shape") from None
        return S.shape, self._check_S(S.ravel(), real_checked=True), y.ravel()

    # --------------------------------------------------------------- ends
    def _with_end_blends(self, kernel, seg, t, S, nt, nS, targets=(None, None), lateral=False):
        """Local derivatives with the ends, from a kernel valid between the sections.

        ``kernel(seg, t, S, nt, nS)`` evaluates for S within the sections.
        Beyond them the surface blends in S from the end section (value p_e,
        slope d_e) to a target profile P reached with zero slope, then P is
        swept. A target with graphs z(y) (``near``, ``graph``: an
        :class:`~switchsurf.surfaces.thesis.EndProfile`) is blended into
        vertically (:func:`~switchsurf.surfaces.blend.vertical_blend`; module
        docstring, "The blend into an end profile"). Otherwise, and without a
        target, the cubic Hermite

            p = h00(u)·p_e + h10(u)·L·d_e + h01(u)·P,   u = |S − S_e| / L ∈ [0, 1],

        with the Hermite basis h00 = 2u³ − 3u² + 1, h10 = u³ − 2u² + u,
        h01 = −2u³ + 3u² (slopes taken along the distance from S_e). Without
        a target, P is the end section itself at L = ``blend_length``, and
        the blend is the p_e + d_e·g(s) of the module docstring.

        Parameters
        ----------
        targets : (target, target)
            Before the first and after the last section: None, or an object
            with ``S`` (its position, m) and ``jet(seg, t, nt)`` → ndarray
            (Q, nt + 1, 2), the target profile's local point and
            t-derivatives, NaN for the segments it lacks; with ``near`` and
            ``graph`` (:class:`~switchsurf.surfaces.blend.Graph`) and
            ``decay`` (the length a, m) it is blended into vertically.
        lateral : bool
            Only y is wanted (:meth:`_lateral`): in a vertical blend z is
            left NaN and its compositions are not evaluated; y is the same
            number as with z.
        """
        lo, hi = float(self.S_sections[0]), float(self.S_sections[-1])
        S_in = np.clip(S, lo, hi)
        if S.size == 0 or (S.min() >= lo and S.max() <= hi):
            return kernel(seg, t, S_in, nt, nS)
        full = kernel(seg, t, S_in, nt, max(nS, 1))
        out = full[:, :, : nS + 1].copy()
        for k, (side, S_e, mask) in enumerate(((-1.0, lo, S < lo), (1.0, hi, S > hi))):
            if not np.any(mask):
                continue
            E = full[mask]
            p_e, d_e = E[:, :, 0], side * E[:, :, 1]            # slope along the distance from S_e
            target = targets[k]
            if target is not None and getattr(target, "near", None) is not None:
                out[mask] = self._vertical_blend(E, target, seg[mask], t[mask], np.abs(S[mask] - S_e), side, nt, nS,
                                                 lateral)
                continue
            if target is None:
                L, P = self.blend_length[k], p_e
            else:
                L, P = abs(target.S - S_e), target.jet(seg[mask], t[mask], nt)
            w = np.abs(S[mask] - S_e) / L
            H = hermite_basis(np.minimum(w, 1.0), nS)[:, :, :, None, None]    # (nS+1, 4, Q, 1, 1)
            H[1:, :, w > 1.0] = 0.0                            # beyond the zone P is swept: constant in S
            o = np.zeros(E.shape[:2] + (nS + 1, 2))
            for order, basis in enumerate(H):
                o[:, :, order] = (basis[0] * p_e + basis[1] * L * d_e + basis[2] * P) * (side / L) ** order
            out[mask] = o
        return out

    def _vertical_blend(self, E, target, seg, t, s, side, nt, nS, lateral=False):
        """The blend into an end profile with graphs z(y) (:mod:`switchsurf.surfaces.blend`):
        (Q, nt + 1, nS + 1, 2) at distance s from the end section, its sweep from s >= L on;
        ``lateral``: y alone within the zone (z NaN there)."""
        L = abs(target.S - self._spline_range[0 if side < 0 else 1])
        P = target.jet(seg, t, nt)
        o = np.zeros(E.shape[:2] + (nS + 1, 2))
        o[:, :, 0] = P
        o[~np.isfinite(P[:, 0, 0])] = np.nan
        inside = (s < L) & np.isfinite(P[:, 0, 0])
        if np.any(inside) and lateral:
            o[inside, ..., 0] = lateral_blend(E[inside], P[inside], s[inside], L, target.decay, side, nt, nS)
            o[inside, ..., 1] = np.nan
        elif np.any(inside):
            o[inside] = vertical_blend(E[inside], P[inside], s[inside], L, target.decay, side, target.near,
                                       target.graph, nt, nS)
        return o

    def _slope_decay(self, kernel, k, S_T, segments, n=257):
        """Length (m) over which the end slope decays in the blend into an end profile at S_T before
        the first (k = 0) or after the last (k = 1) section: :func:`~switchsurf.surfaces.blend.slope_decay_length`
        of the :func:`~switchsurf.surfaces.blend.departure_rate` at n points of each continued segment."""
        S_e = self._spline_range[k]
        seg = np.repeat(np.asarray(segments, dtype=np.intp), n)
        t = np.tile(np.linspace(0.0, 1.0, n), len(segments))
        D = kernel(seg, t, np.full(t.size, S_e), 1, 1)
        return slope_decay_length(abs(S_T - S_e), departure_rate(D[:, 1, 0], D[:, 0, 1]))

    # ------------------------------------------------------------ global
    CHUNK = 8192
    """Queries evaluated per pass: keeps temporaries in cache (speed only)."""

    def _track(self, S, nd):
        """:func:`~switchsurf.surfaces.geometry.track_jets` of this surface's curve."""
        return geo.track_jets(self.curve, S, nd)

    def _global(self, seg, t, S, nd, track=None):
        """r and its derivatives up to order nd: dict of (Q, 3) arrays, plus the local D."""
        Q = t.size
        if Q <= self.CHUNK:
            return self._global_chunk(seg, t, S, nd, track)
        parts = []
        for i in range(0, Q, self.CHUNK):
            sl = slice(i, i + self.CHUNK)
            tr = None if track is None else geo.slice_track(track, sl)
            parts.append(self._global_chunk(seg[sl], t[sl], S[sl], nd, tr))
        return {k: np.concatenate([p[k] for p in parts]) for k in parts[0]}

    def _global_chunk(self, seg, t, S, nd, track):
        D = self._local(seg, t, S, nd, nd)
        with np.errstate(invalid="ignore"):
            out = geo.global_derivatives(D, track if track is not None else self._track(S, nd), nd)
        out["D"] = D
        return out

    def _unit_normal(self, seg, r_t, r_S):
        with np.errstate(invalid="ignore"):
            n = np.cross(r_S, r_t) * self._orient[seg][:, None]
            return n / np.linalg.norm(n, axis=-1, keepdims=True)

    def _query(self, segment, t, S, nd):
        seg, t, S, shape = self._prepare(segment, t, S)
        return self._global(seg, t, S, nd), seg, shape

    # ------------------------------------------------------------- public
    def local_point(self, segment, t, S, nu_t=0, nu_S=0):
        """Local point (y, z)(t, S) in the track frame, or a partial derivative.

        Parameters
        ----------
        segment : int or array_like of int
            Segment (part) number, 0 .. n_segments − 1, from the track-centre
            side (0 is the thesis's segment I).
        t : float or array_like
            Place within the segment, 0 <= t <= 1 (thesis §3.3).
        S : float or array_like
            Track position (m), within :attr:`S_range`.
        nu_t, nu_S : int
            Orders of the t- and S-derivative (each 0..2).

        Returns
        -------
        ndarray, shape (..., 2)
            (y, z) in metres (derivatives per unit t and per metre of S), with
            ``...`` the broadcast shape of segment, t and S; NaN where a part
            is absent.
        """
        seg, t, S, shape = self._prepare(segment, t, S)
        nu_t, nu_S = (int(whole_numbers(nu, name, lo=0, hi=2, error=DomainError, fix="use orders 0, 1 or 2"))
                      for name, nu in (("nu_t", nu_t), ("nu_S", nu_S)))
        D = self._local(seg, t, S, nu_t, nu_S)
        return D[:, nu_t, nu_S].reshape(shape + (2,))

    def point(self, segment, t, S):
        """Global point r(t, S) = R(S) + A(S)·[0, y, z] (thesis eq. 2.5, §3.3).

        Parameters
        ----------
        segment : int or array_like of int
            Segment (part) number, 0 .. n_segments − 1, from the track-centre side.
        t : float or array_like
            Place within the segment, 0 <= t <= 1.
        S : float or array_like
            Track position (m), within ``S_range``.

        Returns
        -------
        ndarray, shape (..., 3)
            Global coordinates (m); ``...`` is the broadcast shape of segment, t and S.
        """
        g, _, shape = self._query(segment, t, S, 0)
        return g["r"].reshape(shape + (3,))

    def tangents(self, segment, t, S):
        """Tangent vectors (r_t, r_S) of the surface.

        r_t = A·[0, y_t, z_t] (m per unit t, across the rail) and
        r_S = R′ + A′·[0, y, z] + A·[0, y_S, z_S] (dimensionless, along it).

        Parameters
        ----------
        segment : int or array_like of int
            Segment (part) number, 0 .. n_segments − 1, from the track-centre
            side (0 is the thesis's segment I).
        t : float or array_like
            Place within the segment, 0 <= t <= 1 (0 at its start, 1 at its end).
        S : float or array_like
            Track position (m), within :attr:`S_range`; segment, t and S
            broadcast together.

        Returns
        -------
        r_t : ndarray, shape (..., 3)
            ∂r/∂t, global (m per unit t); ``...`` is the broadcast shape of
            segment, t and S; NaN where a part is absent.
        r_S : ndarray, shape (..., 3)
            ∂r/∂S, global (dimensionless).

        Raises
        ------
        DomainError
            A segment that is not a whole number in 0 .. n_segments − 1, a t
            outside [0, 1], an S outside :attr:`S_range` (or not finite), or
            arrays that do not broadcast together.
        """
        g, _, shape = self._query(segment, t, S, 1)
        return g["r_t"].reshape(shape + (3,)), g["r_S"].reshape(shape + (3,))

    def normal(self, segment, t, S):
        """Unit normal, shape (..., 3), pointing away from the rail material (upwards on the running surface).

        Parameters
        ----------
        segment : int or array_like of int
            Segment (part) number, 0 .. n_segments − 1, from the track-centre
            side (0 is the thesis's segment I).
        t : float or array_like
            Place within the segment, 0 <= t <= 1 (0 at its start, 1 at its end).
        S : float or array_like
            Track position (m), within :attr:`S_range`; segment, t and S
            broadcast together.

        Returns
        -------
        ndarray, shape (..., 3)
            Unit normal orientation·(r_S × r_t)/|r_S × r_t| (global,
            dimensionless); ``...`` is the broadcast shape of segment, t and
            S; NaN where a part is absent.

        Raises
        ------
        DomainError
            A segment that is not a whole number in 0 .. n_segments − 1, a t
            outside [0, 1], an S outside :attr:`S_range` (or not finite), or
            arrays that do not broadcast together.
        """
        g, seg, shape = self._query(segment, t, S, 1)
        return self._unit_normal(seg, g["r_t"], g["r_S"]).reshape(shape + (3,))

    def evaluate(self, segment, t, S, second=False):
        """Point, tangents and normal in one pass (what a contact search needs).

        Parameters
        ----------
        segment : int or array_like of int
            Segment (part) number, 0 .. n_segments − 1, from the track-centre
            side (0 is the thesis's segment I).
        t : float or array_like
            Place within the segment, 0 <= t <= 1 (0 at its start, 1 at its end).
        S : float or array_like
            Track position (m), within :attr:`S_range`; segment, t and S
            broadcast together.
        second : bool
            Also return the second derivatives r_tt, r_tS and r_SS.

        Returns
        -------
        dict of str -> ndarray
            ``"point"``, ``"r_t"``, ``"r_S"``, ``"normal"``, each of shape
            (..., 3); with ``second=True`` also ``"r_tt"``, ``"r_tS"``, ``"r_SS"``.
            ``...`` is the broadcast shape of segment, t and S; the point in
            m, r_t in m per unit t, r_S dimensionless, r_tt in m, r_tS per
            unit t, r_SS in 1/m; NaN where a part is absent.

        Raises
        ------
        DomainError
            A segment that is not a whole number in 0 .. n_segments − 1, a t
            outside [0, 1], an S outside :attr:`S_range` (or not finite), or
            arrays that do not broadcast together.
        """
        g, seg, shape = self._query(segment, t, S, 2 if second else 1)
        out = {"point": g["r"], "r_t": g["r_t"], "r_S": g["r_S"],
               "normal": self._unit_normal(seg, g["r_t"], g["r_S"])}
        if second:
            out.update(r_tt=g["r_tt"], r_tS=g["r_tS"], r_SS=g["r_SS"])
        return {k: v.reshape(shape + (3,)) for k, v in out.items()}

    def second_derivatives(self, segment, t, S):
        """(r_tt, r_tS, r_SS), each of shape (..., 3).

        r_tt = A·p_tt, r_tS = A′·p_t + A·p_tS,
        r_SS = R″ + A″·p + 2A′·p_S + A·p_SS, with p = [0, y, z].

        Parameters
        ----------
        segment : int or array_like of int
            Segment (part) number, 0 .. n_segments − 1, from the track-centre
            side (0 is the thesis's segment I).
        t : float or array_like
            Place within the segment, 0 <= t <= 1 (0 at its start, 1 at its end).
        S : float or array_like
            Track position (m), within :attr:`S_range`; segment, t and S
            broadcast together.

        Returns
        -------
        r_tt : ndarray, shape (..., 3)
            ∂²r/∂t² (m per unit t²); ``...`` is the broadcast shape of
            segment, t and S; NaN where a part is absent.
        r_tS : ndarray, shape (..., 3)
            ∂²r/∂t∂S (per unit t).
        r_SS : ndarray, shape (..., 3)
            ∂²r/∂S² (1/m).

        Raises
        ------
        DomainError
            A segment that is not a whole number in 0 .. n_segments − 1, a t
            outside [0, 1], an S outside :attr:`S_range` (or not finite), or
            arrays that do not broadcast together.
        """
        e = self.evaluate(segment, t, S, second=True)
        return e["r_tt"], e["r_tS"], e["r_SS"]

    def principal_curvatures(self, segment, t, S):
        """Principal curvatures and directions of the surface.

        From the first fundamental form (E, F, G) = (r_t·r_t, r_t·r_S, r_S·r_S)
        and the second (L, M, N) = (r_tt·n, r_tS·n, r_SS·n) with the unit
        normal n of :meth:`normal`: κ = H ± √(H² − K). The sign convention
        follows the normal: κ < 0 where the surface bends away from n (a
        convex rail crown, z″ < 0 in the thesis's terms), κ > 0 in a valley.

        Parameters
        ----------
        segment : int or array_like of int
            Segment (part) number, 0 .. n_segments − 1, from the track-centre
            side (0 is the thesis's segment I).
        t : float or array_like
            Place within the segment, 0 <= t <= 1 (0 at its start, 1 at its end).
        S : float or array_like
            Track position (m), within :attr:`S_range`; segment, t and S
            broadcast together.

        Returns
        -------
        kappa : ndarray, shape (..., 2)
            Principal curvatures (1/m), ascending.
        directions : ndarray, shape (..., 2, 3)
            Corresponding unit tangent directions (global).

        Raises
        ------
        DomainError
            A segment that is not a whole number in 0 .. n_segments − 1, a t
            outside [0, 1], an S outside :attr:`S_range` (or not finite), or
            arrays that do not broadcast together.
        """
        g, seg, shape = self._query(segment, t, S, 2)
        n = self._unit_normal(seg, g["r_t"], g["r_S"])
        with np.errstate(invalid="ignore"):
            kappa, dirs = geo.principal_curvatures(g["r_t"], g["r_S"], g["r_tt"], g["r_tS"], g["r_SS"], n)
        return kappa.reshape(shape + (2,)), dirs.reshape(shape + (2, 3))

    # ----------------------------------------------------------- joins
    def _S_samples(self, S):
        """Flat S (m), checked and not empty; None: 401 points over the sections plus the section positions."""
        if S is None:
            lo, hi = float(self.S_sections[0]), float(self.S_sections[-1])
            return np.union1d(np.linspace(lo, hi, 401), self.S_sections)
        S = real(S, "S", error=DomainError).ravel()
        if S.size == 0:
            raise DomainError("S is empty: there is nowhere to evaluate",
                              fix="give at least one position, or S=None for the default samples")
        self._check_S(S)
        return S

    def join_creases(self, S=None):
        """Angle between the normals of neighbouring segments across each join.

        The thesis's scheme makes the joins continuous but not tangent
        continuous (§3.4); this measures the kink. NaN where a part is absent.

        Parameters
        ----------
        S : array_like, shape (n_S,), optional
            Where to measure (m); default 401 points over the sections plus
            the section positions.

        Returns
        -------
        S : ndarray, shape (n_S,)
        angle : ndarray, shape (n_segments − 1, n_S)
            Crease angle (rad) of join j (between segment j and j + 1).
        """
        S = self._S_samples(S)
        m = self.n_segments
        if m < 2:
            return S, np.zeros((0, S.size))
        seg = np.concatenate([np.repeat(np.arange(m - 1), S.size), np.repeat(np.arange(1, m), S.size)])
        t = np.concatenate([np.ones((m - 1) * S.size), np.zeros((m - 1) * S.size)])
        n = self.normal(seg, t, np.tile(S, 2 * (m - 1))).reshape(2, m - 1, S.size, 3)
        return S, geo.angle_between(n[0], n[1])

    def max_crease(self, S=None):
        """Largest join crease: (angle in rad, join number, S in m).

        Joins where a part is absent are left out; (0.0, None, None) when
        there is no join anywhere.

        Parameters
        ----------
        S : array_like, shape (n_S,), optional
            Where to measure (m), within :attr:`S_range`; default 401 points
            over the sections plus the section positions.

        Returns
        -------
        angle : float
            The largest crease angle (rad), 0.0 when there is none.
        join : int or None
            Its join j (between segment j and j + 1).
        S : float or None
            Where it is (m), one of the positions measured.

        Raises
        ------
        DomainError
            ``S`` is empty, not real and finite, or outside :attr:`S_range`.
        """
        S, ang = self.join_creases(S)
        if ang.size == 0 or not np.any(np.isfinite(ang)):
            return 0.0, None, None
        j, i = np.unravel_index(int(np.nanargmax(ang)), ang.shape)
        return float(ang[j, i]), int(j), float(S[i])

    def _lateral(self, seg, t, S, nt):
        """y and its t-derivatives 0..nt at checked, flat queries: (Q, nt + 1), the numbers of
        ``_local(seg, t, S, nt, 0)[:, :, 0, 0]``. What finding a point at a given y needs; a mode
        that can skip z there overrides it."""
        return self._local(seg, t, S, nt, 0)[:, :, 0, 0]

    def _segment_ends_at(self, S):
        """y (m) at t = 0 and t = 1 of every segment at flat S: (Q, m, 2); NaN where absent.
        Evaluated once per distinct S (a contact search asks for many y at one S)."""
        m = self.n_segments
        Su, back = np.unique(S, return_inverse=True)
        seg = np.repeat(np.arange(m), 2 * Su.size)
        t = np.tile(np.repeat([0.0, 1.0], Su.size), m)
        y = self._lateral(seg, t, np.tile(Su, 2 * m), 0)[:, 0]
        return np.moveaxis(y.reshape(m, 2, Su.size), -1, 0)[back.ravel()]

    def segment_boundaries(self, S):
        """Lateral position y of every segment boundary curve at S (the segment ends).

        Parameters
        ----------
        S : float or array_like
            Track positions (m), within :attr:`S_range`.

        Returns
        -------
        ndarray, shape (..., n_segments + 1)
            y (m) at t = 0 of each segment and t = 1 of the last (of the
            previous segment where a segment is absent); NaN where neither
            side of a boundary is present. ``...`` is the shape of S.

        Raises
        ------
        DomainError
            An S that is not a real number, not finite or outside :attr:`S_range`.
        """
        S = real(S, "S", error=DomainError, allow_nan=True, allow_inf=True)     # _check_S says where S may lie
        ends = self._segment_ends_at(self._check_S(S.ravel()))          # (Q, m, 2)
        b = np.concatenate([ends[:, :, 0], ends[:, -1:, 1]], axis=1)
        b[:, 1:-1] = np.where(np.isnan(b[:, 1:-1]), ends[:, :-1, 1], b[:, 1:-1])
        return b.reshape(S.shape + (self.n_segments + 1,))

    # ----------------------------------------------------- locate, height
    def _locate(self, S, y):
        """Segment and t at flat (S, y): among the segments whose boundary curves enclose y, the
        one whose surface is highest there (the upper envelope where material overlaps), t found
        by Newton's method on y(t, S) = y (exact in one step for a y-linear t).

        The general default; a mode that finds (seg, t) more directly overrides it (module
        docstring, "What a mode supplies")."""
        q, seg, t, Sq, _ = self._candidates(S, y)
        best_seg = np.full(S.size, -1)
        best_t = np.full(S.size, np.nan)
        if q.size:
            # z decides only among several candidates of one query: evaluate it there alone
            z = np.zeros(q.size)
            multi = np.bincount(q, minlength=S.size)[q] > 1
            if np.any(multi):
                z[multi] = self._local(seg[multi], t[multi], Sq[multi], 0, 0)[:, 0, 0, 1]
            last = _highest(q, z)
            best_seg[q[last]], best_t[q[last]] = seg[last], t[last]
        return best_seg, best_t

    def _candidates(self, S, y, nd=None):
        """The candidate (query, segment) pairs of :meth:`_locate` and their t, solved; with ``nd``
        also the local jet D (orders nd in S, max(nd, 1) or nd in t) at each.

        Newton's steps evaluate y alone (:meth:`_lateral`), but the first one, when ``nd`` is
        given, evaluates the whole jet: for a y-linear t the first step is exact, and that jet is
        the answer (the same numbers as a jet evaluated afterwards at the same t).

        Returns
        -------
        q, seg, t, Sq : ndarray, shape (K,)
            Query index, segment, t and S of each candidate, by query.
        D : ndarray, shape (K, ..., 2) or None
            The jet at the candidates (None without ``nd``).
        """
        ends = self._segment_ends_at(S)                       # (Q, m, 2)
        lo, hi = np.minimum(ends[..., 0], ends[..., 1]), np.maximum(ends[..., 0], ends[..., 1])
        q, seg = np.nonzero((y[:, None] >= lo) & (y[:, None] <= hi))   # candidate pairs, by query
        y0, y1 = ends[q, seg, 0], ends[q, seg, 1]
        t = np.clip(np.where(y1 != y0, (y[q] - y0) / np.where(y1 != y0, y1 - y0, 1.0), 0.0), 0.0, 1.0)
        Sq, yq = S[q], y[q]
        D = None
        for k in range(50):
            if k == 0 and nd is not None:
                D = self._local(seg, t, Sq, max(nd, 1), nd)
                Y = D[:, :2, 0, 0]
            else:
                Y = self._lateral(seg, t, Sq, 1)
            r = Y[:, 0] - yq
            if np.all(np.abs(r) <= 1e-15):
                break
            t = np.clip(t - r / Y[:, 1], 0.0, 1.0)
            D = None
        if nd is not None and D is None:
            D = self._local(seg, t, Sq, nd, nd)
        return q, seg, t, Sq, D

    def locate(self, S, y, *, missing="raise"):
        """Segment and t of the surface point at lateral position y (track frame).

        Parameters
        ----------
        S, y : array_like
            Track position and lateral coordinate (m), broadcast together.
        missing : {"raise", "nan"}
            Where no segment covers y at S: raise :class:`DomainError`, or
            return segment −1 and t NaN.

        Returns
        -------
        segment : ndarray of int, shape (...)
        t : ndarray, shape (...)
        """
        choice(missing, "missing", ("raise", "nan"), error=DomainError)
        shape, S, y = self._broadcast_Sy(S, y)
        seg, t = self._locate(S, y)
        bad = seg < 0
        if missing == "raise" and np.any(bad):
            i = int(np.argmax(bad))
            raise DomainError(self._uncovered(S[i], y[i]), S=float(S[i]),
                              fix="query within the rail's lateral extent at that S (segment_boundaries), "
                                  "or pass missing='nan'")
        return seg.reshape(shape), t.reshape(shape)

    def _uncovered(self, S, y):
        b = self.segment_boundaries(S)
        if np.all(np.isnan(b)):
            return (f"y = {y:.6g} m is beyond the surface at S = {S:.6g} m: no part of the surface covers it "
                    "there, none is present")
        return (f"y = {y:.6g} m is beyond the surface at S = {S:.6g} m, which spans y = "
                f"{np.nanmin(b):.6g} .. {np.nanmax(b):.6g} m: no part of the surface covers it there")

    def height(self, S, y, *, gradient=False):
        """Height z of the running surface at lateral position y, track frame (m), and its gradient.

        Finds the segment (part) and t with y(t, S) = y (:meth:`locate`) and
        returns z(t, S): the material that is there, the highest where two
        segments overlap in y (parts mode: the top of the section, where an
        undercut or overhanging face meets the vertical line more than once),
        NaN where there is none — beyond the rail, or
        where a segment is absent (before the blade's toe). The gradient of
        z(S, y) follows from the local derivatives at that point:

            ∂z/∂y = z_t / y_t,     ∂z/∂S = z_S − (∂z/∂y)·y_S.

        Parameters
        ----------
        S, y : array_like
            Broadcast together (m).
        gradient : bool
            Also return ∂z/∂S and ∂z/∂y (what a contact search needs).

        Returns
        -------
        z : ndarray, shape (...)
            Broadcast shape of S and y; NaN where no part covers y.
        dz_dS, dz_dy : ndarray, shape (...)
            With ``gradient=True``: the slopes along and across the track
            (dimensionless); NaN where z is.
        """
        shape, Sf, yf = self._broadcast_Sy(S, y)
        z, z_S, z_y = self._height(Sf, yf, gradient)
        if gradient:
            return z.reshape(shape), z_S.reshape(shape), z_y.reshape(shape)
        return z.reshape(shape)

    def _height(self, S, y, gradient):
        """(z, ∂z/∂S, ∂z/∂y) at flat, checked (S, y); the slopes only with ``gradient``.

        The general default (the jet at the point :meth:`_locate` finds); a mode that solves for
        the height more directly overrides it (module docstring, "What a mode supplies").
        """
        nd = 1 if gradient else 0
        q, _, _, _, D = self._candidates(S, y, nd)
        ok = np.zeros(S.size, dtype=bool)
        if not q.size:
            return geo.height_from_jet(ok, np.zeros((0, nd + 1, nd + 1, 2)), gradient)
        last = _highest(q, D[:, 0, 0, 1])
        ok[q[last]] = True
        return geo.height_from_jet(ok, D[last], gradient)

    # ------------------------------------------------------------- grids
    def grid(self, n_t=21, n_S=201, S=None, segments=None):
        """Evaluate points and normals on a grid, for plotting and export.

        The track frame is evaluated once per S and shared by all t.

        Parameters
        ----------
        n_t : int
            Points per segment across the rail (t = 0 .. 1).
        n_S : int
            Points along the rail over :attr:`S_range` (ignored when S is given).
        S : array_like, shape (n_S,), optional
            Explicit track positions (m).
        segments : sequence of int, optional
            Which segments (default all).

        Returns
        -------
        SurfaceGrid
        """
        m = self.n_segments
        segs = np.arange(m) if segments is None else np.atleast_1d(whole_numbers(
            segments, "segments", lo=0, hi=m - 1, error=DomainError, fix=f"choose segments among 0 .. {m - 1}"))
        n_t = count(n_t, "n_t", minimum=2, error=DomainError, why="a grid needs both ends of each segment")
        if S is None:
            S = np.linspace(*self.S_range, count(n_S, "n_S", minimum=2, error=DomainError,
                                                 why="a grid needs at least two positions along the rail"))
        else:
            S = self._S_samples(S)
        t = np.linspace(0.0, 1.0, n_t)
        self._prepare(segs[:, None, None], t[None, None, :], S[None, :, None])
        R, A, omega = self._track(self._check_S(S), 1)
        iS = np.broadcast_to(np.arange(S.size)[None, :, None], (segs.size, S.size, t.size)).ravel()
        seg = np.broadcast_to(segs[:, None, None], (segs.size, S.size, t.size)).ravel()
        tt = np.broadcast_to(t[None, None, :], (segs.size, S.size, t.size)).ravel()
        track = ([R[0][iS], R[1][iS]], A[iS], [omega[0][iS]])
        g = self._global(seg, tt, self._check_S(S)[iS], 1, track=track)
        shape = (segs.size, S.size, t.size)
        return SurfaceGrid(t=t, S=S, points=g["r"].reshape(shape + (3,)),
                           normals=self._unit_normal(seg, g["r_t"], g["r_S"]).reshape(shape + (3,)),
                           local=g["D"][:, 0, 0].reshape(shape + (2,)))


def _highest(q, z):
    """Index of each query's highest candidate (the later one on a tie), by query: sort by
    (query, z) and keep each query's last."""
    order = np.lexsort((z, q))
    return order[np.r_[q[order][1:] != q[order][:-1], True]]


def check_surface(surface, name="surface", *, error=SurfaceError):
    """``surface`` if it is a running surface of either mode, else an error naming the argument.

    The one place outside a mode's own code that tells a running surface
    from anything else; callers never ask which mode it is.

    Parameters
    ----------
    surface : object
        The argument.
    name : str
        Its name, for the message.
    error : type
        The :class:`~switchsurf.errors.SwitchSurfError` subclass to raise.

    Returns
    -------
    RunningSurface
        ``surface``.

    Raises
    ------
    SwitchSurfError
        (``error``) when ``surface`` is not a :class:`RunningSurface`.
    """
    if not isinstance(surface, RunningSurface):
        raise error(f"{name} must be a running surface, got {type(surface).__name__}",
                    fix="build one with ss.SwitchSurface(...) or ss.PartsSurface(...)")
    return surface
