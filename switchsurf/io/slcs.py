"""CONTACT slices files (``.slcs``): the raw file, and the slice set it describes.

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

:func:`read_slcs` / :func:`write_slcs` read and write the file as it is
(:class:`SlicesFile`, positions in mm); :func:`read_slices` /
:func:`write_slices` go between a slices file with its profile files and a
:class:`~switchsurf.surfaces.parts.SliceSet` in switchsurf's track frame
(metres, y to the left, z up), converting and cleaning in this one place.
"""

from __future__ import annotations

import math
import os
import re
import warnings
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from ..validate import choice
from ..errors import DataFormatError, ProfileError, SurfaceError, SwitchSurfWarning
from ..files import as_path, atomic_write
from ..progress import as_progress
from ..surfaces.parts import PartsSurface, SliceSet
from ..surfaces.readers import register_reader
from ._text import COMMENT_MARKS, check_decimal, format_float, parse_numbers, read_lines, to_float
from ..cleaning import clean_profile
from .orientation import check_mirror, check_smooth, smooth_points
from .plain import METRES_GUESS, check_scale
from .profile_files import FORMAT_READERS, profile_kind, read_profile
from .simpack import write_prr

__all__ = ["SlicesFile", "read_slcs", "write_slcs", "read_slices", "write_slices", "surface_from_slices"]


@dataclass(frozen=True)
class SlicesFile:
    """The contents of a ``.slcs`` file, positions already in mm.

    Made by :func:`read_slcs`; each parameter is kept as the attribute of
    that name.

    Parameters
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
        """Full path of the profile file of slice ``k`` (0-based).

        Parameters
        ----------
        k : int
            Slice index, 0 to ``n_slices - 1``.

        Returns
        -------
        str
            ``files[k]`` joined to the folder of ``path`` (as written when
            the file has no path).
        """
        base = os.path.dirname(self.path) if self.path else ""
        return os.path.join(base, self.files[k])


def _records(lines):
    """(line number, text) of every non-comment, non-blank line."""
    for ln, raw in enumerate(lines, start=1):
        text = raw.strip()
        if not text or text[0] in COMMENT_MARKS:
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
            to_float(parts[1])
        except ValueError:
            return parts[1]
    return None


def _keyword_style(lines):
    """``"S"`` for an older file (S_OFFSET, S_SLC and no U_OFFSET), else ``"U"``."""
    older = any("S_OFFSET" in raw or "S_SLC" in raw for raw in lines)
    return "S" if older and not any("U_OFFSET" in raw for raw in lines) else "U"


class _Records:
    """The records of a slices file, taken in the order the format gives them.

    Holds the file's name and length for messages, and how commas are read;
    :meth:`take` and :meth:`slice_record` parse the next record's numbers.
    """

    def __init__(self, path, lines, decimal):
        self.path, self.n_lines, self.decimal = path, len(lines), decimal
        self.recs = list(_records(lines))
        self.pos = 0

    def next_record(self):
        """(line, text) of the next record, or None at the end of the file."""
        return self.recs[self.pos] if self.pos < len(self.recs) else None

    def advance(self):
        """Move on past the record :meth:`slice_record` returned."""
        self.pos += 1

    def take(self, what, n_min, ints=False):
        """The next record, holding at least ``n_min`` numbers: (line, text, numbers); moves on."""
        if self.pos >= len(self.recs):
            raise DataFormatError(f"file ends where {what} was expected", file=self.path, line=self.n_lines,
                                  fix="compare the counts NSLC, NFEAT, NKINK, NACCEL with the records")
        ln, text = self.recs[self.pos]
        vals = parse_numbers(text, decimal=self.decimal, file=self.path, line=ln)[0]
        if len(vals) < n_min:
            raise DataFormatError(f"expected {what} ({n_min} number(s)), got {text!r}", file=self.path, line=ln)
        if ints and any(v != int(v) for v in vals[:n_min]):
            raise DataFormatError(f"{what} must be whole numbers, got {text!r}", file=self.path, line=ln)
        self.pos += 1
        return ln, text, vals

    def slice_record(self, k, nslc, kind, fix):
        """The k-th slice's record of ``kind``: (line, text, leading numbers); the caller moves on."""
        if self.pos >= len(self.recs):
            raise DataFormatError(f"NSLC = {nslc} but the file ends after {k} {kind} record(s)",
                                  file=self.path, line=self.n_lines, section=k, fix=fix)
        ln, text = self.recs[self.pos]
        return ln, text, parse_numbers(text, decimal=self.decimal, file=self.path, line=ln)[0]


