"""Command line: ``switchsurf demo``, ``switchsurf build`` and ``switchsurf build-slices``.

Run ``switchsurf --help`` (or ``python -m switchsurf --help``).
"""

from __future__ import annotations

import argparse
import math
import pathlib
import sys
import time

from .errors import SwitchSurfError


def _demo(args):
    from .course.demo import run

    run(args.out)
    return 0


# --------------------------------------------------------------- build
class _Steps:
    """Step messages on stderr, once a job has taken more than a moment (0.5 s): a quick
    job prints nothing but its result."""

    def __init__(self, prefix, delay=0.5):
        self.prefix, self.delay, self.start = prefix, delay, time.perf_counter()

    def __call__(self, message):
        if time.perf_counter() - self.start > self.delay:
            print(f"{self.prefix}: {message} ...", file=sys.stderr, flush=True)


def _build(args):
    """``switchsurf build TRACK PROFILES --curve right --out FILE``: surface to a mesh file."""
    from .export import MESH_FORMATS, surface_mesh, write_mesh
    from .io.profiles import read_profiles
    from .io.track import read_track
    from .surfaces.thesis import SwitchSurface

    if pathlib.Path(args.out).suffix.lower() not in MESH_FORMATS:
        raise SwitchSurfError(f"cannot tell the mesh format from {args.out!r}",
                              fix="name the output file .obj, .vtk or .csv")
    start = time.perf_counter()
    progress = _Steps("switchsurf build")
    progress(f"reading track {args.track}")
    track = read_track(args.track)
    progress(f"reading profiles {args.profiles}")
    sections = read_profiles(args.profiles, spline=args.profile_spline)
    declared = {s.curve for s in sections if s.curve is not None}
    name = args.curve or (declared.pop() if len(declared) == 1 else "right")
    for k, sec in enumerate(sections):
        progress(f"segmenting section {k + 1}/{len(sections)} (S = {sec.S:.3f} m)")
        sec.breakpoints
    progress(f"building the surface on the {name} curve from {len(sections)} sections")
    surface = SwitchSurface(track[name], sections, longitudinal=args.longitudinal,
                            parameterisation=args.parameterisation, ends=args.ends)
    progress(f"evaluating a {args.n_S} x {args.n_t} mesh per segment")
    mesh = surface_mesh(surface, n_t=args.n_t, n_S=args.n_S)
    progress(f"writing {args.out}")
    write_mesh(args.out, mesh)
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
    b.add_argument("--n-t", type=int, default=21, help="mesh points across each segment (default 21)")
    b.add_argument("--n-S", type=int, default=301, help="mesh points along the track (default 301)")
    b.set_defaults(func=_build)


def _build_slices(args):
    """``switchsurf build-slices FILE.slcs --out FILE [--track TRACK --curve right]``: parts mode to a mesh."""
    from .export import MESH_FORMATS, surface_mesh, write_mesh
    from .io.slcs import surface_from_slices

    if pathlib.Path(args.out).suffix.lower() not in MESH_FORMATS:
        raise SwitchSurfError(f"cannot tell the mesh format from {args.out!r}",
                              fix="name the output file .obj, .vtk or .csv")
    if args.curve and not args.track:
        raise SwitchSurfError("--curve names a curve of a track file, but no --track was given",
                              fix="give --track TRACK, or drop --curve to use the straight reference line")
    start = time.perf_counter()
    curve, where = None, "a straight reference line"
    if args.track:
        from .io.track import read_track

        name = args.curve or args.side
        curve, where = read_track(args.track)[name], f"the {name} curve of {args.track}"
    longitudinal = None if args.longitudinal == "auto" else args.longitudinal
    surface = surface_from_slices(args.slices, curve=curve, side=args.side, longitudinal=longitudinal,
                          ds=args.ds_mm / 1000.0, profile_scale=args.profile_scale)
    mesh = surface_mesh(surface, n_t=args.n_t, n_S=args.n_S)
    write_mesh(args.out, mesh)
    angle = surface.max_crease()[0]
    full = surface.n_segments * args.n_S * args.n_t
    absent = f", {full - mesh.n_vertices} samples of absent parts left out" if mesh.n_vertices < full else ""
    print(f"wrote {args.out}: {mesh.n_vertices} vertices, {mesh.n_faces} quads, {surface.n_segments} parts, "
          f"{surface.slices.n_slices} slices on {where}, S = {surface.S_range[0]:.4f}..{surface.S_range[1]:.4f} m, "
          f"longitudinal {surface.longitudinal}, largest join crease {math.degrees(angle):.3g} deg{absent} "
          f"({time.perf_counter() - start:.2f} s)")
    return 0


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
    b.add_argument("--n-t", type=int, default=21, help="mesh points across each part (default 21)")
    b.add_argument("--n-S", type=int, default=301, help="mesh points along the track (default 301)")
    b.set_defaults(func=_build_slices)


def _parser():
    p = argparse.ArgumentParser(prog="switchsurf", description=__doc__.splitlines()[0])
    sub = p.add_subparsers(dest="command", required=True)
    d = sub.add_parser("demo", help="summarise the bundled demo switch and write its figures")
    d.add_argument("--out", default="demo-output", help="output folder (default: demo-output)")
    d.set_defaults(func=_demo)
    _add_build(sub)
    _add_build_slices(sub)
    return p


def main(argv=None):
    """Entry point; returns the process exit code."""
    args = _parser().parse_args(argv)
    try:
        return args.func(args)
    except SwitchSurfError as exc:
        print(f"switchsurf: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
