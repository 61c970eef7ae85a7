"""The field's profile formats: CONTACT slices, SIMPACK, MiniProf, plain text.

Readers return the data exactly as the file means it, in CONTACT's own frame
and unit: lengths in mm, ``y`` lateral (to the right, seen in the running
direction), ``z`` vertical and positive *downwards* (into the rail). The
conversion to switchsurf's track frame (metres, y to the left, z up) happens
in :mod:`switchsurf.slices`, in one place.

Formats
-------
``.slcs`` — a slices file (CONTACT). After ``%`` or ``!`` comment lines and
blank lines, positional records, each a line of numbers that may be followed
by free text::

    U_OFFSET U_SCALE          u in mm = U_SCALE * (U_OFFSET + U_SLC)
    NSLC                      number of slices
    NFEAT NKINK NACCEL        features per slice, kinks, accelerations
    U_INTPOL                  1 interpolate, 2 approximate (in u)
    U_SLC 'profile-file'      NSLC lines
    P_KINK(1..NKINK)          only when NKINK > 0
    P_ACCEL(1..NACCEL)        only when NACCEL > 0
    U_SLC S_F(1..NFEAT)       NSLC lines, only when NFEAT > 1

Older files name the same records S_OFFSET, S_SCALE, S_SLC, S_INTPOL; the
reader accepts both and remembers which, so that the writer gives them back.
``S_F`` are feature positions in mm of summed chord length along the slice
from its first point; a negative value marks a feature (and the part it
bounds) as absent in that slice; a large last value (999) means "to the end of
the profile". Profile file names are relative to the folder of the slices file.

``.prr`` / ``.prw`` — SIMPACK rail / wheel profile. ``!`` comments,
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
handled, and reported, by the slice cleaning in :mod:`switchsurf.slices`.
SIMPACK's z points into the rail (downwards), as CONTACT's does.

``.ban`` / ``.whl`` — MiniProf ASCII. ``Key=Value`` header lines, a blank line,
then columns of numbers as named by ``ColumnDef`` (default ``X,Y``; ``X`` is
y, ``Y`` is z, in mm). A data line may start with a ``"`` mark (MiniProf flags
some points so); the mark is recorded and the point kept. ``XOffset`` and
``YOffset`` are added; ``XYPoints``, when given, must equal the number of
points read.

``.txt`` (or any other extension) — two plain columns ``y z``. The file
carries no unit: when every coordinate lies within ±1 the values are metres
(a :class:`~switchsurf.errors.SwitchSurfWarning` says so), otherwise mm; an
explicit ``scale`` (mm per file unit) overrides the guess.
"""

from __future__ import annotations

import math
import os
import re
import warnings
from dataclasses import dataclass, field

import numpy as np

from ..errors import DataFormatError, SwitchSurfWarning

__all__ = [
    "ProfileData",
    "SlicesFile",
    "read_profile",
    "read_prr",
    "read_ban",
    "read_txt",
    "read_slcs",
    "write_prr",
    "write_slcs",
]

#: Largest last feature value that still reads "to the end of the profile"
#: is anything above the profile length; CONTACT's files use 999.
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