class _Header(NamedTuple):
    """The counts and settings that open a slices file."""

    style: str          # "U" or "S": the keywords' prefix
    u_offset: float
    u_scale: float
    nslc: int
    nfeat: int
    nkink: int
    naccel: int
    u_intpol: int


class _SliceLines(NamedTuple):
    """The NSLC 'position profile-file' records."""

    u_slc: np.ndarray   # positions as written (user units)
    u: np.ndarray       # positions in mm
    files: tuple
    lines: tuple


def _read_header(recs, style):
    """U_OFFSET U_SCALE, NSLC, NFEAT NKINK NACCEL and the optional U_INTPOL, each checked."""
    p, path = style + "_", recs.path
    ln, _, v = recs.take(f"{p}OFFSET {p}SCALE", 2)
    u_offset, u_scale = v[0], v[1]
    if not (u_scale > 0 and math.isfinite(u_scale)):
        raise DataFormatError(f"{p}SCALE = {u_scale!r} must be positive (mm per user unit)",
                              file=path, line=ln)
    ln, _, v = recs.take("NSLC", 1, ints=True)
    nslc = int(v[0])
    if nslc < 1:
        raise DataFormatError(f"NSLC = {nslc} must be at least 1", file=path, line=ln)
    ln, _, v = recs.take("NFEAT NKINK NACCEL", 1, ints=True)
    nfeat = int(v[0])
    nkink = int(v[1]) if len(v) > 1 and nfeat > 1 else 0
    naccel = int(v[2]) if len(v) > 2 and nfeat > 1 else 0
    if nfeat > 1 and not (0 <= nkink <= nfeat - 2 and 0 <= naccel <= nfeat - 2):
        raise DataFormatError(f"NKINK = {nkink}, NACCEL = {naccel} must lie in 0..NFEAT-2 = {nfeat - 2}",
                              file=path, line=ln)
    u_intpol = 1
    # U_INTPOL may be left out: the next record is then already a slice line
    following = recs.next_record()
    if following is not None and _parse_name(following[1]) is None:
        ln, _, v = recs.take(f"{p}INTPOL", 1, ints=True)
        u_intpol = int(v[0])
        if u_intpol not in (1, 2):
            raise DataFormatError(f"{p}INTPOL = {u_intpol} must be 1 (interpolate) or 2 (approximate)",
                                  file=path, line=ln)
    return _Header(style, u_offset, u_scale, nslc, nfeat, nkink, naccel, u_intpol)


def _read_slice_lines(recs, head):
    """The NSLC slice records 'position profile-file', positions converted to mm."""
    u_slc, files, slice_lines = [], [], []
    for k in range(head.nslc):
        ln, text, vals = recs.slice_record(k, head.nslc, "slice",
                                           "make NSLC equal to the number of 'position file' lines")
        name = _parse_name(text)
        if name is None or not vals:
            raise DataFormatError(f"NSLC = {head.nslc} but slice record {k + 1} is {text!r}, "
                                  "not 'position profile-file'", file=recs.path, line=ln, section=k,
                                  fix="make NSLC equal to the number of 'position file' lines")
        recs.advance()
        u_slc.append(vals[0])
        files.append(name)
        slice_lines.append(ln)
    u_slc = np.array(u_slc)
    u = head.u_scale * (head.u_offset + u_slc)
    return _SliceLines(u_slc, u, tuple(files), tuple(slice_lines))


def _check_increasing(slices, path):
    """Slice positions must increase strictly (CONTACT interpolates in u between them)."""
    u = slices.u
    du = np.diff(u)
    if np.any(du <= 0):
        k = int(np.argmax(du <= 0))
        raise DataFormatError(f"slice positions must increase strictly; slice {k + 1} at u = {u[k + 1]:.6g} mm "
                              f"does not exceed slice {k} at u = {u[k]:.6g} mm",
                              file=path, line=slices.lines[k + 1], section=k + 1, S=u[k + 1] / 1000,
                              fix="sort the slices by position and remove duplicates")


