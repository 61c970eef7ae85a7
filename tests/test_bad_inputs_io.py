"""A probe of bad inputs to every reader: each one refused, naming the file, the line and the fix.

Every case is a file (its name and content) and the arguments a reader is
called with, with the error class expected and the words its message must
hold: the file's name, ``name:line`` where the problem has a line, and what
to do. No case may give an answer (a silently wrong profile) or an error
that does not say where and why. The positive tests at the end read decimal
commas with ``decimal=","``, choose columns with ``columns=``, and read a
file with a UTF-8 byte-order mark as the same file without.
"""

from __future__ import annotations

import re
import shutil
from dataclasses import dataclass, field

import numpy as np
import pytest

import switchsurf as ss
from switchsurf.errors import DataFormatError, ProfileError, SwitchSurfError

from contact_data import contact_dir

# ------------------------------------------------------------------ files the cases start from

PLAIN = "-30 10\n-10 2\n0 0\n10 2\n30 10\n"
PLAIN_COMMA = "12,5 3,25\n13,0 3,5\n13,5 3,75\n"


def ban(points, header="XYPoints={n}\nXOffset=0.0\nYOffset=0.0\nColumnDef=X,Y\n"):
    """A MiniProf file of the given point lines (the header's {n} filled in)."""
    return header.format(n=len(points)) + "\n" + "\n".join(points) + "\n"


BAN_POINTS = ["-30.0 10.0", "-10.0 2.0", "0.0 0.0", "10.0 2.0", "30.0 10.0"]
#: A profile whose z rises from one end to the other: no head for CONTACT's rule to orient.
MONOTONE = ["-30.0 0.0", "-10.0 2.0", "0.0 4.0", "10.0 6.0", "30.0 8.0"]


def prr(points=None, spline="  units.len.f = 1000.\n", type_=0):
    """A SIMPACK file: header on lines 1-4 (type on line 3), spline keys from line 6, then the points."""
    points = points or [p for p in BAN_POINTS]
    return (f"header.begin\n  version = 1\n  type = {type_}\nheader.end\nspline.begin\n{spline}"
            "  point.begin\n" + "\n".join(f"    {p}" for p in points) + "\n  point.end\nspline.end\n")


TRACK_HEAD = "# switchsurf-track v1\n# units: S=m, CH=1/m, X=m, Y=m, Z=m, phi=rad, theta=rad, psi=rad\n"
TRACK_COLS = "curve,S,CH,X,Y,Z,phi,theta,psi\n"


def track(rows=None):
    """A straight track file, 4 nodes a curve; ``rows`` replaces the first data row (line 4)."""
    out = []
    for name, y in (("center", 0.0), ("left", 0.75), ("right", -0.75)):
        for s in range(4):
            out.append(f"{name},{s},0,{s},{y},0,0,0,0")
    if rows is not None:
        out[0] = rows
    return TRACK_HEAD + TRACK_COLS + "\n".join(out) + "\n"


PROF_HEAD = "# switchsurf-profiles v1\n# curve: right\n# units: S=m, y=mm, z=mm\n"


def profiles(first=None, columns="section,S,y,z"):
    """A native profile file of two sections of five nodes; ``first`` replaces its first data row (line 5)."""
    rows = []
    for sid, S in ((1, 4.0), (2, 6.5)):
        for y in (-30, -10, 0, 10, 30):
            rows.append(f"{sid},{S},{y},{-abs(y) / 10}")
    if first is not None:
        rows[0] = first
    return PROF_HEAD + columns + "\n" + "\n".join(rows) + "\n"


def slcs(u_line="  0.0  1.0   U_OFFSET U_SCALE", name="p{k}.txt"):
    """A slices file of three slices (lines: 1 U_OFFSET U_SCALE, 2 NSLC, 3 NFEAT, 4 U_INTPOL, 5-7 slices)."""
    recs = [u_line, "  3   NSLC", "  1 0 0   NFEAT NKINK NACCEL", "  1   U_INTPOL"]
    recs += [f"  {10.0 * k}  '{name.format(k=k)}'" for k in range(3)]
    return "\n".join(recs) + "\n"


ARC = "\n".join(f"{y:.6f} {z:.6f}" for y, z in zip(np.linspace(-30, 30, 13), (np.linspace(-30, 30, 13) ** 2) / 90))


# ------------------------------------------------------------------ the cases


@dataclass
class Case:
    """One bad input: ``call`` reader(path, **kwargs) on ``files`` written in tmp_path."""
    id: str
    reader: str                         # name in switchsurf's namespace, or "WheelProfile"
    files: dict                         # name -> str/bytes, or a name of contact_dir() to copy
    kwargs: dict = field(default_factory=dict)
    error: type = DataFormatError
    words: tuple = ()                   # all must appear in the message
    line: int | None = None             # expected line, in "file:line"
    main: str | None = None             # the file passed (default: the first of files)
    args: tuple = ()                    # positional arguments after the path