@dataclass(frozen=True)
class SlicesFile:
    """The contents of a ``.slcs`` file, positions already in mm.

    Attributes
    ----------
    u : ndarray, shape (nslc,)
        Slice positions in mm, ``u_scale * (u_offset + u_slc)``.
    u_slc : ndarray, shape (nslc,)
        Slice positions as written in the file (user units).
    files : tuple of str
        Profile file names as written (relative to the slices file's folder).
    features : ndarray, shape (nslc, nfeat), or None
        Feature positions ``S_F`` in mm of arc length; negative = absent.
        None when ``nfeat <= 1`` (one part over the whole profile).
    u_offset, u_scale : float
        Offset (user units) and scale (mm per user unit).
    u_intpol : int
        1 interpolate, 2 approximate in the longitudinal direction.
    kinks, accels : tuple of int
        Part numbers P (1-based) with a kink / an acceleration to part P+1.
    style : str
        ``"U"`` (current keywords) or ``"S"`` (older S_OFFSET... files).
    path : str or None
        The file read.
    slice_lines, feature_lines : tuple of int
        1-based line of each slice's file record and feature record.
    """

    u: np.ndarray
    u_slc: np.ndarray
    files: tuple
    features: np.ndarray | None
    u_offset: float = 0.0
    u_scale: float = 1.0
    u_intpol: int = 1
    kinks: tuple = ()
    accels: tuple = ()
    style: str = "U"
    path: str | None = None
    slice_lines: tuple = ()
    feature_lines: tuple = ()

    @property
    def n_slices(self):
        """Number of slices."""
        return int(self.u.size)

    @property
    def n_features(self):
        """Number of features per slice (2 when the file gives none: start and end)."""
        return 2 if self.features is None else int(self.features.shape[1])

    def profile_path(self, k):
        """Full path of the profile file of slice ``k`` (0-based)."""
        base = os.path.dirname(self.path) if self.path else ""
        return os.path.join(base, self.files[k])


# --------------------------------------------------------------------- helpers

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


# ---------------------------------------------------------------- SIMPACK

_PRR_KEYS_FLOAT = ("approx.smooth", "point.dist.min", "shift.y", "shift.z", "rotate",
                   "bound.y.min", "bound.y.max", "bound.z.min", "bound.z.max",
                   "units.len.f", "units.ang.f")