def _read_part_numbers(recs, head, what, count):
    """The P_KINK or P_ACCEL record: ``count`` part numbers in 1..NFEAT-2 (none when count is 0)."""
    if not count:
        return ()
    ln, _, v = recs.take(what, count, ints=True)
    vals = tuple(int(x) for x in v[:count])
    if any(not (1 <= x <= head.nfeat - 2) for x in vals):
        raise DataFormatError(f"{what} values {vals} must lie in 1..NFEAT-2 = {head.nfeat - 2}",
                              file=recs.path, line=ln)
    return vals


def _read_feature_lines(recs, head, u):
    """The NSLC feature records 'position S_F(1..NFEAT)', when NFEAT > 1: (features in mm, lines)."""
    if head.nfeat <= 1:
        return None, ()
    path, nslc, nfeat = recs.path, head.nslc, head.nfeat
    feats, flines = [], []
    for k in range(nslc):
        ln, text, vals = recs.slice_record(k, nslc, "feature", "give one 'position S_F(1..NFEAT)' line per slice")
        if "'" in text or '"' in text:
            raise DataFormatError(f"NSLC = {nslc} but there are more 'position file' records "
                                  f"({text!r})", file=path, line=ln,
                                  fix="make NSLC equal to the number of 'position file' lines")
        if len(vals) != nfeat + 1:
            raise DataFormatError(f"feature record of slice {k} has {len(vals) - 1} feature value(s), "
                                  f"NFEAT = {nfeat}", file=path, line=ln, section=k,
                                  fix="give the slice position and NFEAT feature positions")
        uk = head.u_scale * (head.u_offset + vals[0])
        if abs(uk - u[k]) >= 1e-3:
            raise DataFormatError(f"feature record at u = {uk:.6g} mm but slice {k} is at u = {u[k]:.6g} mm",
                                  file=path, line=ln, section=k, S=u[k] / 1000,
                                  fix="feature records follow the slice order, one per slice")
        feats.append(vals[1:])
        flines.append(ln)
        recs.advance()
    return np.array(feats, dtype=float), tuple(flines)


def _check_no_more(recs, head):
    """Nothing may follow the last record the counts call for."""
    following = recs.next_record()
    if following is not None:
        ln, text = following
        raise DataFormatError(f"unexpected record {text!r} after the last expected one "
                              f"(NSLC = {head.nslc}, NFEAT = {head.nfeat})", file=recs.path, line=ln,
                              fix="make NSLC / NFEAT match the records, or comment the line out with %")


