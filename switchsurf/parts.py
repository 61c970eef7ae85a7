"""Parts mode: a running surface from parametric slices split into parts.

This is the scheme the public CONTACT program uses for switches and crossings
(issue 6, appendix), with its defaults, so that results can be compared, and
one extension — a longitudinal scheme that does not overshoot where the slice
spacing is extreme.

The published scheme
--------------------
1. **Slices.** Each slice k is an interpolating cubic spline (y(s), z(s)) in
   summed chord length s from its first point, not-a-knot ends, no smoothing.
2. **Parts and resampling.** Part p runs between features p and p+1. Its
   length L_p is the largest over the slices where it is present; it gets
   ``nseg_p = ceil(L_p/ds − 1e-9)`` segments (``ds`` = 0.5 mm), and in every
   slice where present it is resampled at ``nseg_p + 1`` points uniform in that
   slice's own arc length. Consecutive parts share their end point, so the
   resampled points are numbered v = 0 … N−1 across all parts, N = 1 + Σ nseg_p;
   v, the point index, is the surface's lateral parameter.
3. **Lateral direction.** In each slice a not-a-knot cubic spline in v over
   its own active points [j0, j1], written in the uniform cubic B-spline basis
   B_m (centred at v = m, support [m−2, m+2]); its coefficients are those of
   B_{j0−1} … B_{j1+1}: one guard coefficient beyond each active end.
4. **Longitudinal direction.** Each coefficient column m is interpolated in S
   (not-a-knot) over each maximal run of consecutive slices that have it. A
   point (S, v) is defined only where all 4 × 4 contributing coefficients are
   active: the 4 columns around v, each over a run that contains the S
   interval. So a part that starts in slice k is defined from S_k on. A run
   needs at least 4 slices.
5. **Approximation** (``U_INTPOL = 2``, or ``approximate=True``): the per-slice
   coefficients are used as B-spline control points in S, on knots at the
   slice positions extended by their end spacing, with one control point
   extrapolated linearly beyond each end of a run.
6. **Height.** ``height(S, y)``: among the v segments [j, j+1] whose y-range
   contains y, tried in increasing v (from the track-centre side), the first
   root of y(S, v) = y counts; z(S, v) there is the height.

No overshoot (``longitudinal="adaptive"``)
------------------------------------------
A not-a-knot spline across very uneven spacing (a long interval beside short
ones) overshoots, by hundreds of millimetres in measured crossings with slices
25 m apart next to slices 3 cm apart. An interval is *sparse* when it is more
than ``ratio_limit`` (10) times as long as a neighbouring interval of the same
run. The adaptive scheme is a C¹ piecewise cubic Hermite interpolant in S:

- on every maximal group of consecutive non-sparse intervals with at least 4
  slices, the node slopes are those of the not-a-knot spline *of that group
  alone*, so intervals away from a sparse one are exactly the published
  scheme applied to their dense run;
- at both ends of a sparse interval (and in dense groups too short for a
  spline) the slopes are PCHIP's (Fritsch–Carlson, weighted harmonic mean),
  which keeps each sparse interval within the range of its two slices.

Only the sparse intervals and the one dense interval beside each change. By
default (``longitudinal=None``) the published scheme is used unless some
neighbouring intervals differ by more than ``ratio_limit`` — ordinary dense
data reach ratios of about 6.7 — in which case the adaptive scheme is used
and a :class:`~switchsurf.errors.SwitchSurfWarning` names the intervals.
``longitudinal="not-a-knot"`` asks for the published scheme whatever the
spacing; ``"pchip"`` uses PCHIP slopes everywhere. In the default and
adaptive modes a run of 2 or 3 slices (too short for a not-a-knot spline)
uses PCHIP and is reported; the published mode refuses it.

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
(:func:`switchsurf.demo.load`, ``track.right``, defaults of both modes;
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
the track curve, ``R(S) + A(S)·[0, y, z]``, or, without a curve, along a
straight reference line (S = X, frame = identity). With ``ends="sweep"`` the
surface continues beyond the first and last slice as the end slices swept
along the curve (CONTACT uses constant extrapolation too); ``ends="error"``
refuses S outside the slices. Where a part is absent, points, tangents and
normals are NaN, and ``height`` is NaN where no present part covers y.
"""

from __future__ import annotations

import math
import os
import warnings

import numpy as np
from scipy import interpolate, linalg

from . import _geometry as geo
from ._face import SurfaceFace
from .errors import DomainError, SurfaceError, SwitchSurfWarning
from .slices import SliceSet, read_slices

__all__ = ["PartsSurface", "SliceSection", "from_slices", "LONGITUDINAL_KINDS"]

#: Longitudinal schemes of parts mode.
LONGITUDINAL_KINDS = ("not-a-knot", "adaptive", "pchip")

# Uniform cubic B-spline on [0, 1]: weights of B_{j-1}, B_j, B_{j+1}, B_{j+2}
# as polynomials in u, rows = basis, columns = powers u^0..u^3.
_UNIFORM = np.array([[1.0, -3.0, 3.0, -1.0],
                     [4.0, 0.0, -6.0, 3.0],
                     [1.0, 3.0, 3.0, -3.0],
                     [0.0, 0.0, 0.0, 1.0]]) / 6.0


def _uniform_weights(u, nu=0):
    """Weights (..., 4) of the 4 uniform cubic B-splines on a unit interval at u, nu-th derivative."""
    if nu == 0:
        P = np.stack([np.ones_like(u), u, u * u, u * u * u], axis=-1)
    elif nu == 1:
        P = np.stack([np.zeros_like(u), np.ones_like(u), 2 * u, 3 * u * u], axis=-1)
    elif nu == 2:
        P = np.stack([np.zeros_like(u), np.zeros_like(u), 2 * np.ones_like(u), 6 * u], axis=-1)
    else:
        raise DomainError(f"derivative order {nu} in v is not available", fix="use 0, 1 or 2")
    return P @ _UNIFORM.T


