"""Profile sections: a spline z(y) through measured nodes at one S (thesis ch. 2.3–2.5).

A section is a cross-section of the rail (or of blade and stock rail
together) in the yz-plane of one track curve's frame at arc length S:
x forward, z up, y to the LEFT. The thesis fits a spline z(y) through its
nodes, y independent and strictly increasing (ch. 2.3), and divides it into
segments at the sign changes of z'' (ch. 2.5; see :mod:`switchsurf.segments`),
or by another rule of :mod:`switchsurf.rules`.

Spline kinds (``spline=``, the names of :mod:`switchsurf.splines`)
------------------------------------------------------------------
=================  ==========  =========  =============  =================
kind               continuity  overshoot  through nodes  fewest nodes
=================  ==========  =========  =============  =================
``cubic``          C²          yes        yes            4
``cubic-natural``  C²          yes        yes            3
``cubic-clamped``  C²          yes        yes            3
``akima``          C¹          small      yes            3
``makima``         C¹          small      yes            3
``pchip``          C¹          none       yes            2
``linear``         C⁰          none       yes            2
``smoothing``      C²          yes        no             5
=================  ==========  =========  =============  =================

``cubic`` (not-a-knot ends) is the default and the most accurate for smooth
data; the C¹ kinds have a z'' that jumps at nodes (sign changes can sit on
a node); ``linear`` has z'' = 0 and cannot be segmented by curvature;
``smoothing`` trades passing through the nodes for suppressing noise, with
``lam`` in m³ (it weighs ∫z''² dy, in 1/m, against squared residuals, in m²);
``lam=None`` chooses it by generalised cross-validation (:func:`gcv_lam`),
and the chosen value is kept in ``sec.lam``. A kind with options is a
:class:`ProfileSpline` (``ProfileSpline("smoothing", lam=1e-9)``); the
keywords ``lam=`` and ``end_slopes=`` of :class:`ProfileSection` are
shorthands for it.

Segmentation
------------
A section is divided once, when it is made, by its rule
(``segmentation=``, :mod:`switchsurf.rules`). A rule that cannot divide it
(the sign rule on a ``linear`` spline, the pattern rule on data that do not
show the pattern) leaves the section usable as a spline: its
:class:`~switchsurf.errors.SegmentationError` is kept and raised whenever
the segments are asked for (``sec.breakpoints``,
:meth:`ProfileSection.check_segmentation`).

Segment numbering
-----------------
Segments are numbered from the track-centre (gauge) side outward, the order
in which CONTACT lists profile points, and shown as I, II, III. For a
*right*-rail section the track centre lies at +y, so segment 0 is the
highest-y interval [b_{m−1}, b_m] and runs from y_start = b_m (t = 0, gauge
side) to y_end = b_{m−1}. For a *left*-rail section, or ``curve=None``,
segment 0 is [b_0, b_1], from y_start = b_0. The ``breakpoints`` array itself
always increases in y. The surface places a node of parameter t in segment j
at y = (1 − t)·y_start + t·y_end (thesis ch. 3.3).
"""

from __future__ import annotations

import dataclasses
import numbers

import numpy as np

from .errors import DomainError, ProfileError, SegmentationError, SwitchSurfError
from .validate import choice, positive, real, real_scalar
from .segments import segment_name
from .pattern import profile_points, readonly
from .rules import SEGMENTATIONS, SHORTHANDS, Breakpoints, Pattern, rule_from
from .splines import MIN_NODES, SPLINE_KINDS, gcv_lam, make_spline

__all__ = ["ProfileSection", "ProfileSpline", "CURVES", "SEGMENTATIONS", "SHORTHAND_OPTIONS", "gcv_lam",
           "check_end_profile"]

#: Track curves a section may belong to.
CURVES = ("left", "right")

#: The keyword shorthands :class:`ProfileSection` accepts: the spline's options, then the rules'.
SHORTHAND_OPTIONS = ("lam", "end_slopes") + tuple(k for keys in SHORTHANDS.values() for k in keys)

_LAM_FIX = "give a finite lam >= 0 (in m³), or lam=None to choose it by generalised cross-validation"


def _source_where(source):
    """``file`` and ``line`` of a section's ``source`` (``"path:line"``, or just a path), for messages."""
    if source is None:
        return {}
    text = str(source)
    file, colon, line = text.rpartition(":")
    if colon and file and line.isdigit():
        return dict(file=file, line=int(line))
    return dict(file=text)