def read_slcs(path, *, decimal=None):
    """Read a CONTACT slices file (``U_*`` or older ``S_*`` keywords).

    Parameters
    ----------
    path : str or os.PathLike
        The ``.slcs`` file.
    decimal : {None, ".", ","}
        How commas in the records are read (see
        ``parse_numbers`` in ``switchsurf.io._text``): None refuses a comma that
        could be a decimal comma, ``","`` reads decimal commas.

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
    path = as_path(path)
    decimal = check_decimal(decimal, file=path)
    lines = read_lines(path, "slices file")
    recs = _Records(path, lines, decimal)
    head = _read_header(recs, _keyword_style(lines))
    slices = _read_slice_lines(recs, head)
    _check_increasing(slices, path)
    kinks = _read_part_numbers(recs, head, "P_KINK", head.nkink)
    accels = _read_part_numbers(recs, head, "P_ACCEL", head.naccel)
    features, feature_lines = _read_feature_lines(recs, head, slices.u)
    _check_no_more(recs, head)
    return SlicesFile(u=slices.u, u_slc=slices.u_slc, files=slices.files, features=features,
                      u_offset=head.u_offset, u_scale=head.u_scale, u_intpol=head.u_intpol, kinks=kinks,
                      accels=accels, style=head.style, path=path, slice_lines=slices.lines,
                      feature_lines=feature_lines)


def write_slcs(path, slices, *, comment="slices written by switchsurf"):
    """Write a :class:`SlicesFile` so that :func:`read_slcs` gives it back.

    Positions are written in the file's own user units (``u_slc``), with its
    offset, scale and keyword style; file names are written as given.

    Parameters
    ----------
    path : str or os.PathLike
        The ``.slcs`` file to write (replaced whole, or left as it was on failure).
    slices : SlicesFile
        The contents, positions ``u_slc`` in user units and features in mm.
    comment : str
        Written as the first line, after ``%``.
    """
    path = as_path(path)
    p = slices.style + "_"
    unit = "mm" if slices.u_scale == 1 else ("m" if slices.u_scale == 1000 else "usr")
    out = [f"% {comment}", "",
           f"  {format_float(slices.u_offset)}  {format_float(slices.u_scale)}   {p}OFFSET [usr], {p}SCALE [mm/usr],  usr = {unit}",
           f"  {slices.n_slices}             NSLC",
           f"  {slices.n_features if slices.features is not None else 1}  {len(slices.kinks)}  "
           f"{len(slices.accels)}       NFEAT, NKINK, NACCEL",
           f"  {slices.u_intpol}             {p}INTPOL (1=intpol, 2=approx)", "",
           f"%  - slice positions {p}SLC [usr] and filenames RFNAME per slice", ""]
    for k in range(slices.n_slices):
        name = slices.files[k].replace("'", "")
        out.append(f"  {format_float(slices.u_slc[k])}   '{name}'")
    out.append("")
    if slices.kinks:
        out.append("  " + "  ".join(str(x) for x in slices.kinks) + "    P_KINK(ik)")
    if slices.accels:
        out.append("  " + "  ".join(str(x) for x in slices.accels) + "    P_ACCEL(ia)")
    if slices.features is not None:
        out += ["", f"%  - S_F positions per slice:  {p}SLC [usr]  S_F [mm], F = 1 .. NFEAT", ""]
        for k in range(slices.n_slices):
            out.append(f"  {format_float(slices.u_slc[k])}   " + "  ".join(format_float(x) for x in slices.features[k]))
    out.append("")

    with atomic_write(path) as fh:
        fh.write("\n".join(out))


def _read_slice_profile(sf, k, profile_scale, decimal, mirror):
    """The profile file of slice ``k``, read as a rail profile (``mirror``: mirror_y, mirror_z); its errors name
    the slices file's line too."""
    path, ppath = sf.path, sf.profile_path(k)
    if not os.path.isfile(ppath):
        raise DataFormatError(f"profile file {sf.files[k]!r} of slice {k} not found (looked for {ppath})",
                              file=path, line=sf.slice_lines[k], section=k, S=sf.u[k] / 1000,
                              fix="check the name, and that it is relative to the slices file's folder")
    try:
        prof = read_profile(ppath, scale=profile_scale, warn=False, decimal=decimal, kind="rail",
                            mirror_y=mirror[0], mirror_z=mirror[1])
    except DataFormatError as exc:
        fix = exc.fix
        if fix and "columns=" in fix:   # read_slices reads two columns: it has no columns=
            fix = "give the slice profiles as two columns 'y z'"
        raise DataFormatError(f"profile of slice {k} (line {sf.slice_lines[k]} of {path}): {exc.what}",
                              file=exc.file, line=exc.line, section=k, S=sf.u[k] / 1000,
                              fix=fix) from None
    kind, kind_line = profile_kind(prof)
    if kind == "wheel":
        raise DataFormatError(f"profile of slice {k} (line {sf.slice_lines[k]} of {path}) is a wheel "
                              f"profile: its header says type = 1 (0 rail, 1 wheel)", file=ppath,
                              line=kind_line, section=k, S=sf.u[k] / 1000,
                              fix="slices are rail profiles (SIMPACK .prr, type = 0); read wheels with "
                                  "read_wheel")
    return prof


def _metres_guessed(guessed):
    """The note on the plain-text profiles (file names ``guessed``) read as metres."""
    return (f"{len(guessed)} plain-text profile(s) without unit had every coordinate within ±1 "
            f"and were read as metres ({guessed[0]}"
            + (f" ... {guessed[-1]})" if len(guessed) > 1 else ")")
            + "; pass profile_scale= to override")


