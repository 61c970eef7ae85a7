"""The bundled demo switch: ``load()`` and the main job ``run(out_dir)``.

The demo track (``data/demo_track.csv``) is made by
``scripts/make_demo_track.py``; see that script for its geometry.
"""

from __future__ import annotations

import pathlib
from importlib import resources

import numpy as np

from ..segments import segment_name

__all__ = ["TOE", "load", "load_track", "load_sections", "load_end_profiles", "load_left_rail", "track_path",
           "switch_path", "contact_path", "load_true_breakpoints", "rails", "left_rail", "wheelset",
           "track_summary", "run"]


#: S (m, along the right rail) of the blade's toe, where the switch blade begins:
#: the first of the demo sections, where the blade tip is 5 mm wide and 6 mm low.
TOE = 3.0


def _data(name):
    return resources.files("switchsurf") / "data" / name


def track_path():
    """Path of the bundled demo track file.

    Returns
    -------
    pathlib.Path
        ``data/demo_track.csv`` inside the installed package (a native
        track file, read by :func:`load_track`).
    """
    return pathlib.Path(str(_data("demo_track.csv")))


def switch_path():
    """Path of the bundled demo switch profiles (right rail).

    Returns
    -------
    pathlib.Path
        ``data/demo_switch.csv`` inside the installed package (a native
        profile file, read by :func:`load_sections`).
    """
    return pathlib.Path(str(_data("demo_switch.csv")))


def contact_path(name=""):
    """Path of the shipped CONTACT switch-and-crossing data (``data/contact/``), or of one file in it.

    Parameters
    ----------
    name : str, optional
        A file or folder name inside ``data/contact/`` (for instance
        ``"MBench_UIC60_v3.prr"`` or ``"uk_crossing.slcs"``); the default
        ``""`` gives the folder itself. Whether it exists is not checked.

    Returns
    -------
    pathlib.Path
        ``data/contact/<name>`` inside the installed package.
    """
    return pathlib.Path(str(_data("contact"))) / name


def load_sections(spline="cubic", **options):
    """The demo switch's profile sections (right rail, S = 3 … 26 m, the first at the toe :data:`TOE`).

    ``spline`` and ``options`` are passed to :func:`~switchsurf.read_profiles`.

    Parameters
    ----------
    spline : str, optional
        Profile spline kind z(y) of every section, one of
        :data:`switchsurf.SPLINE_KINDS` (default ``"cubic"``).
    **options
        Further :class:`~switchsurf.profile.ProfileSection` keywords
        (``lam``, ``min_width``, ``curvature_threshold``, ...), applied to
        every section.

    Returns
    -------
    list of ProfileSection
        In increasing S (m along ``track.right``), y and z in m, each
        ``label`` its section id.

    Raises
    ------
    ProfileError
        An unknown spline kind or a bad option value (the message names the
        file, line and section).
    """
    from ..io.profiles import read_profiles

    return read_profiles(switch_path(), spline=spline, **options)


def load_end_profiles(spline="cubic"):
    """(incoming, outgoing): the stock rail alone before the toe and the full blade beyond.

    Parameters
    ----------
    spline : str, optional
        Profile spline kind z(y) of both end profiles, one of
        :data:`switchsurf.SPLINE_KINDS` (default ``"cubic"``).

    Returns
    -------
    incoming : ProfileSection
        The rail before the toe (``data/demo_incoming.csv``), y and z in m.
    outgoing : ProfileSection
        The rail beyond the last section (``data/demo_outgoing.csv``).

    Raises
    ------
    ProfileError
        An unknown spline kind or a bad option value (the message names the
        file, line and section).
    """
    from ..io.profiles import read_profiles

    return tuple(read_profiles(pathlib.Path(str(_data(n))), spline=spline)[0]
                 for n in ("demo_incoming.csv", "demo_outgoing.csv"))