def read_prr(path, *, mirror_y=False, mirror_z=False):
    """Read a SIMPACK ``.prr`` (rail) or ``.prw`` (wheel) profile.

    Parameters
    ----------
    path : str or os.PathLike
        The file.
    mirror_y, mirror_z : bool
        Mirror in addition to what the file asks (a request and a file
        ``mirror.y = 1`` cancel, as in SIMPACK).

    Returns
    -------
    ProfileData
        Points in mm, CONTACT frame (y right, z down), in file order after
        ``inversion``; ``header`` holds every key read: those of the header
        block as ``header.version``, ``header.type``, those of the spline block
        as written (``comment``, ``units.len.f``, ``mirror.y``, ...).

    Raises
    ------
    DataFormatError
        Missing file, bad nesting of blocks, a point line that is not two or
        three numbers, no points, a non-positive ``units.len.f``, or
        ``type`` not matching the extension.
    """
    path = os.fspath(path)
    lines = _read_lines(path, "SIMPACK profile file")
    header = {}
    block = []  # stack of open blocks
    pts, wts, lns = [], [], []
    for ln, raw in enumerate(lines, start=1):
        text = raw.split("!", 1)[0].strip()
        if not text:
            continue
        if text.endswith((".begin", ".end")) and "=" not in text:
            name, _, kind = text.rpartition(".")
            if kind == "begin":
                allowed = {"header": [], "spline": [], "point": ["spline"]}
                if name not in allowed or block != allowed[name]:
                    raise DataFormatError(f"unexpected '{text}' (open blocks: {block or 'none'})",
                                          file=path, line=ln,
                                          fix="blocks are header, spline, and point inside spline")
                block.append(name)
            else:
                if not block or block[-1] != name:
                    raise DataFormatError(f"'{text}' does not close an open '{name}' block",
                                          file=path, line=ln)
                block.pop()
            continue
        if block == ["spline", "point"]:
            try:
                vals = [_to_float(t) for t in text.replace(",", " ").split()]
            except ValueError:
                raise DataFormatError(f"point line is not numbers: {raw.strip()!r}", file=path, line=ln,
                                      fix="give y z [weight] per line") from None
            if len(vals) not in (2, 3):
                raise DataFormatError(f"point line has {len(vals)} values, expected 2 (y z) or 3 (y z weight)",
                                      file=path, line=ln)
            pts.append(vals[:2])
            wts.append(vals[2] if len(vals) == 3 else math.nan)
            lns.append(ln)
            continue
        if "=" in text and block in (["header"], ["spline"]):
            key, _, value = (p.strip() for p in text.partition("="))
            if block == ["header"]:
                key = "header." + key   # the spline block has its own 'type'
            if value[:1] in "'\"":
                header[key] = value.strip("'\"")
            else:
                try:
                    header[key] = _to_float(value.split()[0])
                except (ValueError, IndexError):
                    header[key] = value
            continue
        raise DataFormatError(f"unexpected line {raw.strip()!r}", file=path, line=ln,
                              fix="SIMPACK profiles hold header/spline blocks with key = value lines")
    if block:
        raise DataFormatError(f"file ends inside the '{block[-1]}' block", file=path, line=len(lines),
                              fix="close every .begin with its .end")
    if not pts:
        raise DataFormatError("no points (point.begin ... point.end is missing or empty)", file=path)
    ext = os.path.splitext(path)[1].lower()
    ptype = header.get("header.type")
    if ext in (".prr", ".prw") and isinstance(ptype, float):
        want = 0 if ext == ".prr" else 1
        if int(ptype) != want:
            raise DataFormatError(f"header type = {int(ptype)} but a {ext} file must have type = {want}",
                                  file=path, fix="0 is a rail profile (.prr), 1 a wheel profile (.prw)")
    p = np.array(pts, dtype=float)
    y, z = p[:, 0].copy(), p[:, 1].copy()
    w = np.array(wts)
    lns = np.array(lns)

    def num(key, default):
        v = header.get(key, default)
        if not isinstance(v, float):
            raise DataFormatError(f"{key} = {v!r} is not a number", file=path)
        return v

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
                              file=path, fix="1000 for a file in mm, 1 for metres")
    scale = 1000.0 / len_f
    y, z = y * scale, z * scale
    if int(num("inversion", 0.0)) == 1:
        y, z, w, lns = y[::-1], z[::-1], w[::-1], lns[::-1]
    if y.size == 0:
        raise DataFormatError("no points left inside bound.y.min ... bound.y.max", file=path)
    weights = None if np.all(np.isnan(w)) else w
    return ProfileData(y=y, z=z, lines=lns, path=path, header=header, weights=weights, scale=scale)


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
    path = os.fspath(path)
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
           f"  units.len.f   = {_fmt(units_len_f)}", "  units.ang.f   = 1.0", "  point.begin"]
    for i in range(y.size):
        row = f"    {_fmt(y[i] * f if f != 1 else y[i])}  {_fmt(z[i] * f if f != 1 else z[i])}"
        if weights is not None:
            row += f"  {_fmt(weights[i])}"
        out.append(row)
    out += ["  point.end", "spline.end", ""]
    with open(path, "w", encoding="utf-8") as fh:
        fh.write("\n".join(out))


# ---------------------------------------------------------------- MiniProf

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
    header, cols = {}, ["X", "Y"]
    pts, lns, flags = [], [], []
    in_header = True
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
                cols = [c.strip() for c in value.split(",")]
            continue
        if "=" in text:
            raise DataFormatError(f"header line {text!r} after the data began", file=path, line=ln,
                                  fix="MiniProf headers come first, then a blank line, then the points")
        in_header = False
        vals = _leading_numbers(text)
        if len(vals) < min(len(cols), 2) or len(vals) < 2:
            raise DataFormatError(f"data line has {len(vals)} numbers, ColumnDef {','.join(cols)} needs {len(cols)}",
                                  file=path, line=ln)
        try:
            ix, iy = cols.index("X"), cols.index("Y")
        except ValueError:
            raise DataFormatError(f"ColumnDef {','.join(cols)} has no X and Y column", file=path) from None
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


