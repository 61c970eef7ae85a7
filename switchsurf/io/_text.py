"""Shared pieces of the field's text formats: numbers, lines, the profile record.

Readers of the field's formats return data exactly as the file means it, in
CONTACT's own frame and unit: lengths in mm, ``y`` lateral (to the right,
seen in the running direction), ``z`` vertical and positive *downwards*
(into the rail). The conversion to switchsurf's track frame (metres, y to
the left, z up) happens in one place, :func:`switchsurf.io.slcs.read_slices`
(and, for wheels, the wheel reader).
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field

import numpy as np

from ..errors import DataFormatError

__all__ = ["ProfileData"]

_COMMENT = ("%", "!")


@dataclass(frozen=True)
class ProfileData:
    """Points of one profile as its file means them (CONTACT frame, mm).

    Attributes
    ----------
    y, z : ndarray, shape (n,)
        Lateral (to the right) and vertical (downwards) coordinates in mm,
        after the modifications the file itself asks for.
    lines : ndarray of int, shape (n,)
        1-based line number in ``path`` of each point, for error messages.
    path : str or None
        The file read.
    header : dict
        Header keys and values as read (strings or floats).
    weights : ndarray, shape (n,), or None
        Third column of a SIMPACK point block, when present.
    scale : float
        mm per file length unit that was applied.
    flags : ndarray of bool, shape (n,), or None
        MiniProf ``"`` marks.
    """

    y: np.ndarray
    z: np.ndarray
    lines: np.ndarray
    path: str | None = None
    header: dict = field(default_factory=dict)
    weights: np.ndarray | None = None
    scale: float = 1.0
    flags: np.ndarray | None = None

    @property
    def n_points(self):
        """Number of points."""
        return int(self.y.size)


_NUMBER = re.compile(r"^[+-]?(\d+\.?\d*|\.\d+)([eEdD][+-]?\d+)?$")


def _to_float(token):
    if not _NUMBER.match(token):
        raise ValueError(token)
    return float(token.replace("d", "e").replace("D", "e"))


def _leading_numbers(text):
    """The numbers at the start of a line, stopping at the first other token."""
    tokens = text.replace(",", " ").split()
    if len(tokens) == 2:  # fast path for point lines
        try:
            values = [float(tokens[0]), float(tokens[1])]
            if all(map(math.isfinite, values)):
                return values
        except ValueError:
            pass
    values = []
    for token in tokens:
        try:
            values.append(_to_float(token))
        except ValueError:
            break
    return values


def _read_lines(path, what):
    try:
        with open(path, encoding="utf-8", errors="replace") as fh:
            return fh.read().splitlines()
    except FileNotFoundError:
        raise DataFormatError(f"{what} not found", file=path,
                              fix="check the file name and the folder it is looked for in") from None
    except IsADirectoryError:
        raise DataFormatError(f"{what} is a folder, not a file", file=path) from None


def _fmt(x):
    """Shortest text that reads back as the same double."""
    return repr(float(x))
