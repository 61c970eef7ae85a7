"""SIMPACK rail and wheel profiles (``.prr``, ``.prw``): reading and writing.

``.prr`` / ``.prw`` — SIMPACK rail / wheel profile. ``!`` comments, and
lines beginning with ``%`` (comment lines, also inside the point block),
``header.begin … header.end`` (``version``, ``type`` 0 rail, 1 wheel) and
``spline.begin … spline.end`` with ``key = value`` lines and a
``point.begin … point.end`` block of two columns ``y z`` (a third, a spline
weight, may follow). The keys that change the points are applied in
SIMPACK's order: ``shift.y``/``shift.z`` (added, file units),
``rotate`` (about the x axis, angle in ``units.ang.f`` units per radian:
``y' = y cos a − z sin a``, ``z' = y sin a + z cos a``),
``bound.y.min/max`` (points outside are removed; ignored when min >= max),
``bound.z.min/max`` (z clipped to the interval; ignored when min >= max),
``mirror.y``/``mirror.z`` (sign change), ``units.len.f`` (file length units
per metre: mm = 1000 · value / units.len.f), and ``inversion`` (1 reverses the
point order). ``point.dist.min`` is recorded but not applied: close points are
handled, and reported, by the slice cleaning in :func:`switchsurf.io.slcs.read_slices`.
SIMPACK's z points into the rail (downwards), as CONTACT's does: the file is
taken as written, its orientation never guessed (as CONTACT reads it).
Numbers are parsed by ``parse_numbers`` in ``switchsurf.io._text``: decimal
commas are read only with ``decimal=","``.
"""

from __future__ import annotations

import math
import os
from typing import NamedTuple

import numpy as np

from ..validate import flag
from ..errors import DataFormatError
from ..files import as_path, atomic_write
from ._text import ProfileData, check_decimal, format_float, parse_numbers, read_lines
from .orientation import check_mirror, check_smooth, smoothed, warn_notes

__all__ = ["read_prr", "write_prr"]


#: The blocks of a SIMPACK profile: each name, and the blocks it must lie in.
_BLOCKS = {"header": [], "spline": [], "point": ["spline"]}


class _Content(NamedTuple):
    """What the blocks of a SIMPACK profile hold, as written."""

    header: dict        # key -> value (float, or str when not one number); header keys as 'header.<key>'
    header_lines: dict  # key -> its 1-based line
    points: list        # (y, z) of each point line, file units
    weights: list       # third column of each point line, NaN when absent
    lines: list         # 1-based line of each point


class _Points(NamedTuple):
    """The points after the keys that change them, in mm."""

    y: np.ndarray
    z: np.ndarray
    weights: np.ndarray
    lines: np.ndarray
    scale: float        # mm per file length unit


def _open_or_close(text, block, path, ln):
    """Apply a ``<name>.begin`` / ``<name>.end`` line to the stack of open blocks."""
    name, _, kind = text.rpartition(".")
    if kind == "begin":
        if name not in _BLOCKS or block != _BLOCKS[name]:
            raise DataFormatError(f"unexpected '{text}' (open blocks: {block or 'none'})",
                                  file=path, line=ln,
                                  fix="blocks are header, spline, and point inside spline")
        block.append(name)
    else:
        if not block or block[-1] != name:
            raise DataFormatError(f"'{text}' does not close an open '{name}' block",
                                  file=path, line=ln)
        block.pop()


def _point_line(text, raw, path, ln, decimal):
    """One line of the point block, ``y z`` or ``y z weight``: ([y, z], weight or NaN)."""
    vals, rest = parse_numbers(text, decimal=decimal, file=path, line=ln)
    if rest:
        raise DataFormatError(f"point line is not numbers: {raw.strip()!r}", file=path, line=ln,
                              fix="give y z [weight] per line") from None
    if len(vals) not in (2, 3):
        raise DataFormatError(f"point line has {len(vals)} values, expected 2 (y z) or 3 (y z weight)",
                              file=path, line=ln, fix="give y z [weight] per line")
    return vals[:2], (vals[2] if len(vals) == 3 else math.nan)


def _key_line(text, block, path, ln, decimal):
    """One ``key = value`` line of the header or spline block: (key, a number or the text as written)."""
    key, _, value = (p.strip() for p in text.partition("="))
    if block == ["header"]:
        key = "header." + key   # the spline block has its own 'type'
    if value[:1] in "'\"":
        return key, value.strip("'\"")
    vals, rest = parse_numbers(value, decimal=decimal, file=path, line=ln)
    return key, (vals[0] if len(vals) == 1 and not rest else value)