# ---------------------------------------------------------------- plain text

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
                              "read as metres (pass profile_scale= to override)", SwitchSurfWarning,
                              stacklevel=2)
        else:
            scale = 1.0
    elif not (scale > 0 and math.isfinite(scale)):
        raise DataFormatError(f"scale = {scale!r} must be positive (mm per file unit)", file=path)
    return ProfileData(y=p[:, 0] * scale, z=p[:, 1] * scale, lines=np.array(lns), path=path,
                       scale=float(scale))


def read_profile(path, *, scale=None, mirror_y=False, warn=True):
    """Read one profile, choosing the reader by extension.

    ``.prr``/``.prw`` → :func:`read_prr`, ``.ban``/``.whl`` → :func:`read_ban`,
    anything else → :func:`read_txt`. ``scale`` (mm per file unit) applies to
    plain text, and multiplies the result of the other readers when given.
    """
    ext = os.path.splitext(os.fspath(path))[1].lower()
    if ext in (".prr", ".prw"):
        prof = read_prr(path, mirror_y=mirror_y)
    elif ext in (".ban", ".whl"):
        prof = read_ban(path, mirror_y=mirror_y)
    else:
        prof = read_txt(path, scale=scale, warn=warn)
        if mirror_y:
            prof = ProfileData(y=-prof.y, z=prof.z, lines=prof.lines, path=prof.path, scale=prof.scale)
        return prof
    if scale is not None:
        prof = ProfileData(y=prof.y * scale, z=prof.z * scale, lines=prof.lines, path=prof.path,
                           header=prof.header, weights=prof.weights, scale=prof.scale * scale,
                           flags=prof.flags)
    return prof


# ---------------------------------------------------------------- slices

def _records(lines):
    """(line number, text) of every non-comment, non-blank line."""
    for ln, raw in enumerate(lines, start=1):
        text = raw.strip()
        if not text or text[0] in _COMMENT:
            continue
        yield ln, text


def _parse_name(text):
    """Profile file name after the position on a slice line, quoted or not."""
    m = re.match(r"^\S+\s+(['\"])(.*?)\1", text)
    if m:
        return m.group(2)
    parts = text.split()
    # an unquoted name must look like a file name, so that trailing keyword
    # text such as "U_INTPOL (1=intpol)" is not taken for one
    if len(parts) >= 2 and ("." in parts[1] or "/" in parts[1]) and not parts[1].startswith("("):
        try:
            _to_float(parts[1])
        except ValueError:
            return parts[1]
    return None


