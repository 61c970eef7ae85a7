"""Command line: ``switchsurf demo``, ``build``, ``build-slices``, ``contact`` and ``geometry``.

Run ``switchsurf --help`` (or ``python -m switchsurf --help``). Long work
draws a progress bar on stderr once it has taken more than half a second
(:func:`switchsurf.progress.stderr_bar`); quick jobs print only their result.

Every option and every output is checked before any work. A user's mistake
(a file that is missing or cannot be read, a bad option value, data a
reader refuses) is answered with one line on stderr, ``switchsurf: error:
...`` naming the file, the option and the fix, and exit status 2; warnings
are one line each, ``switchsurf: warning: ...``. Outputs are written
atomically (:func:`switchsurf.files.atomic_write`): a run that fails or is
killed leaves the previous file as it was.
"""

from __future__ import annotations

import argparse
import math
import pathlib
import sys
import time
import warnings

from .errors import SwitchSurfError, SwitchSurfWarning
from .files import output_folder, output_path
from .progress import stderr_bar
from .validate import MAX_RADIUS, count, number, positive, real, real_scalar
from .validate import angle as check_angle
from .validate import length as check_length


def _demo(args):
    from .course.demo import run

    output_folder(args.out, what="the demo's output folder")
    run(args.out)
    return 0


def _grid_count(text, option):
    """The number of mesh points given to ``option``: a whole number >= 2."""
    return count(number(text, option, fix=f"write {option} as a whole number >= 2"), option, minimum=2,
                 why="a mesh needs at least 2 samples each way")


def _mesh_options(args, *inputs):
    """Check --out (a mesh format, a folder that can be written) and --n-t, --n-S before any work."""
    from .export import MESH_FORMATS

    output_path(args.out, suffixes=MESH_FORMATS, what="the mesh", inputs=inputs)
    args.n_t, args.n_S = _grid_count(args.n_t, "--n-t"), _grid_count(args.n_S, "--n-S")


# --------------------------------------------------------------- build
def _write(args, mesh):
    """Write the mesh, with a step on the bar: the writers take most of a large mesh's time."""
    from .export import write_mesh

    args.progress(0, 1, f"writing {args.out}")
    write_mesh(args.out, mesh)
    args.progress(1, 1, f"writing {args.out}")


def _slices_surface(args, path, longitudinal, **options):
    """(PartsSurface, where) of a .slcs file, on ``--track``'s curve or the straight reference line."""
    from .io.slcs import surface_from_slices

    if args.curve and not args.track:
        raise SwitchSurfError("--curve names a curve of a track file, but no --track was given",
                              fix="give --track TRACK, or drop --curve to use the straight reference line")
    curve, where = None, "a straight reference line"
    if args.track:
        from .io.track import read_track

        name = args.curve or args.side
        curve, where = read_track(args.track)[name], f"the {name} curve of {args.track}"
    surface = surface_from_slices(path, curve=curve, side=args.side,
                                  longitudinal=None if longitudinal == "auto" else longitudinal,
                                  profile_scale=args.profile_scale, progress=args.progress, **options)
    return surface, where


def _build(args):
    """``switchsurf build TRACK PROFILES --curve right --out FILE``: surface to a mesh file."""
    from .export import surface_mesh

    _mesh_options(args, args.track, args.profiles, args.incoming, args.outgoing)
    start = time.perf_counter()
    surface, _ = _switch_surface(args, args.track, args.profiles, spline=args.profile_spline,
                                 longitudinal=args.longitudinal, parameterisation=args.parameterisation,
                                 ends=args.ends)
    mesh = surface_mesh(surface, n_t=args.n_t, n_S=args.n_S, progress=args.progress)
    _write(args, mesh)
    angle, join, S = surface.max_crease()
    print(f"wrote {args.out}: {mesh.n_vertices} vertices, {mesh.n_faces} quads, {surface.n_segments} segments, "
          f"S = {surface.S_range[0]:.3f}..{surface.S_range[1]:.3f} m, largest join crease "
          f"{math.degrees(angle):.3f} deg ({time.perf_counter() - start:.2f} s)")
    return 0


def _add_build(sub):
    from .splines import SPLINE_KINDS

    b = sub.add_parser("build", help="build a switch surface from track and profile files and write a mesh",
                       description="Build the switch surface (thesis ch. 3) from a native track file and a "
                                   "native profile file, and write it as OBJ (with normals), legacy VTK or "
                                   "CSV points, chosen by the extension of --out.")
    b.add_argument("track", help="native track file (switchsurf-track)")
    b.add_argument("profiles", help="native profile file (switchsurf-profiles)")
    b.add_argument("--curve", choices=("left", "right"), default=None,
                   help="track curve the sections lie on (default: as declared in the profile file)")
    b.add_argument("--out", required=True, help="output mesh: .obj, .vtk or .csv")
    b.add_argument("--longitudinal", default="cubic", choices=SPLINE_KINDS,
                   help="spline in S through the section nodes (default cubic)")
    b.add_argument("--profile-spline", default="cubic", choices=SPLINE_KINDS,
                   help="spline z(y) of every section (default cubic)")
    b.add_argument("--parameterisation", default="y-linear", choices=("y-linear", "arc-length"))
    b.add_argument("--ends", default="sweep", choices=("sweep", "error"),
                   help="beyond the first and last section: swept end profiles (default) or nothing")
    _add_switch_options(b)
    b.add_argument("--n-t", default="21", help="mesh points across each segment, >= 2 (default 21)")
    b.add_argument("--n-S", default="301", help="mesh points along the track, >= 2 (default 301)")
    b.set_defaults(func=_build)


