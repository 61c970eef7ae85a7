"""Plain two-column profiles (``.txt`` or any other extension): reading.

``.txt`` (or any other extension) — two plain columns ``y z``, separated by
blanks, tabs, ``;`` or commas. The file carries no unit: when every
coordinate lies within ±1 the values are metres (a
:class:`~switchsurf.errors.SwitchSurfWarning` says so), otherwise mm; an
explicit ``scale`` (mm per file unit) overrides the guess. A file of more
than two columns is read only when ``columns=`` says which two are y and z;
a file with decimal commas (``12,5  3,25``) only with ``decimal=","`` (the
numbers are parsed by ``parse_numbers`` in ``switchsurf.io._text``, the one rule
of every reader). z is turned downwards by CONTACT's rule for the profile's
kind (a plain-text file does not say which: a rail unless ``kind="wheel"``),
as CONTACT reads plain text (:mod:`switchsurf.io.orientation`).
"""

from __future__ import annotations

import numpy as np

from ..validate import flag, positive, whole_numbers
from ..errors import DataFormatError
from ..files import as_path
from ._text import ProfileData, check_decimal, parse_numbers, read_lines
from .orientation import check_kind, check_mirror, check_smooth, orient, smoothed, warn_notes

__all__ = ["read_txt", "METRES_GUESS"]


def check_columns(columns, *, file=None, error=DataFormatError):
    """``columns`` as a pair ``(i, j)`` of distinct 0-based column indices, or None."""
    if columns is None:
        return None
    if isinstance(columns, (str, bytes)) or np.ndim(columns) != 1 or np.size(columns) != 2:
        raise error(f"columns = {columns!r} must be two column numbers (y, z), counted from 0",
                    fix="pass e.g. columns=(0, 1) for the first two columns", file=file)
    i, j = (int(v) for v in whole_numbers(columns, "columns", lo=0, hi=10_000, error=error,
                                                     fix="pass two column numbers counted from 0, "
                                                         "e.g. columns=(0, 1)", file=file))
    if i == j:
        raise error(f"columns = {columns!r} names the same column twice",
                    fix="give the column of y and the column of z, e.g. columns=(0, 1)", file=file)
    return i, j


def check_scale(scale, name="scale", *, file=None, error=DataFormatError):
    """``scale`` (mm per file unit) as a positive float, or None."""
    if scale is None:
        return None
    return positive(scale, name, error=error, unit="mm per file unit", file=file,
                             fix=f"give {name} in mm per file unit: 1000 for a file in metres, 1 for mm")


#: The note of a plain-text profile read as metres because every coordinate lies within ±1.
METRES_GUESS = ("no unit in a plain-text profile and every coordinate within ±1: read as metres (pass scale= "
                "to override)")