def load_left_rail(spline="cubic"):
    """The demo turnout's plain left rail: the mirror image of the incoming right rail.

    Parameters
    ----------
    spline : str, optional
        Profile spline kind z(y), one of :data:`switchsurf.SPLINE_KINDS`
        (default ``"cubic"``).

    Returns
    -------
    ProfileSection
        ``data/demo_left_rail.csv``: one section on the left rail curve, y
        and z in m, the incoming profile's nodes with y → −y (its gauge face
        at −y, towards the track centre).

    Raises
    ------
    ProfileError
        An unknown spline kind (the message names the file).
    """
    from ..io.profiles import read_profiles

    return read_profiles(pathlib.Path(str(_data("demo_left_rail.csv"))), spline=spline)[0]


def rails(spline="cubic", longitudinal="cubic"):
    """The demo turnout's two rails, as a :class:`~switchsurf.RailPair` on the demo track.

    Right: the complete switch (:func:`load_sections` on ``track.right``
    joined to :func:`load_end_profiles`), as the demo's surfaces build it.
    Left: a plain stock rail along ``track.left`` (:func:`left_rail`). On the approach
    the two are mirror images, so a centred wheelset stands on them with
    Δr = 0 and no roll. The rail curves are placed by the gauge rule
    (``scripts/make_demo_track.py``): 1435 mm between the gauge faces 14 mm
    below the top of the rails.

    Parameters
    ----------
    spline : str, optional
        Profile spline kind z(y) of every section, one of
        :data:`switchsurf.SPLINE_KINDS` (default ``"cubic"``).
    longitudinal : str, optional
        The switch's spline in S through the section nodes (default
        ``"cubic"``), one of :data:`switchsurf.SPLINE_KINDS`.

    Returns
    -------
    RailPair
        From :meth:`~switchsurf.RailPair.from_track`: S and the wheelset's
        frame those of the track's centre curve.

    Raises
    ------
    ProfileError, SurfaceError
        An unknown spline kind.
    """
    from ..contact import RailPair
    from ..surfaces.thesis import SwitchSurface

    track, sections = load(spline)
    incoming, outgoing = load_end_profiles(spline)
    right = SwitchSurface(track.right, sections, longitudinal=longitudinal, incoming=incoming, outgoing=outgoing)
    return RailPair.from_track(track, left_rail(spline, track), right)


def left_rail(spline="cubic", track=None):
    """The demo turnout's plain left rail as a surface: :func:`load_left_rail` swept along ``track.left``.

    Parameters
    ----------
    spline : str, optional
        Profile spline kind z(y), one of :data:`switchsurf.SPLINE_KINDS`
        (default ``"cubic"``).
    track : Track, optional
        The demo track, when it is at hand (default :func:`load_track`).

    Returns
    -------
    SwitchSurface
        Two copies of the profile at the ends of the left curve, linear in
        S: the profile's z(y) at every S.

    Raises
    ------
    ProfileError
        An unknown spline kind.
    """
    from ..surfaces.thesis import SwitchSurface

    curve = (load_track() if track is None else track).left
    plain = load_left_rail(spline)
    lo, hi = curve.S_range
    return SwitchSurface(curve, [plain.replace(S=lo), plain.replace(S=hi)], longitudinal="linear")


def wheelset(nominal_radius=0.46):
    """The S1002 wheelset of CONTACT's Manchester benchmark: two ``MBench_S1002_v3.prw`` wheels.

    Placed by their flange backs as CONTACT places them
    (:meth:`~switchsurf.Wheelset.by_flange_back`, FBDIST 1360 mm, FBPOS
    −70 mm: the flange back lies 70 mm from the profile origin towards the
    track centre), so the profile origins are 1.5 m apart; the left wheel
    is the right one's mirror image.

    Parameters
    ----------
    nominal_radius : float, optional
        Rolling radius at the profile origin, m (default 0.46, the
        benchmark's).

    Returns
    -------
    Wheelset
        Its ``spacing`` 1.5 m.

    Raises
    ------
    ProfileError
        A nominal radius that is not a plausible length.
    """
    from ..contact import Wheelset, read_wheel

    path = contact_path("MBench_S1002_v3.prw")
    return Wheelset.by_flange_back(read_wheel(path, nominal_radius, side="left"),
                                   read_wheel(path, nominal_radius, side="right"), distance=1.360, position=-0.070)


