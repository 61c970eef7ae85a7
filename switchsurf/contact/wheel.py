"""Wheel profiles of revolution, in the track frame's orientation.

A wheel is a surface of revolution about its axle. Its *profile* is a plane
curve (y_w, z_w) in metres, measured from the profile origin (the point that
sits on the rail's profile origin when the wheel is centred), with y_w along
the axle in the direction of the track frame's y (to the left) and z_w up.
The rolling radius at a profile point is

    r = R0 − z_w,

R0 the nominal radius: the profile origin lies on the circle of radius R0.
The profile is held as a parametric cubic spline (y_w(s), z_w(s)) in summed
chord length s (not-a-knot ends), so near-vertical flange faces are fine.

Profile files (read by :mod:`switchsurf.io.wheels`) are in CONTACT's
canonical frame: millimetres, y_c towards the field side, z_c downwards (out
of the wheel, towards the rail; SIMPACK ``.prw`` files point z the same way).
switchsurf's frame has y to the left and z up, so a **right** wheel, whose
field side is to the right, reads

    y_w = −y_c / 1000,   z_w = −z_c / 1000,

and a **left** wheel, whose field side is to the left, ``y_w = +y_c / 1000``
(z_w as before) — CONTACT's mirror image. On the Manchester benchmark's S1002
(``MBench_S1002_v3.prw``) this puts the flange on the gauge side (y_w ≈ +55 mm
for a right wheel, towards the track centre) with its tip 28 mm below the
origin (r = R0 + 28 mm), and the tread radius growing towards the flange
(z_w = −0.52 mm at y_w = +10 mm, +1.96 mm at y_w = −50 mm).
"""

from __future__ import annotations

import math
import os
import warnings

import numpy as np
from scipy import interpolate

from ..validate import MAX_RADIUS, choice, length, real
from ..errors import ProfileError, SwitchSurfWarning
from ..files import as_path
from ..cleaning import clean_profile
from ..io.wheels import SIDES, read_wheel_points

__all__ = ["WheelProfile", "read_wheel", "SIDES"]


def _check_radius(nominal_radius, path=None):
    return length(nominal_radius, "nominal_radius", max_plausible=MAX_RADIUS,
                           error=ProfileError, example="0.46", file=path)


def _check_side(side, path=None):
    return choice(side, "side", SIDES, error=ProfileError, file=path)


#: The fix of :func:`~switchsurf.io.clean.clean_profile`'s "absurd units" for points given in metres.
_UNIT_FIX = "give y and z in metres"


