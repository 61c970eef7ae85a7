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

Evaluation is exact and vectorised (:mod:`switchsurf.surfaces.skinning`);
:meth:`SwitchSurface.literal_point` is the slow literal reading of §3.3 kept
as the reference the fast path is tested against.
"""

from __future__ import annotations

import functools

import numpy as np

from ..errors import SegmentationError, SurfaceError
from ..profile import check_end_profile
from ..segments import check_segment_counts, continuing_segments, segment_name
from ..splines import MIN_NODES, check_kind, is_linear, make_spline
from ..track import TrackCurve
from . import skinning as ev
from .base import S_SLACK, RunningSurface
from .blend import Graph
from .geometry import height_from_jet
from .readers import lookup_reader

__all__ = ["SwitchSurface", "EndProfile"]


class EndProfile:
    """A plain-rail profile the switch surface blends into: the incoming or the outgoing rail.

    The segments it continues (``mapping``: surface segment of each of its
    own segments) blend C¹ in S from the first (last) section into it; the
    surface's other segments begin (end) at that section — the blade exists
    from its toe on. Beyond the profile the surface is its sweep.

    Parameters
    ----------
    profile : ProfileSection
        The plain-rail profile, at its own S (m) before the first section
        (incoming) or after the last (outgoing).
    which : {"incoming", "outgoing"}
        Which end of the switch it joins.
    mapping : sequence of int
        The surface segment continued by each of the profile's segments
        (:func:`~switchsurf.segments.continuing_segments`).
    n_segments : int
        Number of segments of the surface (of its sections).
    parameterisation : {"y-linear", "arc-length"}
        How t places the profile's nodes within its segments, as on the sections.
    near : ProfileSection
        The section it is blended from: the first (incoming) or the last (outgoing).

    Attributes
    ----------
    profile : ProfileSection
    S : float
        Its position (m).
    which : {"incoming", "outgoing"}
    mapping : tuple of int
        The surface segment continued by each of the profile's segments.
    graph, near : Graph
        z(y) of the profile and of the section it is blended from (the first
        or last), each over its whole width (:mod:`switchsurf.surfaces.blend`).
    decay : float or None
        Length (m) over which the end slope decays in the blend
        (:func:`~switchsurf.surfaces.blend.slope_decay_length`); set by the surface.
    """

    def __init__(self, profile, which, mapping, n_segments, parameterisation, near):
        self.profile, self.which, self.mapping = profile, which, tuple(mapping)
        self.S = float(profile.S)
        self.graph, self.near = Graph(profile.pp), Graph(near.pp)
        self.decay = None
        ends = np.array([[profile.segment_ends(i) for i in range(profile.n_segments)]], dtype=float)
        self._stack = ev.SectionStack([profile.pp], ends, parameterisation)
        self._own = np.full(n_segments, -1, dtype=np.intp)
        self._own[list(self.mapping)] = np.arange(len(self.mapping))

    @classmethod
    def build(cls, profile, which, sections, curve, given, parameterisation):
        """Check an incoming/outgoing profile against the sections; None when there is none.

        Parameters
        ----------
        profile : ProfileSection or None
            The incoming or outgoing profile, or None (no end profile).
        which : {"incoming", "outgoing"}
            Which end of the switch it joins.
        sections : sequence of ProfileSection
            The switch sections, in order of S.
        curve : TrackCurve
            The track curve of the surface; the profile must name the same
            curve (when both are named) and lie within its S range.
        given : sequence of int or dict, optional
            The caller's ``incoming_segments`` / ``outgoing_segments``: the
            surface segment continued by each profile segment; None: found
            from the geometry.
        parameterisation : {"y-linear", "arc-length"}
            How t places the profile's nodes, as on the sections.

        Returns
        -------
        EndProfile or None
            The checked end profile; None when ``profile`` is None.

        Raises
        ------
        SurfaceError
            The profile is not a ProfileSection, is not before the first
            (after the last) section, belongs to another curve or lies
            outside the track curve, or ``given`` comes without a profile.
        SegmentationError
            Its segments continue no contiguous run of the sections'
            segments of the same curvature sign (or ``given`` is not one).
        """
        if not check_end_profile(profile, which, sections, given, error=SurfaceError):
            return None
        where = dict(section=which, S=float(profile.S))
        name, theirs = getattr(curve, "name", None), profile.curve
        if theirs is not None and name is not None and theirs != name:
            raise SurfaceError(f"the {which} profile belongs to the {theirs} curve, the sections to the "
                               f"{name} curve", fix=f"use the {which} profile of this rail", **where)
        lo, hi = curve.S_range
        if not lo - S_SLACK <= profile.S <= hi + S_SLACK:
            raise SurfaceError(f"the {which} profile at S = {profile.S:.6g} m lies outside the track curve "
                               f"[{lo:.6g}, {hi:.6g}] m", fix="check its position and the track curve", **where)
        near = sections[0] if which == "incoming" else sections[-1]
        mapping = continuing_segments(profile, near, given, what=which)
        return cls(profile, which, mapping, sections[0].n_segments, parameterisation, near)

    def jet(self, seg, t, nt):
        """The profile's local point and t-derivatives for surface segments ``seg``: (Q, nt + 1, 2),
        NaN for the segments it lacks.

        Parameters
        ----------
        seg : ndarray of int, shape (Q,)
            Surface segment of each query, 0 .. n_segments − 1.
        t : ndarray, shape (Q,)
            Place within the segment, in [0, 1] (on the profile's own
            segment that continues it).
        nt : int
            Highest t-derivative wanted (0, 1 or 2).

        Returns
        -------
        ndarray, shape (Q, nt + 1, 2)
            (y, z) (m) and their t-derivatives (m per unit t^a) in the track
            frame; NaN for the segments the profile does not continue.
        """
        own = self._own[seg]
        out = np.full((seg.size, nt + 1, 2), np.nan)
        have = own >= 0
        if np.any(have):
            out[have] = np.moveaxis(self._stack.nodes(own[have], t[have], nt)[:, 0], 0, 1)
        return out

    def __repr__(self):
        return (f"<{self.which} profile at S = {self.S:.6g} m continuing segment(s) "
                f"{', '.join(segment_name(j) for j in self.mapping)}>")


class SwitchSurface(RunningSurface):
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
    incoming, outgoing : ProfileSection, optional
        The plain-rail profiles the surface blends into before the first
        section (at the profile's S, before it) and after the last: the
        incoming and outgoing rail (:class:`EndProfile`). Default None: the
        blend to the end section itself.
    incoming_segments, outgoing_segments : sequence of int or dict, optional
        Which surface segment each segment of the incoming (outgoing)
        profile continues (``mapping[i]``, or ``{i: j}``); default: found
        from the geometry (:func:`~switchsurf.segments.continuing_segments`).
        Only with the profile.

    Raises
    ------
    SurfaceError
        An unknown ``longitudinal`` or ``parameterisation``, ``"smoothing"``
        without ``lam``, no sections or too few, sections at repeated S,
        outside the curve or of another curve, bad ``ends`` or
        ``blend_length``, or an end profile that is misplaced.
    SegmentationError
        Sections with different numbers of segments, or an end profile whose
        segments continue none of the sections' in order.

    Notes
    -----
    **Evaluators.** For a longitudinal scheme linear in its data the local
    point is Σ_k L_k(S)·C_k(t) with cardinal functions L_k (the spline of
    the k-th unit vector); with the y-linear parameterisation this is
    re-expressed once as an exact tensor-product piecewise polynomial on the
    union of all sections' profile knots (:class:`~switchsurf.surfaces.skinning.TensorPatch`),
    evaluated in O(1) per query. PCHIP, Akima and makima are not linear in
    the data; their node slopes are evaluated per query by scipy's own
    formulas with t-derivatives carried through them
    (:func:`~switchsurf.surfaces.skinning.hermite_local`). Both are exact (agree with
    :meth:`literal_point` to rounding).

    **Height.** :meth:`height` and :meth:`locate` need the segment and t at
    a lateral position y. On a tensor patch, between the sections, both
    follow in closed form: every segment's boundary curves are polynomials
    in S, and y is linear in t, so t = (y − Y_a(S))/Y_d(S) — one jet
    evaluation there gives z and its gradient. Elsewhere (the blend zones
    and sweeps, the other schemes and the arc-length parameterisation) the
    general search of :class:`~switchsurf.surfaces.base.RunningSurface`
    answers. Both agree to rounding.

    **Swept ends** (``ends="sweep"``): the C¹ blend into the end profile,
    then its sweep along the track curve, as every running surface means it
    (:mod:`switchsurf.surfaces.base`). For interpolating schemes the end
    profile is the end section itself.
    """

    def __init__(self, curve, sections, longitudinal="cubic", parameterisation="y-linear",
                 ends="sweep", *, lam=None, blend_length=None, incoming=None, outgoing=None,
                 incoming_segments=None, outgoing_segments=None):
        if not isinstance(curve, TrackCurve):
            raise SurfaceError(f"curve must be a TrackCurve, got {type(curve).__name__}",
                               fix="pass one curve of a track, e.g. track.right of ss.read_track(path)")
        check_kind(longitudinal, error=SurfaceError, what="longitudinal spline")
        if parameterisation not in ("y-linear", "arc-length"):
            raise SurfaceError(f"unknown parameterisation {parameterisation!r}",
                               fix="use 'y-linear' (thesis) or 'arc-length'")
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
        # orientation: y_end > y_start makes r_S × r_t point up (see normal)
        orient = np.where(np.median(ends_arr[:, :, 1] - ends_arr[:, :, 0], axis=0) > 0, 1.0, -1.0)
        targets = (EndProfile.build(incoming, "incoming", sections, curve, incoming_segments, parameterisation),
                   EndProfile.build(outgoing, "outgoing", sections, curve, outgoing_segments, parameterisation))
        super().__init__(curve, S_k, ends, blend_length, orient,
                         targets=tuple(None if tg is None else tg.S for tg in targets))
        self.incoming, self.outgoing = targets
        self.sections = tuple(sections)
        self.side = next((s.curve for s in sections if s.curve is not None),
                         curve.name if curve.name in ("left", "right") else None)
        self.longitudinal = longitudinal
        self.parameterisation = parameterisation
        self.lam = lam
        self.segment_ends = ends_arr          # (n, m, 2)
        self.segment_ends.setflags(write=False)
        self._stack = ev.SectionStack([s.pp for s in sections], ends_arr, parameterisation)
        self._linear = is_linear(longitudinal, lam)
        self._patch = None
        if self._linear:
            self._cardinal = make_spline(S_k, np.eye(S_k.size), longitudinal, lam=lam, error=SurfaceError)
            if parameterisation == "y-linear":
                self._patch = ev.TensorPatch(self._stack, self._cardinal)
        for k, tg in enumerate(targets):
            if tg is not None:
                tg.decay = self._slope_decay(self._kernel, k, tg.S, tg.mapping)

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
    def n_segments(self):
        """Number of segments of every section (3 in the thesis)."""
        return self.segment_ends.shape[1]

    @property
    def data_sections(self):
        """The profile sections the surface was built from, in order of S: the ``sections`` attribute.

        Returns
        -------
        tuple of ProfileSection
        """
        return self.sections

    @property
    def presence_changes(self):
        """Track positions (m) where the set of present segments changes, increasing.

        Every segment is present between the first and the last section. An
        incoming (outgoing) profile that continues only some of them leaves
        the others absent before the first (after the last) section — a
        blade exists from its toe on — so the set changes there; without end
        profiles, or with ones that continue every segment, it never does.

        Returns
        -------
        ndarray, shape (k,), k <= 2
        """
        m = self.n_segments
        changes = [float(self.S_sections[k]) for k, end in ((0, self.incoming), (-1, self.outgoing))
                   if end is not None and len(end.mapping) < m]
        return np.array(changes, dtype=float)

    # ------------------------------------------------------------- files
    @classmethod
    def from_slices(cls, path_or_set, curve=None, side="right", longitudinal=None, **options):
        """A parts-mode surface (:class:`~switchsurf.surfaces.parts.PartsSurface`) from a CONTACT
        slices file or a :class:`~switchsurf.surfaces.parts.SliceSet`.

        The surfaces know no files: the reader is the one :mod:`switchsurf.io`
        registers (:mod:`switchsurf.surfaces.readers`, kind ``"slices"``:
        :func:`switchsurf.io.slcs.surface_from_slices`), so ``switchsurf.io``
        (or ``switchsurf``) must have been imported; ``import switchsurf``
        does it.

        Parameters
        ----------
        path_or_set : str, os.PathLike or SliceSet
            A ``.slcs`` file (read with ``side`` applied) or a slice set.
        curve : TrackCurve, optional
            The rail's track curve; default a straight reference line (S = X).
        side : {"right", "left"}
            Rail described by a slices file (ignored for a SliceSet, which knows).
        longitudinal : {None, "not-a-knot", "adaptive", "pchip"}
            The longitudinal scheme (see :class:`~switchsurf.surfaces.parts.PartsSurface`).
        **options
            Passed on to the reader: ``ds``, ``approximate``, ``ends``,
            ``ratio_limit``, ``profile_scale``, ``progress``, ``decimal``.

        Returns
        -------
        PartsSurface

        Raises
        ------
        SurfaceError
            No slices reader is registered (``switchsurf.io`` not imported).
        """
        read = lookup_reader("slices")
        return read(path_or_set, curve=curve, side=side, longitudinal=longitudinal, **options)

    # ------------------------------------------------------------- kernels
    def _kernel(self, seg, t, S, nt, nS, lateral=False):
        """Local derivatives between the sections, shape (Q, nt + 1, nS + 1, 2); ``lateral``: z may
        be left NaN (a tensor patch does)."""
        if self._patch is not None:
            return self._patch.evaluate(seg, t, S, nt, nS, lateral=lateral)
        if self._linear:
            return ev.cardinal_local(self._stack, self._cardinal, seg, t, S, nt, nS)
        return ev.hermite_local(self.longitudinal, self._stack, self.S_sections, seg, t, S, nt, nS)

    def _local(self, seg, t, S, nt, nS):
        """Local derivatives D[q, a, b, c] = ∂^(a+b) p_c/∂t^a ∂S^b, the ends included."""
        return self._with_end_blends(self._kernel, seg, t, S, nt, nS, (self.incoming, self.outgoing))

    def _lateral(self, seg, t, S, nt):
        """y and its t-derivatives (Q, nt + 1): in a blend zone into an end profile without its heights."""
        kernel = functools.partial(self._kernel, lateral=True)
        return self._with_end_blends(kernel, seg, t, S, nt, 0, (self.incoming, self.outgoing), lateral=True)[:, :, 0, 0]

    # ------------------------------------------------------- locate, height
    def _locate(self, S, y):
        """Segment and t at flat (S, y): in closed form between the sections when the surface is a
        :class:`~switchsurf.surfaces.skinning.TensorPatch` (y linear in t, boundary curves
        polynomial in S), by the general search of the base elsewhere (the blend zones and sweeps)."""
        if self._patch is None or not self._closed_form_lookup:
            return super()._locate(S, y)
        lo, hi = float(self.S_sections[0]), float(self.S_sections[-1])
        between = (S >= lo) & (S <= hi)
        if np.all(between):
            return self._patch.locate(S, y)
        seg, t = np.full(S.size, -1), np.full(S.size, np.nan)
        seg[between], t[between] = self._patch.locate(S[between], y[between])
        rest = ~between
        seg[rest], t[rest] = super()._locate(S[rest], y[rest])
        return seg, t

    def _height(self, S, y, gradient):
        """(z, ∂z/∂S, ∂z/∂y) at flat, checked (S, y): between the sections of a tensor patch by its
        closed-form lookup and one evaluation of the jet there, in cache-sized chunks; elsewhere
        by the base's general search."""
        if self._patch is None or not self._closed_form_lookup:
            return super()._height(S, y, gradient)
        lo, hi = float(self.S_sections[0]), float(self.S_sections[-1])
        between = (S >= lo) & (S <= hi)
        if not np.any(between):
            return super()._height(S, y, gradient)
        out = [np.full(S.size, np.nan) for _ in range(3 if gradient else 1)]
        where = np.flatnonzero(between)
        nd = 1 if gradient else 0
        for i in range(0, where.size, self.CHUNK):
            w = where[i : i + self.CHUNK]
            Sw = S[w]
            iS = self._patch.S_intervals(Sw)
            seg, t = self._patch.locate(Sw, y[w], iS)
            ok = seg >= 0
            D = self._patch.evaluate(seg[ok], t[ok], Sw[ok], nd, nd, iS=iS[ok])
            for o, v in zip(out, height_from_jet(ok, D, gradient)):
                o[w] = v
        if not np.all(between):
            rest = np.flatnonzero(~between)
            for o, v in zip(out, super()._height(S[rest], y[rest], gradient)):
                o[rest] = v
        return tuple(out) if gradient else (out[0], None, None)

    #: Whether ``_locate`` and ``_height`` take the closed form between the sections (False: the
    #: base's general search everywhere, the reference the closed form is tested against).
    _closed_form_lookup = True

    # ------------------------------------------------------------ reference
    def literal_point(self, segment, t, S, local=False):
        """The thesis's procedure, literally, per query (slow reference).

        For each query: y_k(t) and z_k(t) on every section; fit the
        longitudinal splines through (S_k, y_k(t)) and (S_k, z_k(t)); evaluate
        them at S; place the result with the track frame (thesis §3.3). Only
        between the first and last section.

        Parameters
        ----------
        segment : int or array_like of int
            Segment number, 0 .. n_segments − 1, from the track-centre side
            (0 is the thesis's segment I).
        t : float or array_like
            Place within the segment, 0 <= t <= 1.
        S : float or array_like
            Track position (m), between the first and last section; segment,
            t and S broadcast together.
        local : bool
            Return the local point (y, z) in the track frame instead of the
            global point.

        Returns
        -------
        ndarray, shape (..., 3), or (..., 2) with ``local=True``
            The global point (m), or (y, z) (m); ``...`` is the broadcast
            shape of segment, t and S.

        Raises
        ------
        DomainError
            A segment out of range, a t outside [0, 1], an S outside
            :attr:`S_range`, or arrays that do not broadcast together.
        """
        from .literal import literal_local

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