def _undercut(y, z, i):
    """What and fix of nodes whose y goes back after node i (y increasing before): out of order, or
    an undercut or overhanging face, which thesis mode cannot take (z must be a function of y)."""
    j = i + 1
    while j + 1 < y.size and y[j + 1] < y[j]:
        j += 1
    run = f" and y keeps decreasing to node {j} (y = {1000 * y[j]:.6g} mm)" if j > i + 1 else ""
    ym = 0.5 * (y[i] + y[j])
    side = np.sign(y - ym)
    meets = int(np.count_nonzero(side[1:] != side[:-1]))
    at = f" (the vertical line y = {1000 * ym:.6g} mm meets the profile {meets} times)" if meets > 1 else ""
    what = (f"y is not increasing: node {i + 1} (y = {1000 * y[i + 1]:.6g} mm, z = {1000 * z[i + 1]:.6g} mm) "
            f"comes after node {i} (y = {1000 * y[i]:.6g} mm, z = {1000 * z[i]:.6g} mm){run} — nodes out of "
            f"order, or an undercut or overhanging face{at}, which a thesis-mode section, a graph z(y), "
            "cannot follow")
    fix = ("an undercut or overhanging profile needs parts mode, whose sections are parametric curves "
           "(switchsurf.SliceSet.from_arrays(S, profiles) or read_slices, then PartsSurface; its height is "
           "the top of the section); nodes out of order: sort the nodes by y")
    return what, fix


def _located(where, make, *args, **kwargs):
    """``make(*args, **kwargs)``, an error it raises without a place given the section's ``where``."""
    try:
        return make(*args, **kwargs)
    except SwitchSurfError as exc:
        if exc.file is None and exc.section is None and exc.S is None:
            raise type(exc)(exc.what, fix=exc.fix, **where) from None
        raise


@dataclasses.dataclass(frozen=True)
class ProfileSpline:
    """A spline kind for z(y) with the options of that kind.

    Parameters
    ----------
    kind : str
        One of :data:`switchsurf.splines.SPLINE_KINDS`; see the module
        docstring for the trade-offs (which kinds overshoot, which have no
        z'' to segment by).
    lam : float, optional
        Smoothing parameter of ``"smoothing"`` (m³, >= 0); ``None`` chooses
        it by generalised cross-validation when a section is made.
    end_slopes : (float, float), optional
        End slopes dz/dy of ``"cubic-clamped"`` (default 0, 0).

    Raises
    ------
    ProfileError
        An unknown kind; ``lam`` or ``end_slopes`` given to a kind that does
        not use them, ``lam`` not a finite number >= 0, ``end_slopes`` not
        two real numbers.
    """

    kind: str = "cubic"
    lam: float | None = None
    end_slopes: tuple | None = None

    def __post_init__(self):
        choice(self.kind, "profile spline kind", SPLINE_KINDS, error=ProfileError)
        if self.lam is not None:
            if self.kind != "smoothing":
                raise ProfileError(f"lam = {self.lam!r} applies only to spline='smoothing', not {self.kind!r}",
                                   fix="drop lam or choose spline='smoothing'")
            try:
                lam = positive(self.lam, "lam", zero=True, unit="m³", error=ProfileError, fix=_LAM_FIX)
            except ProfileError as exc:
                raise ProfileError(f"smoothing parameter lam = {self.lam!r} is out of range: {exc.what}",
                                   fix=_LAM_FIX) from None
            object.__setattr__(self, "lam", lam)
        if self.end_slopes is not None:
            if self.kind != "cubic-clamped":
                raise ProfileError(f"end_slopes apply only to spline='cubic-clamped', not {self.kind!r}",
                                   fix="drop end_slopes or choose spline='cubic-clamped'")
            slopes = real(self.end_slopes, "end_slopes", error=ProfileError, unit="")
            if slopes.shape != (2,):
                raise ProfileError(f"end_slopes must be two slopes dz/dy (start, end), got shape {slopes.shape}",
                                   fix="give end_slopes=(dz/dy at y[0], dz/dy at y[-1])")
            object.__setattr__(self, "end_slopes", tuple(slopes.tolist()))