def C(id, reader, files, kwargs=None, error=DataFormatError, words=(), line=None, main=None, args=()):
    if isinstance(files, bytes) or isinstance(files, str) and not files.startswith("@"):
        files = {_default_name(reader): files}
    elif isinstance(files, str):
        files = {files[1:]: "@" + files[1:]}
    return Case(id, reader, files, kwargs or {}, error, tuple(words), line, main, args)


def _default_name(reader):
    return {"read_txt": "p.txt", "read_ban": "b.ban", "read_prr": "r.prr", "read_contact_profile": "p.txt",
            "read_wheel": "w.txt", "read_slcs": "s.slcs", "read_slices": "s.slcs", "read_track": "t.csv",
            "read_profiles": "pr.csv"}[reader]


DEC = "decimal=','"           # the fix for a decimal comma
COLS = "columns="

CASES = [
    # --- plain text: decimal commas
    C("txt-comma-decimals", "read_txt", PLAIN_COMMA, words=("p.txt", "comma decimal separator", DEC), line=1),
    C("txt-comma-decimal-line-3", "read_txt", "12.5 3.25\n13.0 3.5\n13,5 3.75\n",
      words=("comma decimal separator", DEC), line=3),
    C("txt-comma-exponent", "read_txt", "-3,44E-03 3,0E-02\n-3,40E-03 2,9E-02\n",
      words=("comma decimal separator", DEC), line=1),
    C("txt-comma-integers-ambiguous", "read_txt", "1,2\n3,4\n5,6\n",
      words=("comma decimal separator", "decimal='.'"), line=1),
    C("txt-thousands", "read_txt", "1,234.5 2\n1,240.5 3\n", words=("thousands separator",), line=1),
    C("txt-decimal-comma-given-points", "read_txt", PLAIN.replace("10\n", "10.5\n"), {"decimal": ","},
      words=("decimal point", "decimal=None"), line=1),
    C("txt-decimal-comma-csv", "read_txt", "1,5,2,5\n3,5,4,5\n", {"decimal": ","},
      words=("not a number", "decimal='.'"), line=1),
    C("txt-decimal-bad-value", "read_txt", PLAIN, {"decimal": ";"}, words=("decimal", "one of")),
    C("txt-decimal-bool", "read_txt", PLAIN, {"decimal": True}, words=("decimal", "one of")),
    # --- plain text: columns
    C("txt-three-columns", "read_txt", "1 2 3\n4 5 6\n7 8 9\n", words=("p.txt", "3 numbers", COLS), line=1),
    C("txt-third-column-late", "read_txt", "1 2\n3 4\n5 6 7\n", words=("3 numbers", COLS), line=3),
    C("txt-columns-beyond", "read_txt", "1 2 3\n4 5 6\n", {"columns": (0, 5)},
      words=("needs 6", "count from 0"), line=1),
    C("txt-columns-same", "read_txt", "1 2 3\n4 5 6\n", {"columns": (1, 1)}, words=("same column twice",)),
    C("txt-columns-one", "read_txt", PLAIN, {"columns": (0,)}, words=("two column numbers", "columns=(0, 1)")),
    C("txt-columns-str", "read_txt", PLAIN, {"columns": "0,1"}, words=("two column numbers",)),
    C("txt-columns-float", "read_txt", PLAIN, {"columns": (0, 1.5)}, words=("columns", "whole numbers")),
    C("txt-columns-negative", "read_txt", PLAIN, {"columns": (-1, 0)}, words=("columns", "out of range")),
    C("txt-columns-short-line", "read_txt", "1 2 3\n4 5\n", {"columns": (0, 2)}, words=("needs 3",), line=2),
    # --- plain text: scale
    C("txt-scale-negative", "read_txt", PLAIN, {"scale": -1}, words=("p.txt", "scale = -1.0 mm per file unit must be positive",
                                                                     "1000 for a file in metres")),
    C("txt-scale-zero", "read_txt", PLAIN, {"scale": 0}, words=("scale", "positive")),
    C("txt-scale-nan", "read_txt", PLAIN, {"scale": float("nan")}, words=("scale is not finite (NaN)",)),
    C("txt-scale-inf", "read_txt", PLAIN, {"scale": float("inf")}, words=("scale is not finite (infinite)",)),
    C("txt-scale-bool", "read_txt", PLAIN, {"scale": True}, words=("scale", "bool")),
    C("txt-scale-str", "read_txt", PLAIN, {"scale": "1000"}, words=("scale", "str")),
    C("txt-scale-array", "read_txt", PLAIN, {"scale": [1, 2]}, words=("scale", "one number")),
    C("txt-warn-str", "read_txt", PLAIN, {"warn": "no"}, words=("warn must be True or False",)),
    # --- plain text: the numbers themselves
    C("txt-nan", "read_txt", "1 2\nnan 3\n4 5\n", words=("NaN",), line=2),
    C("txt-inf", "read_txt", "1 2\n3 -inf\n4 5\n", words=("NaN and infinity",), line=2),
    C("txt-trailing-word", "read_txt", "1 2\n3 4 foo\n", words=("'foo' is not a number",), line=2),
    C("txt-underscore", "read_txt", "1_000 2\n3 4\n", words=("two numbers",), line=1),
    C("txt-hex", "read_txt", "0x10 2\n3 4\n", words=("two numbers",), line=1),
    C("txt-two-points", "read_txt", "1.2.3 4\n5 6\n", words=("two numbers",), line=1),
    C("txt-one-number", "read_txt", "1 2\n3\n5 6\n", words=("two numbers",), line=2),
    C("txt-one-point", "read_txt", "1 2\n", words=("1 point(s)", "one point")),
    C("txt-empty", "read_txt", "", words=("0 point(s)",)),
    C("txt-only-comments", "read_txt", "% y z\n# nothing\n", words=("0 point(s)",)),
    C("txt-nul-bytes", "read_txt", b"1 2\x00\x00\n3 4\n", words=("NUL bytes", "text file")),
    C("txt-missing", "read_txt", {}, words=("none.txt", "not found", "check the file name"), main="none.txt"),
    C("profile-columns-for-ban", "read_contact_profile", {"b.ban": ban(BAN_POINTS)}, {"columns": (0, 1)},
      words=("b.ban", "plain-text", "ColumnDef")),
    C("profile-columns-for-prr", "read_contact_profile", {"r.prr": prr()}, {"columns": (0, 1)},
      words=("r.prr", "plain-text", "point block")),
    C("profile-mirror-str", "read_contact_profile", PLAIN, {"mirror_y": "yes"},
      words=("mirror_y must be True or False",)),
    C("profile-scale-negative-prr", "read_contact_profile", {"r.prr": prr()}, {"scale": -1},
      words=("scale = -1.0 mm per file unit must be positive",)),
    C("profile-comma-txt", "read_contact_profile", PLAIN_COMMA, words=("comma decimal separator", DEC), line=1),
    C("profile-three-columns", "read_contact_profile", "1 2 3\n4 5 6\n", words=("3 numbers", COLS), line=1),
    # --- MiniProf
    C("ban-comma-decimals", "read_ban", ban(["-3,4417579718E-03  3,0000000000E-02", "-3,41E-03  2,95E-02"]),
      words=("b.ban", "comma decimal separator", DEC), line=6),
    C("ban-comma-offset", "read_ban", ban(BAN_POINTS, "XYPoints={n}\nXOffset=1,5\nColumnDef=X,Y\n"),
      words=("comma decimal separator", DEC), line=2),
    C("ban-offset-word", "read_ban", ban(BAN_POINTS, "XYPoints={n}\nXOffset=left\nColumnDef=X,Y\n"),
      words=("XOffset = 'left' is not a number", "XOffset=<number>"), line=2),
    C("ban-xypoints-fraction", "read_ban", ban(BAN_POINTS, "XYPoints=5.5\nColumnDef=X,Y\n"),
      words=("not a whole number",), line=1),
    C("ban-xypoints-word", "read_ban", ban(BAN_POINTS, "XYPoints=five\nColumnDef=X,Y\n"),
      words=("XYPoints = 'five' is not a number",), line=1),
    C("ban-xypoints-count", "read_ban", ban(BAN_POINTS, "XYPoints=7\nColumnDef=X,Y\n"),
      words=("XYPoints = 7 but 5 points", "correct XYPoints"), line=1),
    C("ban-no-columndef-three", "read_ban", ban([p + " 0.0" for p in BAN_POINTS], "XYPoints={n}\n"),
      words=("3 numbers", "no ColumnDef", "ColumnDef=X,Y"), line=3),
    C("ban-more-than-columndef", "read_ban", ban([p + " 7" for p in BAN_POINTS]),
      words=("3 numbers", "ColumnDef X,Y (line 4) names 2"), line=6),
    C("ban-too-few-for-columndef", "read_ban",
      ban(["1 2 3", "4 5"], "ColumnDef=I,X,Y\n"), words=("ColumnDef I,X,Y needs 3",), line=4),
    C("ban-trailing-word", "read_ban", ban(BAN_POINTS[:4] + ["30.0 10.0 mm"]), words=("'mm'", "not a number"),
      line=10),
    C("ban-nan", "read_ban", ban(BAN_POINTS[:2] + ["nan 0.0"] + BAN_POINTS[3:]), words=("NaN",), line=8),
    C("ban-no-x-y", "read_ban", ban(BAN_POINTS, "ColumnDef=A,B\n"), words=("no X and Y column",), line=1),
    C("ban-header-after-data", "read_ban", ban(BAN_POINTS) + "Gauge=1435\n", words=("after the data began",),
      line=11),
    C("ban-no-points", "read_ban", "XYPoints=0\nColumnDef=X,Y\n\n", words=("no points",)),
    C("ban-decimal-comma-given-points", "read_ban", ban(BAN_POINTS), {"decimal": ","},
      words=("decimal point", "decimal=None"), line=6),
    C("ban-mirror-str", "read_ban", ban(BAN_POINTS), {"mirror_y": "no"}, words=("mirror_y must be True or False",)),
    C("ban-decimal-bad", "read_ban", ban(BAN_POINTS), {"decimal": "comma"}, words=("decimal", "one of")),
    # --- SIMPACK
    C("prr-comma-decimals", "read_prr", prr(["-30,0 10,0", "-10,0 2,0", "0,0 0,0", "10,0 2,0"]),
      words=("r.prr", "comma decimal separator", DEC), line=8),
    C("prr-comma-units", "read_prr", prr(spline="  units.len.f = 1000,0\n"),
      words=("comma decimal separator", DEC), line=6),
    C("prr-type-wheel", "read_prr", prr(type_=1), words=("type = 1 but a .prr file must have type = 0",
                                                         "0 is a rail profile"), line=3),
    C("prw-type-rail", "read_prr", {"w.prw": prr(type_=0)}, words=("w.prw", "must have type = 1"), line=3),
    C("prr-type-two", "read_prr", prr(type_=2), words=("neither 0 (rail) nor 1 (wheel)",), line=3),
    C("prr-type-fraction", "read_prr", prr(type_=0.5), words=("neither 0 (rail) nor 1 (wheel)",), line=3),
    C("prr-four-values", "read_prr", prr(BAN_POINTS[:4] + ["1 2 3 4"]), words=("4 values", "y z [weight]"),
      line=12),
    C("prr-word", "read_prr", prr(BAN_POINTS[:4] + ["1 2 x"]), words=("not numbers", "y z [weight]"), line=12),
    C("prr-nan", "read_prr", prr(["nan 2"] + BAN_POINTS[1:]), words=("NaN",), line=8),
    C("prr-units-zero", "read_prr", prr(spline="  units.len.f = 0\n"), words=("units.len.f", "positive"), line=6),
    C("prr-units-negative", "read_prr", prr(spline="  units.len.f = -1000\n"),
      words=("units.len.f", "positive", "1000 for a file in mm"), line=6),
    C("prr-shift-word", "read_prr", prr(spline="  units.len.f = 1000.\n  shift.y = left\n"),
      words=("shift.y = 'left' is not a number",), line=7),
    C("prr-mirror-arg-str", "read_prr", prr(), {"mirror_z": "yes"}, words=("mirror_z must be True or False",)),
    C("prr-decimal-comma-given-points", "read_prr", prr(), {"decimal": ","},
      words=("decimal point", "decimal=None"), line=6),
    C("prr-ends-inside", "read_prr", prr().replace("  point.end\nspline.end\n", ""), words=("ends inside",)),
    C("prr-no-points", "read_prr", prr().replace("\n".join(f"    {p}" for p in BAN_POINTS) + "\n", ""),
      words=("no points",)),
    # --- wheels
    C("wheel-rail-prr", "read_wheel", "@MBench_UIC60_v3.prr",
      words=("MBench_UIC60_v3.prr", "rail profile", "type = 0", "give a wheel profile"), line=12),
    C("wheel-radius-mm", "read_wheel", "@MBench_S1002_v3.prw", {"nominal_radius": 460}, ProfileError,
      words=("nominal_radius = 460", "surely millimetres", "0.46")),
    C("wheel-radius-zero", "read_wheel", "@MBench_S1002_v3.prw", {"nominal_radius": 0}, ProfileError,
      words=("nominal_radius", "positive")),
    C("wheel-radius-negative", "read_wheel", "@MBench_S1002_v3.prw", {"nominal_radius": -0.46}, ProfileError,
      words=("nominal_radius", "positive")),
    C("wheel-radius-nan", "read_wheel", "@MBench_S1002_v3.prw", {"nominal_radius": float("nan")}, ProfileError,
      words=("nominal_radius is not finite (NaN)",)),
    C("wheel-radius-inf", "read_wheel", "@MBench_S1002_v3.prw", {"nominal_radius": float("inf")}, ProfileError,
      words=("nominal_radius is not finite (infinite)",)),
    C("wheel-radius-str", "read_wheel", "@MBench_S1002_v3.prw", {"nominal_radius": "0.46"}, ProfileError,
      words=("nominal_radius", "str")),
    C("wheel-radius-bool", "read_wheel", "@MBench_S1002_v3.prw", {"nominal_radius": True}, ProfileError,
      words=("nominal_radius", "bool")),
    C("wheel-side-capital", "read_wheel", "@MBench_S1002_v3.prw", {"side": "Right"}, ProfileError,
      words=("unknown side 'Right', not one of", "'right', 'left'")),
    C("wheel-side-none", "read_wheel", "@MBench_S1002_v3.prw", {"side": None}, ProfileError,
      words=("unknown side None",)),
    C("wheel-side-number", "read_wheel", "@MBench_S1002_v3.prw", {"side": 1}, ProfileError,
      words=("unknown side 1",)),
    C("wheel-scale-negative", "read_wheel", "@MBench_S1002_v3.prw", {"scale": -1},
      words=("scale = -1.0 mm per file unit must be positive",)),
    C("wheel-scale-zero", "read_wheel", "@MBench_S1002_v3.prw", {"scale": 0}, words=("scale", "positive")),
    C("wheel-scale-nan", "read_wheel", "@MBench_S1002_v3.prw", {"scale": float("nan")}, words=("scale is not finite (NaN)",)),
    C("wheel-scale-bool", "read_wheel", "@MBench_S1002_v3.prw", {"scale": True}, words=("scale", "bool")),
    C("wheel-scale-str", "read_wheel", "@MBench_S1002_v3.prw", {"scale": "1"}, words=("scale", "str")),
    C("wheel-decimal-bad", "read_wheel", "@MBench_S1002_v3.prw", {"decimal": 1}, words=("decimal", "one of")),
    C("wheel-columns-for-prw", "read_wheel", "@MBench_S1002_v3.prw", {"columns": (0, 1)},
      words=("plain-text", "point block")),
    C("wheel-txt-three-columns", "read_wheel", "\n".join(f"{r} 0" for r in ARC.splitlines()) + "\n",
      words=("w.txt", "3 numbers", COLS), line=1),
    C("wheel-txt-comma-decimals", "read_wheel", ARC.replace(".", ",") + "\n",
      words=("w.txt", "comma decimal separator", DEC), line=1),
    C("wheel-txt-scale-absurd", "read_wheel", ARC + "\n", {"scale": 1000.0}, ProfileError,
      words=("absurd", "give scale=")),
    C("wheel-missing", "read_wheel", {}, words=("none.prw", "not found"), main="none.prw"),
    C("wheelprofile-radius-mm", "WheelProfile", {}, {"nominal_radius": 460}, ProfileError,
      words=("surely millimetres",)),
    C("wheelprofile-side", "WheelProfile", {}, {"side": "up"}, ProfileError, words=("unknown side 'up', not one of",)),
    C("wheelprofile-y-str", "WheelProfile", {}, {"y": ["a", "b", "c", "d"]}, ProfileError,
      words=("y must be a real number",)),
    # --- slices
    C("slcs-comma-decimals", "read_slcs", {"s.slcs": slcs("  0,0  1,0   U_OFFSET U_SCALE")},
      words=("s.slcs", "comma decimal separator", DEC), line=1),
    C("slcs-decimal-bad", "read_slcs", {"s.slcs": slcs()}, {"decimal": "."  * 2}, words=("decimal", "one of")),
    C("slices-side", "read_slices", {"s.slcs": slcs(), **{f"p{k}.txt": ARC for k in range(3)}},
      {"side": "middle"}, ProfileError, words=("unknown side 'middle', not one of",)),
    C("slices-scale-negative", "read_slices", {"s.slcs": slcs(), **{f"p{k}.txt": ARC for k in range(3)}},
      {"profile_scale": -1}, words=("profile_scale = -1.0 mm per file unit must be positive", "give profile_scale")),
    C("slices-scale-zero", "read_slices", {"s.slcs": slcs(), **{f"p{k}.txt": ARC for k in range(3)}},
      {"profile_scale": 0}, words=("profile_scale", "positive")),
    C("slices-scale-str", "read_slices", {"s.slcs": slcs(), **{f"p{k}.txt": ARC for k in range(3)}},
      {"profile_scale": "1000"}, words=("profile_scale", "str")),
    C("slices-wheel-profile", "read_slices", {"s.slcs": slcs(name="p{k}.prw"), "p0.prw": "@MBench_S1002_v3.prw",
                                              "p1.prw": "@MBench_S1002_v3.prw", "p2.prw": "@MBench_S1002_v3.prw"},
      words=("p0.prw", "wheel profile", "type = 1", "read_wheel"), line=12),
    C("slices-comma-profile", "read_slices", {"s.slcs": slcs(), "p0.txt": ARC.replace(".", ","),
                                              "p1.txt": ARC, "p2.txt": ARC},
      words=("p0.txt", "comma decimal separator", DEC, "slice 0"), line=1),
    C("slices-three-column-profile", "read_slices",
      {"s.slcs": slcs(), "p0.txt": "\n".join(f"{r} 0" for r in ARC.splitlines()), "p1.txt": ARC, "p2.txt": ARC},
      words=("p0.txt", "3 numbers", "two columns"), line=1),
    # --- orientation (CONTACT's rule cannot decide: refused, never guessed) and the readers' options
    C("ban-orientation-ends-disagree", "read_ban", ban(MONOTONE),
      words=("b.ban", "cannot tell which way z points in this rail profile", "ends disagree", "mirror_z=False",
             "mirror_z=True")),
    C("ban-orientation-flat-ends", "read_ban", ban(["-30.0 0.0", "-10.0 0.0", "0.0 -5.0", "10.0 0.0", "30.0 0.0"]),
      words=("b.ban", "cannot tell", "near either end", "mirror_z=")),
    C("txt-orientation-ends-disagree", "read_txt", "\n".join(MONOTONE) + "\n",
      words=("p.txt", "cannot tell which way z points", "mirror_z=")),
    C("profile-orientation-ends-disagree", "read_contact_profile", "\n".join(MONOTONE) + "\n",
      words=("p.txt", "cannot tell which way z points", "mirror_z=")),
    C("wheel-orientation-hollow", "read_wheel", {"w.whl": ban(["0.0 0.0", "10.0 5.0", "20.0 -3.0", "30.0 4.0",
                                                               "40.0 1.0"])},
      words=("w.whl", "wheel profile", "hollow worn wheel", "mirror_z=")),
    C("slices-orientation-ends-disagree", "read_slices",
      {"s.slcs": slcs(), "p0.txt": ARC, "p1.txt": "\n".join(MONOTONE), "p2.txt": ARC},
      words=("p1.txt", "slice 1", "cannot tell which way z points", "mirror_z=")),
    C("ban-mirror-z-str", "read_ban", ban(BAN_POINTS), {"mirror_z": "yes"}, words=("mirror_z must be True or False",)),
    C("ban-mirror-z-int", "read_ban", ban(BAN_POINTS), {"mirror_z": 1}, words=("mirror_z must be True or False",)),
    C("ban-kind-bad", "read_ban", ban(BAN_POINTS), {"kind": "bogie"}, words=("kind", "'bogie'")),
    C("ban-smooth-negative", "read_ban", ban(BAN_POINTS), {"smooth": -1},
      words=("smooth = -1.0 must be positive", "smooth=None")),
    C("ban-smooth-zero", "read_ban", ban(BAN_POINTS), {"smooth": 0}, words=("smooth = 0.0 must be positive",)),
    C("ban-smooth-str", "read_ban", ban(BAN_POINTS), {"smooth": "10"}, words=("smooth", "str")),
    C("ban-smooth-nan", "read_ban", ban(BAN_POINTS), {"smooth": float("nan")}, words=("smooth is not finite (NaN)",)),
    C("prr-smooth-negative", "read_prr", prr(), {"smooth": -2.0}, words=("r.prr", "smooth", "positive")),
    C("prr-mirror-z-none-str", "read_prr", prr(), {"mirror_z": "None"}, words=("mirror_z must be True or False",)),
    C("txt-smooth-bool", "read_txt", PLAIN, {"smooth": True}, words=("smooth", "bool")),
    C("txt-mirror-y-str", "read_txt", PLAIN, {"mirror_y": "left"}, words=("mirror_y must be True or False",)),
    C("txt-kind-bad", "read_txt", PLAIN, {"kind": "Rail"}, words=("kind", "'Rail'")),
    C("profile-smooth-inf", "read_contact_profile", PLAIN, {"smooth": float("inf")},
      words=("smooth is not finite (infinite)",)),
    C("wheel-smooth-negative", "read_wheel", "@MBench_S1002_v3.prw", {"smooth": -1}, words=("smooth", "positive")),
    C("wheel-mirror-z-str", "read_wheel", "@MBench_S1002_v3.prw", {"mirror_z": "no"},
      words=("mirror_z must be True or False",)),
    C("slices-smooth-negative", "read_slices", {"s.slcs": slcs(), **{f"p{k}.txt": ARC for k in range(3)}},
      {"smooth": -1}, words=("s.slcs", "smooth", "positive")),
    C("slices-mirror-y-str", "read_slices", {"s.slcs": slcs(), **{f"p{k}.txt": ARC for k in range(3)}},
      {"mirror_y": "yes"}, words=("mirror_y must be True or False",)),
    # --- native files
    C("track-comma-decimal", "read_track", track("center,0,0,0,0,0,0,0,0,5"),
      words=("t.csv", "comma decimal separator", "decimal points"), line=4),
    C("track-semicolons", "read_track", TRACK_HEAD + TRACK_COLS.replace(",", ";") + "center;0;0;0;0;0;0;0;0\n",
      words=("separated by ';'", "commas"), line=3),
    C("track-underscore", "read_track", track("center,0,0,1_0,0,0,0,0,0"), words=("'1_0'", "not a number"),
      line=4),
    C("track-hex", "read_track", track("center,0,0,0x0,0,0,0,0,0"), words=("'0x0'", "not a number"), line=4),
    C("track-nan", "read_track", track("center,0,0,nan,0,0,0,0,0"), words=("NaN and infinity",), line=4),
    C("profiles-comma-decimal", "read_profiles", profiles("1,4,-30,3,0"),
      words=("pr.csv", "comma decimal separator"), line=5),
    C("profiles-underscore", "read_profiles", profiles("1,4,-3_0,-3"), words=("'-3_0'", "not a number"), line=5),
    C("profiles-column-twice", "read_profiles", PROF_HEAD + "section,S,y,z,y\n" + "".join(
        f"1,4,{y},{-abs(y) / 10},{y}\n" for y in (-30, -10, 0, 10, 30)),
      words=("'y' named twice", "name each column once"), line=4),
]

