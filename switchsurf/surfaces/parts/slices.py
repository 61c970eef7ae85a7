"""Slice sets: parametric cross-sections with features, the input of parts mode.

A *slice* is a measured or designed rail cross-section at a track position S,
held as an ordered polyline (y, z) — a parametric curve, so vertical and
overhanging faces are fine. *Features* are positions along the slice (in
summed chord length s from its first point) that split it into *parts*;
part p runs from feature p to feature p+1. A part may be absent in some
slices (an "interruption", e.g. the crossing nose before it begins); only
leading or trailing parts can be absent.

Conventions
-----------
CONTACT's (u, y_c, z_c) in mm map to switchsurf's track frame (S, y, z) in
metres as ``S = u/1000``, ``y = -y_c/1000``, ``z = -z_c/1000`` (CONTACT's y
points right and z down; switchsurf's frame is x forward, y left, z up). A
slices file describes a *right* rail. With ``side="left"`` the file is read as
CONTACT reads a left rail, as the mirror image of the right-rail data:
``y = +y_c/1000`` (z unchanged), so the point order — from the track-centre
side outwards — is kept and parts keep their numbers. Parts are numbered from
0 on the track-centre side.

"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

from ...cleaning import check_profile
from ...errors import ProfileError
from ...smoothing import smooth_profile
from ...validate import choice, positive, real

__all__ = ["SliceSet"]

_MIN_PART = 1e-6  # m, shortest part


def _arc_length_at(pts, q):
    """Arc length along the polyline ``pts`` (n, 2) of its nearest point to each of ``q`` (k, 2)."""
    a, d = pts[:-1], np.diff(pts, axis=0)
    L2 = np.maximum(np.sum(d * d, axis=1), 1e-300)
    s0 = np.concatenate([[0.0], np.cumsum(np.sqrt(L2))])[:-1]
    u = np.clip(np.einsum("kni,ni->kn", q[:, None, :] - a[None], d) / L2, 0.0, 1.0)
    dist = np.sum((a[None] + u[..., None] * d[None] - q[:, None, :]) ** 2, axis=-1)
    i = np.argmin(dist, axis=1)
    out = s0[i] + u[np.arange(q.shape[0]), i] * np.sqrt(L2[i])
    out[0], out[-1] = 0.0, s0[-1] + np.sqrt(L2[-1])       # the ends are the slice's ends
    return out


def _section_points(sec, side):
    """A section's nodes as slice points, from the track-centre side, with its breakpoints added.

    Returns the points (m_k, 2) and the arc lengths of the breakpoints, in
    the order of the points.
    """
    y = np.array(sec.y, dtype=float)
    z = np.array(sec.z, dtype=float)
    b = np.asarray(sec.breakpoints, dtype=float)
    tol = 1e-3 * float(np.max(np.diff(y)))
    for bi in b:
        i = int(np.argmin(np.abs(y - bi)))
        if abs(y[i] - bi) <= tol:
            y[i], z[i] = bi, float(sec(bi))
        else:
            i = int(np.searchsorted(y, bi))
            y = np.insert(y, i, bi)
            z = np.insert(z, i, float(sec(bi)))
    idx = np.searchsorted(y, b)
    if side == "right":
        y, z, idx = y[::-1], z[::-1], (y.size - 1 - idx)[::-1]
    pts = np.stack([y, z], axis=1)
    s = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(pts, axis=0).T))])
    return pts, s[idx]


def _smoothed_slice(p, f, lam, where):
    """Slice points ``p`` (m_k, 2) in metres smoothed as CONTACT smooths (λ in mm³), and features ``f``
    (m, from the first point) moved with them: a feature at the raw chord length s lies at the same
    fraction of the same segment, so its new value is the smoothed polyline's chord length there."""
    ys, zs = smooth_profile(p[:, 0] * 1000.0, p[:, 1] * 1000.0, lam, path=where.get("file"))
    q = np.stack([ys, zs], axis=1) / 1000.0
    s_raw = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(p, axis=0).T))])
    s_new = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(q, axis=0).T))])
    g = f.copy()
    inside = f <= s_raw[-1]                                      # NaN compares False: stays NaN
    g[inside] = np.interp(f[inside], s_raw, s_new)
    beyond = f > s_raw[-1]
    g[beyond] = s_new[-1] + (f[beyond] - s_raw[-1])              # still beyond the end (inf stays inf)
    return q, g