def _add_switch_options(parser):
    """The options of a thesis-mode switch read from native files, shared by build and contact."""
    parser.add_argument("--segmentation", choices=("sign", "pattern"), default="sign",
                        help="how each section is split: at the sign changes of z'' (the thesis's rule, "
                             "default) or by fitting the crown-valley-crown pattern (measured, noisy profiles)")
    parser.add_argument("--incoming", default=None,
                        help="native profile file of the plain rail before the switch (one section)")
    parser.add_argument("--outgoing", default=None,
                        help="native profile file of the plain rail after the switch (one section)")


def _switch_surface(args, track_file, profile_file, spline="cubic", **surface_options):
    """(SwitchSurface, description) from a native track file, profile file and the plain-rail ends."""
    from .io.profiles import read_profiles
    from .io.track import read_track
    from .surfaces.thesis import SwitchSurface

    rule = {} if args.segmentation == "sign" else {"segmentation": "pattern"}
    track = read_track(track_file)
    sections = read_profiles(profile_file, spline=spline, **rule)
    declared = {s.curve for s in sections if s.curve is not None}
    name = args.curve or (declared.pop() if len(declared) == 1 else "right")
    for k, sec in enumerate(sections):
        args.progress(k, len(sections), "segmenting sections")
        sec.check_segmentation()
    args.progress(len(sections), len(sections), "segmenting sections")
    # a plain rail head is one crown: with the pattern rule, that is its pattern
    end_rule = {} if args.segmentation == "sign" else {"segmentation": "pattern", "pattern": (-1,)}
    ends = {which: _end_profile(path, which, spline, **end_rule) if path else None
            for which, path in (("incoming", args.incoming), ("outgoing", args.outgoing))}
    surface = SwitchSurface(track[name], sections, **ends, **surface_options)
    complete = " with " + " and ".join(k for k, v in ends.items() if v is not None) if any(ends.values()) else ""
    return surface, (f"{pathlib.Path(profile_file).name} ({len(sections)} sections on the {name} curve of "
                     f"{pathlib.Path(track_file).name}{complete})")


def _build_slices(args):
    """``switchsurf build-slices FILE.slcs --out FILE [--track TRACK --curve right]``: parts mode to a mesh."""
    from .export import surface_mesh

    _mesh_options(args, args.slices, args.track)
    ds = positive(args.ds_mm, "--ds-mm", unit="mm", example="0.5")
    _profile_scale(args)
    reading = _reading(args)
    start = time.perf_counter()
    surface, where = _slices_surface(args, args.slices, args.longitudinal, ds=ds / 1000.0, **reading)
    mesh = surface_mesh(surface, n_t=args.n_t, n_S=args.n_S, progress=args.progress)
    _write(args, mesh)
    angle = surface.max_crease()[0]
    full = surface.n_segments * args.n_S * args.n_t
    absent = f", {full - mesh.n_vertices} samples of absent parts left out" if mesh.n_vertices < full else ""
    print(f"wrote {args.out}: {mesh.n_vertices} vertices, {mesh.n_faces} quads, {surface.n_segments} parts, "
          f"{surface.slices.n_slices} slices on {where}, S = {surface.S_range[0]:.4f}..{surface.S_range[1]:.4f} m, "
          f"longitudinal {surface.longitudinal}, largest join crease {math.degrees(angle):.3g} deg{absent} "
          f"({time.perf_counter() - start:.2f} s)")
    return 0


def _add_reading_options(parser, prefix, what):
    """``--[PREFIX]mirror-y/--no-...``, ``--[PREFIX]mirror-z/--no-...`` and ``--[PREFIX]smooth LAM`` for ``what``."""
    opt = f"--{prefix}"
    parser.add_argument(f"{opt}mirror-y", action=argparse.BooleanOptionalAction, default=None,
                        help=f"negate y of {what} as read, before --side (a file whose y runs towards the "
                             "gauge side; CONTACT's MIRRORY = 1). Default: as written")
    parser.add_argument(f"{opt}mirror-z", action=argparse.BooleanOptionalAction, default=None,
                        help=f"negate z of {what} (--no-...: read z as written). Default: CONTACT's rule for "
                             "MiniProf and plain text (a rail's crown up, a wheel's flange down), SIMPACK as written")
    parser.add_argument(f"{opt}smooth", type=float, default=None, metavar="LAM",
                        help=f"smooth {what} as CONTACT does (its SMOOTH, lambda > 0). Default: not smoothed")


def _reading(args, prefix=""):
    """The reader options ``mirror_y``, ``mirror_z``, ``smooth`` given with ``prefix`` (``smooth`` checked)."""
    smooth = getattr(args, f"{prefix}smooth")
    option = f"--{prefix.replace('_', '-')}smooth"
    if smooth is not None:
        smooth = positive(smooth, option, unit="", example="10 (CONTACT's SMOOTH)")
    return {"mirror_y": getattr(args, f"{prefix}mirror_y"), "mirror_z": getattr(args, f"{prefix}mirror_z"),
            "smooth": smooth}


