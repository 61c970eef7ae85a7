"""The bundled demo switch: ``load()`` and the main job ``run(out_dir)``.

The demo track (``data/demo_track.csv``) is made by
``scripts/make_demo_track.py``; see that script for its geometry.
"""

from __future__ import annotations

import pathlib
from importlib import resources

import numpy as np

__all__ = ["load", "load_track", "track_path", "track_summary", "run"]


def _data(name):
    return resources.files("switchsurf") / "data" / name


def track_path():
    """Path of the bundled demo track file."""
    return pathlib.Path(str(_data("demo_track.csv")))


def load_track():
    """The demo :class:`~switchsurf.track.Track` (center, left and right curves)."""
    from .io.track import read_track

    return read_track(track_path())


def track_summary(track):
    """Key numbers of a track, as a dict of floats (SI units) and the diagnostics.

    Keys: ``length_<curve>`` (m), ``min_radius`` (m, centre line, from C_H),
    ``max_cant`` (rad) and ``max_cant_mm`` (mm over 1500 mm between rail
    centres), ``grade_permille`` (‰, mean rise per length), and
    ``diagnostics`` (dict curve -> TrackDiagnostics).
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


def run(out_dir="demo-output"):
    """The main job: print the demo's key numbers and write its figures to ``out_dir``.

    Returns
    -------
    dict of str -> pathlib.Path
        The files written.
    """
    import matplotlib

    matplotlib.use("Agg")
    from . import plotting

    out = pathlib.Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    written = {}
    track = load_track()
    _print_track(track_summary(track))
    fig = plotting.plot_track(track)
    written["track"] = out / "track_plan_elevation.png"
    fig.savefig(written["track"], dpi=120)
    for path in written.values():
        print(f"wrote {path}")
    return written
