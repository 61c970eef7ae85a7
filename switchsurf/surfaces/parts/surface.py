"""Parts mode: a running surface from parametric slices split into parts.

This is the scheme the public CONTACT program uses for switches and crossings,
with its defaults, so that results can be compared, and one extension — a
longitudinal scheme that does not overshoot where the slice spacing is
extreme. The scheme step by step is in :mod:`switchsurf.surfaces.parts.build`,
the height's root finder in :mod:`switchsurf.surfaces.parts.roots`; this
module holds the surface class, a thin layer over the immutable
:class:`~switchsurf.surfaces.parts.build.PartsPatch`.

Thesis data in parts mode
-------------------------
:meth:`SliceSet.from_sections` turns thesis-mode profile sections into
slices with features at their z'' breakpoints, so part p is segment p (both
numbered from the track-centre side), and ``PartsSurface(slices, curve)``
builds the parts-mode surface on the same track curve. Both surfaces pass
through the sections; they differ in which points they connect along the
track:

- the thesis mode (``parameterisation="y-linear"``) connects, for fixed t,
  the points at the same *fraction of each segment's y-width*,
  y_k(t) = (1 − t)·y_start,k + t·y_end,k, by a not-a-knot spline in S
  through (S_k, y_k(t)) and (S_k, z_k(t));
- parts mode connects the points at the same *fraction of each part's arc
  length* (the resampled point index v), and interpolates the lateral
  B-spline coefficients of each v column by a not-a-knot spline in S.

Where a feature moves sideways between sections, the two correspondences
differ and so do the surfaces between the sections. On the demo switch
(:func:`switchsurf.course.demo.load`, ``track.right``, defaults of both modes;
``tests/test_modes.py`` measures it):

- at the section nodes the thesis mode reproduces the data to rounding and
  parts mode to ≤ 4.1 µm (resampling at 0.5 mm and respline in v, largest
  next to a breakpoint); between the nodes of a section the two splines of
  the same nodes — z(y) and (y(s), z(s)) — differ by up to 28 µm, within
  0.1 mm of the gauge-face end, where the profile is nearly vertical;
- between the sections the heights differ by up to 0.16 mm (rms 14 µm on a
  0.25 m × 0.25 mm grid of (S, y)), largest at S ≈ 24.7 m, y ≈ −24.5 mm,
  in the last, 4.5 m long interval where the blade/stock-rail valley moves
  20 mm sideways;
- with the thesis mode's ``parameterisation="arc-length"`` — the same
  correspondence as parts mode — the heights agree to 2.5 µm on a
  1 m × 1 mm grid (16 µm on a 0.1 m × 0.05 mm grid, again next to the
  gauge-face end): the correspondence, not the spline machinery, is the
  difference.

The segment parameter t means a different place in the two modes (a
fraction of y-width or of arc length), so points at equal (segment, t, S)
lie up to 6 mm apart even where the heights agree; compare heights at
(S, y), not points at (segment, t).

Frames and ends
---------------
Local coordinates (y, z) are in the track frame (m); ``point`` maps them with
the track curve, ``R(S) + A(S)·[0, y, z]``. Without a curve the reference
line is straight (:meth:`TrackCurve.straight`: S = X, frame = identity) and
reaches 1 m beyond each blend zone. ``ends`` means what it means for every
running surface (:mod:`switchsurf.surfaces.base`): with ``"sweep"`` the
surface blends C¹ into the end slices and continues as their sweep over the
whole curve (CONTACT extrapolates constantly; the two agree beyond the blend
zones), with ``"error"`` it refuses S outside the slices. Where a part is
absent, points, tangents and normals are NaN, and ``height`` is NaN where no
present part covers y.

Height
------
``height(S, y)`` is the top of the material at (S, y), what a wheel lowered
from above meets: where a vertical line meets the section more than once —
an undercut gauge face of a worn rail, an overhang, a small loop the section
spline makes at a sharp corner — the crossing of greatest z, and the
gradient is that branch's (:mod:`~switchsurf.surfaces.parts.roots`).
"""

from __future__ import annotations

import functools
import math

import numpy as np

