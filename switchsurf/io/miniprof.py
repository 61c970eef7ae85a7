"""MiniProf profiles (``.ban`` rail, ``.whl`` wheel): reading.

``.ban`` / ``.whl`` — MiniProf ASCII. ``Key=Value`` header lines, a blank line,
then columns of numbers as named by ``ColumnDef`` (default ``X,Y``; ``X`` is
y, ``Y`` is z, in mm). A data line may start with a ``"`` mark (MiniProf flags
some points so); the mark is recorded and the point kept. A header line
wholly in quotes (``"RefPoint1="``, ``"ColumnDef=X,Y,A"``: MiniProf's copies
of keys, given again unquoted further on) is a comment, as CONTACT reads it.
``XOffset`` and ``YOffset`` are added; ``XYPoints``, when given, must equal
the number of points read (one off is repaired: the points are kept as read,
with a warning naming the line). A data line may hold fewer numbers than
``ColumnDef`` names (as long as it reaches X and Y), never more; without
``ColumnDef`` it holds exactly ``X Y``. Decimal commas are read only with
``decimal=","``.

The older dialect (wheels of MiniProf's earlier versions) has no
``Key=Value`` lines: its header is a ``MINIPROF ...`` line, the file's name,
``Stock.......:``-style labels and a line of the flange measures
(``32.58 37.11 14.71 (Sd/Sh/qR)``), up to a blank line. A header whose lines
begin with a word (not a number, no ``=``) is read so: every line up to the
first blank line is header, and the points follow; without ``ColumnDef`` a
point line holds X and Y first, and a third column or more is ignored (with
one warning), as CONTACT reads it.

The points are then turned into CONTACT's frame, z down, as CONTACT turns a
MiniProf file (:mod:`switchsurf.io.orientation`): by its rule for the
profile's kind (``.whl`` a wheel, flange down; anything else a rail, crown
up), the mirror warned, a profile the rule cannot decide refused by name.
"""

from __future__ import annotations

import os
from typing import NamedTuple

import numpy as np

from ..validate import flag
from ..errors import DataFormatError
from ..files import as_path
from ._text import ProfileData, check_decimal, parse_numbers, read_lines
from .orientation import check_kind, check_mirror, check_smooth, orient, smoothed, warn_notes, z_points_up

__all__ = ["read_ban", "z_points_up"]


class _Columns(NamedTuple):
    """The columns a MiniProf data line holds, as ``ColumnDef`` names them."""

    names: list         # ColumnDef's names (X,Y without one)
    line: int | None    # line of ColumnDef, None without one
    ix: int             # position of X (y) and Y (z) among them
    iy: int
    extra: bool = False  # more numbers than named are allowed (the older dialect without ColumnDef)


class _Content(NamedTuple):
    """The header and the points of a MiniProf file, as written."""

    header: dict        # Key -> Value, as text
    header_lines: dict  # Key -> its 1-based line
    points: list        # (X, Y) of each data line
    lines: list         # 1-based line of each point
    flags: list         # the point's line began with a '"' mark
    older: list         # lines of the older dialect's header (empty for the newer)
    extra: list         # lines holding more numbers than X and Y (older dialect without ColumnDef)


def _xy_columns(cols, cols_line, path, extra=False):
    """Where X and Y are among the columns ``ColumnDef`` names."""
    try:
        return _Columns(cols, cols_line, cols.index("X"), cols.index("Y"), extra)
    except ValueError:
        raise DataFormatError(f"ColumnDef {','.join(cols)} has no X and Y column", file=path,
                              line=cols_line, fix="name the lateral column X and the vertical one Y") from None


def _data_point(text, columns, path, ln, decimal):
    """(X, Y) of one data line, which holds enough of the columns to reach X and Y, and no more than named."""
    cols, ix, iy = columns.names, columns.ix, columns.iy
    vals, rest = parse_numbers(text, decimal=decimal, file=path, line=ln)
    if rest and rest[0] not in "!%#":
        raise DataFormatError(f"data line holds {rest.split()[0]!r}, which is not a number: {text!r}",
                              file=path, line=ln,
                              fix="MiniProf data lines hold the numbers ColumnDef names, nothing else")
    if len(vals) <= max(ix, iy):
        raise DataFormatError(f"data line has {len(vals)} numbers, ColumnDef {','.join(cols)} needs "
                              f"{max(ix, iy) + 1} to reach columns X and Y", file=path, line=ln,
                              fix="give every point line the columns ColumnDef names, or correct ColumnDef")
    if len(vals) > len(cols) and not columns.extra:
        named = (f"ColumnDef {','.join(cols)} (line {columns.line}) names {len(cols)}" if columns.line else
                 "no ColumnDef, so the columns are X,Y")
        raise DataFormatError(f"data line has {len(vals)} numbers, but {named}", file=path, line=ln,
                              fix="name every column in a ColumnDef=X,Y,... header line, or remove the "
                                  "extra numbers")
    return vals[ix], vals[iy], len(vals) > len(cols)