def _add_build_slices(sub):
    from .surfaces.parts import LONGITUDINAL_KINDS

    b = sub.add_parser("build-slices", help="build a parts-mode surface from a CONTACT slices file and write a mesh",
                       description="Build the parts-mode surface (CONTACT's scheme for switches and crossings) "
                                   "from a .slcs file, along a straight reference line or a track curve, and "
                                   "write it as OBJ, legacy VTK or CSV points, chosen by the extension of --out. "
                                   "Samples where a part is absent are left out of the mesh.")
    b.add_argument("slices", help="CONTACT slices file (.slcs); profiles relative to its folder")
    b.add_argument("--out", required=True, help="output mesh: .obj, .vtk or .csv")
    b.add_argument("--side", choices=("right", "left"), default="right",
                   help="rail the slices describe (default right; left mirrors y)")
    b.add_argument("--track", default=None, help="native track file to place the slices on (default: straight, S = X)")
    b.add_argument("--curve", choices=("left", "right"), default=None,
                   help="curve of --track the slices lie on (default: --side)")
    b.add_argument("--longitudinal", default="auto", choices=("auto",) + LONGITUDINAL_KINDS,
                   help="scheme in S: auto (published, adaptive where the spacing is extreme), or one of them")
    b.add_argument("--ds-mm", type=float, default=0.5, help="resampling step along each part in mm (default 0.5)")
    b.add_argument("--profile-scale", type=float, default=None,
                   help="mm per unit of plain-text profiles (1000 for metres; default: guessed per file)")
    _add_reading_options(b, "", "every slice profile")
    b.add_argument("--n-t", default="21", help="mesh points across each part, >= 2 (default 21)")
    b.add_argument("--n-S", default="301", help="mesh points along the track, >= 2 (default 301)")
    b.set_defaults(func=_build_slices)


# --------------------------------------------------------------- contact
def positions(text, option):
    """Positions (m) from ``a:b:n`` (n values from a to b), ``a,b,...`` or one number ``a``.

    Parameters
    ----------
    text : str
        The option's value as typed, in m: ``"0:2:5"``, ``"0.5,1,1.5"`` or
        ``"3"``.
    option : str
        The option's name (``"--S"``, ``"--y"``), for messages.

    Returns
    -------
    ndarray, shape (n,)
        The positions (m): ``n`` evenly spaced from a to b inclusive, the
        listed values in the order given, or the one number.

    Raises
    ------
    SwitchSurfError
        Anything else, naming the option: text that is not a number, NaN or
        infinity, a count n that is not a whole number >= 1, or n = 1 with a != b.
    """
    import numpy as np

    form = f"write {option} as a:b:n (n positions from a to b, in m), a list a,b,c or one number"
    parts = text.split(":")
    if len(parts) not in (1, 3):
        raise SwitchSurfError(f"{option} {text!r} is not a range of positions", fix=form)
    name = f"{option} {text!r}"
    if len(parts) == 3:
        a, b, n = (number(p, name, fix=form) for p in parts)
        a, b = real([a, b], name, fix=f"nan and inf are not finite positions; {form}")
        n = count(n, f"n of {option} {text}", minimum=1)
        if n == 1 and a != b:
            raise SwitchSurfError(f"{option} {text}: n = {n} positions cannot run from {a:g} to {b:g}",
                                  fix="give n >= 2, or a single number")
        return np.linspace(a, b, n)
    values = [number(v, name, fix=form) for v in text.split(",")]
    return np.atleast_1d(real(values if len(values) > 1 else values[0], name,
                                       fix=f"nan and inf are not finite positions; {form}"))


def _profile_scale(args):
    """Check --profile-scale (mm per unit of plain-text profiles), when given."""
    if args.profile_scale is not None:
        args.profile_scale = positive(args.profile_scale, "--profile-scale", unit="",
                                               example="1000 for metres")


def _end_profile(path, which, spline, **options):
    from .io.profiles import read_profiles

    found = read_profiles(path, spline=spline, **options)
    if len(found) != 1:
        raise SwitchSurfError(f"the {which} profile file holds {len(found)} sections; it must hold one", file=path,
                              fix=f"give --{which} a file with the single plain-rail section "
                                  f"{'before the first' if which == 'incoming' else 'after the last'} section")
    return found[0]