from ...errors import DomainError, SurfaceError
from ...track import TrackCurve
from ..base import RunningSurface
from ..geometry import height_from_jet
from . import build, roots
from .build import LONGITUDINAL_KINDS
from .slices import SliceSet

__all__ = ["PartsSurface", "SliceSection", "LONGITUDINAL_KINDS", "STRAIGHT_MARGIN"]

#: How far (m) the straight reference line of a surface without a curve
#: reaches beyond each blend zone.
STRAIGHT_MARGIN = 1.0


class PartsSurface(RunningSurface):
    """A switch-and-crossing running surface in parts mode (see the module docstring).

    The public face of every running surface (:class:`~switchsurf.surfaces.base.RunningSurface`):
    ``segment`` is the part index (0 on the track-centre side), ``t`` in [0, 1]
    maps to the part's lateral parameter ``v = v_start[p] + t·nseg_p``.

    Parameters
    ----------
    slices : SliceSet
        The slices, in the track frame (m).
    curve : TrackCurve, optional
        The rail's track curve; default a straight reference line
        (:meth:`TrackCurve.straight`, S = X) reaching :data:`STRAIGHT_MARGIN`
        beyond each blend zone.
    ds : float
        Target resampling step (m), default 0.5 mm.
    longitudinal : {None, "not-a-knot", "adaptive", "pchip"}
        Longitudinal scheme (:mod:`~switchsurf.surfaces.parts.build`); None chooses.
    approximate : bool, optional
        Use per-slice coefficients as control points in S; default from the
        slices file (``U_INTPOL = 2``).
    ends : {"sweep", "error"}
        Beyond the first and last slice: the C¹ blend and the sweep, or refuse.
    blend_length : float or (float, float), optional
        Length (m) of the blend zones; default the first and last slice spacing.
    ratio_limit : float
        Spacing ratio above which an interval counts as sparse.
    side : {"right", "left"}, optional
        Overrides ``slices.side`` for the orientation of the normal.

    Attributes
    ----------
    slices : SliceSet
    patch : PartsPatch
        The immutable piecewise polynomial the surface evaluates.
    n_segments : int
        Number of parts.
    nseg : ndarray of int, shape (n_parts,)
        Segments per part; ``v_start`` (n_parts + 1,) the first v of each part.
    resampled : ndarray, shape (n_slices, N, 2)
        The resampled slice points (y, z) (m), NaN where inactive.
    longitudinal : str
        The scheme in use.
    """

    _section_noun = "slices"

    def __init__(self, slices, curve=None, *, ds=0.5e-3, longitudinal=None, approximate=None,
                 ends="sweep", blend_length=None, ratio_limit=10.0, side=None):
        if not isinstance(slices, SliceSet):
            raise SurfaceError(f"expected a SliceSet, got {type(slices).__name__}",
                               fix="use switchsurf.read_slices(path) or SliceSet.from_arrays(...)")
        if longitudinal not in (None,) + LONGITUDINAL_KINDS:
            raise SurfaceError(f"unknown longitudinal scheme {longitudinal!r}",
                               fix="use None, " + ", ".join(repr(k) for k in LONGITUDINAL_KINDS))
        if not (ds > 0 and math.isfinite(ds)):
            raise SurfaceError(f"ds = {ds!r} must be a positive length (m)")
        if slices.n_slices < 2:
            raise SurfaceError(f"{slices.n_slices} slice(s); a surface needs at least two", file=slices.path)
        self.slices = slices
        self.side = side or slices.side
        S = slices.S
        if curve is None:
            ell = np.broadcast_to(np.asarray((S[1] - S[0], S[-1] - S[-2]) if blend_length is None
                                             else blend_length, dtype=float), (2,))
            reach = np.abs(ell) + STRAIGHT_MARGIN
            curve = TrackCurve.straight((S[0] - reach[0], S[-1] + reach[1]))
        else:
            lo, hi = curve.S_range
            if S[0] < lo - 1e-9 or S[-1] > hi + 1e-9:
                k = 0 if S[0] < lo - 1e-9 else slices.n_slices - 1
                raise SurfaceError(f"slice at S = {S[k]:.6g} m lies outside the "
                                   f"{curve.label} [{lo:.6g}, {hi:.6g}] m", file=slices.path, section=k, S=float(S[k]),
                                   fix="check the slice positions and the track curve")
        # the normal r_S × r_t points up for a left rail, r_t × r_S for a right one
        orient = np.full(slices.n_parts, -1.0 if self.side == "right" else 1.0)
        # a plain-rail end slice is the profile the splines between the other slices blend into
        plain = slices.plain_ends
        super().__init__(curve, S, ends, blend_length, orient,
                         targets=(S[0] if plain[0] else None, S[-1] if plain[1] else None))
        self.ds = float(ds)
        self.ratio_limit = float(ratio_limit)
        self.approximate = (slices.u_intpol == 2) if approximate is None else bool(approximate)
        self.patch = build.build_patch(slices, ds=self.ds, longitudinal=longitudinal, approximate=self.approximate,
                                       ratio_limit=self.ratio_limit, ends=ends, S_range=self.S_range,
                                       blend_length=self.blend_length)

    # --------------------------------------------------------- the patch
    @property
    def n_segments(self):
        """Number of parts."""
        return self.slices.n_parts

    @property
    def data_sections(self):
        """The slices the surface was built from, each seen as a profile section (:class:`SliceSection`).

        Returns
        -------
        tuple of SliceSection, length ``slices.n_slices``
        """
        return tuple(SliceSection(self, k) for k in range(self.slices.n_slices))

    @property
    def presence_changes(self):
        """Track positions (m) of the slices whose set of present parts differs from the slice
        before's (:attr:`SliceSet.present <switchsurf.surfaces.parts.SliceSet.present>`), increasing.

        Returns
        -------
        ndarray, shape (k,)
        """
        present = self.slices.present
        k = np.flatnonzero(np.any(present[1:] != present[:-1], axis=1)) + 1
        return np.asarray(self.slices.S, dtype=float)[k]

    @property
    def longitudinal(self):
        """The longitudinal scheme in use."""
        return self.patch.longitudinal

    @property
    def sparse(self):
        """Intervals of the slices found sparse (indices)."""
        return self.patch.sparse

    @property
    def nseg(self):
        """Segments per part, shape (n_parts,)."""
        return self.patch.resampling.nseg

    @property
    def v_start(self):
        """First v of each part, shape (n_parts + 1,)."""
        return self.patch.resampling.v_start

    @property
    def n_points(self):
        """N, the resampled points across all parts."""
        return self.patch.n_points

    @property
    def resampled(self):
        """Resampled slice points (y, z) (m), shape (n_slices, N, 2); NaN where inactive."""
        return self.patch.resampling.points

    def local_point_v(self, v, S, nu_v=0, nu_S=0):
        """Local (y, z) at lateral parameter v and position S, or a derivative.

        Parameters
        ----------
        v : array_like, shape (...)
            Resampled-point index, 0 … N−1 (real).
        S : array_like, shape (...)
            Track position (m), within ``S_range``; broadcast with v.
        nu_v, nu_S : int
            Derivative orders in v and S (each 0, 1 or 2).

        Returns
        -------
        ndarray, shape (..., 2)
            (y, z) in m (per unit v / m of S for derivatives); NaN where
            undefined (a part absent).
        """
        v, S = np.broadcast_arrays(np.asarray(v, dtype=float), np.asarray(S, dtype=float))
        shape = v.shape
        if np.any(~((v >= -1e-9) & (v <= self.n_points - 1 + 1e-9))):
            raise DomainError(f"v outside [0, {self.n_points - 1}]", fix="use t in [0, 1] per part")
        out = build.evaluate(self.patch, v.ravel(), self._check_S(S.ravel()), nu_v, nu_S)
        return out.reshape(shape + (2,))

    def _local(self, seg, t, S, nt, nS):
        nseg = self.nseg[seg].astype(float)
        D = build.jet(self.patch, self.v_start[seg] + t * nseg, S, nt, nS)
        for a in range(1, nt + 1):                 # d/dt = nseg·d/dv
            D[:, a] *= nseg[:, None, None] ** a
        return D

    @property
    def _spline_range(self):
        """The slices the splines in S run through: all but plain-rail end slices (m)."""
        plain = self.slices.plain_ends
        return float(self.S_sections[1 if plain[0] else 0]), float(self.S_sections[-2 if plain[1] else -1])

    @functools.cached_property
    def _height_index(self):
        return roots.height_index(self.patch)

    def _height(self, S, y, gradient):
        # the root finder returns the local point and its derivatives at the root: one pass
        v, J = roots.solve_v(self.patch, self._height_index, S, y, jet=2 if gradient else 1)
        ok = np.isfinite(v)
        return height_from_jet(ok, J[ok], gradient)

    def _locate(self, S, y):
        v = roots.solve_v(self.patch, self._height_index, S, y)
        bad = ~np.isfinite(v)
        vv = np.where(bad, 0.0, v)
        seg = np.clip(np.searchsorted(self.v_start, vv, side="right") - 1, 0, self.n_segments - 1)
        t = np.clip((vv - self.v_start[seg]) / self.nseg[seg], 0.0, 1.0)
        return np.where(bad, -1, seg), np.where(bad, np.nan, t)

    def locate(self, S, y, *, missing="raise"):
        """Part and t of the surface point at lateral position y (track frame).

        The v found is that of :meth:`height`: the root of y(S, v) = y where
        z is highest, the top of the section where a vertical line meets it
        more than once (:mod:`~switchsurf.surfaces.parts.roots`). A point on a
        part join is given as the start (t = 0) of the later part.

        Parameters
        ----------
        S, y : array_like
            Track position and lateral coordinate (m), broadcast together.
        missing : {"raise", "nan"}
            Where no present part covers y: raise :class:`DomainError`, or
            return segment −1 and t NaN.

        Returns
        -------
        segment : ndarray of int, shape (...)
            Part number (0 on the track-centre side).
        t : ndarray, shape (...)
            Place within the part, ``v = v_start[segment] + t·nseg[segment]``.
        """
        return super().locate(S, y, missing=missing)

    # ------------------------------------------------------------ diagnostics
    def slice_deviation(self, k, *, per_segment=8):
        """Largest distance (m) from the raw points of slice k to the surface curve at S_k.

        Only raw points within the slice's present parts count. The surface
        curve is sampled at ``per_segment`` points per v segment and treated as
        a polyline (its chord error, ≲ 1e-8 m at 0.5 mm segments, is
        negligible next to the figures reported).

        Parameters
        ----------
        k : int
            Slice number, 0 .. n_slices − 1, in order of S.
        per_segment : int
            Samples of the surface curve per v segment (between neighbouring
            resampled points).

        Returns
        -------
        float
            The largest distance (m) from a raw point of the slice's present
            parts to the surface's curve at S_k.
        """
        sl = self.slices
        res = self.patch.resampling
        a, b = int(res.j0[k]), int(res.j1[k])
        v = np.linspace(a, b, (b - a) * per_segment + 1)
        curve = self.local_point_v(v, np.full(v.shape, sl.S[k]))
        s = sl.arc_length(k)
        f = sl.features[k]
        act = ~np.isnan(f)
        pts = sl.profiles[k][(s >= np.nanmin(f[act]) - 1e-12) & (s <= np.nanmax(f[act]) + 1e-12)]
        return float(np.max(_point_polyline_distance(pts, curve)))

    def __repr__(self):
        return (f"PartsSurface({self.n_sections} slices, {self.n_segments} parts, "
                f"S = {self.S_sections[0]:.4g}..{self.S_sections[-1]:.4g} m, "
                f"longitudinal={self.longitudinal!r}, ends={self.ends!r})")