def _read_blocks(lines, path, decimal):
    """The keys and points of the header and spline blocks, the nesting checked."""
    content = _Content({}, {}, [], [], [])
    block = []  # stack of open blocks
    for ln, raw in enumerate(lines, start=1):
        text = raw.split("!", 1)[0].strip()
        if not text or text.startswith("%"):
            continue
        if text.endswith((".begin", ".end")) and "=" not in text:
            _open_or_close(text, block, path, ln)
        elif block == ["spline", "point"]:
            yz, weight = _point_line(text, raw, path, ln, decimal)
            content.points.append(yz)
            content.weights.append(weight)
            content.lines.append(ln)
        elif "=" in text and block in (["header"], ["spline"]):
            key, value = _key_line(text, block, path, ln, decimal)
            content.header_lines[key] = ln
            content.header[key] = value
        else:
            raise DataFormatError(f"unexpected line {raw.strip()!r}", file=path, line=ln,
                                  fix="SIMPACK profiles hold header/spline blocks with key = value lines")
    if block:
        raise DataFormatError(f"file ends inside the '{block[-1]}' block", file=path, line=len(lines),
                              fix="close every .begin with its .end")
    return content


def _check_points_and_type(content, path):
    """Some points, and a header ``type`` that is 0 or 1 and matches a .prr / .prw extension."""
    if not content.points:
        raise DataFormatError("no points (point.begin ... point.end is missing or empty)", file=path,
                              fix="give the points 'y z' between point.begin and point.end in the spline block")
    ext = os.path.splitext(path)[1].lower()
    ptype = content.header.get("header.type")
    if ptype is not None and ptype not in (0.0, 1.0):
        raise DataFormatError(f"header type = {ptype!r} is neither 0 (rail) nor 1 (wheel)", file=path,
                              line=content.header_lines.get("header.type"),
                              fix="0 is a rail profile (.prr), 1 a wheel profile (.prw)")
    if ext in (".prr", ".prw") and isinstance(ptype, float):
        want = 0 if ext == ".prr" else 1
        if ptype != want:
            raise DataFormatError(f"header type = {ptype:g} but a {ext} file must have type = {want}",
                                  file=path, line=content.header_lines.get("header.type"),
                                  fix="0 is a rail profile (.prr), 1 a wheel profile (.prw)")


def _key_number(content, key, default, path):
    """The number a spline key gives (``default`` when absent); refused when it is text."""
    v = content.header.get(key, default)
    if not isinstance(v, float):
        raise DataFormatError(f"{key} = {v!r} is not a number", file=path, line=content.header_lines.get(key),
                              fix=f"write {key} = <number>")
    return v


def _apply_keys(content, path, mirror_y, mirror_z):
    """The points after the keys that change them, in SIMPACK's order (see the module docstring)."""
    def num(key, default):
        return _key_number(content, key, default, path)

    p = np.array(content.points, dtype=float)
    y, z = p[:, 0].copy(), p[:, 1].copy()
    w = np.array(content.weights)
    lns = np.array(content.lines)
    y += num("shift.y", 0.0)
    z += num("shift.z", 0.0)
    ang_f = num("units.ang.f", 1.0)
    a = num("rotate", 0.0) / ang_f
    if a != 0.0:
        y, z = y * math.cos(a) - z * math.sin(a), y * math.sin(a) + z * math.cos(a)
    ymin, ymax = num("bound.y.min", 1.0), num("bound.y.max", 0.0)
    if ymin < ymax:
        keep = (y >= ymin) & (y <= ymax)
        y, z, w, lns = y[keep], z[keep], w[keep], lns[keep]
    zmin, zmax = num("bound.z.min", 1.0), num("bound.z.max", 0.0)
    if zmin < zmax:
        z = np.clip(z, zmin, zmax)
    if (int(num("mirror.y", 0.0)) == 1) != bool(mirror_y):
        y = -y
    if (int(num("mirror.z", 0.0)) == 1) != bool(mirror_z):
        z = -z
    len_f = num("units.len.f", 1.0)
    if not (len_f > 0 and math.isfinite(len_f)):
        raise DataFormatError(f"units.len.f = {len_f!r} must be a positive number (file units per metre)",
                              file=path, line=content.header_lines.get("units.len.f"),
                              fix="1000 for a file in mm, 1 for metres")
    scale = 1000.0 / len_f
    y, z = y * scale, z * scale
    if int(num("inversion", 0.0)) == 1:
        y, z, w, lns = y[::-1], z[::-1], w[::-1], lns[::-1]
    return _Points(y, z, w, lns, scale)