def _contact_surface(args, reading):
    """(surface, description) of the contact command's SOURCE: a .slcs file (its profiles read with the options
    ``reading``), or a native track and profiles."""
    from .splines import SPLINE_KINDS
    from .surfaces.parts import LONGITUDINAL_KINDS

    if len(args.source) not in (1, 2):
        raise SwitchSurfError(f"{len(args.source)} SOURCE files given", fix="give a .slcs file, or TRACK PROFILES")
    if len(args.source) == 1:
        slices = args.source[0]
        if pathlib.Path(slices).suffix.lower() != ".slcs":
            raise SwitchSurfError(f"one SOURCE file, {slices!r}, is not a slices file (.slcs)",
                                  fix="give a CONTACT .slcs file, or a native track file and its profile file")
        if args.incoming or args.outgoing:
            raise SwitchSurfError("--incoming/--outgoing add plain rails to the thesis-mode switch; a slices "
                                  "file holds its own end slices", fix="drop them, or give TRACK PROFILES")
        if args.segmentation != "sign":
            raise SwitchSurfError("--segmentation splits the sections of TRACK PROFILES; a slices file's parts "
                                  "are given by its feature points",
                                  fix="drop --segmentation (in Python, SliceSet.segmented() fits a pattern)")
        kinds = ("auto",) + LONGITUDINAL_KINDS
        longitudinal = args.longitudinal or "auto"
        if longitudinal not in kinds:
            raise SwitchSurfError(f"--longitudinal {longitudinal} is not a scheme of parts mode",
                                  fix="use one of " + ", ".join(kinds))
        surface, where = _slices_surface(args, slices, longitudinal, **reading)
        return surface, f"{pathlib.Path(slices).name} ({surface.slices.n_slices} slices on {where})"
    if args.track:
        raise SwitchSurfError("--track places a slices file; with TRACK PROFILES the track is the first SOURCE",
                              fix="drop --track")
    longitudinal = args.longitudinal or "cubic"
    if longitudinal not in SPLINE_KINDS:
        raise SwitchSurfError(f"--longitudinal {longitudinal} is not a spline kind",
                              fix="use one of " + ", ".join(SPLINE_KINDS))
    track_file, profile_file = args.source
    return _switch_surface(args, track_file, profile_file, longitudinal=longitudinal)


def _contact(args):
    """``switchsurf contact SOURCE --wheel FILE --S a:b:n --y a:b:n --out scan.csv``: first touch on a grid."""
    import numpy as np

    from .contact import contact_scan, read_wheel
    from .io.scan import write_scan_csv

    output_path(args.out, suffixes=(".csv",), what="the scan", format="CSV",
                inputs=(*args.source, args.wheel, args.track, args.incoming, args.outgoing))
    S_values, y_values = positions(args.S, "--S"), positions(args.y, "--y")
    check_length(args.nominal_radius, "--nominal-radius", max_plausible=MAX_RADIUS, example="0.46")
    check_angle(args.roll, "--roll")
    check_angle(args.yaw, "--yaw")
    if args.pivot_y is not None:
        real_scalar(args.pivot_y, "--pivot-y", fix="give --pivot-y in metres, e.g. 0.75")
    positive(args.near, "--near", zero=True, unit="m", example="0.0005 (0.5 mm)")
    _profile_scale(args)
    reading, wheel_reading = _reading(args), _reading(args, "wheel_")
    if len(args.source) != 1 and any(v is not None for v in reading.values()):
        raise SwitchSurfError("--mirror-y, --mirror-z and --smooth read the profiles of a slices file; native "
                              "profile files are in switchsurf's frame already",
                              fix="drop them, or give a .slcs file (for the wheel: --wheel-mirror-y, ...)")
    start = time.perf_counter()
    wheel = read_wheel(args.wheel, nominal_radius=args.nominal_radius, side=args.side, **wheel_reading)
    surface, where = _contact_surface(args, reading)
    S, y = (a.ravel() for a in np.meshgrid(S_values, y_values, indexing="ij"))
    scan = contact_scan(surface, wheel, S, y, roll=args.roll, yaw=args.yaw, pivot_y=args.pivot_y, near=args.near,
                        progress=args.progress)
    write_scan_csv(args.out, scan)
    two = int(np.count_nonzero(scan.n_contacts > 1))
    print(f"wrote {args.out}: {S.size} positions ({S_values.size} S x {y_values.size} y) on {where}, "
          f"dz {1000 * scan.dz.min():.4f}..{1000 * scan.dz.max():.4f} mm, first contact at y = "
          f"{1000 * scan.y.min():.2f}..{1000 * scan.y.max():.2f} mm, two or more contacts at {two} positions "
          f"({time.perf_counter() - start:.2f} s)")
    return 0


_CONTACT_HELP = """SOURCE is a CONTACT slices file (FILE.slcs; parts mode, along a straight
reference line unless --track and --curve place it), or a native track file
followed by its native profile file (TRACK PROFILES; thesis mode on the
curve of --curve, default as declared in the profile file), optionally made
the complete switch by --incoming and --outgoing plain-rail profile files.

Positions are in metres in the surface's track frame: --S the wheel centre's
track position, --y its lateral shift (to the left); a:b:n gives n values
from a to b, a,b,c a list, a single number one value. Every S is combined
with every y.

The CSV has one header row and one row per (S, y), S outer:
  S, shift       the position asked for (m)
  dz             vertical shift of the wheel at first touch (m, up)
  x, y, z        the first contact's rail point (m)
  angle          its contact angle (rad)
  radius         the wheel's rolling radius there (m)
  y_wheel        its place on the wheel profile (m)
  x_wheel        its distance ahead of the wheel centre (m)
  n_contacts     local gap minima within --near
  second_gap     the second contact's gap (m; nan when there is none)
  second_y       its lateral place (m; nan when there is none)

examples:
  switchsurf contact switchsurf/data/contact/uk_crossing.slcs --profile-scale 1000 \\
      --longitudinal not-a-knot --wheel switchsurf/data/contact/MBench_S1002_v3.prw \\
      --S 0.2:0.3:101 --y 0 --out uk_scan.csv
  switchsurf contact switchsurf/data/demo_track.csv switchsurf/data/demo_switch.csv \\
      --incoming switchsurf/data/demo_incoming.csv --outgoing switchsurf/data/demo_outgoing.csv \\
      --wheel switchsurf/data/contact/MBench_S1002_v3.prw --S 0:29:59 --y -0.004:0.004:5 --out demo_scan.csv
"""