class SliceSection:
    """One slice of a parts-mode surface seen as a thesis-mode section (:attr:`PartsSurface.data_sections`).

    It answers what plots and views ask of a :class:`~switchsurf.profile.ProfileSection`:
    ``S``, the points' ``y`` and ``z``, ``sec(y)``, ``breakpoints`` and
    ``segment_ends(j)``. A slice is a parametric curve, so ``sec(y)`` is the
    surface's height at this slice's S (the top of the section where an
    undercut or overhanging face makes y ambiguous); the surface reproduces
    the slice there.

    Parameters
    ----------
    surface : PartsSurface
    k : int
        Slice index.

    Attributes
    ----------
    S : float
        Slice position (m).
    y, z : ndarray, shape (m_k,)
        The slice's points (m), from the track-centre side.
    curve : {"right", "left"}
    label : int
        Slice index.
    """

    def __init__(self, surface, k):
        self._surface = surface
        self.label = k
        self.S = float(surface.slices.S[k])
        pts = surface.slices.profiles[k]
        self.y, self.z = pts[:, 0].copy(), pts[:, 1].copy()
        self.curve = surface.side

    def __call__(self, y, nu=0):
        """Height z (m) of the surface at lateral positions y (m) at this slice's S; NaN where y is NaN.

        Parameters
        ----------
        y : array_like
            Lateral positions (m) in the track frame.
        nu : int
            Derivative order in y; only 0 (the height) is available.

        Returns
        -------
        ndarray, shape of ``y``
            Height z (m), as :meth:`PartsSurface.height` gives it; NaN where
            y is NaN or no part covers it.

        Raises
        ------
        DomainError
            ``nu`` is not 0.
        """
        if nu != 0:
            raise DomainError("a slice gives heights only (nu = 0); use PartsSurface.local_point for derivatives")
        y = np.asarray(y, dtype=float)
        z = np.full(y.shape, np.nan)
        ok = np.isfinite(y)              # the plots pass NaN where a part is absent: no height there
        z[ok] = self._surface.height(self.S, y[ok])
        return z

    @property
    def n_segments(self):
        """Number of parts."""
        return self._surface.n_segments

    @property
    def breakpoints(self):
        """y (m) of the slice's present features, increasing like ``ProfileSection.breakpoints``."""
        sl = self._surface.slices
        f = sl.features[self.label]
        return np.sort(np.interp(f[np.isfinite(f)], sl.arc_length(self.label), self.y))

    def segment_ends(self, j):
        """(y_start, y_end) of part j at this slice (m), from the track-centre side; NaN where absent.

        Parameters
        ----------
        j : int
            Part number, 0 .. n_segments − 1, from the track-centre side.

        Returns
        -------
        y_start, y_end : float
            y (m) of the surface at t = 0 and t = 1 of part j at this slice's S;
            NaN where the part is absent.

        Raises
        ------
        DomainError
            ``j`` is not a part number in range.
        """
        y = self._surface.local_point(j, np.array([0.0, 1.0]), self.S)[:, 0]
        return float(y[0]), float(y[1])

    def __repr__(self):
        return f"<SliceSection {self.label} S={self.S:.6g} m, {self.y.size} points, {self.curve} rail>"