def read_slcs(path):
    """Read a CONTACT slices file (``U_*`` or older ``S_*`` keywords).

    Parameters
    ----------
    path : str or os.PathLike
        The ``.slcs`` file.

    Returns
    -------
    SlicesFile
        Positions in mm, file names as written, feature positions in mm.

    Raises
    ------
    DataFormatError
        Missing file; a record with too few numbers; counts that do not match
        the lines (too few or too many slice or feature records); a feature
        record whose position differs from its slice line; slice positions not
        strictly increasing; ``U_INTPOL`` not 1 or 2; kink or acceleration
        numbers out of range. Each names the file and line.
    """
    path = os.fspath(path)
    lines = _read_lines(path, "slices file")
    recs = list(_records(lines))
    style = "S" if any("S_OFFSET" in raw or "S_SLC" in raw for raw in lines) and not any(
        "U_OFFSET" in raw for raw in lines) else "U"
    pos = 0

    def take(what, n_min, ints=False):
        nonlocal pos
        if pos >= len(recs):
            raise DataFormatError(f"file ends where {what} was expected", file=path, line=len(lines),
                                  fix="compare the counts NSLC, NFEAT, NKINK, NACCEL with the records")
        ln, text = recs[pos]
        vals = _leading_numbers(text)
        if len(vals) < n_min:
            raise DataFormatError(f"expected {what} ({n_min} number(s)), got {text!r}", file=path, line=ln)
        if ints and any(v != int(v) for v in vals[:n_min]):
            raise DataFormatError(f"{what} must be whole numbers, got {text!r}", file=path, line=ln)
        pos += 1
        return ln, text, vals

    p = style + "_"
    _, _, v = take(f"{p}OFFSET {p}SCALE", 2)
    u_offset, u_scale = v[0], v[1]
    if not (u_scale > 0 and math.isfinite(u_scale)):
        raise DataFormatError(f"{p}SCALE = {u_scale!r} must be positive (mm per user unit)",
                              file=path, line=recs[pos - 1][0])
    ln, _, v = take("NSLC", 1, ints=True)
    nslc = int(v[0])
    if nslc < 1:
        raise DataFormatError(f"NSLC = {nslc} must be at least 1", file=path, line=ln)
    ln, _, v = take("NFEAT NKINK NACCEL", 1, ints=True)
    nfeat = int(v[0])
    nkink = int(v[1]) if len(v) > 1 and nfeat > 1 else 0
    naccel = int(v[2]) if len(v) > 2 and nfeat > 1 else 0
    if nfeat > 1 and not (0 <= nkink <= nfeat - 2 and 0 <= naccel <= nfeat - 2):
        raise DataFormatError(f"NKINK = {nkink}, NACCEL = {naccel} must lie in 0..NFEAT-2 = {nfeat - 2}",
                              file=path, line=ln)
    u_intpol = 1
    if pos < len(recs) and _parse_name(recs[pos][1]) is None:
        ln, _, v = take(f"{p}INTPOL", 1, ints=True)
        u_intpol = int(v[0])
        if u_intpol not in (1, 2):
            raise DataFormatError(f"{p}INTPOL = {u_intpol} must be 1 (interpolate) or 2 (approximate)",
                                  file=path, line=ln)
    u_slc, files, slice_lines = [], [], []
    for k in range(nslc):
        if pos >= len(recs):
            raise DataFormatError(f"NSLC = {nslc} but the file ends after {k} slice record(s)",
                                  file=path, line=len(lines), section=k,
                                  fix="make NSLC equal to the number of 'position file' lines")
        ln, text = recs[pos]
        name = _parse_name(text)
        vals = _leading_numbers(text)
        if name is None or not vals:
            raise DataFormatError(f"NSLC = {nslc} but slice record {k + 1} is {text!r}, "
                                  "not 'position profile-file'", file=path, line=ln, section=k,
                                  fix="make NSLC equal to the number of 'position file' lines")
        pos += 1
        u_slc.append(vals[0])
        files.append(name)
        slice_lines.append(ln)
    u_slc = np.array(u_slc)
    u = u_scale * (u_offset + u_slc)
    du = np.diff(u)
    if np.any(du <= 0):
        k = int(np.argmax(du <= 0))
        raise DataFormatError(f"slice positions must increase strictly; slice {k + 1} at u = {u[k + 1]:.6g} mm "
                              f"does not exceed slice {k} at u = {u[k]:.6g} mm",
                              file=path, line=slice_lines[k + 1], section=k + 1, S=u[k + 1] / 1000,
                              fix="sort the slices by position and remove duplicates")
    kinks, accels = (), ()
    for count, what in ((nkink, "P_KINK"), (naccel, "P_ACCEL")):
        if count:
            ln, _, v = take(what, count, ints=True)
            vals = tuple(int(x) for x in v[:count])
            if any(not (1 <= x <= nfeat - 2) for x in vals):
                raise DataFormatError(f"{what} values {vals} must lie in 1..NFEAT-2 = {nfeat - 2}",
                                      file=path, line=ln)
            if what == "P_KINK":
                kinks = vals
            else:
                accels = vals
    features, feature_lines = None, ()
    if nfeat > 1:
        feats, flines = [], []
        for k in range(nslc):
            if pos >= len(recs):
                raise DataFormatError(f"NSLC = {nslc} but the file ends after {k} feature record(s)",
                                      file=path, line=len(lines), section=k,
                                      fix="give one 'position S_F(1..NFEAT)' line per slice")
            ln, text = recs[pos]
            vals = _leading_numbers(text)
            if "'" in text or '"' in text:
                raise DataFormatError(f"NSLC = {nslc} but there are more 'position file' records "
                                      f"({text!r})", file=path, line=ln,
                                      fix="make NSLC equal to the number of 'position file' lines")
            if len(vals) != nfeat + 1:
                raise DataFormatError(f"feature record of slice {k} has {len(vals) - 1} feature value(s), "
                                      f"NFEAT = {nfeat}", file=path, line=ln, section=k,
                                      fix="give the slice position and NFEAT feature positions")
            uk = u_scale * (u_offset + vals[0])
            if abs(uk - u[k]) >= 1e-3:
                raise DataFormatError(f"feature record at u = {uk:.6g} mm but slice {k} is at u = {u[k]:.6g} mm",
                                      file=path, line=ln, section=k, S=u[k] / 1000,
                                      fix="feature records follow the slice order, one per slice")
            feats.append(vals[1:])
            flines.append(ln)
            pos += 1
        features = np.array(feats, dtype=float)
        feature_lines = tuple(flines)
    if pos < len(recs):
        ln, text = recs[pos]
        raise DataFormatError(f"unexpected record {text!r} after the last expected one "
                              f"(NSLC = {nslc}, NFEAT = {nfeat})", file=path, line=ln,
                              fix="make NSLC / NFEAT match the records, or comment the line out with %")
    return SlicesFile(u=u, u_slc=u_slc, files=tuple(files), features=features, u_offset=u_offset,
                      u_scale=u_scale, u_intpol=u_intpol, kinks=kinks, accels=accels, style=style,
                      path=path, slice_lines=tuple(slice_lines), feature_lines=feature_lines)