IDS = [c.id for c in CASES]
assert len(set(IDS)) == len(IDS), "case ids must be distinct"


def write_files(case, tmp_path):
    """Write a case's files in tmp_path; the path passed to the reader."""
    for name, content in case.files.items():
        target = tmp_path / name
        if isinstance(content, str) and content.startswith("@"):
            shutil.copy(contact_dir() / content[1:], target)
        elif isinstance(content, bytes):
            target.write_bytes(content)
        else:
            target.write_text(content, encoding="utf-8")
    main = case.main or (next(iter(case.files)) if case.files else None)
    return tmp_path / main if main else None


def call(case, tmp_path):
    """Run a case: what the reader returns (the test fails on any return)."""
    path = write_files(case, tmp_path)
    if case.reader == "WheelProfile":
        kw = {"y": np.linspace(-0.05, 0.05, 11), "z": np.linspace(-0.05, 0.05, 11) ** 2, **case.kwargs}
        return ss.WheelProfile(kw.pop("y"), kw.pop("z"), **kw)
    return getattr(ss, case.reader)(path, *case.args, **case.kwargs)


@pytest.mark.filterwarnings("ignore::switchsurf.errors.SwitchSurfWarning")
@pytest.mark.parametrize("case", CASES, ids=IDS)
def test_bad_input_is_refused_saying_where_and_what_to_do(case, tmp_path):
    with pytest.raises(SwitchSurfError) as exc:
        call(case, tmp_path)
    err = exc.value
    msg = str(err)
    assert isinstance(err, case.error), f"{type(err).__name__}: {msg}"
    for w in case.words:
        assert w in msg, f"{w!r} not in: {msg}"
    if case.files:
        assert err.file is not None and any(n in err.file for n in case.files), msg
    if case.line is not None:
        assert err.line == case.line, msg
        assert re.search(rf":{case.line}[:,] ", msg), msg
    assert err.fix, f"no fix in: {msg}"