def load_true_breakpoints():
    """{section id: :class:`~switchsurf.io.breakpoints.Breakpoints`}: the noise-free breakpoints
    of the demo sections, from the generator's closed-form geometry (the truth for segmentations).

    Returns
    -------
    dict of int -> Breakpoints
        Keyed by section id (the ``label`` of :func:`load_sections`'
        sections), in file order; each with the section's S (m) and its
        breakpoints y, z (m), ends included.
    """
    from ..io.breakpoints import read_breakpoints

    return read_breakpoints(pathlib.Path(str(_data("demo_switch_breakpoints.csv"))))


def load(spline="cubic", **options):
    """(track, sections) of the bundled demo switch.

    ``sections`` lie along ``track.right``; see ``scripts/make_demo_switch.py``
    for what their numbers are based on.

    Parameters
    ----------
    spline : str, optional
        Profile spline kind z(y) of the sections, one of
        :data:`switchsurf.SPLINE_KINDS` (default ``"cubic"``).
    **options
        Further :class:`~switchsurf.profile.ProfileSection` keywords for the
        sections (see :func:`load_sections`).

    Returns
    -------
    track : Track
        The demo track (:func:`load_track`).
    sections : list of ProfileSection
        The demo switch's sections (:func:`load_sections`).

    Raises
    ------
    ProfileError
        An unknown spline kind or a bad option value (the message names the
        file, line and section).
    """
    return load_track(), load_sections(spline, **options)


def load_track():
    """The demo :class:`~switchsurf.track.Track` (center, left and right curves).

    Returns
    -------
    Track
        Read from :func:`track_path` with cubic curves, its consistency
        checked (a :class:`~switchsurf.errors.ConsistencyWarning` when it
        fails).
    """
    from ..io.track import read_track

    return read_track(track_path())


def track_summary(track):
    """Key numbers of a track, as a dict of floats (SI units) and the diagnostics.

    Keys: ``length_<curve>`` (m), ``min_radius`` (m, centre line, from C_H),
    ``max_cant`` (rad) and ``max_cant_mm`` (mm over 1500 mm, the distance
    cant is stated over on standard-gauge track), ``grade_permille`` (‰, mean rise per length), and
    ``diagnostics`` (dict curve -> TrackDiagnostics).

    Parameters
    ----------
    track : Track
        Its center curve gives the radius, cant and grade; every curve of
        ``track.curves()`` gives a length and its diagnostics. A center
        curve without horizontal curvature C_H counts as straight.

    Returns
    -------
    dict
        The keys above: floats in the units given, and ``diagnostics`` a
        dict of curve name -> :class:`~switchsurf.track.TrackDiagnostics`.
    """
    c = track.center
    kmax = float(np.max(np.abs(c.CH))) if c.CH is not None else 0.0
    cant = float(np.max(np.abs(c.phi)))
    out = {f"length_{n}": cv.length for n, cv in track.curves().items()}
    out.update(
        min_radius=1.0 / kmax if kmax > 0 else float("inf"),
        max_cant=cant,
        max_cant_mm=1500.0 * np.sin(cant),
        grade_permille=1000.0 * float(c.Z[-1] - c.Z[0]) / c.length,
        diagnostics={n: cv.diagnostics() for n, cv in track.curves().items()},
    )
    return out