def write_slcs(path, slices, *, comment="slices written by switchsurf"):
    """Write a :class:`SlicesFile` so that :func:`read_slcs` gives it back.

    Positions are written in the file's own user units (``u_slc``), with its
    offset, scale and keyword style; file names are written as given.
    """
    path = os.fspath(path)
    p = slices.style + "_"
    unit = "mm" if slices.u_scale == 1 else ("m" if slices.u_scale == 1000 else "usr")
    out = [f"% {comment}", "",
           f"  {_fmt(slices.u_offset)}  {_fmt(slices.u_scale)}   {p}OFFSET [usr], {p}SCALE [mm/usr],  usr = {unit}",
           f"  {slices.n_slices}             NSLC",
           f"  {slices.n_features if slices.features is not None else 1}  {len(slices.kinks)}  "
           f"{len(slices.accels)}       NFEAT, NKINK, NACCEL",
           f"  {slices.u_intpol}             {p}INTPOL (1=intpol, 2=approx)", "",
           f"%  - slice positions {p}SLC [usr] and filenames RFNAME per slice", ""]
    for k in range(slices.n_slices):
        name = slices.files[k].replace("'", "")
        out.append(f"  {_fmt(slices.u_slc[k])}   '{name}'")
    out.append("")
    if slices.kinks:
        out.append("  " + "  ".join(str(x) for x in slices.kinks) + "    P_KINK(ik)")
    if slices.accels:
        out.append("  " + "  ".join(str(x) for x in slices.accels) + "    P_ACCEL(ia)")
    if slices.features is not None:
        out += ["", f"%  - S_F positions per slice:  {p}SLC [usr]  S_F [mm], F = 1 .. NFEAT", ""]
        for k in range(slices.n_slices):
            out.append(f"  {_fmt(slices.u_slc[k])}   " + "  ".join(_fmt(x) for x in slices.features[k]))
    out.append("")
    with open(path, "w", encoding="utf-8") as fh:
        fh.write("\n".join(out))