def test_the_probe_is_large_enough():
    assert len(CASES) >= 90


# ------------------------------------------------------------------ what is read right


def test_decimal_commas_are_read_with_decimal_comma(tmp_path):
    p = tmp_path / "c.txt"
    p.write_text(PLAIN_COMMA)
    got = ss.read_txt(p, decimal=",", mirror_z=False)         # z rises end to end: not a rail head to orient
    np.testing.assert_array_equal(got.y, [12.5, 13.0, 13.5])
    np.testing.assert_array_equal(got.z, [3.25, 3.5, 3.75])
    p.write_text("12,5;3,25\n13,0;3,5\n")                    # European CSV: ';' between the columns
    np.testing.assert_array_equal(ss.read_txt(p, decimal=",", mirror_z=False).z, [3.25, 3.5])
    assert ss.read_contact_profile(p, decimal=",", mirror_z=False).n_points == 2


def test_decimal_commas_in_every_field_format(tmp_path):
    b = tmp_path / "b.ban"
    b.write_text(ban([q.replace(".", ",") for q in BAN_POINTS], "XYPoints={n}\nXOffset=1,5\nColumnDef=X,Y\n"))
    got = ss.read_ban(b, decimal=",")
    np.testing.assert_array_equal(got.y, [-28.5, -8.5, 1.5, 11.5, 31.5])
    r = tmp_path / "r.prr"
    r.write_text(prr([q.replace(".", ",") for q in BAN_POINTS], spline="  units.len.f = 1000,0\n"))
    np.testing.assert_array_equal(ss.read_prr(r, decimal=",").z, [10.0, 2.0, 0.0, 2.0, 10.0])
    ref = ss.read_prr(contact_dir() / "MBench_S1002_v3.prw")
    w = tmp_path / "w.prw"
    w.write_text(re.sub(r"(\d)\.(?=\d|\s|$)", r"\1,", (contact_dir() / "MBench_S1002_v3.prw").read_text(),
                        flags=re.M))
    got = ss.read_prr(w, decimal=",")
    np.testing.assert_array_equal(got.y, ref.y)
    np.testing.assert_array_equal(got.z, ref.z)
    wheel = ss.read_wheel(w, decimal=",")
    assert wheel.y.size > 100