def _point_polyline_distance(pts, poly):
    """Distance of each point (n, 2) to a polyline (m, 2), exactly, in O((n + m) log m).

    Let d0 be a point's distance to the nearest polyline vertex (found with a
    k-d tree) and L the longest polyline segment. The nearest point of the
    polyline is at distance d <= d0 and lies on a segment both of whose ends
    are within d + L <= d0 + L, so only the segments next to the vertices
    within d0 + L need to be measured.
    """
    from scipy.spatial import cKDTree

    a, b = poly[:-1], poly[1:]
    ab = b - a
    L2 = np.sum(ab * ab, axis=1)
    L_max = float(np.sqrt(L2.max())) if L2.size else 0.0
    L2[L2 == 0] = 1.0
    tree = cKDTree(poly)
    d0, _ = tree.query(pts)
    near = tree.query_ball_point(pts, d0 * (1 + 1e-12) + L_max * (1 + 1e-12) + 1e-300)
    counts = np.fromiter((len(n) for n in near), dtype=int, count=len(near))
    vert = np.concatenate([np.asarray(n, dtype=int) for n in near]) if len(near) else np.zeros(0, int)
    q = np.repeat(np.arange(pts.shape[0]), counts)
    seg = np.concatenate([vert - 1, vert])
    q = np.concatenate([q, q])
    keep = (seg >= 0) & (seg < a.shape[0])
    seg, q = seg[keep], q[keep]
    t = np.clip(np.sum((pts[q] - a[seg]) * ab[seg], axis=1) / L2[seg], 0.0, 1.0)
    d = pts[q] - (a[seg] + t[:, None] * ab[seg])
    out = d0.copy()
    np.minimum.at(out, q, np.sqrt(np.sum(d * d, axis=1)))
    return out
