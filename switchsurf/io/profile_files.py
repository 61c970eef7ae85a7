"""Any profile file of the field, read by its extension: :func:`read_profile`."""

from __future__ import annotations

import dataclasses
import os

from ..validate import flag
from ..errors import DataFormatError
from ..files import as_path
from ._text import check_decimal
from .miniprof import read_ban
from .orientation import check_kind, check_mirror, check_smooth, smoothed, warn_notes
from .plain import check_columns, check_scale, read_txt
from .simpack import read_prr

__all__ = ["read_profile", "profile_kind"]

#: Reader of each extension that has a format of its own (SIMPACK, MiniProf), in mm;
#: a file of any other extension is plain text (:func:`read_txt`), its unit guessed.
FORMAT_READERS = {".prr": read_prr, ".prw": read_prr, ".ban": read_ban, ".whl": read_ban}


def profile_kind(prof):
    """What a profile's file says it is: ``("rail" or "wheel", line)``, or ``(None, None)`` when it does not say.

    SIMPACK files say so in the header block (``type = 0`` rail, ``1`` wheel);
    MiniProf and plain text files do not.

    Parameters
    ----------
    prof : ProfileData
        A profile as :func:`read_profile` (or a reader of one format) returns it.

    Returns
    -------
    kind : {"rail", "wheel"} or None
        What the file says the profile is.
    line : int or None
        1-based line of ``type`` in the file, for messages.
    """
    t = prof.header.get("header.type")
    if isinstance(t, float) and t in (0.0, 1.0):
        return ("rail" if t == 0.0 else "wheel"), prof.header_lines.get("header.type")
    return None, None


def read_profile(path, *, scale=None, mirror_y=None, mirror_z=None, kind=None, smooth=None, warn=True,
                 decimal=None, columns=None):
    """Read one profile, choosing the reader by extension, into CONTACT's frame (mm, z down).

    ``.prr``/``.prw`` → :func:`read_prr`, ``.ban``/``.whl`` → :func:`read_ban`,
    anything else → :func:`read_txt`. ``scale`` (mm per file unit) applies to
    plain text, and multiplies the result of the other readers when given.
    ``decimal`` (None, ``"."`` or ``","``) is passed to every reader;
    ``columns`` (the columns of y and z, from 0) only to plain text — SIMPACK
    files have their point block and MiniProf files their ``ColumnDef``, so
    ``columns`` for them is refused. Orientation is each format's
    (:mod:`switchsurf.io.orientation`): MiniProf and plain text by CONTACT's
    rule, SIMPACK as written.

    Parameters
    ----------
    path : str or os.PathLike
        The profile file; its extension (any case) chooses the reader.
    scale : float, optional
        mm per file length unit (> 0): for plain text 1000 for metres, 1 for
        mm, guessed when omitted (see :func:`read_txt`); for SIMPACK and
        MiniProf, a factor on the mm they give.
    mirror_y : bool or None
        True: negate y, in addition to what a SIMPACK file's ``mirror.y``
        asks; None or False: as written. Never guessed.
    mirror_z : bool or None
        None: each format's default — CONTACT's rule for MiniProf and plain
        text (a rail's crown up, a wheel's flange down; refused where it
        cannot decide), the file as written for SIMPACK. True: negate z (in
        addition to a SIMPACK ``mirror.z``); False: as written.
    kind : {None, "rail", "wheel"}
        Which rule decides z for MiniProf and plain text: None takes the
        extension (``.whl`` a wheel, else a rail).
    smooth : float or None
        CONTACT's λ: the profile, repaired, oriented and scaled, is smoothed
        by :func:`switchsurf.smoothing.smooth_profile` (mm). None: not smoothed.
    warn : bool
        Warn, once, what the reader guessed or repaired; False leaves it in
        ``notes`` for the caller.
    decimal : {None, ".", ","}
        The files' decimal mark, as for :func:`read_txt`.
    columns : (int, int), optional
        The columns (from 0) of y and z in a plain-text file of more than two.

    Returns
    -------
    ProfileData
        Points in mm in the CONTACT frame (y to the right, z downwards), as
        the file means them, ``scale`` applied; ``notes`` what was guessed or
        repaired.

    Raises
    ------
    DataFormatError
        A bad ``scale``, ``decimal``, ``columns``, ``mirror_y``, ``mirror_z``,
        ``kind``, ``smooth`` or ``warn``; ``columns`` for a SIMPACK or
        MiniProf file; anything the chosen reader refuses (naming the file
        and line), an orientation CONTACT's rule cannot decide among them.
    ProfileError
        With ``smooth``: a profile that cannot be repaired.
    """
    path = as_path(path)
    scale = check_scale(scale, file=path)
    decimal = check_decimal(decimal, file=path)
    columns = check_columns(columns, file=path)
    mirror_y = check_mirror(mirror_y, "mirror_y", file=path)
    mirror_z = check_mirror(mirror_z, "mirror_z", file=path)
    kind = check_kind(kind, file=path)
    smooth = check_smooth(smooth, file=path)
    warn = flag(warn, "warn", error=DataFormatError, file=path)
    ext = os.path.splitext(path)[1].lower()
    reader = FORMAT_READERS.get(ext)
    if reader is None:
        prof = read_txt(path, scale=scale, warn=False, decimal=decimal, columns=columns, mirror_y=mirror_y,
                        mirror_z=mirror_z, kind=kind)
        kind = kind or "rail"
    elif columns is not None:
        raise DataFormatError(f"columns = {columns} is for plain-text profiles; a {ext} file names its own "
                              "columns" + (" (ColumnDef)" if reader is read_ban else " (its point block)"),
                              file=path, fix="leave columns out for this file")
    elif reader is read_ban:
        prof = read_ban(path, mirror_y=mirror_y, mirror_z=mirror_z, kind=kind, warn=False, decimal=decimal)
        kind = kind or ("wheel" if ext == ".whl" else "rail")
    else:
        prof = read_prr(path, mirror_y=mirror_y, mirror_z=mirror_z, warn=False, decimal=decimal)
        kind = kind or profile_kind(prof)[0] or ("wheel" if ext == ".prw" else "rail")
    if reader is not None and scale is not None:
        prof = dataclasses.replace(prof, y=prof.y * scale, z=prof.z * scale, scale=prof.scale * scale)
    prof = smoothed(prof, smooth, kind)
    if warn:
        warn_notes(prof)
    return prof
