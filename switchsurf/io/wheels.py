"""Wheel profile files: the points of a wheel profile, turned into the track frame (:func:`read_wheel_points`).

A wheel profile file is one of the profile formats of the field (SIMPACK
``.prw``, MiniProf ``.whl``/``.ban``, two plain columns; read by
:func:`~switchsurf.io.profile_files.read_profile`), in CONTACT's canonical
frame: millimetres, y_c towards the field side, z_c downwards (out of the
wheel, towards the rail) — MiniProf and plain-text files turned so by
CONTACT's rule for wheels (the flange down), SIMPACK files as written
(:mod:`switchsurf.io.orientation`). switchsurf's frame has y to the left and z up, so a
**right** wheel, whose field side is to the right, reads

    y_w = −y_c / 1000,   z_w = −z_c / 1000,

and a **left** wheel ``y_w = +y_c / 1000`` (z_w as before).

This module gives the points only; :func:`switchsurf.read_wheel` makes them
a :class:`~switchsurf.WheelProfile` (the data model, in
:mod:`switchsurf.contact.wheel`, which knows no files). The direction is
contact → io: io imports nothing of contact, so neither package's import
starts the other's half-way.
"""

from __future__ import annotations

import os
from typing import NamedTuple

import numpy as np

from ..errors import DataFormatError, ProfileError
from ..files import as_path
from ..validate import choice
from .orientation import check_smooth, smoothed
from .profile_files import profile_kind, read_profile

__all__ = ["WheelPoints", "read_wheel_points", "SIDES"]

#: Sides a wheel can be on.
SIDES = ("right", "left")


class WheelPoints(NamedTuple):
    """A wheel profile as read: points (m) in the track frame's orientation, with where they came from.

    ``y``, ``z`` shape (n,): y_w to the left, z_w up (module docstring);
    ``lines`` the file line of each point; ``path`` the file. Made by
    :func:`read_wheel_points`.

    Parameters
    ----------
    y : ndarray, shape (n,)
        Lateral coordinate y_w of each point (m), to the left: ``∓y_c / 1000``
        of the file's y_c for a right (left) wheel.
    z : ndarray, shape (n,)
        Vertical coordinate z_w of each point (m), up: ``−z_c / 1000``.
    lines : ndarray of int, shape (n,)
        1-based line of each point in ``path``, for messages.
    path : str
        The file read.
    notes : tuple of str
        What the reader guessed or repaired (a unit, z mirrored by CONTACT's
        rule, with ``smooth`` the repairs), for the one warning of the file.
    """

    y: np.ndarray
    z: np.ndarray
    lines: np.ndarray
    path: str
    notes: tuple = ()


def read_wheel_points(path, side="right", *, scale=None, decimal=None, columns=None, mirror_y=None, mirror_z=None,
                      smooth=None):
    """Read a wheel profile file into points in the track frame (m), warning nothing (see ``notes``).

    Parameters
    ----------
    path : str or os.PathLike
        A SIMPACK ``.prw``, MiniProf ``.whl``/``.ban`` or two-column text
        file (``y z``) in CONTACT's canonical frame. Text files are mm unless
        every coordinate lies within ±1 (then metres). A SIMPACK file whose
        header says it is a rail (``type = 0``) is refused.
    side : {"right", "left"}
        The wheel's side of the track: a right wheel reads y_w = −y_c/1000, a
        left wheel y_w = +y_c/1000; z_w = −z_c/1000 for both.
    scale, decimal, columns
        As for :func:`~switchsurf.io.profile_files.read_profile`: mm per file
        unit; how commas are read; the columns of y and z of a plain-text file.
    mirror_y : bool or None
        True: negate the file's y_c before ``side`` (a file whose y runs
        towards the flange, not the field side; not for a left wheel, which
        is ``side="left"``). None or False: as written.
    mirror_z : bool or None
        None: MiniProf and plain text by CONTACT's rule for wheels (the
        flange down; refused where it cannot decide), SIMPACK as written.
        True: negate z_c; False: as written.
    smooth : float or None
        CONTACT's λ: the profile, repaired and oriented, is smoothed by
        :func:`switchsurf.smoothing.smooth_profile` in CONTACT's frame (mm).

    Returns
    -------
    WheelPoints

    Raises
    ------
    DataFormatError
        The file does not exist (named), is a folder, or cannot be read; a
        rail profile; an orientation CONTACT's rule cannot decide; ``scale``,
        ``decimal``, ``columns``, ``mirror_y``, ``mirror_z`` or ``smooth``
        that are not valid.
    ProfileError
        An unknown side; with ``smooth``, a profile that cannot be repaired.
    """
    path = as_path(path)
    side = choice(side, "side", SIDES, error=ProfileError, file=path)
    smooth = check_smooth(smooth, file=path)
    if not os.path.isfile(path):
        raise DataFormatError("wheel profile file not found" if not os.path.isdir(path)
                              else "wheel profile path is a folder, not a file", file=path,
                              fix="check the file name and the folder it is looked for in")
    prof = read_profile(path, scale=scale, decimal=decimal, columns=columns, kind="wheel", mirror_y=mirror_y,
                        mirror_z=mirror_z, warn=False)
    kind, line = profile_kind(prof)
    if kind == "rail":
        raise DataFormatError("a rail profile, not a wheel: its header says type = 0 (0 rail, 1 wheel)",
                              file=path, line=line,
                              fix="give a wheel profile (a SIMPACK .prw has type = 1); read rails with "
                                  "read_prr or read_slices")
    prof = smoothed(prof, smooth, "wheel")
    sy = -1.0 if side == "right" else 1.0
    return WheelPoints(y=sy * prof.y / 1000.0, z=-prof.z / 1000.0, lines=prof.lines, path=path, notes=prof.notes)