def _print_track(summary):
    print("demo track")
    for n in ("center", "left", "right"):
        print(f"  {n:6s} curve length {summary[f'length_{n}']:8.3f} m")
    print(f"  smallest radius      {summary['min_radius']:8.1f} m")
    print(f"  largest cant         {summary['max_cant']:8.4f} rad ({summary['max_cant_mm']:.0f} mm over 1500 mm)")
    print(f"  grade                {summary['grade_permille']:8.2f} per mille")
    print("  consistency (largest residuals):")
    for n, d in summary["diagnostics"].items():
        print(f"    {n:6s} tangent {d.max_tangent_angle:.1e} rad, stretch {d.max_stretch:.1e}, "
              f"curvature {d.max_curvature:.1e} 1/m: {'ok' if d.ok else 'FAILED'}")


def _print_sections(sections):

    print(f"demo switch: {len(sections)} sections on the {sections[0].curve} rail, "
          f"S = {sections[0].S:.2f} … {sections[-1].S:.2f} m")
    print("  S (m)   segments  breakpoints y (mm)                       crown of I (mm)")
    for sec in sections:
        a, b = sec.segment_ends(0)
        yy = np.linspace(min(a, b), max(a, b), 401)
        crown = 1000 * float(np.max(sec(yy)))
        bp = " ".join(f"{1000 * v:8.2f}" for v in sec.breakpoints)
        names = "".join(segment_name(j) + ("," if j < sec.n_segments - 1 else "") for j in range(sec.n_segments))
        print(f"  {sec.S:6.2f}  {names:9s} {bp:40s} {crown:8.2f}")


def run(out_dir="demo-output"):
    """The main job: print the demo's key numbers and write its figures to ``out_dir``.

    Parameters
    ----------
    out_dir : str or os.PathLike, optional
        Output folder, created when missing (default ``demo-output`` in the
        working directory). It receives the PNG figures (track, sections and
        :func:`~switchsurf.course.demo_figures.surface_demo`'s surface
        figures) and the surface mesh ``switch_surface.obj``.

    Returns
    -------
    dict of str -> pathlib.Path
        The files written.
    """
    import matplotlib

    matplotlib.use("Agg")
    from . import plotting
    from .demo_figures import save_figure, surface_demo

    out = pathlib.Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    written = {}
    track, sections = load()
    _print_track(track_summary(track))
    fig = plotting.plot_track(track)
    written["track"] = out / "track_plan_elevation.png"
    save_figure(fig, written["track"], dpi=120)

    # first: it times the sections' segmentation, which printing them would do
    numbers = surface_demo(out, track, sections, ends=load_end_profiles())
    _print_sections(sections)
    fig = plotting.plot_sections(sections, offset=-6e-3)
    written["sections"] = out / "sections_segments.png"
    save_figure(fig, written["sections"], dpi=120)

    lo, hi = numbers["S_range"]
    print(f"demo switch surface on the {sections[0].curve} rail")
    print(f"  segments             {numbers['n_segments']} (I blade crown, II valley, III stock-rail crown)")
    print(f"  S range              {lo:.3f} … {hi:.3f} m (sections {numbers['S_sections'][0]:.2f} … "
          f"{numbers['S_sections'][1]:.2f} m, the first at the blade's toe)")
    for which in ("incoming", "outgoing"):
        S_p, mapping = numbers[which]
        swept, complete = numbers["end_misfit_mm"][S_p]
        print(f"  {which:20s} rail at S = {S_p:.2f} m continues segment {', '.join(map(segment_name, mapping))}; "
              f"the surface there misses it by {complete:.1e} mm (the end section swept: {swept:.2f} mm)")
    print(f"  largest join crease  {numbers['max_crease_deg']:.2f}° between "
          f"{segment_name(numbers['crease_join'])} and {segment_name(numbers['crease_join'] + 1)} at S = {numbers['crease_S']:.2f} m")
    print(f"  build                {1000 * numbers['build_seconds']:.1f} ms "
          f"(+ {1000 * numbers['segmentation_seconds']:.1f} ms segmenting the sections)")
    print(f"  evaluation speed     {numbers['points_per_second']:.3g} points/s (point + tangents + normal)")
    written.update(numbers["files"])
    for path in written.values():
        print(f"wrote {path}")
    return written