def _add_contact(sub):
    c = sub.add_parser("contact", help="first touch of a wheel on a running surface at many positions, to CSV",
                       description="Lower a wheel of revolution onto the running surface at every (S, y)\n"
                                   "position asked for and write where it first touches: the vertical shift,\n"
                                   "the contacts, their angles and gaps (switchsurf.contact_scan).",
                       epilog=_CONTACT_HELP, formatter_class=argparse.RawDescriptionHelpFormatter)
    c.add_argument("source", nargs="+", metavar="SOURCE",
                   help="FILE.slcs, or TRACK PROFILES (native track and profile files)")
    c.add_argument("--wheel", required=True,
                   help="wheel profile file (.prw, .whl/.ban or two-column text, CONTACT's frame, mm)")
    c.add_argument("--S", required=True, help="track positions of the wheel centre, a:b:n (m)")
    c.add_argument("--y", default="0", help="lateral shifts of the wheel, a:b:n (m, to the left; default 0)")
    c.add_argument("--out", required=True, help="output file (.csv)")
    c.add_argument("--nominal-radius", type=float, default=0.46,
                   help="wheel rolling radius at the profile origin (m, default 0.46)")
    c.add_argument("--side", choices=("right", "left"), default="right",
                   help="side of the track of the wheel and the rail (default right)")
    c.add_argument("--roll", type=float, default=0.0, help="roll of the wheel about x (rad, default 0)")
    c.add_argument("--yaw", type=float, default=0.0, help="yaw of the wheel about z (rad, default 0)")
    c.add_argument("--pivot-y", type=float, default=None,
                   help="lateral place of the wheelset centre at y = 0 from the rail's profile origin "
                        "(m; needed with --roll or --yaw, e.g. 0.75)")
    c.add_argument("--near", type=float, default=0.0005,
                   help="gap (m) within which a further gap minimum is reported as a contact (default 0.0005)")
    c.add_argument("--curve", choices=("left", "right"), default=None,
                   help="track curve of the sections (TRACK PROFILES) or of --track (slices)")
    _add_switch_options(c)
    c.add_argument("--longitudinal", default=None,
                   help="scheme in S: a spline kind for TRACK PROFILES (default cubic); auto, not-a-knot, "
                        "adaptive or pchip for slices (default auto)")
    c.add_argument("--track", default=None, help="native track file to place a slices file on (default: straight)")
    c.add_argument("--profile-scale", type=float, default=None,
                   help="mm per unit of plain-text slice profiles (1000 for metres; default: guessed per file)")
    _add_reading_options(c, "", "the slice profiles")
    _add_reading_options(c, "wheel-", "the wheel profile")
    c.set_defaults(func=_contact)


# --------------------------------------------------------------- geometry
def _plain_or_switch(curve, sections, ends, longitudinal):
    """A thesis-mode rail on ``curve``: one section swept along it (a plain rail), or the switch."""
    from .surfaces.thesis import SwitchSurface

    if len(sections) == 1:
        if any(ends.values()):
            raise SwitchSurfError("--incoming/--outgoing join a switch's sections to the plain rail; this rail "
                                  "is one section, a plain rail already", fix="drop them for this rail")
        lo, hi = curve.S_range
        return SwitchSurface(curve, [sections[0].replace(S=lo), sections[0].replace(S=hi)], longitudinal="linear")
    return SwitchSurface(curve, sections, longitudinal=longitudinal, **ends)


def _geometry_ends(args):
    """{side: {"incoming": ProfileSection or None, "outgoing": ...}} from the curves --incoming/--outgoing declare."""
    from .io.profiles import read_profiles

    ends = {side: {"incoming": None, "outgoing": None} for side in ("left", "right")}
    rule = {} if args.segmentation == "sign" else {"segmentation": "pattern", "pattern": (-1,)}
    for which in ("incoming", "outgoing"):
        for path in getattr(args, which) or ():
            found = read_profiles(path, **rule)
            curve = found[0].curve if len(found) == 1 else None
            if len(found) != 1 or curve not in ends:
                raise SwitchSurfError(f"the {which} profile file must hold one section on a declared curve "
                                      f"(left or right); it holds {len(found)} on {curve}", file=path,
                                      fix="give a native profile file with one section and a '# curve: left' "
                                          "or '# curve: right' line")
            if ends[curve][which] is not None:
                raise SwitchSurfError(f"two --{which} files for the {curve} rail", file=path,
                                      fix=f"give at most one --{which} per rail")
            ends[curve][which] = found[0]
    return ends