def read_slices(path, side="right", profile_scale=None, *, plain_ends=(False, False), progress=None,
                decimal=None, mirror_y=None, mirror_z=None, smooth=None):
    """Read a CONTACT slices file and its profiles into a :class:`SliceSet`.

    Parameters
    ----------
    path : str or os.PathLike
        The ``.slcs`` file; profile files are looked up relative to its folder.
    side : {"right", "left"}
        The rail the file describes (a left rail is read as the mirror image of
        the right-rail data, see :mod:`switchsurf.surfaces.parts.slices`).
    profile_scale : float, optional
        mm per unit of plain-text profiles (1000: metres); default: guessed
        per file (metres when every coordinate lies within ±1).
    plain_ends : (bool, bool)
        The first (last) slice is a plain rail swept beyond it (the incoming
        or outgoing rail of a switch); a slices file cannot say so itself
        (:attr:`SliceSet.plain_ends`).
    progress : callable or bool, optional
        Called as ``progress(done, n_slices, "reading slices")`` as the
        profiles are read and cleaned, where the time goes (the full UK
        crossing, 148 slices: about 0.3 s); see :mod:`switchsurf.progress`.
        Default: silent.
    decimal : {None, ".", ","}
        How commas are read, in the slices file and its profile files (see
        ``parse_numbers`` in ``switchsurf.io._text``): None refuses a comma that
        could be a decimal comma, naming the file and line; ``","`` reads
        decimal commas.
    mirror_y : bool or None
        True: every slice profile's y is negated as read, before ``side``
        (a file whose y runs towards the gauge side, CONTACT's ``MIRRORY =
        1``); None or False: as written. Not for a left rail whose files
        are in CONTACT's frame: that is ``side="left"``.
    mirror_z : bool or None
        None (default): each profile's own format decides — CONTACT's rule
        for MiniProf and plain-text profiles (a rail's crown up; refused
        where it cannot decide), SIMPACK profiles as written. True: negate
        every profile's z; False: every one as written.
    smooth : float or None
        CONTACT's λ: every slice profile, repaired and oriented, is smoothed
        by :func:`switchsurf.smoothing.smooth_profile` (in mm, CONTACT's
        frame). None: not smoothed.

    Returns
    -------
    SliceSet
        In switchsurf's track frame (metres); ``S = u/1000``.

    Raises
    ------
    DataFormatError
        Anything :func:`read_slcs` refuses; a missing or
        unreadable profile file, or a wheel profile (a SIMPACK ``type = 1``),
        naming the slices file, line and slice; a profile whose orientation
        CONTACT's rule cannot decide (``mirror_z`` None), naming it; a
        ``profile_scale`` or ``smooth`` that is not a positive number, a bad
        ``mirror_y`` or ``mirror_z``.
    ProfileError
        A profile or feature record that fails the checks of
        :func:`~switchsurf.io.clean.clean_profile` or :meth:`SliceSet.from_arrays`.

    Warns
    -----
    SwitchSurfWarning
        Once, listing every repair, every unit guess and every profile whose
        z was mirrored by CONTACT's rule.
    """
    path = as_path(path)
    choice(side, "side", ("right", "left"), error=ProfileError, file=path)
    profile_scale = check_scale(profile_scale, "profile_scale", file=path)
    decimal = check_decimal(decimal, file=path)
    mirror = (check_mirror(mirror_y, "mirror_y", file=path), check_mirror(mirror_z, "mirror_z", file=path))
    smooth = check_smooth(smooth, file=path)
    sf = read_slcs(path, decimal=decimal)
    report = as_progress(progress)
    profiles, files, repairs, guessed = [], [], [], []
    report(0, sf.n_slices, "reading slices")
    for k in range(sf.n_slices):
        ppath = sf.profile_path(k)
        prof = _read_slice_profile(sf, k, profile_scale, decimal, mirror)
        ext = os.path.splitext(ppath)[1].lower()
        if profile_scale is None and ext not in FORMAT_READERS and prof.scale == 1000.0:
            guessed.append(sf.files[k])
        yc, zc, _, rep = clean_profile(prof.y, prof.z, prof.lines, path=ppath, section=k)
        if smooth is not None:
            yc, zc = smooth_points(yc, zc, smooth, path=ppath)
        notes = [n for n in prof.notes if n != METRES_GUESS]
        repairs += [f"slice {k} ({sf.files[k]}): {r}" for r in notes + list(rep)]
        sy = -1.0 if side == "right" else 1.0
        profiles.append(np.stack([sy * yc / 1000.0, -zc / 1000.0], axis=1))
        files.append(ppath)
        report(k + 1, sf.n_slices, "reading slices")
    if guessed:
        repairs.insert(0, _metres_guessed(guessed))
    feats = None if sf.features is None else np.where(sf.features < 0, np.nan, sf.features / 1000.0)
    out = SliceSet.from_arrays(sf.u / 1000.0, profiles, feats, side=side, u_intpol=sf.u_intpol, path=path,
                               files=files, lines=sf.slice_lines, feature_lines=sf.feature_lines,
                               repairs=repairs, source=sf, kinks=sf.kinks, accels=sf.accels,
                               plain_ends=plain_ends)
    if repairs:
        warnings.warn(f"{path}: " + "; ".join(repairs), SwitchSurfWarning, stacklevel=2)
    return out