#: Words that are numbers' spellings, not a header's: a point line beginning so is a point line.
_NOT_FINITE = ("nan", "inf", "infinity")


def _older_header_line(text):
    """The line is one of the older dialect's header lines: it begins with a word, and has no ``=``."""
    word = text.split()[0]
    return "=" not in text and (word[0].isalpha() or word[0] in "(_") and word.lower() not in _NOT_FINITE


def _read_content(lines, path, decimal):
    """The header (``Key=Value``, or the older dialect's lines), then the data lines.

    A header line after the data is refused.
    """
    content = _Content({}, {}, [], [], [], [], [])
    cols, cols_line = ["X", "Y"], None
    in_header = True
    columns = None  # fixed once the data begin
    for ln, raw in enumerate(lines, start=1):
        text = raw.strip()
        if not text:
            if content.header or content.older:
                in_header = False
            continue
        if text[0] in "!%#":
            continue
        if in_header and not content.header and not content.points and (
                content.older or _older_header_line(text)):
            content.older.append(ln)    # the older dialect: all is header up to the blank line
            continue
        marked = text.startswith('"')
        if marked:
            text = text[1:].strip()
        if in_header and "=" in text and marked:
            continue    # a quoted header line ("RefPoint1="): a comment, as CONTACT reads it
        if in_header and "=" in text and not marked:
            key, _, value = text.partition("=")
            key, value = key.strip(), value.strip()
            content.header[key] = value
            content.header_lines[key] = ln
            if key == "ColumnDef" and value:
                cols, cols_line = [c.strip() for c in value.split(",")], ln
            continue
        if "=" in text:
            raise DataFormatError(f"header line {text!r} after the data began", file=path, line=ln,
                                  fix="MiniProf headers come first, then a blank line, then the points")
        in_header = False
        if columns is None:
            columns = _xy_columns(cols, cols_line, path, extra=bool(content.older) and cols_line is None)
        x, y, extra = _data_point(text, columns, path, ln, decimal)
        content.points.append((x, y))
        content.lines.append(ln)
        content.flags.append(marked)
        if extra:
            content.extra.append(ln)
    if not content.points:
        raise DataFormatError("no points found", file=path, fix="points follow the header and a blank line")
    return content


def _header_number(content, key, path, decimal):
    """The header value of ``key`` as a float, or None when absent or empty."""
    v = content.header.get(key)
    if v in (None, ""):
        return None
    line = content.header_lines[key]
    vals, rest = parse_numbers(v, decimal=decimal, file=path, line=line)
    if len(vals) != 1 or rest:
        raise DataFormatError(f"{key} = {v!r} is not a number", file=path, line=line,
                              fix=f"write {key}=<number>, or leave the value empty")
    return vals[0]


def _check_point_count(content, path, decimal):
    """``XYPoints``, when given, is a whole number and the number of points read, or one off.

    One off is repaired (the points are kept as read, as CONTACT reads them):
    the repair is returned as a sentence, None when there is none.
    """
    n_decl = _header_number(content, "XYPoints", path, decimal)
    if n_decl is None:
        return None
    line = content.header_lines["XYPoints"]
    if n_decl != int(n_decl):
        raise DataFormatError(f"XYPoints = {content.header['XYPoints']!r} is not a whole number", file=path,
                              line=line, fix="XYPoints is the number of points")
    n_decl = int(n_decl)
    if abs(n_decl - len(content.points)) == 1:
        return (f"line {line}: XYPoints = {n_decl} but {len(content.points)} points were read; kept the "
                f"{len(content.points)} points")
    if n_decl != len(content.points):
        raise DataFormatError(f"XYPoints = {n_decl} but {len(content.points)} points were read", file=path,
                              line=line, fix="correct XYPoints or the point lines")
    return None


def _offset(content, key, path, decimal):
    """``XOffset`` / ``YOffset`` (or spelt with a small o), 0 when absent."""
    for k in (key, key.replace("Offset", "offset")):
        v = _header_number(content, k, path, decimal)
        if v is not None:
            return v
    return 0.0


