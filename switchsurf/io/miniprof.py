"""MiniProf profiles (``.ban`` rail, ``.whl`` wheel): reading.

``.ban`` / ``.whl`` — MiniProf ASCII. ``Key=Value`` header lines, a blank line,
then columns of numbers as named by ``ColumnDef`` (default ``X,Y``; ``X`` is
y, ``Y`` is z, in mm). A data line may start with a ``"`` mark (MiniProf flags
some points so); the mark is recorded and the point kept. ``XOffset`` and
``YOffset`` are added; ``XYPoints``, when given, must equal the number of
points read.
"""

from __future__ import annotations

import os

import numpy as np

from ..errors import DataFormatError
from ._text import ProfileData, _leading_numbers, _read_lines

__all__ = ["read_ban"]


def read_ban(path, *, mirror_y=False):
    """Read a MiniProf ASCII profile (``.ban`` rail, ``.whl`` wheel).

    Parameters
    ----------
    path : str or os.PathLike
        The file.
    mirror_y : bool
        Change the sign of y after reading (MiniProf measures each rail from
        its own side; the Manchester benchmark's ``.ban`` is the y-mirror of
        its ``.prr``).

    Returns
    -------
    ProfileData
        Points in mm: ``y`` from column ``X`` plus ``XOffset``, ``z`` from
        column ``Y`` plus ``YOffset``; ``flags`` marks lines that began with
        ``"``; ``header`` holds every ``Key=Value``.

    Raises
    ------
    DataFormatError
        Missing file, a header key after the data, a data line with too few
        values for ``ColumnDef``, ``XYPoints`` not matching, no points.
    """
    path = os.fspath(path)
    lines = _read_lines(path, "MiniProf profile file")
    header, cols, cols_line = {}, ["X", "Y"], None
    pts, lns, flags = [], [], []
    in_header = True
    ix = iy = None  # positions of X and Y in ColumnDef, fixed once the data begin
    for ln, raw in enumerate(lines, start=1):
        text = raw.strip()
        if not text:
            if header:
                in_header = False
            continue
        if text[0] in "!%#":
            continue
        flag = text.startswith('"')
        if flag:
            text = text[1:].strip()
        if in_header and "=" in text and not flag:
            key, _, value = text.partition("=")
            key, value = key.strip(), value.strip()
            header[key] = value
            if key == "ColumnDef" and value:
                cols, cols_line = [c.strip() for c in value.split(",")], ln
            continue
        if "=" in text:
            raise DataFormatError(f"header line {text!r} after the data began", file=path, line=ln,
                                  fix="MiniProf headers come first, then a blank line, then the points")
        in_header = False
        if ix is None:
            try:
                ix, iy = cols.index("X"), cols.index("Y")
            except ValueError:
                raise DataFormatError(f"ColumnDef {','.join(cols)} has no X and Y column", file=path,
                                      line=cols_line, fix="name the lateral column X and the vertical one Y") from None
        vals = _leading_numbers(text)
        if len(vals) <= max(ix, iy):
            raise DataFormatError(f"data line has {len(vals)} numbers, ColumnDef {','.join(cols)} needs "
                                  f"{max(ix, iy) + 1} to reach columns X and Y", file=path, line=ln,
                                  fix="give every point line the columns ColumnDef names, or correct ColumnDef")
        pts.append((vals[ix], vals[iy]))
        lns.append(ln)
        flags.append(flag)
    if not pts:
        raise DataFormatError("no points found", file=path, fix="points follow the header and a blank line")
    n_decl = header.get("XYPoints")
    if n_decl not in (None, ""):
        try:
            n_decl = int(float(n_decl))
        except ValueError:
            raise DataFormatError(f"XYPoints = {n_decl!r} is not a number", file=path) from None
        if n_decl != len(pts):
            raise DataFormatError(f"XYPoints = {n_decl} but {len(pts)} points were read", file=path,
                                  fix="correct XYPoints or the point lines")
    p = np.array(pts, dtype=float)

    def offset(key):
        for k in (key, key.replace("Offset", "offset")):
            v = header.get(k)
            if v not in (None, ""):
                try:
                    return float(v)
                except ValueError:
                    raise DataFormatError(f"{k} = {v!r} is not a number", file=path) from None
        return 0.0

    y = p[:, 0] + offset("XOffset")
    z = p[:, 1] + offset("YOffset")
    if mirror_y:
        y = -y
    return ProfileData(y=y, z=z, lines=np.array(lns), path=path, header=header,
                       flags=np.array(flags, dtype=bool))