def _notaknot_uniform(values):
    """Coefficients of the not-a-knot cubic interpolant on v = 0..n-1 in the uniform basis.

    Parameters
    ----------
    values : ndarray, shape (n, k)
        Data at the integer nodes, n >= 4.

    Returns
    -------
    ndarray, shape (n + 2, k)
        Coefficients of B_{-1} … B_{n} (B_m centred at m).

    Notes
    -----
    Interpolation rows: (c_{i-1} + 4 c_i + c_{i+1}) / 6 = f_i. Not-a-knot rows:
    the jump of f''' at v = 1 and v = n−2 vanishes, which for uniform cubic
    B-splines is the fourth difference of the five coefficients around the
    knot: c_{m-2} − 4c_{m-1} + 6c_m − 4c_{m+1} + c_{m+2} = 0.
    """
    n = values.shape[0]
    size = n + 2
    ab = np.zeros((9, size))  # banded storage, 4 sub- and 4 super-diagonals

    def put(row, col, val):
        ab[4 + row - col, col] = val

    for c, w in zip(range(5), (1, -4, 6, -4, 1)):
        put(0, c, w)
        put(size - 1, size - 5 + c, w)
    for r in range(1, n + 1):
        put(r, r - 1, 1 / 6)
        put(r, r, 4 / 6)
        put(r, r + 1, 1 / 6)
    rhs = np.zeros((size,) + values.shape[1:])
    rhs[1:n + 1] = values
    return linalg.solve_banded((4, 4), ab, rhs)


def _runs(mask):
    """Maximal runs of True in a 1-d bool array: list of (first, last) inclusive."""
    m = np.concatenate([[False], mask, [False]])
    d = np.diff(m.astype(int))
    starts = np.flatnonzero(d == 1)
    stops = np.flatnonzero(d == -1) - 1
    return list(zip(starts.tolist(), stops.tolist()))


def _hermite_coeffs(x, y, dydx):
    """Power coefficients (4, n-1, ...) (highest first, local variable x − x_i) of a cubic Hermite."""
    h = np.diff(x).reshape((-1,) + (1,) * (y.ndim - 1))
    delta = np.diff(y, axis=0) / h
    d0, d1 = dydx[:-1], dydx[1:]
    return np.stack([(d0 + d1 - 2 * delta) / h ** 2, (3 * delta - 2 * d0 - d1) / h, d0, y[:-1]])


def sparse_intervals(S, ratio_limit):
    """Indices of intervals of S more than ``ratio_limit`` times a neighbouring interval."""
    h = np.diff(np.asarray(S, dtype=float))
    sparse = np.zeros(h.size, dtype=bool)
    if h.size >= 2:
        sparse[1:] |= h[1:] > ratio_limit * h[:-1]
        sparse[:-1] |= h[:-1] > ratio_limit * h[1:]
    return np.flatnonzero(sparse)


class SliceSection:
    """One slice of a :class:`PartsSurface` seen as a thesis-mode section (for plots).

    It answers what plotting code asks of a
    :class:`~switchsurf.profile.ProfileSection`: ``S``, the points' ``y``
    and ``z``, ``z(y)``, ``breakpoints`` and ``segment_ends(j)``. A slice is a parametric
    curve, so ``z(y)`` is the surface's :meth:`PartsSurface.height` at this
    slice's S (the first root from the track-centre side where a vertical
    face makes y ambiguous); the surface reproduces the slice there.

    Attributes
    ----------
    S : float
        Slice position (m).
    y : ndarray, shape (m_k,)
        y of the slice's points (m), from the track-centre side (so
        decreasing for a right rail).
    z : NodeHeights, shape (m_k,)
        z of the points (m); callable, ``z(y)`` as above (``nu`` must be 0).
    curve : {"right", "left"}
        The rail (the slice set's side).
    label : int
        Slice index.
    """

    def __init__(self, surface, k):
        from .profile import NodeHeights

        self._surface = surface
        self.label = k
        self.S = float(surface.slices.S[k])
        pts = surface.slices.profiles[k]
        self.y = pts[:, 0].copy()
        self.y.setflags(write=False)
        self.z = NodeHeights(pts[:, 1], self._height)
        self.curve = surface.side

    def _height(self, y, nu=0):
        if nu != 0:
            raise DomainError("a slice gives heights only (nu = 0); use PartsSurface.local_point for derivatives")
        return self._surface.height(self.S, y)

    @property
    def n_segments(self):
        """Number of parts."""
        return self._surface.n_segments

    @property
    def breakpoints(self):
        """y (m) of the slice's present features, increasing like ``ProfileSection.breakpoints``."""
        sl = self._surface.slices
        f = sl.features[self.label]
        y = np.interp(f[np.isfinite(f)], sl.arc_length(self.label), self.y)
        return np.sort(y)

    def segment_ends(self, j):
        """(y_start, y_end) of part j at this slice (m), from the track-centre side; NaN where absent."""
        y = self._surface.local_point(j, np.array([0.0, 1.0]), self.S)[:, 0]
        return float(y[0]), float(y[1])

    def __repr__(self):
        return f"<SliceSection {self.label} S={self.S:.6g} m, {self.y.size} points, {self.curve} rail>"