def _kind(path, kind):
    """The profile's kind: as given, else by MiniProf's extensions (``.whl`` a wheel, anything else a rail)."""
    return kind or ("wheel" if os.path.splitext(path)[1].lower() == ".whl" else "rail")


def read_ban(path, *, mirror_y=None, mirror_z=None, kind=None, smooth=None, warn=True, decimal=None):
    """Read a MiniProf ASCII profile (``.ban`` rail, ``.whl`` wheel) in CONTACT's frame (mm, z down).

    Parameters
    ----------
    path : str or os.PathLike
        The file.
    mirror_y : bool or None
        True: change the sign of y (a file whose y runs towards the gauge
        side, CONTACT's ``MIRRORY = 1``: ``avg_HR.BAN`` of its test bank;
        the Manchester benchmark's ``.ban`` is the y-mirror of its ``.prr``).
        None or False: y as written. Never guessed
        (:mod:`switchsurf.io.orientation`).
    mirror_z : bool or None
        None (default): CONTACT's rule decides — a rail's crown up, a
        wheel's flange down, whichever way the file points z; an automatic
        mirror is warned, and a profile the rule cannot decide is refused.
        True: change the sign of z; False: z as written.
    kind : {None, "rail", "wheel"}
        Which rule decides z: None takes MiniProf's extensions (``.whl`` a
        wheel, ``.ban`` a rail).
    smooth : float or None
        CONTACT's λ: the profile, repaired and oriented, is smoothed by
        :func:`switchsurf.smoothing.smooth_profile` (mm). None: not smoothed.
    warn : bool
        Warn, once, what was repaired or decided (see Warns); False leaves
        it in ``notes`` for the caller.
    decimal : {None, ".", ","}
        How commas are read (see ``parse_numbers`` in ``switchsurf.io._text``):
        None refuses a comma that could be a decimal comma, naming the line;
        ``","`` reads decimal commas (``-3,44 30,0``); ``"."`` takes commas
        for column separators.

    Returns
    -------
    ProfileData
        Points in mm, CONTACT's frame: ``y`` from column ``X`` plus
        ``XOffset``, ``z`` from column ``Y`` plus ``YOffset``, then mirrored
        as asked or decided; ``flags`` marks lines that began with ``"``;
        ``header`` holds every ``Key=Value`` (none for the older dialect);
        ``notes`` what was repaired or decided.

    Raises
    ------
    DataFormatError
        Missing file, a header key after the data, a data line with too few
        values for ``ColumnDef`` or more than it names, a decimal comma
        without ``decimal=","``, ``XYPoints`` more than one off the number
        of points read or not a whole number, no points; ``mirror_z`` None
        and a profile whose orientation CONTACT's rule cannot decide; a bad
        ``mirror_y``, ``mirror_z``, ``kind``, ``smooth`` or ``warn``.
    ProfileError
        With ``smooth``: a profile that cannot be repaired
        (:func:`switchsurf.cleaning.clean_profile`).

    Warns
    -----
    SwitchSurfWarning
        Once, naming the file: ``XYPoints`` one off the number of points
        read (they are kept), naming its line; an older-dialect file without
        ``ColumnDef`` whose point lines hold more than X and Y (the rest is
        ignored); z mirrored by CONTACT's rule; with ``smooth``, the repairs.
    """
    path = as_path(path)
    mirror_y = check_mirror(mirror_y, "mirror_y", file=path)
    mirror_z = check_mirror(mirror_z, "mirror_z", file=path)
    kind = _kind(path, check_kind(kind, file=path))
    smooth = check_smooth(smooth, file=path)
    warn = flag(warn, "warn", error=DataFormatError, file=path)
    decimal = check_decimal(decimal, file=path)
    content = _read_content(read_lines(path, "MiniProf profile file"), path, decimal)
    repairs = [r for r in [_check_point_count(content, path, decimal)] if r]
    if content.extra:
        repairs.append(f"from line {content.extra[0]}: {len(content.extra)} point line(s) hold more than two "
                       "numbers and no ColumnDef names them (the older MiniProf dialect); read X and Y from "
                       "the first two, ignored the rest")
    p = np.array(content.points, dtype=float)
    prof = ProfileData(y=p[:, 0] + _offset(content, "XOffset", path, decimal),
                       z=p[:, 1] + _offset(content, "YOffset", path, decimal), lines=np.array(content.lines),
                       path=path, header=content.header, flags=np.array(content.flags, dtype=bool),
                       header_lines=content.header_lines, notes=tuple(repairs))
    prof = smoothed(orient(prof, kind, mirror_y, mirror_z), smooth, kind)
    if warn:
        warn_notes(prof)
    return prof
