"""Plain two-column profiles (``.txt`` or any other extension): reading.

``.txt`` (or any other extension) — two plain columns ``y z``. The file
carries no unit: when every coordinate lies within ±1 the values are metres
(a :class:`~switchsurf.errors.SwitchSurfWarning` says so), otherwise mm; an
explicit ``scale`` (mm per file unit) overrides the guess.
"""

from __future__ import annotations

import math
import os
import warnings

import numpy as np

from ..errors import DataFormatError, SwitchSurfWarning
from ._text import ProfileData, _leading_numbers, _read_lines

__all__ = ["read_txt"]


def read_txt(path, *, scale=None, warn=True):
    """Read a two-column ``y z`` profile without unit.

    Parameters
    ----------
    path : str or os.PathLike
        The file; lines starting with ``%``, ``!`` or ``#`` are comments.
    scale : float, optional
        mm per file unit (1000 for metres, 1 for mm). When omitted: metres if
        every coordinate lies within ±1, else mm.
    warn : bool
        Warn when the unit was guessed to be metres.

    Returns
    -------
    ProfileData
        Points in mm, as in the file (CONTACT frame), ``scale`` applied.

    Raises
    ------
    DataFormatError
        Missing file, a line that does not start with two numbers, fewer
        than two points, a non-positive ``scale``.
    """
    path = os.fspath(path)
    lines = _read_lines(path, "profile file")
    pts, lns = [], []
    for ln, raw in enumerate(lines, start=1):
        text = raw.strip()
        if not text or text[0] in "%!#":
            continue
        vals = _leading_numbers(text)
        if len(vals) < 2:
            raise DataFormatError(f"expected two numbers 'y z', got {raw.strip()!r}", file=path, line=ln)
        pts.append(vals[:2])
        lns.append(ln)
    if len(pts) < 2:
        raise DataFormatError(f"{len(pts)} point(s); a profile needs at least two", file=path)
    p = np.array(pts, dtype=float)
    if not np.all(np.isfinite(p)):
        i = int(np.argmax(~np.all(np.isfinite(p), axis=1)))
        raise DataFormatError("NaN or infinity in the points", file=path, line=lns[i])
    if scale is None:
        if np.max(np.abs(p)) <= 1.0:
            scale = 1000.0
            if warn:
                warnings.warn(f"{path}: no unit in a plain-text profile and every coordinate within ±1: "
                              "read as metres (pass scale= to override)", SwitchSurfWarning,
                              stacklevel=2)
        else:
            scale = 1.0
    elif not (scale > 0 and math.isfinite(scale)):
        raise DataFormatError(f"scale = {scale!r} must be positive (mm per file unit)", file=path)
    return ProfileData(y=p[:, 0] * scale, z=p[:, 1] * scale, lines=np.array(lns), path=path,
                       scale=float(scale))