class PartsSurface(SurfaceFace):
    """A switch-and-crossing running surface in parts mode (see the module docstring).

    Same public face as :class:`switchsurf.surface.SwitchSurface`: ``segment``
    is the part index (0 on the track-centre side), ``t`` in [0, 1] maps to the
    part's lateral parameter ``v = v_start[p] + t·nseg_p``.

    Parameters
    ----------
    slices : SliceSet
        The slices, in the track frame (m).
    curve : TrackCurve, optional
        The rail's track curve; default a straight reference line (S = X).
    ds : float
        Target resampling step (m), default 0.5 mm.
    longitudinal : {None, "not-a-knot", "adaptive", "pchip"}
        Longitudinal scheme (module docstring); None chooses.
    approximate : bool, optional
        Use per-slice coefficients as control points in S; default from the
        slices file (``U_INTPOL = 2``).
    ends : {"sweep", "error"}
        Behaviour beyond the first and last slice.
    ratio_limit : float
        Spacing ratio above which an interval counts as sparse.
    side : {"right", "left"}, optional
        Overrides ``slices.side`` for the orientation of the normal.

    Attributes
    ----------
    n_segments : int
        Number of parts.
    S_range : (float, float)
        First and last slice position (m).
    nseg : ndarray of int, shape (n_parts,)
        Segments per part; ``v_start`` (n_parts + 1,) the first v of each part.
    resampled : ndarray, shape (n_slices, N, 2)
        The resampled slice points (y, z) (m), NaN where inactive.
    longitudinal : str
        The scheme in use.
    """

    def __init__(self, slices, curve=None, *, ds=0.5e-3, longitudinal=None, approximate=None,
                 ends="sweep", ratio_limit=10.0, side=None):
        if not isinstance(slices, SliceSet):
            raise SurfaceError(f"expected a SliceSet, got {type(slices).__name__}",
                               fix="use switchsurf.read_slices(path) or SliceSet.from_arrays(...)")
        if longitudinal not in (None,) + LONGITUDINAL_KINDS:
            raise SurfaceError(f"unknown longitudinal scheme {longitudinal!r}",
                               fix="use None, " + ", ".join(repr(k) for k in LONGITUDINAL_KINDS))
        if ends not in ("sweep", "error"):
            raise SurfaceError(f"ends = {ends!r} must be 'sweep' or 'error'")
        if not (ds > 0 and math.isfinite(ds)):
            raise SurfaceError(f"ds = {ds!r} must be a positive length (m)")
        if slices.n_slices < 2:
            raise SurfaceError(f"{slices.n_slices} slice(s); a surface needs at least two", file=slices.path)
        self.slices = slices
        self.curve = curve
        self.ds = float(ds)
        self.ends = ends
        self.ratio_limit = float(ratio_limit)
        self.side = side or slices.side
        self._published_asked = longitudinal == "not-a-knot"
        self.approximate = (slices.u_intpol == 2) if approximate is None else bool(approximate)
        self._S = slices.S
        self._resample()
        self._lateral()
        sparse = sparse_intervals(self._S, self.ratio_limit)
        if longitudinal is None:
            longitudinal = "adaptive" if sparse.size else "not-a-knot"
            if sparse.size and not self.approximate:
                h = np.diff(self._S)
                listed = ", ".join(f"[{self._S[i]:.5g}, {self._S[i + 1]:.5g}] m ({h[i]:.3g} m)" for i in sparse[:6])
                warnings.warn(f"{slices.path or 'slices'}: slice spacing ratio above {self.ratio_limit:g} at "
                              f"interval(s) {listed}; a not-a-knot spline would overshoot there, so the adaptive "
                              "(no-overshoot) longitudinal scheme is used; pass longitudinal='not-a-knot' for "
                              "the published scheme", SwitchSurfWarning, stacklevel=3)
        self.longitudinal = longitudinal
        self.sparse = sparse
        self._longitudinal()

    # ------------------------------------------------------------ building
    def _resample(self):
        sl = self.slices
        F = sl.features
        n = sl.n_slices
        present = sl.present
        if not np.all(present.any(axis=0)):
            p = int(np.argmin(present.any(axis=0)))
            raise SurfaceError(f"part {p} is absent in every slice", file=sl.path,
                               fix="remove its feature from the slices file")
        L = np.nanmax(np.where(present, np.diff(F, axis=1), np.nan), axis=0)
        nseg = np.ceil(L / self.ds - 1e-9).astype(int)
        nseg = np.maximum(nseg, 1)
        v_start = np.concatenate([[0], np.cumsum(nseg)])
        N = int(v_start[-1]) + 1
        Y = np.full((n, N, 2), np.nan)
        j0 = np.zeros(n, dtype=int)
        j1 = np.zeros(n, dtype=int)
        self._profile_splines = []
        for k in range(n):
            s = sl.arc_length(k)
            spl = interpolate.CubicSpline(s, sl.profiles[k], bc_type="not-a-knot")
            self._profile_splines.append(spl)
            act = np.flatnonzero(present[k])
            p0, p1 = int(act[0]), int(act[-1])
            j0[k], j1[k] = v_start[p0], v_start[p1 + 1]
            sj = np.empty(j1[k] - j0[k] + 1)
            for p in range(p0, p1 + 1):
                a, b = v_start[p] - j0[k], v_start[p + 1] - j0[k]
                sj[a:b + 1] = F[k, p] + (F[k, p + 1] - F[k, p]) * np.arange(nseg[p] + 1) / nseg[p]
            sj = np.clip(sj, s[0], s[-1])  # round-off at the profile's end
            Y[k, j0[k]:j1[k] + 1] = spl(sj)
            if j1[k] - j0[k] + 1 < 4:
                raise SurfaceError(f"only {j1[k] - j0[k] + 1} resampled points in slice {k}; the lateral spline "
                                   "needs at least 4", file=sl.path, section=k, S=float(sl.S[k]),
                                   fix="use a smaller ds")
        self.nseg = nseg
        self.v_start = v_start
        self.n_points = N
        self.resampled = Y
        self._j0, self._j1 = j0, j1

    def _lateral(self):
        n, N = self.slices.n_slices, self.n_points
        C = np.full((n, N + 2, 2), np.nan)
        has = np.zeros((n, N + 2), dtype=bool)
        groups = {}
        for k in range(n):
            groups.setdefault((int(self._j0[k]), int(self._j1[k])), []).append(k)
        for (a, b), ks in groups.items():
            vals = self.resampled[ks, a:b + 1]                 # (nk, nj, 2)
            rhs = np.moveaxis(vals, 1, 0).reshape(b - a + 1, -1)
            coef = _notaknot_uniform(rhs).reshape(b - a + 3, len(ks), 2)
            # column m holds B_{m-1}; active points a..b -> columns a .. b+2
            C[ks, a:b + 3] = np.moveaxis(coef, 1, 0)
            has[np.ix_(ks, np.arange(a, b + 3))] = True
        self._C = C
        self._has = has

    def _longitudinal(self):
        S = self._S
        n, M = self._C.shape[0], self._C.shape[1]
        A = np.full((n - 1, M, 4, 2), np.nan)      # power coefficients per interval, highest first
        defined = np.zeros((n - 1, M), dtype=bool)
        patterns = {}
        for m in range(M):
            patterns.setdefault(self._has[:, m].tobytes(), []).append(m)
        short = []
        for key, cols in patterns.items():
            mask = self._has[:, cols[0]]
            for k0, k1 in _runs(mask):
                if k1 == k0:
                    continue
                x = S[k0:k1 + 1]
                data = self._C[k0:k1 + 1][:, cols]               # (nk, ncols, 2)
                pc = self._run_coeffs(x, data, (k0, k1), short)
                A[k0:k1, cols] = np.moveaxis(pc, 0, 2)           # (nk-1, ncols, 4, 2)
                defined[k0:k1, cols] = True
        if short:
            runs = sorted(set(short))
            listed = ", ".join(f"slices {a}..{b}" for a, b in runs[:6])
            warnings.warn(f"{self.slices.path or 'slices'}: coefficient runs of 2-3 slices ({listed}) are too "
                          "short for a not-a-knot spline and use PCHIP in S", SwitchSurfWarning, stacklevel=4)
        self._A = A
        self._defined = defined

    def _run_coeffs(self, x, data, run, short):
        """Power coefficients (4, nk-1, ncols, 2) of the longitudinal interpolant on one run."""
        nk = x.size
        k0, k1 = run
        if self.approximate:
            return self._approx_coeffs(x, data, run)
        if nk < 4:
            if self._published_asked:
                raise SurfaceError(f"a part is present in only {nk} consecutive slices ({k0}..{k1}); the published "
                                   "scheme needs runs of at least 4", file=self.slices.path, section=k0,
                                   S=float(x[0]), fix="use longitudinal=None or 'adaptive', or add slices")
            short.append(run)
            return _hermite_coeffs(x, data, interpolate.PchipInterpolator(x, data)(x, 1))
        if self.longitudinal == "not-a-knot":
            return interpolate.CubicSpline(x, data, bc_type="not-a-knot").c
        pchip_slopes = interpolate.PchipInterpolator(x, data)(x, 1)
        if self.longitudinal == "pchip":
            return _hermite_coeffs(x, data, pchip_slopes)
        sparse = sparse_intervals(x, self.ratio_limit)
        if sparse.size == 0:
            return interpolate.CubicSpline(x, data, bc_type="not-a-knot").c
        slopes = pchip_slopes.copy()
        dense = np.ones(nk - 1, dtype=bool)
        dense[sparse] = False
        for g0, g1 in _runs(dense):              # intervals g0..g1, nodes g0..g1+1
            if g1 - g0 + 2 >= 4:
                spl = interpolate.CubicSpline(x[g0:g1 + 2], data[g0:g1 + 2], bc_type="not-a-knot")
                d = spl(x[g0:g1 + 2], 1)
                lo = g0 + 1 if g0 > 0 else g0            # a node beside a sparse interval keeps PCHIP's slope
                hi = g1 if g1 + 1 < nk - 1 else g1 + 1
                slopes[lo:hi + 1] = d[lo - g0:hi - g0 + 1]
        return _hermite_coeffs(x, data, slopes)

    def _approx_coeffs(self, x, data, run):
        nk = x.size
        S = self._S
        h0, h1 = S[1] - S[0], S[-1] - S[-2]
        tau = np.concatenate([S[0] - h0 * np.arange(3, 0, -1), S, S[-1] + h1 * np.arange(1, 4)])
        k0, k1 = run
        t = tau[k0:k1 + 7]                                  # knots S_{k0-3} .. S_{k1+3}
        ext0 = (tau[k0 + 3] - tau[k0 + 2]) / (tau[k0 + 4] - tau[k0 + 3])
        ext1 = (tau[k1 + 4] - tau[k1 + 3]) / (tau[k1 + 3] - tau[k1 + 2])
        first = data[0] + ext0 * (data[0] - data[1]) if nk > 1 else data[0]
        last = data[-1] + ext1 * (data[-1] - data[-2]) if nk > 1 else data[-1]
        ctrl = np.concatenate([first[None], data, last[None]])
        b = interpolate.BSpline(t, ctrl, 3, extrapolate=False)
        left = x[:-1]
        return np.stack([b(left, nu=3 - p) / math.factorial(3 - p) for p in range(4)])

    # ------------------------------------------------------------ evaluation core
    @property
    def n_segments(self):
        """Number of parts."""
        return self.slices.n_parts

    @property
    def S_range(self):
        """(first, last) slice position, m."""
        return float(self._S[0]), float(self._S[-1])

    def _locate_S(self, S):
        S = np.asarray(S, dtype=float)
        lo, hi = self.S_range
        if self.ends == "error":
            bad = (S < lo - 1e-12) | (S > hi + 1e-12)
            if np.any(bad):
                s = float(S[bad].flat[0]) if S.ndim else float(S)
                raise DomainError(f"S = {s:.6g} m lies outside the slices [{lo:.6g}, {hi:.6g}] m", S=s,
                                  fix="query within S_range, or build with ends='sweep'")
        inside = (S >= lo) & (S <= hi)
        Sc = np.clip(S, lo, hi)
        i = np.clip(np.searchsorted(self._S, Sc, side="right") - 1, 0, self._S.size - 2)
        return i, Sc - self._S[i], inside

    def _locate_v(self, v):
        v = np.asarray(v, dtype=float)
        j = np.clip(np.floor(v).astype(int), 0, self.n_points - 2)
        return j, v - j

    def _coeff_at(self, i, sigma, cols, nu_S):
        """Longitudinal interpolant of columns ``cols`` (..., 4) at (i, σ): shape (..., 4, 2)."""
        a = self._A[i[..., None], cols]                  # (..., 4, 4 powers, 2)
        s = sigma[..., None, None]
        if nu_S == 0:
            return ((a[..., 0, :] * s + a[..., 1, :]) * s + a[..., 2, :]) * s + a[..., 3, :]
        if nu_S == 1:
            return (3 * a[..., 0, :] * s + 2 * a[..., 1, :]) * s + a[..., 2, :]
        if nu_S == 2:
            return 6 * a[..., 0, :] * s + 2 * a[..., 1, :]
        raise DomainError(f"derivative order {nu_S} in S is not available", fix="use 0, 1 or 2")

    def local_point_v(self, v, S, nu_v=0, nu_S=0):
        """Local (y, z) at lateral parameter v and position S, or a derivative.

        Parameters
        ----------
        v : array_like, shape (...)
            Resampled-point index, 0 … N−1 (real).
        S : array_like, shape (...)
            Track position (m); broadcast with v.
        nu_v, nu_S : int
            Derivative orders in v and S (each 0, 1 or 2).

        Returns
        -------
        ndarray, shape (..., 2)
            (y, z) in m (per unit v / m of S for derivatives); NaN where
            undefined (a part absent). S-derivatives are zero beyond the slices
            with ``ends="sweep"``.
        """
        v, S = np.broadcast_arrays(np.asarray(v, dtype=float), np.asarray(S, dtype=float))
        if np.any((v < -1e-9) | (v > self.n_points - 1 + 1e-9)):
            raise DomainError(f"v outside [0, {self.n_points - 1}]", fix="use t in [0, 1] per part")
        i, sigma, inside = self._locate_S(S)
        j, u = self._locate_v(v)
        cols = j[..., None] + np.arange(4)
        c = self._coeff_at(i, sigma, cols, nu_S)
        w = _uniform_weights(u, nu_v)
        out = np.einsum("...a,...ac->...c", w, c)
        ok = np.all(self._defined[i[..., None], cols], axis=-1)
        out[~ok] = np.nan
        if nu_S:
            out[~inside] = 0.0 * out[~inside]
        return out

    def _v(self, segment, t):
        seg = np.asarray(segment)
        if not np.issubdtype(seg.dtype, np.integer):
            if np.any(seg != np.round(seg)):
                raise DomainError(f"segment must be a whole number, got {segment!r}")
            seg = seg.astype(int)
        if np.any((seg < 0) | (seg >= self.n_segments)):
            raise DomainError(f"segment {segment!r} outside 0..{self.n_segments - 1} (parts from the track-centre side)",
                              fix=f"this surface has {self.n_segments} parts")
        t = np.asarray(t, dtype=float)
        if np.any((t < -1e-12) | (t > 1 + 1e-12)):
            raise DomainError("t must lie in [0, 1]", fix="t maps each part's start to 0 and its end to 1")
        seg, t = np.broadcast_arrays(seg, t)
        return self.v_start[seg] + np.clip(t, 0.0, 1.0) * self.nseg[seg], self.nseg[seg]

    # ------------------------------------------------------------ public face
    @property
    def sections(self):
        """The slices as section-like objects, tuple of :class:`SliceSection` (for plots)."""
        if getattr(self, "_sections", None) is None:
            self._sections = tuple(SliceSection(self, k) for k in range(self.slices.n_slices))
        return self._sections

    @property
    def n_sections(self):
        """Number of slices."""
        return self.slices.n_slices

    @property
    def S_sections(self):
        """Slice positions (m), shape (n_slices,) — the sections of this surface."""
        return self._S

    def local_point(self, segment, t, S, nu_t=0, nu_S=0):
        """Point (y, z) in the track frame, shape (..., 2), m, or its derivative in t and S.

        NaN where the part is absent.
        """
        v, nseg = self._v(segment, t)
        v, S, nseg = np.broadcast_arrays(v, np.asarray(S, dtype=float), nseg)
        out = self.local_point_v(v, S, nu_v=nu_t, nu_S=nu_S)
        return out * (nseg[..., None] ** nu_t) if nu_t else out

    def grid(self, n_t=21, n_S=201, S=None, segments=None):
        """Points and normals on a (part, S, t) grid, for plotting and export.

        Returns
        -------
        switchsurf.surface.SurfaceGrid
            ``points``, ``normals`` shape (m, n_S, n_t, 3), ``local`` (m, n_S, n_t, 2);
            NaN where a part is absent.
        """
        from .surface import SurfaceGrid

        segs = np.arange(self.n_segments) if segments is None else np.asarray(segments, dtype=int)
        S = np.linspace(*self.S_range, int(n_S)) if S is None else np.asarray(S, dtype=float).ravel()
        t = np.linspace(0.0, 1.0, int(n_t))
        seg, SS, tt = np.broadcast_arrays(segs[:, None, None], S[None, :, None], t[None, None, :])
        with np.errstate(invalid="ignore"):
            return SurfaceGrid(t=t, S=S, points=self.point(seg, tt, SS), normals=self.normal(seg, tt, SS),
                               local=self.local_point(seg, tt, SS))

    def _frame(self, S):
        S = np.asarray(S, dtype=float)
        if self.curve is None:
            R = np.stack([S, np.zeros_like(S), np.zeros_like(S)], axis=-1)
            dR = np.zeros(S.shape + (3,))
            dR[..., 0] = 1.0
            A = np.broadcast_to(np.eye(3), S.shape + (3, 3))
            return R, dR, A, np.zeros(S.shape + (3, 3))
        return self.curve.position(S), self.curve.position(S, 1), self.curve.frame(S), self.curve.frame(S, 1)

    def _jets(self, S, nd):
        """:func:`~switchsurf._geometry.track_jets` of the curve at S (Q,), or of the straight reference line."""
        if self.curve is not None:
            return geo.track_jets(self.curve, S, nd)
        Q = S.size
        ex = np.zeros((Q, 3))
        ex[:, 0] = 1.0
        R = [np.stack([S, np.zeros(Q), np.zeros(Q)], axis=-1), ex, np.zeros((Q, 3))][:nd + 1]
        return R, np.broadcast_to(np.eye(3), (Q, 3, 3)), [np.zeros((Q, 3)) for _ in range(nd)]

    def _derivatives(self, segment, t, S, nd):
        """r and its derivatives up to order nd (dict of (Q, 3) arrays, see _geometry), None, the shape."""
        v, nseg = self._v(segment, t)
        v, S, nseg = np.broadcast_arrays(v, np.asarray(S, dtype=float), nseg)
        shape = v.shape
        v, S, nseg = v.ravel(), S.ravel(), nseg.ravel()
        D = np.zeros((v.size, nd + 1, nd + 1, 2))
        for a in range(nd + 1):
            for b in range(nd + 1 - a):
                D[:, a, b] = self.local_point_v(v, S, nu_v=a, nu_S=b) * (nseg[:, None] ** a)
        return geo.global_derivatives(D, self._jets(S, nd), nd), None, shape

    def _unit_normal(self, seg, r_t, r_S):
        n = np.cross(r_t, r_S) if self.side == "right" else np.cross(r_S, r_t)
        return n / np.linalg.norm(n, axis=-1, keepdims=True)

    def segment_boundaries(self, S):
        """Lateral position y of every feature curve at S (the part ends).

        Returns
        -------
        ndarray, shape (..., n_segments + 1)
            y (m) at t = 0 of each part and t = 1 of the last; NaN where
            absent.
        """
        S = np.asarray(S, dtype=float)
        m = self.n_segments
        seg = np.concatenate([np.arange(m), [m - 1]])
        t = np.concatenate([np.zeros(m), [1.0]])
        return self.local_point(seg, t, S[..., None])[..., 0]

    def height(self, S, y, *, chunk=2048):
        """Height z(S, y) of the surface in the track frame, m; NaN where no part covers y.

        Parameters
        ----------
        S, y : array_like
            Track position and lateral coordinate (m, track frame); broadcast.
        chunk : int
            Queries handled at a time (memory ~ chunk × N × 32 bytes).

        Returns
        -------
        ndarray
            Broadcast shape of S and y.

        Notes
        -----
        The first root of y(S, v) = y in increasing v (appendix rule). Each
        segment [j, j+1] is a cubic in u = v − j; its y-range is bounded by its
        four B-spline coefficients (convex hull), sign changes are looked for on
        four sub-intervals, and the first is refined by safeguarded
        Newton–bisection to 1e-13 in u. Two roots closer than a quarter segment
        (≈ 0.12 mm) can be missed — only at a vertical tangent.
        """
        S, y = np.broadcast_arrays(np.asarray(S, dtype=float), np.asarray(y, dtype=float))
        v = self._solve_v(S, y, chunk=chunk)
        out = np.full(v.shape, np.nan)
        ok = np.isfinite(v)
        out[ok] = self.local_point_v(v[ok], S[ok])[..., 1]
        return out

    def locate(self, S, y, *, missing="raise"):
        """Part and t of the surface point at lateral position y (track frame), as in thesis mode.

        Parameters
        ----------
        S, y : array_like
            Track position and lateral coordinate (m), broadcast together.
        missing : {"raise", "nan"}
            Where no present part covers y: raise :class:`DomainError` (as
            :meth:`SwitchSurface.locate` does), or return segment −1 and t NaN.

        Returns
        -------
        segment : ndarray of int, shape (...)
            Part number (0 on the track-centre side).
        t : ndarray, shape (...)
            Place within the part, ``v = v_start[segment] + t·nseg[segment]``.

        Notes
        -----
        The v found is that of :meth:`height` (first root in increasing v).
        A point on a part join is given as the start (t = 0) of the later part.
        """
        if missing not in ("raise", "nan"):
            raise DomainError(f"missing = {missing!r} must be 'raise' or 'nan'")
        try:
            S, y = np.broadcast_arrays(np.asarray(S, dtype=float), np.asarray(y, dtype=float))
        except ValueError:
            raise DomainError(f"S and y do not broadcast together: shapes {np.shape(S)}, {np.shape(y)}",
                              fix="give arrays of one shape") from None
        v = self._solve_v(S, y)
        bad = ~np.isfinite(v)
        if missing == "raise" and np.any(bad):
            i = np.unravel_index(int(np.argmax(bad)), bad.shape) if bad.ndim else ()
            raise DomainError(f"no part of the surface covers y = {float(y[i]):.6g} m at S = {float(S[i]):.6g} m",
                              S=float(S[i]), fix="query within the rail's lateral extent at that S "
                                                 "(segment_boundaries), or pass missing='nan'")
        vv = np.where(bad, 0.0, v)
        seg = np.clip(np.searchsorted(self.v_start, vv, side="right") - 1, 0, self.n_segments - 1)
        t = np.clip((vv - self.v_start[seg]) / self.nseg[seg], 0.0, 1.0)
        return np.where(bad, -1, seg), np.where(bad, np.nan, t)

    def _solve_v(self, S, y, *, chunk=2048):
        """v (real, broadcast shape of S and y) of the point at lateral position y; NaN where none.

        The root finder of :meth:`height` (see its Notes).
        """
        S, y = np.broadcast_arrays(np.asarray(S, dtype=float), np.asarray(y, dtype=float))
        shape = S.shape
        S, y = S.ravel(), y.ravel()
        out = np.full(S.size, np.nan)
        i_all, sig_all, _ = self._locate_S(S)
        lo_b, hi_b = self._patch_bounds()
        table, y0, width = self._candidate_table()
        nb = table.shape[1]
        sub = np.linspace(0.0, 1.0, 5)
        Wsub = _uniform_weights(sub)                         # (5, 4)
        for c0 in range(0, S.size, chunk):
            sl = slice(c0, c0 + chunk)
            i, sig, yq = i_all[sl], sig_all[sl], y[sl]
            with np.errstate(invalid="ignore"):
                bq = np.floor((yq - y0) / width)
            inrange = (bq >= 0) & (bq < nb)
            bq = np.where(inrange, bq, 0).astype(int)
            cj = table[i, bq]                                 # (q, K) candidate segments, -1 = none
            jc = np.maximum(cj, 0)
            cand = (cj >= 0) & inrange[:, None] & (lo_b[i[:, None], jc] <= yq[:, None]) \
                & (hi_b[i[:, None], jc] >= yq[:, None])
            qq, kk = np.nonzero(cand)
            if qq.size == 0:
                continue
            jj = cj[qq, kk]
            cols = jj[:, None] + np.arange(4)
            a = self._A[i[qq, None], cols, :, 0]              # (nc, 4 cols, 4 powers)
            s = sig[qq, None]
            cwin = ((a[..., 0] * s + a[..., 1]) * s + a[..., 2]) * s + a[..., 3]   # (nc, 4)
            f = cwin @ Wsub.T - yq[qq, None]                  # (nc, 5) values at sub-points
            f[np.abs(f) < 1e-15] = 0.0                        # a root at a segment end counts once found
            sgn = f[:, :-1] * f[:, 1:] <= 0                   # sign change (or zero) per sub-interval
            has = np.any(sgn, axis=1)
            first_sub = np.argmax(sgn, axis=1)
            # candidates come sorted by query, then by v (the table is), so the
            # first candidate with a sign change is each query's first root
            sel = np.flatnonzero(has)
            qs = qq[sel]
            sel = sel[np.r_[True, qs[1:] != qs[:-1]]] if sel.size else sel
            if sel.size == 0:
                continue
            q, j, b = qq[sel], jj[sel], first_sub[sel]
            poly = cwin[sel] @ _UNIFORM                       # (r, 4) power coefficients in u
            poly[:, 0] -= yq[q]
            u = _first_root(poly, sub[b], sub[b + 1], f[sel, b])
            out[c0 + q] = j + u
        return out.reshape(shape)

    def _candidate_table(self, width=1e-3):
        """Segments whose patch bounds meet each y bin, per S interval: (n-1, nb, K), -1 padded, sorted in v."""
        if getattr(self, "_table", None) is None:
            lo, hi = self._patch_bounds()
            fin = np.isfinite(lo)
            if not np.any(fin):
                self._table = (np.full((lo.shape[0], 1, 1), -1), 0.0, width)
                return self._table
            y0 = float(np.min(lo[fin]))
            nb = int(np.floor((np.max(hi[fin]) - y0) / width)) + 1
            b0 = np.where(fin, np.floor((lo - y0) / width), 0).astype(int)
            b1 = np.where(fin, np.floor((hi - y0) / width), -1).astype(int)
            count = np.zeros((lo.shape[0], nb + 1), dtype=int)
            ii, jj = np.nonzero(fin)
            np.add.at(count, (ii, b0[ii, jj]), 1)
            np.add.at(count, (ii, b1[ii, jj] + 1), -1)
            per_bin = np.cumsum(count, axis=1)[:, :nb]
            K = max(int(per_bin.max()), 1)
            table = np.full((lo.shape[0], nb, K), -1)
            for i in range(lo.shape[0]):
                js = np.flatnonzero(fin[i])
                span = b1[i, js] - b0[i, js] + 1
                rep_j = np.repeat(js, span)
                rep_b = np.repeat(b0[i, js], span) + (np.arange(span.sum()) - np.repeat(np.cumsum(span) - span, span))
                order = np.lexsort((rep_j, rep_b))
                rep_j, rep_b = rep_j[order], rep_b[order]
                start = np.searchsorted(rep_b, np.arange(nb))
                slot = np.arange(rep_b.size) - start[rep_b]
                table[i, rep_b, slot] = rep_j
            self._table = (table, y0, width)
        return self._table

    def _patch_bounds(self):
        """Bounds (n-1, N-1) of y over each patch [S_i, S_i+1] × [v_j, v_j+1]; +-inf where undefined.

        Each column's cubic in S is bounded on its interval by its Bernstein
        coefficients, and the patch by its four columns (convex hulls).
        """
        if getattr(self, "_bounds", None) is None:
            a = self._A[..., 0]                               # (n-1, M, 4) highest power first
            h = np.diff(self._S)[:, None]
            a3, a2, a1, a0 = (a[..., p] for p in range(4))
            bern = np.stack([a0, a0 + a1 * h / 3, a0 + 2 * a1 * h / 3 + a2 * h * h / 3,
                             a0 + a1 * h + a2 * h * h + a3 * h ** 3], axis=-1)
            cmin, cmax = bern.min(axis=-1), bern.max(axis=-1)
            nj = self.n_points - 1
            lo = np.min(np.stack([cmin[:, r:r + nj] for r in range(4)]), axis=0)
            hi = np.max(np.stack([cmax[:, r:r + nj] for r in range(4)]), axis=0)
            d = self._defined
            ok = d[:, :nj] & d[:, 1:nj + 1] & d[:, 2:nj + 2] & d[:, 3:nj + 3]
            lo = np.where(ok, lo, np.inf)
            hi = np.where(ok, hi, -np.inf)
            self._bounds = (lo, hi)
        return self._bounds

    # ------------------------------------------------------------ diagnostics
    def slice_deviation(self, k, *, per_segment=8):
        """Largest distance (m) from the raw points of slice k to the surface curve at S_k.

        Only raw points within the slice's present parts count. The surface
        curve is sampled at ``per_segment`` points per v segment and treated as
        a polyline (its chord error, ≲ 1e-8 m at 0.5 mm segments, is
        negligible next to the figures reported).
        """
        sl = self.slices
        a, b = int(self._j0[k]), int(self._j1[k])
        v = np.linspace(a, b, (b - a) * per_segment + 1)
        curve = self.local_point_v(v, np.full(v.shape, sl.S[k]))
        s = sl.arc_length(k)
        f = sl.features[k]
        act = ~np.isnan(f)
        pts = sl.profiles[k][(s >= np.nanmin(f[act]) - 1e-12) & (s <= np.nanmax(f[act]) + 1e-12)]
        return float(np.max(_point_polyline_distance(pts, curve)))