def _geometry_profiles(args):
    """(RailPair, description) of TRACK LEFT_PROFILES RIGHT_PROFILES: thesis-mode rails on the track's curves."""
    from .io.profiles import read_profiles
    from .io.track import read_track
    from .splines import SPLINE_KINDS
    from .contact import RailPair

    for option in ("track", "gauge", "depth"):
        if getattr(args, option) is not None:
            raise SwitchSurfError(f"--{option} places slices files; with TRACK LEFT RIGHT the rails lie on "
                                  "the track's own curves", fix=f"drop --{option}")
    longitudinal = args.longitudinal or "cubic"
    if longitudinal not in SPLINE_KINDS:
        raise SwitchSurfError(f"--longitudinal {longitudinal} is not a spline kind",
                              fix="use one of " + ", ".join(SPLINE_KINDS))
    track_file, *files = args.source
    track = read_track(track_file)
    ends = _geometry_ends(args)
    rule = {} if args.segmentation == "sign" else {"segmentation": "pattern"}
    surfaces = {}
    for side, path in zip(("left", "right"), files):
        sections = read_profiles(path, **rule)
        if len(sections) == 1 and rule:        # a plain rail head is one crown: with the pattern rule, that
            sections = read_profiles(path, segmentation="pattern", pattern=(-1,))
        declared = {sec.curve for sec in sections if sec.curve is not None}
        if declared and declared != {side}:
            raise SwitchSurfError(f"the {side} rail's profile file declares the {declared.pop()} curve", file=path,
                                  fix="give TRACK LEFT_PROFILES RIGHT_PROFILES in that order")
        for sec in sections:
            sec.check_segmentation()
        surfaces[side] = _plain_or_switch(track[side], sections, ends[side], longitudinal)
    rails = RailPair.from_track(track, surfaces["left"], surfaces["right"])
    names = " and ".join(pathlib.Path(f).name for f in files)
    return rails, f"{names} on the curves of {pathlib.Path(track_file).name}"


def _geometry_slices(args):
    """(RailPair, description) of LEFT.slcs RIGHT.slcs: parts mode, on --track's curves or by the gauge rule."""
    from .contact import RailPair
    from .io.slcs import surface_from_slices
    from .surfaces.parts import LONGITUDINAL_KINDS

    if args.incoming or args.outgoing or args.segmentation != "sign":
        raise SwitchSurfError("--incoming, --outgoing and --segmentation build thesis-mode rails; a slices file "
                              "holds its own end slices and parts", fix="drop them, or give TRACK LEFT RIGHT")
    longitudinal = args.longitudinal or "auto"
    kinds = ("auto",) + LONGITUDINAL_KINDS
    if longitudinal not in kinds:
        raise SwitchSurfError(f"--longitudinal {longitudinal} is not a scheme of parts mode",
                              fix="use one of " + ", ".join(kinds))
    track = None
    if args.track:
        from .io.track import read_track

        if args.gauge is not None or args.depth is not None:
            raise SwitchSurfError("--gauge/--depth place the slices by the gauge rule; with --track they lie on "
                                  "its curves", fix="drop --gauge and --depth, or --track")
        track = read_track(args.track)
    surfaces = {side: surface_from_slices(path, curve=track[side] if track else None, side=side,
                                          longitudinal=None if longitudinal == "auto" else longitudinal,
                                          profile_scale=args.profile_scale, progress=args.progress)
                for side, path in zip(("left", "right"), args.source)}
    names = " and ".join(pathlib.Path(f).name for f in args.source)
    if track is not None:
        return RailPair.from_track(track, surfaces["left"], surfaces["right"]), \
            f"{names} on the curves of {pathlib.Path(args.track).name}"
    gauge = 1.435 if args.gauge is None else args.gauge
    depth = 0.014 if args.depth is None else args.depth
    rails = RailPair.by_gauge(surfaces["left"], surfaces["right"], gauge=gauge, depth=depth)
    return rails, f"{names}, {1000 * gauge:g} mm gauge {1000 * depth:g} mm down (profile origins " \
                  f"{rails.spacing:.6f} m apart)"


def _geometry_rails(args):
    """The RailPair of the geometry command's SOURCE: TRACK LEFT RIGHT, or LEFT.slcs RIGHT.slcs."""
    slcs = [pathlib.Path(f).suffix.lower() == ".slcs" for f in args.source]
    if len(args.source) == 2 and all(slcs):
        return _geometry_slices(args)
    if len(args.source) == 3 and not any(slcs):
        return _geometry_profiles(args)
    raise SwitchSurfError(f"{len(args.source)} SOURCE files given ({', '.join(args.source)})",
                          fix="give TRACK LEFT_PROFILES RIGHT_PROFILES (native files), or LEFT.slcs RIGHT.slcs")


def _geometry_wheelset(args):
    """The Wheelset of --wheel (and --left-wheel), by --spacing or by the flange backs."""
    from .contact import Wheelset, read_wheel

    left = read_wheel(args.left_wheel or args.wheel, nominal_radius=args.nominal_radius, side="left")
    right = read_wheel(args.wheel, nominal_radius=args.nominal_radius, side="right")
    if args.flange_back is not None:
        if args.spacing is not None:
            raise SwitchSurfError("--spacing and --flange-back both place the wheels",
                                  fix="give one: --spacing (profile origins) or --flange-back (flange backs)")
        return Wheelset.by_flange_back(left, right, distance=args.flange_back, position=args.flange_back_position)
    return Wheelset(left, right, spacing=1.5 if args.spacing is None else args.spacing)