def test_commas_as_separators_read_as_before(tmp_path):
    p = tmp_path / "c.txt"
    p.write_text("1.5,2.5\n3.5, 4.5\n5.5 ,6.5\n")
    np.testing.assert_array_equal(ss.read_txt(p, mirror_z=False).z, [2.5, 4.5, 6.5])
    p.write_text("1,2\n3,4\n")                               # ambiguous by default; decimal='.' says commas separate
    np.testing.assert_array_equal(ss.read_txt(p, decimal=".", mirror_z=False).y, [1.0, 3.0])


def test_columns_choose_y_and_z(tmp_path):
    p = tmp_path / "c.txt"
    p.write_text("7 -30 10\n7 0 0\n7 30 10\n")
    got = ss.read_txt(p, columns=(1, 2))
    np.testing.assert_array_equal(got.y, [-30.0, 0.0, 30.0])
    np.testing.assert_array_equal(got.z, [10.0, 0.0, 10.0])
    swapped = ss.read_contact_profile(p, columns=(2, 1), mirror_z=False)
    np.testing.assert_array_equal(swapped.y, [10.0, 0.0, 10.0])
    w = tmp_path / "w.txt"
    w.write_text("\n".join(f"0 {r}" for r in ARC.splitlines()))
    assert ss.read_wheel(w, columns=(1, 2), mirror_z=False).y.size == 13