@dataclass(frozen=True)
class SliceSet:
    """Slices with features and parts, in switchsurf's track frame (metres).

    Build one with :meth:`from_arrays` (which checks it), :meth:`from_sections`
    or :func:`switchsurf.io.slcs.read_slices`; the fields are stored as given.

    Parameters
    ----------
    S : ndarray, shape (n,)
        Slice positions along the track (m), strictly increasing.
    profiles : tuple of ndarray, each shape (m_k, 2)
        Points (y, z) of each slice in the track frame (m), ordered from the
        track-centre side outwards.
    features : ndarray, shape (n, n_features)
        Feature positions in metres of arc length from each slice's first
        point; NaN where absent. The last present one is already clipped to
        the slice's length.
    side : {"right", "left"}
        The rail described.
    u_intpol : int
        1 interpolate, 2 approximate longitudinally (from the file).
    kinks, accels : tuple of int
        As in the slices file (recorded; parts mode does not use them yet).
    files : tuple of str
        Profile file of each slice (full path), or empty strings.
    path : str or None
        The slices file.
    lines : tuple of int
        Line of each slice's record in the slices file.
    feature_lines : tuple of int
        Line of each slice's feature record.
    repairs : tuple of str
        Every repair applied while reading (also given as warnings).
    plain_ends : (bool, bool)
        The first (last) slice is a plain rail that continues unchanged
        beyond it — the incoming (outgoing) rail of a switch: the parts it
        has meet it with zero slope in S, and the surface is its sweep beyond.
    source : SlicesFile or None
        The raw file contents.
    smooth : float or None
        CONTACT's λ (mm³) the profiles were smoothed with
        (:func:`switchsurf.smoothing.smooth_profile`), None if not smoothed.

    Attributes
    ----------
    n_slices, n_features, n_parts : int
        Number of slices, of features per slice and of parts (features − 1).
    present : ndarray of bool, shape (n, n_parts)
        Part p present in slice k.
    """

    S: np.ndarray
    profiles: tuple
    features: np.ndarray
    side: str = "right"
    u_intpol: int = 1
    kinks: tuple = ()
    accels: tuple = ()
    files: tuple = ()
    path: str | None = None
    lines: tuple = ()
    feature_lines: tuple = ()
    repairs: tuple = ()
    plain_ends: tuple = (False, False)
    source: object = field(default=None, repr=False)
    smooth: float | None = None

    # ---------------------------------------------------------- shape
    @property
    def n_slices(self):
        """Number of slices."""
        return int(self.S.size)

    @property
    def n_features(self):
        """Number of features per slice."""
        return int(self.features.shape[1])

    @property
    def n_parts(self):
        """Number of parts (features − 1)."""
        return self.n_features - 1

    @property
    def present(self):
        """ndarray of bool, shape (n, n_parts): part p present in slice k."""
        f = ~np.isnan(self.features)
        return f[:, :-1] & f[:, 1:]

    def arc_length(self, k):
        """Summed chord length (m) at the points of slice ``k``, shape (m_k,), from 0.

        Parameters
        ----------
        k : int
            Slice number, 0 .. n_slices − 1, in order of S.

        Returns
        -------
        ndarray, shape (m_k,)
            Arc length (m) along the slice's polyline at each of its points,
            0 at the first (track-centre side).
        """
        p = self.profiles[k]
        return np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(p, axis=0).T))])

    def part_lengths(self):
        """ndarray, shape (n, n_parts): arc length of each part (m), NaN where absent.

        Returns
        -------
        ndarray, shape (n, n_parts)
            Length (m) of part p in slice k, the difference of its two
            features; NaN where the part is absent.
        """
        return np.diff(self.features, axis=1)

    # ---------------------------------------------------------- building
    @classmethod
    def from_arrays(cls, S, profiles, features=None, *, side="right", u_intpol=1, path=None,
                    files=(), lines=(), feature_lines=(), repairs=(), source=None, kinks=(), accels=(),
                    plain_ends=(False, False), smooth=None):
        """Build and check a slice set from arrays in the track frame (metres).

        Parameters
        ----------
        S : array_like, shape (n,)
            Slice positions (m), strictly increasing.
        profiles : sequence of array_like, each shape (m_k, 2)
            Points (y, z) in metres, ordered from the track-centre side.
        features : array_like, shape (n, n_features), optional
            Arc-length positions (m) from each slice's first point; NaN or a
            negative value = absent; a last value beyond the slice's length
            means its end. Default: one part over the whole slice.
        side : {"right", "left"}
            The rail described (the points are the same track frame either way).
        u_intpol : int
            1 interpolate, 2 approximate longitudinally (CONTACT's U_INTPOL).
        path : str or None
            The slices file, named in messages; None: arrays from no file,
            whose points are checked here as a reader checks its own.
        files : tuple of str
            Profile file of each slice (full path), or empty strings.
        lines : tuple of int
            Line of each slice's record in the slices file, for messages.
        feature_lines : tuple of int
            Line of each slice's feature record, for messages.
        repairs : tuple of str
            Repairs applied while reading, recorded.
        source : SlicesFile or None
            The raw file contents, recorded.
        kinks, accels : tuple of int
            As in the slices file (recorded; parts mode does not use them yet).
        plain_ends : (bool, bool)
            The first (last) slice is a plain rail that continues unchanged
            beyond it (the incoming, outgoing rail).
        smooth : float, optional
            Smooth every slice's profile as CONTACT does (``ismooth = 0``)
            with this λ in mm³ (CONTACT's ``SMOOTH``; its test bank uses 0.1
            for measured rails): :func:`switchsurf.smoothing.smooth_profile`
            on the points in mm, after they are checked. The features are
            moved with the points: a feature at chord length s of the given
            points lies at the same place on the same segment of the
            smoothed ones. None (default) or 0 keeps the points.

        Returns
        -------
        SliceSet
            The checked set, the last present feature of each slice clipped
            to its length, negative features made NaN (absent); ``smooth``
            recorded.

        Raises
        ------
        ProfileError
            Positions not increasing, features out of order, absent in the
            middle, beyond the end, fewer than two present, or a part shorter
            than 1 µm; ``smooth`` negative or not a number.
        """
        S = real(S, "S", error=ProfileError, file=path)
        if smooth is not None:
            smooth = positive(smooth, "smooth", zero=True, unit="mm³", error=ProfileError, example="0.1",
                              file=path)
        choice(side, "side", ("right", "left"), error=ProfileError, file=path)
        if S.ndim != 1:
            raise ProfileError(f"S must be one-dimensional, got shape {S.shape}", file=path,
                               fix="give one position per slice")
        profiles = tuple(real(p, f"profile {k}", error=ProfileError, file=path, allow_nan=True, allow_inf=True)
                         for k, p in enumerate(profiles))
        n = S.size
        if len(profiles) != n:
            raise ProfileError(f"{n} slice positions but {len(profiles)} profiles", file=path)
        dS = np.diff(S)
        if np.any(~(dS > 0)):
            k = int(np.argmax(~(dS > 0))) + 1
            raise ProfileError(f"slice positions must increase strictly; S = {S[k]:.6g} m does not exceed "
                               f"{S[k - 1]:.6g} m", file=path, section=k, S=float(S[k]),
                               line=lines[k] if k < len(lines) else None,
                               fix="sort the slices and remove duplicates")
        if features is None:
            features = np.tile([0.0, np.inf], (n, 1))
        F = real(features, "features", error=ProfileError, file=path, allow_nan=True, allow_inf=True).copy()
        if F.ndim != 2 or F.shape[0] != n or F.shape[1] < 2:
            raise ProfileError(f"features must have shape (n_slices, >= 2), got {F.shape}", file=path)
        F[F < 0] = np.nan
        for k in range(n):
            where = dict(file=path, section=k, S=float(S[k]),
                         line=feature_lines[k] if k < len(feature_lines) else None)
            p = profiles[k]
            if p.ndim != 2 or p.shape[1] != 2 or p.shape[0] < 4:
                raise ProfileError(f"profile must have shape (>= 4, 2), got {p.shape}", **where)
            if path is None:
                # arrays from no file: the readers' checks, in CONTACT's frame (mm); a reader has run them
                # on its points already, naming their file and line
                sy = -1.0 if side == "right" else 1.0
                check_profile(sy * p[:, 0] * 1000.0, -p[:, 1] * 1000.0, section=k,
                              unit_fix="give the points in metres (y, z)")
            if smooth:
                p, F[k] = _smoothed_slice(p, F[k], smooth, dict(file=files[k] if k < len(files) and files[k]
                                                                 else path))
                profiles = profiles[:k] + (p,) + profiles[k + 1:]
            L = float(np.sum(np.hypot(*np.diff(p, axis=0).T)))
            act = np.flatnonzero(~np.isnan(F[k]))
            if act.size < 2:
                raise ProfileError(f"{act.size} feature(s) present; a slice needs at least two (one part)",
                                   fix="give the start and end of at least one part", **where)
            if act[-1] - act[0] + 1 != act.size:
                gap = int(act[np.argmax(np.diff(act) > 1)] + 1)
                raise ProfileError(f"feature {gap} is absent between present ones; only leading or "
                                   "trailing parts may be absent", fix="split the set, or give the feature",
                                   **where)
            F[k, act[-1]] = min(F[k, act[-1]], L)
            fa = F[k, act]
            if np.any(fa[:-1] > L):
                f = int(act[np.argmax(fa[:-1] > L)])
                raise ProfileError(f"feature {f} at s = {fa[np.argmax(fa[:-1] > L)] * 1000:.4g} mm lies beyond the "
                                   f"slice's end at s = {L * 1000:.4g} mm", **where)
            df = np.diff(fa)
            if np.any(df <= 0):
                f = int(act[np.argmax(df <= 0)])
                raise ProfileError(f"feature positions must increase; feature {f + 1} "
                                   f"(s = {fa[np.argmax(df <= 0) + 1] * 1000:.6g} mm) does not exceed feature {f} "
                                   f"(s = {fa[np.argmax(df <= 0)] * 1000:.6g} mm)", **where)
            if np.any(df < _MIN_PART):
                f = int(act[np.argmax(df < _MIN_PART)])
                raise ProfileError(f"part {f} is {df.min() * 1e6:.3g} µm long, too short to spline",
                                   fix="merge it with a neighbour by removing a feature", **where)
        return cls(S=S, profiles=profiles, features=F, side=side, u_intpol=u_intpol, kinks=tuple(kinks),
                   plain_ends=tuple(bool(b) for b in plain_ends), smooth=smooth or None,
                   accels=tuple(accels), files=tuple(files), path=path, lines=tuple(lines),
                   feature_lines=tuple(feature_lines), repairs=tuple(repairs), source=source)

    @classmethod
    def from_sections(cls, sections, incoming=None, outgoing=None, *, incoming_segments=None,
                      outgoing_segments=None, smooth=None):
        """The slice set of thesis-mode profile sections, with features at their breakpoints.

        This is how a thesis data set (e.g. ``switchsurf.demo.load()``) enters
        parts mode: each :class:`~switchsurf.profile.ProfileSection` becomes a
        slice at its S whose points are the section's nodes (y, z), and whose
        features are the section's z'' breakpoints ``b_0 < … < b_m`` (both
        ends included), so that part p of the slice is segment p of the
        section.

        Parameters
        ----------
        sections : sequence of ProfileSection
            All on the same track curve (``curve`` all ``"right"``, all
            ``"left"``, or all None) and with the same number of segments m;
            used in order of S.
        incoming, outgoing : ProfileSection, optional
            The plain-rail profiles before the first and after the last
            section (the incoming and outgoing rail): they become plain end
            slices (``plain_ends``) with features only at the parts they
            continue.
        incoming_segments, outgoing_segments : sequence of int or dict, optional
            Which section segment each segment of the incoming (outgoing)
            profile continues; default: found from the geometry
            (:func:`~switchsurf.segments.continuing_segments`). Only with the
            profile.
        smooth : float, optional
            CONTACT's λ (mm³) to smooth every slice with, as
            :meth:`from_arrays`; None (default) keeps the nodes.

        Returns
        -------
        SliceSet
            n = len(sections) slices, ``n_features = m + 1``, ``side`` the
            sections' curve (``"left"`` for ``curve=None``).

        Raises
        ------
        ProfileError
            No sections, or sections of different curves.
        ProfileError
            An end profile that is not a ProfileSection, is not before the
            first (after the last) section or is of another curve, or
            ``*_segments`` given without it.
        SegmentationError
            Sections with different numbers of segments (naming every one),
            or an end profile whose segments continue none of the sections'
            in order.

        Notes
        -----
        **Numbering.** Both modes number from the track-centre (gauge) side:
        a right-rail section's segment 0 is its highest-y interval
        [b_{m−1}, b_m] (:meth:`ProfileSection.segment_ends`), and a slice's
        points run from the track-centre side outward. So for a right rail
        the points are the nodes in *decreasing* y and the features are the
        arc lengths of ``b_m, b_{m−1}, …, b_0``; for a left rail (or
        ``curve=None``) the nodes in increasing y and ``b_0, …, b_m``. Part p
        then runs from ``segment_ends(p)[0]`` to ``segment_ends(p)[1]``.

        **Breakpoints as points.** A breakpoint generally falls between two
        nodes; it is added as a point (b_i, z_k(b_i)) on the section's own
        spline so that the feature sits exactly at y = b_i on the slice
        (arc length of a polyline point). A node closer to it than 1e-3 of
        the section's largest node spacing — the merging rule of
        :func:`read_slices` — is replaced by it instead, so no near-duplicate
        points appear. The other nodes are kept as they are, so for an
        interpolating spline kind every point lies on the section's spline
        z_k(y); for ``spline="smoothing"``, which does not pass through its
        nodes, only the breakpoints do.

        **The two modes.** ``PartsSurface(SliceSet.from_sections(sections),
        curve)`` and ``SwitchSurface(curve, sections)`` both pass through the
        sections but connect different points between them; the module
        docstring of :mod:`switchsurf.surfaces.parts.surface` ("Thesis data in parts mode")
        states how far apart they are on the demo switch.

        Examples
        --------
        >>> from switchsurf import demo
        >>> from switchsurf.surfaces.parts import PartsSurface
        >>> track, sections = demo.load()
        >>> surf = PartsSurface(SliceSet.from_sections(sections), track.right)
        >>> surf.n_segments
        3
        """
        from ...profile import ProfileSection, check_end_profile
        from ...segments import check_segment_counts, continuing_segments

        sections = sorted(sections, key=lambda s: float(s.S))
        if not sections:
            raise ProfileError("no sections given", fix="pass the sections read from a profile file")
        if not all(isinstance(s, ProfileSection) for s in sections):
            raise ProfileError("from_sections takes ProfileSection objects",
                               fix="use SliceSet.from_arrays for raw points")
        curves = {s.curve for s in sections}
        if len(curves) > 1:
            raise ProfileError(f"sections of different track curves {sorted(map(str, curves))}; a slice set "
                               "describes one rail", fix="pass the sections of one curve")
        curve = curves.pop()
        m = check_segment_counts(sections)
        side = "right" if curve == "right" else "left"
        ends = []
        for which, prof, given, near in (("incoming", incoming, incoming_segments, sections[0]),
                                          ("outgoing", outgoing, outgoing_segments, sections[-1])):
            present = check_end_profile(prof, which, sections, given, error=ProfileError)
            ends.append((prof, continuing_segments(prof, near, given, what=which)) if present else None)
        S, profiles, features = [], [], []
        rows = [(ends[0][0], ends[0][1])] if ends[0] else []
        rows += [(sec, tuple(range(m))) for sec in sections]
        rows += [(ends[1][0], ends[1][1])] if ends[1] else []
        for sec, parts in rows:
            pts, s_b = _section_points(sec, side)
            f = np.full(m + 1, np.nan)              # feature p starts part p (numbered from the track centre)
            f[parts[0]:parts[-1] + 2] = s_b
            S.append(float(sec.S))
            profiles.append(pts)
            features.append(f)
        return cls.from_arrays(S, profiles, np.array(features), side=side,
                               plain_ends=(ends[0] is not None, ends[1] is not None), smooth=smooth)

    def segmented(self, pattern=(-1, 1, -1), *, min_turn=None, force=False):
        """A new set whose features split every slice by a curvature-sign pattern.

        For measured slices that come without feature positions: on each
        slice, :func:`switchsurf.pattern.segment_by_pattern` fits the parts
        the pattern asks for — in point order, from the track-centre side, as
        parts are numbered — to the tangent angle of its points, noise and
        vertical faces included, and the segment ends become the features.
        Every slice gets every part; features already there are replaced.

        Parameters
        ----------
        pattern : sequence of {-1, +1}
            Sign of the curvature on each part (z'' as for a graph z(y): −1 a
            crown, +1 a valley); default the thesis's (−1, +1, −1).
        min_turn : float, optional
            Least turn of the tangent (rad) that supports a part (default
            :data:`switchsurf.pattern.DEFAULT_MIN_TURN`).
        force : bool
            Keep fits the data do not support.

        Returns
        -------
        SliceSet
            A copy with the new features, ``len(pattern) + 1`` per slice.

        Raises
        ------
        SegmentationError
            Naming the slice, its S and the part whose data turn too little,
            and the slice's profile file (or the slices file and the slice's
            line in it).
        """
        from ...pattern import DEFAULT_MIN_TURN, segment_by_pattern

        features = []
        for k, pts in enumerate(self.profiles):
            if k < len(self.files) and self.files[k]:
                where = dict(file=self.files[k])          # the slice's own profile file
            else:
                where = dict(file=self.path, line=self.lines[k] if k < len(self.lines) else None)
            fit = segment_by_pattern(pts[:, 0], pts[:, 1], pattern,
                                     min_turn=DEFAULT_MIN_TURN if min_turn is None else min_turn, force=force,
                                     where=dict(where, section=k, S=float(self.S[k])))
            features.append(_arc_length_at(pts, np.stack([fit.breakpoints_y, fit.breakpoints_z], axis=1)))
        return replace(self, features=np.array(features), feature_lines=())

    def subset(self, indices):
        """A new set with the slices ``indices`` (increasing), features and all.

        Parameters
        ----------
        indices : array_like of int
            Slice numbers to keep, increasing.

        Returns
        -------
        SliceSet
            The chosen slices with their features, files and lines; a plain
            end stays plain only when its slice is kept.
        """
        idx = np.asarray(indices)
        pick = lambda seq: tuple(seq[i] for i in idx) if len(seq) else ()  # noqa: E731
        plain = (self.plain_ends[0] and idx[0] == 0, self.plain_ends[1] and idx[-1] == self.n_slices - 1)
        return replace(self, S=self.S[idx], profiles=pick(self.profiles), features=self.features[idx],
                       files=pick(self.files), lines=pick(self.lines), feature_lines=pick(self.feature_lines),
                       plain_ends=tuple(bool(b) for b in plain))

    def moved(self, S):
        """A new set with the same slices placed at positions ``S`` (m), shape (n,).

        Parameters
        ----------
        S : array_like, shape (n,)
            New slice positions (m), strictly increasing, one per slice.

        Returns
        -------
        SliceSet
            The same profiles and features at ``S``, checked again
            (:meth:`from_arrays`).

        Raises
        ------
        ProfileError
            ``S`` not increasing strictly, or not one position per slice.
        """
        S = np.asarray(S, dtype=float)
        moved = SliceSet.from_arrays(S, self.profiles, self.features, side=self.side, u_intpol=self.u_intpol,
                                     path=self.path, files=self.files, kinks=self.kinks, accels=self.accels,
                                     plain_ends=self.plain_ends)
        return replace(moved, smooth=self.smooth)          # the profiles are smoothed already

    # ---------------------------------------------------------- CONTACT frame
    def contact_points(self, k):
        """Points of slice ``k`` in CONTACT's frame: (y_c, z_c) in mm, shape (m_k, 2).

        Parameters
        ----------
        k : int
            Slice number, 0 .. n_slices − 1.

        Returns
        -------
        ndarray, shape (m_k, 2)
            (y_c, z_c) in mm: y_c = −1000·y for a right rail (+1000·y for a
            left one), z_c = −1000·z.
        """
        p = self.profiles[k]
        sy = -1.0 if self.side == "right" else 1.0
        return np.stack([sy * p[:, 0] * 1000.0, -p[:, 1] * 1000.0], axis=1)
