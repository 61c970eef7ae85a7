"""Native profile files: ``switchsurf-profiles v1``.

One row per node, columns ``section,S,y,z``; the track curve the sections
belong to and the units are declared in the file::

    # switchsurf-profiles v1
    # curve: right
    # units: S=m, y=mm, z=mm
    section,S,y,z
    1,4,-41.8,-14.3
    1,4,-41.3,-12.1
    ...
    2,6.5,-43.2,-14.3

- ``section`` is an integer id; the rows of one section are consecutive,
  share one S, and have strictly increasing y.
- Sections appear in strictly increasing S.
- ``# curve:`` is ``right`` or ``left`` (required): the sections lie in that
  rail curve's frame (x forward, z up, y to the left) and their segments are
  numbered from its gauge side.
- ``# units:`` declares every column (m or mm); values are converted exactly,
  so writing and reading back gives the same doubles.
"""

from __future__ import annotations

import os

import numpy as np

from ..errors import DataFormatError, ProfileError
from ..files import as_path
from ..profile import CURVES, ProfileSection
from ._table import read_table, write_table

__all__ = ["read_profiles", "write_profiles", "FORMAT", "VERSION"]

FORMAT, VERSION = "profiles", 1
COLUMNS = {"section": "text", "S": "length", "y": "length", "z": "length"}


def read_profiles(path, spline="cubic", **options):
    """Read the sections of a native profile file.

    Parameters
    ----------
    path : str or os.PathLike
    spline : str
        Spline kind of every section (see :mod:`switchsurf.profile`).
    **options
        Further :class:`~switchsurf.profile.ProfileSection` keywords (``lam``,
        ``min_width``, ``curvature_threshold``, ...), applied to every section.

    Returns
    -------
    list of ProfileSection
        In file order (increasing S), each with ``curve`` from the file,
        ``label`` its section id (int) and ``source`` ``"path:line"`` of its
        first row; y and z in m.

    Raises
    ------
    DataFormatError
        Missing or bad header, ``# curve:`` or ``# units:`` declaration,
        non-numeric or non-finite values, non-integer ids, rows of a section
        that are not consecutive or disagree on S, sections out of order.
    ProfileError
        A section that cannot define a spline (unsorted or duplicate y, too
        few nodes); the message names the file, line and section.
    """
    path = as_path(path)
    table = read_table(path, fmt=FORMAT, versions={VERSION}, columns=COLUMNS,
                       required_directives=("curve",))
    curve = table.directives["curve"].strip().lower()
    if curve not in CURVES:
        raise DataFormatError(f"'# curve: {table.directives['curve']}' names no rail curve",
                              file=path, line=_directive_line(path, "curve"),
                              fix="write '# curve: right' or '# curve: left'")
    ids_text, S, y, z, lines = (table.columns["section"], table.columns["S"], table.columns["y"],
                                table.columns["z"], table.lines)
    ids = np.empty(ids_text.size, dtype=np.int64)
    for n, text in enumerate(ids_text):
        try:
            ids[n] = int(text)
        except ValueError:
            raise DataFormatError(f"section id {text!r} is not an integer", file=path, line=int(lines[n]),
                                  fix="number the sections 0, 1, 2, ...") from None
    starts = np.flatnonzero(np.concatenate([[True], ids[1:] != ids[:-1]]))
    ends = np.concatenate([starts[1:], [ids.size]])
    seen = {}
    sections = []
    for a, b in zip(starts, ends):
        sid = int(ids[a])
        if sid in seen:
            raise DataFormatError(
                f"rows of section {sid} are not consecutive (it also starts at line {seen[sid]})",
                file=path, line=int(lines[a]), section=sid,
                fix="keep all rows of a section together, or give the sections distinct ids")
        seen[sid] = int(lines[a])
        other = np.flatnonzero(S[a:b] != S[a])
        if other.size:
            k = a + int(other[0])
            raise DataFormatError(
                f"section {sid} has S = {S[k]:.9g} m here but S = {S[a]:.9g} m on its first row",
                file=path, line=int(lines[k]), section=sid,
                fix="every row of a section has the same S; give each section its own id")
        if sections and not S[a] > sections[-1].S:
            raise DataFormatError(
                f"section {sid} at S = {S[a]:.9g} m does not come after section "
                f"{sections[-1].label} at S = {sections[-1].S:.9g} m",
                file=path, line=int(lines[a]), section=sid,
                fix="order the sections by increasing S, each S once")
        dy = np.diff(y[a:b])
        if np.any(dy <= 0):
            k = a + 1 + int(np.argmax(dy <= 0))
            what = "repeats the y" if dy[k - a - 1] == 0 else "has a smaller y than"
            raise ProfileError(
                f"this row {what} of the row before (y = {1000 * y[k]:.6g} mm after "
                f"{1000 * y[k - 1]:.6g} mm); y must increase strictly within a section",
                file=path, line=int(lines[k]), section=sid, S=float(S[a]),
                fix="sort the section's rows by y and remove duplicates; a profile with an undercut or "
                    "overhanging face (a vertical line meets it more than once) needs parts mode: "
                    "SliceSet.from_arrays or read_slices, then PartsSurface")
        try:
            sec = ProfileSection(float(S[a]), y[a:b], z[a:b], spline, curve=curve, label=sid,
                                 source=f"{path}:{int(lines[a])}", **options)
        except ProfileError as exc:
            raise ProfileError(exc.what, file=path, line=int(lines[a]), section=sid, S=float(S[a]),
                               fix=exc.fix) from None
        sections.append(sec)
    return sections