def read_prr(path, *, mirror_y=None, mirror_z=None, smooth=None, warn=True, decimal=None):
    """Read a SIMPACK ``.prr`` (rail) or ``.prw`` (wheel) profile, taken as written (CONTACT's frame, mm, z down).

    Parameters
    ----------
    path : str or os.PathLike
        The file.
    mirror_y, mirror_z : bool or None
        True: mirror in addition to what the file asks (a request and a file
        ``mirror.y = 1`` cancel, as in SIMPACK). None (default) or False:
        as the file says. Nothing is guessed: SIMPACK's z points into the
        rail already, and a concave profile (a groove rail) must not be
        turned over by a rule made for rail heads
        (:mod:`switchsurf.io.orientation`).
    smooth : float or None
        CONTACT's λ: the profile, repaired, is smoothed by
        :func:`switchsurf.smoothing.smooth_profile` (mm). None: not smoothed.
    warn : bool
        Warn, once, the repairs made for ``smooth``; False leaves them in
        ``notes`` for the caller.
    decimal : {None, ".", ","}
        How commas are read (see ``parse_numbers`` in ``switchsurf.io._text``):
        None refuses a comma that could be a decimal comma, naming the line;
        ``","`` reads decimal commas; ``"."`` takes commas for column separators.

    Returns
    -------
    ProfileData
        Points in mm, CONTACT frame (y right, z down), in file order after
        ``inversion``; ``header`` holds every key read: those of the header
        block as ``header.version``, ``header.type``, those of the spline block
        as written (``comment``, ``units.len.f``, ``mirror.y``, ...);
        ``header_lines`` the line of each.

    Raises
    ------
    DataFormatError
        Missing file, bad nesting of blocks, a point line that is not two or
        three numbers, a decimal comma without ``decimal=","``, no points, a
        non-positive ``units.len.f``, or ``type`` not matching the extension
        (naming the line of ``type``); a bad ``mirror_y``, ``mirror_z``,
        ``smooth`` or ``warn``.
    ProfileError
        With ``smooth``: a profile that cannot be repaired
        (:func:`switchsurf.cleaning.clean_profile`).
    """
    path = as_path(path)
    mirror_y = bool(check_mirror(mirror_y, "mirror_y", file=path))
    mirror_z = bool(check_mirror(mirror_z, "mirror_z", file=path))
    smooth = check_smooth(smooth, file=path)
    warn = flag(warn, "warn", error=DataFormatError, file=path)
    decimal = check_decimal(decimal, file=path)
    content = _read_blocks(read_lines(path, "SIMPACK profile file"), path, decimal)
    _check_points_and_type(content, path)
    pts = _apply_keys(content, path, mirror_y, mirror_z)
    if pts.y.size == 0:
        raise DataFormatError("no points left inside bound.y.min ... bound.y.max", file=path)
    weights = None if np.all(np.isnan(pts.weights)) else pts.weights
    prof = ProfileData(y=pts.y, z=pts.z, lines=pts.lines, path=path, header=content.header, weights=weights,
                       scale=pts.scale, header_lines=content.header_lines)
    wheel = content.header.get("header.type") == 1.0 or os.path.splitext(path)[1].lower() == ".prw"
    prof = smoothed(prof, smooth, "wheel" if wheel else "rail")
    if warn:
        warn_notes(prof)
    return prof


def write_prr(path, y, z, *, comment="", wheel=None, units_len_f=1000.0, weights=None):
    """Write a SIMPACK profile that :func:`read_prr` reads back exactly.

    Parameters
    ----------
    path : str or os.PathLike
        Output file; ``.prw`` writes a wheel (type 1), anything else a rail.
    y, z : array_like, shape (n,)
        Points in mm, CONTACT frame (y right, z down).
    comment : str
        Written as the ``comment`` key (single quotes are replaced).
    wheel : bool, optional
        Overrides the type taken from the extension.
    units_len_f : float
        File length units per metre; points are written as
        ``value = y * units_len_f / 1000`` (1000: the file is in mm, exact).
    weights : array_like, shape (n,), optional
        Third column.
    """
    path = as_path(path)
    y = np.asarray(y, dtype=float)
    z = np.asarray(z, dtype=float)
    if y.shape != z.shape or y.ndim != 1:
        raise DataFormatError(f"y and z must be 1-d of equal length, got {y.shape} and {z.shape}", file=path)
    if wheel is None:
        wheel = os.path.splitext(path)[1].lower() == ".prw"
    f = units_len_f / 1000.0
    out = ["header.begin", "  version  = 1", f"  type     = {1 if wheel else 0}", "header.end",
           "spline.begin", "  approx.smooth = 0.0",
           "  comment       = '" + str(comment).replace("'", "`") + "'",
           f"  units.len.f   = {format_float(units_len_f)}", "  units.ang.f   = 1.0", "  point.begin"]
    for i in range(y.size):
        row = f"    {format_float(y[i] * f if f != 1 else y[i])}  {format_float(z[i] * f if f != 1 else z[i])}"
        if weights is not None:
            row += f"  {format_float(weights[i])}"
        out.append(row)
    out += ["  point.end", "spline.end", ""]

    with atomic_write(path) as fh:
        fh.write("\n".join(out))