def read_txt(path, *, scale=None, warn=True, decimal=None, columns=None, mirror_y=None, mirror_z=None, kind=None,
             smooth=None):
    """Read a two-column ``y z`` profile without unit, into CONTACT's frame (mm, z down).

    Parameters
    ----------
    path : str or os.PathLike
        The file; lines starting with ``%``, ``!`` or ``#`` are comments, as
        is the text after one of them on a point line.
    scale : float, optional
        mm per file unit (1000 for metres, 1 for mm). When omitted: metres if
        every coordinate lies within ±1, else mm.
    warn : bool
        Warn, once, what was guessed or repaired: the unit guessed to be
        metres, z mirrored by CONTACT's rule, with ``smooth`` the repairs.
        False leaves it in ``notes`` for the caller.
    decimal : {None, ".", ","}
        None: decimal points; a comma that could be a decimal comma
        (``12,5``) is refused, naming the line. ``","``: the file writes
        decimal commas (``12,5  3,25``; columns then separated by blanks or
        ``;``). ``"."``: commas separate columns.
    columns : (int, int), optional
        The columns (counted from 0) holding y and z, for a file of more than
        two columns; without it, a line of more than two numbers is refused.
    mirror_y : bool or None
        True: change the sign of y (a file whose y runs towards the gauge
        side); None or False: as written. Never guessed.
    mirror_z : bool or None
        None (default): CONTACT's rule decides (a rail's crown up, a wheel's
        flange down; :mod:`switchsurf.io.orientation`), an automatic mirror
        warned, a profile it cannot decide refused. True: change the sign of
        z; False: as written.
    kind : {None, "rail", "wheel"}
        Which rule decides z; a plain-text file does not say, and None reads
        it as a rail.
    smooth : float or None
        CONTACT's λ: the profile, repaired and oriented, is smoothed by
        :func:`switchsurf.smoothing.smooth_profile` (mm). None: not smoothed.

    Returns
    -------
    ProfileData
        Points in mm, CONTACT frame, ``scale`` applied, mirrored as asked or
        decided; ``notes`` what was guessed or repaired.

    Raises
    ------
    DataFormatError
        Missing file; a line that is not numbers; a line of more than two
        numbers without ``columns``, or too few for ``columns``; a decimal
        comma without ``decimal=","``; NaN or infinity; fewer than two
        points; a ``scale`` that is not a positive number; ``mirror_z`` None
        and a profile whose orientation CONTACT's rule cannot decide; a bad
        ``decimal``, ``columns``, ``warn``, ``mirror_y``, ``mirror_z``,
        ``kind`` or ``smooth``.
    ProfileError
        With ``smooth``: a profile that cannot be repaired
        (:func:`switchsurf.cleaning.clean_profile`).
    """
    path = as_path(path)
    scale = check_scale(scale, file=path)
    decimal = check_decimal(decimal, file=path)
    columns = check_columns(columns, file=path)
    warn = flag(warn, "warn", error=DataFormatError, file=path)
    mirror_y = check_mirror(mirror_y, "mirror_y", file=path)
    mirror_z = check_mirror(mirror_z, "mirror_z", file=path)
    kind = check_kind(kind, file=path) or "rail"
    smooth = check_smooth(smooth, file=path)
    lines = read_lines(path, "profile file")
    pts, lns = [], []
    iy, iz = columns or (0, 1)
    for ln, raw in enumerate(lines, start=1):
        text = raw.strip()
        if not text or text[0] in "%!#":
            continue
        vals, rest = parse_numbers(text, decimal=decimal, file=path, line=ln)
        if rest and rest[0] not in "%!#":
            what = (f"{rest.split()[0]!r} is not a number" if vals else
                    f"expected two numbers 'y z', got {text!r}")
            raise DataFormatError(what, file=path, line=ln,
                                  fix="give one point 'y z' per line; comments start with %, ! or #")
        if columns is None and len(vals) != 2:
            if len(vals) > 2:
                raise DataFormatError(f"{len(vals)} numbers on a line of a two-column 'y z' profile: "
                                      f"{text!r}", file=path, line=ln,
                                      fix="pass columns=(i, j) to say which columns (from 0) are y and z")
            raise DataFormatError(f"expected two numbers 'y z', got {text!r}", file=path, line=ln,
                                  fix="give one point 'y z' per line")
        if len(vals) <= max(iy, iz):
            raise DataFormatError(f"{len(vals)} number(s) on the line, but columns = {columns} needs "
                                  f"{max(iy, iz) + 1} (columns count from 0)", file=path, line=ln,
                                  fix="give every point line the columns named, or correct columns=")
        pts.append((vals[iy], vals[iz]))
        lns.append(ln)
    if len(pts) < 2:
        raise DataFormatError(f"{len(pts)} point(s); a profile needs at least two", file=path,
                              fix="give one point 'y z' per line")
    p = np.array(pts, dtype=float)
    notes = ()
    if scale is None:
        scale = 1000.0 if np.max(np.abs(p)) <= 1.0 else 1.0
        notes = (METRES_GUESS,) if scale == 1000.0 else ()
    prof = ProfileData(y=p[:, 0] * scale, z=p[:, 1] * scale, lines=np.array(lns), path=path,
                       scale=float(scale), notes=notes)
    prof = smoothed(orient(prof, kind, mirror_y, mirror_z), smooth, kind)
    if warn:
        warn_notes(prof)
    return prof