def _directive_line(path, key):
    with open(path, encoding="utf-8-sig") as fh:
        for i, text in enumerate(fh, start=1):
            s = text.strip()
            if s.startswith("#") and s[1:].partition(":")[0].strip().lower() == key:
                return i
    return None


def write_profiles(path, sections, *, curve=None, units=None, comments=()):
    """Write sections to a native profile file; :func:`read_profiles` reads it back exactly.

    Parameters
    ----------
    path : str or os.PathLike
    sections : sequence of ProfileSection
        In increasing S.
    curve : {"right", "left"}, optional
        Track curve; by default the sections' common ``curve``.
    units : dict, optional
        Unit of each of ``S``, ``y``, ``z`` (``"m"`` or ``"mm"``); default
        S in m, y and z in mm.
    comments : iterable of str
        Free comment lines for the file's head.

    Raises
    ------
    DataFormatError
        No curve known, sections with different curves, sections out of
        order, or a unit that is not a length.

    Notes
    -----
    Section ids are the sections' labels when those are distinct integers,
    otherwise 0, 1, 2, ... in order.
    """
    sections = list(sections)
    if not sections:
        raise DataFormatError("no sections to write", file=path, fix="pass at least one ProfileSection")
    curves = {s.curve for s in sections}
    if curve is None:
        if len(curves) != 1 or None in curves:
            raise DataFormatError(
                f"cannot tell the track curve: the sections have curve(s) {sorted(map(str, curves))}",
                file=path, fix="pass curve='right' or curve='left'")
        curve = curves.pop()
    elif curve not in CURVES:
        raise DataFormatError(f"curve {curve!r} is not 'right' or 'left'", file=path)
    elif curves - {None, curve}:
        raise DataFormatError(f"sections belong to {sorted(curves - {None})}, not to {curve!r}", file=path,
                              fix="write the sections of each rail to their own file")
    for a, b in zip(sections[:-1], sections[1:]):
        if not b.S > a.S:
            raise DataFormatError(f"sections out of order: S = {b.S:.9g} m after S = {a.S:.9g} m",
                                  file=path, fix="sort the sections by increasing S")
    units = dict({"S": "m", "y": "mm", "z": "mm"}, **(units or {}))
    for c, u in units.items():
        if c not in ("S", "y", "z") or u not in ("m", "mm"):
            raise DataFormatError(f"unit {c}={u} is not allowed", file=path,
                                  fix="give S, y and z in 'm' or 'mm'")
    labels = [s.label for s in sections]
    if not (all(isinstance(v, (int, np.integer)) for v in labels) and len(set(labels)) == len(labels)):
        labels = list(range(len(sections)))
    rows = [(int(sid), sec.S, yy, zz) for sid, sec in zip(labels, sections)
            for yy, zz in zip(sec.y, sec.z)]
    write_table(path, fmt=FORMAT, version=VERSION, directives={"curve": curve},
                header=["section", "S", "y", "z"], units={c: units[c] for c in ("S", "y", "z")},
                rows=rows, comments=comments)