def test_simpack_weight_column_stays_allowed(tmp_path):
    r = tmp_path / "r.prr"
    r.write_text(prr([q + " 1.0" for q in BAN_POINTS]))
    got = ss.read_prr(r)
    np.testing.assert_array_equal(got.weights, np.ones(5))


@pytest.mark.parametrize("name, reader", [("p.txt", "read_txt"), ("b.ban", "read_ban"), ("r.prr", "read_prr")])
def test_a_byte_order_mark_reads_as_without(tmp_path, name, reader):
    text = {"p.txt": PLAIN, "b.ban": ban(BAN_POINTS), "r.prr": prr()}[name]
    plain, bom = tmp_path / name, tmp_path / ("bom_" + name)
    plain.write_text(text, encoding="utf-8")
    bom.write_bytes(b"\xef\xbb\xbf" + text.encode("utf-8"))
    a, b = getattr(ss, reader)(plain), getattr(ss, reader)(bom)
    np.testing.assert_array_equal(a.y, b.y)
    np.testing.assert_array_equal(a.z, b.z)
    np.testing.assert_array_equal(a.lines, b.lines)
    u16 = tmp_path / ("u16_" + name)
    u16.write_bytes(text.encode("utf-16"))                    # with its byte-order mark
    np.testing.assert_array_equal(getattr(ss, reader)(u16).y, a.y)


def test_native_files_with_a_byte_order_mark(tmp_path):
    t, tb = tmp_path / "t.csv", tmp_path / "tb.csv"
    t.write_text(track())
    tb.write_bytes(b"\xef\xbb\xbf" + track().encode())
    np.testing.assert_array_equal(ss.read_track(t).left.Y, ss.read_track(tb).left.Y)
    p, pb = tmp_path / "p.csv", tmp_path / "pb.csv"
    p.write_text(profiles())
    pb.write_bytes(b"\xef\xbb\xbf" + profiles().encode())
    assert [s.S for s in ss.read_profiles(p)] == [s.S for s in ss.read_profiles(pb)]
    s = tmp_path / "s.slcs"
    s.write_bytes(b"\xef\xbb\xbf" + slcs().encode())
    assert ss.read_slcs(s).n_slices == 3


def test_read_wheel_still_reads_the_benchmark_wheel():
    w = ss.read_wheel(contact_dir() / "MBench_S1002_v3.prw", nominal_radius=0.46)
    assert w.nominal_radius == 0.46 and w.y.size > 100