class WheelProfile:
    """A wheel profile of revolution (see the module docstring for the frame).

    Parameters
    ----------
    y, z : array_like, shape (n,)
        Profile points (m): y_w lateral from the profile origin, positive to
        the left (track frame), z_w up; r = R0 − z_w is the rolling radius.
        n >= 4, in order along the profile (either direction).
    nominal_radius : float
        R0 (m), the rolling radius at the profile origin.
    side : {"right", "left"}
        The side of the track the wheel runs on (recorded; the points are
        already in the track frame's orientation).
    path : str, optional
        The file the points came from, for messages.
    lines : array_like of int, shape (n,), optional
        Line of each point in ``path``, for messages.

    Attributes
    ----------
    y, z : ndarray, shape (m,)
        The profile's nodes after cleaning (m), in order along the profile,
        the last one's y not below the first one's. y need not be monotone
        in between (a flange that overhangs turns back): :attr:`y_range`
        gives its extremes.
    s : ndarray, shape (m,)
        Summed chord length at the nodes (m), from 0.
    length : float
        Total arc length (m).
    nominal_radius : float
    side : str
    path : str or None
    repairs : tuple of str
        Cleaning applied (merged near-duplicate points), also warned.

    Raises
    ------
    ProfileError
        A nominal radius that is not positive or above
        ``switchsurf.validate.MAX_RADIUS`` (surely mm), a side other than right/left, points
        that are not finite, fewer than 4 distinct points, a zig-zag or a
        loop, or a profile point at or beyond the axle (r <= 0).

    Notes
    -----
    The points are checked and cleaned as the rail slices are
    (:func:`switchsurf.io.clean.clean_profile`, in CONTACT's frame and mm):
    points closer than 1e-3 of the largest spacing are merged (with a
    warning), a zig-zag that is a short step back (two successive turns back
    of more than 150°) is replaced by the mean of its two points (with a
    warning), other zig-zags and loops are refused, a single sharp turn (a
    flange tip) is kept; the nodes are then ordered so
    that the last one's y is not below the first one's. The spline is C² and
    passes through every node; a profile that is a straight line (a cone) or
    a circle (to rounding) is reproduced exactly.
    """

    def __init__(self, y, z, nominal_radius=0.46, side="right", *, path=None, lines=None):
        self.path = None if path is None else os.fspath(path)
        self.nominal_radius = _check_radius(nominal_radius, self.path)
        self.side = _check_side(side, self.path)
        y = real(y, "y", error=ProfileError, allow_nan=True, file=self.path)
        z = real(z, "z", error=ProfileError, allow_nan=True, file=self.path)
        if y.ndim != 1 or y.shape != z.shape:
            raise ProfileError(f"y and z must be 1-d arrays of one length, got shapes {y.shape} and {z.shape}",
                               file=self.path)
        if y.size < 4:
            raise ProfileError(f"{y.size} point(s); a wheel profile needs at least 4", file=self.path)
        sy = -1.0 if self.side == "right" else 1.0
        # clean in CONTACT's frame (mm, y towards the field side, z down), as the rail slices are
        yc, zc, lines, repairs = clean_profile(sy * y * 1000.0, -z * 1000.0, lines, path=self.path,
                                               unit_fix=_UNIT_FIX)
        y, z = sy * yc / 1000.0, -zc / 1000.0
        # the order along the profile does not matter for a wheel: not a repair worth a warning
        repairs = [r for r in repairs if not r.startswith("reversed the point order")]
        if y[-1] < y[0]:
            y, z, lines = y[::-1], z[::-1], lines[::-1]
        r = self.nominal_radius - z
        if np.any(r <= 0):
            i = int(np.argmin(r))
            raise ProfileError(f"profile point y = {y[i]:.6g} m, z = {z[i]:.6g} m lies at or beyond the axle "
                               f"(rolling radius {r[i]:.6g} m) for nominal_radius = {self.nominal_radius:g} m",
                               file=self.path, line=int(lines[i]) if self.path else None,
                               fix="check the unit of the profile (metres here) and the nominal radius")
        if repairs:
            warnings.warn(f"{self.path or 'wheel profile'}: " + "; ".join(repairs), SwitchSurfWarning,
                          stacklevel=2)
        self.repairs = tuple(repairs)
        self.y = y
        self.z = z
        self.y.setflags(write=False)
        self.z.setflags(write=False)
        s = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(y), np.diff(z)))])
        self.s = s
        self.s.setflags(write=False)
        self.length = float(s[-1])
        self._spline = interpolate.CubicSpline(s, np.stack([y, z], axis=1), bc_type="not-a-knot")

    # ------------------------------------------------------------ evaluation
    def point(self, s, nu=0):
        """Profile point (y_w, z_w)(s), or its nu-th derivative in s.

        Parameters
        ----------
        s : array_like, shape (...)
            Arc length along the profile (m), 0 <= s <= ``length``.
        nu : int
            Derivative order (0, 1 or 2).

        Returns
        -------
        y, z : ndarray, shape (...)
            m (per metre of s for derivatives).
        """
        p = self._spline(np.asarray(s, dtype=float), nu)
        return p[..., 0], p[..., 1]

    def radius(self, s):
        """Rolling radius r(s) = R0 − z_w(s) (m), shape of s.

        Parameters
        ----------
        s : array_like, shape (...)
            Arc length along the profile (m), 0 <= s <= ``length``.

        Returns
        -------
        ndarray, shape (...)
            The rolling radius (m) at each s.
        """
        return self.nominal_radius - self.point(s)[1]

    @property
    def y_range(self):
        """(smallest, largest) y_w of the profile's nodes (m), wherever along the profile they lie."""
        return float(self.y.min()), float(self.y.max())

    def __repr__(self):
        name = f"{os.path.basename(self.path)!r}, " if self.path else ""
        ylo, yhi = self.y_range
        return (f"WheelProfile({name}{self.side} wheel, R0 = {self.nominal_radius:g} m, {self.y.size} points, "
                f"y_w = {ylo * 1000:.4g}..{yhi * 1000:.4g} mm)")


