"""Shared pieces of the field's text formats: numbers, lines, the profile record.

Readers of the field's formats return data exactly as the file means it, in
CONTACT's own frame and unit: lengths in mm, ``y`` lateral (to the right,
seen in the running direction), ``z`` vertical and positive *downwards*
(into the rail). The conversion to switchsurf's track frame (metres, y to
the left, z up) happens in one place, :func:`switchsurf.io.slcs.read_slices`
(and, for wheels, the wheel reader).
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

import numpy as np

from ..validate import choice
from ..errors import DataFormatError

__all__ = ["ProfileData", "parse_numbers", "check_decimal", "DECIMALS", "COMMENT_MARKS", "NUMBER", "to_float",
           "read_lines", "format_float"]

#: The characters that begin a comment line in CONTACT's slices files (``%``, ``!``).
COMMENT_MARKS = ("%", "!")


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
    header_lines : dict
        1-based line of each header key, for messages.
    notes : tuple of str
        What the reader did beyond reading, one sentence each, for the one
        warning of the file: a repair (``XYPoints`` one off, a zig-zag
        merged), z mirrored by the automatic rule, a unit guessed, smoothing.
    """

    y: np.ndarray
    z: np.ndarray
    lines: np.ndarray
    path: str | None = None
    header: dict = field(default_factory=dict)
    weights: np.ndarray | None = None
    scale: float = 1.0
    flags: np.ndarray | None = None
    header_lines: dict = field(default_factory=dict)
    notes: tuple = ()

    @property
    def n_points(self):
        """Number of points."""
        return int(self.y.size)


#: One number as the field's files write it: optional sign, digits with a decimal point, an
#: exponent (``e``, or Fortran's ``d``).
_NUM = r"[+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eEdD][+-]?\d+)?"
#: A whole token that is one such number (``NUMBER.match(token)``): what the native tables accept
#: in a cell, and :func:`to_float` in a word.
NUMBER = re.compile(_NUM + r"$")
_NUMBER_AT = re.compile(_NUM)
#: The same with a decimal comma (``decimal=","``).
_NUMBER_COMMA_AT = re.compile(r"[+-]?(?:\d+(?:,\d*)?|,\d+)(?:[eEdD][+-]?\d+)?")
#: A line of numbers separated by blanks only: the common case, read without a scan.
_PLAIN_LINE = re.compile(rf"\s*{_NUM}(?:\s+{_NUM})*\s*$")
_END = re.compile(r"[\s,;]|$")
_END_COMMA = re.compile(r"[\s;]|$")
_INTEGER = re.compile(r"[+-]?\d+$")
_DIGITS_AFTER = re.compile(r"\d+(?:[eEdD][+-]?\d+)?(?=[\s,;]|$)")
_THOUSANDS_AFTER = re.compile(r"\d{3}\.")
_POINT_NUMBER = re.compile(r"[+-]?\d*\.\d*(?:[eEdD][+-]?\d+)?$")
_NOT_FINITE = {"nan", "inf", "infinity", "1.#inf", "1.#qnan", "1.#ind"}

#: The values ``decimal=`` takes: None (points; a comma that could be a decimal one is refused),
#: ``"."`` (commas separate columns), ``","`` (commas are decimal separators).
DECIMALS = (None, ".", ",")


def to_float(token):
    """One number token, written with a decimal point, as a float.

    Parameters
    ----------
    token : str
        One word, without blanks: a number as :data:`NUMBER` describes it
        (sign, digits, decimal point, an exponent with ``e`` or Fortran's ``d``).

    Returns
    -------
    float

    Raises
    ------
    ValueError
        When ``token`` is not such a number (``nan``, ``1,5`` and ``0x10`` are not).
    """
    if not NUMBER.match(token):
        raise ValueError(token)
    return float(token.replace("d", "e").replace("D", "e"))


def check_decimal(decimal, *, file=None, error=DataFormatError):
    """``decimal`` if it is one of :data:`DECIMALS`, else a :class:`DataFormatError` (naming ``file``)."""
    return choice(decimal, "decimal", DECIMALS, error=error, file=file)