def _spline_from(spline, lam=None, end_slopes=None):
    """The :class:`ProfileSpline` that ``spline=`` and the shorthands ``lam=``, ``end_slopes=`` name."""
    if isinstance(spline, ProfileSpline):
        given = [k for k, v in (("lam", lam), ("end_slopes", end_slopes)) if v is not None]
        if given:
            raise ProfileError(f"{', '.join(given)} given beside {spline!r}",
                               fix="give the spline's options to the ProfileSpline itself")
        return spline
    return ProfileSpline(spline, lam=lam, end_slopes=end_slopes)


class ProfileSection:
    """A cross-section z(y) at track position S, with its segments: a callable spline.

    ``sec(y, nu=0)`` evaluates z(y) or a derivative (:meth:`evaluate`);
    ``sec.y`` and ``sec.z`` are the nodes, plain read-only arrays.

    Parameters
    ----------
    S : float
        Arc length of the section along its track curve (m).
    y, z : array_like, shape (n,)
        Nodes in the track curve's frame (m); y strictly increasing (y to the
        left, z up).
    spline : str or ProfileSpline
        Kind of z(y) (see the module docstring for the trade-offs), or a
        :class:`ProfileSpline` holding a kind with its options.
    curve : {"left", "right"}, optional
        Track curve the section belongs to. Decides the segment numbering
        (from the gauge side outward; see the module docstring).
    segmentation : {"sign", "pattern"} or rule
        How the segments are found, a rule of :mod:`switchsurf.rules`:
        :class:`~switchsurf.rules.CurvatureSign` (``"sign"``, the default)
        divides at the sign changes of z'', the thesis's rule;
        :class:`~switchsurf.rules.Pattern` (``"pattern"``) fits a prescribed
        sign pattern to the tangent angle of the nodes — for measured
        profiles, whose noise makes z'' change sign at almost every node;
        :class:`~switchsurf.rules.Breakpoints` takes them as given.
    label : int or str, optional
        Name of the section in messages (the section id of a file).
    source : str, optional
        Where the section came from, e.g. ``"file.csv:12"``, for messages:
        they name the file and, after a final ``:``, the line.
    **shorthand
        Keyword shorthands, converted to the objects above (and refused with
        a :class:`ProfileError` for any other name):

        - ``lam=``, ``end_slopes=``: ``spline=ProfileSpline(spline, lam=...,
          end_slopes=...)``;
        - ``min_width=``, ``curvature_threshold=`` (with ``"sign"``):
          ``CurvatureSign(threshold=curvature_threshold, min_width=...)``;
        - ``pattern=``, ``min_turn=``, ``force=`` (with ``"pattern"``):
          ``Pattern(signs=pattern, min_turn=..., force=...)``;
        - ``breakpoints=``: ``Breakpoints(breakpoints)``, interior
          breakpoints or the full array with ``y[0]`` and ``y[-1]``.

        ``None`` means not given.

    Attributes
    ----------
    S : float
    y : ndarray, shape (n,)
        Read-only node abscissae (m).
    z : ndarray, shape (n,)
        Read-only node heights (m).
    spline : str
        The kind.
    spline_choice : ProfileSpline
        The kind with its options (``lam`` as chosen).
    lam, end_slopes
        Options of the kind (``lam`` as chosen by cross-validation when not
        given); ``None`` for the kinds that have none.
    curve, label, source
    rule : CurvatureSign, Pattern or Breakpoints
        The segmentation rule; ``segmentation_rule`` is its name.
    pp : scipy.interpolate.PPoly
        z(y); ``pp(y, nu)`` evaluates derivatives, extrapolating.
    segmentation : Segmentation
        The rule's outcome; reading it (or ``breakpoints``, ``n_segments``,
        the segment methods) raises the rule's :class:`SegmentationError`
        when it could not divide the section.
    breakpoints : ndarray, shape (m + 1,)
        Increasing in y (m), ``b_0 = y[0]``, ``b_m = y[-1]``.
    n_segments : int
        m.

    Raises
    ------
    ProfileError
        Unsorted or duplicate y, too few nodes for the kind, NaN or infinity,
        mismatched lengths, unknown kind, curve or shorthand, ``lam`` out of
        range or given to a kind that does not use it, bad breakpoints or
        thresholds, options of one rule given with another. The message
        names the section and S, and the file and line of ``source``.
    SegmentationError
        ``segmentation="pattern"`` with a pattern that is empty, holds values
        other than +1 and -1 or does not alternate, or a bad ``min_turn`` or
        ``force``. (A rule that cannot divide the section does not stop its
        construction; see ``segmentation``.)

    Notes
    -----
    Sections do not change after construction; :meth:`replace`,
    :meth:`with_spline` and :meth:`segmented` return new ones.
    """

    def __init__(self, S, y, z, spline="cubic", *, curve=None, segmentation="sign", label=None, source=None,
                 **shorthand):
        self.label = label
        self.source = source
        where = dict(_source_where(source), section=label, S=None)
        S = real_scalar(S, "S", error=ProfileError, fix="give the section's arc length in m", **where)
        self.S = S
        where["S"] = S
        self._where = where
        unknown = sorted(set(shorthand) - set(SHORTHAND_OPTIONS))
        if unknown:
            raise ProfileError(f"unknown option {unknown[0]}= of a profile section", **where,
                               fix="the shorthands are " + ", ".join(k + "=" for k in SHORTHAND_OPTIONS))
        spline_choice = _located(where, _spline_from, spline, shorthand.pop("lam", None),
                                 shorthand.pop("end_slopes", None))
        rule = _located(where, rule_from, segmentation, **shorthand)
        kind = spline_choice.kind
        self.spline = kind
        if curve is not None and curve not in CURVES:
            raise ProfileError(f"curve must be 'left', 'right' or None, not {curve!r}", **where,
                               fix="name the track curve (rail) the section belongs to")
        self.curve = curve
        # real numbers (no bool, str, complex); profile_points says which node is not finite
        y = real(y, "y", error=ProfileError, allow_nan=True, allow_inf=True, **where)
        z = real(z, "z", error=ProfileError, allow_nan=True, allow_inf=True, **where)
        y, z = profile_points(y, z, where, noun="node")
        self._check_nodes(y, z, kind)
        self.y = readonly(y)
        self.z = readonly(z)
        if kind == "smoothing" and spline_choice.lam is None:
            spline_choice = dataclasses.replace(spline_choice, lam=gcv_lam(y, z))
        self.spline_choice = spline_choice
        self.lam = spline_choice.lam
        self.end_slopes = spline_choice.end_slopes
        error = lambda *a, **k: ProfileError(*a, **where, **k)  # noqa: E731
        self.pp = make_spline(y, z, kind, lam=self.lam, end_slopes=self.end_slopes, error=error)
        self.rule = rule
        try:
            self._outcome = rule.segment(self)
        except SegmentationError as exc:      # the section stays a spline; its segments are refused
            self._outcome = exc

    # -- construction helpers -------------------------------------------------

    def _check_nodes(self, y, z, kind):
        """Refuse too few nodes for the kind, and y that does not increase strictly."""
        if y.size < MIN_NODES[kind]:
            raise ProfileError(
                f"{y.size} nodes are too few for a {kind!r} spline, which needs at least "
                f"{MIN_NODES[kind]}", **self._where,
                fix="measure more points or choose a kind that needs fewer, such as 'pchip' or 'linear'")
        dy = np.diff(y)
        if np.any(dy <= 0):
            i = int(np.argmax(dy <= 0))
            if dy[i] == 0:
                what = f"duplicate y = {1000 * y[i]:.6g} mm at nodes {i} and {i + 1}"
                fix = "remove the duplicate node (y must be strictly increasing)"
            elif np.all(dy < 0):
                what = (f"y decreases from node 0 (y = {1000 * y[0]:.6g} mm) to node {y.size - 1} "
                        f"(y = {1000 * y[-1]:.6g} mm): y is not increasing")
                fix = "reverse the nodes (a profile measured in the other direction must be reversed)"
            else:
                what, fix = _undercut(y, z, i)
            raise ProfileError(what, **self._where, fix=fix)

    @property
    def where(self):
        """Where this section is, for messages: ``file``, ``line`` (of ``source``), ``section``, ``S``; a new dict."""
        return dict(self._where)

    def replace(self, **changes):
        """A new section with some constructor arguments changed.

        Parameters
        ----------
        **changes
            ``S``, ``y``, ``z``, ``spline``, ``curve``, ``segmentation``,
            ``label``, ``source`` or a shorthand; the rest are taken from
            this section. A new ``spline`` kind drops the options of the old
            one (``lam``, ``end_slopes``); a new ``segmentation`` drops the
            old rule's options; a shorthand alone changes that option of the
            present rule (``sec.replace(force=True)`` on a pattern section),
            and ``breakpoints=`` replaces the rule.

        Returns
        -------
        ProfileSection

        Raises
        ------
        ProfileError, SegmentationError
            As the constructor.
        """
        changes = dict(changes)
        args = dict(S=self.S, y=self.y, z=self.z, spline=self.spline_choice, curve=self.curve,
                    segmentation=self.rule, label=self.label, source=self.source)
        spline_keys = [k for k in ("lam", "end_slopes") if k in changes]
        if "spline" in changes or spline_keys:
            kind = changes.pop("spline", self.spline)
            args["spline"] = kind
            if not isinstance(kind, ProfileSpline):
                # Kind-specific options carry over only to the same kind.
                old = dataclasses.asdict(self.spline_choice)
                args.update({k: old[k] for k, uses in (("lam", "smoothing"), ("end_slopes", "cubic-clamped"))
                             if kind == uses})
            args.update({k: changes.pop(k) for k in spline_keys})
        rule_keys = [k for k in changes if k in SHORTHAND_OPTIONS]
        if "segmentation" in changes:
            args["segmentation"] = changes.pop("segmentation")
        elif rule_keys:
            keep = "breakpoints" not in changes and not isinstance(self.rule, Breakpoints)
            args.update(self.rule.shorthand() if keep else dict(segmentation="sign"))
        args.update({k: changes.pop(k) for k in rule_keys})
        args.update(changes)
        return ProfileSection(**args)

    def with_spline(self, kind, **options):
        """The same nodes with another spline kind (and its options): ``replace(spline=kind, **options)``.

        Parameters
        ----------
        kind : str or ProfileSpline
            One of :data:`~switchsurf.splines.SPLINE_KINDS`, or a
            :class:`ProfileSpline` that carries its options.
        **options
            ``lam`` (m³) for ``"smoothing"``, ``end_slopes`` (dz/dy at both
            ends) for ``"cubic-clamped"``, or any other argument of
            :meth:`replace`.

        Returns
        -------
        ProfileSection
            A new section; this one does not change.

        Raises
        ------
        ProfileError, SegmentationError
            As the constructor: an unknown kind, options the kind does not use,
            or too few nodes for it.
        """
        return self.replace(spline=kind, **options)

    def segmented(self, segmentation, **shorthand):
        """The same section divided by another rule.

        Parameters
        ----------
        segmentation : {"sign", "pattern"} or rule
            As for the constructor.
        **shorthand
            The rule's shorthands (``pattern=``, ``min_width=``, ...).

        Returns
        -------
        ProfileSection
            A new section; this one does not change.

        Raises
        ------
        ProfileError, SegmentationError
            Bad options of the rule, as the constructor. (A rule that cannot
            divide the section is the new section's outcome, raised when its
            segments are asked for.)
        """
        return self.replace(segmentation=segmentation, **shorthand)

    # -- evaluation --------------------------------------------------------------

    def __call__(self, y, nu=0, *, extrapolate=False):
        """z(y) or its nu-th derivative (m, 1/m, ...): :meth:`evaluate`.

        Parameters
        ----------
        y : array_like, shape (...)
            Lateral positions (m).
        nu : {0, 1, 2, 3}
            Derivative order.
        extrapolate : bool
            Continue the end polynomials outside [y[0], y[-1]].

        Returns
        -------
        ndarray, shape (...)
            As :meth:`evaluate`.

        Raises
        ------
        ProfileError, DomainError
            As :meth:`evaluate`.
        """
        return self.evaluate(y, nu, extrapolate=extrapolate)

    def evaluate(self, y, nu=0, *, extrapolate=False):
        """Height z (m), or its nu-th derivative, at lateral position y; ``sec(y, nu)`` for short.

        Parameters
        ----------
        y : array_like, shape (...)
            Lateral positions (m).
        nu : {0, 1, 2, 3}
            Derivative order: z, dz/dy, d²z/dy² (1/m), d³z/dy³ (1/m²). The C¹
            kinds have z'' and z''' only piecewise (one-sided at nodes);
            ``linear`` allows nu <= 1.
        extrapolate : bool
            Continue the end polynomials outside [y[0], y[-1]] instead of
            raising :class:`DomainError`.

        Returns
        -------
        ndarray, shape (...)
            z (m) or its derivative at each y.

        Raises
        ------
        ProfileError
            ``nu`` not 0 to 3, or above 1 for a ``linear`` section.
        DomainError
            A y outside the nodes' range, unless ``extrapolate``.
        """
        if nu not in (0, 1, 2, 3):
            raise ProfileError(f"derivative order nu = {nu!r} must be 0, 1, 2 or 3", **self._where)
        if self.spline == "linear" and nu > 1:
            raise ProfileError("a 'linear' profile has no second or third derivative", **self._where,
                               fix="choose a curved spline kind such as 'cubic' or 'pchip'")
        y = np.asarray(y, dtype=float)
        if not extrapolate:
            span = self.y[-1] - self.y[0]
            tol = 1e-12 * max(span, 1.0)
            out = (y < self.y[0] - tol) | (y > self.y[-1] + tol)
            if np.any(out):
                bad = y[out].ravel()[0]
                raise DomainError(
                    f"y = {1000 * bad:.6g} mm lies outside the section's range "
                    f"[{1000 * self.y[0]:.6g}, {1000 * self.y[-1]:.6g}] mm", **self._where,
                    fix="stay within the measured nodes, or pass extrapolate=True")
            y = np.clip(y, self.y[0], self.y[-1])
        return self.pp(y, nu)

    def curvature(self, y):
        """Signed curvature κ = z''/(1 + z'²)^{3/2} (1/m) at y (m), shape of y.

        Parameters
        ----------
        y : array_like, shape (...)
            Lateral positions (m), within the nodes' range.

        Returns
        -------
        ndarray, shape (...)
            κ (1/m): negative on a crown, positive in a valley.

        Raises
        ------
        ProfileError
            A ``linear`` section, which has no z''.
        DomainError
            A y outside the nodes' range.
        """
        d1 = self.evaluate(y, 1)
        return self.evaluate(y, 2) / (1.0 + d1 * d1) ** 1.5


    @property
    def segmentation(self):
        """The :class:`~switchsurf.segments.Segmentation` of this section (thesis ch. 2.5).

        Breakpoints increasing in y, the sign of z'' and the evidence of each
        interval, as the rule (``sec.rule``) found them when the section was
        made. Raises the rule's :class:`SegmentationError` when it could not
        divide the section.
        """
        if isinstance(self._outcome, SegmentationError):
            raise self._outcome.with_traceback(None)      # the same error each time, not a growing traceback
        return self._outcome

    def check_segmentation(self):
        """Raise the :class:`SegmentationError` of a section its rule could not divide; else return the segments.

        Returns
        -------
        Segmentation
            :attr:`segmentation`.

        Raises
        ------
        SegmentationError
            The rule's, with the words it was made with (the section and S,
            the file and line of ``source``, and what to do).
        """
        return self.segmentation

    @property
    def segmentation_rule(self):
        """Name of the rule: ``"sign"``, ``"pattern"`` or ``"breakpoints"``."""
        return self.rule.name

    @property
    def pattern(self):
        """The signs of a :class:`~switchsurf.rules.Pattern` rule, in segment order; None for the others."""
        return self.rule.signs if isinstance(self.rule, Pattern) else None

    @property
    def pattern_fit(self):
        """The :class:`~switchsurf.pattern.PatternSegmentation` of the pattern rule (in increasing y), with the
        evidence of every segment and the spikes dropped; None for the other rules."""
        return self.segmentation.fit if isinstance(self.rule, Pattern) else None

    @property
    def evidence(self):
        """Turn of the tangent angle across each segment (rad), in segment order; shape (m,).

        For the pattern rule that of the fit (:attr:`pattern_fit`); otherwise
        |Δ atan z'| of the spline across the segment. A real switch valley
        turns 0.8–1.8 rad, a crown more; under 0.3 rad is no segment.
        """
        ev = self.segmentation.evidence
        return ev[::-1].copy() if self.curve == "right" else ev.copy()

    @property
    def spikes(self):
        """Indices of the nodes the pattern rule dropped as isolated spikes (none for the other rules)."""
        return self.segmentation.spikes if isinstance(self.rule, Pattern) else np.array([], dtype=int)

    @property
    def breakpoints(self):
        """Breakpoints b_0 < … < b_m in y (m), both ends included; shape (m + 1,)."""
        return self.segmentation.breakpoints

    @property
    def n_segments(self):
        """Number of segments m."""
        return self.breakpoints.size - 1

    def _interval(self, j):
        m = self.n_segments
        if isinstance(j, (bool, np.bool_)) or not (isinstance(j, numbers.Integral) and 0 <= j < m):
            raise DomainError(f"segment {j!r} does not exist; this section has {m} (0 to {m - 1})",
                              **self._where)
        return m - 1 - j if self.curve == "right" else j

    def segment_ends(self, j):
        """(y_start, y_end) of segment j (0-based, from the gauge side outward), in m.

        The node of parameter t in segment j lies at
        y = (1 − t)·y_start + t·y_end (thesis ch. 3.3). For a right-rail
        section y_start > y_end.

        Parameters
        ----------
        j : int
            Segment index, 0 to ``n_segments - 1``.

        Returns
        -------
        (float, float)
            ``(y_start, y_end)`` in m: the ends at t = 0 and t = 1.

        Raises
        ------
        DomainError
            ``j`` not an integer in ``range(n_segments)``.
        SegmentationError
            The section's rule could not divide it.
        """
        i = self._interval(j)
        b = self.breakpoints
        if self.curve == "right":
            return float(b[i + 1]), float(b[i])
        return float(b[i]), float(b[i + 1])

    @property
    def segment_signs(self):
        """Sign of z'' on each segment in segment order (thesis: −1, +1, −1); shape (m,)."""
        signs = self.segmentation.signs
        return signs[::-1].copy() if self.curve == "right" else signs.copy()

    def segment_name(self, j):
        """Display name of segment j: "I", "II", "III", ...

        Parameters
        ----------
        j : int
            Segment index, 0 to ``n_segments - 1``.

        Returns
        -------
        str
            The Roman numeral (:func:`~switchsurf.segments.segment_name`).

        Raises
        ------
        DomainError
            ``j`` not an integer in ``range(n_segments)``.
        SegmentationError
            The section's rule could not divide it.
        """
        self._interval(j)
        return segment_name(j)

    def __repr__(self):
        name = f" {self.label}" if self.label is not None else ""
        return (f"<ProfileSection{name} S={self.S:.6g} m, {self.y.size} nodes, "
                f"y {1000 * self.y[0]:.6g}..{1000 * self.y[-1]:.6g} mm, {self.spline}, "
                f"curve={self.curve}>")


