"""The switch surface: skinning of profile sections along a track curve (thesis ch. 3).

Inside segment j of every section, a parameter t ∈ [0, 1] picks the same
relative place (thesis §3.3):

    y_k(t) = (1 − t)·y_start,k + t·y_end,k,        z_k(t) = z_k(y_k(t)),

and for fixed t a longitudinal spline in S through (S_k, y_k(t)) and
(S_k, z_k(t)) gives the local point p(t, S) = (y, z) at any S. The global
point is r(t, S) = R(S) + A(S)·[0, y, z]ᵀ, with

    r_t = A·[0, y_t, z_t],
    r_S = R′ + A′·[0, y, z] + A·[0, y_S, z_S],

and the unit normal ±(r_S × r_t)/|r_S × r_t|, oriented away from the rail
material (upwards in the track frame on the running surface). The segment
surfaces share their boundary curves (t = 1 of segment j is t = 0 of j + 1
on every section), so the complete surface (thesis §3.4, Fig. 17) is
continuous; its tangent plane may kink across a join, which
:meth:`SwitchSurface.join_creases` measures.

Beyond the thesis
-----------------
- ``parameterisation="arc-length"`` places t by arc length along each
  section's segment instead of linearly in y.
- ``ends="sweep"`` continues the surface beyond the first and last section
  as the swept end profile (see :class:`SwitchSurface`, Notes), C¹ in S at the
  junction; ``ends="error"`` refuses S outside the sections.
- Principal curvatures and directions, and the height z(S, y) at a lateral
  position, for contact search.

Evaluation is exact and vectorised (:mod:`switchsurf._evaluate`);
:meth:`SwitchSurface.literal_point` is the slow literal reading of §3.3 kept
as the reference the fast path is tested against.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import _evaluate as ev
from .errors import DomainError, SegmentationError, SurfaceError
from . import _geometry as geo
from ._face import SurfaceFace
from .segments import ROMAN, check_segment_counts
from .splines import MIN_NODES, check_kind, is_linear, make_spline

__all__ = ["SwitchSurface", "SurfaceGrid", "SEGMENT_NAMES", "segment_name"]

SEGMENT_NAMES = ROMAN

#: Slack (m) when a query S is compared with the first and last section, so
#: that S computed by floating-point arithmetic at an end is accepted.
S_SLACK = 1e-9


def segment_name(j):
    """Roman numeral of segment ``j`` (0 -> "I"), as the thesis labels them."""
    return SEGMENT_NAMES[j] if 0 <= j < len(SEGMENT_NAMES) else str(j + 1)


@dataclass(frozen=True)
class SurfaceGrid:
    """Surface sampled on a (segment, S, t) grid.

    Attributes
    ----------
    t : ndarray, shape (n_t,)
        Segment parameter values.
    S : ndarray, shape (n_S,)
        Track positions (m).
    points : ndarray, shape (m, n_S, n_t, 3)
        Global points (m) of each segment.
    normals : ndarray, shape (m, n_S, n_t, 3)
        Unit normals, away from the material.
    local : ndarray, shape (m, n_S, n_t, 2)
        (y, z) in the track frame (m).
    """

    t: np.ndarray
    S: np.ndarray
    points: np.ndarray
    normals: np.ndarray
    local: np.ndarray

    @property
    def n_segments(self):
        return self.points.shape[0]


def _blend(s, side, ell):
    """The end blend g(s) = s·(1 − side·s/ℓ)² on |s| ≤ ℓ, zero beyond, and g′, g″."""
    w = side * s / ell
    inside = w <= 1.0
    g = np.where(inside, s * (1.0 - w) ** 2, 0.0)
    g1 = np.where(inside, (1.0 - w) * (1.0 - 3.0 * w), 0.0)
    g2 = np.where(inside, (-4.0 * side + 6.0 * s / ell) / ell, 0.0)
    return g, g1, g2


class SwitchSurface(SurfaceFace):
    """Running surface of a switch skinned from profile sections (thesis ch. 3).

    Parameters
    ----------
    curve : TrackCurve
        The track curve the sections are placed on (usually ``track.right``
        or ``track.left``); R(S) and A(S) come from it.
    sections : sequence of ProfileSection
        At least as many as the longitudinal spline needs
        (:data:`switchsurf.splines.MIN_NODES`), all with the same number of
        segments, at distinct S inside the curve. They are used in order of
        S. A section whose ``curve`` names a different curve than
        ``curve.name`` is refused.
    longitudinal : str
        Spline kind in S through the section nodes (any name of
        :data:`switchsurf.splines.SPLINE_KINDS`). ``"cubic"`` (not-a-knot,
        default) is C² but may overshoot between unevenly varying sections;
        ``"pchip"`` never overshoots but is only C¹ and not linear in the
        data; ``"cubic-clamped"`` has dp/dS = 0 at the first and last
        section, so it meets the swept ends without a blend; ``"smoothing"``
        needs a fixed ``lam`` and does not pass through the sections.
    parameterisation : {"y-linear", "arc-length"}
        How t places the section nodes: linearly in y (thesis §3.3), or by
        arc length along the section's segment.
    ends : {"sweep", "error"}
        What the surface is beyond the first and last section.
    lam : float, optional
        Smoothing parameter of ``longitudinal="smoothing"`` (required there).
    blend_length : float or (float, float), optional
        Length (m) of the blend zones of ``ends="sweep"``, before the first and
        after the last section; default the first and last section spacing.

    Notes
    -----
    **Evaluators.** For a longitudinal scheme linear in its data the local
    point is Σ_k L_k(S)·C_k(t) with cardinal functions L_k (the spline of
    the k-th unit vector); with the y-linear parameterisation this is
    re-expressed once as an exact tensor-product piecewise polynomial on the
    union of all sections' profile knots (:class:`~switchsurf._evaluate.TensorPatch`),
    evaluated in O(1) per query. PCHIP, Akima and makima are not linear in
    the data; their node slopes are evaluated per query by scipy's own
    formulas with t-derivatives carried through them
    (:func:`~switchsurf._evaluate.hermite_local`). Both are exact (agree with
    :meth:`literal_point` to rounding).

    **Swept ends** (``ends="sweep"``). Let S_e be the first (or last) section
    position, p_e(t) = p(t, S_e) the surface's end profile and
    d_e(t) = ∂p/∂S(t, S_e) its slope there (one-sided, from the
    longitudinal spline). Beyond S_e, at distance s = S − S_e (negative
    before the first section, positive after the last),

        p(t, S) = p_e(t) + d_e(t)·g(s),   g(s) = s·(1 − |s|/ℓ)²  for |s| ≤ ℓ,
        p(t, S) = p_e(t)                                    for |s| > ℓ,

    placed on the track frame at S. g(0) = 0, g′(0) = 1 and g(±ℓ) = g′(±ℓ) = 0,
    so p and ∂p/∂S are continuous at S_e and at S_e ± ℓ: the surface is C¹
    in S at both junctions (not C²: g″ jumps), and beyond the blend zone it is
    exactly the end profile swept along the track curve. Inside the zone the
    profile departs from p_e by at most 4ℓ/27·|d_e|. For interpolating
    schemes p_e is the end section itself.
    """

    def __init__(self, curve, sections, longitudinal="cubic", parameterisation="y-linear",
                 ends="sweep", *, lam=None, blend_length=None):
        check_kind(longitudinal, error=SurfaceError, what="longitudinal spline")
        if parameterisation not in ("y-linear", "arc-length"):
            raise SurfaceError(f"unknown parameterisation {parameterisation!r}",
                               fix="use 'y-linear' (thesis) or 'arc-length'")
        if ends not in ("sweep", "error"):
            raise SurfaceError(f"unknown ends {ends!r}", fix="use 'sweep' or 'error'")
        if longitudinal == "smoothing" and lam is None:
            raise SurfaceError("longitudinal 'smoothing' needs a fixed smoothing parameter lam",
                               fix="give lam=... (>= 0); choosing lam per t by cross-validation "
                                   "would make the surface depend non-linearly on the sections")
        sections = list(sections)
        self._check_curve(curve, sections)
        order = np.argsort([float(s.S) for s in sections], kind="stable")
        sections = [sections[i] for i in order]
        S_k = np.array([float(s.S) for s in sections])
        self._check_positions(curve, S_k, longitudinal)
        ends_arr = self._check_segments(sections)
        self.curve = curve
        self.sections = tuple(sections)
        self.longitudinal = longitudinal
        self.parameterisation = parameterisation
        self.ends = ends
        self.lam = lam
        self.S_sections = S_k
        self.S_sections.setflags(write=False)
        self.segment_ends = ends_arr          # (n, m, 2)
        self.segment_ends.setflags(write=False)
        # orientation: y_end > y_start makes r_S × r_t point up (see normal)
        self._orient = np.where(np.median(ends_arr[:, :, 1] - ends_arr[:, :, 0], axis=0) > 0, 1.0, -1.0)
        if blend_length is None:
            blend_length = (S_k[1] - S_k[0], S_k[-1] - S_k[-2])
        ell = np.broadcast_to(np.asarray(blend_length, dtype=float), (2,))
        if not np.all(np.isfinite(ell) & (ell > 0)):
            raise SurfaceError(f"blend_length {blend_length!r} must be positive and finite",
                               fix="give a length in metres, e.g. the section spacing")
        self.blend_length = (float(ell[0]), float(ell[1]))
        self._stack = ev.SectionStack([s.pp for s in sections], ends_arr, parameterisation)
        self._linear = is_linear(longitudinal, lam)
        self._patch = None
        if self._linear:
            self._cardinal = make_spline(S_k, np.eye(S_k.size), longitudinal, lam=lam, error=SurfaceError)
            if parameterisation == "y-linear":
                self._patch = ev.TensorPatch(self._stack, self._cardinal)

    # ------------------------------------------------------------ validation
    @staticmethod
    def _check_curve(curve, sections):
        if not sections:
            raise SurfaceError("no profile sections given", fix="pass the sections read from a profile file")
        name = getattr(curve, "name", None)
        wrong = [(i, s) for i, s in enumerate(sections)
                 if name is not None and getattr(s, "curve", None) is not None and s.curve != name]
        if wrong:
            if len(wrong) == len(sections) and len({s.curve for _, s in wrong}) == 1:
                listing = f"all {len(sections)} sections belong to the {wrong[0][1].curve} curve"
            else:
                listing = "; ".join(f"section {i} at S = {float(s.S):.6g} m belongs to the {s.curve} curve"
                                    for i, s in wrong)
            raise SurfaceError(f"sections of a different track curve than the {name} curve: {listing}",
                               section=wrong[0][0], S=float(wrong[0][1].S),
                               fix=f"use the track's {wrong[0][1].curve} curve for these sections, "
                                   "or the sections measured on this curve")

    @staticmethod
    def _check_positions(curve, S_k, longitudinal):
        need = MIN_NODES[longitudinal]
        if S_k.size < need:
            raise SurfaceError(f"longitudinal {longitudinal!r} spline needs at least {need} sections, "
                               f"got {S_k.size}",
                               fix="add sections or choose a scheme that needs fewer, such as 'linear'")
        if not np.all(np.isfinite(S_k)):
            raise SurfaceError("a section position S is NaN or infinite", fix="repair the section positions")
        dup = np.flatnonzero(np.diff(S_k) == 0)
        if dup.size:
            raise SurfaceError(f"two sections at the same position S = {S_k[dup[0]]:.6g} m",
                               S=float(S_k[dup[0]]), fix="remove the duplicate or correct its S")
        lo, hi = curve.S_range
        out = (S_k < lo - S_SLACK) | (S_k > hi + S_SLACK)
        if np.any(out):
            i = int(np.argmax(out))
            raise SurfaceError(f"section at S = {S_k[i]:.6g} m lies outside the track curve "
                               f"[{lo:.6g}, {hi:.6g}] m", section=i, S=float(S_k[i]),
                               fix="check the section positions and the track curve")

    @staticmethod
    def _check_segments(sections):
        # every section splits into the same number of segments (thesis ch. 2.5)
        m = int(check_segment_counts(sections))
        ends = np.array([[s.segment_ends(j) for j in range(m)] for s in sections], dtype=float)
        if m > 1:
            gap = np.abs(ends[:, 1:, 0] - ends[:, :-1, 1])
            if np.any(gap > 0):
                i, j = np.unravel_index(int(np.argmax(gap)), gap.shape)
                raise SegmentationError(
                    f"segment {segment_name(j)} ends at y = {ends[i, j, 1]:.9g} m but segment "
                    f"{segment_name(j + 1)} starts at y = {ends[i, j + 1, 0]:.9g} m",
                    section=int(i), S=float(sections[i].S),
                    fix="segments must share their breakpoints")
        width = ends[:, :, 1] - ends[:, :, 0]
        sign = np.sign(width)
        flip = (sign != sign[:1]) | (width == 0)
        if np.any(flip):
            i, j = np.argwhere(flip)[0]
            raise SegmentationError(
                f"segment {segment_name(j)} of section {i} runs the other way or has zero width "
                f"(y from {ends[i, j, 0]:.9g} to {ends[i, j, 1]:.9g} m) compared with section 0",
                section=int(i), S=float(sections[i].S),
                fix="number the segments of every section from the same side")
        return ends

    # --------------------------------------------------------------- domain
    @property
    def n_sections(self):
        """Number of profile sections."""
        return self.S_sections.size

    @property
    def n_segments(self):
        """Number of segments of every section (3 in the thesis)."""
        return self.segment_ends.shape[1]

    @property
    def S_range(self):
        """(S_min, S_max) where the surface may be evaluated (m).

        The whole track curve for ``ends="sweep"``, the first to the last
        section for ``ends="error"``.
        """
        if self.ends == "sweep":
            return self.curve.S_range
        return float(self.S_sections[0]), float(self.S_sections[-1])

    def _prepare(self, segment, t, S):
        """Broadcast and check a query; return flat (seg, t, S) and the shape."""
        try:
            seg, t, S = np.broadcast_arrays(np.asarray(segment), np.asarray(t, dtype=float),
                                            np.asarray(S, dtype=float))
        except ValueError:
            raise DomainError(f"segment, t and S do not broadcast together: shapes "
                              f"{np.shape(segment)}, {np.shape(t)}, {np.shape(S)}",
                              fix="give arrays of one shape, or shapes numpy can broadcast") from None
        shape = seg.shape
        seg = seg.ravel()
        if seg.dtype.kind not in "iu":
            if seg.dtype.kind == "b" or not np.all(np.isfinite(seg.astype(float))) \
                    or not np.all(seg.astype(float) == np.round(seg.astype(float))):
                raise DomainError(f"segment numbers must be integers, got {seg[:3]!r}",
                                  fix=f"use 0 .. {self.n_segments - 1} (segment I is 0)")
        seg = seg.astype(np.intp)
        bad = (seg < 0) | (seg >= self.n_segments)
        if np.any(bad):
            raise DomainError(f"segment {int(seg[bad][0])} is out of range: this surface has "
                              f"{self.n_segments} segments, numbered 0 .. {self.n_segments - 1} "
                              f"(I .. {segment_name(self.n_segments - 1)})",
                              fix="choose a segment number in that range")
        t = t.ravel()
        bad = ~((t >= 0.0) & (t <= 1.0))
        if np.any(bad):
            raise DomainError(f"t = {t[bad][0]!r} is outside [0, 1]; t is the relative place "
                              "within a segment", fix="use 0 <= t <= 1, and the next segment beyond")
        S = self._check_S(S.ravel())
        return seg, t, S, shape

    def _check_S(self, S):
        lo, hi = self.S_range
        bad = ~((S >= lo - S_SLACK) & (S <= hi + S_SLACK))
        if np.any(bad):
            s = float(S[bad][0])
            if self.ends == "error" and np.isfinite(s) and self.curve.S_range[0] <= s <= self.curve.S_range[1]:
                raise DomainError(f"S is outside the sections, which cover [{lo:.6g}, {hi:.6g}] m, "
                                  "and this surface was built with ends='error'", S=s,
                                  fix="query between the first and last section, or build with ends='sweep'")
            raise DomainError(f"S is outside the track curve, which covers [{lo:.6g}, {hi:.6g}] m",
                              S=s, fix="query within the surface's S_range, or extend the track data")
        return np.clip(S, lo, hi)

    # ------------------------------------------------------------- kernels
    def _kernel(self, seg, t, S, nt, nS):
        """Local derivatives between the sections, shape (Q, nt + 1, nS + 1, 2)."""
        if self._patch is not None:
            return self._patch.evaluate(seg, t, S, nt, nS)
        if self._linear:
            return ev.cardinal_local(self._stack, self._cardinal, seg, t, S, nt, nS)
        return ev.hermite_local(self.longitudinal, self._stack, self.S_sections, seg, t, S, nt, nS)

    def _local(self, seg, t, S, nt, nS):
        """Local derivatives D[q, a, b, c] = ∂^(a+b) p_c/∂t^a ∂S^b, blends included."""
        lo, hi = float(self.S_sections[0]), float(self.S_sections[-1])
        S_in = np.clip(S, lo, hi)
        if self.ends == "error" or (S.size and S.min() >= lo and S.max() <= hi):
            return self._kernel(seg, t, S_in, nt, nS)
        full = self._kernel(seg, t, S_in, nt, max(nS, 1))
        out = full[:, :, : nS + 1].copy()
        for side, ell, mask in ((-1.0, self.blend_length[0], S < lo), (1.0, self.blend_length[1], S > hi)):
            if not np.any(mask):
                continue
            E = full[mask]
            d = E[:, :, 1]                             # ∂p/∂S at the end section, per t-order
            g, g1, g2 = _blend(S[mask] - (lo if side < 0 else hi), side, ell)
            o = np.zeros(E.shape[:2] + (nS + 1, 2))
            o[:, :, 0] = E[:, :, 0] + d * g[:, None, None]
            if nS >= 1:
                o[:, :, 1] = d * g1[:, None, None]
            if nS >= 2:
                o[:, :, 2] = d * g2[:, None, None]
            out[mask] = o
        return out

    def _track(self, S, nd):
        """:func:`~switchsurf._geometry.track_jets` of this surface's curve."""
        return geo.track_jets(self.curve, S, nd)

    CHUNK = 8192
    """Queries evaluated per pass: keeps temporaries in cache (speed only)."""

    def _global(self, seg, t, S, nd, track=None):
        """r and its derivatives up to order nd: dict of (Q, 3) arrays, plus local D."""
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
        out = geo.global_derivatives(D, track if track is not None else self._track(S, nd), nd)
        out["D"] = D
        return out

    def _derivatives(self, segment, t, S, nd):
        seg, t, S, shape = self._prepare(segment, t, S)
        return self._global(seg, t, S, nd), seg, shape

    def _unit_normal(self, seg, r_t, r_S):
        n = np.cross(r_S, r_t) * self._orient[seg][:, None]
        return n / np.linalg.norm(n, axis=-1, keepdims=True)

    # -------------------------------------------------------------- public
    def local_point(self, segment, t, S, nu_t=0, nu_S=0):
        """Local point (y, z)(t, S) in the track frame, or a partial derivative.

        Parameters
        ----------
        segment : int or array_like of int
            Segment number, 0 .. n_segments − 1 (0 is the thesis's segment I).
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
            ``...`` the broadcast shape of segment, t and S.
        """
        seg, t, S, shape = self._prepare(segment, t, S)
        if not (0 <= nu_t <= 2 and 0 <= nu_S <= 2):
            raise DomainError(f"derivative orders nu_t = {nu_t}, nu_S = {nu_S} are not available",
                              fix="use orders 0, 1 or 2")
        D = self._local(seg, t, S, nu_t, nu_S)
        return D[:, nu_t, nu_S].reshape(shape + (2,))

    # ----------------------------------------------------- joins and height
    def segment_boundaries(self, S):
        """Lateral position y of every breakpoint curve at S (the segment ends).

        Returns
        -------
        ndarray, shape (..., n_segments + 1)
            y (m) at t = 0 of each segment and t = 1 of the last.
        """
        S = np.asarray(S, dtype=float)
        Sf = self._check_S(S.ravel())
        m = self.n_segments
        seg = np.concatenate([np.repeat(np.arange(m), Sf.size), np.full(Sf.size, m - 1)])
        t = np.concatenate([np.zeros(m * Sf.size), np.ones(Sf.size)])
        y = self._local(seg, t, np.tile(Sf, m + 1), 0, 0)[:, 0, 0, 0]
        return y.reshape(m + 1, Sf.size).T.reshape(S.shape + (m + 1,))

    def locate(self, S, y):
        """Segment and t of the surface point at lateral position y (track frame).

        Parameters
        ----------
        S, y : array_like
            Track position and lateral coordinate (m), broadcast together.

        Returns
        -------
        segment : ndarray of int, shape (...)
        t : ndarray, shape (...)

        Raises
        ------
        DomainError
            When y is outside the surface's lateral extent at S.
        """
        try:
            S, y = np.broadcast_arrays(np.asarray(S, dtype=float), np.asarray(y, dtype=float))
        except ValueError:
            raise DomainError(f"S and y do not broadcast together: shapes {np.shape(S)}, {np.shape(y)}",
                              fix="give arrays of one shape") from None
        shape = S.shape
        Sf, yf = self._check_S(S.ravel()), y.ravel()
        b = self.segment_boundaries(Sf)                          # (Q, m+1)
        lo = np.minimum(b[:, :-1], b[:, 1:])
        hi = np.maximum(b[:, :-1], b[:, 1:])
        inside = (yf[:, None] >= lo) & (yf[:, None] <= hi)
        found = inside.any(axis=1)
        if not np.all(found):
            i = int(np.argmin(found))
            raise DomainError(f"y = {yf[i]:.6g} m is beyond the surface at S = {Sf[i]:.6g} m, which spans "
                              f"y = {b[i].min():.6g} .. {b[i].max():.6g} m", S=float(Sf[i]),
                              fix="query within the rail's lateral extent")
        seg = np.argmax(inside, axis=1)
        q = np.arange(Sf.size)
        y0, y1 = b[q, seg], b[q, seg + 1]
        t = np.clip(np.where(y1 != y0, (yf - y0) / np.where(y1 != y0, y1 - y0, 1.0), 0.0), 0.0, 1.0)
        # Newton on y(t, S) = y; exact in one step for linear schemes with y-linear t
        for _ in range(50):
            D = self._local(seg, t, Sf, 1, 0)
            r = D[:, 0, 0, 0] - yf
            if np.all(np.abs(r) <= 1e-15):
                break
            t = np.clip(t - r / D[:, 1, 0, 0], 0.0, 1.0)
        return seg.reshape(shape), t.reshape(shape)

    def height(self, S, y):
        """Height z of the running surface at lateral position y, track frame (m).

        Finds the segment whose boundary curves enclose y at S and the t with
        y(t, S) = y (:meth:`locate`), and returns z(t, S).

        Parameters
        ----------
        S, y : array_like
            Broadcast together (m).

        Returns
        -------
        ndarray, shape (...)
        """
        seg, t = self.locate(S, y)
        S = np.broadcast_to(np.asarray(S, dtype=float), seg.shape)
        D = self._local(seg.ravel(), t.ravel(), np.clip(S.ravel(), *self.S_range), 0, 0)
        return D[:, 0, 0, 1].reshape(seg.shape)

    # ---------------------------------------------------------------- grids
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
        segs = np.arange(self.n_segments) if segments is None else np.asarray(segments, dtype=np.intp)
        S = np.linspace(*self.S_range, int(n_S)) if S is None else np.asarray(S, dtype=float).ravel()
        t = np.linspace(0.0, 1.0, int(n_t))
        self._prepare(segs[:, None, None], t[None, None, :], S[None, :, None])
        R, A, omega = self._track(self._check_S(S), 1)
        iS = np.broadcast_to(np.arange(S.size)[None, :, None], (segs.size, S.size, t.size)).ravel()
        seg = np.broadcast_to(segs[:, None, None], (segs.size, S.size, t.size)).ravel()
        tt = np.broadcast_to(t[None, None, :], (segs.size, S.size, t.size)).ravel()
        track = ([R[0][iS], R[1][iS]], A[iS], [omega[0][iS]])
        g = self._global(seg, tt, S[iS], 1, track=track)
        shape = (segs.size, S.size, t.size)
        return SurfaceGrid(t=t, S=S, points=g["r"].reshape(shape + (3,)),
                           normals=self._unit_normal(seg, g["r_t"], g["r_S"]).reshape(shape + (3,)),
                           local=g["D"][:, 0, 0].reshape(shape + (2,)))

    # ------------------------------------------------------------ reference
    def literal_point(self, segment, t, S, local=False):
        """The thesis's procedure, literally, per query (slow reference).

        For each query: y_k(t) and z_k(t) on every section; fit the
        longitudinal splines through (S_k, y_k(t)) and (S_k, z_k(t)); evaluate
        them at S; place the result with the track frame (thesis §3.3). Only
        between the first and last section.

        Returns
        -------
        ndarray, shape (..., 3), or (..., 2) with ``local=True``
        """
        from ._literal import literal_local

        seg, t, S, shape = self._prepare(segment, t, S)
        p = literal_local(self, seg, t, S)
        if local:
            return p.reshape(shape + (2,))
        return self.curve.to_global(S, p[:, 0], p[:, 1]).reshape(shape + (3,))

    def __repr__(self):
        return (f"SwitchSurface({self.n_sections} sections, {self.n_segments} segments, "
                f"S = {self.S_sections[0]:.4g}..{self.S_sections[-1]:.4g} m, "
                f"longitudinal={self.longitudinal!r}, parameterisation={self.parameterisation!r}, "
                f"ends={self.ends!r})")

    @classmethod
    def from_slices(cls, path_or_set, curve=None, side="right", longitudinal=None, **options):
        """A parts-mode surface from CONTACT slices (``.slcs`` file or SliceSet).

        Delegates to :func:`switchsurf.parts.from_slices` and returns a
        :class:`switchsurf.parts.PartsSurface`, which has this class's public
        face (``segment`` = part, t ∈ [0, 1] across it). ``longitudinal=None``
        uses CONTACT's published scheme unless the slice spacing is extreme;
        ``"not-a-knot"`` asks for the published scheme exactly.
        """
        from .parts import from_slices

        return from_slices(path_or_set, curve=curve, side=side, longitudinal=longitudinal, **options)