def _geometry(args):
    """``switchsurf geometry SOURCE --wheel W --S a:b:n --y a:b:n --out table.csv``: contact geometry functions."""
    import numpy as np

    from .contact import contact_geometry

    output_path(args.out, suffixes=(".csv",), what="the table", format="CSV",
                inputs=(*args.source, args.wheel, args.left_wheel, args.track,
                        *(args.incoming or ()), *(args.outgoing or ())))
    S_values, y_values = positions(args.S, "--S"), positions(args.y, "--y")
    check_length(args.nominal_radius, "--nominal-radius", max_plausible=MAX_RADIUS, example="0.46")
    check_angle(args.yaw, "--yaw")
    for option, example in (("spacing", "1.5"), ("flange_back", "1.360"), ("gauge", "1.435"), ("depth", "0.014")):
        if getattr(args, option) is not None:
            positive(getattr(args, option), "--" + option.replace("_", "-"), unit="m", example=example)
    real_scalar(args.flange_back_position, "--flange-back-position", fix="give it in metres, e.g. -0.070")
    _profile_scale(args)
    start = time.perf_counter()
    wheelset = _geometry_wheelset(args)
    rails, where = _geometry_rails(args)
    table = contact_geometry(rails, wheelset, S_values, y_values, yaw=args.yaw, progress=args.progress)
    table.to_csv(args.out)
    jumps = int(np.count_nonzero(np.abs(np.diff(table.right.y, axis=0)) > 0.005)
                + np.count_nonzero(np.abs(np.diff(table.left.y, axis=0)) > 0.005))
    print(f"wrote {args.out}: {S_values.size * y_values.size} positions ({S_values.size} S x {y_values.size} y) "
          f"of the wheelset on {where}, delta r {1000 * np.nanmin(table.delta_r):.4f}.."
          f"{1000 * np.nanmax(table.delta_r):.4f} mm, roll {1000 * np.nanmin(table.roll):.4f}.."
          f"{1000 * np.nanmax(table.roll):.4f} mrad, {jumps} jumps of a contact by more than 5 mm between "
          f"neighbouring S ({time.perf_counter() - start:.2f} s)")
    return 0


_GEOMETRY_HELP = """SOURCE is a native track file and the native profile files of its left and
right rails (TRACK LEFT RIGHT; thesis mode on the track's curves, a file of one
section a plain rail swept along its curve; --incoming and --outgoing join a
switch to its plain rails, each to the rail of the curve its file declares),
or a pair of CONTACT slices files (LEFT.slcs RIGHT.slcs; parts mode, on the
curves of --track, or on straight lines placed by the gauge rule: --gauge
measured --depth below the top of each rail, between the gauge faces).

The wheels: --wheel is read as the right wheel and, mirrored, as the left one
(--left-wheel another file); their profile origins --spacing apart (default
1.5 m), or placed by their flange backs: --flange-back distance, the flange
back at --flange-back-position in the profile (CONTACT's FBDIST and FBPOS;
-0.070 for CONTACT's S1002, 0 for MiniProf wheels).

Positions are in metres in the track centre line's frame: --S the wheelset
centre's track position, --y its lateral displacement (to the left); a:b:n
gives n values from a to b, a,b,c a list, a single number one value. Every S
is combined with every y. The wheelset rests on both rails without load.

The CSV has one row per (S, y), S outer, and columns (switchsurf.contact_geometry):
  S, y, dz, roll, delta_r (r_left - r_right), and per wheel (left_, right_)
  the first contact's y on the rail, y_wheel, radius, angle, n_contacts and
  second_gap; lengths in m, angles in rad.

examples:
  switchsurf geometry switchsurf/data/demo_track.csv switchsurf/data/demo_left_rail.csv \\
      switchsurf/data/demo_switch.csv --incoming switchsurf/data/demo_incoming.csv \\
      --outgoing switchsurf/data/demo_outgoing.csv --wheel switchsurf/data/contact/MBench_S1002_v3.prw \\
      --S 0:29:30 --y -0.006:0.006:7 --out demo_geometry.csv
  switchsurf geometry left.slcs right.slcs --wheel s1002.prw --flange-back 1.360 \\
      --flange-back-position -0.070 --S 0:10:101 --y 0 --out table.csv
"""