def _first_root(poly, lo, hi, flo):
    """Root in [lo, hi] of the cubics ``poly`` (r, 4; powers u^0..u^3) by safeguarded Newton–bisection."""
    fhi = ((poly[:, 3] * hi + poly[:, 2]) * hi + poly[:, 1]) * hi + poly[:, 0]
    with np.errstate(divide="ignore", invalid="ignore"):
        u = lo - flo * (hi - lo) / (fhi - flo)          # regula falsi start
    u = np.where(np.isfinite(u) & (u >= lo) & (u <= hi), u, 0.5 * (lo + hi))
    for _ in range(40):
        fu = ((poly[:, 3] * u + poly[:, 2]) * u + poly[:, 1]) * u + poly[:, 0]
        left = np.sign(fu) == np.sign(flo)
        lo = np.where(left, u, lo)
        flo = np.where(left, fu, flo)
        hi = np.where(left, hi, u)
        du = (3 * poly[:, 3] * u + 2 * poly[:, 2]) * u + poly[:, 1]
        with np.errstate(divide="ignore", invalid="ignore"):
            un = u - fu / du
        bad = ~((un > lo) & (un < hi)) | ~np.isfinite(un)
        un = np.where(bad, 0.5 * (lo + hi), un)
        done = np.all(np.abs(un - u) < 1e-12)
        u = un
        if done:
            break
    return u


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