def write_slices(path, slices, *, folder=None, comment="slices written by switchsurf"):
    """Write a :class:`~switchsurf.surfaces.parts.SliceSet` as a ``.slcs`` file plus one SIMPACK ``.prr`` per slice.

    Positions are written in mm; features in mm with ``-1`` for absent.
    Reading the result with :func:`read_slices` gives this set back to
    within the printed precision (shortest round-trip text, so exactly).

    Parameters
    ----------
    path : str or os.PathLike
        The ``.slcs`` file.
    slices : SliceSet
        The slices, in switchsurf's track frame (m); each profile is written
        in CONTACT's frame (mm, as its side requires) to
        ``folder/slice_001.prr``, ``slice_002.prr``, ...
    folder : str, optional
        Sub-folder (relative to the slices file) for the profiles;
        default: the slices file's name without extension.
    comment : str
        Written as the first line of the ``.slcs`` file, after ``%``.
    """
    path = as_path(path)
    base = os.path.dirname(path)
    folder = folder or os.path.splitext(os.path.basename(path))[0]
    os.makedirs(os.path.join(base, folder), exist_ok=True)
    names = []
    for k in range(slices.n_slices):
        name = f"{folder}/slice_{k + 1:03d}.prr"
        pc = slices.contact_points(k)
        write_prr(os.path.join(base, name), pc[:, 0], pc[:, 1],
                          comment=f"slice {k + 1} at u = {slices.S[k] * 1000:.6g} mm")
        names.append(name)
    feats = np.where(np.isnan(slices.features), -1.0, slices.features * 1000.0)
    u = slices.S * 1000.0
    sf = SlicesFile(u=u, u_slc=u, files=tuple(names), features=feats, u_intpol=slices.u_intpol,
                    kinks=slices.kinks, accels=slices.accels, path=path)
    write_slcs(path, sf, comment=comment)


def surface_from_slices(path_or_set, curve=None, side="right", longitudinal=None, **options):
    """A parts-mode surface from a ``.slcs`` file or a :class:`SliceSet`; also ``SwitchSurface.from_slices``.

    Returns a :class:`~switchsurf.surfaces.parts.PartsSurface`, which has the
    public face of every running surface (``segment`` = part, t ∈ [0, 1]
    across it).

    Parameters
    ----------
    path_or_set : str, os.PathLike or SliceSet
        A CONTACT slices file (read with :func:`switchsurf.read_slices`,
        ``side`` applied) or a slice set.
    curve : TrackCurve, optional
        The rail's track curve; default a straight reference line (S = X).
    side : {"right", "left"}
        Rail described by a slices file (ignored for a SliceSet, which knows).
    longitudinal : {None, "not-a-knot", "adaptive", "pchip"}
        None: the published scheme unless the spacing is extreme (then
        "adaptive", with a warning). "not-a-knot": CONTACT's published scheme
        exactly, whatever the spacing.
    **options
        ``ds``, ``approximate``, ``ends``, ``ratio_limit``, ``profile_scale``,
        ``progress``, ``decimal``, ``mirror_y``, ``mirror_z`` and ``smooth``
        (for a file) — see :class:`PartsSurface` and :func:`read_slices`.

    Returns
    -------
    PartsSurface
        The slices skinned along ``curve``, part by part.

    Raises
    ------
    SurfaceError
        ``path_or_set`` neither a path nor a SliceSet; an unknown
        ``longitudinal`` scheme, a bad ``ds``, fewer than two slices, or
        anything else :class:`PartsSurface` refuses.
    DataFormatError, ProfileError
        As :func:`read_slices`, for a file.
    """
    reading = {k: options.pop(k) for k in ("profile_scale", "progress", "decimal", "mirror_y", "mirror_z", "smooth")
               if k in options}
    if isinstance(path_or_set, SliceSet):
        sl = path_or_set
    elif isinstance(path_or_set, (str, os.PathLike)):
        sl = read_slices(path_or_set, side=side, **reading)
    else:
        raise SurfaceError(f"expected a slices file path or a SliceSet, got {type(path_or_set).__name__}")
    return PartsSurface(sl, curve, longitudinal=longitudinal, **options)


# SwitchSurface.from_slices finds this reader here (the surfaces import no io)
register_reader("slices", surface_from_slices)