def _add_geometry(sub):
    c = sub.add_parser("geometry", help="contact geometry functions of a wheelset on two rails, to CSV",
                       description="Rest a rigid wheelset on both rails at every (S, y) position asked for and\n"
                                   "write its lift, roll, rolling radius difference and each wheel's contact\n"
                                   "(switchsurf.contact_geometry).",
                       epilog=_GEOMETRY_HELP, formatter_class=argparse.RawDescriptionHelpFormatter)
    c.add_argument("source", nargs="+", metavar="SOURCE",
                   help="TRACK LEFT_PROFILES RIGHT_PROFILES (native files), or LEFT.slcs RIGHT.slcs")
    c.add_argument("--wheel", required=True,
                   help="wheel profile file (.prw, .whl/.ban or two-column text, CONTACT's frame, mm): the right "
                        "wheel, and mirrored the left one")
    c.add_argument("--left-wheel", default=None, help="another profile file for the left wheel")
    c.add_argument("--S", required=True, help="track positions of the wheelset centre, a:b:n (m)")
    c.add_argument("--y", default="0", help="lateral places of the wheelset centre, a:b:n (m, to the left; default 0)")
    c.add_argument("--out", required=True, help="output file (.csv)")
    c.add_argument("--nominal-radius", type=float, default=0.46,
                   help="wheel rolling radius at the profile origin (m, default 0.46)")
    c.add_argument("--spacing", type=float, default=None,
                   help="distance between the wheels' profile origins (m, default 1.5)")
    c.add_argument("--flange-back", type=float, default=None,
                   help="place the wheels by their flange-back distance instead (m, e.g. 1.360)")
    c.add_argument("--flange-back-position", type=float, default=0.0,
                   help="where the flange back lies in the wheel profile, towards the field side (m; default 0, "
                        "MiniProf; -0.070 for CONTACT's S1002)")
    c.add_argument("--yaw", type=float, default=0.0, help="yaw of the wheelset about z (rad, default 0)")
    c.add_argument("--incoming", action="append", default=None,
                   help="native profile file of a plain rail before a switch (one section; the rail of its curve)")
    c.add_argument("--outgoing", action="append", default=None,
                   help="native profile file of a plain rail after a switch (one section; the rail of its curve)")
    c.add_argument("--segmentation", choices=("sign", "pattern"), default="sign",
                   help="how each section is split (TRACK LEFT RIGHT): at the sign changes of z'' (default) "
                        "or by fitting the crown-valley-crown pattern")
    c.add_argument("--longitudinal", default=None,
                   help="scheme in S: a spline kind for TRACK LEFT RIGHT (default cubic); auto, not-a-knot, "
                        "adaptive or pchip for slices (default auto)")
    c.add_argument("--track", default=None, help="native track file whose curves carry the slices")
    c.add_argument("--gauge", type=float, default=None, help="track gauge for slices without --track (m, default 1.435)")
    c.add_argument("--depth", type=float, default=None,
                   help="gauge measuring depth below the top of the rails (m, default 0.014)")
    c.add_argument("--profile-scale", type=float, default=None,
                   help="mm per unit of plain-text slice profiles (1000 for metres; default: guessed per file)")
    c.set_defaults(func=_geometry)


class _Mistake(Exception):
    """A command line argparse refused, with the message to print."""


class _Parser(argparse.ArgumentParser):
    """argparse, answering a mistake with one line (the usage is one ``--help`` away) instead of two."""

    def error(self, message):
        raise _Mistake(f"{message} (see {self.prog} --help)")


def _parser():
    p = _Parser(prog="switchsurf", description=__doc__.splitlines()[0])
    sub = p.add_subparsers(dest="command", required=True)
    d = sub.add_parser("demo", help="summarise the bundled demo switch and write its figures")
    d.add_argument("--out", default="demo-output", help="output folder (default: demo-output)")
    d.set_defaults(func=_demo)
    _add_build(sub)
    _add_build_slices(sub)
    _add_contact(sub)
    _add_geometry(sub)
    return p


#: Options whose value may be a range starting with a minus sign (argparse would take it for an option).
_RANGE_OPTIONS = ("--S", "--y")


def _attach_negative_ranges(argv):
    """``--y -0.004:0.004:5`` → ``--y=-0.004:0.004:5``: argparse reads a lone ``-0.004`` as a number, but
    not a range that starts with a minus sign."""
    out, k = [], 0
    while k < len(argv):
        a = argv[k]
        nxt = argv[k + 1] if k + 1 < len(argv) else ""
        if a in _RANGE_OPTIONS and len(nxt) > 1 and nxt[0] == "-" and (nxt[1].isdigit() or nxt[1] == "."):
            out.append(f"{a}={nxt}")
            k += 2
        else:
            out.append(a)
            k += 1
    return out


def _one_line(text):
    """``text`` on one line: its lines joined by "; "."""
    return "; ".join(part.strip() for part in str(text).splitlines() if part.strip())


def main(argv=None):
    """Entry point; returns the process exit code.

    0 when the job is done; 2 for a user's mistake, told in one line on
    stderr (``switchsurf: error: ...``); 130 when interrupted. An unexpected
    exception, a bug, propagates with its traceback.

    Parameters
    ----------
    argv : sequence of str, optional
        The command-line arguments after the program's name (``["build",
        "track.csv", ...]``); default ``sys.argv[1:]``.

    Returns
    -------
    int
        The exit code: 0, 2 or 130 as above (``--help`` and ``--version``
        give argparse's, 0).
    """
    argv = sys.argv[1:] if argv is None else list(argv)
    try:
        args = _parser().parse_args(_attach_negative_ranges(argv))
    except _Mistake as exc:
        print(f"switchsurf: error: {_one_line(exc)}", file=sys.stderr)
        return 2
    except SystemExit as exc:              # --help, --version
        return exc.code if isinstance(exc.code, int) else 0
    args.progress = stderr_bar()
    shown = warnings.showwarning

    def show(message, category, filename, lineno, file=None, line=None):
        if not issubclass(category, SwitchSurfWarning):
            return shown(message, category, filename, lineno, file, line)
        args.progress.close()
        print(f"switchsurf: warning: {_one_line(message)}", file=sys.stderr if file is None else file)

    def fail(text):
        args.progress.close()
        print(f"switchsurf: error: {_one_line(text)}", file=sys.stderr)
        return 2

    with warnings.catch_warnings():
        warnings.showwarning = show
        try:
            return args.func(args)
        except SwitchSurfError as exc:
            return fail(exc)
        except OSError as exc:             # a file the system refused to read or write
            where = f"{exc.filename}: " if exc.filename else ""
            return fail(f"{where}{exc.strerror or exc}")
        except KeyboardInterrupt:
            args.progress.close()
            print("switchsurf: interrupted", file=sys.stderr)
            return 130


if __name__ == "__main__":
    sys.exit(main())