def from_slices(path_or_set, curve=None, side="right", longitudinal=None, **options):
    """Build a :class:`PartsSurface` from a ``.slcs`` file or a :class:`SliceSet`.

    Parameters
    ----------
    path_or_set : str, os.PathLike or SliceSet
        A CONTACT slices file (read with :func:`switchsurf.read_slices`,
        ``side`` applied) or a slice set.
    curve : TrackCurve, optional
        The rail's track curve; default a straight reference line (S = X).
    side : {"right", "left"}
        Rail described by a slices file (ignored for a SliceSet, which knows).
    longitudinal : {None, "not-a-knot", "adaptive", "pchip"}
        None: the published scheme unless the spacing is extreme (then
        "adaptive", with a warning). "not-a-knot": CONTACT's published scheme
        exactly, whatever the spacing.
    **options
        ``ds``, ``approximate``, ``ends``, ``ratio_limit``, ``profile_scale``
        (for a file) — see :class:`PartsSurface` and :func:`read_slices`.
    """
    profile_scale = options.pop("profile_scale", None)
    if isinstance(path_or_set, SliceSet):
        sl = path_or_set
    elif isinstance(path_or_set, (str, os.PathLike)):
        sl = read_slices(path_or_set, side=side, profile_scale=profile_scale)
    else:
        raise SurfaceError(f"expected a slices file path or a SliceSet, got {type(path_or_set).__name__}")
    return PartsSurface(sl, curve, longitudinal=longitudinal, **options)