def parse_numbers(text, *, decimal=None, file=None, line=None):
    """The numbers at the start of a line of a profile or slices file, by one rule for every format.

    Parameters
    ----------
    text : str
        The line (comments already removed by the caller where its format has them).
    decimal : {None, ".", ","}
        How a comma is read. None: columns are separated by blanks, commas or
        semicolons and the decimal separator is a point; a comma that could be
        a decimal comma (``12,5``: one integer, a comma, digits) is refused, for
        it is either 12.5 or the two numbers 12 and 5. ``"."``: commas separate
        columns, always. ``","``: commas are decimal separators, columns are
        separated by blanks or semicolons, and a number written with a point is
        refused.
    file, line : optional
        Where the line is, for messages.

    Returns
    -------
    values : list of float
        The numbers, in order.
    rest : str
        The text after the last number, stripped ("" when the line held only
        numbers): trailing words some formats allow (``NSLC``), and others refuse.

    Raises
    ------
    DataFormatError
        A comma that could be a decimal one (with ``decimal=None``); a number
        with a point when ``decimal=","``; a NaN or infinity; naming the file
        and line.
    """
    if "," not in text and ";" not in text and (decimal != "," or "." not in text) and _PLAIN_LINE.match(text):
        tokens = text.split()
        if "d" in text or "D" in text:
            tokens = [t.replace("d", "e").replace("D", "e") for t in tokens]
        return [float(t) for t in tokens], ""
    where = dict(file=file, line=line)
    number_at = _NUMBER_COMMA_AT if decimal == "," else _NUMBER_AT
    end_at = _END_COMMA if decimal == "," else _END
    seps = " \t\r\n\f\v;" if decimal == "," else " \t\r\n\f\v;,"
    values, pos, n = [], 0, len(text)
    while True:
        while pos < n and text[pos] in seps:
            pos += 1
        if pos >= n:
            return values, ""
        m = number_at.match(text, pos)
        if not m or not end_at.match(text, m.end()):
            word = re.split(r"[\s;]", text[pos:], maxsplit=1)[0]
            if word.rstrip(",").lstrip("+-").lower() in _NOT_FINITE:
                raise DataFormatError(f"{word.rstrip(',')!r} in the numbers: NaN and infinity are not allowed",
                                      **where, fix="remove the point or give its finite value")
            if decimal == "," and _POINT_NUMBER.match(word):
                raise DataFormatError(f"{word!r} is written with a decimal point, but decimal=',' was given",
                                      **where, fix="pass decimal=None (the default) for a file with decimal "
                                                   "points")
            if decimal == "," and m and text[m.end():m.end() + 1] == ",":
                raise DataFormatError(f"{word!r} is not a number: with decimal=',' a comma is the decimal "
                                      "separator, and columns are separated by blanks or ';'", **where,
                                      fix="pass decimal='.' if the commas separate columns")
            return values, text[pos:].strip()
        tok = m.group(0)
        pos = m.end()
        if decimal is None and pos < n and text[pos] == "," and _INTEGER.match(tok):
            after = _DIGITS_AFTER.match(text, pos + 1)
            thousands = len(tok.lstrip("+-")) <= 3 and _THOUSANDS_AFTER.match(text, pos + 1)
            if thousands and not after:
                m2 = _NUMBER_AT.match(text, pos + 1)
                b = m2.group(0) if m2 else text[pos + 1:pos + 4]
                raise DataFormatError(
                    f"comma as a thousands separator? {tok},{b} could be the number {tok}{b} or the two "
                    f"numbers {tok} and {b}", **where,
                    fix="write the numbers without thousands separators, or pass decimal='.' if the commas "
                        "separate columns")
            if after:
                b = after.group(0)
                raise DataFormatError(
                    f"comma decimal separator? {tok},{b} could be the number {tok}.{b} written with a "
                    f"decimal comma, or the two numbers {tok} and {b}", **where,
                    fix="pass decimal=',' if commas are decimal separators in this file, decimal='.' if "
                        "they separate columns")
        if decimal == ",":
            tok = tok.replace(",", ".")
        values.append(float(tok.replace("d", "e").replace("D", "e")))


def read_lines(path, what):
    """The lines of a text file: UTF-8 (a byte-order mark dropped), or UTF-16 with its mark.

    Parameters
    ----------
    path : str
        The file.
    what : str
        What the file is, for messages (``"slices file"``, ``"profile file"``).

    Returns
    -------
    list of str
        The lines, without their line ends; undecodable bytes replaced.

    Raises
    ------
    DataFormatError
        The file is missing, is a folder, or holds NUL bytes (a binary file),
        naming ``path``.
    """
    try:
        with open(path, "rb") as fh:
            data = fh.read()
    except FileNotFoundError:
        raise DataFormatError(f"{what} not found", file=path,
                              fix="check the file name and the folder it is looked for in") from None
    except IsADirectoryError:
        raise DataFormatError(f"{what} is a folder, not a file", file=path) from None
    if data.startswith((b"\xff\xfe", b"\xfe\xff")):
        text = data.decode("utf-16", errors="replace")
    else:
        text = data.decode("utf-8-sig", errors="replace")
    if "\x00" in text:
        raise DataFormatError(f"{what} holds NUL bytes: a binary file, not text", file=path,
                              fix="give the profile as a text file")
    return text.splitlines()


def format_float(x):
    """Shortest text that reads back as the same double, as the writers write numbers.

    Parameters
    ----------
    x : float or number-like

    Returns
    -------
    str
        ``repr(float(x))``: ``0.1`` for 0.1, ``1e-05`` for 1e-5.
    """
    return repr(float(x))