def check_end_profile(end, which, sections, given=None, *, error):
    """Check a plain-rail end profile against the switch sections it joins; True when there is one.

    Both modes join an incoming (outgoing) profile to their sections the same
    way, so both check it here: a :class:`ProfileSection`, before the first
    (after the last) section, on the sections' curve, and ``given`` (its
    ``{which}_segments``) only with a profile.
    :func:`~switchsurf.segments.continuing_segments` then finds which
    segments it continues.

    Parameters
    ----------
    end : ProfileSection or None
    which : {"incoming", "outgoing"}
    sections : sequence of ProfileSection
        The switch sections, in order of S.
    given : optional
        The caller's ``{which}_segments``.
    error : type
        The exception class raised (each mode raises its own).

    Returns
    -------
    bool
        False when ``end`` is None.
    """
    if end is None:
        if given is not None:
            raise error(f"{which}_segments given without an {which} profile",
                        fix=f"pass {which}=ProfileSection(...) or drop {which}_segments")
        return False
    if not isinstance(end, ProfileSection):
        raise error(f"the {which} profile must be a ProfileSection, not {type(end).__name__}",
                    fix="read it with switchsurf.read_profiles (or demo.load_end_profiles())")
    where = dict(section=which, S=float(end.S))
    first, last = sections[0], sections[-1]
    if which == "incoming" and not end.S < first.S:
        raise error(f"the incoming profile at S = {end.S:.6g} m is not before the first section "
                    f"(S = {first.S:.6g} m)", fix="place it before the switch, where the plain rail a wheel "
                                                  "arrives on is", **where)
    if which == "outgoing" and not end.S > last.S:
        raise error(f"the outgoing profile at S = {end.S:.6g} m is not after the last section "
                    f"(S = {last.S:.6g} m)", fix="place it after the switch, where the plain rail a wheel "
                                                 "leaves by is", **where)
    curves = {sec.curve for sec in sections} - {None}
    if end.curve is not None and curves and end.curve not in curves:
        raise error(f"the {which} profile belongs to the {end.curve} curve, the sections to the "
                    f"{sorted(curves)[0]} curve", fix=f"use the {which} profile of this rail", **where)
    return True