def read_wheel(path, nominal_radius=0.46, side="right", *, scale=None, decimal=None, columns=None, mirror_y=None,
               mirror_z=None, smooth=None):
    """Read a wheel profile file into a :class:`WheelProfile`.

    The file is read by :func:`switchsurf.io.wheels.read_wheel_points` (io
    holds every reader); this checks the radius and side first and makes the
    points a profile.

    Parameters
    ----------
    path : str or os.PathLike
        A SIMPACK ``.prw``, MiniProf ``.whl``/``.ban`` or two-column text
        file (``y z``), in CONTACT's canonical frame: y_c towards the field
        side, z_c downwards (see the module docstring). Text files are mm
        unless every coordinate lies within ±1 (then metres, with a warning).
        A SIMPACK file whose header says it is a rail (``type = 0``) is refused.
    nominal_radius : float
        R0 (m): the rolling radius at the profile origin. Default 0.46 m
        (CONTACT's NOMRAD = 460 mm for the S1002 benchmark wheel). Above
        ``switchsurf.validate.MAX_RADIUS`` (5 m) it is surely mm: refused.
    side : {"right", "left"}
        The wheel's side of the track: a right wheel reads y_w = −y_c/1000, a
        left wheel y_w = +y_c/1000; z_w = −z_c/1000 for both.
    scale : float, optional
        mm per file unit (positive), overriding the reader's unit (text files
        only guess it).
    decimal : {None, ".", ","}
        How commas are read: None refuses a comma that could be a decimal
        comma, ``","`` reads decimal commas, ``"."`` takes commas for column
        separators (see ``parse_numbers`` in ``switchsurf.io._text``).
    columns : (int, int), optional
        For a plain-text file of more than two columns: the columns (from 0)
        of y and z.
    mirror_y : bool or None
        True: negate the file's y_c before ``side`` applies (a file whose y
        runs towards the flange instead of the field side). A left wheel
        whose file is in CONTACT's frame (every MiniProf wheel) takes
        ``side="left"``, not this. None or False: as written; never guessed.
    mirror_z : bool or None
        None (default): MiniProf and plain-text files are turned flange down
        by CONTACT's rule for wheels (warned; refused where the rule cannot
        decide), SIMPACK files read as written. True: negate z_c; False: as
        written.
    smooth : float or None
        CONTACT's λ: the profile, repaired and oriented, is smoothed by
        :func:`switchsurf.smoothing.smooth_profile` in CONTACT's frame (mm).
        None: not smoothed.

    Returns
    -------
    WheelProfile

    Raises
    ------
    DataFormatError
        The file does not exist (named) or cannot be read; a rail profile;
        an orientation CONTACT's rule cannot decide; ``scale``, ``decimal``,
        ``columns``, ``mirror_y``, ``mirror_z`` or ``smooth`` that are not
        valid.
    ProfileError
        A nominal radius that is not positive or is surely in mm, an unknown
        side, or points that do not make a profile (see :class:`WheelProfile`).

    Warns
    -----
    SwitchSurfWarning
        Once, naming the file: what the reader guessed (a unit, z mirrored)
        and what was repaired.
    """
    path = as_path(path)
    _check_radius(nominal_radius, path)
    _check_side(side, path)
    points = read_wheel_points(path, side, scale=scale, decimal=decimal, columns=columns, mirror_y=mirror_y,
                               mirror_z=mirror_z, smooth=smooth)
    try:
        if not points.notes:
            return WheelProfile(points.y, points.z, nominal_radius, side, path=path, lines=points.lines)
        with warnings.catch_warnings():     # its repairs are said below, with the reader's notes: one warning
            warnings.simplefilter("ignore", SwitchSurfWarning)
            wheel = WheelProfile(points.y, points.z, nominal_radius, side, path=path, lines=points.lines)
    except ProfileError as exc:
        if exc.fix != _UNIT_FIX:
            raise
        raise ProfileError(exc.what, file=exc.file, line=exc.line,
                           fix="give scale= (mm per file unit: 1000 for metres, 1 for mm)") from None
    warnings.warn(f"{path}: " + "; ".join(points.notes + wheel.repairs), SwitchSurfWarning, stacklevel=2)
    return wheel
